"""Batched sensor models: GPS and rear-wheel encoders (thesis §4, §5.3, §6.2, Appendix D).

Each agent draws from its own counter-based stream (:mod:`fleet.noise`), derived
from one seed, so runs are reproducible and agents independent of each other and of
the fleet size. Numeric fields are per agent: scalars broadcast to ``(N,)``.

Channels per control step, read after the plant has moved:

* GPS: a position fix at the receiver's rate with noise ``sigma``, a ``latency``,
  random dropouts, occasional outlier jumps and (for robustness tests) invalid
  readings (NaN). Presets are the two receivers of §6.2.
* Wheel encoders on each rear wheel: cumulative counts of ``slots`` per revolution
  (Appendix D counts 4), so travel is quantized; a per-agent slip bias and a
  per-step reading noise on each wheel's travel. Odometry is the count increments
  (eqs. 12-20 turn them into motion).
* The thesis's encoder position (§5.3): the simulation there added white noise to
  the true position to make the encoder signal, i.e. a dead-reckoned position whose
  error does not drift. It is kept as its own channel so both filters see the data
  the thesis's filter saw.
* Optionally, a heading sensor with white noise.
* Optionally, a yaw-rate gyro (a MEMS rate sensor): a reading at its own rate of the
  mean yaw rate over the last step, plus a per-agent bias that walks (a random walk
  of ``gyro_bias_walk`` rad/s per root second from an initial spread
  ``gyro_bias_sigma``), plus white noise ``gyro_sigma``, ``gyro_latency_s`` old.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, fields, replace

import numpy as np

from fleet import noise, rows
from fleet.jit import argument, every_row, inline, kernel
from fleet.noise import normal_pair_one, uniform_one
from fleet.vehicle import wheel_speeds_from_curvature

# Noise channels per agent and step; a normal pair takes two.
_GPS_XY, _GPS_DROP, _GPS_OUT, _GPS_DIR, _GPS_BAD = 0, 2, 3, 4, 5
_ENC_XY, _WHEELS, _HEADING, _SLIP, _PHASE = 6, 8, 10, 12, 14
_GYRO, _GYRO_BIAS, _GYRO_WALK, _GYRO_PHASE = 16, 18, 20, 22


@dataclass(frozen=True)
class SensorModel:
    """Sensor settings; every numeric field is a scalar or a per-agent array.

    Attributes:
        gps_sigma: GPS noise per axis [m].
        gps_rate_hz: GPS fixes per second.
        gps_latency_s: age of a fix when it arrives [s], rounded to whole steps.
        gps_dropout: probability that a due fix is missing.
        gps_outlier: probability that a fix jumps by ``gps_outlier_m``.
        gps_outlier_m: outlier jump distance [m].
        gps_invalid: probability that a fix reads NaN (a corrupt message).
        encoder_slots: encoder counts per wheel revolution.
        wheel_diameter: rear wheel diameter [m].
        track: rear track ``l_t`` [m].
        encoder_sigma: noise of the thesis's encoder position (§5.3) [m]; ``inf``
            for no such channel (real encoders give odometry only).
        wheel_travel_sigma: reading noise of each wheel's travel per step [m].
        slip_sigma: spread of each agent's wheel slip (fraction of travel).
        heading_sigma: heading sensor noise [rad]; ``inf`` for no heading sensor.
        gyro_rate_hz: yaw-rate readings per second; 0 for no gyro.
        gyro_sigma: white noise of a yaw-rate reading [rad/s].
        gyro_bias_sigma: spread of each agent's initial gyro bias [rad/s].
        gyro_bias_walk: the bias's random walk [rad/s per sqrt(s)].
        gyro_latency_s: age of a reading when it arrives [s], rounded to whole steps.
        seed: the experiment seed every agent's stream derives from.
    """

    gps_sigma: np.ndarray | float = 1.0
    gps_rate_hz: np.ndarray | float = 4.0
    gps_latency_s: float = 0.0
    gps_dropout: np.ndarray | float = 0.0
    gps_outlier: np.ndarray | float = 0.0
    gps_outlier_m: np.ndarray | float = 10.0
    gps_invalid: np.ndarray | float = 0.0
    encoder_slots: np.ndarray | float = 4
    wheel_diameter: np.ndarray | float = 0.05588
    track: np.ndarray | float = 0.254
    encoder_sigma: np.ndarray | float = 0.02
    wheel_travel_sigma: np.ndarray | float = 0.0
    slip_sigma: np.ndarray | float = 0.0
    heading_sigma: np.ndarray | float = np.inf
    gyro_rate_hz: np.ndarray | float = 0.0
    gyro_sigma: np.ndarray | float = 0.005
    gyro_bias_sigma: np.ndarray | float = 0.002
    gyro_bias_walk: np.ndarray | float = 1e-4
    gyro_latency_s: float = 0.0
    seed: int = 0

    def broadcast(self, n: int) -> SensorModel:
        """The same model with every per-agent field as an ``(n,)`` array, validated."""
        out = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in ("seed", "gps_latency_s", "gyro_latency_s"):
                out[f.name] = value
                continue
            arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
            if np.any(np.isnan(arr)) or np.any(arr < 0):
                raise ValueError(f"sensor {f.name}={value!r} must be non-negative numbers")
            out[f.name] = arr
        for name in ("gps_rate_hz", "encoder_slots", "wheel_diameter", "track"):
            if np.any(out[name] <= 0) or not np.all(np.isfinite(out[name])):
                raise ValueError(f"sensor {name}={getattr(self, name)!r} must be positive and finite")
        for name in ("gps_dropout", "gps_outlier", "gps_invalid"):
            if np.any(out[name] > 1):
                raise ValueError(
                    f"sensor {name}={getattr(self, name)!r} is a probability: give a value in [0, 1]"
                )
        for name in ("gps_latency_s", "gyro_latency_s"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise ValueError(f"sensor {name}={value!r} s must be a non-negative number")
        if not np.all(np.isfinite(out["gyro_rate_hz"])):
            raise ValueError(f"sensor gyro_rate_hz={self.gyro_rate_hz!r} must be finite (0: no gyro)")
        return replace(self, **out)

    @property
    def has_gyro(self) -> bool:
        return bool(np.any(np.asarray(self.gyro_rate_hz) > 0))

    @property
    def count_length(self):
        """Wheel travel per encoder count [m]: ``pi*D/slots`` (Appendix D)."""
        return np.pi * self.wheel_diameter / self.encoder_slots


#: GPS receivers by name. ``gps1m4hz`` and ``gps10hz`` are the two of §6.2: the one the
#: thesis used (1 m, 4 Hz) and the one it wanted (0.02 m, 10 Hz), an RTK receiver, also
#: named ``rtk``.
GPS_PRESETS = {
    "gps1m4hz": {"gps_sigma": 1.0, "gps_rate_hz": 4.0},
    "gps10hz": {"gps_sigma": 0.02, "gps_rate_hz": 10.0},
    "rtk": {"gps_sigma": 0.02, "gps_rate_hz": 10.0},
}
#: A MEMS yaw-rate gyro (automotive ESC grade): 100 Hz, 0.005 rad/s noise, a bias of
#: 0.002 rad/s (about 0.1 deg/s) walking at 1e-4 rad/s per root second.
IMU_PRESET = {
    "gyro_rate_hz": 100.0,
    "gyro_sigma": 0.005,
    "gyro_bias_sigma": 0.002,
    "gyro_bias_walk": 1e-4,
}
#: Wheel slip every vehicle's encoders see: each wheel's own fraction, 1 % spread.
DEFAULT_SLIP = 0.01
#: Localization grades: ``truth`` (no sensors), a receiver, optionally ``+imu``.
GRADES = ("truth", *GPS_PRESETS, *(f"{name}+imu" for name in GPS_PRESETS))


def localization(grade: str, vehicle, seed: int = 0) -> SensorModel | None:
    """The sensors of a localization grade on a vehicle (a :class:`fleet.vehicle.VehiclePreset`):
    its receiver, its own wheel encoders (slots, wheel, track) with :data:`DEFAULT_SLIP`,
    no encoder position channel (real encoders give odometry), and with ``+imu`` the
    :data:`IMU_PRESET` gyro. ``None`` for ``truth``: the follower steers on its true pose.
    """
    if grade not in GRADES:
        raise ValueError(f"localization grade {grade!r} is unknown; choose one of {list(GRADES)}")
    if grade == "truth":
        return None
    receiver, _, extra = grade.partition("+")
    return on_vehicle(vehicle, gyro=extra == "imu", seed=seed, **GPS_PRESETS[receiver])


def on_vehicle(
    vehicle, *, gyro: bool = False, seed: int = 0, encoder_sigma: float = np.inf, **receiver
) -> SensorModel:
    """A GPS ``receiver`` (:class:`SensorModel`'s ``gps_*`` settings) with the vehicle's
    rear-wheel encoders (Appendix D), the default slip and, with ``gyro``, the IMU preset's
    yaw-rate gyro; an encoder-position fix of ``encoder_sigma`` [m] (default none)."""
    return SensorModel(
        **receiver,
        **(IMU_PRESET if gyro else {}),
        encoder_sigma=encoder_sigma,
        encoder_slots=vehicle.encoder_slots,
        wheel_diameter=vehicle.wheel_diameter,
        track=vehicle.track,
        slip_sigma=DEFAULT_SLIP,
        seed=seed,
    )


#: The noise channels a batch may have off everywhere (then it draws nothing for them),
#: in the order :func:`_read_batch` takes them.
_CHANNELS_ON = ("wheel_travel_sigma", "gps_dropout", "gps_outlier", "gps_invalid")


@inline
def _idle_one(i, travel0, counts0, next_fix0, history0, travel, counts, history, next_fix, odometry,
              gps_valid, gps_x, gps_y, encoder_x, encoder_y, sensed_heading):  # fmt: skip
    """Agent ``i`` off the road (waiting to depart, or arrived): its sensors keep their state
    and read nothing (issue 23 item 1), as they would outside the fleet's pool."""
    for w in range(2):
        travel[i, w], counts[i, w], odometry[w, i] = travel0[i, w], counts0[i, w], 0.0
    for j in range(history0.shape[1]):
        history[i, j, 0], history[i, j, 1] = history0[i, j, 0], history0[i, j, 1]
    next_fix[i] = next_fix0[i]
    gps_valid[i] = False
    gps_x[i] = gps_y[i] = encoder_x[i] = encoder_y[i] = sensed_heading[i] = math.nan


@kernel
def _read_batch(
    k, t, x, y, heading, ds, curvature, travel0, counts0, next_fix0, history0, slip, base,
    track, count_length, travel_sigma, gps_rate, gps_sigma, dropout, outlier, outlier_m, invalid,
    encoder_sigma, encoder_fix, heading_sigma, heading_fix, channels, active,
    travel, counts, history, next_fix, odometry, gps_valid, gps_x, gps_y, encoder_x, encoder_y,
    sensed_heading,
):  # fmt: skip
    """:meth:`Sensors.read_plain` per agent (without the gyro): the same draws, by stream
    ``base``, step ``k`` and channel. ``channels``: wheel reading noise, GPS dropouts,
    outliers and invalid fixes, the encoder position and the heading sensor, each on for
    some agent of the batch. An agent not ``active`` reads nothing and keeps its state."""
    wheel_noise, drops, jumps, corrupt, any_encoder, any_heading = channels
    latency = history0.shape[1] - 1
    for i in range(x.size):
        if not active[i]:
            _idle_one(i, travel0, counts0, next_fix0, history0, travel, counts, history, next_fix, odometry,
                      gps_valid, gps_x, gps_y, encoder_x, encoder_y, sensed_heading)  # fmt: skip
            continue
        b = base[i]
        # Wheels: eqs. (15)-(16) per step, slip, then whole counts of the cumulative travel.
        half = 0.5 * track[i] * curvature[i]
        jitter = (0.0, 0.0)
        if wheel_noise:
            jitter = normal_pair_one(b, k, _WHEELS)
        for w in range(2):
            d = ds[i] * (1.0 - half if w == 0 else 1.0 + half)
            travel[i, w] = travel0[i, w] + d * (1.0 + slip[i, w])
            counts[i, w] = math.floor((travel[i, w] + travel_sigma[i] * jitter[w]) / count_length[i])
            odometry[w, i] = (counts[i, w] - counts0[i, w]) * count_length[i]
        # GPS: a due fix, from the position `latency` steps ago.
        for j in range(latency):
            history[i, j, 0], history[i, j, 1] = history0[i, j + 1, 0], history0[i, j + 1, 1]
        history[i, latency, 0], history[i, latency, 1] = x[i], y[i]
        due = t + 1e-9 >= next_fix0[i]
        next_fix[i] = next_fix0[i]
        if due:
            missed = math.floor(max(t + 1e-9 - next_fix0[i], 0.0) * gps_rate[i])
            next_fix[i] = next_fix0[i] + (missed + 1.0) / gps_rate[i]
        valid = due and not (drops and uniform_one(b, k, _GPS_DROP) < dropout[i])
        gps_valid[i] = valid
        gps_x[i] = gps_y[i] = math.nan
        if valid:
            nx, ny = normal_pair_one(b, k, _GPS_XY)
            fx, fy = history[i, 0, 0] + gps_sigma[i] * nx, history[i, 0, 1] + gps_sigma[i] * ny
            if jumps:
                jump = outlier_m[i] if uniform_one(b, k, _GPS_OUT) < outlier[i] else 0.0
                angle = 2 * math.pi * uniform_one(b, k, _GPS_DIR)
                fx, fy = fx + jump * math.cos(angle), fy + jump * math.sin(angle)
            if corrupt and uniform_one(b, k, _GPS_BAD) < invalid[i]:
                fx = math.nan
            gps_x[i], gps_y[i] = fx, fy
        encoder_x[i] = encoder_y[i] = sensed_heading[i] = math.nan
        if any_encoder and encoder_fix[i]:
            nx, ny = normal_pair_one(b, k, _ENC_XY)
            encoder_x[i], encoder_y[i] = x[i] + encoder_sigma[i] * nx, y[i] + encoder_sigma[i] * ny
        if any_heading and heading_fix[i]:
            sensed_heading[i] = heading[i] + heading_sigma[i] * normal_pair_one(b, k, _HEADING)[0]


@dataclass(frozen=True)
class SensorState:
    """What the sensors carry between steps (arrays with a leading agent axis)."""

    step: int
    travel: np.ndarray  # (N, 2) true cumulative wheel travel [m], slip included
    counts: np.ndarray  # (N, 2) cumulative encoder counts
    next_fix: np.ndarray  # (N,) time of the next GPS fix [s]
    history: np.ndarray  # (N, L + 1, 2) true positions of the last L steps, newest last
    slip: np.ndarray  # (N, 2) each agent's slip fraction per wheel
    gyro_bias: np.ndarray | None = None  # (N,) [rad/s]
    next_gyro: np.ndarray | None = None  # (N,) time of the next gyro reading [s]
    yaw_history: np.ndarray | None = None  # (N, L + 1) true mean yaw rates of the last steps [rad/s]


@dataclass(frozen=True)
class Readings:
    """One step's readings. GPS fields hold NaN where no fix arrived."""

    gps_valid: np.ndarray
    gps_x: np.ndarray
    gps_y: np.ndarray
    d_left: np.ndarray
    d_right: np.ndarray
    encoder_x: np.ndarray
    encoder_y: np.ndarray
    heading: np.ndarray  # NaN without a heading sensor
    yaw_rate: np.ndarray | None = None  # [rad/s]; NaN where no gyro reading arrived

    @classmethod
    def single(cls, gps=None, d_left=0.0, d_right=0.0, yaw_rate=math.nan) -> Readings:
        """One agent's readings (the truck's): a GPS fix ``(east, north)`` or ``None``,
        the wheels' travel [m] and a yaw rate [rad/s] (NaN: none); no encoder-position
        or heading sensor."""
        east, north = (math.nan, math.nan) if gps is None else gps
        one = [np.array([v], float) for v in (east, north, d_left, d_right, math.nan, math.nan, math.nan)]
        return cls(np.array([gps is not None]), *one, np.array([yaw_rate], float))


class Sensors:
    """A batch of sensor suites, one per agent; ``ids`` name each agent's stream."""

    def __init__(self, model: SensorModel, ids, dt: float):
        self.ids = np.asarray(ids, dtype=np.int64)
        self.model = model.broadcast(self.ids.size)
        self.streams = noise.Streams(model.seed, self.ids)
        self.dt = dt
        self.latency_steps = int(round(model.gps_latency_s / dt))
        self.gyro_latency_steps = int(round(model.gyro_latency_s / dt))
        m = self.model
        # Channels whose setting is off everywhere draw nothing.
        self._any = {
            name: bool(np.any(getattr(m, name) > 0))
            for name in ("gps_outlier", "gps_invalid", "gps_dropout", "wheel_travel_sigma")
        }
        self._encoder_fix = np.isfinite(m.encoder_sigma)
        self._heading = np.isfinite(m.heading_sigma)
        self._gyro = m.gyro_rate_hz > 0
        self.has_gyro = bool(self._gyro.any())
        # What _read_batch draws for (the batch's channels, kept by a subset like _any).
        self._channels = np.array([self._any[name] for name in _CHANNELS_ON]
                                  + [self._encoder_fix.any(), self._heading.any()])  # fmt: skip

    def subset(self, idx) -> Sensors:
        """The sensors of agents ``idx`` only, drawing the same noise (their streams are
        their ids'); which channels exist stays the whole batch's, as its state's layout does."""
        out = copy.copy(self)
        out.ids, out.model = self.ids[idx], rows.take(self.model, idx, self.ids.size)
        out.streams = noise.Streams(self.model.seed, out.ids)
        out._encoder_fix, out._heading = self._encoder_fix[idx], self._heading[idx]
        out._gyro = self._gyro[idx]
        return out

    def initial_state(self, x, y, agents=None) -> SensorState:
        """The sensors at rest at ``(x, y)``, with each agent's draws (its GPS clock's phase,
        its wheels' slip, its gyro's bias); with ``agents`` (indices), of those only."""
        rows = slice(None) if agents is None else agents
        m, n = self.model, np.size(x)
        phase = self.streams.uniform(0, _PHASE, agents) / m.gps_rate_hz[rows]
        slip_l, slip_r = self.streams.normal_pair(0, _SLIP, agents)
        slip = m.slip_sigma[rows, None] * np.stack([slip_l, slip_r], axis=1)
        history = np.repeat(np.stack([x, y], axis=1)[:, None, :], self.latency_steps + 1, axis=1)
        state = SensorState(0, np.zeros((n, 2)), np.zeros((n, 2)), phase, history, slip)
        if not self.has_gyro:
            return state
        bias, _ = self.streams.normal_pair(0, _GYRO_BIAS, agents)
        rate = np.where(self._gyro[rows], m.gyro_rate_hz[rows], 1.0)
        return replace(
            state,
            gyro_bias=m.gyro_bias_sigma[rows] * bias,
            next_gyro=self.streams.uniform(0, _GYRO_PHASE, agents) / rate,
            yaw_history=np.zeros((n, self.gyro_latency_steps + 1)),
        )

    def read(self, state: SensorState, t: float, x, y, heading, ds, curvature, active=None):
        """Readings after a step that drove ``ds`` at ``curvature`` to ``(x, y, heading)`` at
        ``t``: one compiled pass over the batch (:func:`_read_batch`; :meth:`read_plain`
        is its plain reference, which the tests hold it equal to). Agents not ``active``
        (default: all are) read nothing and keep their state."""
        m, k, n = self.model, state.step + 1, self.ids.size
        travel, counts = np.empty((n, 2)), np.empty((n, 2))
        history = np.empty((n, self.latency_steps + 1, 2))
        next_fix, odometry = np.empty(n), np.empty((2, n))  # a wheel's row contiguous, for the filter
        gps_valid = np.empty(n, np.bool_)
        gps_x, gps_y, encoder_x, encoder_y, sensed_heading = (np.empty(n) for _ in range(5))
        awake = every_row(active, n)
        _read_batch(
            k, float(t), *(argument(a, n) for a in (x, y, heading, ds, curvature)),
            state.travel, state.counts, state.next_fix, state.history, state.slip, self.streams.base,
            m.track, m.count_length, m.wheel_travel_sigma, m.gps_rate_hz, m.gps_sigma, m.gps_dropout,
            m.gps_outlier, m.gps_outlier_m, m.gps_invalid, m.encoder_sigma, self._encoder_fix,
            m.heading_sigma, self._heading, self._channels, awake,
            travel, counts, history, next_fix, odometry, gps_valid, gps_x, gps_y, encoder_x, encoder_y,
            sensed_heading,
        )  # fmt: skip
        state = replace(state, step=k, travel=travel, counts=counts, next_fix=next_fix, history=history)
        yaw_rate = None
        if self.has_gyro:
            state, yaw_rate = self._gyro_reading(state, t, ds * curvature / self.dt)
        return state, Readings(gps_valid, gps_x, gps_y, odometry[0], odometry[1], encoder_x, encoder_y,
                               sensed_heading, yaw_rate)  # fmt: skip

    def read_plain(self, state: SensorState, t: float, x, y, heading, ds, curvature, active=None):
        """:meth:`read` in numpy, one stage per call: the reference it is tested against."""
        m, k, rng = self.model, state.step + 1, self.streams
        n = self.ids.size
        # Wheels: eqs. (15)-(16) per step, slip, then whole counts of the cumulative travel.
        d_l, d_r = wheel_speeds_from_curvature(ds, curvature, m.track)
        travel = state.travel + np.stack([d_l, d_r], axis=1) * (1.0 + state.slip)
        reading = travel
        if self._any["wheel_travel_sigma"]:
            jitter_l, jitter_r = rng.normal_pair(k, _WHEELS)
            reading = travel + m.wheel_travel_sigma[:, None] * np.stack([jitter_l, jitter_r], axis=1)
        counts = np.floor(reading / m.count_length[:, None])
        odometry = (counts - state.counts) * m.count_length[:, None]

        # GPS: due fixes, from the position `latency` steps ago; noise drawn for those only.
        xy = np.stack([x, y], axis=1)
        if self.latency_steps:
            history = np.concatenate([state.history[:, 1:], xy[:, None, :]], axis=1)
        else:
            history = xy[:, None, :]
        due = t + 1e-9 >= state.next_fix
        # The next fix is the first of the receiver's clock after now: an agent that waited
        # off the road (its sensors idle) does not catch up on the fixes it missed.
        missed = np.floor(np.maximum(t + 1e-9 - state.next_fix, 0.0) * m.gps_rate_hz)
        next_fix = np.where(due, state.next_fix + (missed + 1.0) / m.gps_rate_hz, state.next_fix)
        idx = np.flatnonzero(due)
        if self._any["gps_dropout"] and idx.size:
            idx = idx[rng.uniform(k, _GPS_DROP, idx) >= m.gps_dropout[idx]]
        gps_valid = np.zeros(n, dtype=bool)
        gps_valid[idx] = True
        gx, gy = np.full(n, np.nan), np.full(n, np.nan)
        if idx.size:
            nx, ny = rng.normal_pair(k, _GPS_XY, idx)
            fx = history[idx, 0, 0] + m.gps_sigma[idx] * nx
            fy = history[idx, 0, 1] + m.gps_sigma[idx] * ny
            if self._any["gps_outlier"]:
                jump = np.where(rng.uniform(k, _GPS_OUT, idx) < m.gps_outlier[idx], m.gps_outlier_m[idx], 0.0)
                angle = 2 * np.pi * rng.uniform(k, _GPS_DIR, idx)
                fx, fy = fx + jump * np.cos(angle), fy + jump * np.sin(angle)
            if self._any["gps_invalid"]:
                fx = np.where(rng.uniform(k, _GPS_BAD, idx) < m.gps_invalid[idx], np.nan, fx)
            gx[idx], gy[idx] = fx, fy

        ex = ey = h = np.full(n, np.nan)
        if self._encoder_fix.any():
            nx, ny = rng.normal_pair(k, _ENC_XY)
            spread = np.where(self._encoder_fix, m.encoder_sigma, 0.0)
            ex = np.where(self._encoder_fix, x + spread * nx, np.nan)
            ey = np.where(self._encoder_fix, y + spread * ny, np.nan)
        if self._heading.any():
            nh, _ = rng.normal_pair(k, _HEADING)
            h = np.where(self._heading, heading + np.where(self._heading, m.heading_sigma, 0.0) * nh, np.nan)
        if active is not None:  # the idle agents read nothing and keep their state
            idle = ~np.asarray(active, bool)
            travel = np.where(idle[:, None], state.travel, travel)
            counts = np.where(idle[:, None], state.counts, counts)
            odometry = np.where(idle[:, None], 0.0, odometry)
            next_fix = np.where(idle, state.next_fix, next_fix)
            history = np.where(idle[:, None, None], state.history, history)
            gps_valid = gps_valid & ~idle
            gx, gy, ex, ey, h = (np.where(idle, np.nan, a) for a in (gx, gy, ex, ey, h))
        state = replace(state, step=k, travel=travel, counts=counts, next_fix=next_fix, history=history)
        yaw_rate = None
        if self.has_gyro:
            state, yaw_rate = self._gyro_reading(state, t, ds * curvature / self.dt)
        return state, Readings(gps_valid, gx, gy, odometry[:, 0], odometry[:, 1], ex, ey, h, yaw_rate)

    def _gyro_reading(self, state: SensorState, t: float, yaw_rate):
        """The gyro's reading of the mean yaw rate over the step ``latency`` steps ago, where
        one is due: the true rate, plus the agent's walking bias, plus white noise."""
        m, k, rng = self.model, state.step, self.streams
        walk, _ = rng.normal_pair(k, _GYRO_WALK)
        bias = state.gyro_bias + m.gyro_bias_walk * np.sqrt(self.dt) * walk
        history = np.concatenate([state.yaw_history[:, 1:], yaw_rate[:, None]], axis=1)
        due = self._gyro & (t + 1e-9 >= state.next_gyro)
        rate = np.where(self._gyro, m.gyro_rate_hz, 1.0)
        next_gyro = np.where(due, np.maximum(state.next_gyro + 1.0 / rate, t), state.next_gyro)
        noise, _ = rng.normal_pair(k, _GYRO)
        reading = np.where(due, history[:, 0] + bias + m.gyro_sigma * noise, np.nan)
        return replace(state, gyro_bias=bias, next_gyro=next_gyro, yaw_history=history), reading
