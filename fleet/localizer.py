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

from dataclasses import dataclass, replace

import numpy as np

from fleet.path import wrap_angle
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
    history: np.ndarray  # (N, L + 1, 2) estimated positions of the last L steps, newest last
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

    def initial_state(self, x, y, heading, v=None) -> OdometryFilterState:
        n = np.size(x)
        v = np.zeros(n) if v is None else v
        P = np.zeros((4, 4, n))
        P[0, 0] = P[1, 1] = 0.1  # as the thesis's P0
        P[2, 2] = 0.01
        P[3, 3] = 0.1
        history = np.repeat(np.stack([x, y], axis=1)[:, None, :], self.latency_steps + 1, axis=1)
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
        x, P = self.predict(state, readings.d_left, readings.d_right, curvature_cmd)
        m = self.model
        # GPS: a fix measured `latency` steps ago is moved by the motion estimated since then.
        gps_x, gps_y = readings.gps_x, readings.gps_y
        if self.latency_steps:
            gps_x = gps_x + (x[:, 0] - state.history[:, 0, 0])
            gps_y = gps_y + (x[:, 1] - state.history[:, 0, 1])
        # Outliers are isolated; a run of REACQUIRE gated fixes means the estimate is what
        # went wrong, so the next fix is taken whatever its innovation.
        in_a_row = (
            state.gated_in_a_row if state.gated_in_a_row is not None else np.zeros(x.shape[0], np.int64)
        )
        gate = np.where(in_a_row >= REACQUIRE, np.inf, GATE_2D)
        x, P, bad_gps, out_gps = position_update(x, P, gps_x, gps_y, readings.gps_valid, m.gps_sigma, gate)
        took = readings.gps_valid & (bad_gps == 0) & (out_gps == 0)
        in_a_row = np.where(took, 0, in_a_row + out_gps)
        enc_valid = np.isfinite(m.encoder_sigma)
        x, P, bad_enc, out_enc = position_update(
            x, P, readings.encoder_x, readings.encoder_y, enc_valid, m.encoder_sigma
        )
        x, P, bad_h, out_h = heading_update(
            x, P, readings.heading, np.isfinite(m.heading_sigma), m.heading_sigma
        )
        if self.latency_steps:
            history = np.concatenate([state.history[:, 1:], x[:, None, :2]], axis=1)
        else:
            history = state.history
        return OdometryFilterState(
            x,
            P,
            history,
            state.rejected_invalid + bad_gps + bad_enc + bad_h,
            state.rejected_outlier + out_gps + out_enc + out_h,
            in_a_row,
        )


def position_update(x, P, zx, zy, valid, sigma, gate=GATE_2D):
    """Gated Kalman update with a position fix ``(zx, zy)``, ``R = sigma^2*I``.

    The covariance update ``P - K*H*P`` equals the Joseph form for the optimal gain
    (filterpy's, which the tests compare against). Where a fix is missing, invalid
    or gated out the gain is zero, so state and covariance stay bit for bit.
    Returns ``(x, P, invalid, outliers)``; the counts are 0/1 per agent.
    """
    if not np.any(valid):
        zeros = np.zeros(x.shape[0], dtype=np.int64)
        return x, P, zeros, zeros
    finite = np.isfinite(zx) & np.isfinite(zy)
    invalid = valid & ~finite
    r = np.where(valid & np.isfinite(sigma), np.maximum(sigma, 1e-9), 1.0) ** 2
    y0 = np.where(finite, zx, 0.0) - x[:, 0]
    y1 = np.where(finite, zy, 0.0) - x[:, 1]
    s00, s01, s11 = P[0, 0] + r, P[0, 1], P[1, 1] + r
    det = s00 * s11 - s01 * s01
    i00, i01, i11 = s11 / det, -s01 / det, s00 / det
    d2 = y0 * (i00 * y0 + i01 * y1) + y1 * (i01 * y0 + i11 * y1)
    outlier = valid & finite & ~(d2 < gate)
    use = (valid & finite & ~outlier).astype(float)
    y0, y1 = y0 * use, y1 * use
    k0 = (P[:, 0] * i00 + P[:, 1] * i01) * use  # (4, N): gain column for the x fix
    k1 = (P[:, 0] * i01 + P[:, 1] * i11) * use
    x = x + (k0 * y0 + k1 * y1).T
    P = P - k0[:, None] * P[0][None] - k1[:, None] * P[1][None]
    return x, P, invalid.astype(np.int64), outlier.astype(np.int64)


def heading_update(x, P, z, valid, sigma, gate=GATE_1D):
    """Gated Kalman update with a heading reading ``z`` [rad]."""
    if not np.any(valid):
        zeros = np.zeros(x.shape[0], dtype=np.int64)
        return x, P, zeros, zeros
    finite = np.isfinite(z)
    invalid = valid & ~finite
    r = np.where(valid & np.isfinite(sigma), np.maximum(sigma, 1e-9), 1.0) ** 2
    innovation = wrap_angle(np.where(finite, z, 0.0) - x[:, 2])
    S = P[2, 2] + r
    outlier = valid & finite & ~(innovation**2 / S < gate)
    use = (valid & finite & ~outlier).astype(float)
    k = P[:, 2] / S * use  # (4, N)
    x = x + (k * (innovation * use)).T
    P = P - k[:, None] * P[2][None]
    return x, P, invalid.astype(np.int64), outlier.astype(np.int64)


LOCALIZERS = {"thesis": ThesisFilter, "default": OdometryFilter}
