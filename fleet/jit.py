"""One compile setting for every compiled kernel of the project.

``kernel`` is numba's nopython mode, cached on disk, with the GIL released and numpy's
float semantics (a division by zero gives ``inf`` or ``nan``, as the numpy code it
replaces would, instead of raising). Scalar helpers compiled with it are called both
from batch kernels and, through thin wrappers, from Python, so a formula is written once.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numba
import numpy as np

kernel = numba.njit(cache=True, nogil=True, error_model="numpy")

__all__ = ["argument", "every_row", "inline", "kernel", "np_max", "np_min"]

#: The same, inlined into its callers at compile time: for the small helpers of a
#: per-agent loop, where a call costs more than the arithmetic.
inline = numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")


@inline
def np_min(a, b):
    """``np.minimum`` of two scalars, for kernels: NaN if either is (Python's ``min``
    would drop it)."""
    if a != a or b != b:
        return math.nan
    return a if a < b else b


@inline
def np_max(a, b):
    """``np.maximum`` of two scalars, for kernels: NaN if either is."""
    if a != a or b != b:
        return math.nan
    return a if a > b else b


def argument(value, shape, dtype=np.float64) -> np.ndarray:
    """``value`` as a kernel takes it: a C-contiguous array of ``shape`` and ``dtype``, a
    scalar broadcast. An array that already is one passes as it is: the per-step calls
    pay no copy and none of ``np.broadcast_to``'s overhead (a few microseconds each)."""
    if (
        type(value) is np.ndarray
        and value.dtype == dtype
        and value.shape == (shape if isinstance(shape, tuple) else (shape,))
        and value.flags.c_contiguous
    ):
        return value
    return np.ascontiguousarray(np.broadcast_to(np.asarray(value, dtype), shape))


def every_row(mask, n: int) -> np.ndarray:
    """``mask`` as a kernel takes a row mask (:func:`argument`), ``None`` meaning every
    one of ``n`` rows: a kept all-true array (kernels only read it), so that a call for
    every row pays no allocation."""
    return _all_true(n) if mask is None else argument(mask, n, np.bool_)


@lru_cache(maxsize=64)
def _all_true(n: int) -> np.ndarray:
    return np.ones(n, np.bool_)
