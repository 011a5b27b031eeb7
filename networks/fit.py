"""Fit a polyline with a drivable tangent chain (thesis §2.2 path model, with transitions).

The fit is a fillet chain: every polyline vertex becomes a curve tangent to its two
chords, and the chords between become lines. Two curve families:

* ``g2`` (the default, :class:`Transitions` given): a symmetric clothoid-arc-clothoid,
  so position, heading *and curvature* are continuous at every joint, as a steering
  wheel, which turns at a finite rate, needs. Each clothoid ramps the curvature from 0
  to ``1/R`` over ``Ls``, sized so that at the speed planned in the curve,
  ``min(vmax, sqrt(amaxlat*R))``, the wheel turns no faster than the design rate.
  For each vertex the fit picks, among curves that fit in the room on both chords
  and within the allowance, the fastest one (its lateral and steering-rate speed
  limits, :func:`_design`); where no full ramp fits, the ramp is shortened to what
  does (the speed profile then slows the car there); where even the vehicle's whole
  steering rate could not follow it at the curve's speed, the route is flagged
  ``short-ramp`` with where and by how much.
* ``g1`` (``transitions=None``): the thesis's lines and arcs, a fillet arc per vertex;
  curvature jumps at every joint.

Each curve's radius is at least ``min_radius``: never tighter than the vehicle can
drive. A vertex turning by ``d`` is cut at least by the least cut of its family
(``R*(1/cos(d/2) - 1)`` for an arc, more with clothoids, which shift the arc inward),
so the allowance there is the tolerance plus that unavoidable cut.

Where two neighbouring curves do not fit on the chord between them (a coarsely drawn
curve, an S-bend on a short edge, a junction drawn in several chords), the two
vertices are merged: same-direction turns into the intersection of their outer
chords, opposite turns into the chord's midpoint. The result is then measured
against the original polyline; a route that still leaves its allowances is produced
all the same and flagged (``hairpin``, ``tight-junction``, ``s-bend``, see :func:`_cause`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fleet.jit import kernel
from fleet.path import PackedPaths, Path, chain, closest_in_span, wrap_angle
from fleet.speed import DEFAULT_STEER_RATE_MARGIN

DEFAULT_LANE_TOLERANCE = 0.05
DEFAULT_JUNCTION_TOLERANCE = 2.0
#: Points this close (along the polyline) to an internal lane get the junction tolerance [m].
DEFAULT_JUNCTION_MARGIN = 3.0
GEOMETRIES = ("g2", "g1")
#: A G2 fit first redraws each junction's polyline with fewer vertices: a vertex goes when
#: it lies within this share of its tolerance (and :data:`JUNCTION_REDRAW_MAX`) of the
#: chord that replaces it, and the curves keep to the rest of the tolerance. SUMO draws an
#: internal lane in many short chords, and a curve per chord left no room for ramps, so the
#: car crawled through at the speed its steering rate allows on the short ones (Ingolstadt:
#: 107 of 195 routes below 2 m/s somewhere, 14 after).
JUNCTION_SIMPLIFY_SHARE = 0.7
#: ... and never further than this [m] off it.
JUNCTION_REDRAW_MAX = 0.7
#: Fillets aim this far inside their allowance, so measured deviations stay inside it.
_SAFETY = 0.9
_MIN_CHORD = 0.05  # shorter chords are noise
_REVERSAL = math.radians(150.0)  # a single vertex turning more than this reverses the line
_STRAIGHT = 1e-12  # a vertex turning less than this [rad] needs no curve
_DESIGN_RADII = 64  # radii tried per vertex, geometrically spaced
_FAMILY_STEP = 1.04  # radius ratio between the full-ramp designs scanned for the least cut


@dataclass(frozen=True)
class Transitions:
    """How a G2 fit sizes its clothoids: the front wheel (``delta = atan(l*kappa)``) turns
    no faster than ``steer_rate`` [rad/s] at the speed planned in the curve.

    Attributes:
        wheelbase: ``l`` [m].
        steer_rate: the design rate [rad/s], by default the vehicle's steering rate
            times the planner's default share of it, so that an agent with the
            default ``steer_rate_margin`` drives the curves without slowing for them.
        vmax, amaxlat: the speed planned in a curve of radius ``R`` is
            ``min(vmax, sqrt(amaxlat*R))`` [m/s].
    """

    wheelbase: float
    steer_rate: float
    vmax: float
    amaxlat: float
    max_steer_rate: float = 0.0  # the vehicle's own [rad/s]; 0: the design rate

    def __post_init__(self):
        for name in ("wheelbase", "steer_rate", "vmax", "amaxlat"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"transitions {name}={value!r} must be a positive number")
        if not self.max_steer_rate >= self.steer_rate:
            object.__setattr__(self, "max_steer_rate", self.steer_rate)

    @classmethod
    def for_vehicle(cls, car, margin: float = DEFAULT_STEER_RATE_MARGIN) -> Transitions:
        """Ramps for a :class:`fleet.vehicle.VehiclePreset` at its default limits."""
        return cls(car.wheelbase, car.max_steer_rate * margin, car.vmax, car.amaxlat, car.max_steer_rate)

    @property
    def share(self) -> float:
        """The design rate's share of the vehicle's steering rate."""
        return self.steer_rate / self.max_steer_rate

    @property
    def _args(self):
        return self.wheelbase, self.steer_rate, self.vmax, self.amaxlat


# ----------------------------------------------------------------------------- curve families


@kernel
def _ramp(radius, wheelbase, rate, vmax, amaxlat):
    """Clothoid length [m] from zero curvature to ``1/radius``: at speed ``v`` the wheel
    turns fastest where the curvature is zero, at ``v*l*|c|`` with ``c = 1/(R*Ls)``, so
    ``Ls = l*v/(R*rate)`` with ``v = min(vmax, sqrt(amaxlat*R))``."""
    v = min(vmax, math.sqrt(amaxlat * radius))
    return wheelbase * v / (radius * rate)


@kernel
def _spiral_end(theta):
    """End point of a unit-length clothoid from zero curvature that turns by ``theta``
    [rad]: ``int_0^1 (cos, sin)(theta*t^2) dt``, by its power series (exact to rounding
    for the turns of a vertex, ``theta <= 1.4``)."""
    x, y = 0.0, 0.0
    term = 1.0  # theta^m / m!
    for m in range(30):
        if m % 2 == 0:
            x += (1.0 if m % 4 == 0 else -1.0) * term / (2 * m + 1)
        else:
            y += (1.0 if m % 4 == 1 else -1.0) * term / (2 * m + 1)
        term *= theta / (m + 1)
        if term < 1e-18:
            break
    return x, y


@kernel
def _curve(delta, radius, ramp):
    """Tangent length ``T`` (vertex to where the curve leaves the chord) and cut ``E``
    (vertex to the curve's middle) [m] of a symmetric clothoid-arc-clothoid turning by
    ``delta`` [rad] with arc radius ``radius`` and clothoids of length ``ramp``.

    Each clothoid turns ``theta = ramp/(2R)`` and ends at ``(xs, ys)``; the arc's centre
    is then ``k = xs - R*sin(theta)`` along the chord and ``R + p`` from it, with the
    shift ``p = ys - R*(1 - cos(theta))``, so ``T = k + (R + p)*tan(delta/2)`` and
    ``E = (R + p)/cos(delta/2) - R``. ``ramp = 0`` is the arc fillet.
    """
    half = 0.5 * delta
    if ramp <= 0.0:
        return radius * math.tan(half), radius * (1.0 / math.cos(half) - 1.0)
    theta = ramp / (2.0 * radius)
    ux, uy = _spiral_end(theta)
    k = ramp * ux - radius * math.sin(theta)
    shift = ramp * uy - radius * (1.0 - math.cos(theta))
    return k + (radius + shift) * math.tan(half), (radius + shift) / math.cos(half) - radius


@kernel
def _family(delta, min_radius, wheelbase, rate, vmax, amaxlat):
    """Over the curves with full ramps (``Ls = _ramp(R) <= R*delta``, ``R >= min_radius``):
    the least cut, the tangent length of that curve, and the least tangent length.
    Scanned in radius steps of ``_FAMILY_STEP`` until both only grow, then the least cut
    refined by golden-section search between the scan's neighbours of it."""
    best_cut, best_r, least_t = np.inf, min_radius, np.inf
    radius, lowest = min_radius, 0.0
    growing = 0
    last_cut, last_t = np.inf, np.inf
    for _ in range(2000):
        ramp = _ramp(radius, wheelbase, rate, vmax, amaxlat)
        if ramp <= radius * delta:
            if lowest == 0.0:  # the first feasible radius: bisect to where the ramps just fit
                lowest = radius
                if radius > min_radius:
                    lo, hi = radius / _FAMILY_STEP, radius
                    for _ in range(60):
                        mid = 0.5 * (lo + hi)
                        if _ramp(mid, wheelbase, rate, vmax, amaxlat) <= mid * delta:
                            hi = mid
                        else:
                            lo = mid
                    lowest = radius = hi
                    ramp = _ramp(radius, wheelbase, rate, vmax, amaxlat)
            t, cut = _curve(delta, radius, ramp)
            if cut < best_cut:
                best_cut, best_r = cut, radius
            least_t = min(least_t, t)
            growing = growing + 1 if (cut >= last_cut and t >= last_t) else 0
            last_cut, last_t = cut, t
            if growing >= 8:
                break
        radius *= _FAMILY_STEP
    if not math.isfinite(best_cut):
        return best_cut, 0.0, least_t
    lo, hi = math.log(max(best_r / _FAMILY_STEP, lowest)), math.log(best_r * _FAMILY_STEP)
    golden = 0.5 * (math.sqrt(5.0) - 1.0)
    for _ in range(40):
        a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
        ra, rb = math.exp(a), math.exp(b)
        ca = _curve(delta, ra, _ramp(ra, wheelbase, rate, vmax, amaxlat))[1]
        cb = _curve(delta, rb, _ramp(rb, wheelbase, rate, vmax, amaxlat))[1]
        if ca < cb:
            hi = b
        else:
            lo = a
    radius = math.exp(0.5 * (lo + hi))
    ramp = _ramp(radius, wheelbase, rate, vmax, amaxlat)
    if ramp <= radius * delta:
        t, cut = _curve(delta, radius, ramp)
        if cut < best_cut:
            best_cut, best_r = cut, radius
            least_t = min(least_t, t)
    return best_cut, _curve(delta, best_r, _ramp(best_r, wheelbase, rate, vmax, amaxlat))[0], least_t


@kernel
def _design(delta, room, allow, min_radius, wheelbase, rate, vmax, amaxlat):
    """The fastest curve for one vertex turning by ``delta`` [rad] that needs at most
    ``room`` [m] of each chord and cuts it at most ``allow`` [m].

    A curve's speed is the least of ``vmax``, its lateral limit ``sqrt(amaxlat*R)`` and
    its steering limit ``rate*R*Ls/l`` (the wheel's rate where the clothoid leaves the
    chord). For each of ``_DESIGN_RADII`` radii from ``min_radius`` up to the largest
    that could fit, the ramp is the full one (``_ramp``, at most ``R*delta``) if that
    fits, else the longest that does (bisection: ``T`` and ``E`` grow with the ramp).
    Curves with full ramps come first: a shortened ramp (shorter than the wheel needs,
    by the room or because two full ramps would turn more than the vertex) is taken
    only where none fits. Of equally fast curves, the gentlest. Returns
    ``(R, Ls, T, the ramp the wheel needs at R)``.
    """
    tan_half, sec_half = math.tan(0.5 * delta), 1.0 / math.cos(0.5 * delta)
    top = room / tan_half
    if sec_half > 1.0:
        top = min(top, allow / (sec_half - 1.0))
    top = max(top, min_radius)
    ratio = (top / min_radius) ** (1.0 / (_DESIGN_RADII - 1))
    best_speed, best_r, best_ramp, best_full = -1.0, min_radius, 0.0, False
    for i in range(_DESIGN_RADII):
        radius = min_radius * ratio**i
        wanted = _ramp(radius, wheelbase, rate, vmax, amaxlat)
        full = min(wanted, radius * delta)  # the two ramps turn at most the vertex's turn
        t, cut = _curve(delta, radius, full)
        ramp, is_full = full, wanted <= radius * delta
        if t > room or cut > allow:
            if best_full:
                continue
            is_full = False
            t0, cut0 = _curve(delta, radius, 0.0)
            if t0 > room or cut0 > allow:
                continue
            lo, hi = 0.0, full
            for _ in range(50):
                mid = 0.5 * (lo + hi)
                t, cut = _curve(delta, radius, mid)
                if t <= room and cut <= allow:
                    lo = mid
                else:
                    hi = mid
            ramp = lo
        speed = min(vmax, math.sqrt(amaxlat * radius), rate * radius * ramp / wheelbase)
        faster = speed > best_speed * (1.0 + 1e-9) or (speed >= best_speed * (1.0 - 1e-9) and radius > best_r)
        if (is_full and not best_full) or (is_full == best_full and faster):
            best_speed, best_r, best_ramp, best_full = speed, radius, ramp, is_full
    t, _ = _curve(delta, best_r, best_ramp)
    return best_r, best_ramp, t, _ramp(best_r, wheelbase, rate, vmax, amaxlat)


@kernel
def _families(turns, min_radius, wheelbase, rate, vmax, amaxlat, cut, reach, least_t):
    for i in range(turns.size):
        if turns[i] > _STRAIGHT:
            cut[i], reach[i], least_t[i] = _family(turns[i], min_radius, wheelbase, rate, vmax, amaxlat)
        else:
            cut[i], reach[i], least_t[i] = 0.0, 0.0, 0.0


def unavoidable_cuts(turns, min_radius: float, transitions: Transitions | None):
    """Least cut [m] of a corner turning by each of ``turns`` [rad], the tangent length of
    that curve [m], and the least tangent length any allowed curve needs [m]: the arc
    fillet's ``R*(1/cos(d/2) - 1)`` and ``R*tan(d/2)`` at ``min_radius`` for ``g1``, the
    full-ramp clothoid curves' (:func:`_family`) for ``g2``."""
    turns = np.ascontiguousarray(np.abs(np.asarray(turns, float)))
    if transitions is None:
        half = np.minimum(0.5 * turns, math.radians(89.0))
        t = min_radius * np.tan(half)
        return min_radius * (1.0 / np.cos(half) - 1.0), t, t
    # The merge loop asks again for the corners it did not change: each turn's curves are
    # computed once per vehicle (a corner takes about 0.4 ms: 64 radii, each bisected).
    known = _FAMILY_CACHE.setdefault((min_radius, *transitions._args), {})
    flat = turns.reshape(-1).tolist()
    if len(known) + len(flat) > _FAMILY_CACHE_SIZE:
        known.clear()
    fresh = np.array(sorted(t for t in set(flat) if t not in known), dtype=float)
    if fresh.size:
        found = [np.empty(fresh.shape) for _ in range(3)]
        _families(fresh, min_radius, *transitions._args, *found)
        known.update(zip(fresh.tolist(), zip(*(f.tolist() for f in found))))
    values = np.array([known[t] for t in flat], dtype=float).reshape(-1, 3)
    return tuple(values[:, k].reshape(turns.shape) for k in range(3))


#: Each vehicle's corner curves by turn [rad] (:func:`unavoidable_cuts`), at most this many.
_FAMILY_CACHE: dict = {}
_FAMILY_CACHE_SIZE = 200_000


@dataclass
class Flag:
    """Where a fitted route leaves its allowance or shortens a ramp, and by how much [m]."""

    cause: str
    x: float
    y: float
    excess_m: float


@dataclass
class Fit:
    """A fitted chain and the figures that describe it."""

    path: Path
    pieces: list[tuple]  # (length, curvature) or (length, curvature_start, curvature_end)
    start: tuple[float, float, float]
    geometry: str = "g2"
    bends: list[tuple[float, int, int]] = field(default_factory=list)  # (turn, first, last point)
    max_lane_deviation: float = 0.0
    max_junction_deviation: float = 0.0
    flags: list[Flag] = field(default_factory=list)

    @property
    def max_curvature(self) -> float:
        return float(max(np.max(np.abs(self.path.curvatures)), np.max(np.abs(self.path.curvature_ends))))

    @property
    def shortest_segment(self) -> float:
        return float(np.min(self.path.lengths))

    @property
    def flagged(self) -> bool:
        return bool(self.flags)


def point_tolerance(points, junction, lane_tol, junction_tol, margin):
    """Tolerance of each polyline point: junction tolerance on and near internal lanes."""
    tol = np.where(junction, junction_tol, lane_tol).astype(float)
    if junction.any() and not junction.all() and margin > 0:
        station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
        js = station[junction]
        idx = np.searchsorted(js, station)
        near = np.full(station.shape, np.inf)
        left, right = np.clip(idx - 1, 0, js.size - 1), np.clip(idx, 0, js.size - 1)
        near = np.minimum(np.abs(station - js[left]), np.abs(station - js[right]))
        tol = np.where(near <= margin, junction_tol, tol)
    return tol


def clean(points, tol, spans=None):
    """Drop duplicate points, noise chords and single-vertex reversals (ends are kept).

    With ``spans`` (``(M, 2)`` original point indices each point stands for), also
    returns the spans of the points kept, a dropped point's joined to its neighbour's.
    """
    spans = np.repeat(np.arange(len(points))[:, None], 2, axis=1) if spans is None else spans
    keep_idx, t = [0], [tol[0]]
    for i in range(1, len(points)):
        prev = points[keep_idx[-1]]
        if np.hypot(points[i][0] - prev[0], points[i][1] - prev[1]) > _MIN_CHORD:
            keep_idx.append(i)
            t.append(tol[i])
        else:
            t[-1] = max(t[-1], tol[i])
    span = [list(spans[i]) for i in keep_idx]
    for k in range(1, len(keep_idx)):  # dropped points belong to the kept point before them
        span[k - 1][1] = max(span[k - 1][1], spans[keep_idx[k] - 1][1])
    span[-1][1] = spans[-1][1]
    if len(keep_idx) == 1:  # everything within _MIN_CHORD: keep the two ends
        keep_idx.append(len(points) - 1)
        t.append(tol[-1])
        span = [list(spans[0]), list(spans[-1])]
    pts, t, span = np.asarray(points, float)[keep_idx], np.asarray(t, float), np.asarray(span, np.int64)
    while len(pts) > 2:
        heading = np.arctan2(*np.diff(pts, axis=0).T[::-1])
        turn = np.abs(wrap_angle(np.diff(heading)))
        worst = int(np.argmax(turn))
        if turn[worst] < _REVERSAL:
            break
        keep = np.ones(len(pts), bool)
        keep[worst + 1] = False
        t[worst] = max(t[worst], t[worst + 1])
        span[worst, 1] = span[worst + 1, 1]
        pts, t, span = pts[keep], t[keep], span[keep]
    return (pts, t, span) if spans is not None else (pts, t)


def simplify_junctions(pts, tol, spans, internal, share):
    """Cleaned ``pts`` with each run of points on a junction's internal lanes
    (``internal``) redrawn by Ramer-Douglas-Peucker, the run's ends kept: a vertex goes
    when it lies within ``share`` of its tolerance (and :data:`JUNCTION_REDRAW_MAX`) of
    the chord that replaces it. A junction that SUMO draws in many short chords becomes a
    few vertices, each with room for its curve's ramps. Returns the points kept, their
    tolerances less what the redraw used (times :data:`_SAFETY`), and their spans (a
    dropped point's joins both kept points' around it)."""
    keep = np.ones(len(pts), bool)
    loose = np.asarray(internal, bool)
    used = np.zeros(len(pts))  # how far each dropped point lies off its new chord [m]

    def redraw(a, b):  # keep a and b; drop what lies near the chord between them
        if b - a < 2:
            return
        inner = slice(a + 1, b)
        d = pts[b] - pts[a]
        rel = pts[inner] - pts[a]
        norm = math.hypot(d[0], d[1])
        off = np.abs(d[0] * rel[:, 1] - d[1] * rel[:, 0]) / norm if norm > 1e-9 else np.hypot(*rel.T)
        allowed = np.minimum(tol[inner] * share, JUNCTION_REDRAW_MAX)
        worst = int(np.argmax(off / np.maximum(allowed, 1e-9)))
        if off[worst] <= allowed[worst]:
            keep[inner], used[inner] = False, off
            return
        redraw(a, a + 1 + worst)
        redraw(a + 1 + worst, b)

    tol = tol.copy()
    i = 1
    while i < len(pts) - 1:
        j = i
        while j < len(pts) - 1 and loose[j]:
            j += 1
        if j - i > 2:
            redraw(i, j - 1)  # its ends stay: the lanes enter and leave as drawn
            # The curves keep to what the redraw left of the tolerance, so that the fit
            # stays within it of the points as drawn.
            tol[i:j] = (tol[i:j] - used[i:j].max()) * _SAFETY
        i = j + 1
    kept = np.flatnonzero(keep)
    spans = spans.copy()
    # A dropped point belongs to the curves of both kept points around it.
    spans[kept[:-1], 1] = spans[kept[1:] - 1, 1]
    spans[kept[1:], 0] = spans[kept[:-1] + 1, 0]
    return pts[kept], tol[kept], spans[kept]


def _intersection(p0, d0, p1, d1):
    """Intersection of lines ``p0 + a*d0`` and ``p1 + b*d1``, or None if near parallel."""
    cross = d0[0] * d1[1] - d0[1] * d1[0]
    if abs(cross) < 1e-9:
        return None
    diff = p1 - p0
    a = (diff[0] * d1[1] - diff[1] * d1[0]) / cross
    return p0 + a * d0


def _geometry(pts):
    """Chord lengths [m] and headings [rad] of a polyline, and the turns [rad] at its
    interior vertices, wrapped to (-pi, pi] (one compiled pass, :func:`_chords`)."""
    n = len(pts)
    length, heading, turn = np.empty(n - 1), np.empty(n - 1), np.empty(max(n - 2, 0))
    _chords(np.ascontiguousarray(pts, dtype=float), length, heading, turn)
    return length, heading, turn


@kernel
def _chords(pts, length, heading, turn):
    for i in range(pts.shape[0] - 1):
        dx, dy = pts[i + 1, 0] - pts[i, 0], pts[i + 1, 1] - pts[i, 1]
        length[i] = math.hypot(dx, dy)
        heading[i] = math.atan2(dy, dx)
        if i > 0:
            t = heading[i] - heading[i - 1]
            turn[i - 1] = t - 2.0 * math.pi * np.rint(t / (2.0 * math.pi))


def fillet(points, allowance_tol, min_radius, transitions: Transitions | None = None, spans=None):
    """Fillet chain through cleaned polyline ``points``: ``(start, pieces, flags, bends)``.

    ``allowance_tol`` is each point's tolerance. Each interior vertex turning by ``d``
    gets a curve whose tangent length ``T`` (how much of each chord it uses) is at least
    its family's least-cut curve's (:func:`unavoidable_cuts`); neighbours whose curves
    do not fit on their chord are merged first (:func:`_merge_short_chords`). Each
    vertex then gets that ``T`` plus a share of each neighbouring chord's slack
    (:func:`_room`) and may cut the vertex by its tolerance plus its family's
    unavoidable cut. ``g1``: the arc of radius ``T/tan(|d|/2)`` with the largest ``T``
    allowed; ``g2``: the fastest clothoid-arc-clothoid (:func:`_design`). ``bends`` are
    the curves' ``(turn, first, last)``: the absolute turn and the span of original
    points (``spans``, default the points' own indices) each curve stands for.
    """
    pts, tol = np.array(points, float), np.array(allowance_tol, float)
    spans = np.repeat(np.arange(len(pts))[:, None], 2, axis=1) if spans is None else np.asarray(spans)
    if len(pts) == 2:  # a straight lane: one line
        chord = pts[1] - pts[0]
        heading = math.atan2(chord[1], chord[0])
        line = (float(max(math.hypot(*chord), 1e-9)), 0.0)
        return (float(pts[0, 0]), float(pts[0, 1]), heading), [line], [], []
    merged = _merge_short_chords(pts, tol, spans, min_radius, transitions)
    pts, tol, spans, (length, heading, turn), (cut, reach), arcs = merged
    t_min = np.concatenate([[0.0], reach, [0.0]])
    room = _room(length, t_min, arcs)
    allow = tol[1:-1] * _SAFETY + cut
    curves, flags = [], []
    for i in range(len(turn)):
        delta, sign = abs(turn[i]), math.copysign(1.0, turn[i])
        if delta <= _STRAIGHT:
            curves.append((0.0, []))
        elif transitions is None:
            curves.append(_arc_fillet(delta, room[i], allow[i], min_radius, sign))
        else:
            radius, ramp, t, full = _design(delta, room[i], allow[i], min_radius, *transitions._args)
            curves.append((t, _g2_pieces(delta, radius, ramp, sign)))
            # A ramp shorter than the design's is taken slower by the speed profile; one
            # that even the vehicle's whole steering rate cannot follow at the curve's
            # speed is a transition the route cannot take: flagged.
            if ramp < full * transitions.share * (1 - 1e-9):
                x, y = pts[i + 1]
                flags.append(Flag("short-ramp", float(x), float(y), float(full * transitions.share - ramp)))
    start = (float(pts[0, 0]), float(pts[0, 1]), float(heading[0]))
    bends = [(abs(float(t)), int(a), int(b)) for t, (a, b) in zip(turn, spans[1:-1]) if abs(t) > _STRAIGHT]
    return start, _assemble(length, curves), flags, bends


def _merge_short_chords(pts, tol, span, min_radius, transitions):
    """Merge neighbouring vertices whose curves do not fit on the chord between them,
    the worst chord first. A merge that only makes room for ramps (two arcs would
    fit) must keep to the tolerance there, beyond the cut the merged corner's curve
    takes back; otherwise the two curves keep their vertices and shorten their ramps.
    Returns the points, their tolerances and original spans, ``(length, heading,
    turn)``, the vertices' ``(cut, tangent length)`` and the chord ends' arc tangent
    lengths."""
    known = None
    while True:
        geometry = _geometry(pts)
        length, heading, turn = geometry
        known = _cuts_after_merge(turn, known, min_radius, transitions)
        cut, reach = known[1:]
        t_min = np.concatenate([[0.0], reach, [0.0]])
        need = t_min[:-1] + t_min[1:]  # per chord
        arcs = np.concatenate([[0.0], min_radius * np.tan(0.5 * np.abs(turn)), [0.0]])
        done = (pts, tol, span, geometry, (cut, reach), arcs)
        if len(pts) <= 2 or not np.any(need > length * (1 + 1e-12)):
            return done
        must = arcs[:-1] + arcs[1:] > length * (1 + 1e-12)  # not even two arcs fit
        merged = None
        for j in np.argsort(-(need - length)):
            if need[j] <= length[j] * (1 + 1e-12):
                break
            j = int(j)
            if not must[j] and 0 < j < len(pts) - 2 and abs(turn[j - 1] + turn[j]) > _REVERSAL:
                continue  # one corner for a U-turn would swallow the straight lanes around it
            candidate = _merge(pts, tol, j, turn, heading, span)
            if not must[j]:
                limit = _SAFETY * min(tol[j], tol[j + 1])
                moved = _merge_deviation(pts, j, candidate[0])
                if moved > limit:
                    # The vertex that takes the merged turn: j itself, or the one inward
                    # of a dropped end vertex.
                    k = 1 if j == 0 else (len(pts) - 3 if j == len(pts) - 2 else j)
                    corner = _geometry(candidate[0][k - 1 : k + 2])[2]
                    took_back = np.max(unavoidable_cuts(corner, min_radius, transitions)[0], initial=0.0)
                    if moved > limit + took_back:
                        continue
            merged = candidate
            break
        if merged is None:
            return done
        pts, tol, span = merged


def _cuts_after_merge(turn, before, min_radius, transitions):
    """``(turn, cut, reach)`` of each vertex (:func:`unavoidable_cuts`), reusing
    ``before``'s for the vertices a merge left as they were: the same turn either side
    of the merged stretch. A merge changes two or three vertices of a few hundred, and
    the loop ran some 90 times a route on DRT's routes."""
    if before is None or len(before[0]) != len(turn) + 1:
        return (turn, *unavoidable_cuts(turn, min_radius, transitions)[:2])
    old, n = before[0], len(turn)
    differ_front = np.flatnonzero(old[:n] != turn)
    head = int(differ_front[0]) if differ_front.size else n  # vertices the same from the start
    differ_back = np.flatnonzero(old[::-1][: n - head] != turn[::-1][: n - head])
    tail = int(differ_back[0]) if differ_back.size else n - head  # and from the end
    middle = unavoidable_cuts(turn[head : n - tail], min_radius, transitions)[:2]
    return (turn, *(np.concatenate([b[:head], m, b[len(b) - tail :]]) for b, m in zip(before[1:], middle)))


def _assemble(length, curves):
    """Pieces of the chain: each chord's line between the curves at its ends (their
    tangent lengths ``T`` taken off it), then the curve."""
    pieces, prev_t = [], 0.0
    for i, (t, curve) in enumerate(curves):
        line = length[i] - prev_t - t
        if line > 1e-9:
            pieces.append((float(line), 0.0))
        pieces.extend(curve)
        prev_t = t
    last = length[-1] - prev_t
    if last > 1e-9 or not pieces:
        pieces.append((float(max(last, 1e-9)), 0.0))
    return pieces


def _room(length, wanted, arcs):
    """How much of each chord a vertex's curve may use [m], the least over its two chords.

    On a chord with room for both curves' least tangent lengths (``wanted``), each gets
    its own plus a share of the slack (half on an interior chord; an end chord serves
    one curve). On a chord too short for both (kept because merging would leave the
    tolerance), each keeps its arc's tangent length (``arcs``, which always fit) and
    the rest is shared in proportion to what each wanted beyond it.
    """
    near, far = wanted[:-1], wanted[1:]  # the curves at the start and the end of each chord
    need = near + far
    slack = np.maximum(length - need, 0.0)
    share = slack.copy()
    share[1:-1] *= 0.5
    extra = np.maximum(near - arcs[:-1], 0.0) + np.maximum(far - arcs[1:], 0.0)
    spare = np.maximum(length - arcs[:-1] - arcs[1:], 0.0)
    scale = np.where(extra > 0, spare / np.where(extra > 0, extra, 1.0), 0.0)
    fits = need <= length
    start_room = np.where(fits, near + share, arcs[:-1] + scale * np.maximum(near - arcs[:-1], 0.0))
    end_room = np.where(fits, far + share, arcs[1:] + scale * np.maximum(far - arcs[1:], 0.0))
    return np.minimum(end_room[:-1], start_room[1:])


def _arc_fillet(delta, room, allow, min_radius, sign):
    """The thesis's fillet: an arc tangent to both chords, with the largest tangent
    length ``T`` the room and the allowance leave (its cut is ``T*tan(|d|/4)``)."""
    quarter = math.tan(0.25 * delta)
    t_min = min_radius * math.tan(0.5 * delta)
    t = min(room, allow / quarter if quarter > 0 else math.inf)
    t = max(t, t_min)
    radius = t / math.tan(0.5 * delta)
    return t, [(float(radius * delta), float(sign / radius))]


def _g2_pieces(delta, radius, ramp, sign):
    """Clothoid, arc (if any turn is left for it), clothoid of one vertex's curve."""
    k = sign / radius
    arc = radius * (delta - ramp / radius)
    pieces = [(float(ramp), 0.0, float(k))]
    if arc > 1e-9:
        pieces.append((float(arc), float(k)))
    pieces.append((float(ramp), float(k), 0.0))
    return pieces


def _merge(pts, tol, j, turn, heading, span):
    """Merge vertices ``j`` and ``j+1`` (chord ``j`` too short for both curves): the
    points, their tolerances and the original point spans they stand for."""
    n = len(pts)
    if j == 0 or j == n - 2:  # a chord at an end: drop its interior vertex
        drop = 1 if j == 0 else n - 2
        keep = np.ones(n, bool)
        keep[drop] = False
        neighbour = 0 if j == 0 else n - 1
        tol = tol.copy()
        tol[neighbour] = max(tol[neighbour], tol[drop])
        span = span.copy()
        # The dropped vertex's turn goes to the next vertex inward.
        inward = drop + 1 if j == 0 else drop - 1
        if 0 < inward < n - 1:
            span[inward] = (min(span[inward, 0], span[drop, 0]), max(span[inward, 1], span[drop, 1]))
        return pts[keep], tol[keep], span[keep]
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
    new_span = np.vstack([span[:j], [[span[j, 0], span[j + 1, 1]]], span[j + 2 :]])
    return new, new_tol, new_span


def _merge_deviation(pts, j, merged) -> float:
    """How far merging vertices ``j`` and ``j+1`` moves the polyline [m]: both ways between
    the old stretch around the chord and the new one."""
    lo, hi = max(j - 1, 0), min(j + 3, len(pts))
    return float(_stretch_distance(pts[lo:hi], merged[lo : hi - 1]))


@kernel
def _stretch_distance(a, b):
    """The larger of the two one-way distances between two short polylines [m]: the
    farthest vertex of either from the other (a polyline's farthest point from another
    is one of its vertices)."""
    return max(_one_way(a, b), _one_way(b, a))


@kernel
def _one_way(points, line):
    """The farthest of ``points`` from the polyline ``line`` [m]."""
    worst = 0.0
    for p in range(points.shape[0]):
        best = np.inf
        for q in range(max(line.shape[0] - 1, 1)):
            ax, ay = line[q, 0], line[q, 1]
            end = min(q + 1, line.shape[0] - 1)
            bx, by = line[end, 0] - ax, line[end, 1] - ay
            px, py = points[p, 0] - ax, points[p, 1] - ay
            span = bx * bx + by * by
            u = min(max((px * bx + py * by) / span, 0.0), 1.0) if span > 0 else 0.0
            best = min(best, math.hypot(px - u * bx, py - u * by))
        worst = max(worst, best)
    return worst


def fit_polyline(
    points,
    junction=None,
    min_radius=5.0,
    lane_tol=DEFAULT_LANE_TOLERANCE,
    junction_tol=DEFAULT_JUNCTION_TOLERANCE,
    junction_margin=DEFAULT_JUNCTION_MARGIN,
    measure: bool = True,
    transitions: Transitions | None = None,
) -> Fit:
    """Fit ``points`` (M, 2) with a tangent chain of curvature at most ``1/min_radius``:
    clothoid-arc-clothoid curves sized by ``transitions`` (``g2``), or with
    ``transitions=None`` the thesis's lines and arcs (``g1``).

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
    pts, ptol, spans = clean(points, tol, spans=np.repeat(np.arange(len(points))[:, None], 2, axis=1))
    if transitions is not None:  # room for ramps; the thesis's arcs need none
        internal = junction[spans[:, 0]]
        pts, ptol, spans = simplify_junctions(pts, ptol, spans, internal, JUNCTION_SIMPLIFY_SHARE)
    start, pieces, flags, bends = fillet(pts, ptol, min_radius, transitions, spans)
    geometry = "g1" if transitions is None else "g2"
    fit = Fit(chain(*start, pieces), pieces, start, geometry, flags=flags, bends=bends)
    if measure:
        measure_fit(fit, points, tol, min_radius, lane_tol, transitions=transitions)
    return fit


def allowances(points, tol, min_radius, transitions: Transitions | None = None, bends=None):
    """Allowance at each original point: its tolerance plus the unavoidable cut nearby.

    A bend turning by ``d`` is cut by at least its curve family's least cut
    (:func:`unavoidable_cuts`: ``R*(1/cos(d/2) - 1)`` for an arc of radius ``R``, more
    for clothoids, which shift the arc inward), and that curve leaves the chords its
    tangent length from the bend, so every point that close may be that far off.

    ``g1``: a bend is the signed turn of the vertices within ``min_radius`` of a vertex:
    a junction drawn as four chords of 2 m turning 22 degrees each is one 90-degree
    bend for a car, not four gentle ones. ``g2``: clothoid curves reach further, and a
    bend is what the fit takes as one curve, ``bends`` (``(turn, first, last)``: its
    turn and the original points it stands for); its allowance spans those points
    and its tangent length either side. Without ``bends``, the fit's grouping of the
    polyline is worked out here.
    Returns ``(allowance, turn)`` with each vertex's own absolute turn.
    """
    chords = np.diff(points, axis=0)
    heading = np.arctan2(chords[:, 1], chords[:, 0])
    signed = np.zeros(len(points))
    if len(points) > 2:
        signed[1:-1] = wrap_angle(np.diff(heading))
    station = np.concatenate([[0.0], np.cumsum(np.hypot(*chords.T))])
    if transitions is None:
        cumulative = np.concatenate([[0.0], np.cumsum(signed)])
        lo = np.searchsorted(station, station - min_radius, side="left")
        hi = np.searchsorted(station, station + min_radius, side="right")
        corner = np.abs(cumulative[hi] - cumulative[lo])
        corner = np.where(np.abs(signed) > 0, np.maximum(corner, np.abs(signed)), 0.0)
        cut, reach, _ = unavoidable_cuts(np.minimum(corner, math.radians(178.0)), min_radius, None)
        first = last = np.arange(len(points))
        allow = tol + cut
    else:
        if bends is None:
            tol_pts = np.asarray(tol, float)
            spans = np.repeat(np.arange(len(points))[:, None], 2, axis=1)
            pts, ptol, spans = clean(np.asarray(points, float), tol_pts, spans=spans)
            bends = fillet(pts, ptol, min_radius, transitions, spans)[3]
        bends = np.asarray(bends, float).reshape(-1, 3)
        corner, first, last = bends[:, 0], bends[:, 1].astype(np.int64), bends[:, 2].astype(np.int64)
        cut, reach, _ = unavoidable_cuts(np.minimum(corner, math.radians(178.0)), min_radius, transitions)
        allow = np.array(tol, float)
    for j in np.flatnonzero(cut > 1e-3):
        a, b = np.searchsorted(station, [station[first[j]] - reach[j], station[last[j]] + reach[j]])
        allow[a:b] = np.maximum(allow[a:b], tol[a:b] + cut[j])
    return allow, np.abs(signed)


def polyline_distance(points, queries, stations=None, query_stations=None, window=20.0, chunk=1024):
    """Distance from each query point to a polyline, searched within ``window`` metres of station.

    Without stations the whole polyline is searched. Queries go in chunks of
    ``chunk``, each as wide as its own widest window: a few chords on a straight
    road, however many a junction's curve has.
    """
    chords = len(points) - 1
    if stations is None or query_stations is None:
        lo = np.zeros(len(queries), np.int64)
        hi = np.full(len(queries), chords, np.int64)
    else:
        lo = np.clip(np.searchsorted(stations, query_stations - window) - 1, 0, chords - 1)
        hi = np.clip(np.searchsorted(stations, query_stations + window), 1, chords)
    out = np.empty(len(queries))
    points, queries = np.ascontiguousarray(points, float), np.ascontiguousarray(queries, float)
    _chunked_distances(points, queries, lo, hi, chunk, out)
    return out


@kernel
def _chunked_distances(points, queries, lo, hi, chunk, out):
    """:func:`polyline_distance`'s search: each query over the chords from its ``lo`` on,
    as many as the widest window of its chunk (clamped to the last chord)."""
    last_chord = points.shape[0] - 2
    for start in range(0, queries.shape[0], chunk):
        stop = min(start + chunk, queries.shape[0])
        width = 1
        for i in range(start, stop):
            width = max(width, hi[i] - lo[i])
        for i in range(start, stop):
            best = np.inf
            for k in range(width):
                j = min(lo[i] + k, last_chord)
                abx, aby = points[j + 1, 0] - points[j, 0], points[j + 1, 1] - points[j, 1]
                aqx, aqy = queries[i, 0] - points[j, 0], queries[i, 1] - points[j, 1]
                denom = max(abx * abx + aby * aby, 1e-18)
                u = min(max((aqx * abx + aqy * aby) / denom, 0.0), 1.0)
                dx, dy = aqx - u * abx, aqy - u * aby
                best = min(best, dx * dx + dy * dy)
            out[i] = math.sqrt(best)


def measure_fit(
    fit: Fit,
    points,
    tol,
    min_radius,
    lane_tol=DEFAULT_LANE_TOLERANCE,
    spacing: float = 0.25,
    transitions: Transitions | None = None,
) -> Fit:
    """Deviations both ways between the fit and the original polyline; adds a flag where
    the fit leaves its allowance (:func:`allowances`).

    A sample counts as in a junction where its tolerance exceeds ``lane_tol``.
    """
    bends = fit.bends if fit.geometry == "g2" else None
    allow, turn = allowances(points, tol, min_radius, transitions, bends)
    station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    q, qs, qa, q_tol = _polyline_samples(points, station, allow, tol, spacing)
    s_fit = aligned_stations(fit.path, q, qs)
    fx, fy = fit.path.position(s_fit)
    dev = np.hypot(q[:, 0] - fx, q[:, 1] - fy)
    in_junction = q_tol > lane_tol * (1 + 1e-9)
    # Fit samples against the polyline, each near the polyline station it aligns with.
    fs = np.linspace(0.0, fit.path.length, max(2, int(fit.path.length / spacing) + 1))
    fxs, fys = fit.path.position(fs)
    fs_poly = np.interp(fs, np.maximum.accumulate(s_fit), qs)
    back = polyline_distance(points, np.column_stack([fxs, fys]), station, fs_poly)
    back_allow = np.interp(fs_poly, qs, qa)
    back_junction = np.interp(fs_poly, qs, in_junction.astype(float)) > 0.5
    fit.max_lane_deviation = max(
        np.max(dev[~in_junction], initial=0.0), np.max(back[~back_junction], initial=0.0)
    )
    fit.max_junction_deviation = max(
        np.max(dev[in_junction], initial=0.0), np.max(back[back_junction], initial=0.0)
    )
    over = dev - qa
    over_back = back - back_allow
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
                fs_poly[worst_back],
            )
        cause = _cause(points, turn, station, s_at, tol, min_radius)
        fit.flags.append(Flag(cause, float(x), float(y), float(excess)))
    return fit


#: :func:`aligned_stations` projects a polyline onto its fit in runs this long [m], each
#: searched from where the run before it ended.
ALIGN_RUN_M = 10.0


def aligned_stations(path, q, qs, run: float = ALIGN_RUN_M) -> np.ndarray:
    """Station on ``path`` of each polyline sample ``q`` (at polyline stations ``qs``,
    increasing): the closest point within a window that follows the path as a driver
    does (thesis Appendix B step 4, searched forward from the last closest point), run
    by run. A global scale of stations drifts wherever the fit is longer or shorter than
    its polyline (a loop driven wider than drawn, a cut chain of corners), and a
    drifted window finds the wrong pass of a route that comes back past itself."""
    packed = PackedPaths([path])
    edges = np.searchsorted(qs, np.arange(0.0, qs[-1] + run, run), side="left")
    edges = np.unique(np.append(edges, len(q))).astype(np.int64)
    x, y = np.ascontiguousarray(q[:, 0], float), np.ascontiguousarray(q[:, 1], float)
    s = np.empty(len(q))
    qs = np.ascontiguousarray(qs, float)
    _aligned_runs(x, y, qs, edges, path.starts, path.length, run, packed.frames, s)
    return s


@kernel
def _aligned_runs(x, y, qs, edges, starts, length, run, frames, s_out):
    """:func:`aligned_stations`' runs, each window from ``run`` behind to 1.5 ``run``
    ahead of where the run before it reached."""
    reached = 0.0
    for r in range(edges.size - 1):
        a, b = edges[r], edges[r + 1]
        for i in range(a, b):
            guess = reached + (qs[i] - qs[a])
            first = _segment_at(starts, length, guess - run)
            last = _segment_at(starts, length, guess + 1.5 * run)
            likely = _segment_at(starts, length, guess)
            s_out[i] = closest_in_span(first, last, x[i], y[i], frames, likely)[0]
        reached = max(reached, s_out[b - 1])


@kernel
def _segment_at(starts, length, s):
    """:meth:`~fleet.path.Path.segment_index` of station ``s`` clamped to ``[0, length]``."""
    return min(max(np.searchsorted(starts, min(max(s, 0.0), length), side="right") - 1, 0), starts.size - 1)


def _polyline_samples(points, station, allow, tol, spacing: float):
    """Points every ``spacing`` [m] or less along the polyline: positions, stations, and
    each chord's allowance and tolerance (the larger of its two ends')."""
    chord = np.hypot(*np.diff(points, axis=0).T)
    k = np.maximum(1, np.ceil(chord / spacing)).astype(np.int64)
    owner = np.repeat(np.arange(chord.size), k)
    u = (np.arange(owner.size) - np.repeat(np.cumsum(k) - k, k)) / k[owner]
    q = np.vstack([points[owner] + u[:, None] * (points[owner + 1] - points[owner]), points[-1:]])
    qs = np.append(station[owner] + u * chord[owner], station[-1])
    qa = np.append(np.maximum(allow[:-1], allow[1:])[owner], allow[-1])
    q_tol = np.append(np.maximum(tol[:-1], tol[1:])[owner], tol[-1])
    return q, qs, qa, q_tol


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
