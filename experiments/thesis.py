"""The thesis's §5 simulations on the Appendix C path, faithful and default.

Four runs: the Appendix C settings and the Table 3 settings, each with the thesis's
own loop (``thesis-*``: bang-bang planner, point-mass model) and with the default
follower (``default-*``: time-optimal profile, kinematic bicycle of the RC10T3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleet.agent import AgentBatch, AgentParams, Controller, Trace, simulate
from fleet.path import Path, appendix_c_path
from fleet.sensors import GPS_PRESETS, SensorModel
from fleet.speed import Limits, time_optimal_time


@dataclass(frozen=True)
class Settings:
    """Inputs of one simulation (Table 3 layout)."""

    name: str
    dt: float
    vmax: float
    amaxlat: float
    amaxlon: float
    mass: float
    k_path: float
    k_heading: float

    def params(self, n: int = 1, **overrides) -> AgentParams:
        """Agent parameters for ``n`` agents with these settings, on the RC10T3's geometry."""
        values = {name: getattr(self, name) for name in ("vmax", "amaxlat", "amaxlon", "mass")}
        values.update(k_path=self.k_path, k_heading=self.k_heading, **overrides)
        return AgentParams.broadcast(n, vehicle_preset="rc10t3", **values)


#: Appendix C: dt 0.1 s, vmax 8 m/s, 3/4 g, Kpath 100, Kheading 10, m 1.75 kg.
APPENDIX_C = Settings("appc", 0.1, 8.0, 7.35, 7.35, 1.75, 100.0, 10.0)
#: Table 3: dt 0.05 s, vmax 10 m/s, 3/4 g, m 10 kg, Kpath 2000, Kheading 100.
TABLE_3 = Settings("table3", 0.05, 10.0, 7.35, 7.35, 10.0, 2000.0, 100.0)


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


def _truck_sensors(**overrides) -> SensorModel:
    """The RC10T3's encoders (4 slots, Appendix D) with 1 % wheel slip, plus ``overrides``."""
    base = dict(encoder_slots=4, wheel_diameter=0.05588, track=0.254, slip_sigma=0.01, seed=2001)
    base.update(overrides)
    return SensorModel(**base)


#: §5.3 and §7: sensor cases, each run with both localizers. The thesis's simulation
#: took a GPS fix every control step and an encoder position with white noise;
#: Figs. 20-21 differ in the encoder noise only.
NOISE_CASES = {
    "fig20": _truck_sensors(gps_sigma=1.0, gps_rate_hz=10.0, encoder_sigma=0.02),
    "fig21": _truck_sensors(gps_sigma=1.0, gps_rate_hz=10.0, encoder_sigma=0.20),
    # §7: the receivers of §6.2 as the only position source; the encoders give odometry.
    "gps4hz": _truck_sensors(encoder_sigma=np.inf, **GPS_PRESETS["gps1m4hz"]),
    "gps10hz": _truck_sensors(encoder_sigma=np.inf, **GPS_PRESETS["gps10hz"]),
}


def run_noise(settings: Settings = APPENDIX_C) -> list[RunResult]:
    """The noisy runs of ``pathfleet thesis --noise``: the default follower on each
    sensor case, once with each localizer, named ``<case>-<localizer>``."""
    return [
        run(settings, "default", sensors=model, localizer=loc, name=f"{case}-{loc}")
        for case, model in NOISE_CASES.items()
        for loc in ("thesis", "default")
    ]
