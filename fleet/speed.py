"""Speed control (thesis §2.3, §2.5.2, Appendix B steps 6-10).

Two planners share the limits ``vmax``, ``amaxlat`` and ``amaxlon``:

* :func:`thesis_command`, the faithful two-case bang-bang law of eqs. (1)-(11). It
  looks one segment ahead only, so a short segment before a tight curve makes it
  arrive too fast, and it chatters around the top speed.
* :class:`SpeedProfiles`, the default: the exact time-optimal profile of a point
  mass on the whole route (the classic forward-backward pass), in closed form on
  constant-curvature segments, optionally under a friction circle, followed by
  :func:`track_profile` without chattering.

:func:`time_optimal_time` is the bound every experiment compares against.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleet.path import PackedPaths, Path

_HALF_PI = 0.5 * np.pi
# Gauss-Legendre nodes for the friction-circle time integral, on [0, 1].
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(48)
_GL_NODES = 0.5 * (_GL_NODES + 1.0)
_GL_WEIGHTS = 0.5 * _GL_WEIGHTS


def segment_top_speed(curvature, vmax, amaxlat):
    """Top speed of a segment [m/s]: ``sqrt(amaxlat/|rho|)`` on curves, else ``vmax`` (§2.3).

    The thesis code compares the signed curvature with ``amaxlat/vmax^2``, so a right
    turn (negative curvature) gets ``vmax``; this uses ``|rho|``, which is what §2.3
    describes.
    """
    k = np.abs(np.asarray(curvature, float))
    curve_speed = np.sqrt(amaxlat / np.where(k > 0, k, 1.0))
    return np.where(k > 0, np.minimum(vmax, curve_speed), vmax)


# ----------------------------------------------------------------------------- thesis planner


def thesis_command(v0, d3, v1, v3, amaxlon):
    """The thesis's bang-bang speed decision ``u`` in {-1, 0, +1} (eqs. 1-11).

    Args:
        v0: current speed [m/s].
        d3: distance left in the current segment [m].
        v1: top speed of the current segment [m/s].
        v3: top speed of the next segment, 0 after the last [m/s].
        amaxlon: longitudinal acceleration limit ``a`` [m/s^2].

    Case 1 (``daccel + ddecel >= d3``, eqs. 1-2): the segment is too short to reach
    ``v1``; accelerate while ``t1 = (v1' - v0)/a > 0`` with
    ``v1' = sqrt(a*d2 + v0^2/2 + v2^2/2)`` (eqs. 3-4), else decelerate.
    Case 2: accelerate while ``t1 > 0`` (eq. 7), hold while ``t2 > 0`` (eqs. 8-10),
    else decelerate. The update is ``v <- v + a*u*dt``.
    """
    a = amaxlon
    ddecel = 0.5 * (v1 * v1 - v3 * v3) / a  # eq. (1)
    daccel = 0.5 * (v1 * v1 - v0 * v0) / a  # eq. (2)
    case1 = daccel + ddecel >= d3
    # Case 1, eqs. (3)-(4); the radicand is clamped at zero where the thesis code
    # would take the square root of a negative number.
    v1_peak = np.sqrt(np.maximum(a * d3 + 0.5 * v0 * v0 + 0.5 * v3 * v3, 0.0))
    t1_case1 = (v1_peak - v0) / a
    u_case1 = np.where(t1_case1 > 0, 1.0, -1.0)
    # Case 2, eqs. (7)-(10).
    t1 = (v1 - v0) / a
    d1 = 0.5 * (v1 * v1 - v0 * v0) / a
    d2 = d3 - 0.5 * (v1 * v1 - v3 * v3) / a
    safe_v1 = np.where(v1 > 0, v1, 1.0)
    t2 = (d2 - d1) / safe_v1 + t1
    u_case2 = np.where(t1 > 0, 1.0, np.where(t2 > 0, 0.0, -1.0))
    return np.where(case1, u_case1, u_case2)


# ----------------------------------------------------------------------------- time-optimal profile


@dataclass(frozen=True)
class Limits:
    """Speed and acceleration limits of one agent (thesis §2.2 assumption 7, Table 3).

    Attributes:
        vmax: top speed on straights [m/s].
        amaxlat: lateral acceleration limit [m/s^2].
        amaxlon: longitudinal acceleration and braking limit [m/s^2].
        v_start, v_end: speed at the start and the end of the route [m/s].
        friction_circle: share one friction budget between braking and cornering,
            ``a(s) = amaxlon*sqrt(1 - (v^2*kappa/amaxlat)^2)``.
        steer_rate, wheelbase, transition_error: if ``steer_rate`` [rad/s] is set,
            each joint where the curvature jumps by ``dk`` is taken no faster than a
            steering rate limit allows: the wheel turns by ``dd = |atan(l*k1) - atan(l*k0)|``
            over ``d = v*dd/steer_rate``, which leaves the vehicle about ``dk*d^2/8`` off
            the path, so ``v <= steer_rate/dd*sqrt(8*transition_error/dk)``.
            Line-arc chains have such jumps at every joint; the thesis assumes them away.
    """

    vmax: float
    amaxlat: float
    amaxlon: float
    v_start: float = 0.0
    v_end: float = 0.0
    friction_circle: bool = False
    steer_rate: float = 0.0
    wheelbase: float = 0.0
    transition_error: float = 0.1

    def __post_init__(self):
        for name in ("vmax", "amaxlat", "amaxlon"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"limit {name}={value!r} must be a positive finite number")
        for name in ("v_start", "v_end"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise ValueError(f"limit {name}={value!r} must be a non-negative finite number")


def _propagate(v2, distance, k, amaxlon, amaxlat, friction_circle, slope=False):
    """Highest ``v^2`` reachable after ``distance`` [m] at curvature ``k`` from ``v2`` (batched).

    Without a friction circle ``v^2`` grows by ``2*amaxlon*distance``. With it, on a
    curve, ``w = v^2*|k|/amaxlat`` obeys ``dw/ds = c*sqrt(1 - w^2)`` with
    ``c = 2*amaxlon*|k|/amaxlat``, so ``w = sin(asin(w0) + c*distance)`` up to ``w = 1``,
    the curve's top speed. With ``slope``, also returns ``d(v^2)/d(distance)``.
    """
    plain = v2 + 2.0 * amaxlon * distance
    full_slope = 2.0 * amaxlon * np.ones_like(plain)
    if np.ndim(friction_circle) == 0 and not friction_circle:
        return (plain, full_slope) if slope else plain
    k = np.abs(k)
    curved = (k > 0) & friction_circle
    safe_k = np.where(curved, k, 1.0)
    cap2 = amaxlat / safe_k
    w0 = np.clip(v2 / cap2, 0.0, 1.0)
    theta = np.minimum(np.arcsin(w0) + 2.0 * amaxlon * safe_k / amaxlat * distance, _HALF_PI)
    value = np.where(curved, cap2 * np.sin(theta), plain)
    if not slope:
        return value
    return value, np.where(curved, full_slope * np.cos(theta), full_slope)


def _segment_time(v2_start, v2_end, cap2, length, k, limits: Limits):
    """Time [s] to drive one segment on the optimal profile ``min(cap, forward, backward)``."""
    a = limits.amaxlon
    curved_friction = limits.friction_circle and abs(k) > 0
    if not curved_friction:
        peak2 = min(cap2, 0.5 * (v2_start + v2_end) + a * length)
        peak = np.sqrt(peak2)
        cruise = length - (2.0 * peak2 - v2_start - v2_end) / (2.0 * a)
        return (2.0 * peak - np.sqrt(v2_start) - np.sqrt(v2_end)) / a + max(cruise, 0.0) / peak
    # Friction circle on a curve: v^2 = cap2*sin(theta), theta linear in s with slope c.
    c = 2.0 * a * abs(k) / limits.amaxlat
    th_f = np.arcsin(min(v2_start / cap2, 1.0))
    th_b = np.arcsin(min(v2_end / cap2, 1.0))
    meet = (th_b - th_f + c * length) / (2.0 * c)  # where forward meets backward
    theta_meet = th_f + c * meet
    if theta_meet >= _HALF_PI:
        accel_len = (_HALF_PI - th_f) / c
        decel_len = (_HALF_PI - th_b) / c
        ends = (_HALF_PI, _HALF_PI)
    else:
        accel_len, decel_len = meet, length - meet
        ends = (theta_meet, theta_meet)
    cruise = length - accel_len - decel_len
    time = max(cruise, 0.0) / np.sqrt(cap2)
    for th0, th1 in ((th_f, ends[0]), (th_b, ends[1])):
        span = th1 - th0
        if span > 0:
            # theta = th0 + span*u^2 removes the 1/sqrt(theta) singularity at rest.
            u = _GL_NODES
            integrand = 2.0 * span * u / np.sqrt(cap2 * np.sin(th0 + span * u * u))
            time += float(np.dot(_GL_WEIGHTS, integrand)) / c
    return time


class SpeedProfile:
    """The exact time-optimal speed profile of one path under :class:`Limits`.

    Per segment it keeps the top speed ``cap2 = vseg^2`` and the optimal ``v^2`` at
    both ends (``v2_start``, ``v2_end``), from a forward pass from the start speed and
    a backward pass from the end speed over the joints. Inside a segment,
    ``v(s)^2 = min(cap2, forward(s), backward(s))`` in closed form (see
    :func:`_propagate`), so the profile is exact, not sampled.
    """

    def __init__(self, path: Path, limits: Limits):
        self.path, self.limits = path, limits
        k = path.curvatures
        cap = segment_top_speed(k, limits.vmax, limits.amaxlat)
        n = len(path)
        joint_cap = np.empty(n + 1)
        joint_cap[0] = min(cap[0], limits.v_start)
        joint_cap[1:n] = np.minimum(cap[:-1], cap[1:])
        joint_cap[n] = min(cap[-1], limits.v_end)
        if limits.steer_rate > 0 and n > 1:
            jump = np.abs(np.diff(k))
            turn = np.abs(np.diff(np.arctan(limits.wheelbase * k)))
            with np.errstate(divide="ignore", invalid="ignore"):
                steer_cap = limits.steer_rate / turn * np.sqrt(8.0 * limits.transition_error / jump)
            joint_cap[1:n] = np.minimum(joint_cap[1:n], np.where(jump > 1e-9, steer_cap, np.inf))
        v2 = joint_cap**2
        lim = (limits.amaxlon, limits.amaxlat, limits.friction_circle)
        for i in range(n):  # forward pass
            v2[i + 1] = min(v2[i + 1], _propagate(v2[i], path.lengths[i], k[i], *lim))
        for i in range(n - 1, -1, -1):  # backward pass
            v2[i] = min(v2[i], _propagate(v2[i + 1], path.lengths[i], k[i], *lim))
        self.cap2 = cap**2
        self.v2_start = v2[:-1].copy()
        self.v2_end = v2[1:].copy()
        self.segment_times = np.array(
            [
                _segment_time(self.v2_start[i], self.v2_end[i], self.cap2[i], path.lengths[i], k[i], limits)
                for i in range(n)
            ]
        )

    @property
    def time(self) -> float:
        """Traversal time of the profile [s]: the time-optimal bound."""
        return float(self.segment_times.sum())

    def speed(self, s):
        """Optimal speed [m/s] at stations ``s`` [m]."""
        s = np.clip(np.asarray(s, float), 0.0, self.path.length)
        i = self.path.segment_index(s)
        return np.sqrt(
            profile_speed2(
                s - self.path.starts[i],
                self.path.lengths[i],
                self.path.curvatures[i],
                self.cap2[i],
                self.v2_start[i],
                self.v2_end[i],
                self.limits.amaxlon,
                self.limits.amaxlat,
                self.limits.friction_circle,
            )[0]
        )


def profile_speed2(into, length, k, cap2, v2_start, v2_end, amaxlon, amaxlat, friction_circle):
    """``v^2`` [m^2/s^2] of the time-optimal profile at ``into`` [m] into a segment, and its slope.

    Batched over agents; ``into`` beyond ``length`` extrapolates. The slope
    ``d(v^2)/ds`` is exact on each piece: 0 on the plateau, ``+-2*amaxlon`` (scaled
    by the friction circle) on the ramps.
    """
    # No clamp: past the end of the last segment the ramps extrapolate linearly, which
    # keeps the landing model of track_profile exact on the final stop.
    forward, up = _propagate(v2_start, into, k, amaxlon, amaxlat, friction_circle, slope=True)
    backward, down = _propagate(v2_end, length - into, k, amaxlon, amaxlat, friction_circle, slope=True)
    ramp = np.minimum(forward, backward)
    ramp_slope = np.where(forward <= backward, up, -down)
    return np.minimum(cap2, ramp), np.where(cap2 <= ramp, 0.0, ramp_slope)


def time_optimal_time(path: Path, limits: Limits) -> float:
    """Time-optimal traversal time [s] of ``path`` for a point mass under ``limits``.

    This is the floor that no controller can beat under those limits (THESIS.md §2).
    """
    return SpeedProfile(path, limits).time


class SpeedProfiles:
    """Time-optimal profiles of many agents, packed against :class:`PackedPaths`.

    Agents that share a path and limits share one profile. For agent ``i`` on
    global segment ``g``, the profile row is ``offset[i] + g``.

    Args:
        paths: the paths that ``packed`` was built from.
        packed: their packed geometry.
        path_of_agent: path index of each agent, shape ``(N,)``.
        vmax, amaxlat, amaxlon, v_start, v_end, friction_circle, steer_rate, wheelbase:
            per-agent limits as in :class:`Limits`, each of shape ``(N,)``
            (``steer_rate`` 0 or ``None``: no steering-rate cap).
    """

    def __init__(
        self,
        paths,
        packed: PackedPaths,
        path_of_agent,
        vmax,
        amaxlat,
        amaxlon,
        v_start,
        v_end,
        friction_circle,
        steer_rate=None,
        wheelbase=None,
    ):
        path_of_agent = np.asarray(path_of_agent, dtype=np.int64)
        n = path_of_agent.size
        steer_rate = np.zeros(n) if steer_rate is None else np.broadcast_to(steer_rate, (n,))
        wheelbase = np.zeros(n) if wheelbase is None else np.broadcast_to(wheelbase, (n,))
        keys = np.column_stack(
            [
                path_of_agent,
                vmax,
                amaxlat,
                amaxlon,
                v_start,
                v_end,
                np.asarray(friction_circle, float),
                steer_rate,
                wheelbase,
            ]
        )
        unique, inverse = np.unique(keys, axis=0, return_inverse=True)
        starts, times, tables, total = [], [], [], 0
        for row in unique:
            p = int(row[0])
            limits = Limits(
                *map(float, row[1:6]),
                friction_circle=bool(row[6]),
                steer_rate=float(row[7]),
                wheelbase=float(row[8]),
            )
            profile = SpeedProfile(paths[p], limits)
            starts.append(total - int(packed.first[p]))
            times.append(profile.time)
            tables.append((profile.cap2, profile.v2_start, profile.v2_end))
            total += len(paths[p])
        inverse = inverse.reshape(-1)
        self.offset = np.asarray(starts, dtype=np.int64)[inverse]
        self.time_of_agent = np.asarray(times)[inverse]
        self.cap2, self.v2_start, self.v2_end = (np.concatenate(col) for col in zip(*tables))
        self.friction_circle = np.asarray(friction_circle, bool)
        self.any_friction = bool(self.friction_circle.any())

    def speed2(self, packed: PackedPaths, seg, s, amaxlon, amaxlat, agents=None):
        """Optimal ``v^2`` of each agent at station ``s`` on global segment ``seg``, and its slope.

        With ``agents`` (indices), the arguments are for those agents only.
        """
        offset, friction = self.offset, self.friction_circle
        if agents is not None:
            offset, friction = offset[agents], friction[agents]
        row = offset + seg
        return profile_speed2(
            s - packed.s0[seg],
            packed.length[seg],
            packed.curvature[seg],
            self.cap2[row],
            self.v2_start[row],
            self.v2_end[row],
            amaxlon,
            amaxlat,
            friction if self.any_friction else False,
        )


def track_profile(v, s, dt, amaxlon, profile_at):
    """Ride the time-optimal profile: end speed, distance and moving time of one step.

    ``profile_at(station)`` returns the profile's ``v^2`` and slope ``g``. Near the
    landing point the profile is ``v^2 = P + g*ds``, and constant acceleration drives
    ``ds = (v + w)*dt/2``, so the end speed ``w`` solves
    ``w^2 - (g*dt/2)*w - (P + g*v*dt/2) = 0``. Two passes place the landing point; on
    the profile's straight pieces (in ``v^2``) the first is already exact. Where the
    profile reaches zero within the step (the final stop), the vehicle brakes to
    rest exactly there, after ``2*r/v`` of the step. The vehicle so rides the profile
    itself, without bang-bang chatter and without lag.

    Returns ``(w, ds, moving_time)``: [m/s], [m], [s].
    """
    ds = v * dt
    for _ in range(2):
        v2_ref, g = profile_at(s + ds)
        p = v2_ref - g * ds
        half = 0.25 * g * dt
        w = half + np.sqrt(np.maximum(half * half + p + g * v * dt * 0.5, 0.0))
        w = np.clip(w, np.maximum(v - amaxlon * dt, 0.0), v + amaxlon * dt)
        ds = 0.5 * (v + w) * dt
    # Distance to where the profile reaches zero, if it does on this piece.
    falling = g < 0
    to_zero = np.where(falling, p / np.where(falling, -g, 1.0), np.inf)
    stop = (
        falling & (to_zero >= 0) & (2.0 * to_zero < v * dt) & (v * v <= 2.0 * amaxlon * to_zero * (1 + 1e-9))
    )
    moving_time = np.where(stop, 2.0 * to_zero / np.where(v > 0, v, 1.0), dt)
    return np.where(stop, 0.0, w), np.where(stop, to_zero, ds), moving_time
