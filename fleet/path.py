"""Paths as tangent chains of constant-curvature segments (thesis §2.2, §2.5.1).

A segment is a line (curvature 0) or a circular arc. A path is a chain of segments
that join without a gap or a heading jump (§2.2 assumption 2). Geometry is exact:
where the thesis samples the path every ``dels`` = 0.05 m by forward Euler
(Appendix B steps 1-2) and searches the sampled points for the closest one
(Appendix B step 4), this module evaluates lines and arcs in closed form and
projects onto them exactly.

Many paths pack into one :class:`PackedPaths` so that a batch of agents, each on its
own path, is served by array lookups with a global segment index per agent.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

#: Joints must meet to this distance [m] and heading [rad] to count as tangent.
JOINT_POSITION_TOLERANCE = 1e-6
JOINT_HEADING_TOLERANCE = 1e-6


class PathError(ValueError):
    """A path that cannot be built: names the segment and what is wrong."""


def wrap_angle(angle):
    """Wrap an angle [rad] to [-pi, pi] (rounding to the nearest turn; fast in the step)."""
    angle = np.asarray(angle, dtype=float)
    return angle - _TWO_PI * np.rint(angle / _TWO_PI)


_TWO_PI = 2.0 * np.pi


def _chord_offsets(s, curvature):
    """Local displacement after arc length ``s`` [m] at ``curvature`` [1/m].

    Returns ``(forward, left)`` in the frame of the start pose, in forms that stay
    exact as the curvature goes to zero (a line): ``sin(k s)/k`` and
    ``(1 - cos(k s))/k``, written with ``sinc``.
    """
    turn = curvature * s
    curved = curvature != 0
    safe_k = np.where(curved, curvature, 1.0)
    forward = np.where(curved, np.sin(turn) / safe_k, s)
    left = 2.0 * np.sin(0.5 * turn) ** 2 / safe_k  # (1 - cos)/k without cancellation
    return forward, np.where(curved, left, 0.0)


def advance_pose(x, y, heading, distance, curvature):
    """Pose after driving ``distance`` [m] at constant ``curvature`` [1/m] from ``(x, y, heading)``."""
    forward, left = _chord_offsets(distance, curvature)
    cos_h, sin_h = np.cos(heading), np.sin(heading)
    return (
        x + forward * cos_h - left * sin_h,
        y + forward * sin_h + left * cos_h,
        heading + curvature * distance,
    )


@numba.njit(cache=True, nogil=True)
def _project_one(g, px, py, tables):
    """Exact projection of ``(px, py)`` onto global segment ``g``, clamped to its ends.

    Works in the frame of the segment's midpoint, which covers arcs that sweep up to
    a full turn: there the foot point's arc length from the midpoint is
    ``atan2(k dx, 1 - k dy)/k`` (in (-pi/|k|, pi/|k|]) and the signed offset
    ``(1 - radial)/k``, both written to stay exact as ``k -> 0`` (a line). Off the
    ends, the closest point is the nearer endpoint. Returns ``(s, e, distance, side)``
    with ``side`` +1 (-1) where the foot point is clamped at the segment's end (start),
    else 0: decided here, not by comparing stations, which round off on long routes.
    ``tables`` is :attr:`PackedPaths._projection_tables`.
    """
    xm, ym, cos_hm, sin_hm, length, curvature, s0 = tables
    half = 0.5 * length[g]
    k = curvature[g]
    rx, ry = px - xm[g], py - ym[g]
    dx = rx * cos_hm[g] + ry * sin_hm[g]
    dy = -rx * sin_hm[g] + ry * cos_hm[g]
    one_minus = 1.0 - k * dy
    ds = math.atan2(k * dx, one_minus) / k if abs(k) > 1e-12 else dx
    radial = math.sqrt((k * dx) ** 2 + one_minus**2)
    e = (2.0 * dy - k * (dx * dx + dy * dy)) / (1.0 + radial)  # (1 - radial)/k
    distance = abs(e)
    side = 0
    if abs(ds) >= half:
        side = 1 if ds > 0 else -1
        end_ds = side * half
        turn = k * end_ds
        if k != 0.0:
            forward, left = math.sin(turn) / k, 2.0 * math.sin(0.5 * turn) ** 2 / k
        else:
            forward, left = end_ds, 0.0
        ox, oy = dx - forward, dy - left
        e = -ox * math.sin(turn) + oy * math.cos(turn)
        distance = math.hypot(ox, oy)
        return (s0[g] + length[g] if side > 0 else s0[g]), e, distance, side
    return s0[g] + half + ds, e, distance, side


@numba.njit(cache=True, nogil=True)
def _project_spans(first, last, x, y, tables, s_out, e_out, seg_out):
    for i in range(first.size):
        best_s, best_e, best_d, best = 0.0, 0.0, np.inf, first[i]
        for g in range(first[i], last[i] + 1):
            s, e, d, _ = _project_one(g, x[i], y[i], tables)
            if d < best_d:
                best_s, best_e, best_d, best = s, e, d, g
        s_out[i], e_out[i], seg_out[i] = best_s, best_e, best


@numba.njit(cache=True, nogil=True)
def _locate(seg, s, s0, length, path_of, first, last):
    """Walk each agent's ``seg`` (in place) to the segment holding station ``s`` on its path:
    at a joint, the segment that starts there; before the start or past the end, the
    first or last segment."""
    for i in range(seg.size):
        g = seg[i]
        p = path_of[g]
        while g < last[p] and s[i] >= s0[g] + length[g]:
            g += 1
        while g > first[p] and s[i] < s0[g]:
            g -= 1
        seg[i] = g


@numba.njit(cache=True, nogil=True)
def _track(seg, x, y, tables, path_of, first, last, s_out, e_out):
    """Appendix B step 4, exact: from the last segment, step forward (then back) while the
    foot point is clamped at the segment's end (start) and the next segment is no further."""
    for i in range(seg.size):
        g = seg[i]
        px, py = x[i], y[i]
        s, e, d, side = _project_one(g, px, py, tables)
        p = path_of[g]
        for step in (1, -1):
            while side == step and g != (last[p] if step > 0 else first[p]):
                s_c, e_c, d_c, side_c = _project_one(g + step, px, py, tables)
                if d_c > d:
                    break
                s, e, d, side, g = s_c, e_c, d_c, side_c, g + step
        seg[i], s_out[i], e_out[i] = g, s, e


