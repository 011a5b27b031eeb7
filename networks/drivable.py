"""Junction passages a car can drive, where SUMO draws ones it cannot.

SUMO joins two lanes by an internal lane drawn between their ends, however close or
offset they are. Shapes no car can follow are redrawn before the fit, and the fit
is measured against the redraw (it is what the car is asked to drive):

* **U-turns** (:func:`drivable_uturns`). A turnaround connection, or a left turn into the
  other carriageway of a divided road, joins lane ends often only a few metres apart:
  closer than the car's turning circle (``2*min_radius``, 7.7 m for the passenger car). No
  curve of radius ``min_radius`` joins them, and a fit of the lane as drawn merged the
  U-turn's corners into one that turned the route back a hundred metres early
  (Ingolstadt: 56 of 1,000 routes). A driver swings wide: the passage becomes a keyhole
  (:func:`keyhole`), a circle through the lane's end and the other lane's start, ahead of
  them, drawn as a polygon whose corners the fitter rounds as any other.
* **Lane shifts** (:func:`drivable_shifts`). Where a road widens or its lanes are offset,
  SUMO may join a lane to one beside its continuation by an internal lane that steps
  sideways: Ingolstadt's node ``gneJ26`` steps 3.2 m in 3.2 m (a right angle, twice), on 8 %
  of its random routes. A driver drifts across over tens of metres: the step becomes an
  S-curve (:func:`shift_curve`) spread over the lanes either side, as SUMO's own lane
  changes are drawn (:func:`networks.sumo.lane_change`), never further than half the step
  from either lane. A passage between lanes in line that SUMO draws swinging out and back
  (:data:`WIGGLE_M` to :data:`WIGGLE_MAX_M` from the straight line; Ingolstadt's node
  ``30624890``, 3 m) is blended the same way, so the car drives straight through. A lane
  shorter than :data:`SHIFT_BRIDGE_M` between two junctions counts as part of the passage.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from fleet.path import wrap_angle
from networks.sumo import COMFORT_LANE_CHANGE_LENGTH, RoutePolyline, blend_weight, polyline_length, resample

#: A passage whose way out heads more than this [rad] from its way in is a U-turn ...
UTURN_RAD = math.radians(150.0)
#: ... or more than this [rad], where the lanes' own ends turn it the rest of the way back.
UTURN_PASSAGE_RAD = math.radians(120.0)
#: Chords shorter than this [m] are drawing noise, not turns (DRT draws one 0.1 m chord
#: back on itself in a straight passage).
NOISE_CHORD_M = 0.25
#: A vertex turning more than this [rad] reverses the line: which way it turns is noise.
REVERSAL_RAD = math.radians(176.0)
#: The keyhole's radius, as a share of the car's least radius: room for the fitter's
#: curves, which cut each polygon corner with a radius of at least ``min_radius``.
KEYHOLE_RADIUS_SHARE = 1.3
#: The polygon's corners, at most this many radians of the circle apart.
KEYHOLE_STEP_RAD = math.radians(45.0)
#: Each chord is this much longer than the two arcs at its ends need: room for their
#: clothoid ramps too (at 1.2 the fitter merged the keyhole at Ingolstadt's node
#: ``1526094877`` into one corner that cut the turn by 9.3 m).
KEYHOLE_ROOM = 2.0
#: A passage that turns less than this [rad] and steps more than :data:`SHIFT_MIN_M`
#: sideways (:func:`shift_offset`) is a lane shift.
SHIFT_TURN_RAD = math.radians(20.0)
SHIFT_MIN_M = 1.0
#: A shift is spread over this many metres per metre sideways, as a lane change is over a
#: 3.2 m lane (:data:`networks.sumo.COMFORT_LANE_CHANGE_LENGTH`) ...
SHIFT_LENGTH_PER_M = COMFORT_LANE_CHANGE_LENGTH / 3.2
#: ... each half over at most this share of the shorter lane either side, so that the
#: shifts at both ends of a lane never meet.
SHIFT_LANE_SHARE = 0.4
#: ... and not redrawn where the lanes leave less than this [m] either side.
SHIFT_MIN_HALF_M = 5.0
#: A passage whose lanes line up (under :data:`SHIFT_MIN_M` apart) but that SUMO draws
#: wandering further than this [m] from the straight line between them is driven straight,
#: as a shift of its offset (Ingolstadt's node ``30624890`` swings 3 m out and back).
WIGGLE_M = 0.5
#: ... up to a lane's width [m]: a passage drawn further out goes round something.
WIGGLE_MAX_M = 3.5
#: A lane shorter than this [m] between two junctions is part of the passage: Ingolstadt's
#: ``164078530`` steps 3.2 m sideways in its 3.3 m, between internal lanes.
SHIFT_BRIDGE_M = 5.0


def passages(poly: RoutePolyline, bridge: float = 0.0) -> list[tuple[int, int, list[int]]]:
    """Runs of internal lanes along the route: ``(first point, last point, stretch indices)``;
    a lane shorter than ``bridge`` [m] between two internal lanes joins their runs."""
    out, k, stretches = [], 0, poly.stretches

    def joins(j: int) -> bool:  # stretch j continues the run
        if j >= len(stretches):
            return False
        if stretches[j].internal:
            return True
        s = stretches[j]
        short = polyline_length(poly.points[s.start : s.stop]) < bridge
        return short and j + 1 < len(stretches) and stretches[j + 1].internal

    while k < len(stretches):
        if stretches[k].internal:
            first = k
            while joins(k + 1):
                k += 1
            out.append(
                (
                    stretches[first].start,
                    min(stretches[k].stop, len(poly.points)) - 1,
                    list(range(first, k + 1)),
                )
            )
        k += 1
    return out


def keyhole(a, heading_in, b, min_radius: float) -> np.ndarray | None:
    """The keyhole polygon from lane end ``a`` (entered at ``heading_in``) to lane start
    ``b``, its ends included, or ``None`` where ``b`` is a circle's width away or more
    (the passage as drawn leaves room for the turn).

    The keyhole is a circle through ``a`` and ``b`` with its centre ahead of them: the
    car turns away from ``b`` at ``a`` onto the circle, goes round its far side and turns
    into ``b``'s lane. Its corners (every :data:`KEYHOLE_STEP_RAD` or less) and its radius
    (:data:`KEYHOLE_RADIUS_SHARE` times ``min_radius`` or more) leave each chord room for
    the arcs of radius ``min_radius`` at both its ends, :data:`KEYHOLE_ROOM` over, so
    that the fit rounds each corner rather than merging them into one that turns back."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    u = np.array([math.cos(heading_in), math.sin(heading_in)])
    n = np.array([-u[1], u[0]])
    if float((b - a) @ n) < 0.0:
        n = -n  # the frame's second axis points to the side the route turns to
    half = 0.5 * math.hypot(*(b - a))
    if half >= min_radius * KEYHOLE_RADIUS_SHARE:
        return None
    across = (b - a) / max(2.0 * half, 1e-9)
    ahead = np.array([across[1], -across[0]])
    if float(ahead @ u) < 0.0:
        ahead = -ahead
    radius = KEYHOLE_RADIUS_SHARE * min_radius
    for _ in range(40):
        depth = math.sqrt(radius**2 - half**2)
        centre = 0.5 * (a + b) + depth * ahead
        start = math.atan2(float((a - centre) @ n), float((a - centre) @ u))
        stop = math.atan2(float((b - centre) @ n), float((b - centre) @ u))
        sweep = (stop - start) % (2.0 * math.pi)
        steps = max(2, math.ceil(sweep / KEYHOLE_STEP_RAD))
        step = sweep / steps
        # The turn at a: from the lane's heading onto the first chord.
        first = start + 0.5 * math.pi + 0.5 * step
        turn_a = abs(math.atan2(math.sin(first), math.cos(first)))
        chord = 2.0 * radius * math.sin(0.5 * step)
        if min_radius * (math.tan(0.5 * turn_a) + math.tan(0.5 * step)) * KEYHOLE_ROOM <= chord:
            break
        radius *= 1.05
    angles = start + step * np.arange(1, steps)
    ring = centre + radius * (np.cos(angles)[:, None] * u + np.sin(angles)[:, None] * n)
    return np.vstack([a, ring, b])


