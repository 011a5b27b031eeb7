"""The truck's drive config (TOML), validated in full before any port opens.

```toml
vehicle = "rc10t3"
vmax = 3.0            # m/s; the planner's limits (eq. 1-3)
amaxlat = 3.0
amaxlon = 2.0
Mp = 0.1              # gains from an overshoot and a 1 % settling time [s] (§3.3)
ts = 1.0
datum = [42.3601, -71.0942, 10.0]   # lat, lon, alt of the local origin
gps_port = "/dev/ttyUSB0"
encoder_port = "/dev/ttyUSB1"
servo_port = "/dev/ttyACM0"

[path]                # the thesis's path model: [length, curvature] pieces (§2.1)
start = [0.0, 0.0, 0.0]
pieces = [[10.0, 0.0], [3.1416, 0.5], [10.0, 0.0]]

[steering]            # servo calibration (fleet.hardware.servos)
center_us = 1500.0
```

Every key is known (a typo gets "did you mean"), numbers are finite and in range, and
the path is built here, so that a bad file is one line with exit 2, not a truck that
stops mid-drive.
"""

from __future__ import annotations

import tomllib
import warnings
from dataclasses import dataclass
from pathlib import Path as FsPath
from typing import Annotated, Literal

from pydantic import Field, model_validator

from fleet.hardware.servos import EscCalibration, SteeringCalibration
from fleet.path import Path, PathError, appendix_c_path, chain
from fleet.validation import InputError, Number, Positive, Strict, Whole, known_keys, say, validate
from fleet.vehicle import PRESETS, VehiclePreset, preset

#: The datum of the built-in example: MIT, Cambridge MA (lat, lon, alt).
MIT = (42.3601, -71.0942, 10.0)
#: Gyros a truck may carry, by the name a drive config gives (``gyro = "imu"``).
GYRO_NAMES = ("", "imu")


@dataclass
class DriveConfig:
    """A validated drive config; its defaults live in :class:`DriveFile`."""

    path: Path
    vehicle: VehiclePreset
    vmax: float
    amaxlat: float
    amaxlon: float
    Mp: float
    ts: float
    dt: float
    gps_sigma: float
    gps_rate_hz: float
    error_bound_m: float
    gps_stale_s: float
    no_tick_s: float
    max_speed: float
    datum: tuple[float, float, float]
    steering: SteeringCalibration
    esc: EscCalibration
    wheel_kp_us: float
    wheel_ki_us: float
    log_file: str | None
    gps_port: str
    gps_baud: int
    encoder_port: str
    servo_port: str
    servo_backend: str
    encoder_backend: str
    gyro: str


Pulse = Number(ge=500, le=2500)  # servo pulses [us]: RC servos take about 1000 to 2000


class PathTable(Strict):
    start: Annotated[list[Number()], Field(min_length=3, max_length=3)] = [0.0, 0.0, 0.0]
    pieces: Annotated[list[Annotated[list[Number()], Field(min_length=2, max_length=2)]], Field(min_length=1)]


_STEER, _ESC = SteeringCalibration(), EscCalibration()  # their defaults


class SteeringTable(Strict):
    center_us: Pulse = _STEER.center_us
    us_per_rad: Number(gt=0, le=1e4) = _STEER.us_per_rad
    trim_us: Number(ge=-500, le=500) = _STEER.trim_us
    min_us: Pulse = _STEER.min_us
    max_us: Pulse = _STEER.max_us
    max_rate_us_per_s: Number(gt=0, le=1e6) = _STEER.max_rate_us_per_s

    @model_validator(mode="after")
    def _ordered(self):
        if not self.min_us < self.center_us + self.trim_us < self.max_us:
            raise ValueError("needs min_us < center_us + trim_us < max_us")
        return self


class EscTable(Strict):
    neutral_us: Pulse = _ESC.neutral_us
    max_us: Pulse = _ESC.max_us
    arm_s: Number(ge=0, le=60) = _ESC.arm_s
    max_rate_us_per_s: Number(gt=0, le=1e6) = _ESC.max_rate_us_per_s
    us_per_mps: Number(ge=0, le=1e4) = _ESC.us_per_mps

    @model_validator(mode="after")
    def _ordered(self):
        if not self.neutral_us < self.max_us:
            raise ValueError("needs neutral_us < max_us")
        return self


