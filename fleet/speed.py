"""Speed control (thesis §2.3, §2.5.2, Appendix B steps 6-10).

Two planners share the limits ``vmax``, ``amaxlat`` and ``amaxlon``:

* :func:`thesis_command`, the faithful two-case bang-bang law of eqs. (1)-(11). It
  looks one segment ahead only, so a short segment before a tight curve makes it
  arrive too fast, and it chatters around the top speed.
* :class:`SpeedProfiles`, the default: the exact time-optimal profile of a point
  mass on the whole route (the classic forward-backward pass), followed by
  :func:`track_profile` without chattering. On lines and arcs the caps are constant
  and the profile is closed form per segment, optionally under a friction circle. On
  a clothoid two caps vary along it: the lateral one, ``sqrt(amaxlat/|kappa(u)|)``,
  and the steering rate: the wheel angle ``delta = atan(l*kappa)`` must never turn
  faster than ``steer_rate``, i.e. ``v*l*|c|/(1 + (l*kappa)^2) <= steer_rate`` with
  ``c`` the clothoid's sharpness. Their forward and backward envelopes are closed form
  too (each cap minus ``2*a*u`` is convex along the clothoid, see :func:`_argmin`), so
  the constraint holds at every point of every clothoid, not just at its ends.

:func:`time_optimal_time` is the bound every experiment compares against.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np

from fleet.jit import argument, every_row, kernel
from fleet.path import PackedPaths, Path, locate_one

#: Share of the vehicle's steering rate the default profile plans to use (per agent:
#: ``AgentParams.steer_rate_margin``); the rest is left to the feedback terms.
DEFAULT_STEER_RATE_MARGIN = 0.5
_HALF_PI = 0.5 * np.pi
# Gauss-Legendre nodes for the friction-circle time integral, on [0, 1].
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(48)
_GL_NODES = 0.5 * (_GL_NODES + 1.0)
_GL_WEIGHTS = 0.5 * _GL_WEIGHTS
# ... and for a clothoid's time integral, per panel.
_PANEL_X, _PANEL_W = np.polynomial.legendre.leggauss(10)
_PANEL_X = 0.5 * (_PANEL_X + 1.0)
_PANEL_W = 0.5 * _PANEL_W
_PANELS_PER_PIECE = 6

#: One row of a profile table: one segment of one path under one set of limits.
ROW = np.dtype(
    [
        ("length", "f8"),  # segment length [m]
        ("k0", "f8"),  # curvature at its start [1/m]
        ("sharp", "f8"),  # its rate of change [1/m^2]; 0 on lines and arcs
        ("cap2", "f8"),  # constant cap [m^2/s^2]: vmax^2 and, off clothoids, the lateral cap
        ("v2_start", "f8"),  # optimal v^2 at the segment start and end [m^2/s^2]
        ("v2_end", "f8"),
        ("amaxlon", "f8"),  # [m/s^2]
        ("amaxlat", "f8"),  # as planned (margin applied) [m/s^2]
        ("friction", "b1"),  # a friction circle shares the grip
        ("friction_k", "f8"),  # the curvature it uses [1/m]
        ("variable", "b1"),  # a clothoid whose lateral and steering caps vary along it
        ("steer_k", "f8"),  # steering cap at zero curvature, rate/(l*|c|) [m/s]; 0: none
        ("wheelbase", "f8"),  # [m]
        ("lat_f", "f8"),  # where the caps' forward (backward) envelopes leave the cap [m]
        ("lat_b", "f8"),
        ("steer_f", "f8"),
        ("steer_b", "f8"),
    ]
)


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


# ----------------------------------------------------------------------------- limits


@dataclass(frozen=True)
class Limits:
    """Speed, acceleration and steering limits of one agent (thesis §2.2 assumption 7, Table 3).

    Attributes:
        vmax: top speed on straights [m/s].
        amaxlat: lateral acceleration limit [m/s^2].
        amaxlon: longitudinal acceleration and braking limit [m/s^2].
        v_start, v_end: speed at the start and the end of the route [m/s].
        friction_circle: share one friction budget between braking and cornering,
            ``a(s) = amaxlon*sqrt(1 - (v^2*kappa/amaxlat)^2)``. On a clothoid it is
            applied with the clothoid's largest curvature (and caps), which is safe and
            slightly slow: the friction-circle ODE has no closed form there.
        steer_rate, wheelbase: if ``steer_rate`` [rad/s] is set, the front wheel
            ``delta = atan(wheelbase*kappa)`` never has to turn faster than it:
            ``v*|d(delta)/ds| <= steer_rate`` on every clothoid. Lines and arcs need no
            steering motion; the curvature jumps of a line-arc chain (the thesis's
            model) would need an infinite rate, so on such a chain the constraint
            does nothing and the fit's clothoids (``networks.fit``) are what makes it
            bite.
    """

    vmax: float
    amaxlat: float
    amaxlon: float
    v_start: float = 0.0
    v_end: float = 0.0
    friction_circle: bool = False
    steer_rate: float = 0.0
    wheelbase: float = 0.0

    def __post_init__(self):
        for name in ("vmax", "amaxlat", "amaxlon"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"limit {name}={value!r} must be a positive finite number")
        for name in ("v_start", "v_end", "steer_rate", "wheelbase"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise ValueError(f"limit {name}={value!r} must be a non-negative finite number")
        if self.steer_rate > 0 and not self.wheelbase > 0:
            raise ValueError("limit steer_rate needs a positive wheelbase [m]")


# ----------------------------------------------------------------------------- the profile, per row


@kernel
def _reach(v2, distance, k, amaxlon, amaxlat, friction):
    """Highest ``v^2`` reachable after ``distance`` [m] at curvature ``k`` from ``v2``, and
    its slope ``d(v^2)/d(distance)``.

    Without a friction circle ``v^2`` grows by ``2*amaxlon*distance``. With it, on a
    curve, ``w = v^2*|k|/amaxlat`` obeys ``dw/ds = c*sqrt(1 - w^2)`` with
    ``c = 2*amaxlon*|k|/amaxlat``, so ``w = sin(asin(w0) + c*distance)`` up to ``w = 1``,
    the curve's top speed.
    """
    if not friction or k == 0.0:
        return v2 + 2.0 * amaxlon * distance, 2.0 * amaxlon
    ak = abs(k)
    cap2 = amaxlat / ak
    w0 = min(max(v2 / cap2, 0.0), 1.0)
    theta = min(math.asin(w0) + 2.0 * amaxlon * ak / amaxlat * distance, _HALF_PI)
    return cap2 * math.sin(theta), 2.0 * amaxlon * math.cos(theta)


@kernel
def _lateral_cap2(row, u):
    """Lateral cap ``amaxlat/|kappa(u)|`` on a clothoid row, and its slope in ``u``."""
    kappa = row.k0 + row.sharp * u
    if kappa == 0.0:
        return np.inf, 0.0
    cap = row.amaxlat / abs(kappa)
    return cap, -cap * row.sharp / kappa


@kernel
def _steer_cap2(row, u):
    """Steering-rate cap ``(steer_k*(1 + (l*kappa)^2))^2`` on a clothoid row, and its slope."""
    if row.steer_k <= 0.0:
        return np.inf, 0.0
    kappa = row.k0 + row.sharp * u
    lk = row.wheelbase * kappa
    v = row.steer_k * (1.0 + lk * lk)
    return v * v, 4.0 * v * row.steer_k * row.wheelbase * lk * row.sharp


@kernel
def _envelopes(row, u, best, slope):
    """Lower ``(best, slope)`` by the forward and backward envelopes of a clothoid row's
    variable caps at ``u``. Forward, ``min over w <= u of cap2(w) + 2a(u - w)``: the cap
    itself up to its ``*_f`` point, then a ramp at ``2a`` from there; backward the
    mirror image (:func:`_argmin`)."""
    two_a = 2.0 * row.amaxlon
    for which in range(2):
        stop_f = row.lat_f if which == 0 else row.steer_f
        stop_b = row.lat_b if which == 0 else row.steer_b
        w = min(max(min(u, stop_f), 0.0), row.length)
        cap, cap_slope = _lateral_cap2(row, w) if which == 0 else _steer_cap2(row, w)
        value = cap + two_a * (u - w)
        if value < best:
            best, slope = value, (cap_slope if u < stop_f else two_a)
        w = min(max(max(u, stop_b), 0.0), row.length)
        cap, cap_slope = _lateral_cap2(row, w) if which == 0 else _steer_cap2(row, w)
        value = cap + two_a * (w - u)
        if value < best:
            best, slope = value, (cap_slope if u > stop_b else -two_a)
    return best, slope


@kernel
def _speed2(row, u, v2_start, v2_end):
    """:func:`row_speed2` with the row's end values replaced (the passes leave one open)."""
    forward, up = _reach(v2_start, u, row.friction_k, row.amaxlon, row.amaxlat, row.friction)
    backward, down = _reach(v2_end, row.length - u, row.friction_k, row.amaxlon, row.amaxlat, row.friction)
    best, slope = row.cap2, 0.0
    if forward < best:
        best, slope = forward, up
    if backward < best:
        best, slope = backward, -down
    if row.variable:
        best, slope = _envelopes(row, u, best, slope)
    return best, slope


