"""Per-agent run metrics, accumulated step by step with a leading agent axis."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fleet.jit import argument, inline, kernel

#: A limit counts as exceeded beyond this relative margin (float round-off).
LIMIT_MARGIN = 1e-6
#: Cross-track histogram for quantiles: 100 log-spaced bins from 1 mm to 10 m (each
#: 9.6 % wide), uint32 counts per agent; below 1 mm counts in the first bin, beyond
#: 10 m in the last (the maximum itself is kept exactly).
HIST_EDGES = np.geomspace(1e-3, 10.0, 101)
_LOG_LO, _LOG_STEP = np.log(HIST_EDGES[0]), np.log(HIST_EDGES[1] / HIST_EDGES[0])
FLOAT_FIELDS = (
    "max_abs_cross_track",
    "sum_sq_cross_track",
    "peak_speed",
    "peak_lateral_accel",
    "peak_longitudinal_accel",
    "max_estimate_error",
    "sum_sq_estimate_error",
    "distance",
)
COUNT_FIELDS = (
    "steps",
    "speed_violations",
    "lateral_violations",
    "longitudinal_violations",
    "bound_violations",
)


@dataclass(frozen=True)
class Metrics:
    """Running truth-based metrics of each agent, arrays of shape ``(N,)`` by name.

    Attributes (properties over two packed arrays, ``floats`` ``(8, N)`` and ``counts``
    ``(5, N)``, rows in the order of :data:`FLOAT_FIELDS` and :data:`COUNT_FIELDS`):
        steps: control steps driven.
        max_abs_cross_track: largest ``|e|`` [m].
        sum_sq_cross_track: sum of ``e^2`` over steps [m^2], for the RMS.
        peak_speed: largest speed [m/s].
        peak_lateral_accel: largest ``v^2*|kappa|`` of the driven curvature [m/s^2].
        peak_longitudinal_accel: largest ``|dv/dt|`` [m/s^2].
        speed_violations, lateral_violations, longitudinal_violations: steps over
            ``vmax``, ``amaxlat`` and ``amaxlon``.
        max_estimate_error, sum_sq_estimate_error: distance from the localizer's
            estimate to the true position [m], largest and summed squares.
        bound_violations: steps with ``|e|`` over the agent's error bound.
        distance: distance driven [m], the plant's ``ds`` summed (vehicle-km for safety rates).
        histogram: ``(N, 100)`` counts of ``|e|`` per :data:`HIST_EDGES` bin, for p95.
            It is an accumulator: each update adds to it in place (40 MB a step at
            100,000 agents is too much to copy), so it belongs to the newest state.
    """

    floats: np.ndarray
    counts: np.ndarray
    histogram: np.ndarray

    # For fleet.rows: the agents run along the fields' second axis; the histogram grows in place.
    AGENT_AXES = {"floats": 1, "counts": 1}
    ACCUMULATORS = ("histogram",)

    @classmethod
    def zeros(cls, n: int) -> Metrics:
        return cls(
            np.zeros((len(FLOAT_FIELDS), n)),
            np.zeros((len(COUNT_FIELDS), n), dtype=np.int64),
            np.zeros((n, HIST_EDGES.size - 1), dtype=np.uint32),
        )

    def update(
        self,
        active,
        cross_track,
        speed,
        lateral_accel,
        longitudinal_accel,
        vmax,
        amaxlat,
        amaxlon,
        estimate_error,
        error_bound=np.inf,
        distance=0.0,
    ) -> Metrics:
        """Add one step for the ``active`` agents (one compiled pass, :func:`_accumulate`):
        new ``floats`` and ``counts``, the histogram added to in place."""
        n = self.counts.shape[1]
        arrays = [
            argument(v, n)
            for v in (
                cross_track, speed, lateral_accel, longitudinal_accel, estimate_error,
                vmax, amaxlat, amaxlon, error_bound, distance,
            )
        ]  # fmt: skip
        active = argument(active, n, np.bool_)
        floats, counts = self.floats.copy(), self.counts.copy()
        _accumulate(active, *arrays, floats, counts, self.histogram)
        return Metrics(floats, counts, self.histogram)

    def __getattr__(self, name):
        if name in FLOAT_FIELDS:
            return self.floats[FLOAT_FIELDS.index(name)]
        if name in COUNT_FIELDS:
            return self.counts[COUNT_FIELDS.index(name)]
        raise AttributeError(name)

    @property
    def rms_cross_track(self) -> np.ndarray:
        return np.sqrt(self.sum_sq_cross_track / np.maximum(self.steps, 1))

    def cross_track_quantile(self, q: float = 0.95) -> np.ndarray:
        """The ``q`` quantile of ``|e|`` per agent [m], as its bin's upper edge (within 9.6 %)."""
        counts = self.histogram.astype(np.int64)
        total = counts.sum(axis=1)
        cum = np.cumsum(counts, axis=1)
        target = np.ceil(q * total)
        idx = np.argmax(cum >= target[:, None], axis=1)
        return np.where(total > 0, HIST_EDGES[idx + 1], np.nan)

    @property
    def rms_estimate_error(self) -> np.ndarray:
        return np.sqrt(self.sum_sq_estimate_error / np.maximum(self.steps, 1))

    @property
    def any_limit_exceeded(self) -> np.ndarray:
        return (self.speed_violations + self.lateral_violations + self.longitudinal_violations) > 0


@kernel
def _accumulate(
    active, cross_track, speed, lateral, longitudinal, estimate, vmax, amaxlat, amaxlon, bound, ds,
    floats, counts, hist,
):  # fmt: skip
    """One step of :meth:`Metrics.update`, per agent, into ``floats`` and ``counts`` (rows
    in the order of :data:`FLOAT_FIELDS` and :data:`COUNT_FIELDS`) and the histogram
    ``hist``, in place. A NaN (a diverged agent) propagates into the maxima as
    ``np.maximum`` would."""
    over = 1.0 + LIMIT_MARGIN
    last_bin = hist.shape[1] - 1
    for i in range(active.size):
        if not active[i]:
            continue
        mag = abs(cross_track[i])
        if mag < 10.0:
            b = int((math.log(max(mag, 1e-300)) - _LOG_LO) / _LOG_STEP)
            b = min(max(b, 0), last_bin)
        else:  # beyond the last edge, or NaN
            b = last_bin
        hist[i, b] += 1
        counts[0, i] += 1
        floats[0, i] = _max(floats[0, i], mag)
        floats[1, i] += mag * mag
        floats[2, i] = _max(floats[2, i], speed[i])
        floats[3, i] = _max(floats[3, i], lateral[i])
        floats[4, i] = _max(floats[4, i], longitudinal[i])
        floats[5, i] = _max(floats[5, i], estimate[i])
        floats[6, i] += estimate[i] * estimate[i]
        floats[7, i] += ds[i]
        counts[1, i] += speed[i] > vmax[i] * over
        counts[2, i] += lateral[i] > amaxlat[i] * over
        counts[3, i] += longitudinal[i] > amaxlon[i] * over
        counts[4, i] += mag > bound[i]


@inline
def _max(old, new):
    return new if (new > old or new != new) else old