class DriveFile(Strict):
    """Every key a drive config may hold, with its range and default (the built-in HIL
    example: the RC10T3 on the Appendix C path, a 0.02 m / 10 Hz receiver, a 0.25 m bound)."""

    path: PathTable | None = None
    vehicle: Literal[tuple(PRESETS)] = "rc10t3"
    vmax: Number(gt=0, le=100) = 3.0
    amaxlat: Number(gt=0, le=100) = 3.0
    amaxlon: Number(gt=0, le=100) = 2.0
    Mp: Number(gt=0, lt=1) = 0.1  # allowed fractional overshoot (§3.3), as in the experiments
    ts: Number(gt=0, le=60) = 1.0  # 1 % settling time [s]
    dt: Number(gt=0, le=1) = 0.05
    gps_sigma: Number(gt=0, le=100) = 0.02
    gps_rate_hz: Number(gt=0, le=100) = 10.0
    error_bound_m: Positive = 0.25
    gps_stale_s: Number(gt=0, le=60) = 0.35
    no_tick_s: Number(gt=0, le=60) = 0.5
    max_speed: Number(gt=0, le=100) = 3.0
    datum: tuple[Number(ge=-90, le=90), Number(ge=-180, le=180), Number(ge=-1e4, le=1e5)] = MIT

    steering: SteeringTable = SteeringTable()
    esc: EscTable = EscTable()
    wheel_kp_us: Number(ge=0, le=1e4) = 40.0  # us per m/s of speed error
    wheel_ki_us: Number(ge=0, le=1e4) = 10.0  # us per m of integrated speed error
    log_file: str | None = None
    gps_port: str = ""
    gps_baud: Whole(300, 4_000_000) = 115200
    encoder_port: str = ""
    servo_port: str = ""
    servo_backend: Literal["maestro", "pca9685", "pigpio"] = "maestro"
    encoder_backend: Literal["serial", "pigpio"] = "serial"  # pigpio: GPIO edges on the truck
    gyro: Literal[GYRO_NAMES] = ""  # "imu": a yaw-rate gyro on the encoder port (GYR lines)


KNOWN = known_keys({"": DriveFile, "path": PathTable, "steering": SteeringTable, "esc": EscTable})
#: Keys of earlier drive configs, still read (with a deprecation warning), and their names now.
DEPRECATED_KEYS = {"overshoot": "Mp", "settling_s": "ts"}


def example_config() -> DriveConfig:
    """The built-in HIL example: every default of :class:`DriveFile`."""
    return _config(DriveFile(), "the built-in example")


def load_config(file) -> DriveConfig:
    """A drive config (TOML) as a :class:`DriveConfig`, or an :class:`InputError` line."""
    file = FsPath(file)
    try:
        raw = tomllib.loads(file.read_text())
    except FileNotFoundError:
        raise InputError(f"{file}: no such drive config") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{file}: not valid TOML ({exc})") from None
    except UnicodeDecodeError:
        raise InputError(f"{file}: not a text file; a drive config is TOML") from None
    return _config(validate(DriveFile, _renamed(raw, file), file, KNOWN), file)


def _renamed(raw: dict, file) -> dict:
    """``raw`` with the :data:`DEPRECATED_KEYS` under their names now, each with a
    :class:`FutureWarning` line; both names at once is an error."""
    out = dict(raw)
    for old, new in DEPRECATED_KEYS.items():
        if old not in out:
            continue
        if new in out:
            raise InputError(f"{file}: {old} and {new} are the same setting; keep {new} only")
        warnings.warn(f"{file}: {old} is deprecated; write {new} = {say(out[old])}", FutureWarning,
                      stacklevel=3)  # fmt: skip
        out[new] = out.pop(old)
    return out


def _config(parsed: DriveFile, file) -> DriveConfig:
    path = appendix_c_path()
    if parsed.path is not None:
        try:
            path = chain(*parsed.path.start, [tuple(piece) for piece in parsed.path.pieces])
        except PathError as exc:
            raise InputError(f"{file}: path.pieces = {say(parsed.path.pieces)}: {exc}") from None
    return DriveConfig(
        path=path,
        vehicle=preset(parsed.vehicle),
        steering=SteeringCalibration(**parsed.steering.model_dump()),
        esc=EscCalibration(**parsed.esc.model_dump()),
        **parsed.model_dump(exclude={"path", "vehicle", "steering", "esc"}),
    )
