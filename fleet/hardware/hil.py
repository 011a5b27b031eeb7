"""Hardware in the loop: a simulated truck behind real serial ports (pseudo-terminals).

The truck is the fleet's kinematic bicycle. It writes NMEA (GGA, RMC, GST) to one pty
at the receiver's rate, wheel encoder counts to another, and reads Maestro Set Target
commands from a third; the drive loop opens the other ends with pyserial, so the whole
I/O path crosses real serial ports. Its clock runs ``time_scale`` times real time.
"""

from __future__ import annotations

import math
import os
import threading
import time
import tty

import numpy as np

from fleet.hardware.encoders import encoder_line, gyro_line
from fleet.hardware.nmea import sentences
from fleet.hardware.servos import STEERING, THROTTLE, MaestroDecoder
from fleet.path import PackedPaths
from fleet.sensors import IMU_PRESET
from fleet.vehicle import bicycle_step, wheel_speeds_from_curvature

#: The encoder board sends its counts every 20 ms (50 Hz).
ENCODER_PERIOD = 0.02


def open_pty():
    """A pseudo-terminal in raw mode: ``(master_fd, slave_path)``."""
    master, slave = os.openpty()
    tty.setraw(master)
    tty.setraw(slave)
    path = os.ttyname(slave)
    return master, slave, path


