"""Localizers: the thesis's error-state filter and the default odometry EKF (thesis §4.3).

Both are batched over agents and fed by :class:`fleet.sensors.Readings`.

* :class:`ThesisFilter` is §4.3 exactly: the state is the error of the model-predicted
  position, ``Phi = I``, ``Q = 0``, ``H`` stacks the GPS and the encoder position,
  ``R = diag(r_gps, r_gps, r_enc, r_enc)``, ``x0 = 0``, ``P0 = 0.1*I`` (eqs. 32-41).
  The model is the thesis's point mass driven by the commanded steering
  (Appendix B step 16). Because ``P0`` is isotropic and both measurements observe
  x and y alike, ``P`` stays ``p*I`` and is kept as the scalar ``p``. With ``Q = 0``
  it shrinks forever and the filter stops listening: the weakness the tests show.
* :class:`OdometryFilter` is the default: an extended Kalman filter over position,
  heading and speed, predicted from wheel odometry (eqs. 12-20), with non-zero
  process noise from the encoder model, GPS updates at their own rate with latency
  compensation, Mahalanobis gating of outliers, and prediction alone through
  outages, with a covariance that grows.

Invalid readings (NaN, infinite) are rejected and counted by both; gated outliers
are counted by the default. Neither ever lets them reach the state.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, replace

import numpy as np

from fleet.jit import argument, inline, kernel
from fleet.path import half_turn_sinc
from fleet.sensors import Readings, SensorModel
from fleet.vehicle import point_mass_step

#: Chi-square gate for a 2-D position innovation at 99.9 % (and 1-D heading).
GATE_2D = 13.8155
GATE_1D = 10.8276
#: After this many GPS fixes gated out in a row, the next one is accepted (re-acquire).
REACQUIRE = 5


@dataclass(frozen=True)
class Estimate:
    """The pose the controller steers on [m, m, rad]."""

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray


# ----------------------------------------------------------------------------- thesis filter


@dataclass(frozen=True)
class ThesisFilterState:
    err: np.ndarray  # (N, 2) estimated error of the model position [m]
    p: np.ndarray  # (N,) covariance, P = p*I [m^2]
    x_model: np.ndarray
    y_model: np.ndarray
    heading_model: np.ndarray
    rejected_invalid: np.ndarray
    rejected_outlier: np.ndarray

    @property
    def estimate(self) -> Estimate:
        """Estimated position = model minus estimated error (eq. 41)."""
        return Estimate(self.x_model - self.err[:, 0], self.y_model - self.err[:, 1], self.heading_model)

    @property
    def position_variance(self):
        return self.p


class ThesisFilter:
    """The §4.3 error-state Kalman filter, batched."""

    name = "thesis"
    #: Its vehicle model turns by the commanded force (Appendix B step 16).
    uses_servo_curvature = False

    def __init__(self, model: SensorModel, dt: float):
        self.model, self.dt = model, dt

    def subset(self, idx, model: SensorModel) -> ThesisFilter:
        """The filter of agents ``idx`` only, on their sensors' ``model``."""
        return ThesisFilter(model, self.dt)

    def initial_state(self, x, y, heading) -> ThesisFilterState:
        n = np.size(x)
        zeros = np.zeros(n, dtype=np.int64)
        return ThesisFilterState(
            np.zeros((n, 2)), np.full(n, 0.1), x.copy(), y.copy(), heading.copy(), zeros, zeros
        )

    def step(self, state: ThesisFilterState, readings: Readings, curvature_cmd, ds,
             active=None) -> ThesisFilterState:  # fmt: skip
        """One step of every agent's filter. ``active`` is accepted as the default filter
        takes it; in numpy the idle agents cost as much to skip as to run, so they run."""
        # The vehicle model, Appendix B step 16: turn, then move along the new heading.
        x_model, y_model, heading = point_mass_step(
            state.x_model, state.y_model, state.heading_model, curvature_cmd, ds
        )
        # Predict, eqs. (36)-(37): Phi = I, Q = 0, so nothing changes.
        info = 1.0 / state.p
        weighted = state.err * info[:, None]
        invalid = np.zeros(state.p.shape, dtype=np.int64)
        for mx, my, sigma, valid in (
            (readings.gps_x, readings.gps_y, self.model.gps_sigma, readings.gps_valid),
            (
                readings.encoder_x,
                readings.encoder_y,
                self.model.encoder_sigma,
                np.isfinite(self.model.encoder_sigma),
            ),
        ):
            finite = np.isfinite(mx) & np.isfinite(my)
            invalid += (valid & ~finite).astype(np.int64)
            use = valid & finite
            r = np.where(use, np.maximum(sigma, 1e-9), 1.0) ** 2
            z = np.stack([x_model - np.where(use, mx, 0.0), y_model - np.where(use, my, 0.0)], axis=1)
            info = info + np.where(use, 1.0 / r, 0.0)
            weighted = weighted + np.where(use, 1.0 / r, 0.0)[:, None] * z
        # Update, eqs. (38)-(40), in information form (exact for P = p*I and diagonal R).
        p = 1.0 / info
        return replace(
            state,
            err=weighted * p[:, None],
            p=p,
            x_model=x_model,
            y_model=y_model,
            heading_model=heading,
            rejected_invalid=state.rejected_invalid + invalid,
        )


