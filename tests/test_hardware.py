"""The truck over real serial protocols on pseudo-terminals (HIL), NMEA robustness, servos, safety."""

import time

import numpy as np
import pandas as pd

from fleet.hardware.drive import example_config
from fleet.hardware.encoders import EncoderReader, encoder_line
from fleet.hardware.hil import run_hil
from fleet.hardware.nmea import NmeaReader, sentences
from fleet.hardware.servos import MaestroDecoder, set_target

DATUM = (42.3601, -71.0942, 10.0)


def test_hil_drives_the_appendix_c_path_within_the_error_bound(tmp_path):
    config = example_config()
    config.log_file = str(tmp_path / "drive.parquet")
    summary, truck = run_hil(config, time_scale=2.0, max_time=40.0)
    assert summary["completed"] and not summary["faults"]
    assert summary["max_cross_track_m"] <= config.error_bound_m  # the simulated truth
    assert 5.0 < summary["traversal_time_s"] < 20.0
    log = pd.read_parquet(config.log_file)
    assert {"t", "x", "y", "heading", "v", "s", "e"} <= set(log.columns)  # the fleet traces' names
    assert log["s"].iloc[-1] > 23.0


def test_pulling_the_gps_gives_neutral_within_50_ms():
    def pull(drive, truck):
        if drive.t >= 3.0 and truck.gps_pulled_at is None:
            truck.pull_gps()

    summary, truck = run_hil(example_config(), time_scale=1.0, max_time=10.0, during=pull)
    assert summary["faults"].get("gps-lost") == 1 and not summary["completed"]
    assert truck.neutral_at is not None
    assert truck.neutral_at - truck.gps_pulled_at <= 0.050


def test_an_exception_mid_drive_gives_neutral_within_50_ms():
    raised = {}

    def boom(drive, truck):
        if drive.t >= 3.0:
            truck.watch_for_neutral()
            raised["at"] = time.monotonic()
            raise RuntimeError("injected fault")

    summary, truck = run_hil(example_config(), time_scale=1.0, max_time=10.0, during=boom)
    assert summary["faults"].get("exception") == 1
    assert truck.neutral_at is not None and truck.neutral_at - raised["at"] <= 0.050


def test_ten_thousand_corrupted_sentences_never_crash_and_never_fix():
    rng = np.random.default_rng(0)
    good = sentences(3.0, 4.0, DATUM, 100.0, 2.0, 45.0, 0.02).split(b"\r\n")[:-1]
    reader = NmeaReader(DATUM)
    assert len(reader.feed(b"\r\n".join(good) + b"\r\n")) == 1  # the intact epoch does give a fix
    reader = NmeaReader(DATUM)
    fixes = 0
    for k in range(10_000):
        s = bytearray(good[k % len(good)])
        kind = k % 3
        if kind == 0:  # a flipped character: the checksum no longer matches
            i = int(rng.integers(1, s.index(b"*")))
            s[i] = (s[i] + 1 + int(rng.integers(0, 5))) % 128 or 65
            if s[i] in b"\r\n*$":
                s[i] = ord("Z")
        elif kind == 1:  # truncated
            s = s[: int(rng.integers(1, len(s) - 3))]
        else:  # random bytes
            s = bytearray(rng.integers(0, 256, int(rng.integers(1, 90)), dtype=np.uint8).tobytes())
        fixes += len(reader.feed(bytes(s) + b"\r\n"))
    assert fixes == 0
    assert reader.counts["fixes"] == 0 and reader.counts["bad"] + reader.counts["no-fix"] >= 9_000


def test_fix_quality_zero_is_no_fix_and_fixes_are_local_metres():
    epoch = sentences(3.0, 4.0, DATUM, 100.0, 2.0, 45.0, 0.02)
    reader = NmeaReader(DATUM)
    first = reader.feed(epoch)[0]  # GST follows GGA: the first fix has the default sigma
    fix = reader.feed(epoch)[0]
    assert abs(fix.east - 3.0) < 1e-3 and abs(fix.north - 4.0) < 1e-3  # ddmm.mmmmmm: 2 mm steps
    assert abs(fix.sigma - 0.02) < 1e-9 and first.sigma != fix.sigma
    import pynmea2

    gga = pynmea2.parse(epoch.split(b"\r\n")[0].decode())
    gga.data[5] = "0"  # fix quality 0: invalid
    assert NmeaReader(DATUM).feed(f"{gga}\r\n".encode()) == []


def test_maestro_compact_set_target_roundtrip():
    data = set_target(0, 1500.0) + b"\x00junk" + set_target(1, 1712.25)
    assert set_target(0, 1500.0) == bytes([0x84, 0, 6000 & 0x7F, 6000 >> 7])
    assert MaestroDecoder().feed(data) == [(0, 1500.0), (1, 1712.25)]


def test_encoder_lines_and_bad_lines():
    reader = EncoderReader()
    assert reader.feed(encoder_line(3, 4) + b"ENC x 2\n" + b"garbage\n") == (3, 4)
    assert reader.stats["bad"] == 2
