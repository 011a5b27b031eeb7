"""The fleet: many agents on a SUMO network, gaps, signals, collisions, metrics, FCD."""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.fcd import sumo_angle, write_fcd
from fleet.fleet import CITY_CAR, Fleet, RouteGeometry, SignalPlan, gipps_speed
from fleet.vehicle import preset
from networks.routes import build_route, random_routes
from networks.sumo import RoadNetwork

GRID = Path(__file__).resolve().parents[1] / "networks" / "data" / "grid.net.xml"
R_CAR = preset("passenger").min_radius


@pytest.fixture(scope="module")
def grid():
    net = RoadNetwork(GRID)
    routes = [RouteGeometry.from_route(build_route(net, e), net) for e in random_routes(net, 12, seed=4)]
    return net, routes


def car_params(n, **kw):
    return AgentParams.broadcast(n, **{**CITY_CAR, **kw})


def signalled_fleet(grid, n, headway):
    """``n`` cars on the grid's routes in turn, departing ``headway`` [s] apart, with its signals."""
    net, routes = grid
    return Fleet(
        routes,
        np.arange(n) % len(routes),
        car_params(n),
        Controller(dt=0.1),
        depart=np.arange(n) * headway,
        signals=SignalPlan.from_network(net.net),
    )


def test_a_fleet_of_one_drives_exactly_like_the_single_agent(grid):
    _, routes = grid
    route = routes[0]
    fleet = Fleet([route], [0], car_params(1), Controller(dt=0.1))
    result = fleet.run(200.0, trace_agents=[0])
    batch = AgentBatch([route.path], [0], car_params(1), Controller(dt=0.1))
    _, trace = simulate(batch, batch.initial_state(), 200.0, trace_agents=[0])
    n = result.trace["x"].shape[0]
    assert n == trace.x.shape[0] - 1  # the single-agent trace also holds the initial state
    assert np.max(np.abs(result.trace["x"][:, 0] - trace.x[1:, 0])) <= 1e-12
    assert np.max(np.abs(result.trace["y"][:, 0] - trace.y[1:, 0])) <= 1e-12
    assert result.columns["completed"][0]


def test_dense_traffic_with_signals_has_no_collisions(grid):
    n = 160
    fleet = signalled_fleet(grid, n, headway=0.6)
    result = fleet.run(300.0, trace_agents=np.arange(n))
    cols = result.columns
    assert result.collision_events == 0 and cols["collisions"].sum() == 0
    assert cols["completed"].sum() >= 40
    # the agents did share lanes and did meet red lights: many stood still on the road
    stood = (result.trace["v"] < 0.05) & result.trace["on_road"]
    assert stood.any(axis=0).sum() >= 40
    done = cols["completed"]
    assert np.all(cols["time_ratio"][done] >= 1.0 - 1e-6)


def test_leaders_match_an_all_pairs_search(grid):
    n = 80
    fleet = signalled_fleet(grid, n, headway=0.8)
    state = fleet.initial_state()
    for _ in range(400):
        state = fleet.step(state)
    on = state.departed & ~state.agents.arrived
    gap = fleet.speed_caps(state, on).gap
    k = state.stretch
    lane = fleet.stretch_lane[k]
    pos = state.agents.nav.s - fleet.stretch_start[k] + fleet.stretch_offset[k]
    checked = 0
    for i in np.flatnonzero(on & (fleet.stretch_second_lane[k] < 0)):
        same = np.flatnonzero(on & (lane == lane[i]) & (pos > pos[i]) & (fleet.stretch_second_lane[k] < 0))
        if same.size and not (on & (fleet.stretch_second_lane[k] == lane[i])).any():
            j = same[np.argmin(pos[same])]
            assert abs(gap[i] - (pos[j] - pos[i] - fleet.length[j])) < 1e-9
            checked += 1
    assert checked >= 10


def test_signal_plan_follows_the_tllogic_cycle():
    plan = SignalPlan({"J": [(30.0, "Gr"), (3.0, "yr"), (30.0, "rG"), (3.0, "ry")]})
    assert plan.stop_table(10.0)[0].tolist() == [False, True]
    assert plan.stop_table(31.0)[0].tolist() == [True, True]  # yellow: stop if you can
    assert plan.stop_table(40.0)[0].tolist() == [True, False]
    assert plan.stop_table(66.0 + 10.0)[0].tolist() == [False, True]  # the cycle repeats


