"""Plants, presets and rear-wheel kinematics (thesis §3.2, eqs. 12-20)."""

import numpy as np
import pytest

from fleet.vehicle import (
    PRESETS,
    bicycle_step,
    counts_to_distance,
    dead_reckon,
    point_mass_step,
    preset,
    radius_from_wheel_speeds,
    speed_from_wheel_speeds,
    wheel_speeds,
    wheel_speeds_from_curvature,
)


def test_rc10t3_preset_is_the_thesis_truck():
    truck = preset("rc10t3")
    assert (truck.wheelbase, truck.track, truck.wheel_diameter, truck.mass) == (0.2794, 0.254, 0.05588, 1.655)
    assert truck.encoder_slots == 4


def test_passenger_preset_and_its_turning_radius():
    car = PRESETS["passenger"]
    assert car.wheelbase == 2.7 and abs(np.rad2deg(car.max_steer) - 35) < 1e-12
    assert abs(car.min_radius - 2.7 / np.tan(np.deg2rad(35))) < 1e-12
    with pytest.raises(ValueError, match="rc10t3"):
        preset("tank")


def test_wheel_speed_equations_invert_each_other():
    v, radius, track = 2.0, 1.5, 0.254
    v_l, v_r = wheel_speeds(v, radius, track)  # eqs. (15)-(16)
    assert abs(radius_from_wheel_speeds(v_l, v_r, track) - radius) < 1e-12  # eq. (12)
    assert abs(speed_from_wheel_speeds(v_l, v_r) - v) < 1e-12  # eq. (14)
    assert np.allclose(wheel_speeds_from_curvature(v, 1 / radius, track), (v_l, v_r))


def test_exact_dead_reckoning_lands_on_the_arc_and_the_thesis_form_does_not():
    radius, track, d = 2.0, 0.254, 1.0
    d_l, d_r = wheel_speeds(d, radius, track)
    phi = d / radius
    exact_end = (radius * np.sin(phi), radius * (1 - np.cos(phi)))
    x, y, h = dead_reckon(0.0, 0.0, 0.0, d_l, d_r, track)
    assert np.allclose((x, y, h), (*exact_end, phi), atol=1e-12)
    tx, ty, _ = dead_reckon(0.0, 0.0, 0.0, d_l, d_r, track, method="thesis")
    # eqs. (17)-(20) put the end at the full turn angle, not half of it
    assert np.allclose((tx, ty), (d * np.cos(phi), d * np.sin(phi)))
    assert np.hypot(tx - exact_end[0], ty - exact_end[1]) > 0.1


def test_encoder_counts_to_distance_appendix_d():
    assert abs(counts_to_distance(4, 0.05588) - np.pi * 0.05588) < 1e-15


def test_bicycle_respects_steering_angle_and_rate_limits():
    steer = np.zeros(3)
    out = bicycle_step(
        np.zeros(3),
        np.zeros(3),
        np.zeros(3),
        steer,
        np.array([10.0, -10.0, 0.1]),
        0.1,
        0.05,
        0.2794,
        0.5,
        5.0,
    )
    assert np.allclose(out[3], [0.25, -0.25, np.arctan(0.2794 * 0.1)])
    for _ in range(5):
        out = bicycle_step(*out[:3], out[3], np.array([10.0, -10.0, 0.1]), 0.1, 0.05, 0.2794, 0.5, 5.0)
    assert np.allclose(out[3][:2], [0.5, -0.5])
    assert np.allclose(out[4][:2], np.tan([0.5, -0.5]) / 0.2794)


def test_bicycle_drives_an_exact_circle():
    radius, wheelbase = 3.0, 0.2794
    steer = np.array([np.arctan(wheelbase / radius)])
    x = y = h = np.zeros(1)
    for _ in range(100):
        x, y, h, steer, _ = bicycle_step(x, y, h, steer, 1 / radius, 0.1, 0.05, wheelbase, 0.5, 5.0)
    assert abs(np.hypot(x[0], y[0] - radius) - radius) < 1e-12
    assert abs(h[0] - 10.0 / radius) < 1e-12


def test_point_mass_turns_before_it_moves():
    x, y, h = point_mass_step(0.0, 0.0, 0.0, 1.0, 0.1)  # Appendix C: heading first
    assert np.allclose((x, y, h), (0.1 * np.cos(0.1), 0.1 * np.sin(0.1), 0.1))


def test_the_compiled_plant_is_the_plain_bicycle_and_keeps_the_agents_off_the_road():
    from fleet.vehicle import bicycle_step_batch

    rng = np.random.default_rng(3)
    n = 2000
    x, y, heading = rng.uniform(-50, 50, n), rng.uniform(-50, 50, n), rng.uniform(-4, 4, n)
    steer, kappa = rng.uniform(-0.6, 0.6, n), rng.uniform(-0.5, 0.5, n)
    ds, last = rng.uniform(0.0, 3.0, n), rng.uniform(-0.2, 0.2, n)
    wheelbase, max_steer, rate = rng.uniform(0.3, 3.0, n), rng.uniform(0.3, 0.7, n), rng.uniform(0.5, 5.0, n)
    active = rng.uniform(size=n) < 0.8
    plain = bicycle_step(x, y, heading, steer, kappa, ds, 0.1, wheelbase, max_steer, rate)
    compiled = bicycle_step_batch(x, y, heading, steer, kappa, ds, active, 0.1, wheelbase, max_steer, rate,
                                  last)  # fmt: skip
    kept = (x, y, heading, steer, last)
    for name, a, b, old in zip(("x", "y", "heading", "steer", "curvature"), plain, compiled, kept):
        np.testing.assert_allclose(b[active], a[active], rtol=1e-12, atol=1e-12, err_msg=name)
        assert np.array_equal(b[~active], old[~active]), name