# ----------------------------------------------------------------------------- default filter

#: State indices of the default filter.
X, Y, HEADING, SPEED, SLIP, GYRO_BIAS = range(6)
#: Per-agent sensor constants of the default filter, by name.
CONSTANTS = np.dtype(
    [
        ("count_length", "f8"),  # wheel travel per encoder count [m]
        ("travel_sigma", "f8"),  # reading noise of each wheel's travel per step [m]
        ("slip_sigma", "f8"),  # spread of each wheel's slip fraction
        ("track", "f8"),  # [m]
        ("gps_sigma", "f8"),  # [m]
        ("encoder_sigma", "f8"),  # encoder position noise [m]; inf: none
        ("heading_sigma", "f8"),  # [rad]; inf: no heading sensor
        ("gyro_sigma", "f8"),  # yaw-rate reading noise [rad/s]
        ("gyro_walk", "f8"),  # gyro bias random walk [rad/s/sqrt(s)]
        # Derived once, so that the step divides little:
        ("q_wheel", "f8"),  # variance of each wheel's travel per step [m^2]
        ("wheel_info", "f8"),  # 1/variance of the wheels' turn per step [1/rad^2]
        ("gyro_info", "f8"),  # 1/variance of the gyro's turn per step [1/rad^2]
        ("inv_track", "f8"),  # [1/m]
    ]
)
#: Process noise floors, by name (see :class:`OdometryNoise`).
FLOORS = np.dtype(
    [("position", "f8"), ("heading", "f8"), ("speed", "f8"), ("steering", "f8"), ("slip_walk", "f8")]
)


@dataclass(frozen=True)
class OdometryFilterState:
    """Default filter state. ``x`` is ``(N, S)``: x [m], y [m], heading [rad], speed [m/s],
    the wheels' slip turn per metre [rad/m] and, with a gyro, its bias [rad/s] (``S`` 5 or 6).
    ``P`` is ``(N, S, S)``: agent i's covariance is ``P[i]``, contiguous for the compiled step.
    """

    x: np.ndarray
    P: np.ndarray
    history: np.ndarray  # (N, L, 2) estimated positions after the last L steps, newest last
    rejected_invalid: np.ndarray
    rejected_outlier: np.ndarray
    gated_in_a_row: np.ndarray | None = None  # GPS fixes gated out since the last accepted one

    @property
    def estimate(self) -> Estimate:
        return Estimate(self.x[:, 0], self.x[:, 1], self.x[:, 2])

    @property
    def position_variance(self):
        """Mean of the x and y variances [m^2]."""
        return 0.5 * (self.P[:, X, X] + self.P[:, Y, Y])


@dataclass(frozen=True)
class OdometryNoise:
    """Process noise floors the sensor model does not cover (unmodelled motion)."""

    position: float = 1e-4  # [m^2] per step
    heading: float = 1e-6  # [rad^2] per step
    speed: float = 1e-2  # [(m/s)^2] per step
    steering: float = 0.02  # how far the driven curvature strays from the command [1/m]
    slip_walk: float = 1e-10  # how far the wheels' slip turn wanders [(rad/m)^2] per step


