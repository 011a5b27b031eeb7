"""Vehicle bodies as oriented rectangles: which pairs overlap.

A body is its centre, heading, length and width. Candidate pairs come from a sorted cell
grid (cells as wide as the longest body's diagonal, so two overlapping bodies lie in
neighbouring cells); each candidate is decided by the separating-axis test on the four
edge directions of the two rectangles. The cost is one sort plus a scan of neighbouring
cells, not a test of every pair.
"""

from __future__ import annotations

import math

import numpy as np

from fleet.jit import argument, inline, kernel

#: Cells per row in the cell key; rows and columns are offset to stay positive.
_ROW = 1 << 31


def fronts(x, y, heading, front_offset):
    """Front bumpers (SUMO's vehicle position) of rear-axle poses ``front_offset`` ahead [m]."""
    return x + front_offset * np.cos(heading), y + front_offset * np.sin(heading)


def centres(front_x, front_y, heading, length):
    """Body centres from front-bumper positions (SUMO's vehicle position) [m]."""
    return front_x - 0.5 * length * np.cos(heading), front_y - 0.5 * length * np.sin(heading)


def overlapping_pairs(cx, cy, heading, length, width) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs ``(i, j)``, ``i < j``, of bodies whose rectangles overlap (one compiled
    pass: :func:`_grid_pairs`)."""
    n = np.size(cx)
    if n < 2:
        empty = np.zeros(0, np.int64)
        return empty, empty
    cx, cy, heading, length, width = (argument(a, n) for a in (cx, cy, heading, length, width))
    i, j, count = _grid_pairs(cx, cy, heading, length, width)
    if count < 0:
        raise ValueError("overlapping_pairs: poses must be finite; drop diverged vehicles first")
    return i[:count], j[:count]


@kernel
def _grid_pairs(cx, cy, heading, length, width):
    """The cell grid (cells as wide as the longest diagonal), its keys sorted, and the
    overlapping pairs among them (:func:`_pairs`), as indices into the arguments with
    ``i < j``; ``count`` -1 if a pose is not finite."""
    n = cx.size
    cell, x0, y0 = 0.0, np.inf, np.inf
    for p in range(n):
        if not (math.isfinite(cx[p]) and math.isfinite(cy[p]) and math.isfinite(heading[p])):
            return np.zeros(0, np.int64), np.zeros(0, np.int64), -1
        cell = max(cell, math.hypot(length[p], width[p]))
        x0, y0 = min(x0, cx[p]), min(y0, cy[p])
    key = np.empty(n, np.int64)
    for p in range(n):
        key[p] = (int(math.floor((cx[p] - x0) / cell)) + 1) * _ROW + int(math.floor((cy[p] - y0) / cell)) + 1
    order = np.argsort(key, kind="mergesort")
    i, j, count = _pairs(key[order], cx[order], cy[order], heading[order], length[order], width[order])
    for m in range(count):
        a, b = order[i[m]], order[j[m]]
        i[m], j[m] = min(a, b), max(a, b)
    return i, j, count


@inline
def _overlap(xa, ya, ha, la, wa, xb, yb, hb, lb, wb):
    """Separating-axis test of two rectangles (centre, heading, length, width)."""
    dx, dy = xb - xa, yb - ya
    for axis in range(4):
        angle = ha if axis < 2 else hb
        if axis % 2 == 1:
            angle += 0.5 * np.pi
        ux, uy = np.cos(angle), np.sin(angle)
        ca, sa = abs(np.cos(ha - angle)), abs(np.sin(ha - angle))
        cb, sb = abs(np.cos(hb - angle)), abs(np.sin(hb - angle))
        ra = 0.5 * (la * ca + wa * sa)
        rb = 0.5 * (lb * cb + wb * sb)
        if abs(dx * ux + dy * uy) > ra + rb:
            return False
    return True


@kernel
def _pairs(key, x, y, h, length, width):
    """Every overlapping pair among points sorted by cell key: for each point, the
    points after it in the same column range and those in the next column's range."""
    n = key.size
    cap = 4 * n + 16
    out_i = np.empty(cap, np.int64)
    out_j = np.empty(cap, np.int64)
    count = 0
    starts = np.zeros(2, np.int64)
    for p in range(n):
        for c in range(2):  # the point's own column (rows r-1..r+1), then the next column
            lo_key = key[p] + c * _ROW - 1
            q = starts[c]
            while q < n and key[q] < lo_key:
                q += 1
            starts[c] = q
            while q < n and key[q] <= lo_key + 2:
                if (c == 1 or q > p) and _overlap(
                    x[p], y[p], h[p], length[p], width[p], x[q], y[q], h[q], length[q], width[q]
                ):
                    if count == cap:
                        cap *= 2
                        grown_i, grown_j = np.empty(cap, np.int64), np.empty(cap, np.int64)
                        grown_i[:count], grown_j[:count] = out_i[:count], out_j[:count]
                        out_i, out_j = grown_i, grown_j
                    out_i[count], out_j[count] = p, q
                    count += 1
                q += 1
    return out_i, out_j, count


def pair_names(names, i, j) -> list[tuple[str, str]]:
    """The overlapping pairs ``(i[k], j[k])`` by their vehicles' names, each pair in one
    order (sorted): the key of an overlap episode, whichever order a step lists them in."""
    pairs = zip(np.asarray(i).tolist(), np.asarray(j).tolist())
    return [tuple(sorted((names[a], names[b]))) for a, b in pairs]


def overlap_depths(cx, cy, heading, length, width, i, j) -> np.ndarray:
    """How deep each overlapping pair ``(i[k], j[k])`` is [m]: the separating-axis
    penetration, the least shift along any of the four edge directions that parts them."""
    if not np.size(i):  # the usual step: none (the chain below costs tens of microseconds)
        return np.zeros(0)
    cx, cy, heading = (np.asarray(a, float) for a in (cx, cy, heading))
    length = np.broadcast_to(np.asarray(length, float), cx.shape)
    width = np.broadcast_to(np.asarray(width, float), cx.shape)
    i, j = np.asarray(i, np.int64), np.asarray(j, np.int64)
    ha, hb = heading[i], heading[j]
    dx, dy = cx[j] - cx[i], cy[j] - cy[i]
    depth = np.full(i.size, np.inf)
    for angle in (ha, ha + 0.5 * np.pi, hb, hb + 0.5 * np.pi):
        ra = 0.5 * (length[i] * np.abs(np.cos(ha - angle)) + width[i] * np.abs(np.sin(ha - angle)))
        rb = 0.5 * (length[j] * np.abs(np.cos(hb - angle)) + width[j] * np.abs(np.sin(hb - angle)))
        depth = np.minimum(depth, ra + rb - np.abs(dx * np.cos(angle) + dy * np.sin(angle)))
    return np.maximum(depth, 0.0)
