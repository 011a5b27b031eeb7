"""Wheel encoder counts streamed by a microcontroller over serial.

Line format, one per sample, ASCII: ``ENC <left> <right>\\n`` with cumulative counts of
the rear wheels' slotted encoders (Appendix D: 4 slots per revolution). Malformed lines
are counted and dropped. (Counting GPIO edges directly through pigpio needs GPIO pins
this machine does not have; it is not implemented yet.)
"""

from __future__ import annotations

from dataclasses import dataclass, field


def encoder_line(left: int, right: int) -> bytes:
    return f"ENC {int(left)} {int(right)}\n".encode()


@dataclass
class EncoderReader:
    counts: tuple[int, int] | None = None
    stats: dict = field(default_factory=lambda: {"lines": 0, "bad": 0})
    _buffer: bytes = b""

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
                if len(parts) != 3 or parts[0] != b"ENC":
                    raise ValueError(raw)
                self.counts = (int(parts[1]), int(parts[2]))
            except ValueError:
                self.stats["bad"] += 1
        return self.counts