class OdometryFilter:
    """Extended Kalman filter over ``[x, y, heading, v, slip, (gyro bias)]``.

    The prediction is wheel odometry (eqs. 12-20, exact-arc chord) with the turn of the
    step fused from up to three sources by inverse variance (:func:`_turn`): the wheels'
    ``(d_r - d_l)/l_t`` (eq. 12) less the slip turn ``slip*d`` (a per-agent differential
    wheel slip, constant, so estimated as a state: a 1 % slip difference turns a car by
    0.1 rad/s at 10 m/s), the servo's ``kappa*d``, and a gyro's ``(omega - bias)*dt``
    (bias a state). GPS updates at their own rate with latency compensation and
    Mahalanobis gating; an encoder-position and a heading sensor update too; through
    outages the filter predicts alone and its covariance grows.
    """

    name = "default"
    #: Its turn model is the curvature sent through the rate-limited servo.
    uses_servo_curvature = True

    def __init__(
        self, model: SensorModel, dt: float, latency_steps: int = 0, floors: OdometryNoise | None = None
    ):
        self.model, self.dt = model, dt
        self.latency_steps = latency_steps
        self.floors = floors or OdometryNoise()
        self.size = 6 if model.has_gyro else 5
        n = np.size(model.gps_sigma)
        self.constants = np.zeros(n, dtype=CONSTANTS)
        for name, value in (
            ("count_length", model.count_length),
            ("travel_sigma", model.wheel_travel_sigma),
            ("slip_sigma", model.slip_sigma),
            ("track", model.track),
            ("gps_sigma", model.gps_sigma),
            ("encoder_sigma", model.encoder_sigma),
            ("heading_sigma", model.heading_sigma),
            ("gyro_sigma", model.gyro_sigma),
            ("gyro_walk", model.gyro_bias_walk),
        ):
            self.constants[name] = np.broadcast_to(np.asarray(value, float), n)
        c = self.constants
        # Count quantization (two uniform residuals) and reading noise (two readings).
        c["q_wheel"] = 2.0 * c["count_length"] ** 2 / 12.0 + 2.0 * c["travel_sigma"] ** 2
        c["wheel_info"] = c["track"] ** 2 / (2.0 * c["q_wheel"])
        c["gyro_info"] = 1.0 / ((c["gyro_sigma"] * dt) ** 2 + 1e-18)
        c["inv_track"] = 1.0 / c["track"]
        f = self.floors
        floors = (f.position, f.heading, f.speed, f.steering, f.slip_walk)
        self.floor_table = np.array([floors], dtype=FLOORS)[0]

    def subset(self, idx, model: SensorModel) -> OdometryFilter:
        """The filter of agents ``idx`` only, on their sensors' ``model``."""
        out = copy.copy(self)
        out.model, out.constants = model, self.constants[idx]
        return out

    def initial_state(self, x, y, heading, v=None, position_sigma=None, heading_sigma=None, agents=None):
        """Start at a known pose: ``position_sigma`` [m] and ``heading_sigma`` [rad] (default
        the thesis's ``P0 = 0.1*I`` and 0.1 rad), speed ``v`` (default rest), no slip
        or bias yet, with their priors from the sensor model; with ``agents`` (indices),
        for those agents only."""
        rows = slice(None) if agents is None else agents
        n, size, c = np.size(x), self.size, self.constants[rows]
        v = np.zeros(n) if v is None else v
        P = np.zeros((n, size, size))
        P[:, X, X] = P[:, Y, Y] = 0.1 if position_sigma is None else position_sigma**2
        P[:, HEADING, HEADING] = 0.01 if heading_sigma is None else heading_sigma**2
        P[:, SPEED, SPEED] = 0.1
        # Each wheel slips by its own fraction: the difference over the track turns the car.
        P[:, SLIP, SLIP] = 2.0 * (c["slip_sigma"] / c["track"]) ** 2
        state = np.zeros((n, size))
        state[:, X], state[:, Y], state[:, HEADING], state[:, SPEED] = x, y, heading, v
        if size > GYRO_BIAS:
            bias_sigma = np.broadcast_to(np.asarray(self.model.gyro_bias_sigma, float), self.constants.shape)
            P[:, GYRO_BIAS, GYRO_BIAS] = bias_sigma[rows] ** 2
        history = np.repeat(np.stack([x, y], axis=1)[:, None, :], self.latency_steps, axis=1)
        zeros = np.zeros(n, dtype=np.int64)
        return OdometryFilterState(state, P, history, zeros, zeros, zeros)

    def step(self, state: OdometryFilterState, readings: Readings, curvature_cmd, ds=None, active=None):
        """Predict (:func:`_predict`), then the gated GPS, encoder-position and heading
        updates, in one compiled pass over the batch (:func:`_odometry_step`). Agents not
        ``active`` (default all are) keep their estimate and covariance: a car waiting to
        depart, or arrived, spends nothing on its filter (it starts afresh when it departs)."""
        n = state.x.shape[0]
        gps_x, gps_y = readings.gps_x, readings.gps_y
        if self.latency_steps:
            # A fix measured `latency` steps ago (L) is moved by the motion estimated since
            # then: from the estimate after step k-L (the oldest kept) to the prediction
            # of step k, which the kernel adds.
            gps_x = gps_x - state.history[:, 0, 0]
            gps_y = gps_y - state.history[:, 0, 1]
        in_a_row = state.gated_in_a_row if state.gated_in_a_row is not None else np.zeros(n, np.int64)
        yaw_rate = readings.yaw_rate if readings.yaw_rate is not None else np.full(n, np.nan)
        x, P = _kept_rows(state.x, state.P, active)
        counts = np.empty((3, n), np.int64)
        inputs = _floats(
            readings.d_left, readings.d_right, curvature_cmd, yaw_rate, gps_x, gps_y,
            readings.encoder_x, readings.encoder_y, readings.heading, n=n,
        )  # fmt: skip
        _odometry_step(
            state.x, state.P, *inputs, argument(readings.gps_valid, n, np.bool_),
            self.constants, self.floor_table, self.dt, bool(self.latency_steps),
            argument(in_a_row, n, np.int64), argument(True if active is None else active, n, np.bool_), x, P,
            counts,
        )  # fmt: skip
        if self.latency_steps:
            history = np.concatenate([state.history[:, 1:], x[:, None, :2]], axis=1)
        else:
            history = state.history
        return OdometryFilterState(
            x, P, history, state.rejected_invalid + counts[0], state.rejected_outlier + counts[1], counts[2]
        )