def test_gipps_speed_lets_the_follower_stop_behind_a_braking_leader():
    a, dt = 3.0, 0.1
    for gap, v_leader in ((20.0, 0.0), (5.0, 10.0), (50.0, 13.9)):
        v = gipps_speed(np.array(gap), np.array(v_leader), np.array(a), np.array(a), dt)
        # reaction step plus full braking fits in the gap plus the leader's braking distance
        assert v * dt + v * v / (2 * a) <= gap + v_leader**2 / (2 * a) + 1e-9


def test_per_agent_parameters_and_metrics(grid):
    _, routes = grid
    fleet = Fleet([routes[1], routes[2]], [0, 1], car_params(2, vmax=[6.0, 12.0]), Controller(dt=0.1))
    cols = fleet.run(300.0).columns
    assert cols["completed"].all()
    assert np.all(cols["p95_cross_track_m"] <= cols["max_cross_track_m"] * 1.1 + 1e-3)
    for key in (
        "traversal_time_s",
        "time_optimal_s",
        "time_ratio",
        "rms_cross_track_m",
        "max_lateral_accel_mps2",
        "bound_violations",
        "max_estimate_error_m",
        "reason",
    ):
        assert key in cols
    assert cols["time_optimal_s"][0] > cols["time_optimal_s"][1] * (
        routes[1].path.length / routes[2].path.length
    )