@kernel
def row_speed2(row, u):
    """``v^2`` [m^2/s^2] of the time-optimal profile at ``u`` [m] into a row, and its slope
    ``d(v^2)/du``: the least of the constant cap, the ramps from both ends
    (:func:`_reach`) and, on a clothoid, the variable caps' envelopes. ``u`` beyond the
    row extrapolates its ramps, which keeps the landing model of :func:`track_profile`
    exact on the final stop."""
    return _speed2(row, u, row.v2_start, row.v2_end)


@kernel
def _speed2_batch(rows, index, u, v2_out, slope_out):
    for i in range(index.size):
        v2_out[i], slope_out[i] = row_speed2(rows[index[i]], u[i])


@kernel
def _cap_at(row, u):
    """The least cap of a row at ``u`` [m^2/s^2]: its constant cap and, on a clothoid,
    the variable caps themselves."""
    cap = row.cap2
    if row.variable:
        cap = min(cap, _lateral_cap2(row, u)[0], _steer_cap2(row, u)[0])
    return cap


@kernel
def _envelope_stop(row, steer, sign):
    """Where a variable cap's forward (``sign`` -1) or backward (+1) envelope leaves the
    cap: the least point of ``cap2(u) + sign*2a*u``. That function is convex along a
    clothoid whose curvature keeps its sign (``1/|kappa|`` and ``(1 + (l*kappa)^2)^2``
    are convex in ``u``), so its slope, increasing, has one root or none: an end if
    the slope has one sign there (probed just inside, where a cap that is infinite at
    zero curvature has its one-sided slope), else bisection to rounding."""
    two_a = sign * 2.0 * row.amaxlon
    lo, hi = 0.0, row.length
    inside = 1e-9 * row.length
    slope_lo = (_steer_cap2(row, lo + inside) if steer else _lateral_cap2(row, lo + inside))[1]
    if slope_lo + two_a >= 0.0:
        return lo
    slope_hi = (_steer_cap2(row, hi - inside) if steer else _lateral_cap2(row, hi - inside))[1]
    if slope_hi + two_a <= 0.0:
        return hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        slope = (_steer_cap2(row, mid) if steer else _lateral_cap2(row, mid))[1]
        if slope + two_a < 0.0:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-12 * max(1.0, hi):
            break
    return 0.5 * (lo + hi)