def _kept_rows(x, P, active):
    """Arrays for the filter's new ``x`` and ``P``: where an agent is idle (not ``active``)
    they hold its rows as they were (one copy: cheaper than a row at a time); with every
    agent active, new arrays that the step fills."""
    if active is None or np.all(active):
        return np.empty_like(x), np.empty_like(P)
    return x.copy(), P.copy()


def _floats(*arrays, n):
    return [argument(a, n) for a in arrays]


@inline
def _turn(x, i, d_left, d_right, kappa, yaw_rate, c, floors, dt):
    """The step's travel ``d`` and turn, fused from the wheels, the servo and the gyro by
    inverse variance, with the turn's variance and its slopes in the slip and gyro-bias
    states. The wheels' variance is count quantization (two uniform residuals) and
    reading noise (two readings); the servo's grows with the travel."""
    d = 0.5 * (d_left + d_right)  # eq. (14) over the step
    command_info = 1.0 / ((floors.steering * d) ** 2 + 1e-12)
    info = c.wheel_info + command_info
    total = ((d_right - d_left) * c.inv_track - x[i, SLIP] * d) * c.wheel_info + kappa * d * command_info
    gyro = x.shape[1] > GYRO_BIAS and math.isfinite(yaw_rate)
    if gyro:
        info += c.gyro_info
        total += (yaw_rate - x[i, GYRO_BIAS]) * dt * c.gyro_info
    var_turn = 1.0 / info
    slope_slip = -d * c.wheel_info * var_turn
    slope_bias = -dt * c.gyro_info * var_turn if gyro else 0.0
    var_d = 0.5 * (c.q_wheel + (c.slip_sigma * d) ** 2)
    return d, total * var_turn, var_turn, var_d, slope_slip, slope_bias


