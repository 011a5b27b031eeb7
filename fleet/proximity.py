"""Which agents have another agent within a radius: a sorted cell grid.

The fleet's collision check asks this of every agent on the road. A KD-tree's
``query_pairs`` lists every close pair, so its cost grows with the crowding (a
jam of N agents has O(N^2) pairs); here each agent stops at the first neighbour
found, so the cost is one sort plus a bounded scan per agent, however crowded.
"""

from __future__ import annotations

import numba
import numpy as np

#: Cells per row in the cell key; rows and columns are offset to stay positive.
_ROW = 1 << 31


def has_neighbour(x, y, radius: float) -> np.ndarray:
    """``mask[i]``: some ``j != i`` lies closer than ``radius`` to agent ``i`` [m].

    Points are binned into square cells of side ``radius`` and sorted by cell; a
    neighbour closer than ``radius`` lies in one of the 3x3 cells around a point.
    """
    x, y = np.ascontiguousarray(x, float), np.ascontiguousarray(y, float)
    mask = np.zeros(x.size, bool)
    if x.size < 2:
        return mask
    if not (np.isfinite(x).all() and np.isfinite(y).all()):
        raise ValueError("has_neighbour: positions must be finite; a NaN position means a diverged agent")
    col = np.floor((x - x.min()) / radius).astype(np.int64) + 1
    row = np.floor((y - y.min()) / radius).astype(np.int64) + 1
    key = col * _ROW + row
    order = np.argsort(key)
    _scan(key[order], x[order], y[order], radius, mask, order)
    return mask


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _scan(key, x, y, radius, mask, order):
    """For each point (in cell order), look through the three column ranges of cells
    ``col-1..col+1`` x ``row-1..row+1`` until one neighbour is closer than ``radius``.

    The start of each range only moves forward as the points go by in key order, so
    the three starts are kept as running pointers, not searched for."""
    r2 = radius * radius
    n = key.size
    starts = np.zeros(3, np.int64)
    for p in range(n):
        found = False
        for c in range(3):
            lo_key = key[p] + (c - 1) * _ROW - 1
            q = starts[c]
            while q < n and key[q] < lo_key:
                q += 1
            starts[c] = q
            while q < n and key[q] <= lo_key + 2:
                if q != p and (x[q] - x[p]) ** 2 + (y[q] - y[p]) ** 2 < r2:
                    found = True
                    break
                q += 1
            if found:
                break
        mask[order[p]] = found