def drivable_passages(poly: RoutePolyline, min_radius: float) -> RoutePolyline:
    """``poly`` with its U-turns and lane shifts redrawn as a car drives them."""
    return drivable_shifts(drivable_uturns(poly, min_radius))


def drivable_uturns(poly: RoutePolyline, min_radius: float) -> RoutePolyline:
    """``poly`` with each U-turn passage narrower than the car's circle redrawn as a
    keyhole (:func:`keyhole`), a U-turn being a passage that turns more than
    :data:`UTURN_RAD` (:func:`_turned`); the passage's internal lanes share its points in
    proportion to their lengths as drawn, and the first of them is listed in
    ``keyholes``. Unchanged where there is none."""
    for first, last, owners in reversed(passages(poly)):
        pts = poly.points
        if first < 1 or last > len(pts) - 2:
            continue
        if not _is_uturn(pts, first, last, min_radius):
            continue
        ring = keyhole(pts[first], _heading(pts[first - 1], pts[first]), pts[last], min_radius)
        if ring is None:
            continue
        bounds = _shares(poly, owners, first, len(ring))
        poly = _splice(poly, first, last, ring, np.ones(len(ring), bool), bounds)
        poly = replace(poly, keyholes=(poly.stretches[owners[0]].lane, *poly.keyholes))
    return poly