@inline
def _predict(x, P, i, d_left, d_right, kappa, yaw_rate, c, floors, dt, x_out, P_out):
    """One agent's prediction into ``x_out`` and ``P_out = F P F^T + Q``: the rear axle
    moves along the arc of its turn ``phi``, i.e. the chord ``d*sinc(phi/2)`` at the
    midpoint heading (eqs. 17-20 exactly); the speed becomes ``d/dt``; slip and bias
    persist. ``F`` is the identity but for its speed row (zero, so the speed's own
    covariance never enters) and the slopes of x, y and heading in heading, slip and
    bias; ``F P F^T`` is written out for that shape, as ``u_a . P u_b`` with ``u_a``
    row ``a`` of ``F``. ``Q = G diag(var_d, var_phi) G^T`` plus the floors and the bias
    walk, with ``G`` the slopes in ``(d, phi)``. Agent ``i`` of the batch arrays, indexed
    in place: a view per agent would cost more than its arithmetic."""
    size = x.shape[1]
    d, turn, var_turn, var_d, slope_slip, slope_bias = _turn(
        x, i, d_left, d_right, kappa, yaw_rate, c, floors, dt
    )
    half = 0.5 * turn
    sinc, dsinc = half_turn_sinc(half)  # dsinc: d(sinc)/d(half)
    mid = x[i, HEADING] + half
    cm, sm = math.cos(mid), math.sin(mid)
    chord = d * sinc
    dchord = 0.5 * d * dsinc  # d(chord)/d(turn)
    for a in range(size):
        x_out[i, a] = x[i, a]
    x_out[i, X] += chord * cm
    x_out[i, Y] += chord * sm
    x_out[i, HEADING] += turn
    x_out[i, SPEED] = d / dt
    dx_turn, dy_turn = dchord * cm - 0.5 * chord * sm, dchord * sm + 0.5 * chord * cm
    # Rows of F for x, y and heading: slopes in heading, slip and gyro bias.
    fx = (-chord * sm, dx_turn * slope_slip, dx_turn * slope_bias)
    fy = (chord * cm, dy_turn * slope_slip, dy_turn * slope_bias)
    fh = (slope_slip, slope_bias)
    # G = d(x, y, heading, speed)/d(d, turn), with the heading's slope in turn 1.
    g = (sinc * cm, sinc * sm, 1.0 / dt, dx_turn, dy_turn)
    _propagate(P, i, fx, fy, fh, g, var_d, var_turn, floors, c.gyro_walk**2 * dt, P_out)


