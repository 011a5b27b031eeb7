"""Servo outputs: pulse widths in microseconds, 1500 us neutral (thesis §6.4).

Backends: the Pololu Maestro's compact serial protocol (Set Target is ``0x84, channel,
low 7 bits, high 7 bits`` of the target in quarter-microseconds; :class:`MaestroDecoder`
reads the same bytes back for the simulated truck); a PCA9685 board through
adafruit-circuitpython-servokit; and pigpio's ``set_servo_pulsewidth`` on GPIO pins.
The last two need an I2C bus or GPIO pins: their libraries are imported only when
chosen, and the tests drive them through thin fakes of those two libraries.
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


class Pca9685Servos:
    """Servo output on a PCA9685 board (adafruit-circuitpython-servokit), 50 Hz frames.

    The pulse is set as a 16-bit duty cycle of the 20 ms frame.
    """

    FRAME_US = 20_000.0

    def __init__(self, kit=None, steering_channel=STEERING, throttle_channel=THROTTLE):
        if kit is None:
            try:
                from adafruit_servokit import ServoKit
            except ImportError:
                raise ValueError(
                    "servo backend 'pca9685' needs adafruit-circuitpython-servokit "
                    "(pip install adafruit-circuitpython-servokit) and an I2C bus"
                ) from None
            kit = ServoKit(channels=16)
        self.kit, self.channels = kit, (steering_channel, throttle_channel)
        kit._pca.frequency = 50

    def write(self, steering_us: float, throttle_us: float) -> None:
        for channel, us in zip(self.channels, (steering_us, throttle_us)):
            self.kit._pca.channels[channel].duty_cycle = int(round(us / self.FRAME_US * 0xFFFF))


class PigpioServos:
    """Servo output on GPIO pins through the pigpio daemon (``set_servo_pulsewidth``)."""

    def __init__(self, pi=None, steering_gpio=18, throttle_gpio=19):
        if pi is None:
            try:
                import pigpio
            except ImportError:
                raise ValueError(
                    "servo backend 'pigpio' needs the pigpio package and its daemon on the truck's computer"
                ) from None
            pi = pigpio.pi()
        self.pi, self.gpios = pi, (steering_gpio, throttle_gpio)

    def write(self, steering_us: float, throttle_us: float) -> None:
        for gpio, us in zip(self.gpios, (steering_us, throttle_us)):
            self.pi.set_servo_pulsewidth(gpio, int(round(us)))


def backend(name: str, port=None):
    """The servo backend a drive config names: ``maestro`` (on ``port``), ``pca9685`` or ``pigpio``."""
    if name == "maestro":
        return MaestroServos(port)
    if name == "pca9685":
        return Pca9685Servos()
    if name == "pigpio":
        return PigpioServos()
    raise ValueError(f"servo backend {name!r} is unknown; use 'maestro', 'pca9685' or 'pigpio'")


def rate_limit(current: float, target: float, rate: float, dt: float) -> float:
    step = rate * dt
    return current + max(-step, min(step, target - current))
