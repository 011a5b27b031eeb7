"""Speed control: the thesis planner and the time-optimal profile (thesis §2.3)."""

import numpy as np
import pytest

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.path import appendix_c_path, chain
from fleet.speed import Limits, SpeedProfile, thesis_command, time_optimal_time


def test_appendix_c_bound_matches_its_closed_form():
    a, vmax = 7.35, 8.0
    v_arc = np.sqrt(a / 0.5)
    # straight 1: 0 -> 8 -> v_arc; arc at v_arc; straight 3: v_arc -> 8 -> 0
    ramp_up, ramp_down = vmax**2 / (2 * a), (vmax**2 - v_arc**2) / (2 * a)
    straight = (vmax / a) + (vmax - v_arc) / a + (10 - ramp_up - ramp_down) / vmax
    expected = 2 * straight + np.pi / v_arc
    got = time_optimal_time(appendix_c_path(), Limits(vmax, a, a))
    assert abs(got - expected) < 1e-12
    assert abs(got - 4.702980716) < 1e-8


def test_short_segment_never_reaching_top_speed_has_a_triangular_profile():
    path = chain(0, 0, 0, [(2.0, 0.0)])
    a = 2.0
    # 0 -> peak -> 0 over 2 m: peak^2 = a*L, time = 2*peak/a
    assert abs(time_optimal_time(path, Limits(10.0, 5.0, a)) - 2 * np.sqrt(a * 2.0) / a) < 1e-12


def profile_samples(profile, n=20001):
    s = np.linspace(0, profile.path.length, n)
    return s, profile.speed(s)


@pytest.mark.parametrize("friction", [False, True])
def test_profile_respects_every_limit_and_the_end_speeds(friction):
    path = chain(0, 0, 0, [(8, 0), (3, -0.4), (0.5, 0), (2, 1.0), (6, 0.05), (4, 0)])
    lim = Limits(9.0, 4.0, 3.0, v_start=1.0, v_end=0.5, friction_circle=friction)
    prof = SpeedProfile(path, lim)
    s, v = profile_samples(prof)
    k = path.curvature(s)
    assert abs(v[0] - 1.0) < 1e-12 and abs(v[-1] - 0.5) < 1e-12
    assert np.all(v <= lim.vmax + 1e-12)
    assert np.all(v**2 * np.abs(k) <= lim.amaxlat * (1 + 1e-9))
    dv2 = np.diff(v**2) / np.diff(s)  # = 2*a_lon
    a_lon = np.abs(dv2) / 2
    if friction:
        mid_k = path.curvature(0.5 * (s[1:] + s[:-1]))
        mid_v2 = 0.5 * (v[1:] ** 2 + v[:-1] ** 2)
        usage = (a_lon / lim.amaxlon) ** 2 + (mid_v2 * mid_k / lim.amaxlat) ** 2
        within = path.segment_index(s[1:]) == path.segment_index(s[:-1])  # not across a joint
        assert np.max(usage[within]) <= 1 + 1e-3
    else:
        assert np.max(a_lon) <= lim.amaxlon * (1 + 1e-6)
    # its time is the integral of ds/v
    mid = 0.5 * (v[1:] + v[:-1])
    assert abs(np.sum(np.diff(s) / mid) - prof.time) / prof.time < 1e-3


def test_friction_circle_costs_time_only_where_the_path_curves():
    straight = chain(0, 0, 0, [(30, 0)])
    # braking from a gentle curve into a tight one happens while cornering
    curvy = chain(0, 0, 0, [(10, 0), (15, 0.05), (3, 0.5), (10, 0)])
    for path, slower in ((straight, False), (curvy, True)):
        free = time_optimal_time(path, Limits(8, 7.35, 7.35))
        circle = time_optimal_time(path, Limits(8, 7.35, 7.35, friction_circle=True))
        assert (circle > free + 1e-3) if slower else abs(circle - free) < 1e-12


def test_thesis_bang_bang_cases():
    a = 1.0
    # Case 2, far below top speed: accelerate; at top speed with room: hold; too close: brake.
    assert thesis_command(0.0, 100.0, 5.0, 5.0, a) == 1
    assert thesis_command(5.0, 100.0, 5.0, 5.0, a) == 0
    assert thesis_command(5.0, 1.0, 5.0, 0.0, a) == -1
    # Case 1 (too short to reach v1): accelerate toward v1' = sqrt(a*d + v0^2/2 + v2^2/2)
    assert thesis_command(1.0, 2.0, 10.0, 0.0, a) == 1
    assert thesis_command(2.5, 2.0, 10.0, 0.0, a) == -1


