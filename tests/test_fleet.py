"""The fleet of independent agents: a batch of followers on fitted SUMO routes, metrics,
results, FCD, divergence (SUMO's traffic is tested in ``test_traffic.py``)."""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.fcd import sumo_angle, write_fcd
from fleet.fleet import Fleet, RouteGeometry
from fleet.vehicle import preset
from networks.routes import build_route, random_routes
from networks.sumo import RoadNetwork

GRID = Path(__file__).resolve().parents[1] / "networks" / "data" / "grid.net.xml"
R_CAR = preset("passenger").min_radius


@pytest.fixture(scope="module")
def grid():
    net = RoadNetwork(GRID)
    routes = [RouteGeometry.from_route(build_route(net, e)) for e in random_routes(net, 12, seed=4)]
    return net, routes


def car_params(n, **kw):
    """The passenger car at its own limits, gains for 5 % overshoot and a 3 s settling time."""
    car = preset("passenger")
    return AgentParams.designed(
        n, 0.05, 3.0, vehicle_preset=car, design_speed=car.vmax, scheduled=False, **kw
    )


def staggered_fleet(grid, n, headway):
    """``n`` cars on the grid's routes in turn, departing ``headway`` [s] apart."""
    _, routes = grid
    return Fleet(routes, np.arange(n) % len(routes), car_params(n), Controller(dt=0.1),
                 depart=np.arange(n) * headway)  # fmt: skip


def test_a_fleet_of_one_drives_exactly_like_the_single_agent(grid):
    _, routes = grid
    route = routes[0]
    fleet = Fleet([route], [0], car_params(1), Controller(dt=0.1))
    result = fleet.run(200.0, trace_agents=[0])
    batch = AgentBatch([route.path], [0], car_params(1), Controller(dt=0.1))
    _, trace = simulate(batch, batch.initial_state(), 200.0, trace_agents=[0])
    n = result.trace.x.shape[0]
    assert n == trace.x.shape[0] - 1  # the single-agent trace also holds the initial state
    assert np.max(np.abs(result.trace.x[:, 0] - trace.x[1:, 0])) <= 1e-12
    assert np.max(np.abs(result.trace.y[:, 0] - trace.y[1:, 0])) <= 1e-12
    assert result.columns["completed"][0]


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
    fleet = Fleet(routes[:3], [0, 1, 2], car_params(3), Controller(dt=0.1), depart=[0.0, 2.0, 4.0])
    result = fleet.run(60.0, trace_agents=[0, 1, 2])
    file = tmp_path / "fcd.xml"
    rows = write_fcd(file, result.trace, fleet)
    root = ET.parse(file).getroot()
    vehicles = root.findall("./timestep/vehicle")
    assert root.tag == "fcd-export" and len(vehicles) == rows > 0
    assert abs(sumo_angle(0.0) - 90.0) < 1e-12 and abs(sumo_angle(np.pi / 2)) < 1e-12
    # Every row on a normal lane is within a lane of that edge as SUMO's network draws it, at
    # SUMO's lane position.
    import sumolib

    net = sumolib.net.readNet(str(GRID), withInternal=True)
    checked = 0
    for v in vehicles:
        if v.get("lane").startswith(":"):
            continue
        xy = (float(v.get("x")), float(v.get("y")))
        # On its lane, or on a lane change to it: then on one of its edge's lanes.
        lanes = net.getLane(v.get("lane")).getEdge().getLanes()
        found = [lane.getClosestLanePosAndDist(xy) for lane in lanes]
        pos, dist = min(found, key=lambda pd: pd[1])
        assert dist < 0.5 * net.getLane(v.get("lane")).getWidth()  # within its lane
        assert abs(pos - float(v.get("pos"))) < 0.5
        checked += 1
    assert checked > rows // 2


@pytest.mark.parametrize("who", [1, 10], ids=["on the road", "waiting to depart"])
def test_an_agent_that_diverges_leaves_the_road_and_the_others_finish(grid, who):
    from dataclasses import replace

    n = 20
    fleet = staggered_fleet(grid, n, headway=3.0)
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
