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

import math
from dataclasses import dataclass, replace

import numba
import numpy as np

from fleet.sensors import Readings, SensorModel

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

    def initial_state(self, x, y, heading) -> ThesisFilterState:
        n = np.size(x)
        zeros = np.zeros(n, dtype=np.int64)
        return ThesisFilterState(
            np.zeros((n, 2)), np.full(n, 0.1), x.copy(), y.copy(), heading.copy(), zeros, zeros
        )

    def step(self, state: ThesisFilterState, readings: Readings, curvature_cmd, ds) -> ThesisFilterState:
        # The vehicle model, Appendix B step 16: turn, then move along the new heading.
        heading = state.heading_model + curvature_cmd * ds
        x_model = state.x_model + ds * np.cos(heading)
        y_model = state.y_model + ds * np.sin(heading)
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


@dataclass(frozen=True)
class OdometryFilterState:
    """Default filter state. ``x`` is ``(N, 4)``: x [m], y [m], heading [rad], speed [m/s].

    ``P`` is stored as ``(4, 4, N)``: each covariance entry is one contiguous array
    over agents, so the 4x4 algebra is a few dozen vector operations instead of a
    Python-level loop or N tiny matrix products. ``P[:, :, i]`` is agent i's matrix.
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
        return 0.5 * (self.P[0, 0] + self.P[1, 1])


@dataclass(frozen=True)
class OdometryNoise:
    """Process noise floors the encoder model does not cover (unmodelled motion)."""

    position: float = 1e-4  # [m^2] per step
    heading: float = 1e-4  # [rad^2] per step
    speed: float = 1e-2  # [(m/s)^2] per step
    steering: float = 0.02  # how far the driven curvature strays from the command [1/m]


class OdometryFilter:
    """Extended Kalman filter over ``[x, y, heading, v]`` predicted from wheel odometry."""

    name = "default"
    #: Its turn model is the curvature sent through the rate-limited servo.
    uses_servo_curvature = True

    def __init__(
        self, model: SensorModel, dt: float, latency_steps: int = 0, floors: OdometryNoise | None = None
    ):
        self.model, self.dt = model, dt
        self.latency_steps = latency_steps
        self.floors = floors or OdometryNoise()
        self._constants_by_size = {}

    def initial_state(self, x, y, heading, v=None) -> OdometryFilterState:
        n = np.size(x)
        v = np.zeros(n) if v is None else v
        P = np.zeros((4, 4, n))
        P[0, 0] = P[1, 1] = 0.1  # as the thesis's P0
        P[2, 2] = 0.01
        P[3, 3] = 0.1
        history = np.repeat(np.stack([x, y], axis=1)[:, None, :], self.latency_steps, axis=1)
        zeros = np.zeros(n, dtype=np.int64)
        return OdometryFilterState(np.stack([x, y, heading, v], axis=1), P, history, zeros, zeros)

    def predict(self, state: OdometryFilterState, d_left, d_right, curvature_cmd, jacobians=False):
        """Odometry prediction (eqs. 12-20, exact-arc chord): returns ``(x, P)``, and
        ``F`` and ``Q`` too with ``jacobians``.

        The turn of the step has two independent estimates: the wheels'
        ``(d_r - d_l)/l_t`` (eq. 12), coarse with few encoder slots, and the steering
        command's ``kappa*d``. They are fused by inverse variance before the turn is
        applied, so a 4-slot truck does not steer on its count quantization.
        ``F`` and ``Q`` are ``(4, 4, N)`` like ``P``.
        """
        m, x, f = self.model, state.x, self.floors
        d = 0.5 * (d_left + d_right)  # eq. (14) over the step
        # Wheel travel variance per step: count quantization (two uniform residuals),
        # reading noise (two readings) and slip in proportion to the travel.
        q_wheel = 2.0 * m.count_length**2 / 12.0 + 2.0 * m.wheel_travel_sigma**2 + (m.slip_sigma * d) ** 2
        var_d, var_wheel_turn = 0.5 * q_wheel, 2.0 * q_wheel / m.track**2
        var_command_turn = (f.steering * d) ** 2 + 1e-12
        w = var_command_turn / (var_command_turn + var_wheel_turn)
        turn = w * (d_right - d_left) / m.track + (1.0 - w) * curvature_cmd * d
        var_turn = var_wheel_turn * w
        mid = x[:, 2] + 0.5 * turn
        c, s = np.cos(mid), np.sin(mid)
        # The chord of an arc of turn angle phi is d*sinc(phi/2) long, along the midpoint heading.
        chord = d * np.sinc(0.5 * turn / np.pi)
        x_new = np.stack([x[:, 0] + chord * c, x[:, 1] + chord * s, x[:, 2] + turn, d / self.dt], axis=1)
        f0, f1 = -chord * s, chord * c  # d(x, y)/d(heading); F is I with these, and v replaced
        # Q = G diag(var_d, var_turn) G^T with G = d(x, y, heading, v)/d(d, turn).
        g = ((c, 0.5 * f0), (s, 0.5 * f1), (0.0, 1.0), (1.0 / self.dt, 0.0))
        P = state.P
        n = x.shape[0]
        A = np.empty((3, 4, n))  # A = F P, without its zero row 3
        A[0] = P[0] + f0 * P[2]
        A[1] = P[1] + f1 * P[2]
        A[2] = P[2]
        Q = np.empty((4, 4, n))
        floors = (f.position, f.position, f.heading, f.speed)
        for a in range(4):  # symmetric: fill the upper triangle and mirror it
            for b in range(a, 4):
                Q[a, b] = g[a][0] * g[b][0] * var_d + g[a][1] * g[b][1] * var_turn
                if a == b:
                    Q[a, a] += floors[a]
                else:
                    Q[b, a] = Q[a, b]
        P_new = Q.copy()  # F P F^T + Q
        for a in range(3):  # row and column 3 of F P F^T are zero: the speed is replaced
            P_new[a, 0] += A[a, 0] + f0 * A[a, 2]
            P_new[a, 1] += A[a, 1] + f1 * A[a, 2]
            P_new[a, 2] += A[a, 2]
        if not jacobians:
            return x_new, P_new
        F = np.zeros((4, 4, n))
        F[0, 0] = F[1, 1] = F[2, 2] = 1.0
        F[0, 2], F[1, 2] = f0, f1
        return x_new, P_new, F, Q

    def step(self, state: OdometryFilterState, readings: Readings, curvature_cmd, ds=None):
        """Predict (:meth:`predict`), then the gated GPS, encoder-position and heading
        updates, in one compiled pass over the batch (:func:`_odometry_step`)."""
        n = state.x.shape[0]
        gps_x, gps_y = readings.gps_x, readings.gps_y
        if self.latency_steps:
            # A fix measured `latency` steps ago (L) is moved by the motion estimated since
            # then: from the estimate after step k-L (the oldest kept) to the prediction
            # of step k, which the kernel adds.
            gps_x = gps_x - state.history[:, 0, 0]
            gps_y = gps_y - state.history[:, 0, 1]
        in_a_row = state.gated_in_a_row if state.gated_in_a_row is not None else np.zeros(n, np.int64)
        x, P = np.empty_like(state.x), np.empty_like(state.P)
        counts = np.empty((3, n), np.int64)
        f = self.floors
        _odometry_step(
            state.x, state.P, *_floats(
                readings.d_left, readings.d_right, curvature_cmd, gps_x, gps_y,
                readings.encoder_x, readings.encoder_y, readings.heading, n=n,
            ),
            np.broadcast_to(readings.gps_valid, n).astype(bool),
            self._constants(n), np.array([f.position, f.position, f.heading, f.speed, f.steering]),
            self.dt, bool(self.latency_steps), in_a_row.astype(np.int64), x, P, counts,
        )
        if self.latency_steps:
            history = np.concatenate([state.history[:, 1:], x[:, None, :2]], axis=1)
        else:
            history = state.history
        return OdometryFilterState(
            x, P, history, state.rejected_invalid + counts[0], state.rejected_outlier + counts[1], counts[2]
        )

    def _constants(self, n):
        """Per-agent sensor constants as one ``(7, N)`` array, in :func:`_odometry_step`'s order."""
        if n not in self._constants_by_size:
            m = self.model
            rows = (m.count_length, m.wheel_travel_sigma, m.slip_sigma, m.track, m.gps_sigma)
            rows += (m.encoder_sigma, m.heading_sigma)
            self._constants_by_size[n] = np.stack(_floats(*rows, n=n))
        return self._constants_by_size[n]


