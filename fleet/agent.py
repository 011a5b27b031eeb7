"""The batched thesis follower: agent parameters, state and one step (thesis Appendix B).

Every array has a leading agent axis, so one truck and 100,000 agents run the same
code. :meth:`AgentBatch.step` reads as the thesis's loop, one named stage per call:

1. :meth:`~AgentBatch.control` (steps 4-15): where the agent believes it is on the path
   (steps 4-5, the exact projection carried in the state), its speed (steps 6-10: the
   thesis planner or the time-optimal profile, chosen once) and its steering (steps
   11-15: nominal, path and heading terms);
2. ``_move`` (step 16): the plant, the thesis point mass or the kinematic bicycle
   (chosen once), for the agents on the road;
3. ``tracking``: the true pose against the path;
4. ``_localize``: the sensors read the truth, the filter estimates it;
5. ``_measure`` and ``_arrive``: the metrics, and who reached the end and when.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass, fields, replace
from typing import NamedTuple

import numpy as np

from fleet import fused, rows, speed, steering, vehicle
from fleet.control_pass import _control_batch
from fleet.jit import argument, every_row
from fleet.localizer import LOCALIZERS, OdometryFilter, OdometryFilterState, ThesisFilter
from fleet.metrics import Metrics
from fleet.path import PackedPaths, Path, wrap_angle
from fleet.sensors import SensorModel, Sensors, SensorState

PLANNERS = ("time-optimal", "thesis")
PLANTS = ("bicycle", "point-mass")
FEEDFORWARDS = ("step-mean", "point", "off")
#: Batches up to this size step in one call (:mod:`fleet.fused`) even when their state is
#: not spent. Larger ones step faster by stages unless in place: at 1,000 and 100,000 agents
#: all on the road, one call into new arrays made 2.3 and 2.2 M agent-steps/s against 2.9
#: and 2.4 by stages (no sensors; 1.2 and 1.1 against 1.25 and 1.2 M with them), where in
#: place it is the faster; at 300 agents with sensors one call took 205 us, the stages 376.
ONE_CALL_MAX_AGENTS = 512
#: The sensors' arrays the step in one call gives back (:class:`fleet.fused.OnePass`), in order.
_SENSED = ("travel", "counts", "next_fix", "history")


@dataclass(frozen=True)
class Controller:
    """Choices shared by a batch (static, like a Brax ``System``).

    Attributes:
        dt: control period [s] (thesis: 0.1 in Appendix C, 0.05 in Table 3).
        planner: ``"time-optimal"`` (default) or ``"thesis"`` (eqs. 1-11).
        plant: ``"bicycle"`` (default) or ``"point-mass"`` (the thesis's turn model).
        feedforward: the nominal term's curvature. ``"step-mean"`` (default) is the
            path's mean curvature over the distance driven in the coming step, so a
            step that straddles a line-arc joint turns by the path's heading change;
            ``"point"`` is the thesis's curvature at the closest point (step 14);
            ``"off"`` drops the nominal term.
        delay_compensation: act on the error predicted half a step ahead. A command
            held for a step acts on average half a step late; with the thesis's lightly
            damped gains that delay alone destabilizes an exact-arc plant (Table 3 gains:
            spectral radius 1.09 at 8 m/s). The thesis's point mass hides it by turning
            before it moves (Appendix C). Off in the faithful mode.
        lateral_limit: cap the commanded curvature at ``amaxlat/v^2``. The profile
            drives curves at exactly ``amaxlat``, so any steering correction beyond it
            asks for grip the tyres do not have (§2.2 assumption 7). Off in the
            faithful mode.
        arrival_tolerance: an agent has arrived within this distance of the end [m].
    """

    dt: float = 0.05
    planner: str = "time-optimal"
    plant: str = "bicycle"
    feedforward: str = "step-mean"
    delay_compensation: bool = True
    lateral_limit: bool = True
    arrival_tolerance: float = 1e-3

    def __post_init__(self):
        for name, allowed in (("planner", PLANNERS), ("plant", PLANTS), ("feedforward", FEEDFORWARDS)):
            if getattr(self, name) not in allowed:
                raise ValueError(
                    f"controller {name}={getattr(self, name)!r} is unknown; choose one of {allowed}"
                )
        if not self.dt > 0:
            raise ValueError(f"controller dt={self.dt!r} s must be positive")

    @classmethod
    def thesis(cls, dt: float) -> Controller:
        """The thesis's own loop: bang-bang planner, point mass, nominal term at the closest point."""
        return cls(
            dt=dt,
            planner="thesis",
            plant="point-mass",
            feedforward="point",
            delay_compensation=False,
            lateral_limit=False,
        )


@dataclass(frozen=True)
class AgentParams:
    """Per-agent numbers, each an array of shape ``(N,)``.

    Attributes:
        vmax [m/s], amaxlat [m/s^2], amaxlon [m/s^2]: limits (Table 3).
        mass [kg], k_path [N/m], k_heading [N/rad]: steering law (§2.4).
        wheelbase [m], max_steer [rad], max_steer_rate [rad/s]: bicycle plant.
        min_steering_speed [m/s]: guard for ``F/(m*v^2)`` at rest.
        v_start, v_end [m/s]: route start and end speeds.
        friction_circle: the default planner shares braking and cornering grip.
        lateral_margin: share of ``amaxlat`` the default planner leaves unused in
            curves, so that steering corrections have grip to work with (default the
            vehicle preset's).
        speed_scale: the share of ``vmax``, ``amaxlat`` and ``amaxlon`` the planners drive
            at, in (0, 1] (1: the limits themselves). The limits stay the vehicle's: the
            metrics, the grip cap and the time-optimal bound use them unscaled, so a
            slower setting shows its cost.
        steer_rate_margin: share of ``max_steer_rate`` the default planner may use to
            follow the path's curvature on clothoids (the rest is the feedback terms');
            in (0, 1], default :data:`fleet.speed.DEFAULT_STEER_RATE_MARGIN`.
        curvature_bias: a disturbance the plant adds to every command [1/m], such
            as a steering trim error; the controller does not know it.
        error_bound: the allowed distance from the path [m]; steps beyond it count.
        design_speed: if positive, the speed ``v_d`` [m/s] the gains were designed at;
            the heading gain is then scheduled as ``Kheading*v/v_d``. The loop
            ``m s^2 + (Kheading/v) s + Kpath`` (§3.3) then keeps its damping at every
            speed, where a fixed gain designed at ``vmax`` is far too stiff in slow
            traffic. 0 (default) keeps the thesis's fixed gain.
    """

    vmax: np.ndarray
    amaxlat: np.ndarray
    amaxlon: np.ndarray
    mass: np.ndarray
    k_path: np.ndarray
    k_heading: np.ndarray
    wheelbase: np.ndarray
    max_steer: np.ndarray
    max_steer_rate: np.ndarray
    min_steering_speed: np.ndarray
    v_start: np.ndarray
    v_end: np.ndarray
    friction_circle: np.ndarray
    lateral_margin: np.ndarray
    speed_scale: np.ndarray
    steer_rate_margin: np.ndarray
    curvature_bias: np.ndarray
    error_bound: np.ndarray
    design_speed: np.ndarray

    @classmethod
    def broadcast(
        cls,
        n: int,
        *,
        k_path,
        k_heading,
        vmax=None,
        amaxlat=None,
        amaxlon=None,
        vehicle_preset: vehicle.VehiclePreset | str = "rc10t3",
        mass=None,
        min_steering_speed=steering.DEFAULT_MIN_STEERING_SPEED,
        v_start=0.0,
        v_end=0.0,
        friction_circle=False,
        lateral_margin=None,
        speed_scale=1.0,
        steer_rate_margin=speed.DEFAULT_STEER_RATE_MARGIN,
        curvature_bias=0.0,
        error_bound=np.inf,
        design_speed=0.0,
        **overrides,
    ) -> AgentParams:
        """Parameters for ``n`` agents from scalars or ``(n,)`` arrays, with a vehicle preset;
        the limits and the vehicle's numbers not given are the preset's."""
        car = _preset(vehicle_preset)
        values = dict(
            vmax=car.vmax if vmax is None else vmax,
            amaxlat=car.amaxlat if amaxlat is None else amaxlat,
            amaxlon=car.amaxlon if amaxlon is None else amaxlon,
            mass=car.mass if mass is None else mass,
            k_path=k_path,
            k_heading=k_heading,
            wheelbase=car.wheelbase,
            max_steer=car.max_steer,
            max_steer_rate=car.max_steer_rate,
            min_steering_speed=min_steering_speed,
            v_start=v_start,
            v_end=v_end,
            friction_circle=friction_circle,
            lateral_margin=car.lateral_margin if lateral_margin is None else lateral_margin,
            speed_scale=speed_scale,
            steer_rate_margin=steer_rate_margin,
            curvature_bias=curvature_bias,
            error_bound=error_bound,
            design_speed=design_speed,
        )
        unknown = set(overrides) - {f.name for f in fields(cls)}
        if unknown:
            raise ValueError(
                f"unknown agent parameters {sorted(unknown)}; known: {[f.name for f in fields(cls)]}"
            )
        values.update(overrides)
        out = {f.name: _agent_array(f.name, values[f.name], n) for f in fields(cls)}
        _check_ranges(out)
        return cls(**out)

    @classmethod
    def designed(
        cls,
        n: int,
        Mp: float,
        ts: float,
        *,
        vehicle_preset: vehicle.VehiclePreset | str = "rc10t3",
        design_speed: float | None = None,
        scheduled: bool = True,
        **values,
    ) -> AgentParams:
        """:meth:`broadcast` with gains designed from an allowed fractional overshoot ``Mp``
        and a 1 % settling time ``ts`` [s] (§3.3, :func:`fleet.steering.design_gains`) at
        ``design_speed`` [m/s] (default ``vmax``, itself by default the preset's), then
        ``scheduled`` with speed (see ``design_speed`` in the class's attributes)."""
        car = _preset(vehicle_preset)
        if design_speed is None and np.ndim(values.get("vmax", car.vmax)):
            raise ValueError("agents with their own vmax need one design_speed for their gains")
        speed = float(values.get("vmax", car.vmax) if design_speed is None else design_speed)
        mass = values.get("mass") or car.mass
        k_path, k_heading = steering.design_gains(Mp, ts, mass, speed)
        return cls.broadcast(
            n,
            k_path=k_path,
            k_heading=k_heading,
            vehicle_preset=car,
            design_speed=speed if scheduled else 0.0,
            **values,
        )


def _agent_array(name: str, value, n: int) -> np.ndarray:
    """One parameter as an ``(n,)`` array; finite but for ``error_bound`` (inf: none)."""
    dtype = bool if name == "friction_circle" else float
    arr = np.broadcast_to(np.asarray(value, dtype=dtype), (n,)).copy()
    if dtype is float and name != "error_bound" and not np.all(np.isfinite(arr)):
        raise ValueError(f"agent parameter {name} has non-finite values; give finite numbers")
    return arr


def _check_ranges(p: dict) -> None:
    """Limits and the vehicle's sizes positive, the shares in their ranges."""
    for name in ("vmax", "amaxlat", "amaxlon", "mass", "wheelbase", "max_steer", "max_steer_rate"):
        if np.any(p[name] <= 0):
            bad = p[name][p[name] <= 0][0]
            raise ValueError(f"agent parameter {name}={bad!r} must be positive")
    if np.any((p["lateral_margin"] < 0) | (p["lateral_margin"] >= 1)):
        raise ValueError("agent parameter lateral_margin must lie in [0, 1)")
    for name in ("steer_rate_margin", "speed_scale"):
        if np.any((p[name] <= 0) | (p[name] > 1)):
            raise ValueError(f"agent parameter {name} must lie in (0, 1]")


def _preset(vehicle_preset: vehicle.VehiclePreset | str) -> vehicle.VehiclePreset:
    return vehicle.preset(vehicle_preset) if isinstance(vehicle_preset, str) else vehicle_preset


@dataclass(frozen=True)
class Tracking:
    """Where a pose is relative to its path: global segment, station [m], signed
    cross-track error [m] (positive left) and heading error [rad]."""

    seg: np.ndarray
    s: np.ndarray
    e: np.ndarray
    heading_error: np.ndarray


@dataclass(frozen=True)
class AgentState:
    """State of every agent, arrays of shape ``(N,)``; ``t`` is the batch clock [s].

    Attributes:
        x, y [m], heading [rad], v [m/s], steer [rad]: the true vehicle state.
        curvature [1/m]: the curvature driven in the last step.
        truth: the true pose against the path (metrics use it).
        nav: the estimated pose against the path (the controller steers on it);
            the truth itself when the batch has no localizer.
        arrived: reached the end; arrival_time [s] (NaN until then), interpolated
            within the step.
        sensors, localizer: their states, or ``None``.
    """

    t: float
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    v: np.ndarray
    steer: np.ndarray
    curvature: np.ndarray
    truth: Tracking
    nav: Tracking
    arrived: np.ndarray
    arrival_time: np.ndarray
    metrics: Metrics
    sensors: SensorState | None = None
    localizer: object | None = None

    @property
    def n(self) -> int:
        return self.x.size

    # The truth's tracking, by the names traces and metrics use.
    @property
    def s(self) -> np.ndarray:
        return self.truth.s

    @property
    def e(self) -> np.ndarray:
        return self.truth.e


@dataclass(frozen=True)
class Command:
    """What the control law asks of each agent for one period.

    Attributes:
        v: speed at the end of the period [m/s]; ds: distance to drive [m];
        moving_time: the part of the period spent moving [s]; curvature: the
        commanded curvature ``F/(m*v^2)`` [1/m].
    """

    v: np.ndarray
    ds: np.ndarray
    moving_time: np.ndarray
    curvature: np.ndarray


@dataclass(frozen=True)
class StepInfo:
    """What the step decided, for traces: acceleration, commanded and driven curvature."""

    accel: np.ndarray
    curvature_cmd: np.ndarray
    curvature: np.ndarray
    lateral_accel: np.ndarray


class Motion(NamedTuple):
    """What the plant did in one step (Appendix B step 16), per agent: the new pose, wheel
    angle and driven curvature, end speed ``v`` [m/s] and distance ``ds`` [m]; ``accel``
    [m/s^2] and ``v_peak`` [m/s] are the step's, as the metrics count them."""

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    steer: np.ndarray
    curvature: np.ndarray
    v: np.ndarray
    ds: np.ndarray
    accel: np.ndarray
    v_peak: np.ndarray


class Localized(NamedTuple):
    """The step's sensing: the estimated pose against the path, the estimate's position,
    its error [m], and the sensor and filter states (the truth and ``None`` without)."""

    nav: Tracking
    x: np.ndarray
    y: np.ndarray
    error: np.ndarray
    sensors: SensorState | None
    localizer: object | None


class AgentBatch:
    """N agents, each on one of ``paths``, running the thesis follower together.

    Agents that share a path share its geometry; agents that share a path and
    limits share one speed profile. The planner and the plant are chosen once, here.
    """

    def __init__(
        self,
        paths: Sequence[Path],
        path_of_agent,
        params: AgentParams,
        controller: Controller,
        sensors: SensorModel | None = None,
        localizer: str | None = None,
        agent_ids=None,
    ):
        """``sensors`` and ``localizer`` (``"thesis"`` or ``"default"``) come together;
        ``agent_ids`` name each agent's noise stream (default ``0..N-1``)."""
        self.paths = list(paths)
        self.packed = PackedPaths(self.paths)
        self.path_of_agent = _path_indices(path_of_agent, params.vmax.size, len(self.paths))
        self.params, self.controller = params, controller
        thesis = controller.planner == "thesis"
        # The planners drive at the speed scale's share of the limits; the default profile
        # also keeps a lateral margin below amaxlat (the thesis planner has none).
        margin = 0.0 if thesis else params.lateral_margin
        scale = params.speed_scale
        self.planned_vmax, self.planned_amaxlon = params.vmax * scale, params.amaxlon * scale
        self.planned_amaxlat = params.amaxlat * scale * (1.0 - margin)
        # The default planner keeps the bicycle's wheel within its share of the steering rate.
        rate_share = params.steer_rate_margin if controller.plant == "bicycle" and not thesis else None
        self.profiles = self._profiles(
            self.planned_vmax, self.planned_amaxlat, self.planned_amaxlon, rate_share
        )
        self.end_station = self.packed.path_length[self.path_of_agent]
        self.last_seg = self.packed.last[self.path_of_agent]
        # Gain scheduling (designed gains only): below this speed the steering angle, not
        # the grip, bounds the curvature (see steering.scheduled_gains).
        self.scheduled = bool(np.any(params.design_speed > 0))
        self.knee_speed = np.sqrt(params.amaxlat * params.wheelbase / np.tan(params.max_steer))
        self.sensors, self.localizer = _localization(sensors, localizer, agent_ids, self.n, controller)
        self._choose_stages()

    def _choose_stages(self) -> None:
        """The planner, the plant, the control law's flags (uncapped, capped) and the step in
        one call where the batch has it (:func:`fleet.fused.for_batch`), chosen once."""
        c = self.controller
        thesis = c.planner == "thesis"
        self.speed_command = self._thesis_speed if thesis else self._profile_speed
        self._drive = self._point_mass if c.plant == "point-mass" else self._bicycle
        self._control_flags = tuple(
            np.array([thesis, FEEDFORWARDS.index(c.feedforward), c.delay_compensation, c.lateral_limit,
                      self.scheduled, capped], np.int64)
            for capped in (False, True)
        )  # fmt: skip
        self._one_pass = fused.for_batch(self)

    #: The per-agent arrays a batch holds besides its params, profiles, sensors and filter.
    _PER_AGENT = ("path_of_agent", "planned_vmax", "planned_amaxlon", "planned_amaxlat", "end_station",
                  "last_seg", "knee_speed")  # fmt: skip

    def subset(self, idx) -> AgentBatch:
        """The batch of agents ``idx`` only, sharing this one's paths, profile tables and
        choices (gain scheduling, channels): the agents on the road step alone in it, on
        their rows of the state (:mod:`fleet.rows`), exactly as in the whole batch."""
        idx = np.asarray(idx, dtype=np.int64)
        out = copy.copy(self)
        for name in self._PER_AGENT:
            setattr(out, name, getattr(self, name)[idx])
        out.params = rows.take(self.params, idx, self.n)
        out.profiles = self.profiles.subset(idx)
        if self.localizer is not None:
            out.sensors = self.sensors.subset(idx)
            out.localizer = self.localizer.subset(idx, out.sensors.model)
        out._choose_stages()
        return out

    @property
    def n(self) -> int:
        return self.path_of_agent.size

    def _profiles(self, vmax, amaxlat, amaxlon, steer_rate_share) -> speed.SpeedProfiles:
        """Speed profiles under these limits; with ``steer_rate_share`` (``(N,)`` or ``None``)
        the bicycle's wheel keeps within that share of ``max_steer_rate``."""
        p = self.params
        rate = None if steer_rate_share is None else p.max_steer_rate * steer_rate_share
        return speed.SpeedProfiles(
            self.paths, self.packed, self.path_of_agent, vmax, amaxlat, amaxlon,
            p.v_start, p.v_end, p.friction_circle, rate, p.wheelbase if rate is not None else None,
        )  # fmt: skip

    def time_optimal(self) -> np.ndarray:
        """Each agent's time-optimal traversal time [s] under its full limits (no margins):
        ``vmax``, ``amaxlat``, ``amaxlon`` and, on the bicycle, its whole steering rate."""
        p = self.params
        whole_rate = 1.0 if self.controller.plant == "bicycle" else None
        return self._profiles(p.vmax, p.amaxlat, p.amaxlon, whole_rate).time_of_agent

    def initial_state(self, lateral_offset=0.0, heading_offset=0.0, speed=None, station=0.0,
                      agents=None) -> AgentState:  # fmt: skip
        """Agents at ``station`` [m] along their paths (default the start), optionally
        displaced left by ``lateral_offset`` [m]; with ``agents`` (indices), the state of
        those agents only (as they start afresh when they depart)."""
        rows = slice(None) if agents is None else np.asarray(agents, dtype=np.int64)
        n = self.n if agents is None else rows.size
        station = np.clip(np.broadcast_to(np.asarray(station, float), (n,)), 0.0, self.end_station[rows])
        first = self.packed.locate(self.packed.first[self.path_of_agent[rows]], station)
        x0, y0, h0 = self.packed.pose(first, station)
        x = x0 - np.sin(h0) * lateral_offset
        y = y0 + np.cos(h0) * lateral_offset
        heading = h0 + heading_offset
        v = (
            self.params.v_start[rows].copy()
            if speed is None
            else np.broadcast_to(np.asarray(speed, float), (n,)).copy()
        )
        truth = self.tracking(first, x, y, heading)
        sensor_state = loc_state = None
        if self.localizer is not None:
            sensor_state = self.sensors.initial_state(x, y, agents)
            # The start pose is known, as the thesis's model starts on it (and the speed, for
            # the default filter, which has it as a state).
            if isinstance(self.localizer, OdometryFilter):
                loc_state = self.localizer.initial_state(x, y, heading, v=v, agents=agents)
            else:
                loc_state = self.localizer.initial_state(x, y, heading)
        return AgentState(
            t=0.0,
            x=x,
            y=y,
            heading=heading,
            v=v,
            steer=np.zeros(n),
            curvature=np.zeros(n),
            truth=truth,
            nav=truth,
            arrived=np.zeros(n, dtype=bool),
            arrival_time=np.full(n, np.nan),
            metrics=Metrics.zeros(n),
            sensors=sensor_state,
            localizer=loc_state,
        )

    def tracking(self, seg, x, y, heading, active=None, previous: Tracking | None = None) -> Tracking:
        """Project poses onto the agents' paths, searching from ``seg``; with ``active``,
        the others keep their ``previous`` tracking (they have not moved) and do no work."""
        kept = (None, None) if active is None else (previous.s, previous.e)
        return Tracking(*self.packed.track_pose(seg, x, y, heading, active, *kept))

    # -- the control law's stages (Appendix B steps 4-15) ------------------------------------

    def _segment_top_speed(self, seg):
        """The thesis planner's segment top speed (§2.3); a clothoid counts at its tightest."""
        packed = self.packed
        end = packed.s0[seg] + packed.length[seg]
        tightest = np.maximum(np.abs(packed.curvature[seg]), np.abs(packed.curvature_at(seg, end)))
        return speed.segment_top_speed(tightest, self.planned_vmax, self.planned_amaxlat)

    def _thesis_speed(self, nav: Tracking, v, active=None):
        """The thesis planner's end speed [m/s], distance [m] and moving time [s] (steps 6-10);
        NaN for agents not ``active`` (:meth:`_profile_speed`)."""
        dt = self.controller.dt
        seg = nav.seg
        d3 = self.packed.s0[seg] + self.packed.length[seg] - nav.s
        v1 = self._segment_top_speed(seg)
        nxt = np.minimum(seg + 1, self.last_seg)
        v3 = np.where(seg < self.last_seg, self._segment_top_speed(nxt), 0.0)
        a = self.planned_amaxlon
        u = speed.thesis_command(v, d3, v1, v3, a)
        # The thesis lets the speed go negative; it is held at zero here.
        v_new = np.maximum(v + a * u * dt, 0.0)
        plan = v_new, v_new * dt, np.full(self.n, dt)  # Appendix C: ds = velocity*dt after the update
        return plan if active is None else tuple(np.where(active, p, np.nan) for p in plan)

    def _profile_speed(self, nav: Tracking, v, active=None):
        """The time-optimal profile's end speed, distance and moving time (the default), in
        one compiled pass (:func:`speed.track_profile_batch`). Agents not ``active`` (a
        mask; default all) do no work (issue 23 item 1): their plan is NaN."""
        return speed.track_profile_batch(
            v, nav.s, nav.seg, self.controller.dt, self.planned_amaxlon, self.packed, self.profiles, active
        )

    def _cap_speed(self, v, command, speed_cap, cap_brake):
        """The speed command ``(v_new, ds, moving_time)`` under ``speed_cap``, met as closely
        as braking at ``cap_brake`` (default ``amaxlon``) allows."""
        v_new, ds, moving_time = command
        dt = self.controller.dt
        brake = self.params.amaxlon if cap_brake is None else cap_brake
        floor = np.maximum(v - brake * dt, 0.0)
        capped = np.maximum(np.minimum(v_new, speed_cap), floor)
        limited = capped < v_new
        v_new = np.where(limited, capped, v_new)
        ds = np.where(limited, 0.5 * (v + v_new) * dt, ds)
        return v_new, ds, np.where(limited, dt, moving_time)

    def feedforward_curvature(self, nav: Tracking, ds):
        """The nominal term's path curvature [1/m] (step 14), per :class:`Controller`."""
        mode = self.controller.feedforward
        if mode == "off":
            return np.zeros(self.n)
        here = self.packed.curvature_at(nav.seg, nav.s)
        if mode == "point":
            return here
        ahead = np.minimum(nav.s + ds, self.end_station)
        seg = self.packed.locate(nav.seg, ahead)
        turn = wrap_angle(self.packed.heading(seg, ahead) - self.packed.heading(nav.seg, nav.s))
        span = ahead - nav.s
        return np.where(span > 1e-9, turn / np.where(span > 1e-9, span, 1.0), here)

    def tracking_errors(self, nav: Tracking, curvature, ds):
        """Cross-track and heading errors the steering law acts on [m, rad].

        With delay compensation, they are predicted half a step ahead in the path's
        frame, driving the last ``curvature``: ``e' = sin(psi)``, ``psi' = kappa - rho``.
        """
        if not self.controller.delay_compensation:
            return nav.e, nav.heading_error
        half = 0.5 * ds
        rel = curvature - self.packed.curvature_at(nav.seg, nav.s)
        e = nav.e + half * np.sin(nav.heading_error) + 0.5 * half * half * rel * np.cos(nav.heading_error)
        return e, nav.heading_error + half * rel

    def steering_curvature(self, v, v_new, v_steer, rho, e, heading_error):
        """The commanded curvature ``F/(m*v^2)`` [1/m] (steps 11-15) at steering speed
        ``v_steer``, with the path term's reach and the grip cap of :class:`Controller`."""
        p, c = self.params, self.controller
        if c.lateral_limit:
            # The path term may use at most half the grip, so the heading term always
            # keeps authority to damp the return: without it, a large error saturates the
            # steering and the vehicle overshoots, further the faster it goes.
            reach = 0.5 * p.mass * p.amaxlat / p.k_path
            e = np.clip(e, -reach, reach)
        k_path, k_heading = p.k_path, p.k_heading
        if self.scheduled:
            v_gain = np.maximum(v_steer, p.min_steering_speed)
            k_path, k_heading = steering.scheduled_gains(
                p.k_path, p.k_heading, v_gain, p.design_speed, self.knee_speed
            )
        force = steering.steering_force(p.mass, v_steer, rho, e, heading_error, k_path, k_heading)
        curvature_cmd = steering.commanded_curvature(force, p.mass, v_steer, p.min_steering_speed)
        if c.lateral_limit:
            grip = p.amaxlat / np.maximum(np.maximum(v, v_new), p.min_steering_speed) ** 2
            curvature_cmd = np.clip(curvature_cmd, -grip, grip)
        return curvature_cmd

    def control(
        self, nav: Tracking, v, curvature, speed_cap=None, cap_brake=None, planned=None, active=None
    ) -> Command:
        """The control law alone (Appendix B steps 4-15) on the estimated tracking ``nav``,
        speed ``v`` [m/s] and last driven ``curvature`` [1/m]: speed and steering commands.

        This is what the truck runs (``fleet.hardware``); :meth:`step` adds the plant.
        ``speed_cap`` [m/s] (optional) caps each agent's end-of-step speed, for gaps
        and signals; a cap below what braking at ``cap_brake`` [m/s^2] (default
        ``amaxlon``) can reach is met as closely as that allows. Traffic gives its
        vehicles' emergency deceleration: the car brakes as hard as the car it is.
        ``planned`` is :meth:`speed_command` of these ``nav`` and ``v`` if the caller
        has it already (the coupled loop asks SUMO for it first; only the ``active``
        rows are read). Agents not ``active`` (a mask; default all) do no work: they are
        held, at speed ``v``, no distance and their last ``curvature``.
        """
        v_new, ds, moving_time = self.speed_command(nav, v, active) if planned is None else planned
        n, p, c, packed = self.n, self.params, self.controller, self.packed
        out = [np.empty(n) for _ in range(4)]
        cap, brake, flags = self._cap_arguments(speed_cap, cap_brake)
        _control_batch(
            *(argument(a, n) for a in (v_new, ds, moving_time, v, curvature, cap, brake)),
            argument(nav.seg, n, np.int64), *(argument(a, n) for a in (nav.s, nav.e, nav.heading_error)),
            p.mass, p.amaxlat, p.k_path, p.k_heading, p.min_steering_speed, p.design_speed, self.knee_speed,
            self.end_station, packed.s0, packed.length, packed.path_of, packed.first, packed.last, packed.h0,
            packed.curvature, packed.sharpness, float(c.dt), flags,
            every_row(active, n), *out,
        )  # fmt: skip
        return Command(*out)

    def _cap_arguments(self, speed_cap, cap_brake):
        """The compiled control law's cap, braking and flags for :meth:`control`'s
        ``speed_cap`` and ``cap_brake`` (none: no cap; braking at ``amaxlon``)."""
        cap = np.inf if speed_cap is None else speed_cap
        brake = self.params.amaxlon if cap_brake is None else cap_brake
        return cap, brake, self._control_flags[speed_cap is not None]

    def control_plain(self, nav: Tracking, v, curvature, speed_cap=None, cap_brake=None,
                      planned=None) -> Command:  # fmt: skip
        """:meth:`control` in numpy, one stage per call (``_control_batch`` compiles them
        into one pass): the reference it is tested against."""
        command = self.speed_command(nav, v) if planned is None else planned
        if speed_cap is not None:
            command = self._cap_speed(v, command, speed_cap, cap_brake)
        v_new, ds, moving_time = command
        v_steer = v_new if self.controller.planner == "thesis" else ds / moving_time
        rho = self.feedforward_curvature(nav, ds)
        e, heading_error = self.tracking_errors(nav, curvature, ds)
        curvature_cmd = self.steering_curvature(v, v_new, v_steer, rho, e, heading_error)
        return Command(v_new, ds, moving_time, curvature_cmd)

    # -- the plant and what follows it (step 16 on) --------------------------------------------

    def _point_mass(self, state: AgentState, curvature, ds, active):
        x, y, heading = vehicle.point_mass_step(state.x, state.y, state.heading, curvature, ds)
        moved = (x, y, heading, curvature)
        kept = (state.x, state.y, state.heading, state.curvature)
        x, y, heading, curvature = (np.where(active, new, old) for new, old in zip(moved, kept))
        return x, y, heading, state.steer, curvature

    def _bicycle(self, state: AgentState, curvature, ds, active):
        p = self.params
        return vehicle.bicycle_step_batch(
            state.x, state.y, state.heading, state.steer, curvature, ds, active,
            self.controller.dt, p.wheelbase, p.max_steer, p.max_steer_rate, state.curvature,
        )  # fmt: skip

    def _move(self, state: AgentState, cmd: Command, active) -> Motion:
        """The plant drives the command plus the unknown bias; agents not ``active`` stay."""
        x, y, heading, steer, curvature = self._drive(
            state, cmd.curvature + self.params.curvature_bias, cmd.ds, active
        )
        return Motion(
            x,
            y,
            heading,
            steer,
            curvature,
            np.where(active, cmd.v, 0.0),
            np.where(active, cmd.ds, 0.0),
            (cmd.v - state.v) / cmd.moving_time,
            np.maximum(state.v, cmd.v),
        )

    def _localize(self, state: AgentState, moved: Motion, cmd: Command, truth: Tracking, active) -> Localized:
        """Sensors read the new truth and the filter estimates it (for the ``active``
        agents; the others' estimates are of no use until they depart afresh); without
        them the agent knows the truth."""
        if self.localizer is None:
            return Localized(truth, moved.x, moved.y, np.zeros(self.n), None, None)
        t = state.t + self.controller.dt
        sensor_state, readings = self.sensors.read(
            state.sensors, t, moved.x, moved.y, moved.heading, moved.ds, moved.curvature, active
        )
        # The curvature sent through the (rate-limited) servo is known to the
        # controller; the plant's unknown bias is not in it.
        servo_curvature = moved.curvature - self.params.curvature_bias
        model_curvature = servo_curvature if self.localizer.uses_servo_curvature else cmd.curvature
        loc_state = self.localizer.step(state.localizer, readings, model_curvature, moved.ds, active)
        est = loc_state.estimate
        nav = self.tracking(state.nav.seg, est.x, est.y, est.heading, active, state.nav)
        error = np.hypot(est.x - moved.x, est.y - moved.y)
        return Localized(nav, est.x, est.y, error, sensor_state, loc_state)

    def _measure(self, state: AgentState, active, moved: Motion, truth: Tracking, sensed: Localized):
        p = self.params
        lateral_accel = moved.v_peak**2 * np.abs(moved.curvature)
        metrics = state.metrics.update(
            active, truth.e, moved.v_peak, lateral_accel, np.abs(moved.accel),
            p.vmax, p.amaxlat, p.amaxlon, sensed.error, p.error_bound, moved.ds,
        )  # fmt: skip
        return metrics, lateral_accel

    def _arrive(self, state: AgentState, active, moved: Motion, cmd: Command, sensed: Localized,
                s_before=None):  # fmt: skip
        """Who reached the end this step, where the agent believes it is, and when
        (within the step); past the end the projection clamps, so the end tangent measures.
        ``s_before``: the estimated stations before the step (default ``state``'s)."""
        s = sensed.nav.s
        reached = active & (s >= self.end_station - self.controller.arrival_tolerance)
        if not reached.any():
            return reached, state.arrival_time
        ex, ey, eh = self.packed.pose(self.last_seg, self.end_station)
        beyond = (sensed.x - ex) * np.cos(eh) + (sensed.y - ey) * np.sin(eh)
        reach = np.where(beyond > 0, self.end_station + beyond, s)
        goal = np.minimum(reach, self.end_station)
        s_before = state.nav.s if s_before is None else s_before
        crossing = _crossing_time(s_before, reach, goal, state.v, moved.accel, cmd.moving_time)
        return reached, np.where(reached, state.t + crossing, state.arrival_time)

    def step(
        self, state: AgentState, active=None, speed_cap=None, cap_brake=None, planned=None,
        spent: bool = False,
    ) -> tuple[AgentState, StepInfo]:  # fmt: skip
        """Advance every agent by one control period: :meth:`control`, then the plant.

        ``active`` (optional mask) holds back agents that have not departed; ``planned``
        as in :meth:`control`. The stages of :meth:`step_by_stages` in one compiled call
        where the batch has it (:mod:`fleet.fused`), with the same result to the bit; with
        ``spent`` (the caller has no further use for ``state``) that call writes the new
        state into ``state``'s arrays, and an idle agent costs no copy. A batch of more than
        :data:`ONE_CALL_MAX_AGENTS` that is not spent steps by stages.
        """
        if self._one_pass is None or not (spent or self.n <= ONE_CALL_MAX_AGENTS):
            return self.step_by_stages(state, active, speed_cap, cap_brake, planned)
        active = ~state.arrived if active is None else active & ~state.arrived
        planned = self.speed_command(state.nav, state.v, active) if planned is None else planned
        cap, brake, flags = self._cap_arguments(speed_cap, cap_brake)
        s_before = state.nav.s.copy() if spent else state.nav.s  # for an arrival's time
        out = self._one_pass.step(state, active, planned, cap, brake, flags, spent)
        cmd = Command(out.v_cmd, out.ds_cmd, out.moving_time, out.curvature_cmd)
        moved = Motion(*out[:9])
        truth = Tracking(*out.truth)
        sensors = localizer = None
        if self.localizer is not None:
            sensors = replace(state.sensors, step=state.sensors.step + 1, **dict(zip(_SENSED, out.sensors)))
            localizer = OdometryFilterState(*out.filter)
        nav = truth if self.localizer is None else Tracking(*out.nav)
        sensed = Localized(nav, out.estimate_x, out.estimate_y, out.error, sensors, localizer)
        metrics = Metrics(out.floats, out.counts, state.metrics.histogram)
        reached, arrival_time = self._arrive(state, active, moved, cmd, sensed, s_before)
        new_state = self._next_state(state, moved, truth, sensed, metrics, reached, arrival_time)
        return new_state, StepInfo(moved.accel, cmd.curvature, moved.curvature, out.lateral_accel)

    def step_by_stages(
        self, state: AgentState, active=None, speed_cap=None, cap_brake=None, planned=None
    ) -> tuple[AgentState, StepInfo]:
        """:meth:`step` as a recipe of stages, each its own compiled pass: the reference
        for the step in one call, and the step of a batch that has none."""
        active = ~state.arrived if active is None else active & ~state.arrived
        cmd = self.control(state.nav, state.v, state.curvature, speed_cap, cap_brake, planned, active)
        moved = self._move(state, cmd, active)
        truth = self.tracking(state.truth.seg, moved.x, moved.y, moved.heading, active, state.truth)
        sensed = self._localize(state, moved, cmd, truth, active)
        metrics, lateral_accel = self._measure(state, active, moved, truth, sensed)
        reached, arrival_time = self._arrive(state, active, moved, cmd, sensed)
        new_state = self._next_state(state, moved, truth, sensed, metrics, reached, arrival_time)
        return new_state, StepInfo(moved.accel, cmd.curvature, moved.curvature, lateral_accel)

    def _next_state(self, state: AgentState, moved: Motion, truth: Tracking, sensed: Localized, metrics,
                    reached, arrival_time) -> AgentState:  # fmt: skip
        """The state after a step: its motion, trackings, sensors, filter and metrics, with
        the agents that ``reached`` the end parked there."""
        return AgentState(
            t=state.t + self.controller.dt,
            x=moved.x,
            y=moved.y,
            heading=moved.heading,
            v=np.where(reached, 0.0, moved.v),  # an arrived agent is parked
            steer=moved.steer,
            curvature=moved.curvature,
            truth=truth,
            nav=sensed.nav,
            arrived=state.arrived | reached,
            arrival_time=arrival_time,
            metrics=metrics,
            sensors=sensed.sensors,
            localizer=sensed.localizer,
        )


def _path_indices(path_of_agent, n_agents: int, n_paths: int) -> np.ndarray:
    """Each agent's path index, checked against the agents and the paths."""
    index = np.asarray(path_of_agent, dtype=np.int64)
    if index.shape != (n_agents,):
        raise ValueError(
            f"path_of_agent has shape {index.shape} but params are for "
            f"{n_agents} agents; give one path index per agent"
        )
    if index.size and (index.min() < 0 or index.max() >= n_paths):
        raise ValueError(f"path_of_agent must index the {n_paths} paths given")
    return index


def _localization(model: SensorModel | None, localizer: str | None, agent_ids, n: int, controller):
    """The batch's sensors and filter (``localizer`` by name), or ``(None, None)``."""
    if (model is None) != (localizer is None):
        raise ValueError("give sensors and a localizer together, or neither")
    if localizer is None:
        return None, None
    if localizer not in LOCALIZERS:
        raise ValueError(f"localizer {localizer!r} is unknown; choose one of {sorted(LOCALIZERS)}")
    ids = np.arange(n) if agent_ids is None else np.asarray(agent_ids)
    sensors = Sensors(model, ids, controller.dt)
    if localizer == "thesis":
        return sensors, ThesisFilter(sensors.model, controller.dt)
    return sensors, OdometryFilter(sensors.model, controller.dt, sensors.latency_steps)


def _crossing_time(s_old, s_new, goal, v_old, accel, moving_time):
    """Time into the step [s] at which the station reached ``goal``.

    The step drives ``v_old*tau + accel*tau^2/2`` for ``tau <= moving_time``; the
    share of that distance needed is the share of the projected station change.
    """
    need = np.clip((goal - s_old) / np.where(s_new > s_old, s_new - s_old, 1.0), 0.0, 1.0)
    distance = need * (v_old * moving_time + 0.5 * accel * moving_time**2)
    a, b = 0.5 * accel, v_old
    disc = np.sqrt(np.maximum(b * b + 4.0 * a * distance, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = np.where(np.abs(a) > 1e-12, (disc - b) / (2.0 * a), distance / np.where(b > 0, b, 1.0))
    return np.clip(np.nan_to_num(tau, nan=moving_time), 0.0, moving_time)


@dataclass(frozen=True)
class Trace:
    """Per-step records of chosen agents, from :func:`simulate` or :meth:`Fleet.run
    <fleet.fleet.Fleet.run>` with ``trace_agents``: ``agents`` their indices ``(k,)``,
    ``t`` the batch clock ``(steps,)`` [s], the rest ``(steps, k)``: the true pose and
    speed, the truth's station and cross-track error, whether on the road and (a fleet's)
    the route stretch, else ``None``."""

    agents: np.ndarray
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    v: np.ndarray
    s: np.ndarray
    e: np.ndarray
    on_road: np.ndarray
    stretch: np.ndarray | None = None


class TraceRecorder:
    """Collects a :class:`Trace` of ``agents`` (indices, or ``None``: records nothing)."""

    def __init__(self, agents):
        self.idx = None if agents is None else np.asarray(agents, dtype=np.int64)
        self.rows = []

    def add(self, state: AgentState, on_road, stretch=None) -> None:
        if self.idx is None:
            return
        i = self.idx
        pose = (state.x[i], state.y[i], state.heading[i], state.v[i], state.truth.s[i], state.truth.e[i])
        self.rows.append((state.t, *pose, on_road[i], None if stretch is None else stretch[i]))

    def trace(self) -> Trace | None:
        if not self.rows:
            return None
        *columns, stretch = zip(*self.rows)
        return Trace(
            self.idx, *(np.asarray(c) for c in columns), None if stretch[0] is None else np.asarray(stretch)
        )


def simulate(batch: AgentBatch, state: AgentState, max_time: float, trace_agents=None):
    """Step until every agent has arrived or ``max_time`` [s] has passed.

    Returns ``(state, trace)``; ``trace`` holds the agents in ``trace_agents``
    (indices) from the initial state on, or is ``None``.
    """
    recorder = TraceRecorder(trace_agents)
    recorder.add(state, ~state.arrived)
    n_steps = int(np.ceil(max_time / batch.controller.dt - 1e-9))
    for _ in range(n_steps):
        if state.arrived.all():
            break
        state, _ = batch.step(state)
        recorder.add(state, ~state.arrived)
    return state, recorder.trace()


__all__ = [
    "AgentBatch",
    "AgentParams",
    "AgentState",
    "Controller",
    "StepInfo",
    "Trace",
    "TraceRecorder",
    "simulate",
]
