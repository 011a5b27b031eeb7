"""``pathfleet drive``: the fleet's agent code, N = 1, in a fixed-rate real-time loop.

Each cycle (dt = 0.05 s by default, thesis Appendix D): read the GPS port (NMEA) and
the encoder port, run the default localizer (:class:`~fleet.localizer.OdometryFilter`),
run :meth:`AgentBatch.control <fleet.agent.AgentBatch.control>` on the estimate (the
same control law the fleet runs), and write steering and throttle pulses. A wheel-speed
loop on the encoders turns the planned speed into throttle.

Safety: any of these gives neutral throttle and centred steering in the same cycle,
and writes a log line: GPS staler than ``gps_stale_s``; the GPS port gone; no encoder
ticks for ``no_tick_s`` while throttling; an estimate whose position sigma exceeds the
error bound; a loop overrun; any exception; SIGINT or SIGTERM. Steering and throttle
are rate-limited and the speed is capped at ``max_speed``.
"""

from __future__ import annotations

import logging
import math
import signal
import time

import numpy as np

from fleet.agent import AgentBatch, AgentParams, Controller
from fleet.hardware.config import DriveConfig, example_config, load_config
from fleet.hardware.encoders import EncoderReader
from fleet.hardware.nmea import NmeaReader
from fleet.hardware.servos import rate_limit
from fleet.localizer import OdometryFilter
from fleet.sensors import Readings, on_vehicle
from fleet.vehicle import counts_to_distance

log = logging.getLogger("pathfleet.drive")

__all__ = ["Drive", "DriveConfig", "drive_hardware", "example_config", "load_config"]
FAULTS = ("gps-stale", "gps-lost", "no-encoder-ticks", "estimate-uncertain", "overrun", "exception", "signal")


class Stop(Exception):
    """Ends the drive loop (after neutral output)."""