def run_planner(path, planner, vmax=10.0, a=7.35):
    controller = Controller(dt=0.02, planner=planner, plant="point-mass")
    params = AgentParams.broadcast(1, vmax=vmax, amaxlat=a, amaxlon=a, k_path=2000, k_heading=100, mass=10)
    batch = AgentBatch([path], [0], params, controller)
    state, trace = simulate(batch, batch.initial_state(), 60.0, trace_agents=[0])
    rho = path.curvature(trace.s[:, 0])
    return state, trace, np.max(trace.v[:, 0] ** 2 * np.abs(rho))


def test_short_segment_before_a_tight_curve_breaks_the_thesis_planner_only():
    # 20 m straight, a 1 m gentle arc, then a tight curve (top speed 2.7 m/s).
    path = chain(0, 0, 0, [(20, 0), (1.0, 0.02), (3.0, 1.0), (10, 0)])
    _, _, thesis_peak = run_planner(path, "thesis")
    state, _, default_peak = run_planner(path, "time-optimal")
    assert thesis_peak > 2 * 7.35  # it meets the curve far too fast
    assert default_peak <= 7.35 * (1 + 1e-6)
    assert state.arrived[0]


def test_tracking_law_rides_the_profile_where_bang_bang_overshoots():
    path = chain(0, 0, 0, [(30, 0), (3, 0.2), (30, 0)])
    peaks, flips, final = {}, {}, {}
    for planner in ("thesis", "time-optimal"):
        _, trace, _ = run_planner(path, planner, vmax=8.0)
        v = trace.v[:, 0]
        dv = np.diff(v)
        sign = np.sign(np.where(np.abs(dv) < 1e-9, 0, dv))
        peaks[planner], flips[planner] = v.max(), int(np.sum(sign[1:] != sign[:-1]))
        final[planner] = v[-1]
    # accelerate, cruise, brake, cruise, accelerate, cruise, brake: no chatter
    assert flips["time-optimal"] <= 6
    assert peaks["time-optimal"] <= 8.0 + 1e-9 < peaks["thesis"]
    # bang-bang steps past vmax by up to amaxlon*dt and never comes back down
    assert peaks["thesis"] > 8.0 + 0.5 * 7.35 * 0.02
    # it stops at the end: within the 1 mm arrival tolerance, braking at amaxlon
    assert final["time-optimal"] <= np.sqrt(2 * 7.35 * 1e-3)


def test_default_follower_stays_close_to_the_bound():
    path = appendix_c_path()
    state, _, peak = run_planner(path, "time-optimal", vmax=8.0)
    bound = time_optimal_time(path, Limits(8.0, 7.35, 7.35))
    assert 1.0 <= state.arrival_time[0] / bound < 1.02


def test_the_compiled_profile_ride_is_the_plain_one():
    """What the agents run (:func:`track_profile_batch`) is :func:`track_profile` on the
    same profiles: speeds, distances and moving times, the final stop included."""
    from fleet.agent import AgentBatch, AgentParams, Controller
    from fleet.path import appendix_c_path
    from fleet.speed import track_profile, track_profile_batch

    n = 3000
    path = appendix_c_path()
    params = AgentParams.broadcast(n, k_path=1.0, k_heading=1.0, vehicle_preset="rc10t3")
    batch = AgentBatch([path], np.zeros(n, dtype=np.int64), params, Controller(dt=0.1))
    rng = np.random.default_rng(5)
    near_end = path.length - rng.uniform(0, 0.01, 500)
    station = np.concatenate([rng.uniform(0.0, path.length, n - 500), near_end])
    state = batch.initial_state(station=station)
    packed, profiles, nav = batch.packed, batch.profiles, state.nav

    def profile_at(s):
        return profiles.speed2(packed, packed.locate(nav.seg, s), s)

    # Anywhere at any speed; the last 500 riding the profile into its final stop.
    v = rng.uniform(0.0, 1.2 * float(params.vmax[0]), n)
    v[-500:] = np.sqrt(np.maximum(profile_at(nav.s)[0][-500:], 0.0))

    plain = track_profile(v, nav.s, 0.1, batch.planned_amaxlon, profile_at)
    compiled = track_profile_batch(v, nav.s, nav.seg, 0.1, batch.planned_amaxlon, packed, profiles)
    for name, a, b in zip(("speed", "distance", "moving time"), plain, compiled):
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12, err_msg=name)
    assert (plain[2] < 0.1).sum() > 10  # some came to their final stop within the step
    # Agents off the road are not planned (NaN); the others' plans are the same to the last bit.
    active = rng.uniform(size=n) < 0.3
    part = track_profile_batch(v, nav.s, nav.seg, 0.1, batch.planned_amaxlon, packed, profiles, active)
    for name, a, b in zip(("speed", "distance", "moving time"), compiled, part):
        np.testing.assert_array_equal(b[active], a[active], err_msg=name)
        assert np.isnan(b[~active]).all(), name
