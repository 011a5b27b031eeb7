"""One compile setting for every compiled kernel of the project.

``kernel`` is numba's nopython mode, cached on disk, with the GIL released and numpy's
float semantics (a division by zero gives ``inf`` or ``nan``, as the numpy code it
replaces would, instead of raising). Scalar helpers compiled with it are called both
from batch kernels and, through thin wrappers, from Python, so a formula is written once.
"""

from __future__ import annotations

import numba

kernel = numba.njit(cache=True, nogil=True, error_model="numpy")

__all__ = ["inline", "kernel"]

#: The same, inlined into its callers at compile time: for the small helpers of a
#: per-agent loop, where a call costs more than the arithmetic.
inline = numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
