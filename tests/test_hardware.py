"""The truck over real serial protocols on pseudo-terminals (HIL), NMEA robustness, servos, safety."""

import time

import numpy as np
import pandas as pd
import pytest

from fleet.hardware.drive import example_config
from fleet.hardware.encoders import EncoderReader, encoder_line
from fleet.hardware.hil import run_hil
from fleet.hardware.nmea import NmeaReader, sentences
from fleet.hardware.servos import MaestroDecoder, set_target

DATUM = (42.3601, -71.0942, 10.0)
#: Real-time loops at twice the truck's rate: they need a core, not a share of one.
pytestmark = pytest.mark.realtime


def test_hil_drives_the_appendix_c_path_within_the_error_bound(tmp_path):
    config = example_config()
    config.log_file = str(tmp_path / "drive.parquet")
    summary, truck = run_hil(config, time_scale=2.0, max_time=40.0)
    # a shared machine may stall one cycle past its period (an overrun: neutral for that
    # cycle, then on); nothing else may go wrong
    assert summary["completed"] and set(summary["faults"]) <= {"overrun"}, summary
    assert summary["max_cross_track_m"] <= config.error_bound_m  # the simulated truth
    assert 5.0 < summary["traversal_time_s"] < 20.0
    log = pd.read_parquet(config.log_file)
    assert {"t", "x", "y", "heading", "v", "s", "e"} <= set(log.columns)  # the fleet traces' names
    from experiments.analysis import load

    assert len(load(tmp_path)) == len(log)  # the analysis loads a drive like a run
    assert log["s"].iloc[-1] > 23.0


def test_a_truck_with_a_gyro_fuses_it_over_the_serial_line():
    """``gyro = "imu"``: GYR lines on the encoder port reach the filter's bias state."""
    from dataclasses import replace

    from fleet.hardware.drive import Drive

    config = replace(example_config(), gyro="imu")
    seen = {}

    def watch(drive: Drive, truck):
        seen["bias"] = float(drive.loc.x[0, 5])
        seen["truck"] = truck.gyro_bias

    summary, truck = run_hil(config, time_scale=2.0, max_time=40.0, during=watch)
    assert summary["completed"] and set(summary["faults"]) <= {"overrun"}, summary
    assert summary["max_cross_track_m"] <= config.error_bound_m
    assert seen["bias"] != 0.0  # the gyro's turn entered the prediction, its bias the state


def test_pulling_the_gps_gives_neutral_within_50_ms():
    def pull(drive, truck):
        if drive.t >= 3.0 and truck.gps_pulled_at is None:
            truck.pull_gps()

    summary, truck = run_hil(example_config(), time_scale=1.0, max_time=10.0, during=pull)
    assert summary["faults"].get("gps-lost") == 1 and not summary["completed"], summary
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


class FakeServoKit:
    """A thin fake of adafruit_servokit.ServoKit: records duty cycles (no I2C bus here)."""

    class _Channel:
        duty_cycle = 0

    class _Pca:
        frequency = 0

        def __init__(self):
            self.channels = [FakeServoKit._Channel() for _ in range(16)]

    def __init__(self):
        self._pca = FakeServoKit._Pca()


class FakePigpio:
    """A thin fake of pigpio.pi: records pulse widths and lets a test fire edges (no GPIO here)."""

    def __init__(self):
        self.pulses, self.callbacks = {}, {}

    def set_servo_pulsewidth(self, gpio, us):
        self.pulses[gpio] = us

    def callback(self, gpio, edge, func):
        self.callbacks[gpio] = func
        return func


def test_pca9685_and_pigpio_backends_write_the_pulses():
    from fleet.hardware.servos import Pca9685Servos, PigpioServos

    kit = FakeServoKit()
    Pca9685Servos(kit).write(1500.0, 2000.0)
    assert kit._pca.frequency == 50
    assert kit._pca.channels[0].duty_cycle == round(1500 / 20000 * 0xFFFF)
    assert kit._pca.channels[1].duty_cycle == round(2000 / 20000 * 0xFFFF)
    pi = FakePigpio()
    PigpioServos(pi, 18, 19).write(1234.4, 1600.0)
    assert pi.pulses == {18: 1234, 19: 1600}


def test_pigpio_encoder_edges_become_the_line_protocol():
    from fleet.hardware.encoders import PigpioEncoders

    pi = FakePigpio()
    enc = PigpioEncoders(pi, 23, 24)
    for _ in range(5):
        pi.callbacks[23](23, 1, 0)
    pi.callbacks[24](24, 1, 0)
    assert EncoderReader().feed(enc.read(1)) == (5, 1)


def test_no_encoder_ticks_while_throttling_gives_neutral():
    def cut(drive, truck):
        if drive.t >= 2.0 and not truck.encoders_frozen:
            truck.encoders_frozen = True
            truck.watch_for_neutral()

    summary, truck = run_hil(example_config(), time_scale=2.0, max_time=6.0, during=cut)
    assert summary["faults"].get("no-encoder-ticks", 0) >= 1 and not summary["completed"]
    assert truck.neutral_at is not None


def test_sigterm_stops_the_drive_in_neutral():
    import json
    import signal
    import subprocess
    import sys

    proc = subprocess.Popen(
        [sys.executable, "-m", "experiments.cli", "drive", "--hil", "--json"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    lines = []
    while not any("driving at" in line for line in lines):  # the loop has begun: stop it now
        line = proc.stderr.readline()
        assert line, "the drive ended before it began its loop"
        lines.append(line)
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=20)
    err = "".join(lines) + err
    summary = json.loads(out)
    assert summary["faults"].get("signal") == 1 and set(summary["faults"]) <= {"signal", "overrun"}, summary
    assert not summary["completed"]
    assert "fault signal" in err  # every fault writes a log line