@dataclass(frozen=True)
class Segment:
    """A line or circular arc with a start pose.

    Attributes:
        x, y: start position [m].
        heading: start heading [rad], counter-clockwise from +x.
        length: arc length [m], positive.
        curvature: signed curvature [1/m], positive turns left (thesis ``rho``).
    """

    x: float
    y: float
    heading: float
    length: float
    curvature: float

    def position(self, s):
        """Position ``(x, y)`` [m] at arc length ``s`` [m] from the segment start."""
        x, y, _ = advance_pose(self.x, self.y, self.heading, np.asarray(s, float), self.curvature)
        return x, y

    def heading_at(self, s):
        """Heading [rad] at arc length ``s`` [m] from the segment start (not wrapped)."""
        return self.heading + self.curvature * np.asarray(s, float)

    def end_pose(self) -> tuple[float, float, float]:
        """Pose ``(x, y, heading)`` at the segment's end (scalar math: paths are built often)."""
        k, s = self.curvature, self.length
        turn = k * s
        if k != 0.0:
            forward, left = math.sin(turn) / k, 2.0 * math.sin(0.5 * turn) ** 2 / k
        else:
            forward, left = s, 0.0
        c, sn = math.cos(self.heading), math.sin(self.heading)
        return self.x + forward * c - left * sn, self.y + forward * sn + left * c, self.heading + turn