@kernel
def _variable_row_time(row):
    """Time [s] to drive a clothoid row on its profile: ``int du/v(u)`` by Gauss-Legendre
    over the pieces between the points where the envelopes change form, each in
    ``_PANELS_PER_PIECE`` panels. The first and last panels of the row are integrated
    in ``u = t^2`` (from their outer end), which removes the ``1/sqrt(u)`` singularity of
    a start or a stop at rest."""
    cuts = np.array([0.0, row.lat_f, row.lat_b, row.steer_f, row.steer_b, row.length])
    cuts = np.sort(np.minimum(np.maximum(cuts, 0.0), row.length))
    total = 0.0
    last_piece = cuts.size - 2
    while last_piece > 0 and cuts[last_piece + 1] <= cuts[last_piece]:
        last_piece -= 1
    first_piece = 0
    while first_piece < last_piece and cuts[first_piece + 1] <= cuts[first_piece]:
        first_piece += 1
    for p in range(first_piece, last_piece + 1):
        a, b = cuts[p], cuts[p + 1]
        if b <= a:
            continue
        h = (b - a) / _PANELS_PER_PIECE
        for q in range(_PANELS_PER_PIECE):
            lo, hi = a + q * h, a + (q + 1) * h
            at_start = p == first_piece and q == 0
            at_end = p == last_piece and q == _PANELS_PER_PIECE - 1
            for j in range(_PANEL_X.size):
                t = _PANEL_X[j]
                if at_start:
                    uu, jac = lo + (hi - lo) * t * t, 2.0 * (hi - lo) * t
                elif at_end:
                    uu, jac = hi - (hi - lo) * t * t, 2.0 * (hi - lo) * t
                else:
                    uu, jac = lo + (hi - lo) * t, hi - lo
                v2, _ = row_speed2(row, uu)
                if v2 > 0.0:
                    total += _PANEL_W[j] * jac / math.sqrt(v2)
    return total


