"""NMEA 0183 from a GPS receiver: GGA (fix), RMC (validity), GST (accuracy), with pynmea2.

A sentence counts only if it is plain ASCII, starts with ``$``, has a valid checksum
and parses, and every field it is used for parses. A GGA gives a fix only with a fix
quality the truck trusts (by default 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float; not 6
dead reckoning, 7 manual or 8 simulator) and finite, in-range coordinates. An RMC with
status ``V`` (void) invalidates the fix of its epoch: once the receiver has been seen
sending RMC, a GGA waits for its epoch's RMC before it is given out. A GST's accuracy
holds for ``gst_max_age_s`` of receiver time; after that a fix's sigma is its HDOP
times ``uere``. Everything else is counted by reason and dropped: ``feed`` never
raises, whatever the bytes. Fixes are local east/north metres around a datum
(pymap3d's geodetic to ENU).
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import pymap3d
import pynmea2

#: What a bad sentence raises, in pynmea2 (its ``ParseError`` kinds are ``ValueError``) or
#: in reading its fields (pynmea2 parses a field when it is read).
SENTENCE_ERRORS = (ValueError, TypeError, AttributeError, IndexError, ArithmeticError)

#: GGA fix qualities that give a fix: GPS, DGPS, RTK fixed, RTK float.
TRUSTED_QUALITIES = (1, 2, 4, 5)


@dataclass
class GpsFix:
    east: float
    north: float
    sigma: float  # horizontal 1-sigma [m]: from a fresh GST, else HDOP times the UERE
    quality: int
    time: object


def _seconds(stamp) -> float | None:
    """Seconds of the UTC day of a pynmea2 timestamp, or None."""
    try:
        return stamp.hour * 3600.0 + stamp.minute * 60.0 + stamp.second + stamp.microsecond * 1e-6
    except AttributeError:
        return None


def _age(now: float | None, then: float | None) -> float:
    """Receiver seconds from ``then`` to ``now``, across midnight; inf if either is unknown."""
    if now is None or then is None:
        return math.inf
    return (now - then) % 86400.0


@dataclass
class NmeaReader:
    """Feed bytes, get fixes. ``datum`` is ``(lat, lon, alt)`` of the local origin.

    ``uere`` [m] is the receiver's range error, so that a fix without a fresh GST has
    ``sigma = HDOP*uere``; ``counts`` has ``sentences``, ``fixes`` and each reason a
    sentence was dropped (``bad`` is their total).
    """

    datum: tuple[float, float, float]
    uere: float = 1.0
    gst_max_age_s: float = 2.0
    qualities: tuple[int, ...] = TRUSTED_QUALITIES
    counts: Counter = field(default_factory=Counter)
    _buffer: bytes = b""
    _max_line: int = 120
    _overlong: bool = False  # inside a line longer than any sentence
    _gst: tuple[float, float | None] | None = None  # (sigma, receiver time)
    _rmc_seen: bool = False
    _void: set = field(default_factory=set)  # epochs an RMC declared void
    _pending: GpsFix | None = None  # a GGA fix waiting for its epoch's RMC

    def feed(self, data: bytes) -> list[GpsFix]:
        """The fixes the bytes complete, in order. Never raises."""
        fixes: list[GpsFix] = []
        try:
            self._buffer += bytes(data)
        except TypeError:
            self._drop("not-bytes")
            return fixes
        *lines, self._buffer = self._buffer.split(b"\n")
        if lines and self._overlong:  # the end of a line already dropped as too long
            lines, self._overlong = lines[1:], False
        if len(self._buffer) > self._max_line:  # no sentence is this long: drop to the newline
            self._buffer, self._overlong = b"", True
            self._drop("too-long")
        for raw in lines:
            try:
                fix = self._line(raw.strip(b"\r "))
            except SENTENCE_ERRORS:  # a field's surprise is a bad sentence, never a stopped truck
                fix = self._drop("unparsable")
            if fix is not None:
                fixes.append(fix)
        return fixes

    def _drop(self, reason: str):
        self.counts[reason] += 1
        self.counts["bad"] += 1
        return None

    def _line(self, raw: bytes) -> GpsFix | None:
        if not raw:
            return None
        self.counts["sentences"] += 1
        if len(raw) > self._max_line or not raw.startswith(b"$") or b"*" not in raw:
            return self._drop("not-nmea")
        try:
            text = raw.decode("ascii")
        except UnicodeDecodeError:
            return self._drop("not-ascii")
        try:
            msg = pynmea2.parse(text, check=True)
        except pynmea2.ChecksumError:
            return self._drop("checksum")
        except SENTENCE_ERRORS:  # pynmea2's ParseError and SentenceTypeError, or a field's
            return self._drop("unparsable")
        kind = getattr(msg, "sentence_type", "")
        if kind == "GST":
            return self._gst_sentence(msg)
        if kind == "RMC":
            return self._rmc_sentence(msg)
        if kind == "GGA":
            return self._gga_sentence(msg)
        self.counts["other"] += 1
        return None

    def _gst_sentence(self, msg):
        try:
            lat_err, lon_err = float(msg.std_dev_latitude), float(msg.std_dev_longitude)
        except (TypeError, ValueError, AttributeError):
            self.counts["gst-empty"] += 1
            return None
        if not (math.isfinite(lat_err) and math.isfinite(lon_err) and lat_err >= 0 and lon_err >= 0):
            return self._drop("bad-field")
        self._gst = (math.sqrt(0.5 * (lat_err**2 + lon_err**2)), _seconds(getattr(msg, "timestamp", None)))
        return None

    def _rmc_sentence(self, msg):
        """An RMC settles the waiting fix: given out if its epoch's status is ``A``, dropped
        if ``V``; a void epoch also voids a GGA of it that comes later."""
        self._rmc_seen = True
        epoch = _seconds(getattr(msg, "timestamp", None))
        status = getattr(msg, "status", None)
        if status not in ("A", "V"):
            return self._drop("bad-field")
        pending, self._pending = self._pending, None
        same_epoch = pending is not None and _seconds(pending.time) == epoch
        if status == "V":
            self.counts["void"] += 1
            self._void = {epoch} if epoch is not None else set()
            if same_epoch:
                self.counts["fixes"] -= 1
                return self._drop("void-fix")
        return pending

    def _gga_sentence(self, msg):
        """A GGA's fix, checked field by field; with an RMC-sending receiver it waits for
        its epoch's RMC, and the fix it replaces (whose RMC never came) is given out."""
        fix = self._fix(msg)
        if fix is None or not self._rmc_seen:
            pending, self._pending = self._pending, None
            return pending if fix is None else fix
        pending, self._pending = self._pending, fix
        return pending

    def _fix(self, msg) -> GpsFix | None:
        try:
            quality = int(msg.gps_qual or 0)
            if quality == 0:
                return self._no_fix("no-fix")
            lat, lon = float(msg.latitude), float(msg.longitude)
            alt = float(msg.altitude) if msg.altitude not in (None, "") else self.datum[2]
            hdop = float(msg.horizontal_dil) if msg.horizontal_dil not in (None, "") else 1.0
        except (TypeError, ValueError, AttributeError):
            return self._drop("bad-field")
        if quality not in self.qualities:
            return self._no_fix(f"quality-{quality}")
        finite = all(math.isfinite(v) for v in (lat, lon, alt, hdop))
        if not (finite and abs(lat) <= 90 and abs(lon) <= 180 and msg.lat and msg.lon and hdop > 0):
            return self._no_fix("no-fix")
        epoch = _seconds(getattr(msg, "timestamp", None))
        if epoch is not None and epoch in self._void:
            return self._drop("void-fix")
        e, n, _ = pymap3d.geodetic2enu(lat, lon, alt, *self.datum)
        if not (math.isfinite(e) and math.isfinite(n)):
            return self._drop("bad-field")
        fresh = self._gst is not None and _age(epoch, self._gst[1]) <= self.gst_max_age_s
        sigma = self._gst[0] if fresh else self.uere * hdop
        self.counts["fixes"] += 1
        return GpsFix(float(e), float(n), sigma, quality, msg.timestamp)

    def _no_fix(self, reason: str):
        self.counts[reason] += 1
        return None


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