def _floats(*arrays, n):
    return [np.ascontiguousarray(np.broadcast_to(np.asarray(a, float), n)) for a in arrays]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _odometry_step(
    x, P, d_left, d_right, kappa, gps_x, gps_y, enc_x, enc_y, heading, gps_valid,
    constants, floors, dt, latency, in_a_row, x_out, P_out, counts,
):
    """The default filter's step for each agent: the prediction of
    :meth:`OdometryFilter.predict` (the same expressions, per agent) and the updates of
    :func:`_position_fix` and :func:`_heading_fix`. ``counts`` gets the invalid and
    outlier readings of the step and the GPS fixes gated out in a row."""
    # One agent's state, covariance and scratch rows, reused: nothing is allocated per agent.
    xi, Pi, work = np.empty(4), np.empty((4, 4)), np.empty((4, 4))
    A, G = np.empty((3, 4)), np.empty((2, 4))
    for i in range(x.shape[0]):
        count_length, travel_sigma = constants[0, i], constants[1, i]
        slip_sigma, track = constants[2, i], constants[3, i]
        d = 0.5 * (d_left[i] + d_right[i])
        q_wheel = 2.0 * count_length**2 / 12.0 + 2.0 * travel_sigma**2 + (slip_sigma * d) ** 2
        var_d, var_wheel_turn = 0.5 * q_wheel, 2.0 * q_wheel / track**2
        var_command_turn = (floors[4] * d) ** 2 + 1e-12
        w = var_command_turn / (var_command_turn + var_wheel_turn)
        turn = w * (d_right[i] - d_left[i]) / track + (1.0 - w) * kappa[i] * d
        var_turn = var_wheel_turn * w
        mid = x[i, 2] + 0.5 * turn
        c, s = math.cos(mid), math.sin(mid)
        half = 0.5 * turn
        chord = d * (math.sin(half) / half if half != 0.0 else 1.0)
        xi[0], xi[1], xi[2], xi[3] = x[i, 0] + chord * c, x[i, 1] + chord * s, x[i, 2] + turn, d / dt
        f0, f1 = -chord * s, chord * c
        # Q = G diag(var_d, var_turn) G^T with G = d(x, y, heading, v)/d(d, turn).
        G[0, 0], G[0, 1], G[0, 2], G[0, 3] = c, s, 0.0, 1.0 / dt
        G[1, 0], G[1, 1], G[1, 2], G[1, 3] = 0.5 * f0, 0.5 * f1, 1.0, 0.0
        for b in range(4):
            A[0, b] = P[0, b, i] + f0 * P[2, b, i]
            A[1, b] = P[1, b, i] + f1 * P[2, b, i]
            A[2, b] = P[2, b, i]
        for a in range(4):
            for b in range(4):
                Pi[a, b] = G[0, a] * G[0, b] * var_d + G[1, a] * G[1, b] * var_turn
            Pi[a, a] += floors[a]
        for a in range(3):  # row and column 3 of F P F^T are zero: the speed is replaced
            Pi[a, 0] += A[a, 0] + f0 * A[a, 2]
            Pi[a, 1] += A[a, 1] + f1 * A[a, 2]
            Pi[a, 2] += A[a, 2]
        zx, zy = gps_x[i], gps_y[i]
        if latency:
            zx, zy = zx + xi[0], zy + xi[1]
        gate = np.inf if in_a_row[i] >= REACQUIRE else GATE_2D
        bad_gps, out_gps = _position_fix(xi, Pi, work, zx, zy, gps_valid[i], constants[4, i], gate)
        sigma = constants[5, i]
        enc_valid = math.isfinite(sigma)
        bad_enc, out_enc = _position_fix(xi, Pi, work, enc_x[i], enc_y[i], enc_valid, sigma, GATE_2D)
        bad_h, out_h = _heading_fix(xi, Pi, work, heading[i], constants[6, i])
        took = gps_valid[i] and bad_gps == 0 and out_gps == 0
        counts[0, i] = bad_gps + bad_enc + bad_h
        counts[1, i] = out_gps + out_enc + out_h
        counts[2, i] = 0 if took else in_a_row[i] + out_gps
        for a in range(4):
            x_out[i, a] = xi[a]
            for b in range(4):
                P_out[a, b, i] = Pi[a, b]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _position_fix(x, P, work, zx, zy, valid, sigma, gate):
    """Gated Kalman update of one agent's ``(x, P)`` with a position fix ``(zx, zy)``,
    ``R = sigma^2 I``, in place. ``P - K H P`` equals the Joseph form for the optimal
    gain (filterpy's, which the tests compare against). A missing, invalid or gated
    fix changes nothing. ``work`` is ``(4, 4)`` scratch. Returns ``(invalid, outlier)`` as 0/1."""
    if not valid:
        return 0, 0
    if not (math.isfinite(zx) and math.isfinite(zy)):
        return 1, 0
    r = max(sigma, 1e-9) ** 2 if math.isfinite(sigma) else 1.0
    y0, y1 = zx - x[0], zy - x[1]
    s00, s01, s11 = P[0, 0] + r, P[0, 1], P[1, 1] + r
    det = s00 * s11 - s01 * s01
    i00, i01, i11 = s11 / det, -s01 / det, s00 / det
    d2 = y0 * (i00 * y0 + i01 * y1) + y1 * (i01 * y0 + i11 * y1)
    if not d2 < gate:
        return 0, 1
    k0, k1, p0, p1 = work[0], work[1], work[2], work[3]
    for a in range(4):
        k0[a] = P[a, 0] * i00 + P[a, 1] * i01
        k1[a] = P[a, 0] * i01 + P[a, 1] * i11
        p0[a], p1[a] = P[0, a], P[1, a]
    for a in range(4):
        x[a] += k0[a] * y0 + k1[a] * y1
        for b in range(4):
            P[a, b] = P[a, b] - k0[a] * p0[b] - k1[a] * p1[b]
    return 0, 0


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _heading_fix(x, P, work, z, sigma):
    """Gated Kalman update of one agent's ``(x, P)`` with a heading reading ``z`` [rad]."""
    if not math.isfinite(sigma):
        return 0, 0
    if not math.isfinite(z):
        return 1, 0
    r = max(sigma, 1e-9) ** 2
    innovation = z - x[2]
    innovation -= 2.0 * math.pi * np.rint(innovation / (2.0 * math.pi))
    S = P[2, 2] + r
    if not innovation**2 / S < GATE_1D:
        return 0, 1
    k, p2 = work[0], work[1]
    for a in range(4):
        k[a] = P[a, 2] / S
        p2[a] = P[2, a]
    for a in range(4):
        x[a] += k[a] * innovation
        for b in range(4):
            P[a, b] = P[a, b] - k[a] * p2[b]
    return 0, 0


LOCALIZERS = {"thesis": ThesisFilter, "default": OdometryFilter}