@kernel
def _constant_row_time(row):
    """Time [s] to drive one line or arc row on its profile ``min(cap, forward, backward)``,
    in closed form (a friction-circle curve by Gauss-Legendre in the angle variable)."""
    a, length, k = row.amaxlon, row.length, row.friction_k
    v2_start, v2_end, cap2 = row.v2_start, row.v2_end, row.cap2
    if not (row.friction and k != 0.0):
        peak2 = min(cap2, 0.5 * (v2_start + v2_end) + a * length)
        peak = math.sqrt(peak2)
        cruise = length - (2.0 * peak2 - v2_start - v2_end) / (2.0 * a)
        return (2.0 * peak - math.sqrt(v2_start) - math.sqrt(v2_end)) / a + max(cruise, 0.0) / peak
    # Friction circle on a curve: v^2 = cap2*sin(theta), theta linear in s with slope c.
    cap2 = min(cap2, row.amaxlat / abs(k))
    c = 2.0 * a * abs(k) / row.amaxlat
    th_f = math.asin(min(v2_start / cap2, 1.0))
    th_b = math.asin(min(v2_end / cap2, 1.0))
    meet = (th_b - th_f + c * length) / (2.0 * c)  # where forward meets backward
    theta_meet = th_f + c * meet
    if theta_meet >= _HALF_PI:
        accel_len, decel_len = (_HALF_PI - th_f) / c, (_HALF_PI - th_b) / c
        end_f = end_b = _HALF_PI
    else:
        accel_len, decel_len = meet, length - meet
        end_f = end_b = theta_meet
    time = max(length - accel_len - decel_len, 0.0) / math.sqrt(cap2)
    for th0, th1 in ((th_f, end_f), (th_b, end_b)):
        span = th1 - th0
        if span > 0:
            # theta = th0 + span*u^2 removes the 1/sqrt(theta) singularity at rest.
            acc = 0.0
            for j in range(_GL_NODES.size):
                u = _GL_NODES[j]
                acc += _GL_WEIGHTS[j] * 2.0 * span * u / math.sqrt(cap2 * math.sin(th0 + span * u * u))
            time += acc / c
    return time


@kernel
def _build(rows, v2_first, v2_last, times):
    """Finish a path's profile table in place: the variable caps' envelope points, the
    joint values from the forward pass (from ``v2_first``) and the backward pass (from
    ``v2_last``), each joint's ``v^2`` the least that either side reaches, and each
    row's time [s] into ``times``."""
    n = rows.size
    for i in range(n):
        row = rows[i]
        if row.variable:
            row.lat_f, row.lat_b = _envelope_stop(row, False, -1.0), _envelope_stop(row, False, 1.0)
            if row.steer_k > 0.0:
                row.steer_f, row.steer_b = _envelope_stop(row, True, -1.0), _envelope_stop(row, True, 1.0)
    v2 = np.empty(n + 1)
    v2[0] = min(_cap_at(rows[0], 0.0), v2_first)
    for i in range(1, n):
        v2[i] = min(_cap_at(rows[i - 1], rows[i - 1].length), _cap_at(rows[i], 0.0))
    v2[n] = min(_cap_at(rows[n - 1], rows[n - 1].length), v2_last)
    for i in range(n):  # forward, the far end left open
        v2[i + 1] = min(v2[i + 1], _speed2(rows[i], rows[i].length, v2[i], np.inf)[0])
    for i in range(n - 1, -1, -1):  # backward
        v2[i] = min(v2[i], _speed2(rows[i], 0.0, np.inf, v2[i + 1])[0])
    for i in range(n):
        row = rows[i]
        row.v2_start, row.v2_end = v2[i], v2[i + 1]
        times[i] = _variable_row_time(row) if row.variable else _constant_row_time(row)