@inline
def _propagate(P, i, fx, fy, fh, g, var_d, var_turn, floors, bias_walk, P_out):
    """``P_out = F P F^T + Q`` of :func:`_predict` for agent ``i``, written out for the
    shape of ``F`` (rows ``fx``, ``fy``, ``fh`` of slopes) and ``G`` (``g``)."""
    bias = P.shape[1] > GYRO_BIAS
    fxh, fxs, fxb = fx
    fyh, fys, fyb = fy
    fhs, fhb = fh
    gx, gy, gv, dx_turn, dy_turn = g
    pxx, pxy, pxh, pxs = P[i, X, X], P[i, X, Y], P[i, X, HEADING], P[i, X, SLIP]
    pyy, pyh, pys = P[i, Y, Y], P[i, Y, HEADING], P[i, Y, SLIP]
    phh, phs, pss = P[i, HEADING, HEADING], P[i, HEADING, SLIP], P[i, SLIP, SLIP]
    pxb = pyb = phb = psb = pbb = 0.0
    if bias:
        pxb, pyb, phb = P[i, X, GYRO_BIAS], P[i, Y, GYRO_BIAS], P[i, HEADING, GYRO_BIAS]
        psb, pbb = P[i, SLIP, GYRO_BIAS], P[i, GYRO_BIAS, GYRO_BIAS]
    # w_a = P u_a for the rows a = x, y, heading, over the columns x, y, heading, slip, bias.
    wxx = pxx + fxh * pxh + fxs * pxs + fxb * pxb
    wxy = pxy + fxh * pyh + fxs * pys + fxb * pyb
    wxh = pxh + fxh * phh + fxs * phs + fxb * phb
    wxs = pxs + fxh * phs + fxs * pss + fxb * psb
    wxb = pxb + fxh * phb + fxs * psb + fxb * pbb
    wyy = pyy + fyh * pyh + fys * pys + fyb * pyb
    wyh = pyh + fyh * phh + fys * phs + fyb * phb
    wys = pys + fyh * phs + fys * pss + fyb * psb
    wyb = pyb + fyh * phb + fys * psb + fyb * pbb
    whh = phh + fhs * phs + fhb * phb
    whs = phs + fhs * pss + fhb * psb
    whb = phb + fhs * psb + fhb * pbb
    # P_out = u_a . w_b, plus Q through G.
    qxy = gx * gy * var_d + dx_turn * dy_turn * var_turn
    P_out[i, X, X] = wxx + fxh * wxh + fxs * wxs + fxb * wxb + gx * gx * var_d + dx_turn**2 * var_turn
    P_out[i, X, Y] = P_out[i, Y, X] = wxy + fyh * wxh + fys * wxs + fyb * wxb + qxy
    P_out[i, X, HEADING] = P_out[i, HEADING, X] = wxh + fhs * wxs + fhb * wxb + dx_turn * var_turn
    P_out[i, Y, Y] = wyy + fyh * wyh + fys * wys + fyb * wyb + gy * gy * var_d + dy_turn**2 * var_turn
    P_out[i, Y, HEADING] = P_out[i, HEADING, Y] = wyh + fhs * wys + fhb * wyb + dy_turn * var_turn
    P_out[i, HEADING, HEADING] = whh + fhs * whs + fhb * whb + var_turn + floors.heading
    P_out[i, X, X] += floors.position
    P_out[i, Y, Y] += floors.position
    P_out[i, X, SLIP] = P_out[i, SLIP, X] = wxs
    P_out[i, Y, SLIP] = P_out[i, SLIP, Y] = wys
    P_out[i, HEADING, SLIP] = P_out[i, SLIP, HEADING] = whs
    P_out[i, SLIP, SLIP] = pss + floors.slip_walk
    P_out[i, X, SPEED] = P_out[i, SPEED, X] = gx * gv * var_d
    P_out[i, Y, SPEED] = P_out[i, SPEED, Y] = gy * gv * var_d
    P_out[i, SPEED, SPEED] = gv * gv * var_d + floors.speed
    P_out[i, HEADING, SPEED] = P_out[i, SPEED, HEADING] = 0.0
    P_out[i, SLIP, SPEED] = P_out[i, SPEED, SLIP] = 0.0
    if bias:
        P_out[i, SPEED, GYRO_BIAS] = P_out[i, GYRO_BIAS, SPEED] = 0.0
        P_out[i, X, GYRO_BIAS] = P_out[i, GYRO_BIAS, X] = wxb
        P_out[i, Y, GYRO_BIAS] = P_out[i, GYRO_BIAS, Y] = wyb
        P_out[i, HEADING, GYRO_BIAS] = P_out[i, GYRO_BIAS, HEADING] = whb
        P_out[i, SLIP, GYRO_BIAS] = P_out[i, GYRO_BIAS, SLIP] = psb
        P_out[i, GYRO_BIAS, GYRO_BIAS] = pbb + bias_walk