class SimulatedTruck(threading.Thread):
    """The plant and its sensors, at ``rate_hz`` simulated steps per second."""

    def __init__(self, config, time_scale: float = 1.0, rate_hz: float = 200.0, seed: int = 1):
        super().__init__(daemon=True)
        self.config, self.time_scale, self.rate_hz = config, time_scale, rate_hz
        self.rng = np.random.default_rng(seed)
        self.gps = open_pty()
        self.enc = open_pty()
        self.servo = open_pty()
        car = config.vehicle
        s0 = config.path.segments[0]
        self.x, self.y, self.heading, self.v, self.steer = s0.x, s0.y, s0.heading, 0.0, 0.0
        self.travel = [0.0, 0.0]
        self.t = 0.0
        self.steer_us, self.throttle_us = config.steering.neutral, config.esc.neutral_us
        self.decoder = MaestroDecoder()
        self.packed = PackedPaths([config.path])
        self.seg = np.zeros(1, dtype=np.int64)
        self.max_abs_e = 0.0
        self.gps_pulled_at = None  # wall time
        self.neutral_at = None  # wall time of the first neutral command after a pull or a fault
        self.watch_from = None
        self.encoders_frozen = False  # tests: a broken encoder wire
        self.gyro_bias = float(self.rng.normal(0.0, IMU_PRESET["gyro_bias_sigma"]))  # [rad/s], if it has one
        self._halt = threading.Event()
        self.car = car

    @property
    def ports(self):
        return self.gps[2], self.enc[2], self.servo[2]

    def stop(self):
        self._halt.set()

    def pull_gps(self):
        """Unplug the receiver: close the pty's master end."""
        self.gps_pulled_at = time.monotonic()
        self.watch_from = self.gps_pulled_at
        os.close(self.gps[0])

    def watch_for_neutral(self):
        """Record when the next neutral command (centred steering, neutral throttle) arrives."""
        self.neutral_at = None
        self.watch_from = time.monotonic()

    def _read_commands(self):
        try:
            data = os.read(self.servo[0], 4096)
        except (BlockingIOError, OSError):
            return
        for channel, us in self.decoder.feed(data):
            if channel == STEERING:
                self.steer_us = us
            elif channel == THROTTLE:
                self.throttle_us = us
        neutral = (
            abs(self.steer_us - self.config.steering.neutral) < 0.5
            and abs(self.throttle_us - self.config.esc.neutral_us) < 0.5
        )
        if self.watch_from is not None and self.neutral_at is None and neutral:
            self.neutral_at = time.monotonic()

    def run(self):
        """The truck's own clock: each tick it takes the servo commands, drives, and sends
        a GPS fix and an encoder line when they are due."""
        os.set_blocking(self.servo[0], False)
        dt = 1.0 / self.rate_hz
        self._next_gps, self._next_encoders, self._yaw_sum = 0.0, 0.0, 0.0
        start = time.monotonic()
        while not self._halt.is_set():
            self._read_commands()
            ds, curvature = self._drive(dt)
            self.t += dt
            if self.t >= self._next_gps and self.gps_pulled_at is None:
                self._next_gps += 1.0 / self.config.gps_rate_hz
                self._send(self.gps[0], self._gps_fix())
            self._yaw_sum += ds * curvature
            if self.t >= self._next_encoders and not self.encoders_frozen:
                self._next_encoders += ENCODER_PERIOD
                self._send(self.enc[0], self._encoder_line())
            sleep = start + self.t / self.time_scale - time.monotonic()
            if sleep > 0:
                time.sleep(sleep)

    def _drive(self, dt: float):
        """One tick of the plant: the ESC's wheel speed follows the pulse's feed-forward speed
        at up to ``amaxlon``; the bicycle steers toward the servo's angle. Returns the
        distance [m] and curvature [1/m] driven."""
        cfg, car = self.config, self.car
        target = max(0.0, (self.throttle_us - cfg.esc.neutral_us) / cfg.esc.us_per_mps)
        self.v += max(-cfg.amaxlon * dt, min(cfg.amaxlon * dt, target - self.v))
        delta = max(-car.max_steer, min(car.max_steer, cfg.steering.angle(self.steer_us)))
        ds = self.v * dt
        one = [
            np.array([v])
            for v in (self.x, self.y, self.heading, self.steer, math.tan(delta) / car.wheelbase, ds)
        ]
        x, y, h, steer, curvature = bicycle_step(*one, dt, car.wheelbase, car.max_steer, car.max_steer_rate)
        self.x, self.y, self.heading, self.steer = float(x[0]), float(y[0]), float(h[0]), float(steer[0])
        d_l, d_r = wheel_speeds_from_curvature(ds, float(curvature[0]), car.track)
        self.travel[0] += d_l
        self.travel[1] += d_r
        _, e, self.seg = self.packed.track(self.seg, np.array([self.x]), np.array([self.y]))
        self.max_abs_e = max(self.max_abs_e, abs(float(e[0])))
        return ds, float(curvature[0])

    def _gps_fix(self) -> bytes:
        """The receiver's sentences for a noisy fix of the true position."""
        cfg = self.config
        noise = self.rng.normal(0.0, cfg.gps_sigma, 2)
        course = (90.0 - math.degrees(self.heading)) % 360.0
        return sentences(
            self.x + noise[0], self.y + noise[1], cfg.datum, self.t, self.v, course, cfg.gps_sigma
        )

    def _encoder_line(self) -> bytes:
        """The encoder board's counts and, with a gyro, the mean yaw rate since the last
        line, biased and noisy."""
        car = self.car
        count_length = math.pi * car.wheel_diameter / car.encoder_slots
        line = encoder_line(self.travel[0] // count_length, self.travel[1] // count_length)
        if self.config.gyro:
            noise = self.rng.normal(0.0, IMU_PRESET["gyro_sigma"])
            line += gyro_line(self._yaw_sum / ENCODER_PERIOD + self.gyro_bias + noise)
        self._yaw_sum = 0.0
        return line

    @staticmethod
    def _send(fd: int, data: bytes) -> None:
        try:
            os.write(fd, data)
        except OSError:  # the port's other end is gone (a test pulled it)
            pass


def run_hil(
    config, time_scale: float = 1.0, max_time: float = 120.0, during=None
) -> tuple[dict, SimulatedTruck]:
    """Drive ``config`` against a simulated truck over ptys; returns the summary and the truck.

    ``during(drive, truck)`` (optional) runs each cycle, for tests that pull the GPS or
    inject a fault. The summary's ``max_cross_track_m`` is the simulated truth's.
    """
    import serial

    from fleet.hardware.drive import Drive
    from fleet.hardware.servos import MaestroServos

    truck = SimulatedTruck(config, time_scale)
    gps_path, enc_path, servo_path = truck.ports
    gps = serial.Serial(gps_path, timeout=0)
    enc = serial.Serial(enc_path, timeout=0)
    servo = serial.Serial(servo_path, timeout=0, write_timeout=1)
    truck.start()
    drive = Drive(config, gps, enc, MaestroServos(servo), time_scale=time_scale)
    if during is not None:
        drive.inject = lambda d: during(d, truck)
    try:
        summary = drive.run(max_time)
        time.sleep(0.05)  # let the last commands arrive
    finally:
        truck.stop()
        truck.join(timeout=2)
        for port in (gps, enc, servo):
            try:
                port.close()
            except OSError:
                pass
    summary = {**summary, "max_cross_track_m": truck.max_abs_e, "estimate_max_cross_track_m": drive.max_abs_e}
    return summary, truck
