"""U-turns a car can drive: a junction passage that reverses the route, redrawn as a keyhole.

SUMO draws a U-turn (a turnaround connection, or a left turn into the other carriageway
of a divided road) as an internal lane between the two lanes' ends, often only a few
metres apart: closer than the car's turning circle (``2*min_radius``, 7.7 m for the
passenger car). No curve of radius ``min_radius`` joins them, and a fit of the lane as
drawn merged the U-turn's corners into one that turned the route back a hundred metres
early (Ingolstadt: 56 of 1,000 routes). A driver swings wide: the passage here becomes a
keyhole (:func:`keyhole`), a circle through the lane's end and the other lane's start,
ahead of them, drawn as a polygon whose corners the fitter rounds as any other (the
junction tolerance applies to it).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from fleet.path import wrap_angle
from networks.sumo import RoutePolyline

#: A passage whose way out heads more than this [rad] from its way in is a U-turn.
UTURN_RAD = math.radians(150.0)
#: The keyhole's radius, as a share of the car's least radius: room for the fitter's
#: curves, which cut each polygon corner with a radius of at least ``min_radius``.
KEYHOLE_RADIUS_SHARE = 1.3
#: The polygon's corners, at most this many radians of the circle apart.
KEYHOLE_STEP_RAD = math.radians(45.0)
#: Each chord is this much longer than the two arcs at its ends need.
KEYHOLE_ROOM = 1.2


def passages(poly: RoutePolyline) -> list[tuple[int, int, list[int]]]:
    """Runs of internal lanes along the route: ``(first point, last point, stretch indices)``."""
    out, k, stretches = [], 0, poly.stretches
    while k < len(stretches):
        if stretches[k].internal:
            first = k
            while k + 1 < len(stretches) and stretches[k + 1].internal:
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


def drivable_uturns(poly: RoutePolyline, min_radius: float) -> RoutePolyline:
    """``poly`` with each U-turn passage narrower than the car's circle redrawn as a
    keyhole (:func:`keyhole`); the passage's internal lanes share its points in
    proportion to their lengths as drawn. Unchanged where there is none."""
    pts = poly.points
    redrawn = []
    for first, last, owners in passages(poly):
        if first < 1 or last > len(pts) - 2:
            continue
        h_in = math.atan2(*(pts[first] - pts[first - 1])[::-1])
        h_out = math.atan2(*(pts[last + 1] - pts[last])[::-1])
        if abs(float(wrap_angle(h_out - h_in))) <= UTURN_RAD:
            continue
        ring = keyhole(pts[first], h_in, pts[last], min_radius)
        if ring is not None:
            redrawn.append((first, last, owners, ring))
    if not redrawn:
        return poly
    points, junction, stretches = [], [], [replace(s) for s in poly.stretches]
    kept = 0
    for first, last, owners, ring in redrawn:
        points.extend(pts[kept:first])
        junction.extend(poly.junction[kept:first])
        base = len(points)
        points.extend(ring)
        junction.extend([True] * len(ring))
        kept = last + 1
        # Each internal lane of the passage gets a share of the ring by its drawn length.
        drawn = np.array([_length(pts[poly.stretches[k].start : poly.stretches[k].stop]) for k in owners])
        share = np.cumsum(drawn) / max(drawn.sum(), 1e-9)
        cuts = np.concatenate([[0], np.round(share * (len(ring) - 1)).astype(int)])
        for k, lo, hi in zip(owners, cuts[:-1], cuts[1:]):
            stretches[k] = replace(stretches[k], start=base + int(lo), stop=base + int(max(hi, lo + 1)) + 1)
        stretches[owners[-1]] = replace(stretches[owners[-1]], stop=base + len(ring))
        added = len(ring) - (last + 1 - first)
        for k in range(owners[-1] + 1, len(stretches)):
            stretches[k] = replace(
                stretches[k], start=stretches[k].start + added, stop=stretches[k].stop + added
            )
    points.extend(pts[kept:])
    junction.extend(poly.junction[kept:])
    return replace(
        poly, points=np.asarray(points, float), junction=np.asarray(junction, bool), stretches=stretches
    )


def _length(shape) -> float:
    return float(np.hypot(*np.diff(shape, axis=0).T).sum()) if len(shape) > 1 else 0.0