def test_fcd_export_replays_in_sumo_terms(grid, tmp_path):
    _, routes = grid
    fleet = Fleet(routes[:3], [0, 1, 2], car_params(3), Controller(dt=0.5), depart=[0.0, 2.0, 4.0])
    result = fleet.run(60.0, trace_agents=[0, 1, 2])
    file = tmp_path / "fcd.xml"
    rows = write_fcd(file, result.trace, fleet)
    root = ET.parse(file).getroot()
    vehicles = root.findall("./timestep/vehicle")
    assert root.tag == "fcd-export" and len(vehicles) == rows > 0
    v = vehicles[len(vehicles) // 2]
    assert {"id", "x", "y", "angle", "speed", "pos", "lane"} <= set(v.attrib)
    assert abs(sumo_angle(0.0) - 90.0) < 1e-12 and abs(sumo_angle(np.pi / 2)) < 1e-12


@pytest.mark.parametrize("crowd", ["sparse", "jam", "duplicates"])
def test_proximity_check_matches_all_pairs(crowd):
    from scipy.spatial.distance import cdist

    from fleet.proximity import has_neighbour

    rng = np.random.default_rng({"sparse": 1, "jam": 2, "duplicates": 3}[crowd])
    n = 3000
    side = {"sparse": 2000.0, "jam": 60.0, "duplicates": 400.0}[crowd]
    x, y = rng.uniform(-side, side, n), rng.uniform(-side, side, n)
    if crowd == "duplicates":  # agents in one place, and points on cell edges
        x[:50], y[:50] = x[50:100], y[50:100]
        x[100:200], y[100:200] = np.round(x[100:200] / 1.8) * 1.8, np.round(y[100:200] / 1.8) * 1.8
    d = cdist(np.column_stack([x, y]), np.column_stack([x, y]))
    np.fill_diagonal(d, np.inf)
    expected = (d < 1.8).any(axis=1)
    assert 0 < expected.sum() < n or crowd == "jam"
    assert np.array_equal(has_neighbour(x, y, 1.8), expected)


def test_spread_stations_start_a_fleet_on_the_road_without_overlaps(grid):
    net, routes = grid
    n = 80
    fleet = Fleet(routes, np.arange(n) % len(routes), car_params(n), Controller(dt=0.1))
    spacing = 12.0
    station = fleet.spread_stations(spacing, seed=3)
    state = fleet.initial_state(station=station, on_road=True)
    k = state.stretch
    assert np.all(fleet.stretch_junction[k] < 0) and np.all(fleet.stretch_second_lane[k] < 0)
    lane = fleet.stretch_lane[k]
    pos = station - fleet.stretch_start[k] + fleet.stretch_offset[k]
    same = lane[:, None] == lane[None, :]
    apart = np.abs(pos[:, None] - pos[None, :]) + np.eye(n) * 1e9
    assert np.min(apart[same]) >= spacing
    assert len(set(lane.tolist())) > 10  # spread over the network, not bunched
    for _ in range(100):
        state = fleet.step(state)
    assert state.collisions.sum() == 0 and state.agents.v.max() > 5.0
    with pytest.raises(ValueError, match=r"spread_stations: \d+ of 5000 agents found no room 12.0 m"):
        crowd = Fleet(routes, np.arange(5000) % len(routes), car_params(5000), Controller(dt=0.1))
        crowd.spread_stations(spacing, rounds=20)


def _lane_change_in_front_of(routes):
    """A route with a lane change entering its target lane 200 m or more along it, and
    another route already on that lane there: ``(changer, stretch, other, its stretch)``."""
    for ri, r in enumerate(routes):
        for j, (lane, src) in enumerate(zip(r.lane, r.from_lane)):
            if not src or r.lane_offset[j] < 200:
                continue
            for rj, q in enumerate(routes):
                for m, (lane_q, src_q) in enumerate(zip(q.lane, q.from_lane or [""] * len(q.lane))):
                    end = q.stretch_start[m + 1] if m + 1 < len(q.lane) else q.path.length
                    at = q.stretch_start[m] + r.lane_offset[j] - q.lane_offset[m]
                    if rj != ri and lane_q == lane and not src_q and q.stretch_start[m] + 100 < at < end:
                        return ri, j, rj, m
    raise AssertionError("no such pair of routes")


def test_a_lane_change_waits_for_a_fast_car_on_the_target_lane():
    from dataclasses import replace

    from networks.data.make_networks import town

    net = RoadNetwork(town())
    routes = [RouteGeometry.from_route(build_route(net, e), net) for e in random_routes(net, 40, seed=2)]
    ri, j, rj, m = _lane_change_in_front_of(routes)
    changer, other = routes[ri], routes[rj]
    fleet = Fleet([changer, other], [0, 1], car_params(2), Controller(dt=0.1))
    # The changer is 25 m before its change at 11 m/s; a car at 13.9 m/s is 45 m behind the
    # entry on the target lane, beyond the fixed 35 m clearance: only its speed says "wait".
    entry = changer.lane_offset[j]
    behind = other.stretch_start[m] + entry - 45.0 - other.lane_offset[m]
    state = fleet.initial_state(station=np.array([changer.stretch_start[j] - 25.0, behind]), on_road=True)
    state = replace(state, agents=replace(state.agents, v=np.array([11.0, 13.9])))
    fast_car_past_entry = None
    for _ in range(120):
        state = fleet.step(state)
        if fast_car_past_entry is None and state.stretch[0] >= fleet.stretch_first[0] + j:
            on_lane = state.agents.nav.s[1] - other.stretch_start[m] + other.lane_offset[m]
            fast_car_past_entry = on_lane - entry
    assert state.collisions.sum() == 0
    assert fast_car_past_entry > 5.0  # it went in behind the fast car, not in front of it


@pytest.mark.parametrize("who", [1, 10], ids=["on the road", "waiting to depart"])
def test_an_agent_that_diverges_leaves_the_road_and_the_others_finish(grid, who):
    from dataclasses import replace

    n = 20
    fleet = signalled_fleet(grid, n, headway=3.0)
    state = fleet.initial_state()
    for _ in range(50):
        state = fleet.step(state)
    assert state.departed[who] == (who == 1) and not state.agents.arrived[who]
    x = state.agents.x.copy()
    x[who] = np.nan  # as a diverged plant or filter would leave it
    state = replace(state, agents=replace(state.agents, x=x))
    cols = fleet.run(400.0, state=state).columns
    assert cols["reason"][who] == "diverged" and not cols["completed"][who]
    others = np.arange(n) != who
    assert cols["completed"][others].all() and np.isfinite(cols["traversal_time_s"][others]).all()
