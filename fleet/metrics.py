"""Per-agent run metrics, accumulated step by step with a leading agent axis."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

#: A limit counts as exceeded beyond this relative margin (float round-off).
LIMIT_MARGIN = 1e-6
#: Cross-track histogram for quantiles: 100 log-spaced bins from 1 mm to 10 m (each
#: 9.6 % wide), uint32 counts per agent; below 1 mm counts in the first bin, beyond
#: 10 m in the last (the maximum itself is kept exactly).
HIST_EDGES = np.geomspace(1e-3, 10.0, 101)
_LOG_LO, _LOG_STEP = np.log(HIST_EDGES[0]), np.log(HIST_EDGES[1] / HIST_EDGES[0])


@dataclass(frozen=True)
class Metrics:
    """Running truth-based metrics of each agent (arrays of shape ``(N,)``).

    Attributes:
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
        histogram: ``(N, 100)`` counts of ``|e|`` per :data:`HIST_EDGES` bin, for p95.
    """

    steps: np.ndarray
    max_abs_cross_track: np.ndarray
    sum_sq_cross_track: np.ndarray
    peak_speed: np.ndarray
    peak_lateral_accel: np.ndarray
    peak_longitudinal_accel: np.ndarray
    speed_violations: np.ndarray
    lateral_violations: np.ndarray
    longitudinal_violations: np.ndarray
    max_estimate_error: np.ndarray
    sum_sq_estimate_error: np.ndarray
    bound_violations: np.ndarray
    histogram: np.ndarray

    @classmethod
    def zeros(cls, n: int) -> Metrics:
        values = {
            f.name: np.zeros(n, dtype=np.int64 if f.name.endswith(("steps", "violations")) else float)
            for f in fields(cls)
            if f.name != "histogram"
        }
        return cls(**values, histogram=np.zeros((n, HIST_EDGES.size - 1), dtype=np.uint32))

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
    ) -> Metrics:
        """Add one step for the ``active`` agents."""
        est = np.where(active, estimate_error, 0.0)
        rows = np.flatnonzero(active)
        if rows.size:
            mag = np.abs(cross_track[rows])
            bins = ((np.log(np.maximum(mag, 1e-300)) - _LOG_LO) / _LOG_STEP).astype(np.int64)
            bins = np.clip(bins, 0, HIST_EDGES.size - 2)
            self.histogram[rows, bins] += 1  # in place: a histogram is an accumulator
        on = active.astype(np.int64)
        abs_e = np.where(active, np.abs(cross_track), 0.0)
        over = 1.0 + LIMIT_MARGIN
        return replace(
            self,
            steps=self.steps + on,
            max_abs_cross_track=np.maximum(self.max_abs_cross_track, abs_e),
            sum_sq_cross_track=self.sum_sq_cross_track + abs_e * abs_e,
            peak_speed=np.maximum(self.peak_speed, np.where(active, speed, 0.0)),
            peak_lateral_accel=np.maximum(self.peak_lateral_accel, np.where(active, lateral_accel, 0.0)),
            peak_longitudinal_accel=np.maximum(
                self.peak_longitudinal_accel, np.where(active, longitudinal_accel, 0.0)
            ),
            speed_violations=self.speed_violations + (active & (speed > vmax * over)),
            lateral_violations=self.lateral_violations + (active & (lateral_accel > amaxlat * over)),
            longitudinal_violations=self.longitudinal_violations
            + (active & (longitudinal_accel > amaxlon * over)),
            max_estimate_error=np.maximum(self.max_estimate_error, est),
            bound_violations=self.bound_violations + (active & (np.abs(cross_track) > error_bound)),
            sum_sq_estimate_error=self.sum_sq_estimate_error + est * est,
        )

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