def chain(x: float, y: float, heading: float, pieces: Sequence[tuple[float, float]]) -> Path:
    """Build a tangent :class:`Path` from a start pose and ``(length, curvature)`` pieces."""
    segments = []
    for length, curvature in pieces:
        segment = Segment(x, y, heading, float(length), float(curvature))
        segments.append(segment)
        if length > 0:
            x, y, heading = segment.end_pose()
    return Path(segments)


class Path:
    """A tangent chain of segments with exact station geometry.

    Stations ``s`` run from 0 at the start of the first segment to :attr:`length`.
    Raises :class:`PathError` naming the segment for a non-positive or non-finite
    length or curvature, or a joint with a gap or a heading jump.
    """

    def __init__(self, segments: Sequence[Segment]):
        segments = list(segments)
        if not segments:
            raise PathError("path has no segments: give at least one line or arc")
        for i, seg in enumerate(segments):
            values = (seg.x, seg.y, seg.heading, seg.length, seg.curvature)
            if not all(np.isfinite(values)):
                raise PathError(f"segment {i}: non-finite value in {seg}; give finite numbers")
            if seg.length <= 0:
                raise PathError(
                    f"segment {i}: length {seg.length!r} m is not positive; "
                    "drop the segment or give it a positive length"
                )
        for i in range(1, len(segments)):
            x, y, h = segments[i - 1].end_pose()
            seg = segments[i]
            gap = float(np.hypot(seg.x - x, seg.y - y))
            jump = float(abs(wrap_angle(seg.heading - h)))
            if gap > JOINT_POSITION_TOLERANCE:
                raise PathError(
                    f"segment {i} starts {gap:.3g} m from the end of segment {i - 1}; "
                    "segments must join without a gap"
                )
            if jump > JOINT_HEADING_TOLERANCE:
                raise PathError(
                    f"segment {i} starts with a heading jump of {jump:.3g} rad from segment "
                    f"{i - 1}; segments must be tangent (thesis §2.2 assumption 2)"
                )
        self.segments = tuple(segments)
        self.lengths = np.array([s.length for s in segments])
        self.curvatures = np.array([s.curvature for s in segments])
        self.starts = np.concatenate([[0.0], np.cumsum(self.lengths)[:-1]])
        self.length = float(self.lengths.sum())

    def __len__(self) -> int:
        return len(self.segments)

    def segment_index(self, s):
        """Index of the segment holding station ``s``; the ends clamp to the first and last."""
        idx = np.searchsorted(self.starts, np.asarray(s, float), side="right") - 1
        return np.clip(idx, 0, len(self.segments) - 1)

    def _columns(self):
        return (
            np.array([s.x for s in self.segments]),
            np.array([s.y for s in self.segments]),
            np.array([s.heading for s in self.segments]),
        )

    def pose(self, s):
        """Exact ``(x, y, heading)`` at stations ``s`` [m], clamped to ``[0, length]``."""
        s = np.clip(np.asarray(s, float), 0.0, self.length)
        idx = self.segment_index(s)
        x0, y0, h0 = self._columns()
        return advance_pose(x0[idx], y0[idx], h0[idx], s - self.starts[idx], self.curvatures[idx])

    def position(self, s):
        """Exact position ``(x, y)`` [m] at stations ``s`` [m]."""
        x, y, _ = self.pose(s)
        return x, y

    def heading(self, s):
        """Exact heading [rad] at stations ``s`` [m] (continuous, not wrapped)."""
        return self.pose(s)[2]

    def curvature(self, s):
        """Signed curvature [1/m] at stations ``s`` [m]; at a joint, the segment that starts there."""
        return self.curvatures[self.segment_index(s)]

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
    start pose (``x0``, ``y0``, ``h0``), ``length``, ``curvature``, the station of
    the segment start within its path (``s0``), and the owning path (``path_of``).
    """

    x0: np.ndarray
    y0: np.ndarray
    h0: np.ndarray
    length: np.ndarray
    curvature: np.ndarray
    s0: np.ndarray
    path_of: np.ndarray
    first: np.ndarray
    last: np.ndarray
    path_length: np.ndarray
    xm: np.ndarray
    ym: np.ndarray
    cos_hm: np.ndarray
    sin_hm: np.ndarray

    def __init__(self, paths: Sequence[Path]):
        cols = {k: [] for k in ("x0", "y0", "h0", "length", "curvature", "s0", "path_of")}
        first, last, total = [], [], 0
        for p, path in enumerate(paths):
            first.append(total)
            for seg, s0 in zip(path.segments, path.starts):
                for key, value in zip(cols, (seg.x, seg.y, seg.heading, seg.length, seg.curvature, s0, p)):
                    cols[key].append(value)
            total += len(path)
            last.append(total - 1)
        for key, values in cols.items():
            dtype = np.int64 if key == "path_of" else float
            object.__setattr__(self, key, np.asarray(values, dtype=dtype))
        object.__setattr__(self, "first", np.asarray(first, dtype=np.int64))
        object.__setattr__(self, "last", np.asarray(last, dtype=np.int64))
        object.__setattr__(self, "path_length", np.array([p.length for p in paths]))
        # Segment midpoints: projection works in their frames (see _project_one).
        xm, ym, hm = advance_pose(self.x0, self.y0, self.h0, 0.5 * self.length, self.curvature)
        for key, value in (("xm", xm), ("ym", ym), ("cos_hm", np.cos(hm)), ("sin_hm", np.sin(hm))):
            object.__setattr__(self, key, np.asarray(value, dtype=float))

    @property
    def n_segments(self) -> int:
        return self.length.size

    def locate(self, seg, s):
        """Global segment holding station ``s`` on each agent's path, walking from ``seg``.

        The walk is incremental, like the thesis's closest-point search (Appendix B
        step 4): each agent walks from its last segment (:func:`_locate`), and most
        calls end after zero or one step.
        """
        seg = np.array(seg, dtype=np.int64, copy=True)
        s = np.ascontiguousarray(np.broadcast_to(np.asarray(s, float), seg.shape))
        _locate(seg.reshape(-1), s.reshape(-1), self.s0, self.length, self.path_of, self.first, self.last)
        return seg

    def pose(self, seg, s):
        """Exact ``(x, y, heading)`` at station ``s`` of global segment ``seg``."""
        return advance_pose(self.x0[seg], self.y0[seg], self.h0[seg], s - self.s0[seg], self.curvature[seg])

    @property
    def _projection_tables(self):
        return self.xm, self.ym, self.cos_hm, self.sin_hm, self.length, self.curvature, self.s0

    def project_span(self, x, y, first, last):
        """Exact closest point over global segments ``first..last`` of each agent.

        Returns ``(s, e, seg)``; of equally close segments, the first. Each agent
        searches its own span (:func:`_project_spans`).
        """
        x, y = np.ascontiguousarray(x, float), np.ascontiguousarray(y, float)
        first = np.ascontiguousarray(np.broadcast_to(np.asarray(first, np.int64), x.shape))
        last = np.ascontiguousarray(np.broadcast_to(np.asarray(last, np.int64), x.shape))
        s, e, seg = np.empty(x.shape), np.empty(x.shape), np.empty(x.shape, np.int64)
        _project_spans(first, last, x, y, self._projection_tables, s, e, seg)
        return s, e, seg

    def track(self, seg, x, y):
        """Incremental projection from each agent's last segment (Appendix B step 4, exact).

        Projects onto the last segment; where the foot point is clamped at its end
        (start), the search moves to the next (previous) segment while that is
        closer, as the thesis steps forward while the next point is closer. One
        compiled pass over the batch (:func:`_track`); most agents stop after one
        projection. Returns ``(s, e, seg)``.
        """
        seg = np.array(seg, dtype=np.int64, copy=True)
        x, y = np.ascontiguousarray(x, float), np.ascontiguousarray(y, float)
        s, e = np.empty(seg.shape), np.empty(seg.shape)
        _track(seg, x, y, self._projection_tables, self.path_of, self.first, self.last, s, e)
        return s, e, seg