def _rows(path: Path, limits: Limits) -> np.ndarray:
    """The profile table of ``path`` under ``limits``: geometry, limits and caps per
    segment (:data:`ROW`); :func:`_build` adds the rest."""
    rows = np.zeros(len(path), dtype=ROW)
    rows["length"], rows["k0"], rows["sharp"] = path.lengths, path.curvatures, path.sharpness
    rows["amaxlon"], rows["amaxlat"], rows["wheelbase"] = limits.amaxlon, limits.amaxlat, limits.wheelbase
    rows["friction"] = limits.friction_circle
    k0, k1 = path.curvatures, path.curvature_ends
    k_max = np.maximum(np.abs(k0), np.abs(k1))
    with np.errstate(divide="ignore"):
        lateral2 = np.where(k_max > 0, limits.amaxlat / np.where(k_max > 0, k_max, 1.0), np.inf)
    rows["cap2"] = np.minimum(limits.vmax**2, lateral2)
    rows["friction_k"] = np.where(np.abs(k0) >= np.abs(k1), k0, k1)
    clothoid = path.sharpness != 0.0
    if limits.steer_rate > 0:
        sharp = np.abs(np.where(clothoid, path.sharpness, 1.0))
        rows["steer_k"] = np.where(clothoid, limits.steer_rate / (limits.wheelbase * sharp), 0.0)
    # The friction-circle ODE has no closed form on a clothoid, and a clothoid that crosses
    # zero curvature has a non-convex lateral cap: those take their worst case, constant.
    crossing = k0 * k1 < 0
    worst = clothoid & (crossing | limits.friction_circle)
    least_k = np.where(crossing, 0.0, np.minimum(np.abs(k0), np.abs(k1)))
    steer_min = rows["steer_k"] * (1.0 + (limits.wheelbase * least_k) ** 2)
    with np.errstate(divide="ignore"):
        steer_cap2 = np.where(rows["steer_k"] > 0, steer_min**2, np.inf)
    rows["cap2"] = np.where(worst, np.minimum(rows["cap2"], steer_cap2), rows["cap2"])
    rows["variable"] = clothoid & ~worst
    rows["cap2"] = np.where(rows["variable"], limits.vmax**2, rows["cap2"])
    return rows


class SpeedProfile:
    """The exact time-optimal speed profile of one path under :class:`Limits`.

    Per segment a row of :data:`ROW` keeps the caps and the optimal ``v^2`` at both ends
    (``v2_start``, ``v2_end``), from a forward pass from the start speed and a backward
    pass from the end speed over the joints. Inside a segment, ``v(s)^2`` is the least
    of the caps and the ramps to both ends (:func:`row_speed2`), in closed form: the
    profile is exact, not sampled.
    """

    def __init__(self, path: Path, limits: Limits):
        self.path, self.limits = path, limits
        self.rows = _rows(path, limits)
        self.segment_times = np.empty(len(path))
        _build(self.rows, limits.v_start**2, limits.v_end**2, self.segment_times)

    @property
    def time(self) -> float:
        """Traversal time of the profile [s]: the time-optimal bound."""
        return float(self.segment_times.sum())

    def speed2(self, s):
        """Optimal ``v^2`` [m^2/s^2] and its slope ``d(v^2)/ds`` at stations ``s`` [m]."""
        s = np.clip(np.atleast_1d(np.asarray(s, float)), 0.0, self.path.length)
        idx = self.path.segment_index(s).astype(np.int64)
        v2, slope = np.empty(s.shape), np.empty(s.shape)
        _speed2_batch(self.rows, idx, np.ascontiguousarray(s - self.path.starts[idx]), v2, slope)
        return v2, slope

    def speed(self, s):
        """Optimal speed [m/s] at stations ``s`` [m]."""
        return np.sqrt(np.maximum(self.speed2(s)[0], 0.0))