@kernel
def _odometry_step(
    x, P, d_left, d_right, kappa, yaw_rate, gps_x, gps_y, enc_x, enc_y, heading, gps_valid,
    constants, floors, dt, latency, in_a_row, active, x_out, P_out, counts,
):  # fmt: skip
    """The default filter's step for each agent: :func:`_predict`, then the updates of
    :func:`_position_fix` and :func:`_heading_fix`. ``counts`` gets the invalid and
    outlier readings of the step and the GPS fixes gated out in a row. An agent not
    ``active`` keeps the rows ``x_out`` and ``P_out`` came with (the caller's copies of
    ``x`` and ``P``)."""
    size = x.shape[1]
    work = np.empty((size, size))  # scratch, reused: nothing is allocated per agent
    for i in range(x.shape[0]):
        if not active[i]:  # its rows of x_out and P_out are x's and P's already
            counts[0, i] = counts[1, i] = 0
            counts[2, i] = in_a_row[i]
            continue
        c = constants[i]
        _predict(x, P, i, d_left[i], d_right[i], kappa[i], yaw_rate[i], c, floors, dt, x_out, P_out)
        zx, zy = gps_x[i], gps_y[i]
        if latency:
            zx, zy = zx + x_out[i, X], zy + x_out[i, Y]
        gate = np.inf if in_a_row[i] >= REACQUIRE else GATE_2D
        bad_gps, out_gps = _position_fix(x_out, P_out, i, work, zx, zy, gps_valid[i], c.gps_sigma, gate)
        has_encoder = math.isfinite(c.encoder_sigma)
        bad_enc, out_enc = _position_fix(
            x_out, P_out, i, work, enc_x[i], enc_y[i], has_encoder, c.encoder_sigma, GATE_2D
        )
        bad_h, out_h = _heading_fix(x_out, P_out, i, work, heading[i], c.heading_sigma)
        took = gps_valid[i] and bad_gps == 0 and out_gps == 0
        counts[0, i] = bad_gps + bad_enc + bad_h
        counts[1, i] = out_gps + out_enc + out_h
        counts[2, i] = 0 if took else in_a_row[i] + out_gps


@inline
def _position_fix(x, P, i, work, zx, zy, valid, sigma, gate):
    """Gated Kalman update of one agent's ``(x, P)`` with a position fix ``(zx, zy)``,
    ``R = sigma^2 I``, in place. ``P - K H P`` equals the Joseph form for the optimal
    gain (filterpy's, which the tests compare against). A missing, invalid or gated
    fix changes nothing. Agent ``i`` of the batch arrays; ``work`` is scratch, at least
    ``(4, S)``. Returns ``(invalid, outlier)`` as 0/1."""
    if not valid:
        return 0, 0
    if not (math.isfinite(zx) and math.isfinite(zy)):
        return 1, 0
    r = max(sigma, 1e-9) ** 2 if math.isfinite(sigma) else 1.0
    y0, y1 = zx - x[i, X], zy - x[i, Y]
    s00, s01, s11 = P[i, X, X] + r, P[i, X, Y], P[i, Y, Y] + r
    det = s00 * s11 - s01 * s01
    i00, i01, i11 = s11 / det, -s01 / det, s00 / det
    d2 = y0 * (i00 * y0 + i01 * y1) + y1 * (i01 * y0 + i11 * y1)
    if not d2 < gate:
        return 0, 1
    size = x.shape[1]
    for a in range(size):  # rows of work: the gain's two columns, then P's rows x and y
        work[0, a] = P[i, a, X] * i00 + P[i, a, Y] * i01
        work[1, a] = P[i, a, X] * i01 + P[i, a, Y] * i11
        work[2, a], work[3, a] = P[i, X, a], P[i, Y, a]
    for a in range(size):
        x[i, a] += work[0, a] * y0 + work[1, a] * y1
        for b in range(size):
            P[i, a, b] -= work[0, a] * work[2, b] + work[1, a] * work[3, b]
    return 0, 0


@inline
def _heading_fix(x, P, i, work, z, sigma):
    """Gated Kalman update of one agent's ``(x, P)`` with a heading reading ``z`` [rad]."""
    if not math.isfinite(sigma):
        return 0, 0
    if not math.isfinite(z):
        return 1, 0
    r = max(sigma, 1e-9) ** 2
    innovation = z - x[i, HEADING]
    innovation -= 2.0 * math.pi * np.rint(innovation / (2.0 * math.pi))
    S = P[i, HEADING, HEADING] + r
    if not innovation**2 / S < GATE_1D:
        return 0, 1
    size = x.shape[1]
    for a in range(size):
        work[0, a] = P[i, a, HEADING] / S
        work[1, a] = P[i, HEADING, a]
    for a in range(size):
        x[i, a] += work[0, a] * innovation
        for b in range(size):
            P[i, a, b] -= work[0, a] * work[1, b]
    return 0, 0


LOCALIZERS = {"thesis": ThesisFilter, "default": OdometryFilter}
