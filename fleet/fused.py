"""The agents' step in one compiled call (issue 23 item 2).

:meth:`fleet.agent.AgentBatch.step` is a recipe of stages, each a compiled pass over the
batch with numpy between them: the control law (Appendix B steps 11-15), the plant, the
projection of the truth (step 4), the sensors, the default filter, the projection of the
estimate, and the metrics. Between the passes a step made some 300 Python and numpy calls,
which cost more than the passes' own work. :func:`_agent_step` runs the same passes, the same
kernels, from one compiled function, with what lay between them (the plant's command, the
motion's speed and distance, the filter's latency shift and history, the estimate's error)
in its loops; the staged step stays as the reference it is held equal to, bit for bit
(``tests/test_agent.py``). A state the caller has spent is stepped in its own arrays: each
stage reads an agent's row before it writes it, so nothing is allocated for the new state
and an idle agent's rows are not copied. At 500 agents with 60 on the road, GPS and the
default filter, a step took 187-207 us by stages, 107 us in one call and 86 us in one call
on a spent state (one core, the best of nine blocks, alternating with the code before).

It covers what the coupled runs and the benchmarks drive: the bicycle plant, without
sensors or with them and the default filter, no gyro. Another batch (the point mass, the
thesis's filter, a gyro) steps by stages (:func:`for_batch` gives ``None``).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from fleet.control_pass import _control_batch
from fleet.jit import argument, kernel, np_max
from fleet.localizer import CONSTANTS, FLOORS, OdometryFilter, _kept_rows, _odometry_step
from fleet.metrics import _accumulate
from fleet.path import _track_pose
from fleet.sensors import _read_batch
from fleet.vehicle import _bicycle_batch


class OnePass(NamedTuple):
    """What :func:`_agent_step` gives back: the new motion, both trackings, the filter's and
    the sensors' new arrays and the step's figures (arrays of the batch)."""

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    steer: np.ndarray
    curvature: np.ndarray  # driven [1/m]
    v: np.ndarray  # end-of-step speed, 0 off the road
    ds: np.ndarray  # distance driven, 0 off the road
    accel: np.ndarray
    v_peak: np.ndarray
    v_cmd: np.ndarray  # the command's
    ds_cmd: np.ndarray
    moving_time: np.ndarray
    curvature_cmd: np.ndarray
    truth: tuple  # seg, s, e, heading error
    nav: tuple
    estimate_x: np.ndarray
    estimate_y: np.ndarray
    error: np.ndarray  # estimate from truth [m]
    lateral_accel: np.ndarray
    floats: np.ndarray  # the metrics'
    counts: np.ndarray
    sensors: tuple  # travel, counts, next fix, history
    filter: tuple  # x, P, history, rejected invalid, rejected outliers, gated in a row


class FusedStep:
    """A batch's constant arguments for :func:`_agent_step`, gathered once
    (:func:`for_batch`)."""

    def __init__(self, batch):
        p, packed, n = batch.params, batch.packed, batch.n
        self.n, self.dt = n, float(batch.controller.dt)
        self.control = (
            p.mass, p.amaxlat, p.k_path, p.k_heading, p.min_steering_speed, p.design_speed, batch.knee_speed,
            batch.end_station, packed.s0, packed.length, packed.path_of, packed.first, packed.last, packed.h0,
            packed.curvature, packed.sharpness,
        )  # fmt: skip
        plant = (p.curvature_bias, p.wheelbase, p.max_steer, p.max_steer_rate)
        self.plant = tuple(argument(a, n) for a in plant)
        self.paths = (packed.frames, packed.path_of, packed.first, packed.last, packed.s0, packed.h0,
                      packed.curvature, packed.sharpness, packed.any_clothoid)  # fmt: skip
        self.limits = tuple(argument(a, n) for a in (p.vmax, p.amaxlat, p.amaxlon, p.error_bound))
        self.sensing = batch.sensors is not None
        if self.sensing:
            s, m = batch.sensors, batch.sensors.model
            self.sensor_model = (
                s.streams.base, m.track, m.count_length, m.wheel_travel_sigma, m.gps_rate_hz, m.gps_sigma,
                m.gps_dropout, m.gps_outlier, m.gps_outlier_m, m.gps_invalid, m.encoder_sigma, s._encoder_fix,
                m.heading_sigma, s._heading, s._channels,
            )  # fmt: skip
            f = batch.localizer
            self.filter_model = (f.constants, f.floor_table, f.dt, bool(f.latency_steps))
        else:  # placeholders of the right types: the pass does not read them
            empty = np.zeros(0)
            self.sensor_model = (np.zeros(0, np.uint64), *(empty,) * 10, np.zeros(0, bool), empty,
                                 np.zeros(0, bool), np.zeros(0, bool))  # fmt: skip
            self.filter_model = (np.zeros(0, CONSTANTS), np.zeros(1, FLOORS)[0], self.dt, False)

    def step(self, state, active, planned, cap, brake, flags, spent: bool = False) -> OnePass:
        """One step of ``state`` (an :class:`~fleet.agent.AgentState`) for the ``active``
        agents under ``planned`` (end speed, distance, moving time), ``cap`` and ``brake``
        (arrays) and the control law's ``flags``. With ``spent`` the step writes into
        ``state``'s own arrays (the caller has no further use for it): nothing is allocated
        for them and an idle agent's rows are not copied; else it writes new ones."""
        n = self.n
        truth, nav = state.truth, state.nav
        moving = (state.x, state.y, state.heading, state.v, state.steer, state.curvature)
        tracking = (truth.seg, truth.s, truth.e, nav.seg, nav.s, nav.e, nav.heading_error)
        # A first state's estimate may be its truth, the same arrays: each gets its own.
        shared = any(a is b for a, b in zip((nav.seg, nav.s, nav.e), (truth.seg, truth.s, truth.e)))
        own = spent and not shared
        truth_out = (truth.seg, truth.s, truth.e, truth.heading_error) if own else _tracking_arrays(n)
        nav_out = (nav.seg, nav.s, nav.e, nav.heading_error) if own else _tracking_arrays(n)
        motion = (state.x, state.y, state.heading, state.steer, state.curvature)
        motion_out = motion if spent else tuple(np.empty(n) for _ in motion)
        if self.sensing:
            sensors, f = state.sensors, state.localizer
            in_a_row = np.zeros(n, np.int64) if f.gated_in_a_row is None else f.gated_in_a_row
            sensed = (sensors.step + 1, state.t + self.dt, sensors.travel, sensors.counts, sensors.next_fix,
                      sensors.history, sensors.slip)  # fmt: skip
            filtered = (f.x, f.P, f.history, f.rejected_invalid, f.rejected_outlier, in_a_row)
            sensed_out = (sensors.travel, sensors.next_fix, sensors.history)
            filtered_out = (f.x, f.P, f.history)
            if not spent:  # the filter's idle rows are kept by one copy: cheaper than per row
                sensed_out = tuple(np.empty_like(a) for a in sensed_out)
                filtered_out = (*_kept_rows(f.x, f.P, active), np.empty_like(f.history))
        else:
            empty, rows2 = np.zeros(0), np.zeros((0, 2))
            sensed = (0, 0.0, rows2, rows2, empty, np.zeros((0, 1, 2)), rows2)
            sensed_out = (rows2, empty, np.zeros((0, 1, 2)))
            counts = (np.zeros(0, np.int64),) * 3
            filtered = (np.zeros((0, 5)), np.zeros((0, 5, 5)), np.zeros((0, 1, 2)), *counts)
            filtered_out = filtered[:3]
        metrics = state.metrics
        metrics_out = (metrics.floats, metrics.counts)
        if not spent:
            metrics_out = tuple(a.copy() for a in metrics_out)
        out = _agent_step(
            argument(active, n, np.bool_), moving, tracking, tuple(argument(a, n) for a in planned),
            argument(cap, n), argument(brake, n), flags, self.dt, self.control, self.plant, self.paths,
            self.sensing, sensed, self.sensor_model, filtered, self.filter_model, metrics.histogram,
            self.limits, motion_out, truth_out, nav_out, sensed_out, filtered_out, metrics_out,
        )  # fmt: skip
        return OnePass(*out)


