"""Fit a polyline with a drivable tangent chain of lines and arcs (thesis §2.2 path model).

The fit is a fillet chain: every polyline vertex becomes a circular arc tangent to
its two chords, and the chords between become lines, so the chain is G1 by
construction. Each arc's radius is chosen within ``[min_radius, ...]``: never
tighter than the vehicle can drive, and no farther from the vertex than the
allowance. A vertex turning by ``d`` is cut by ``R*(1/cos(d/2) - 1)`` at least, so
the allowance there is the tolerance plus that unavoidable cut.

Where two neighbouring arcs do not fit on the chord between them (a coarsely drawn
curve, an S-bend on a short edge), the two vertices are merged: same-direction
turns into the intersection of their outer chords, opposite turns into the chord's
midpoint. The result is then measured against the original polyline; a route that
still leaves its allowances is produced all the same and flagged ``tight-turn``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fleet.path import Path, chain, wrap_angle

DEFAULT_LANE_TOLERANCE = 0.05
DEFAULT_JUNCTION_TOLERANCE = 2.0
#: Points this close (along the polyline) to an internal lane get the junction tolerance [m].
DEFAULT_JUNCTION_MARGIN = 3.0
#: Fillets aim this far inside their allowance, so measured deviations stay inside it.
_SAFETY = 0.9
_MIN_CHORD = 0.05  # shorter chords are noise
_REVERSAL = math.radians(150.0)  # a single vertex turning more than this reverses the line


@dataclass
class Flag:
    """Where a fitted route leaves its allowance, and by how much."""

    cause: str
    x: float
    y: float
    excess_m: float


@dataclass
class Fit:
    """A fitted chain and the figures that describe it."""

    path: Path
    pieces: list[tuple[float, float]]  # (length, curvature)
    start: tuple[float, float, float]
    max_lane_deviation: float = 0.0
    max_junction_deviation: float = 0.0
    flags: list[Flag] = field(default_factory=list)

    @property
    def max_curvature(self) -> float:
        return float(np.max(np.abs(self.path.curvatures)))

    @property
    def shortest_segment(self) -> float:
        return float(np.min(self.path.lengths))

    @property
    def flagged(self) -> bool:
        return bool(self.flags)


def point_tolerance(points, junction, lane_tol, junction_tol, margin):
    """Tolerance of each polyline point: junction tolerance on and near internal lanes."""
    tol = np.where(junction, junction_tol, lane_tol).astype(float)
    if junction.any() and margin > 0:
        station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
        js = station[junction]
        idx = np.searchsorted(js, station)
        near = np.full(station.shape, np.inf)
        left, right = np.clip(idx - 1, 0, js.size - 1), np.clip(idx, 0, js.size - 1)
        near = np.minimum(np.abs(station - js[left]), np.abs(station - js[right]))
        tol = np.where(near <= margin, junction_tol, tol)
    return tol


def clean(points, tol):
    """Drop duplicate points, noise chords and single-vertex reversals (ends are kept)."""
    pts, t = [points[0]], [tol[0]]
    for p, tp in zip(points[1:], tol[1:]):
        if np.hypot(p[0] - pts[-1][0], p[1] - pts[-1][1]) > _MIN_CHORD:
            pts.append(p)
            t.append(tp)
        else:
            t[-1] = max(t[-1], tp)
    if len(pts) == 1:  # everything within _MIN_CHORD: keep the two ends
        pts.append(points[-1])
        t.append(tol[-1])
    pts, t = np.asarray(pts, float), np.asarray(t, float)
    while len(pts) > 2:
        heading = np.arctan2(*np.diff(pts, axis=0).T[::-1])
        turn = np.abs(wrap_angle(np.diff(heading)))
        worst = int(np.argmax(turn))
        if turn[worst] < _REVERSAL:
            break
        keep = np.ones(len(pts), bool)
        keep[worst + 1] = False
        t[worst] = max(t[worst], t[worst + 1])
        pts, t = pts[keep], t[keep]
    return pts, t


def _intersection(p0, d0, p1, d1):
    """Intersection of lines ``p0 + a*d0`` and ``p1 + b*d1``, or None if near parallel."""
    cross = d0[0] * d1[1] - d0[1] * d1[0]
    if abs(cross) < 1e-9:
        return None
    diff = p1 - p0
    a = (diff[0] * d1[1] - diff[1] * d1[0]) / cross
    return p0 + a * d0


def fillet(points, allowance_tol, min_radius):
    """Fillet chain through cleaned polyline ``points``: ``(start, pieces)``.

    ``allowance_tol`` is each point's tolerance. The arc at vertex ``i`` with turn
    ``d`` and tangent length ``T`` has radius ``T/tan(|d|/2)`` and sits
    ``T*tan(|d|/4)`` from the vertex; ``T >= min_radius*tan(|d|/2)`` keeps the
    curvature drivable, and the deviation bound gives the upper end.
    """
    pts, tol = np.array(points, float), np.array(allowance_tol, float)
    while True:
        chords = np.diff(pts, axis=0)
        length = np.hypot(*chords.T)
        heading = np.arctan2(chords[:, 1], chords[:, 0])
        turn = wrap_angle(np.diff(heading))  # at interior vertices 1..n-1
        half = 0.5 * np.abs(turn)
        t_min = np.concatenate([[0.0], min_radius * np.tan(half), [0.0]])
        need = t_min[:-1] + t_min[1:]  # per chord
        short = np.flatnonzero(need > length * (1 + 1e-12))
        if short.size == 0 or len(pts) <= 2:
            break
        j = int(short[np.argmax(need[short] - length[short])])  # the worst chord, between vertices j, j+1
        pts, tol = _merge(pts, tol, j, turn, heading)
    # Tangent lengths: the minimum plus a share of each neighbouring chord's slack.
    slack = length - need
    share = slack.copy()
    share[1:-1] *= 0.5  # interior chords are shared by two arcs; end chords serve one
    vertex_tol = tol[1:-1] * _SAFETY
    quarter = np.tan(0.5 * half)
    with np.errstate(divide="ignore"):
        t_max = np.where(quarter > 0, vertex_tol / np.where(quarter > 0, quarter, 1.0), np.inf) + t_min[1:-1]
    t = np.minimum(t_min[1:-1] + np.minimum(share[:-1], share[1:]), t_max)
    straight = np.abs(turn) <= 1e-12
    t = np.where(straight, 0.0, t)  # no arc, so no tangent length either
    pieces = []
    prev_t = 0.0
    for i in range(len(turn)):
        line = length[i] - prev_t - t[i]
        if line > 1e-9:
            pieces.append((float(line), 0.0))
        if not straight[i]:
            radius = t[i] / math.tan(half[i])
            pieces.append((float(radius * abs(turn[i])), float(math.copysign(1.0 / radius, turn[i]))))
        prev_t = t[i]
    last = length[-1] - prev_t
    if last > 1e-9 or not pieces:
        pieces.append((float(max(last, 1e-9)), 0.0))
    start = (float(pts[0, 0]), float(pts[0, 1]), float(heading[0]))
    return start, pieces


def _merge(pts, tol, j, turn, heading):
    """Merge vertices ``j`` and ``j+1`` (chord ``j`` too short for both arcs)."""
    n = len(pts)
    if j == 0 or j == n - 2:  # a chord at an end: drop its interior vertex
        drop = 1 if j == 0 else n - 2
        keep = np.ones(n, bool)
        keep[drop] = False
        neighbour = 0 if j == 0 else n - 1
        tol = tol.copy()
        tol[neighbour] = max(tol[neighbour], tol[drop])
        return pts[keep], tol[keep]
    a, b = pts[j], pts[j + 1]
    merged = None
    if np.sign(turn[j - 1]) == np.sign(turn[j]) and abs(turn[j - 1] + turn[j]) < math.radians(175):
        d0 = np.array([math.cos(heading[j - 1]), math.sin(heading[j - 1])])
        d1 = np.array([math.cos(heading[j + 1]), math.sin(heading[j + 1])])
        merged = _intersection(a, d0, b, d1)
        if merged is not None and np.hypot(*(merged - 0.5 * (a + b))) > np.hypot(*(b - a)):
            merged = None
    if merged is None:
        merged = 0.5 * (a + b)
    new = np.vstack([pts[:j], merged[None, :], pts[j + 2 :]])
    new_tol = np.concatenate([tol[:j], [max(tol[j], tol[j + 1])], tol[j + 2 :]])
    return new, new_tol


def fit_polyline(
    points,
    junction=None,
    min_radius=5.0,
    lane_tol=DEFAULT_LANE_TOLERANCE,
    junction_tol=DEFAULT_JUNCTION_TOLERANCE,
    junction_margin=DEFAULT_JUNCTION_MARGIN,
    measure: bool = True,
) -> Fit:
    """Fit ``points`` (M, 2) with a G1 line/arc chain of curvature at most ``1/min_radius``.

    ``junction`` marks points on internal lanes. With ``measure``, the fit is
    checked against the original polyline and flagged where it leaves the allowance.
    """
    if not (min_radius > 0 and math.isfinite(min_radius)):
        raise ValueError(f"min_radius={min_radius!r} m must be a positive number")
    points = np.asarray(points, float)[:, :2]
    if points.shape[0] < 2 or not np.all(np.isfinite(points)):
        raise ValueError("a polyline needs at least two finite points")
    junction = np.zeros(len(points), bool) if junction is None else np.asarray(junction, bool)
    tol = point_tolerance(points, junction, lane_tol, junction_tol, junction_margin)
    pts, ptol = clean(points, tol)
    start, pieces = fillet(pts, ptol, min_radius)
    fit = Fit(chain(*start, pieces), pieces, start)
    if measure:
        measure_fit(fit, points, tol, min_radius, lane_tol)
    return fit


def allowances(points, tol, min_radius):
    """Allowance at each original point: its tolerance plus the unavoidable cut nearby.

    A corner turning by ``d`` is cut by an arc of radius ``R`` by ``R*(1/cos(d/2) - 1)``,
    and the arc leaves the chords ``R*tan(d/2)`` from the corner, so every point that
    close may be that far off. A corner is the signed turn of the vertices within
    ``R`` of a vertex: a junction drawn as four chords of 2 m turning 22 degrees each
    is one 90-degree corner for a car, not four gentle ones.
    Returns ``(allowance, turn)`` with each vertex's own absolute turn.
    """
    chords = np.diff(points, axis=0)
    heading = np.arctan2(chords[:, 1], chords[:, 0])
    signed = np.zeros(len(points))
    if len(points) > 2:
        signed[1:-1] = wrap_angle(np.diff(heading))
    station = np.concatenate([[0.0], np.cumsum(np.hypot(*chords.T))])
    cumulative = np.concatenate([[0.0], np.cumsum(signed)])
    lo = np.searchsorted(station, station - min_radius, side="left")
    hi = np.searchsorted(station, station + min_radius, side="right")
    corner = np.abs(cumulative[hi] - cumulative[lo])
    corner = np.where(np.abs(signed) > 0, np.maximum(corner, np.abs(signed)), 0.0)
    half = np.minimum(0.5 * corner, math.radians(89.0))
    cut = min_radius * (1.0 / np.cos(half) - 1.0)
    reach = min_radius * np.tan(half)
    allow = tol + cut
    for j in np.flatnonzero(cut > 1e-3):
        a, b = np.searchsorted(station, [station[j] - reach[j], station[j] + reach[j]])
        allow[a:b] = np.maximum(allow[a:b], tol[a:b] + cut[j])
    return allow, np.abs(signed)


def polyline_distance(points, queries, stations=None, query_stations=None, window=20.0, chunk=1024):
    """Distance from each query point to a polyline, searched within ``window`` metres of station.

    Without stations the whole polyline is searched. Queries go in chunks of
    ``chunk``, each as wide as its own widest window: a few chords on a straight
    road, however many a junction's curve has.
    """
    a, b = points[:-1], points[1:]
    if stations is None or query_stations is None:
        lo = np.zeros(len(queries), int)
        hi = np.full(len(queries), len(a))
    else:
        lo = np.clip(np.searchsorted(stations, query_stations - window) - 1, 0, len(a) - 1)
        hi = np.clip(np.searchsorted(stations, query_stations + window), 1, len(a))
    out = np.empty(len(queries))
    for start in range(0, len(queries), chunk):
        part = slice(start, start + chunk)
        width = int(np.max(hi[part] - lo[part], initial=1))
        idx = np.minimum(lo[part, None] + np.arange(width)[None, :], len(a) - 1)
        pa, pb = a[idx], b[idx]
        ab = pb - pa
        aq = queries[part, None, :] - pa
        denom = np.maximum(np.einsum("nkd,nkd->nk", ab, ab), 1e-18)
        u = np.clip(np.einsum("nkd,nkd->nk", aq, ab) / denom, 0.0, 1.0)
        diff = aq - u[..., None] * ab
        out[part] = np.sqrt(np.min(np.einsum("nkd,nkd->nk", diff, diff), axis=1))
    return out


def measure_fit(
    fit: Fit, points, tol, min_radius, lane_tol=DEFAULT_LANE_TOLERANCE, spacing: float = 0.25
) -> Fit:
    """Deviations both ways between the fit and the original polyline; sets flags.

    A sample counts as in a junction where its tolerance exceeds ``lane_tol``.
    """
    allow, turn = allowances(points, tol, min_radius)
    seg = np.hypot(*np.diff(points, axis=0).T)
    station = np.concatenate([[0.0], np.cumsum(seg)])
    total = station[-1]
    # Polyline samples, with each chord's allowance the larger of its two ends'.
    samples, s_samples, allow_samples, tol_samples = [], [], [], []
    for i in range(len(points) - 1):
        k = max(1, int(math.ceil(seg[i] / spacing)))
        u = np.arange(k) / k
        samples.append(points[i] + u[:, None] * (points[i + 1] - points[i]))
        s_samples.append(station[i] + u * seg[i])
        allow_samples.append(np.full(k, max(allow[i], allow[i + 1])))
        tol_samples.append(np.full(k, max(tol[i], tol[i + 1])))
    samples.append(points[-1:])
    s_samples.append([total])
    allow_samples.append([allow[-1]])
    tol_samples.append([tol[-1]])
    q = np.vstack(samples)
    qs = np.concatenate(s_samples)
    qa = np.concatenate(allow_samples)
    scale = fit.path.length / max(total, 1e-9)
    s_fit, e_fit = fit.path.project(q[:, 0], q[:, 1], s_last=qs * scale, window=(15.0, 15.0))
    fx, fy = fit.path.position(s_fit)
    dev = np.hypot(q[:, 0] - fx, q[:, 1] - fy)
    in_junction = np.concatenate(tol_samples) > lane_tol * (1 + 1e-9)
    # Fit samples against the polyline.
    fs = np.linspace(0.0, fit.path.length, max(2, int(fit.path.length / spacing) + 1))
    fxs, fys = fit.path.position(fs)
    back = polyline_distance(points, np.column_stack([fxs, fys]), station, fs / scale)
    back_allow = np.interp(fs / scale, qs, qa)
    back_junction = np.interp(fs / scale, qs, in_junction.astype(float)) > 0.5
    fit.max_lane_deviation = max(
        np.max(dev[~in_junction], initial=0.0), np.max(back[~back_junction], initial=0.0)
    )
    fit.max_junction_deviation = max(
        np.max(dev[in_junction], initial=0.0), np.max(back[back_junction], initial=0.0)
    )
    over = dev - qa
    over_back = back - back_allow
    fit.flags = []
    worst = int(np.argmax(over))
    worst_back = int(np.argmax(over_back))
    if over[worst] > 1e-6 or over_back[worst_back] > 1e-6:
        if over[worst] >= over_back[worst_back]:
            x, y, excess, s_at = q[worst, 0], q[worst, 1], over[worst], qs[worst]
        else:
            x, y, excess, s_at = (
                fxs[worst_back],
                fys[worst_back],
                over_back[worst_back],
                fs[worst_back] / scale,
            )
        cause = _cause(points, turn, station, s_at, tol, min_radius)
        fit.flags.append(Flag(cause, float(x), float(y), float(excess)))
    return fit


def _cause(points, turn, station, s_at, tol, min_radius):
    """A short name for why the polyline near station ``s_at`` could not be followed.

    ``hairpin``: the polyline turns by more than 120 degrees within half a circle of
    ``min_radius`` around it; ``tight-junction``: it is on or near an internal lane;
    ``s-bend``: bends too close together on a lane.
    """
    chords = np.diff(points, axis=0)
    signed = np.zeros(len(points))
    if len(points) > 2:
        signed[1:-1] = wrap_angle(np.diff(np.arctan2(chords[:, 1], chords[:, 0])))
    near = np.abs(station - s_at) <= math.pi * min_radius
    i = int(np.argmin(np.abs(station - s_at)))
    if abs(signed[near].sum()) > math.radians(120) or np.max(turn[near], initial=0) > math.radians(120):
        return "hairpin"
    if tol[i] > tol.min() or np.any(tol[near] > tol.min()):
        return "tight-junction"
    return "s-bend"