def shift_curve(before, after, ahead: float, half: float, inside: float, step: float = 1.0):
    """The S-curve that spreads a lane shift: from the lane ``before`` (its points, ending
    where the shift's passage starts) onto the lane ``after`` (its points, from where the
    passage ends), ``ahead`` metres further on along ``before``'s last heading.

    Over ``half`` metres either side of the passage (and the passage between) the car
    blends from ``before`` (its end produced straight on) to ``after`` (its start produced
    straight back) with the weight ``(1 - cos(pi*u))/2``, as a lane change does.
    Returns the points, every ``step`` metres or less, and the indices of the first and
    last of the middle ``inside`` metres (the internal lane's share)."""
    before, after = np.asarray(before, float), np.asarray(after, float)
    u_in = _unit(before[-1] - before[-2])
    u_out = _unit(after[1] - after[0])
    span = ahead + 2.0 * half
    middle = 0.5 * ahead + 0.5 * min(inside, span - 2.0 * step) * np.array([-1.0, 1.0])
    tau = np.unique(np.concatenate([
        np.linspace(-half, middle[0], max(2, math.ceil((middle[0] + half) / step) + 1)),
        np.linspace(middle[0], middle[1], max(2, math.ceil((middle[1] - middle[0]) / step) + 1)),
        np.linspace(middle[1], ahead + half, max(2, math.ceil((ahead + half - middle[1]) / step) + 1)),
    ]))  # fmt: skip
    left = np.where(
        (tau <= 0.0)[:, None], resample(before[::-1], -tau), before[-1] + np.maximum(tau, 0.0)[:, None] * u_in
    )
    right = np.where(
        (tau >= ahead)[:, None],
        resample(after, tau - ahead),
        after[0] - np.maximum(ahead - tau, 0.0)[:, None] * u_out,
    )
    weight = blend_weight((tau + half) / span)
    curve = (1.0 - weight)[:, None] * left + weight[:, None] * right
    return curve, int(np.searchsorted(tau, middle[0] - 1e-9)), int(np.searchsorted(tau, middle[1] - 1e-9))


