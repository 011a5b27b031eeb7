"""Paths as tangent chains of lines, arcs and clothoids (thesis §2.2, §2.5.1).

A segment has a start pose, a length and a curvature that is linear in arc length:
``kappa(u) = k0 + c*u`` with ``c = (k1 - k0)/length``. ``c = 0`` is the thesis's line
(``k0 = 0``) or circular arc; ``c != 0`` is a clothoid (an Euler spiral, OpenDRIVE's
``spiral``), the transition that lets curvature, and so the steering wheel, change
continuously. A path is a chain of segments that join without a gap or a heading
jump (§2.2 assumption 2).

Geometry is exact: where the thesis samples the path every ``dels`` = 0.05 m by
forward Euler (Appendix B steps 1-2) and searches the sampled points for the closest
one (Appendix B step 4), this module evaluates every segment in closed form or, on a
clothoid, by Gauss-Legendre quadrature of the Fresnel-type integral
``int_0^s exp(i*(k0*u + c*u^2/2)) du`` that is exact to rounding (see
:func:`clothoid_offsets`), and projects onto segments exactly.

Many paths pack into one :class:`PackedPaths` so that a batch of agents, each on its
own path, is served by array lookups with a global segment index per agent.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from fleet.jit import argument, every_row, inline, kernel

#: Joints must meet to this distance [m] and heading [rad] to count as tangent.
JOINT_POSITION_TOLERANCE = 1e-6
JOINT_HEADING_TOLERANCE = 1e-6
KINDS = ("line", "arc", "clothoid")

_TWO_PI = 2.0 * np.pi
#: What the projection needs of a segment, in one record (one cache line) per segment:
#: its midpoint frame and curvature there, its sharpness, length and start station.
FRAME = np.dtype(
    [
        ("xm", "f8"),
        ("ym", "f8"),
        ("cos_hm", "f8"),
        ("sin_hm", "f8"),
        ("k_mid", "f8"),
        ("sharp", "f8"),
        ("length", "f8"),
        ("s0", "f8"),
    ]
)
# Gauss-Legendre, 10 nodes on [-1, 1]: the positive half (the rule is symmetric).
_GL_X, _GL_W = (a[5:].copy() for a in np.polynomial.legendre.leggauss(10))
#: A quadrature panel of half-length ``h`` keeps ``max|kappa|*h`` and ``|c|*h^2/2`` within
#: these [rad]; there the 10-node rule's error is below 1e-13 of the panel length
#: (measured against a 120-node rule).
_PANEL_LINEAR_PHASE = 1.5
_PANEL_QUADRATIC_PHASE = 0.5


class PathError(ValueError):
    """A path that cannot be built: names the segment and what is wrong."""


def wrap_angle(angle):
    """Wrap an angle [rad] to [-pi, pi] (rounding to the nearest turn; fast in the step)."""
    angle = np.asarray(angle, dtype=float)
    return angle - _TWO_PI * np.rint(angle / _TWO_PI)


# ----------------------------------------------------------------------------- scalar geometry


@inline
def half_turn_sinc(half):
    """``sinc(h) = sin(h)/h`` and its slope ``d sinc/dh`` at half a turn ``h`` [rad]: a step
    along an arc turning by ``2h`` moves by the chord ``d*sinc(h)`` at the heading half-way
    through (eqs. 17-20 exactly). Below ``|h| = 0.1`` (a step's usual turn) their
    series, exact to rounding there and cheaper."""
    if abs(half) > 0.1:
        inv = 1.0 / half
        sinc = math.sin(half) * inv
        return sinc, (math.cos(half) - sinc) * inv
    h2 = half * half
    sinc = 1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0 - h2 * (1.0 / 5040.0 - h2 / 362880.0)))
    slope = -half * (1.0 / 3.0 - h2 * (1.0 / 30.0 - h2 * (1.0 / 840.0 - h2 / 45360.0)))
    return sinc, slope


@kernel
def arc_offsets(s, k):
    """Local displacement ``(forward, left)`` [m] after arc length ``s`` [m] at constant
    curvature ``k`` [1/m]: the chord ``s*sinc(k s/2)`` (:func:`half_turn_sinc`) at half
    the turn, ``sin(k s)/k`` and ``(1 - cos(k s))/k`` written so that they stay exact
    as ``k -> 0`` (a line)."""
    half = 0.5 * k * s
    chord = s * half_turn_sinc(half)[0]
    return chord * math.cos(half), chord * math.sin(half)


@kernel
def clothoid_offsets(s, k0, c):
    """Local displacement ``(forward, left)`` [m] after arc length ``s`` [m] (either sign)
    from a pose whose curvature is ``k0`` [1/m] and changes at ``c`` [1/m^2].

    This is ``int_0^s (cos, sin)(k0*u + c*u^2/2) du``, a generalized Fresnel integral.
    Each panel is integrated in the frame of its middle, where the phase is
    ``km*v + c*v^2/2`` with ``km`` the curvature there: paired nodes ``+-v`` give
    ``2*cos(km*v)*exp(i*c*v^2/2)``, so the rule needs no difference of large Fresnel
    values and has no cancellation near an arc (``c -> 0``) or a line. Panels turn at
    most ``_PANEL_HALF_TURN`` either side of their middle, where 8 nodes are exact to
    rounding; a junction's transition is one panel. ``c = 0`` is :func:`arc_offsets`.
    """
    if c == 0.0:
        return arc_offsets(s, k0)
    k1 = k0 + c * s
    linear = max(abs(k0), abs(k1)) * abs(s) / (2.0 * _PANEL_LINEAR_PHASE)
    quadratic = abs(s) * math.sqrt(abs(c) / (8.0 * _PANEL_QUADRATIC_PHASE))
    panels = max(1, int(math.ceil(max(linear, quadratic))))
    h = 0.5 * s / panels
    forward, left = 0.0, 0.0
    for p in range(panels):
        um = (2 * p + 1) * h
        km = k0 + c * um
        cos_sum, sin_sum = 0.0, 0.0
        for j in range(_GL_X.size):
            v = h * _GL_X[j]
            weight = 2.0 * _GL_W[j] * math.cos(km * v)
            q = 0.5 * c * v * v
            cos_sum += weight * math.cos(q)
            sin_sum += weight * math.sin(q)
        theta = k0 * um + 0.5 * c * um * um
        ct, st = math.cos(theta), math.sin(theta)
        forward += h * (cos_sum * ct - sin_sum * st)
        left += h * (cos_sum * st + sin_sum * ct)
    return forward, left


@kernel
def advance(x, y, heading, s, k0, c):
    """Pose ``(x, y, heading)`` after driving ``s`` [m] from ``(x, y, heading)`` on a
    segment of start curvature ``k0`` [1/m] and sharpness ``c`` [1/m^2]."""
    forward, left = clothoid_offsets(s, k0, c)
    ch, sh = math.cos(heading), math.sin(heading)
    return x + forward * ch - left * sh, y + forward * sh + left * ch, heading + k0 * s + 0.5 * c * s * s


@kernel
def _advance_batch(x, y, heading, s, k0, c, out_x, out_y, out_h):
    for i in range(x.size):
        out_x[i], out_y[i], out_h[i] = advance(x[i], y[i], heading[i], s[i], k0[i], c[i])


def advance_pose(x, y, heading, distance, curvature, sharpness=0.0):
    """Poses after driving ``distance`` [m] from ``(x, y, heading)`` at ``curvature`` [1/m]
    changing at ``sharpness`` [1/m^2] (0: a line or an arc); arrays broadcast."""
    values = (x, y, heading, distance, curvature, sharpness)
    arrays = np.broadcast_arrays(*(np.asarray(v, float) for v in values))
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a).reshape(-1) for a in arrays]
    out = [np.empty(flat[0].size) for _ in range(3)]
    _advance_batch(*flat, *out)
    return tuple(o.reshape(shape) for o in out)


# ----------------------------------------------------------------------------- projection


@kernel
def _project_one(g, px, py, frames):
    """Exact projection of ``(px, py)`` onto global segment ``g``, clamped to its ends.

    Works in the frame of the segment's midpoint, which covers arcs that sweep up to a
    full turn: on a line or an arc the foot point's arc length from the midpoint is
    ``atan2(k dx, 1 - k dy)/k`` (in (-pi/|k|, pi/|k|]) and the signed offset
    ``(1 - radial)/k``, both written to stay exact as ``k -> 0``. On a clothoid that
    projection onto the osculating circle of the midpoint starts Newton's method on
    ``(P - C(u)).T(u) = 0``, whose derivative is ``-(1 - kappa(u)*e)``; it converges
    to rounding in two or three steps. Off the ends, the closest point is the nearer
    endpoint. Returns ``(s, e, distance, side)`` with ``side`` +1 (-1) where the foot
    point is clamped at the segment's end (start), else 0: decided here, not by
    comparing stations, which round off on long routes. ``frames`` is
    :attr:`PackedPaths.frames`, one record of :data:`FRAME` per segment.
    """
    f = frames[g]
    half = 0.5 * f.length
    k, c = f.k_mid, f.sharp
    rx, ry = px - f.xm, py - f.ym
    dx = rx * f.cos_hm + ry * f.sin_hm
    dy = -rx * f.sin_hm + ry * f.cos_hm
    one_minus = 1.0 - k * dy
    ds = math.atan2(k * dx, one_minus) / k if abs(k) > 1e-12 else dx
    if c == 0.0:
        radial = math.sqrt((k * dx) ** 2 + one_minus**2)
        e = (2.0 * dy - k * (dx * dx + dy * dy)) / (1.0 + radial)  # (1 - radial)/k
        if abs(ds) < half:
            return f.s0 + half + ds, e, abs(e), 0
        u = half if ds > 0 else -half
        forward, left = arc_offsets(u, k)
        turn = k * u
        ox, oy = dx - forward, dy - left
        side = 1 if ds > 0 else -1
        e = -ox * math.sin(turn) + oy * math.cos(turn)
        return (f.s0 + f.length if side > 0 else f.s0), e, math.hypot(ox, oy), side
    return _project_clothoid(dx, dy, ds, half, k, c, f.s0)


@kernel
def _project_clothoid(dx, dy, ds, half, k, c, s0):
    """:func:`_project_one` on a clothoid, from the foot point ``ds`` on the midpoint's
    osculating circle, in the midpoint frame (``dx``, ``dy``): Newton's method on
    ``(P - C(u)).T(u) = 0``, whose derivative is ``-(1 - kappa(u)*e)``. Kept apart so that
    the line and arc path stays small enough to inline."""
    u = min(max(ds, -half), half)
    along, e, ox, oy = 0.0, 0.0, 0.0, 0.0
    for _ in range(20):
        forward, left = clothoid_offsets(u, k, c)
        phi = k * u + 0.5 * c * u * u
        cp, sp = math.cos(phi), math.sin(phi)
        ox, oy = dx - forward, dy - left
        along = ox * cp + oy * sp
        e = -ox * sp + oy * cp
        slope = max(1.0 - (k + c * u) * e, 0.25)  # damped far off a tight turn
        new = min(max(u + along / slope, -half), half)
        if abs(new - u) <= 1e-13 * (1.0 + half):
            break
        u = new
    side = 0
    if u >= half and along > 0:
        side = 1
    elif u <= -half and along < 0:
        side = -1
    distance = math.hypot(ox, oy) if side != 0 else abs(e)
    s = s0 + 2.0 * half if side > 0 else (s0 if side < 0 else s0 + half + u)
    return s, e, distance, side


#: Slack [m] on :func:`closest_in_span`'s bound, far above the rounding of a projection.
_BOUND_SLACK = 1e-9


@kernel
def closest_in_span(first, last, px, py, frames, likely=-1):
    """The closest point to ``(px, py)`` over global segments ``first..last``: ``(s, e,
    segment)``; of equally close segments, the first. For kernels.

    With ``likely``, a segment in the span near the point, its distance bounds the search:
    a segment whose midpoint is farther than that plus its half-length cannot be closer
    (no point of it is nearer than its midpoint less half its arc), and is not projected.
    The answer is the full search's."""
    bound = np.inf
    if first <= likely <= last:
        bound = _project_one(likely, px, py, frames)[2] + _BOUND_SLACK
    best_s, best_e, best_d, best = 0.0, 0.0, np.inf, first
    for g in range(first, last + 1):
        f = frames[g]
        if math.hypot(px - f.xm, py - f.ym) - 0.5 * f.length > bound:
            continue
        s, e, d, _ = _project_one(g, px, py, frames)
        if d < best_d:
            best_s, best_e, best_d, best = s, e, d, g
    return best_s, best_e, best


@kernel
def _project_spans(first, last, x, y, frames, s_out, e_out, seg_out):
    for i in range(first.size):
        s_out[i], e_out[i], seg_out[i] = closest_in_span(first[i], last[i], x[i], y[i], frames)


@inline
def wrap_one(angle):
    """:func:`wrap_angle` of one angle, for kernels."""
    return angle - _TWO_PI * np.rint(angle / _TWO_PI)


@inline
def heading_one(g, s, s0, h0, k0, sharpness):
    """:meth:`PackedPaths.heading` at station ``s`` of global segment ``g``, for kernels."""
    u = s - s0[g]
    return h0[g] + u * (k0[g] + 0.5 * sharpness[g] * u)


@inline
def curvature_one(g, s, s0, k0, sharpness):
    """:meth:`PackedPaths.curvature_at` at station ``s`` of global segment ``g``, for kernels."""
    return k0[g] + sharpness[g] * (s - s0[g])


@inline
def locate_one(g, s, s0, length, path_of, first, last):
    """The segment holding station ``s`` on the path of global segment ``g``, walked to from
    ``g``: at a joint, the segment that starts there; before the start or past the end,
    the first or last segment."""
    p = path_of[g]
    while g < last[p] and s >= s0[g] + length[g]:
        g += 1
    while g > first[p] and s < s0[g]:
        g -= 1
    return g


@kernel
def _locate(seg, s, s0, length, path_of, first, last):
    """:func:`locate_one` for each agent's ``seg``, in place."""
    for i in range(seg.size):
        seg[i] = locate_one(seg[i], s[i], s0, length, path_of, first, last)


@kernel
def _track_pose(seg, x, y, heading, s, e, frames, path_of, first, last, s0, h0, k0, sharpness, clothoid,
                active, seg_out, s_out, e_out, heading_error_out):  # fmt: skip
    """:meth:`PackedPaths.track_pose` in one pass: the incremental projection for each
    ``active`` agent (the others keep their ``seg``, ``s`` and ``e``), then every agent's heading
    error against the path there, as :meth:`PackedPaths.heading` and :func:`wrap_angle`
    give it (lines and arcs by their own formula, as there)."""
    for i in range(seg.size):
        g = seg[i]
        if active[i]:  # Appendix B step 4: forward (then back) while the foot point is clamped
            px, py = x[i], y[i]  # at the segment's end (start) and the next segment is no further
            s_i, e_i, d, side = _project_one(g, px, py, frames)
            p = path_of[g]
            for step in (1, -1):
                while side == step and g != (last[p] if step > 0 else first[p]):
                    s_c, e_c, d_c, side_c = _project_one(g + step, px, py, frames)
                    if d_c > d:
                        break
                    s_i, e_i, d, side, g = s_c, e_c, d_c, side_c, g + step
            s_out[i], e_out[i] = s_i, e_i
        else:
            s_out[i], e_out[i] = s[i], e[i]
        seg_out[i] = g
        u = s_out[i] - s0[g]
        path_heading = h0[g] + u * (k0[g] + 0.5 * sharpness[g] * u) if clothoid else h0[g] + u * k0[g]
        heading_error_out[i] = wrap_one(heading[i] - path_heading)


# ----------------------------------------------------------------------------- segments and paths


@dataclass(frozen=True)
class Segment:
    """A line, circular arc or clothoid with a start pose.

    Attributes:
        x, y: start position [m].
        heading: start heading [rad], counter-clockwise from +x.
        length: arc length [m], positive.
        curvature: signed curvature at the start [1/m], positive turns left (thesis ``rho``).
        curvature_end: signed curvature at the end [1/m]; equal to ``curvature`` (the
            default) for a line or an arc.
    """

    x: float
    y: float
    heading: float
    length: float
    curvature: float
    curvature_end: float | None = field(default=None)

    def __post_init__(self):
        if self.curvature_end is None:
            object.__setattr__(self, "curvature_end", self.curvature)

    @property
    def sharpness(self) -> float:
        """Rate of change of curvature along the segment [1/m^2]; 0 on lines and arcs."""
        if self.curvature_end == self.curvature:
            return 0.0
        return (self.curvature_end - self.curvature) / self.length

    @property
    def kind(self) -> str:
        """``"line"``, ``"arc"`` or ``"clothoid"``."""
        if self.curvature_end != self.curvature:
            return "clothoid"
        return "arc" if self.curvature != 0.0 else "line"

    def pose(self, s):
        """Exact ``(x, y, heading)`` at arc length ``s`` [m] from the segment start."""
        return advance_pose(self.x, self.y, self.heading, s, self.curvature, self.sharpness)

    def position(self, s):
        """Position ``(x, y)`` [m] at arc length ``s`` [m] from the segment start."""
        x, y, _ = self.pose(s)
        return x, y

    def heading_at(self, s):
        """Heading [rad] at arc length ``s`` [m] from the segment start (not wrapped)."""
        s = np.asarray(s, float)
        return self.heading + self.curvature * s + 0.5 * self.sharpness * s * s

    def curvature_at(self, s):
        """Curvature [1/m] at arc length ``s`` [m] from the segment start."""
        return self.curvature + self.sharpness * np.asarray(s, float)

    def end_pose(self) -> tuple[float, float, float]:
        """Pose ``(x, y, heading)`` at the segment's end (scalar: paths are built often)."""
        return advance(self.x, self.y, self.heading, self.length, self.curvature, self.sharpness)


def chain(x: float, y: float, heading: float, pieces: Sequence[tuple]) -> Path:
    """Build a tangent :class:`Path` from a start pose and pieces ``(length, curvature)``
    (a line or an arc) or ``(length, curvature_start, curvature_end)`` (a clothoid)."""
    segments = []
    for piece in pieces:
        length, k0 = float(piece[0]), float(piece[1])
        k1 = float(piece[2]) if len(piece) > 2 else k0
        segment = Segment(x, y, heading, length, k0, k1)
        segments.append(segment)
        if length > 0:
            x, y, heading = segment.end_pose()
    return Path(segments)


def appendix_c_path() -> Path:
    """The reference path of Appendix C and Figures 20-21 (THESIS.md §1).

    10 m straight at heading 0, a quarter circle of radius 2 m (curvature 0.5) and
    10 m straight at heading pi/2, from (0, 0) to (12, 12).
    """
    return chain(0.0, 0.0, 0.0, [(10.0, 0.0), (2 * math.pi * 2 / 4, 0.5), (10.0, 0.0)])


class Path:
    """A tangent chain of segments with exact station geometry.

    Stations ``s`` run from 0 at the start of the first segment to :attr:`length`.
    Raises :class:`PathError` naming the segment for a non-positive or non-finite
    length or curvature, or a joint with a gap or a heading jump.
    """

    def __init__(self, segments: Sequence[Segment]):
        segments = list(segments)
        if not segments:
            raise PathError("path has no segments: give at least one line, arc or clothoid")
        for i, seg in enumerate(segments):
            values = (seg.x, seg.y, seg.heading, seg.length, seg.curvature, seg.curvature_end)
            if not all(np.isfinite(values)):
                raise PathError(f"segment {i}: non-finite value in {seg}; give finite numbers")
            if seg.length <= 0:
                raise PathError(
                    f"segment {i}: length {seg.length!r} m is not positive; "
                    "drop the segment or give it a positive length"
                )
        self.segments = tuple(segments)
        # Each segment's start pose as arrays, built once: every pose lookup reads them.
        self.start_poses = tuple(np.array([getattr(s, f) for s in segments]) for f in ("x", "y", "heading"))
        if len(segments) > 1:
            x0, y0, h0 = self.start_poses
            lengths = np.array([s.length for s in segments])
            k0 = np.array([s.curvature for s in segments])
            sharp = np.array([s.sharpness for s in segments])
            xe, ye, he = advance_pose(x0[:-1], y0[:-1], h0[:-1], lengths[:-1], k0[:-1], sharp[:-1])
            gap = np.hypot(x0[1:] - xe, y0[1:] - ye)
            jump = np.abs(wrap_angle(h0[1:] - he))
            broken = (gap > JOINT_POSITION_TOLERANCE) | (jump > JOINT_HEADING_TOLERANCE)
            for i in np.flatnonzero(broken)[:1] + 1:
                if gap[i - 1] > JOINT_POSITION_TOLERANCE:
                    raise PathError(
                        f"segment {i} starts {gap[i - 1]:.3g} m from the end of segment {i - 1}; "
                        "segments must join without a gap"
                    )
                raise PathError(
                    f"segment {i} starts with a heading jump of {jump[i - 1]:.3g} rad from segment "
                    f"{i - 1}; segments must be tangent (thesis §2.2 assumption 2)"
                )
        self.lengths = np.array([s.length for s in segments])
        self.curvatures = np.array([s.curvature for s in segments])
        self.curvature_ends = np.array([s.curvature_end for s in segments])
        self.sharpness = np.array([s.sharpness for s in segments])
        self.starts = np.concatenate([[0.0], np.cumsum(self.lengths)[:-1]])
        self.length = float(self.lengths.sum())

    def __len__(self) -> int:
        return len(self.segments)

    @property
    def curvature_jumps(self) -> np.ndarray:
        """``|curvature|`` change across each joint [1/m]: 0 everywhere on a G2 chain."""
        return np.abs(self.curvatures[1:] - self.curvature_ends[:-1])

    def segment_index(self, s):
        """Index of the segment holding station ``s``; the ends clamp to the first and last."""
        idx = np.searchsorted(self.starts, np.asarray(s, float), side="right") - 1
        return np.clip(idx, 0, len(self.segments) - 1)

    def pose(self, s):
        """Exact ``(x, y, heading)`` at stations ``s`` [m], clamped to ``[0, length]``."""
        s = np.clip(np.asarray(s, float), 0.0, self.length)
        idx = self.segment_index(s)
        x0, y0, h0 = self.start_poses
        return advance_pose(
            x0[idx], y0[idx], h0[idx], s - self.starts[idx], self.curvatures[idx], self.sharpness[idx]
        )

    def position(self, s):
        """Exact position ``(x, y)`` [m] at stations ``s`` [m]."""
        x, y, _ = self.pose(s)
        return x, y

    def heading(self, s):
        """Exact heading [rad] at stations ``s`` [m] (continuous, not wrapped)."""
        return self.pose(s)[2]

    def curvature(self, s):
        """Signed curvature [1/m] at stations ``s`` [m]; at a joint, the segment that starts there."""
        s = np.clip(np.asarray(s, float), 0.0, self.length)
        idx = self.segment_index(s)
        return self.curvatures[idx] + self.sharpness[idx] * (s - self.starts[idx])

    def project(self, x, y, s_last=None, window=None):
        """Closest point on the path: ``(s, e)`` with ``e`` the signed lateral error [m].

        ``e`` is positive left of the path. With ``s_last`` and ``window``
        ``(behind, ahead)`` [m], only stations in ``[s_last - behind, s_last + ahead]``
        are searched, as the thesis searches forward from the last closest point
        (Appendix B step 4); a path that crosses itself then projects onto the
        stretch the vehicle is on.
        """
        packed = PackedPaths([self])
        x = np.atleast_1d(np.asarray(x, float))
        y = np.atleast_1d(np.asarray(y, float))
        if s_last is None:
            lo = np.zeros_like(x)
            hi = np.full_like(x, self.length)
        else:
            s_last = np.broadcast_to(np.asarray(s_last, float), x.shape)
            behind, ahead = window if window is not None else (np.inf, np.inf)
            lo, hi = s_last - behind, s_last + ahead
        first = self.segment_index(np.clip(lo, 0, self.length)).astype(np.int64)
        last = self.segment_index(np.clip(hi, 0, self.length)).astype(np.int64)
        s, e, _ = packed.project_span(x, y, first, last)
        return s, e


@dataclass(frozen=True)
class PackedPaths:
    """Segments of many paths in shared flat arrays, addressed by a global segment index.

    Path ``p`` owns global segments ``first[p] .. last[p]``. An agent on path ``p``
    keeps a global segment index and never leaves that range. Per-segment arrays:
    start pose (``x0``, ``y0``, ``h0``), ``length``, start ``curvature`` and
    ``sharpness`` (its rate of change), the station of the segment start within its
    path (``s0``), and the owning path (``path_of``); the midpoint frame (``xm``,
    ``ym``, ``cos_hm``, ``sin_hm``, ``k_mid``) serves the projection.
    """

    x0: np.ndarray
    y0: np.ndarray
    h0: np.ndarray
    length: np.ndarray
    curvature: np.ndarray
    sharpness: np.ndarray
    s0: np.ndarray
    path_of: np.ndarray
    first: np.ndarray
    last: np.ndarray
    path_length: np.ndarray
    xm: np.ndarray
    ym: np.ndarray
    cos_hm: np.ndarray
    sin_hm: np.ndarray
    k_mid: np.ndarray
    frames: np.ndarray
    any_clothoid: bool

    def __init__(self, paths: Sequence[Path]):
        columns = {
            "x0": [],
            "y0": [],
            "h0": [],
            "length": [],
            "curvature": [],
            "sharpness": [],
            "s0": [],
        }
        path_of, first, last, total = [], [], [], 0
        for p, path in enumerate(paths):
            x0, y0, h0 = path.start_poses
            for key, value in zip(
                columns, (x0, y0, h0, path.lengths, path.curvatures, path.sharpness, path.starts)
            ):
                columns[key].append(value)
            first.append(total)
            path_of.append(np.full(len(path), p))
            total += len(path)
            last.append(total - 1)
        for key, values in columns.items():
            object.__setattr__(self, key, np.concatenate(values) if values else np.zeros(0))
        owner = np.concatenate(path_of).astype(np.int64) if path_of else np.zeros(0, np.int64)
        object.__setattr__(self, "path_of", owner)
        object.__setattr__(self, "first", np.asarray(first, dtype=np.int64))
        object.__setattr__(self, "last", np.asarray(last, dtype=np.int64))
        object.__setattr__(self, "path_length", np.array([p.length for p in paths]))
        # Segment midpoints: projection works in their frames (see _project_one).
        half = 0.5 * self.length
        xm, ym, hm = advance_pose(self.x0, self.y0, self.h0, half, self.curvature, self.sharpness)
        midpoint = (("xm", xm), ("ym", ym), ("cos_hm", np.cos(hm)), ("sin_hm", np.sin(hm)))
        for key, value in midpoint:
            object.__setattr__(self, key, np.asarray(value, dtype=float))
        object.__setattr__(self, "k_mid", self.curvature + self.sharpness * half)
        frames = np.zeros(self.length.size, dtype=FRAME)
        for name in FRAME.names:
            frames[name] = getattr(self, "sharpness" if name == "sharp" else name)
        object.__setattr__(self, "frames", frames)
        object.__setattr__(self, "any_clothoid", bool(np.any(self.sharpness != 0.0)))

    def locate(self, seg, s):
        """Global segment holding station ``s`` on each agent's path, walking from ``seg``.

        The walk is incremental, like the thesis's closest-point search (Appendix B
        step 4): each agent walks from its last segment (:func:`_locate`), and most
        calls end after zero or one step.
        """
        seg = np.array(seg, dtype=np.int64, copy=True)
        s = argument(s, seg.shape)
        _locate(seg.reshape(-1), s.reshape(-1), self.s0, self.length, self.path_of, self.first, self.last)
        return seg

    def pose(self, seg, s):
        """Exact ``(x, y, heading)`` at station ``s`` of global segment ``seg``."""
        start = (self.x0[seg], self.y0[seg], self.h0[seg])
        return advance_pose(*start, s - self.s0[seg], self.curvature[seg], self.sharpness[seg])

    def heading(self, seg, s):
        """Path heading [rad] at station ``s`` of global segment ``seg`` (not wrapped)."""
        u = s - self.s0[seg]
        if not self.any_clothoid:  # the thesis's lines and arcs: spare the batch two passes
            return self.h0[seg] + u * self.curvature[seg]
        return self.h0[seg] + u * (self.curvature[seg] + 0.5 * self.sharpness[seg] * u)

    def curvature_at(self, seg, s):
        """Path curvature [1/m] at station ``s`` of global segment ``seg``."""
        if not self.any_clothoid:
            return self.curvature[seg]
        return self.curvature[seg] + self.sharpness[seg] * (s - self.s0[seg])

    def project_span(self, x, y, first, last):
        """Exact closest point over global segments ``first..last`` of each agent.

        Returns ``(s, e, seg)``; of equally close segments, the first. Each agent
        searches its own span (:func:`_project_spans`).
        """
        x, y = np.ascontiguousarray(x, float), np.ascontiguousarray(y, float)
        first, last = argument(first, x.shape, np.int64), argument(last, x.shape, np.int64)
        s, e, seg = np.empty(x.shape), np.empty(x.shape), np.empty(x.shape, np.int64)
        _project_spans(first, last, x, y, self.frames, s, e, seg)
        return s, e, seg

    def track(self, seg, x, y, active=None, s=None, e=None):
        """Incremental projection from each agent's last segment (Appendix B step 4, exact).

        Projects onto the last segment; where the foot point is clamped at its end
        (start), the search moves to the next (previous) segment while that is
        closer, as the thesis steps forward while the next point is closer. One
        compiled pass over the batch (:func:`_track_pose`, its heading errors unused);
        most agents stop after one projection. With ``active``, the others do no work and
        keep their ``seg``, ``s`` and ``e`` (agents off the road: issue 23 item 1). Returns
        ``(s, e, seg)``."""
        shape = np.shape(seg)

        def flat(a, dtype=float):
            return None if a is None else np.asarray(np.broadcast_to(a, shape), dtype).reshape(-1)

        x, active = flat(x), flat(active, np.bool_)
        seg, s, e, _ = self.track_pose(flat(seg, np.int64), x, flat(y), x, active, flat(s), flat(e))
        return s.reshape(shape), e.reshape(shape), seg.reshape(shape)

    def track_pose(self, seg, x, y, heading, active=None, s=None, e=None):
        """:meth:`track` of agents' poses and their heading errors against the path at the
        foot points (``wrap_angle(heading - self.heading(seg, s))``), in one compiled pass
        (:func:`_track_pose`; one call a step instead of a dozen, issue 23 item 2). With
        ``active``, the others keep ``seg``, ``s`` and ``e``. Arrays of shape ``(N,)``;
        returns ``(seg, s, e, heading_error)``."""
        n = np.shape(seg)[0]
        seg = argument(seg, n, np.int64)
        if active is None:
            s = e = np.zeros(n)  # read only where an agent is not active: nowhere
        out = np.empty(n, np.int64), np.empty(n), np.empty(n), np.empty(n)
        _track_pose(seg, *(argument(a, n) for a in (x, y, heading, s, e)), self.frames, self.path_of,
                    self.first, self.last, self.s0, self.h0, self.curvature, self.sharpness,
                    self.any_clothoid, every_row(active, n), *out)  # fmt: skip
        return out
