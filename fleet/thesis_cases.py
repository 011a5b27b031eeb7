"""The thesis's §5 simulation settings and sensor cases, as the thesis gives them.

:data:`APPENDIX_C` and :data:`TABLE_3` are the two settings of §5 (Appendix C's listing
and Table 3); :data:`NOISE_CASES` the sensor cases of §5.3 and §7. The simulations
themselves are :mod:`experiments.thesis`'s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleet.agent import AgentParams
from fleet.sensors import GPS_PRESETS, SensorModel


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