def _tracking_arrays(n: int) -> tuple:
    """New arrays for a tracking: segment, station, cross-track and heading errors."""
    return np.empty(n, np.int64), np.empty(n), np.empty(n), np.empty(n)


def for_batch(batch) -> FusedStep | None:
    """The one-call step of an :class:`~fleet.agent.AgentBatch`, or ``None`` where it steps
    by stages: a point-mass plant, the thesis's filter, or a gyro."""
    if batch.controller.plant != "bicycle":
        return None
    sensors = batch.sensors
    if sensors is not None and (sensors.has_gyro or not isinstance(batch.localizer, OdometryFilter)):
        return None
    return FusedStep(batch)


@kernel
def _agent_step(
    active, motion, tracking, planned, cap, brake, flags, dt, control, plant, paths, sensing, sensed,
    sensor_model, filtered, filter_model, histogram, limits, motion_out, truth_out, nav_out, sensed_out,
    filtered_out, metrics_out,
):  # fmt: skip
    """:meth:`fleet.agent.AgentBatch.step`'s stages for a batch: ``_control``, ``_move``
    (the bicycle), the truth's tracking, the sensors' readings and the default filter's
    step (with ``sensing``), the estimate's tracking and ``_measure``; the tuples are those
    :meth:`FusedStep.step` gathers. The new state goes into the ``*_out`` arrays, which may
    be the state's own: each stage reads an agent's row before it writes it. The filter's
    and the metrics' outputs come holding their inputs' values (only active rows change),
    and the histogram is added to in place."""
    n = active.size
    x, y, heading, v, steer, driven = motion
    truth_seg, truth_s, truth_e, nav_seg, nav_s, nav_e, nav_heading_error = tracking
    # The control law (AgentBatch.control).
    v_cmd, ds_cmd, moving_time, curvature_cmd = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    (mass, amaxlat, k_path, k_heading, min_speed, design_speed, knee_speed, end_station, s0, length,
     path_of, first, last, h0, k0, sharpness) = control  # fmt: skip
    _control_batch(planned[0], planned[1], planned[2], v, driven, cap, brake, nav_seg, nav_s, nav_e,
                   nav_heading_error, mass, amaxlat, k_path, k_heading, min_speed, design_speed, knee_speed,
                   end_station, s0, length, path_of, first, last, h0, k0, sharpness, dt, flags, active,
                   v_cmd, ds_cmd, moving_time, curvature_cmd)  # fmt: skip
    # The plant drives the command plus the unknown bias (AgentBatch._move).
    bias, wheelbase, max_steer, max_steer_rate = plant
    new_x, new_y, new_heading, new_steer, curvature = motion_out
    _bicycle_batch(x, y, heading, steer, curvature_cmd + bias, ds_cmd, active, dt, wheelbase, max_steer,
                   max_steer_rate, new_x, new_y, new_heading, new_steer, curvature, driven)  # fmt: skip
    new_v, ds, accel, v_peak = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        new_v[i] = v_cmd[i] if active[i] else 0.0
        ds[i] = ds_cmd[i] if active[i] else 0.0
        accel[i] = (v_cmd[i] - v[i]) / moving_time[i]
        v_peak[i] = np_max(v[i], v_cmd[i])
    frames, paths_of, firsts, lasts, seg_s0, seg_h0, seg_k0, seg_sharpness, clothoid = paths
    truth = truth_out
    _track_pose(truth_seg, new_x, new_y, new_heading, truth_s, truth_e, frames, paths_of, firsts, lasts,
                seg_s0, seg_h0, seg_k0, seg_sharpness, clothoid, active, *truth)  # fmt: skip
    # Sensors and the default filter (AgentBatch._localize).
    k, t, travel0, wheel_counts0, next_fix0, history0, slip = sensed
    filter_x0, P0, filter_history0, rejected_invalid, rejected_outlier, in_a_row = filtered
    constants, floors, filter_dt, latency = filter_model
    if sensing:
        travel, next_fix, history = sensed_out
        wheel_counts = np.empty((n, 2))  # new: the step reads the old counts after writing each
        odometry, gps_valid = np.empty((2, n)), np.empty(n, np.bool_)
        gps_x, gps_y, encoder_x, encoder_y = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
        sensed_heading = np.empty(n)
        (base, track, count_length, travel_sigma, gps_rate, gps_sigma, dropout, outlier, outlier_m, invalid,
         encoder_sigma, encoder_fix, heading_sigma, heading_fix, channels) = sensor_model  # fmt: skip
        _read_batch(k, t, new_x, new_y, new_heading, ds, curvature, travel0, wheel_counts0, next_fix0,
                    history0, slip, base, track, count_length, travel_sigma, gps_rate, gps_sigma, dropout,
                    outlier, outlier_m, invalid, encoder_sigma, encoder_fix, heading_sigma, heading_fix,
                    channels, active, travel, wheel_counts, history, next_fix, odometry, gps_valid, gps_x,
                    gps_y, encoder_x, encoder_y, sensed_heading)  # fmt: skip
        if latency:  # the fix is moved by the motion estimated since it was measured
            for i in range(n):
                gps_x[i] -= filter_history0[i, 0, 0]
                gps_y[i] -= filter_history0[i, 0, 1]
        filter_x, P, filter_history = filtered_out
        counts = np.empty((3, n), np.int64)
        servo_curvature = curvature - bias  # the default filter's turn model
        yaw_rate = np.full(n, math.nan)
        _odometry_step(filter_x0, P0, odometry[0], odometry[1], servo_curvature, yaw_rate, gps_x, gps_y,
                       encoder_x, encoder_y, sensed_heading, gps_valid, constants, floors, filter_dt, latency,
                       in_a_row, active, filter_x, P, counts)  # fmt: skip
        if latency:  # the estimate's history, one step on (oldest first)
            steps = filter_history0.shape[1]
            for i in range(n):
                for j in range(steps - 1):
                    filter_history[i, j, 0] = filter_history0[i, j + 1, 0]
                    filter_history[i, j, 1] = filter_history0[i, j + 1, 1]
                filter_history[i, steps - 1, 0] = filter_x[i, 0]
                filter_history[i, steps - 1, 1] = filter_x[i, 1]
        else:
            filter_history = filter_history0
        estimate_x, estimate_y = filter_x[:, 0], filter_x[:, 1]
        nav = nav_out
        _track_pose(nav_seg, estimate_x, estimate_y, filter_x[:, 2], nav_s, nav_e, frames, paths_of, firsts,
                    lasts, seg_s0, seg_h0, seg_k0, seg_sharpness, clothoid, active, *nav)  # fmt: skip
        error = np.hypot(estimate_x - new_x, estimate_y - new_y)
        new_filter = (filter_x, P, filter_history, rejected_invalid + counts[0], rejected_outlier + counts[1],
                      counts[2].copy())  # fmt: skip
        new_sensors = (travel, wheel_counts, next_fix, history)
    else:  # the agent knows the truth
        nav, estimate_x, estimate_y, error = truth, new_x, new_y, np.zeros(n)
        new_filter = filtered
        new_sensors = (travel0, wheel_counts0, next_fix0, history0)
    # The metrics (AgentBatch._measure).
    lateral_accel = v_peak**2 * np.abs(curvature)
    vmax, amaxlat_limit, amaxlon, error_bound = limits
    floats, metric_counts = metrics_out
    _accumulate(active, truth[2], v_peak, lateral_accel, np.abs(accel), error, vmax, amaxlat_limit, amaxlon,
                error_bound, ds, floats, metric_counts, histogram)  # fmt: skip
    return (new_x, new_y, new_heading, new_steer, curvature, new_v, ds, accel, v_peak, v_cmd, ds_cmd,
            moving_time, curvature_cmd, truth, nav, estimate_x, estimate_y, error, lateral_accel, floats,
            metric_counts, new_sensors, new_filter)  # fmt: skip


__all__ = ["FusedStep", "OnePass", "for_batch"]
