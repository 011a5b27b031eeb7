"""Steering law and gain design (thesis §2.4, §3.3, eqs. 21-31)."""

import numpy as np
import pytest

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.path import chain
from fleet.steering import (
    commanded_curvature,
    damping_ratio,
    design_gains,
    response_metrics,
    steering_force,
    unit_response,
)

MASS, SPEED, MP, TS = 1.655, 2.0, 0.1, 2.0


def test_damping_ratio_from_overshoot_eq_26():
    assert abs(damping_ratio(0.1) - 0.591155) < 1e-6
    assert abs(damping_ratio(0.5) - 0.215454) < 1e-6
    with pytest.raises(ValueError, match="overshoot"):
        damping_ratio(1.5)


def test_thesis_design_follows_eqs_26_to_31():
    zeta = damping_ratio(MP)
    wn = 4.6 / (zeta * TS)
    k_path, k_heading = design_gains(MP, TS, MASS, SPEED, method="thesis")
    assert abs(k_path - MASS * wn**2) < 1e-9
    assert abs(k_heading - 4 * zeta * wn * MASS * SPEED / np.pi) < 1e-9


def linear_response(k_path, k_heading, t):
    """The small-error loop m x'' + (Kheading/v) x' + Kpath x = 0, sin(theta) ~ theta."""
    wn = np.sqrt(k_path / MASS)
    zeta = k_heading / SPEED / (2 * np.sqrt(k_path * MASS))
    return unit_response(zeta, wn * t), zeta


def test_default_design_delivers_the_request_in_the_linear_model():
    t = np.linspace(0, 10, 200_001)
    x, _ = linear_response(*design_gains(MP, TS, MASS, SPEED), t)
    overshoot, settling = response_metrics(t, x)
    assert abs(overshoot / MP - 1) < 0.10
    assert abs(settling / TS - 1) < 0.15


def test_thesis_design_misses_by_the_chord_damping_factor():
    t = np.linspace(0, 10, 200_001)
    x, zeta = linear_response(*design_gains(MP, TS, MASS, SPEED, method="thesis"), t)
    assert abs(zeta / damping_ratio(MP) - 2 / np.pi) < 1e-12
    overshoot, settling = response_metrics(t, x)
    assert 0.26 < overshoot < 0.30  # "about 28 %" instead of 10 %
    assert abs(overshoot / MP - 1) > 1.0  # so far off it fails the 10 % check above
    assert settling > 1.3 * TS


def constant_speed(v, k_path, k_heading, mass, **values):
    """One agent held at ``v`` [m/s] from start to end, with grip to spare."""
    return AgentParams.broadcast(
        1, vmax=v, amaxlat=100.0, amaxlon=5.0, k_path=k_path, k_heading=k_heading, mass=mass,
        v_start=v, v_end=v, **values,
    )  # fmt: skip


def closed_loop(k_path, k_heading, plant, offset=0.05, dt=0.002, duration=8.0):
    """The nonlinear follower at constant speed, started ``offset`` left of a straight path."""
    path = chain(0, 0, 0, [(SPEED * duration + 20, 0)])
    params = constant_speed(SPEED, k_path, k_heading, MASS, max_steer=1.2, max_steer_rate=50.0)
    batch = AgentBatch([path], [0], params, Controller(dt=dt, plant=plant))
    _, trace = simulate(batch, batch.initial_state(lateral_offset=offset), duration, trace_agents=[0])
    return response_metrics(trace.t, trace.e[:, 0])


@pytest.mark.parametrize("plant", ["point-mass", "bicycle"])
def test_default_design_delivers_the_request_in_the_nonlinear_loop(plant):
    overshoot, settling = closed_loop(*design_gains(MP, TS, MASS, SPEED), plant)
    assert abs(overshoot / MP - 1) < 0.10
    assert abs(settling / TS - 1) < 0.15


def test_thesis_design_overshoots_in_the_nonlinear_loop():
    overshoot, settling = closed_loop(*design_gains(MP, TS, MASS, SPEED, method="thesis"), "bicycle")
    assert 0.25 < overshoot < 0.31
    assert settling > 1.3 * TS


def arc_steady_error(feedforward, radius=10.0, v=3.0, k_path=100.0, k_heading=10.0, mass=1.75):
    quarter = (np.pi * radius / 2, 1 / radius)
    path = chain(0, 0, 0, [quarter] * 8 + [(5.0, 0.0)])
    params = constant_speed(v, k_path, k_heading, mass)
    batch = AgentBatch([path], [0], params, Controller(dt=0.005, feedforward=feedforward))
    _, trace = simulate(batch, batch.initial_state(), 2 * np.pi * radius * 1.5 / v, trace_agents=[0])
    return trace.e[-200:, 0]  # the last second, long after the transient


def test_nominal_term_removes_steady_error_on_an_arc():
    e = arc_steady_error("step-mean")
    assert np.max(np.abs(e)) < 1e-5


def test_without_the_nominal_term_the_arc_error_matches_its_closed_form():
    radius, v, k_path, mass = 10.0, 3.0, 100.0, 1.75
    e = arc_steady_error("off", radius, v, k_path, 10.0, mass)
    # concentric circle: -Kpath*e/(m v^2) = 1/(R - e)
    expected = (radius - np.sqrt(radius**2 + 4 * mass * v**2 / k_path)) / 2
    assert expected < -0.01
    assert np.max(np.abs(e / expected - 1)) < 0.02


def test_force_form_and_guard_at_rest():
    # F = m v^2 rho - Kpath e - Kheading psi (THESIS.md §3)
    f = steering_force(2.0, 3.0, 0.1, 0.2, -0.05, 100.0, 10.0)
    assert abs(f - (2 * 9 * 0.1 - 20 + 0.5)) < 1e-12
    # the thesis divides by v^2; the guard keeps the curvature finite at rest
    assert np.isfinite(commanded_curvature(f, 2.0, 0.0))
    with np.errstate(divide="ignore"):
        assert np.isinf(commanded_curvature(f, 2.0, 0.0, min_speed=0.0))


def test_gain_design_rejects_bad_requests():
    with pytest.raises(ValueError, match=r"ts=-1\.0 s"):
        design_gains(0.1, -1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="method"):
        design_gains(0.1, 1.0, 1.0, 1.0, method="magic")