def drivable_shifts(poly: RoutePolyline) -> RoutePolyline:
    """``poly`` with each lane shift (:data:`SHIFT_TURN_RAD`, :data:`SHIFT_MIN_M`) drawn
    shorter than :data:`SHIFT_LENGTH_PER_M` per metre sideways redrawn as an S-curve
    (:func:`shift_curve`) over the lanes either side; the passage's internal lanes keep its
    middle, as long as they are drawn. Unchanged where there is none."""
    for first, last, owners in reversed(passages(poly, bridge=SHIFT_BRIDGE_M)):
        pts, st = poly.points, poly.stretches
        k_in, k_out = owners[0] - 1, owners[-1] + 1
        if k_in < 0 or k_out >= len(st) or st[k_in].internal or st[k_out].internal:
            continue
        u_in, u_out = _unit(pts[first] - pts[first - 1]), _unit(pts[last + 1] - pts[last])
        turn = abs(float(wrap_angle(math.atan2(u_out[1], u_out[0]) - math.atan2(u_in[1], u_in[0]))))
        step = pts[last] - pts[first]
        sideways = shift_offset(u_in, u_out, step)
        ahead = max(float(step @ u_in), 0.0)
        wiggle = _wiggle(pts[first : last + 1])
        if turn >= SHIFT_TURN_RAD or (sideways <= SHIFT_MIN_M and not WIGGLE_M < wiggle <= WIGGLE_MAX_M):
            continue
        before, after = pts[st[k_in].start : first + 1], pts[last : st[k_out].stop]
        half = min(
            max(0.5 * SHIFT_LENGTH_PER_M * sideways, SHIFT_MIN_HALF_M),
            SHIFT_LANE_SHARE * min(polyline_length(before), polyline_length(after)),
        )
        if half < SHIFT_MIN_HALF_M or ahead >= 2.0 * half:
            continue
        inside = polyline_length(pts[first : last + 1])
        curve, mid_a, mid_b = shift_curve(before, after, ahead, half, inside)
        station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        i0 = int(np.searchsorted(station, station[first] - half, side="right"))
        j0 = int(np.searchsorted(station, station[last] + half, side="left")) - 1
        junction = np.zeros(len(curve), bool)
        junction[mid_a + 1 : mid_b + 1] = True  # as route_polyline flags an internal lane's points
        bounds = {k_in: (st[k_in].start, i0 + mid_a + 1)}
        bounds.update(_shares(poly, owners, i0 + mid_a, mid_b - mid_a + 1))
        bounds[k_out] = (i0 + mid_b, None)
        poly = _splice(poly, i0, j0, curve, junction, bounds)
    return poly


def _wiggle(shape) -> float:
    """How far [m] the polyline ``shape`` strays from the chord between its ends."""
    shape = np.asarray(shape, float)
    d = shape[-1] - shape[0]
    norm = max(math.hypot(d[0], d[1]), 1e-9)
    rel = shape - shape[0]
    return float(np.max(np.abs(d[0] * rel[:, 1] - d[1] * rel[:, 0]), initial=0.0) / norm)


def _shares(poly: RoutePolyline, owners, base: int, count: int) -> dict[int, tuple[int, int]]:
    """Points ``base .. base+count-1`` shared out among the internal lanes ``owners`` in
    proportion to their lengths as drawn: ``{stretch: (start, stop)}``."""
    st = poly.stretches
    drawn = np.array([polyline_length(poly.points[st[k].start : st[k].stop]) for k in owners])
    share = np.cumsum(drawn) / max(drawn.sum(), 1e-9)
    cuts = np.concatenate([[0], np.round(share * (count - 1)).astype(int)])
    bounds = {
        k: (base + int(lo), base + int(max(hi, lo + 1)) + 1) for k, lo, hi in zip(owners, cuts[:-1], cuts[1:])
    }
    bounds[owners[-1]] = (bounds[owners[-1]][0], base + count)
    return bounds


