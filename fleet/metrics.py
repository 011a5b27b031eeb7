"""Per-agent run metrics, accumulated step by step with a leading agent axis."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

#: A limit counts as exceeded beyond this relative margin (float round-off).
LIMIT_MARGIN = 1e-6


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

    @classmethod
    def zeros(cls, n: int) -> Metrics:
        return cls(
            **{
                f.name: np.zeros(n, dtype=np.int64 if f.name.endswith(("steps", "violations")) else float)
                for f in fields(cls)
            }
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
    ) -> Metrics:
        """Add one step for the ``active`` agents."""
        est = np.where(active, estimate_error, 0.0)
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
            sum_sq_estimate_error=self.sum_sq_estimate_error + est * est,
        )

    @property
    def rms_cross_track(self) -> np.ndarray:
        return np.sqrt(self.sum_sq_cross_track / np.maximum(self.steps, 1))

    @property
    def rms_estimate_error(self) -> np.ndarray:
        return np.sqrt(self.sum_sq_estimate_error / np.maximum(self.steps, 1))

    @property
    def any_limit_exceeded(self) -> np.ndarray:
        return (self.speed_violations + self.lateral_violations + self.longitudinal_violations) > 0
