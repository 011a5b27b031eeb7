"""Wheel encoder counts (and a gyro's yaw rate) streamed by a microcontroller over serial.

Two backends. A microcontroller streams, one line per sample, ASCII:
``ENC <left> <right>\\n`` with cumulative counts of the rear wheels' slotted encoders
(Appendix D: 4 slots per revolution) and, if it carries a yaw-rate gyro,
``GYR <rad/s>\\n``; malformed lines are counted and dropped. Or
:class:`PigpioEncoders` counts the photomicrosensors' edges on GPIO pins itself
through pigpio callbacks (the tests drive it through a thin fake of pigpio).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


def encoder_line(left: int, right: int) -> bytes:
    return f"ENC {int(left)} {int(right)}\n".encode()


def gyro_line(yaw_rate: float) -> bytes:
    return f"GYR {yaw_rate:.6f}\n".encode()


@dataclass
class EncoderReader:
    counts: tuple[int, int] | None = None
    stats: dict = field(default_factory=lambda: {"lines": 0, "bad": 0})
    _buffer: bytes = b""
    _yaw_sum: float = 0.0
    _yaw_n: int = 0

    def feed(self, data: bytes) -> tuple[int, int] | None:
        """The latest cumulative counts after ``data``, or the previous ones."""
        self._buffer += data
        *lines, self._buffer = self._buffer.split(b"\n")
        if len(self._buffer) > 256:
            self._buffer, self.stats["bad"] = b"", self.stats["bad"] + 1
        for raw in lines:
            parts = raw.strip().split()
            self.stats["lines"] += 1
            try:
                if len(parts) == 3 and parts[0] == b"ENC":
                    self.counts = (int(parts[1]), int(parts[2]))
                elif len(parts) == 2 and parts[0] == b"GYR":
                    rate = float(parts[1])
                    if not math.isfinite(rate):
                        raise ValueError(raw)
                    self._yaw_sum, self._yaw_n = self._yaw_sum + rate, self._yaw_n + 1
                else:
                    raise ValueError(raw)
            except ValueError:
                self.stats["bad"] += 1
        return self.counts

    def take_yaw_rate(self) -> float:
        """The mean yaw rate [rad/s] of the gyro lines since the last call, or NaN."""
        if not self._yaw_n:
            return math.nan
        rate = self._yaw_sum / self._yaw_n
        self._yaw_sum, self._yaw_n = 0.0, 0
        return rate


class PigpioEncoders:
    """Rear-wheel edge counts from GPIO pins through pigpio callbacks (rising edges)."""

    RISING_EDGE = 0

    def __init__(self, pi=None, left_gpio=23, right_gpio=24):
        if pi is None:
            try:
                import pigpio
            except ImportError:
                raise ValueError("encoder backend 'pigpio' needs the pigpio package and its daemon") from None
            pi = pigpio.pi()
        self.counts = [0, 0]
        self._callbacks = [
            pi.callback(left_gpio, self.RISING_EDGE, lambda *_: self._tick(0)),
            pi.callback(right_gpio, self.RISING_EDGE, lambda *_: self._tick(1)),
        ]

    def _tick(self, wheel: int) -> None:
        self.counts[wheel] += 1

    @property
    def in_waiting(self) -> int:
        return 1

    def read(self, _n: int) -> bytes:
        """The counts as one protocol line, so the drive loop reads either backend alike."""
        return encoder_line(*self.counts)
