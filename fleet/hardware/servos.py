"""Servo outputs: pulse widths in microseconds, 1500 us neutral (thesis §6.4).

The Pololu Maestro's compact protocol: Set Target is ``0x84, channel, low 7 bits,
high 7 bits`` of the target in quarter-microseconds. :class:`MaestroDecoder` reads the
same bytes back (the simulated truck uses it). PCA9685 (adafruit-circuitpython-servokit)
and pigpio need an I2C bus or GPIO pins, which this machine does not have; they are
not implemented yet and say so.
"""

from __future__ import annotations

from dataclasses import dataclass

SET_TARGET = 0x84
STEERING, THROTTLE = 0, 1


def set_target(channel: int, microseconds: float) -> bytes:
    """The compact Set Target command for ``channel`` at ``microseconds``."""
    quarter = int(round(microseconds * 4))
    if not 0 <= quarter < 1 << 14:
        raise ValueError(f"servo target {microseconds} us is out of the Maestro's range")
    return bytes([SET_TARGET, channel & 0x7F, quarter & 0x7F, (quarter >> 7) & 0x7F])


class MaestroDecoder:
    """Decode Set Target commands from a byte stream: ``feed(bytes) -> [(channel, us)]``."""

    def __init__(self):
        self._buffer = bytearray()

    def feed(self, data: bytes) -> list[tuple[int, float]]:
        self._buffer += data
        out = []
        while self._buffer:
            if self._buffer[0] != SET_TARGET:
                del self._buffer[0]  # resynchronise on the command byte
                continue
            if len(self._buffer) < 4:
                break
            _, channel, low, high = self._buffer[:4]
            del self._buffer[:4]
            out.append((channel, ((high << 7) | low) / 4.0))
        return out


@dataclass(frozen=True)
class SteeringCalibration:
    """Steering servo: pulse for a front-wheel angle ``delta`` [rad]."""

    center_us: float = 1500.0
    us_per_rad: float = 1000.0  # 0.5 rad to +-500 us
    trim_us: float = 0.0
    min_us: float = 1000.0
    max_us: float = 2000.0
    max_rate_us_per_s: float = 5000.0

    def pulse(self, delta: float) -> float:
        return min(max(self.center_us + self.trim_us + self.us_per_rad * delta, self.min_us), self.max_us)

    def angle(self, us: float) -> float:
        return (us - self.center_us - self.trim_us) / self.us_per_rad

    @property
    def neutral(self) -> float:
        return self.center_us + self.trim_us


@dataclass(frozen=True)
class EscCalibration:
    """Speed controller: neutral pulse, arming, the largest forward pulse and the slew limit."""

    neutral_us: float = 1500.0
    max_us: float = 1800.0
    arm_s: float = 0.5  # neutral held this long before the first throttle (ESC arming)
    max_rate_us_per_s: float = 2000.0
    us_per_mps: float = 60.0  # feed-forward: pulse offset per m/s of wheel speed


class MaestroServos:
    """Servo output over a Maestro's serial port (pyserial)."""

    def __init__(self, port):
        self.port = port

    def write(self, steering_us: float, throttle_us: float) -> None:
        self.port.write(set_target(STEERING, steering_us) + set_target(THROTTLE, throttle_us))


def backend(name: str, port=None):
    if name == "maestro":
        return MaestroServos(port)
    if name in ("pca9685", "pigpio"):
        raise NotImplementedError(
            f"servo backend {name!r} needs an I2C bus or GPIO pins this machine does not have and is not "
            "implemented yet; use 'maestro'"
        )
    raise ValueError(f"servo backend {name!r} is unknown; use 'maestro', 'pca9685' or 'pigpio'")


def rate_limit(current: float, target: float, rate: float, dt: float) -> float:
    step = rate * dt
    return current + max(-step, min(step, target - current))