class Drive:
    """The truck's loop: ports in, pulses out, the agent's control law in between."""

    def __init__(self, config: DriveConfig, gps_port, encoder_port, servos, time_scale: float = 1.0):
        self.config, self.gps_port, self.encoder_port, self.servos = config, gps_port, encoder_port, servos
        self.time_scale = time_scale
        car = config.vehicle
        params = AgentParams.designed(
            1,
            config.Mp,
            config.ts,
            vehicle_preset=car,
            design_speed=config.vmax,
            vmax=min(config.vmax, config.max_speed),
            amaxlat=config.amaxlat,
            amaxlon=config.amaxlon,
        )
        self.batch = AgentBatch([config.path], [0], params, Controller(dt=config.dt))
        self.sensor_model = on_vehicle(
            car, gyro=config.gyro == "imu", gps_sigma=config.gps_sigma, gps_rate_hz=config.gps_rate_hz
        ).broadcast(1)
        self.filter = OdometryFilter(self.sensor_model, config.dt)
        start = self.batch.initial_state()
        self.nav = start.nav
        self.loc = self.filter.initial_state(  # started on a surveyed mark
            start.x, start.y, start.heading, position_sigma=0.5 * config.error_bound_m
        )
        self.nmea = NmeaReader(config.datum, uere=config.gps_sigma)
        self.encoders = EncoderReader()
        self.faults = {k: 0 for k in FAULTS}
        self.t = 0.0
        self.last_fix_t = 0.0
        self.last_counts = None
        self.last_tick_t = 0.0
        self.throttle_since = math.inf  # when the throttle last opened [s]
        self.steer_us = config.steering.neutral
        self.throttle_us = config.esc.neutral_us
        self.integral = 0.0
        self.curvature = 0.0
        self.speed = 0.0
        self.v_plan = 0.0
        self.max_abs_e = 0.0
        self.completed = False
        self.arrival_t = math.nan
        self.rows = []
        self.compute_s = []
        self._signal = None
        self.inject = None  # tests: a callable run each cycle that may raise

    # -- safety ------------------------------------------------------------------------

    def _fault(self, kind: str, detail: str = "") -> None:
        self.faults[kind] += 1
        log.warning("fault %s at t=%.2f s%s", kind, self.t, f": {detail}" if detail else "")

    def neutral(self) -> None:
        self.steer_us = self.config.steering.neutral
        self.throttle_us = self.config.esc.neutral_us
        self.integral = 0.0
        self.servos.write(self.steer_us, self.throttle_us)

    # -- one cycle -----------------------------------------------------------------------

    def _read(self, port) -> bytes:
        # Always ask for a byte: on a port that is gone the read fails at once, where
        # in_waiting alone would report an empty buffer until the staleness timeout.
        return port.read(max(port.in_waiting, 1))

    def cycle(self) -> None:
        """One period: sense, estimate, control, check faults, then act (or go neutral) and log."""
        self.t += self.config.dt
        if self.inject is not None:
            self.inject(self)
        fix, d_left, d_right = self._sense()
        est, nav = self._estimate(fix, d_left, d_right)
        # The planner runs on its own reference speed (a cascade: the wheel-speed loop
        # makes the truck follow it), not on the quantized 4-slot wheel speed.
        cmd = self.batch.control(nav, np.array([self.v_plan]), np.array([self.curvature]))
        self.v_plan = float(cmd.v[0])
        self.max_abs_e = max(self.max_abs_e, abs(float(nav.e[0])))
        faults = self._faults()
        if nav.s[0] >= self.batch.end_station[0] - 0.05 and not self.completed:
            self.completed, self.arrival_t = True, self.t
        if faults or self.completed:
            for kind in faults:
                self._fault(kind)
            self.curvature = 0.0
            self.v_plan = self.speed
            self.neutral()
        else:
            self._actuate(cmd)
        self._log(est, nav, faults)
        if self.completed:
            raise Stop

    def _sense(self):
        """The newest GPS fix (or ``None``) and each rear wheel's travel since the last cycle [m]."""
        car = self.config.vehicle
        try:
            fixes = self.nmea.feed(self._read(self.gps_port))
        except OSError as exc:  # pyserial's SerialException is an OSError: the port is gone
            self._fault("gps-lost", str(exc))
            raise Stop from None
        counts = self.encoders.feed(self._read(self.encoder_port))
        d_left = d_right = 0.0
        if counts is not None:
            if self.last_counts is not None:
                d_left, d_right = counts_to_distance(
                    np.subtract(counts, self.last_counts), car.wheel_diameter, car.encoder_slots
                )
                if counts != self.last_counts:
                    self.last_tick_t = self.t
            self.last_counts = counts
        fix = fixes[-1] if fixes else None
        if fix is not None:
            self.last_fix_t = self.t
        return fix, float(d_left), float(d_right)

    def _estimate(self, fix, d_left: float, d_right: float):
        """The filter's step on this cycle's readings; the estimate and its tracking."""
        readings = Readings.single(
            gps=None if fix is None else (fix.east, fix.north),
            d_left=d_left,
            d_right=d_right,
            yaw_rate=self.encoders.take_yaw_rate(),
        )
        self.loc = self.filter.step(self.loc, readings, np.array([self.curvature]))
        self.speed = 0.7 * self.speed + 0.3 * 0.5 * (d_left + d_right) / self.config.dt  # smoothed
        est = self.loc.estimate
        self.nav = self.batch.tracking(self.nav.seg, est.x, est.y, est.heading)
        return est, self.nav

    def _faults(self) -> list[str]:
        """The faults of this cycle that stop the outputs."""
        cfg = self.config
        faults = []
        if self.t - self.last_fix_t > cfg.gps_stale_s:
            faults.append("gps-stale")
        if math.sqrt(float(self.loc.position_variance[0])) > cfg.error_bound_m:
            faults.append("estimate-uncertain")
        throttling = self.throttle_us > cfg.esc.neutral_us + 30.0
        if not throttling:
            self.throttle_since = math.inf
        elif self.throttle_since == math.inf:
            self.throttle_since = self.t
        # No tick for no_tick_s of throttling (the wheels may rest before the throttle opens).
        if throttling and self.t - max(self.last_tick_t, self.throttle_since) > cfg.no_tick_s:
            faults.append("no-encoder-ticks")
        return faults

    def _actuate(self, cmd) -> None:
        """Steering and throttle pulses for the command, rate-limited; the wheel-speed loop
        (feedforward plus PI on the smoothed wheel speed) turns speed into throttle."""
        cfg, car, dt = self.config, self.config.vehicle, self.config.dt
        delta = math.atan(car.wheelbase * float(cmd.curvature[0]))
        delta = max(-car.max_steer, min(car.max_steer, delta))
        steer = cfg.steering.pulse(delta)
        self.steer_us = rate_limit(self.steer_us, steer, cfg.steering.max_rate_us_per_s, dt)
        self.curvature = math.tan(cfg.steering.angle(self.steer_us)) / car.wheelbase
        v_target = min(float(cmd.v[0]), cfg.max_speed)
        error = v_target - self.speed
        self.integral = max(-2.0, min(2.0, self.integral + error * dt))
        throttle = cfg.esc.neutral_us + cfg.esc.us_per_mps * v_target + cfg.wheel_kp_us * error
        throttle += cfg.wheel_ki_us * self.integral
        if self.t < cfg.esc.arm_s:
            throttle = cfg.esc.neutral_us  # ESC arming: neutral first
        throttle = max(cfg.esc.neutral_us, min(cfg.esc.max_us, throttle))
        self.throttle_us = rate_limit(self.throttle_us, throttle, cfg.esc.max_rate_us_per_s, dt)
        self.servos.write(self.steer_us, self.throttle_us)

    def _log(self, est, nav, faults) -> None:
        self.rows.append(
            (
                self.t,
                float(est.x[0]),
                float(est.y[0]),
                float(est.heading[0]),
                self.speed,
                float(nav.s[0]),
                float(nav.e[0]),
                self.steer_us,
                self.throttle_us,
                ",".join(faults),
            )
        )

    # -- the loop ----------------------------------------------------------------------------

    def _on_signal(self, signum, _frame):
        self._signal = signum

    def run(self, max_time: float = 120.0) -> dict:
        """Run cycles at a fixed rate until arrival, a stopping fault, or ``max_time`` [s]."""
        period = self.config.dt / self.time_scale
        old = {}
        try:
            for sig in (signal.SIGINT, signal.SIGTERM):
                old[sig] = signal.signal(sig, self._on_signal)
        except ValueError:  # not the main thread: signals are the caller's business
            old = {}
        self.neutral()
        log.warning("driving at %g Hz; SIGINT or SIGTERM stops it in neutral", 1.0 / self.config.dt)
        next_tick = time.monotonic()
        try:
            while self.t < max_time:
                start = time.perf_counter()
                if self._signal is not None:
                    self._fault("signal", signal.Signals(self._signal).name)
                    self.neutral()
                    break
                try:
                    self.cycle()
                except Stop:
                    self.neutral()
                    break
                except Exception as exc:  # any exception: neutral now, then stop
                    self.neutral()
                    self._fault("exception", repr(exc))
                    break
                elapsed = time.perf_counter() - start
                self.compute_s.append(elapsed)
                if elapsed > period:
                    self._fault("overrun", f"{elapsed * 1e3:.1f} ms > {period * 1e3:.1f} ms")
                    self.neutral()
                next_tick += period
                time.sleep(max(0.0, next_tick - time.monotonic()))
        finally:
            self.neutral()
            for sig, handler in old.items():
                signal.signal(sig, handler)
            if self.config.log_file:
                self.write_log(self.config.log_file)
        return self.summary()

    def summary(self) -> dict:
        return {
            "completed": self.completed,
            "max_cross_track_m": self.max_abs_e,  # of the estimate: all the truck knows
            "traversal_time_s": self.arrival_t,
            "faults": {k: v for k, v in self.faults.items() if v},
        }

    def write_log(self, file) -> None:
        """Every cycle as parquet, with the fleet traces' column names."""
        import pandas as pd

        cols = ("t", "x", "y", "heading", "v", "s", "e", "steering_us", "throttle_us", "faults")
        pd.DataFrame(self.rows, columns=cols).to_parquet(file, index=False)


def drive_hardware(config: DriveConfig, max_time: float = 600.0) -> dict:
    """Drive the real truck on the ports the config names."""
    import serial

    from fleet.hardware.servos import backend

    needed = ["gps_port"] + (["encoder_port"] if config.encoder_backend == "serial" else [])
    needed += ["servo_port"] if config.servo_backend == "maestro" else []
    for name in needed:
        if not getattr(config, name):
            raise ValueError(
                f"drive config: {name} is not set; name the serial device (e.g. /dev/ttyUSB0), "
                "or use --hil for the simulated truck"
            )
    try:
        gps = serial.Serial(config.gps_port, config.gps_baud, timeout=0)
        if config.encoder_backend == "pigpio":
            from fleet.hardware.encoders import PigpioEncoders

            enc = PigpioEncoders()
        else:
            enc = serial.Serial(config.encoder_port, 115200, timeout=0)
        servo_port = (
            serial.Serial(config.servo_port, 115200, timeout=0, write_timeout=1)
            if config.servo_backend == "maestro"
            else None
        )
    except serial.SerialException as exc:
        raise ValueError(f"drive config: cannot open a serial port ({exc})") from None
    drive = Drive(config, gps, enc, backend(config.servo_backend, servo_port))
    return drive.run(max_time)