def time_optimal_time(path: Path, limits: Limits) -> float:
    """Time-optimal traversal time [s] of ``path`` for a point mass under ``limits``,
    including, with ``limits.steer_rate``, a front wheel that turns no faster than that.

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
            (``steer_rate`` 0 or ``None``: no steering-rate constraint).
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
        limits = (
            vmax,
            amaxlat,
            amaxlon,
            v_start,
            v_end,
            np.asarray(friction_circle, float),
            steer_rate,
            wheelbase,
        )
        keys = np.column_stack([path_of_agent, *np.broadcast_arrays(*limits)])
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
            tables.append(profile.rows)
            total += len(paths[p])
        inverse = inverse.reshape(-1)
        self.offset = np.asarray(starts, dtype=np.int64)[inverse]
        self.time_of_agent = np.asarray(times)[inverse]
        self.rows = np.concatenate(tables) if tables else np.zeros(0, dtype=ROW)

    def subset(self, idx) -> SpeedProfiles:
        """The profiles of agents ``idx`` only (their tables shared)."""
        out = copy.copy(self)
        out.offset, out.time_of_agent = self.offset[idx], self.time_of_agent[idx]
        return out

    def speed2(self, packed: PackedPaths, seg, s, agents=None):
        """Optimal ``v^2`` of each agent at station ``s`` on global segment ``seg``, and its slope.

        With ``agents`` (indices), the arguments are for those agents only. One
        compiled pass over the batch (:func:`row_speed2` per agent).
        """
        offset = self.offset if agents is None else self.offset[agents]
        seg = np.asarray(seg, dtype=np.int64)
        row = np.ascontiguousarray(offset + seg)
        u = argument(np.asarray(s, float) - packed.s0[seg], row.shape)
        v2, slope = np.empty(row.shape), np.empty(row.shape)
        _speed2_batch(self.rows, row.reshape(-1), u.reshape(-1), v2.reshape(-1), slope.reshape(-1))
        return v2, slope


@kernel
def _track_profile_batch(v, s, seg, dt, amaxlon, offset, rows, s0, length, path_of, first, last, active,
                         w_out, ds_out, time_out):  # fmt: skip
    """:func:`track_profile` per agent, in one pass: agent ``i`` on its profile's rows from
    ``offset[i]``, each landing point located from ``seg[i]`` (:func:`locate_one`); an
    agent not ``active`` is not planned (NaN)."""
    for i in range(v.size):
        vi, si, ai = v[i], s[i], amaxlon[i]
        if not active[i]:
            w_out[i] = ds_out[i] = time_out[i] = math.nan
            continue
        ds = vi * dt
        p = g = w = 0.0
        for _ in range(2):
            station = si + ds
            k = locate_one(seg[i], station, s0, length, path_of, first, last)
            v2_ref, g = row_speed2(rows[offset[i] + k], station - s0[k])
            p = v2_ref - g * ds
            half = 0.25 * g * dt
            w = half + math.sqrt(max(half * half + p + g * vi * dt * 0.5, 0.0))
            w = min(max(w, max(vi - ai * dt, 0.0)), vi + ai * dt)
            ds = 0.5 * (vi + w) * dt
        moving = dt
        if g < 0:
            to_zero = p / -g
            if to_zero >= 0 and 2.0 * to_zero < vi * dt and vi * vi <= 2.0 * ai * to_zero * (1 + 1e-9):
                w, ds, moving = 0.0, to_zero, 2.0 * to_zero / (vi if vi > 0 else 1.0)
        w_out[i], ds_out[i], time_out[i] = w, ds, moving


def track_profile_batch(v, s, seg, dt, amaxlon, packed: PackedPaths, profiles: SpeedProfiles, active=None):
    """:func:`track_profile` for every agent on ``profiles`` in one compiled pass, each
    landing point located from the agent's segment ``seg``: what the agents run
    (``track_profile`` is its plain reference, the tests hold them equal). Agents not
    ``active`` (a mask; default all) do no work: their plan is NaN."""
    n = np.size(v)
    out = [np.empty(n) for _ in range(3)]
    _track_profile_batch(
        argument(v, n), argument(s, n), argument(seg, n, np.int64), float(dt), argument(amaxlon, n),
        profiles.offset, profiles.rows, packed.s0, packed.length, packed.path_of, packed.first, packed.last,
        every_row(active, n), *out,
    )  # fmt: skip
    return tuple(out)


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
