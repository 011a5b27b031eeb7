"""The thesis's §5 simulations on the Appendix C path, faithful and default.

Four runs: the Appendix C settings and the Table 3 settings, each with the thesis's
own loop (``thesis-*``: bang-bang planner, point-mass model) and with the default
follower (``default-*``: time-optimal profile, kinematic bicycle of the RC10T3).
"""

from __future__ import annotations

from dataclasses import dataclass

from fleet.agent import AgentBatch, Controller, Trace, simulate
from fleet.path import Path, appendix_c_path
from fleet.sensors import SensorModel
from fleet.speed import Limits, time_optimal_time
from fleet.thesis_cases import APPENDIX_C, NOISE_CASES, TABLE_3, Settings


@dataclass
class RunResult:
    """Figures of one run, plus its trace for plots."""

    name: str
    traversal_time_s: float
    time_optimal_s: float
    max_cross_track_m: float
    rms_cross_track_m: float
    peak_speed_mps: float
    peak_lateral_accel_mps2: float
    limits_exceeded: bool
    completed: bool
    trace: Trace
    localizer: str = "truth"
    max_estimate_error_m: float = 0.0
    rms_estimate_error_m: float = 0.0

    @property
    def time_ratio(self) -> float:
        return self.traversal_time_s / self.time_optimal_s

    def summary(self) -> dict:
        """The run as the ``--json`` object."""
        return {
            "name": self.name,
            "traversal_time_s": self.traversal_time_s,
            "time_optimal_s": self.time_optimal_s,
            "time_ratio": self.time_ratio,
            "max_cross_track_m": self.max_cross_track_m,
            "rms_cross_track_m": self.rms_cross_track_m,
            "peak_speed_mps": self.peak_speed_mps,
            "peak_lateral_accel_mps2": self.peak_lateral_accel_mps2,
            "limits_exceeded": self.limits_exceeded,
            "completed": self.completed,
            "localizer": self.localizer,
            "max_estimate_error_m": self.max_estimate_error_m,
            "rms_estimate_error_m": self.rms_estimate_error_m,
        }


def run(
    settings: Settings,
    follower: str,
    path: Path | None = None,
    max_time: float = 60.0,
    sensors: SensorModel | None = None,
    localizer: str | None = None,
    name: str | None = None,
) -> RunResult:
    """One run of ``follower`` (``"thesis"`` or ``"default"``) with ``settings``.

    With ``sensors`` and ``localizer`` the follower steers on the estimate; the
    metrics stay on the truth.
    """
    path = appendix_c_path() if path is None else path
    if follower == "thesis":
        controller = Controller.thesis(settings.dt)
    elif follower == "default":
        controller = Controller(dt=settings.dt)
    else:
        raise ValueError(f"follower {follower!r} is unknown; use 'thesis' or 'default'")
    batch = AgentBatch([path], [0], settings.params(), controller, sensors=sensors, localizer=localizer)
    state, trace = simulate(batch, batch.initial_state(), max_time, trace_agents=[0])
    m = state.metrics
    bound = time_optimal_time(path, Limits(settings.vmax, settings.amaxlat, settings.amaxlon))
    return RunResult(
        name=name or f"{follower}-{settings.name}",
        traversal_time_s=float(state.arrival_time[0]),
        time_optimal_s=bound,
        max_cross_track_m=float(m.max_abs_cross_track[0]),
        rms_cross_track_m=float(m.rms_cross_track[0]),
        peak_speed_mps=float(m.peak_speed[0]),
        peak_lateral_accel_mps2=float(m.peak_lateral_accel[0]),
        limits_exceeded=bool(m.any_limit_exceeded[0]),
        completed=bool(state.arrived[0]),
        trace=trace,
        localizer=localizer or "truth",
        max_estimate_error_m=float(m.max_estimate_error[0]),
        rms_estimate_error_m=float(m.rms_estimate_error[0]),
    )


def run_all() -> list[RunResult]:
    """The four runs of ``pathfleet thesis``, in a fixed order."""
    return [run(s, f) for f in ("thesis", "default") for s in (APPENDIX_C, TABLE_3)]


def run_noise(settings: Settings = APPENDIX_C) -> list[RunResult]:
    """The noisy runs of ``pathfleet thesis --noise``: the default follower on each
    sensor case, once with each localizer, named ``<case>-<localizer>``."""
    return [
        run(settings, "default", sensors=model, localizer=loc, name=f"{case}-{loc}")
        for case, model in NOISE_CASES.items()
        for loc in ("thesis", "default")
    ]