def _splice(poly: RoutePolyline, i0: int, j0: int, new_points, new_junction, bounds) -> RoutePolyline:
    """``poly`` with its points ``i0 .. j0`` (inclusive) replaced by ``new_points``.

    ``bounds`` gives the new ``(start, stop)`` of each stretch the redraw touches (``None``:
    the old one, moved with the points after the redraw); stretches before it keep their
    points and those after move with them."""
    added = len(new_points) - (j0 + 1 - i0)
    stretches = []
    for k, s in enumerate(poly.stretches):
        if k in bounds:
            lo, hi = bounds[k]
            s = replace(s, start=lo, stop=s.stop + added if hi is None else hi)
        elif s.start >= j0:
            s = replace(s, start=s.start + added, stop=s.stop + added)
        stretches.append(s)
    points = np.vstack([poly.points[:i0], new_points, poly.points[j0 + 1 :]])
    junction = np.concatenate([poly.junction[:i0], new_junction, poly.junction[j0 + 1 :]])
    return replace(poly, points=points, junction=junction.astype(bool), stretches=stretches)


def shift_offset(u_in, u_out, step) -> float:
    """How far [m] a passage ``step`` (its end less its start) puts the lane out beside
    the lane in, both ways: from the line of the way in produced forward, and from the line
    of the way out produced back. A lane shift is off both lines to the same side; a curve
    is off them to opposite sides (a gentle bend drawn long is not a shift). ``u_in`` and
    ``u_out`` are the unit headings of the lanes either side."""
    ahead_of_in = float(u_in[0] * step[1] - u_in[1] * step[0])
    behind_out = float(u_out[0] * step[1] - u_out[1] * step[0])
    if ahead_of_in * behind_out <= 0.0:
        return 0.0
    return min(abs(ahead_of_in), abs(behind_out))


def _is_uturn(pts, first: int, last: int, min_radius: float) -> bool:
    """Whether the passage ``pts[first..last]`` turns the route back: it turns more than
    :data:`UTURN_RAD` itself, or more than :data:`UTURN_PASSAGE_RAD` and, with the lanes
    within the car's circle (``2*min_radius``) either side, more than :data:`UTURN_RAD`
    (Ingolstadt's node ``370357925``: 121 degrees in the passage, 175 with the lanes'
    ends)."""
    turned = _turned(pts[first - 1 : last + 2])
    if turned > UTURN_RAD:
        return True
    if turned <= UTURN_PASSAGE_RAD:
        return False
    station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    reach = 2.0 * min_radius
    i0 = max(int(np.searchsorted(station, station[first] - reach, side="right")) - 1, 0)
    j0 = min(int(np.searchsorted(station, station[last] + reach, side="left")), len(pts) - 1)
    return _turned(pts[min(i0, first - 1) : max(j0, last + 1) + 1]) > UTURN_RAD


def _turned(shape) -> float:
    """How far [rad] the polyline ``shape`` turns from its first chord to its last: the
    larger of the headings' difference and the sum of its vertices' turns, so that a
    passage SUMO draws zigzagging back on itself (Ingolstadt's node ``1423242665``: 172
    degrees, three small turns, 173 degrees, between lane ends 1.9 m apart) is a U-turn,
    although its ends' headings differ by 73 degrees. Chords under :data:`NOISE_CHORD_M`
    are left out but for the ways in and out; a vertex turning more than
    :data:`REVERSAL_RAD` turns either way, and leaves the ends' headings to decide
    (Ingolstadt's node ``3214665944`` draws a straight passage back on itself for 2.8 m)."""
    chords = np.diff(np.asarray(shape, float), axis=0)
    kept = np.hypot(chords[:, 0], chords[:, 1]) >= NOISE_CHORD_M
    kept[[0, -1]] = True  # the ways in and out
    chords = chords[kept]
    heading = np.arctan2(chords[:, 1], chords[:, 0])
    ends = abs(float(wrap_angle(heading[-1] - heading[0])))
    turns = wrap_angle(np.diff(heading))
    if np.any(np.abs(turns) > REVERSAL_RAD):  # a drawn reversal: its turn's side is noise
        return ends
    return max(ends, abs(float(np.sum(turns))))


def _heading(a, b) -> float:
    return math.atan2(b[1] - a[1], b[0] - a[0])


def _unit(v) -> np.ndarray:
    return np.asarray(v, float) / max(math.hypot(v[0], v[1]), 1e-12)
