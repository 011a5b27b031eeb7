"""NMEA 0183 from a GPS receiver: GGA (fix), RMC (validity), GST (accuracy), with pynmea2.

A sentence counts only if it is plain ASCII, starts with ``$``, has a valid checksum
and parses; a GGA gives a fix only with fix quality 1 or more and finite, in-range
coordinates. Everything else is counted and dropped: a corrupted byte stream never
raises and never produces a fix. Fixes are local east/north metres around a datum
(pymap3d's geodetic to ENU).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import pymap3d
import pynmea2


@dataclass
class GpsFix:
    east: float
    north: float
    sigma: float  # horizontal 1-sigma [m]: from GST when the receiver sends it, else HDOP-based
    quality: int
    time: object


@dataclass
class NmeaReader:
    """Feed bytes, get fixes. ``datum`` is ``(lat, lon, alt)`` of the local origin."""

    datum: tuple[float, float, float]
    default_sigma: float = 1.0
    counts: dict = field(default_factory=lambda: {"sentences": 0, "bad": 0, "no-fix": 0, "fixes": 0})
    _buffer: bytes = b""
    _sigma: float | None = None
    _max_line: int = 120

    def feed(self, data: bytes) -> list[GpsFix]:
        self._buffer += data
        *lines, self._buffer = self._buffer.split(b"\n")
        if len(self._buffer) > 4 * self._max_line:  # no newline in a long run of bytes: garbage
            self._buffer = b""
            self.counts["bad"] += 1
        fixes = []
        for raw in lines:
            fix = self._line(raw.strip(b"\r "))
            if fix is not None:
                fixes.append(fix)
        return fixes

    def _line(self, raw: bytes) -> GpsFix | None:
        if not raw:
            return None
        self.counts["sentences"] += 1
        try:
            if len(raw) > self._max_line or not raw.startswith(b"$") or b"*" not in raw:
                raise ValueError("not an NMEA sentence")
            msg = pynmea2.parse(raw.decode("ascii"), check=True)
        except Exception:  # pynmea2 raises several kinds; any is a bad sentence
            self.counts["bad"] += 1
            return None
        kind = getattr(msg, "sentence_type", "")
        try:
            if kind == "GST":
                lat_err, lon_err = float(msg.std_dev_latitude), float(msg.std_dev_longitude)
                if math.isfinite(lat_err) and math.isfinite(lon_err) and lat_err >= 0 and lon_err >= 0:
                    self._sigma = math.sqrt(0.5 * (lat_err**2 + lon_err**2))
                return None
            if kind != "GGA":
                return None
            quality = int(msg.gps_qual or 0)
            lat, lon = float(msg.latitude), float(msg.longitude)
            alt = float(msg.altitude) if msg.altitude not in (None, "") else self.datum[2]
        except (TypeError, ValueError, AttributeError):
            self.counts["bad"] += 1
            return None
        if quality < 1 or not (math.isfinite(lat) and math.isfinite(lon)) or abs(lat) > 90 or abs(lon) > 180:
            self.counts["no-fix"] += 1
            return None
        if not (msg.lat and msg.lon):
            self.counts["no-fix"] += 1
            return None
        e, n, _ = pymap3d.geodetic2enu(lat, lon, alt, *self.datum)
        hdop = float(msg.horizontal_dil) if msg.horizontal_dil else 1.0
        sigma = self._sigma if self._sigma is not None else self.default_sigma * max(hdop, 0.5)
        self.counts["fixes"] += 1
        return GpsFix(float(e), float(n), sigma, quality, msg.timestamp)


def _dm(value: float, is_lat: bool) -> tuple[str, str]:
    hemi = ("N" if value >= 0 else "S") if is_lat else ("E" if value >= 0 else "W")
    value = abs(value)
    deg = int(value)
    minutes = (value - deg) * 60.0
    return (f"{deg:02d}{minutes:09.6f}" if is_lat else f"{deg:03d}{minutes:09.6f}"), hemi


def sentences(
    east: float, north: float, datum, t: float, speed: float, course_deg: float, sigma: float
) -> bytes:
    """GGA, RMC and GST sentences for a position in local metres (for the simulated truck)."""
    lat, lon, alt = pymap3d.enu2geodetic(east, north, 0.0, *datum)
    la, ns = _dm(float(lat), True)
    lo, ew = _dm(float(lon), False)
    hh, rem = divmod(t, 3600.0)
    mm, ss = divmod(rem, 60.0)
    stamp = f"{int(hh) % 24:02d}{int(mm):02d}{ss:05.2f}"
    gga = pynmea2.GGA(
        "GP", "GGA", (stamp, la, ns, lo, ew, "4", "12", "0.8", f"{float(alt):.2f}", "M", "0.0", "M", "", "")
    )
    rmc = pynmea2.RMC(
        "GP",
        "RMC",
        (stamp, "A", la, ns, lo, ew, f"{speed * 1.943844:.2f}", f"{course_deg:.1f}", "120126", "", ""),
    )
    gst = pynmea2.GST(
        "GP",
        "GST",
        (
            stamp,
            f"{sigma:.3f}",
            f"{sigma:.3f}",
            f"{sigma:.3f}",
            "0.0",
            f"{sigma:.3f}",
            f"{sigma:.3f}",
            f"{sigma:.3f}",
        ),
    )
    return b"".join(f"{s}\r\n".encode() for s in (gga, rmc, gst))
