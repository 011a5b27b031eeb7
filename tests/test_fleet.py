"""The fleet of independent agents: a batch of followers on fitted SUMO routes, metrics,
results, FCD, divergence (SUMO's traffic is tested in ``test_traffic.py``)."""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.fleet import Fleet, RouteGeometry
from fleet.traffic.fcd import sumo_angle, write_fcd
from fleet.traffic.lanes import RouteLanes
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
    rows = write_fcd(file, result.trace, RouteLanes(fleet.routes, fleet.stretch_first))
    root = ET.parse(file).getroot()
    vehicles = root.findall("./timestep/vehicle")
    assert root.tag == "fcd-export" and len(vehicles) == rows > 0
    assert abs(sumo_angle(0.0) - 90.0) < 1e-12 and abs(sumo_angle(np.pi / 2)) < 1e-12
    assert f"{sumo_angle(np.radians(90.0 - 359.996)):.2f}" == "0.00"  # not 360.00: SUMO's range is [0, 360)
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


# -- idle agents do no work (issue 23 item 1) ---------------------------------------------

CAR_GPS = dict(
    gps_sigma=1.0, gps_rate_hz=4.0, gps_latency_s=0.2, gps_dropout=0.1, encoder_sigma=np.inf,
    wheel_travel_sigma=0.002, slip_sigma=0.01, track=1.6, wheel_diameter=0.65, encoder_slots=96,
    gyro_rate_hz=10.0, seed=7,
)  # fmt: skip
RESULT_COLUMNS = ("depart_s", "arrival_s", "traversal_time_s", "max_cross_track_m", "rms_cross_track_m",
                  "p95_cross_track_m", "max_estimate_error_m", "distance_m")  # fmt: skip


def noisy_fleet(routes, route_of_agent, depart, agent_ids=None, localizer="default"):
    from fleet.sensors import SensorModel

    n = len(route_of_agent)
    return Fleet(routes, route_of_agent, car_params(n), Controller(dt=0.1), depart=depart,
                 sensors=SensorModel(**CAR_GPS), localizer=localizer, agent_ids=agent_ids)  # fmt: skip


@pytest.fixture(params=["always", "never"])
def active_set(request, monkeypatch):
    """The agents on the road step as a batch of their own always, or never (the whole
    batch steps and the idle rows are put back)."""
    import fleet.fleet as module

    monkeypatch.setattr(module, "ACTIVE_SET_SHARE", 1.0 if request.param == "always" else 0.0)
    return request.param


@pytest.mark.parametrize("localizer", ["default", "thesis"])
def test_an_agent_among_idle_ones_drives_exactly_as_it_would_alone(grid, active_set, localizer):
    """Each agent of a staggered fleet, with GPS, encoders, a gyro and its filter, does
    exactly what a fleet of it alone does with the same noise stream and departure:
    while it waits and after it arrives it does no work, and the others' changing
    number on the road never touches it."""
    _, routes = grid
    n, headway = 24, 4.0
    route_of_agent = np.arange(n) % len(routes)
    depart = np.arange(n) * headway
    cols = noisy_fleet(routes, route_of_agent, depart, localizer=localizer).run(150.0).columns
    # Some arrived while others still waited, and some were still on the road at the end.
    assert np.nanmin(cols["arrival_s"]) < depart.max() and (~cols["completed"]).sum() >= 2
    for j in (0, 7, 15, 23):
        alone = noisy_fleet(routes, [route_of_agent[j]], [depart[j]], agent_ids=[j], localizer=localizer)
        own = alone.run(150.0).columns
        for name in RESULT_COLUMNS:
            np.testing.assert_allclose(cols[name][j], own[name][0], rtol=1e-9, atol=1e-9, err_msg=name)
        assert cols["reason"][j] == own["reason"][0]


def test_an_agent_starts_afresh_when_it_departs_and_its_first_fix_comes_on_its_clock(grid, active_set):
    _, routes = grid
    fleet = noisy_fleet(routes, [0, 1], [0.0, 60.0])
    state = start = fleet.initial_state()
    start_p = start.agents.localizer.P.copy()
    phase = start.agents.sensors.next_fix[1]
    while not state.departed[1]:
        state = fleet.step(state)
    # Its filter ran while it waited in the whole batch, or not at all outside the pool:
    # it starts from its prior (0.1 m^2) either way. Had it run on through 240 fixes of its
    # 1 m receiver, its variance would be a few hundredths.
    assert start_p[1, 0, 0] == 0.1 and 0.05 < state.agents.localizer.P[1, 0, 0] <= 0.1 + 1e-3
    next_fix = state.agents.sensors.next_fix[1]
    assert state.agents.t < next_fix <= state.agents.t + 0.25 + 1e-9
    assert (next_fix - phase) * 4.0 == pytest.approx(round((next_fix - phase) * 4.0), abs=1e-6)


def test_every_per_agent_array_of_a_batch_is_taken_by_its_subset(grid):
    """A batch of some agents (:meth:`AgentBatch.subset`) holds each per-agent array of the
    whole batch at those agents' rows: none is left at the whole batch's length."""
    _, routes = grid
    n = 9
    whole = noisy_fleet(routes, np.arange(n) % len(routes), np.zeros(n)).batch
    idx = np.array([1, 4, 8])
    part = whole.subset(idx)

    SHARED = ("paths", "packed", "controller")  # the geometry and settings every subset shares

    def arrays(obj, prefix=""):
        for name, value in vars(obj).items():
            if isinstance(value, np.ndarray) and value.ndim and value.shape[0] == n:
                yield prefix + name, value
            elif hasattr(value, "__dict__") and not callable(value) and name not in SHARED:
                yield from arrays(value, f"{prefix}{name}.")

    found = dict(arrays(whole))
    expected = {"path_of_agent", "end_station", "params.vmax", "profiles.offset", "sensors.ids",
                "localizer.constants"}  # fmt: skip
    assert expected <= set(found)
    taken = dict(arrays(part))
    assert not taken  # nothing of the whole batch's length is left
    for name, value in found.items():
        obj = part
        for attr in name.split("."):
            obj = getattr(obj, attr)
        np.testing.assert_array_equal(obj, value[idx], err_msg=name)


def test_the_fcd_stream_writes_any_vehicle_id_and_sumos_two_decimals(tmp_path):
    from fleet.traffic.fcd import FcdStream

    out = FcdStream(tmp_path / "f.xml")
    ids = np.array(['bus "7"', "50%", "a&b", "veh0"], dtype=object)
    out.step(3.0, ids, [1.234, -0.001, 2.0, 3.0], [5.0, 6.0, 7.0, 8.0], [0.0, np.pi / 2, np.pi, -np.pi / 2],
             [1.0, 2.0, 3.0, 4.0])  # fmt: skip
    out.step(3.1, ids[:0], [], [], [], [])  # a step with no vehicle on the road
    out.close()
    steps = ET.parse(tmp_path / "f.xml").getroot().findall("timestep")
    rows = steps[0].findall("vehicle")
    assert [r.get("id") for r in rows] == list(ids) and steps[1].findall("vehicle") == []
    assert [r.get("x") for r in rows] == ["1.23", "-0.00", "2.00", "3.00"]
    assert [r.get("angle") for r in rows] == ["90.00", "0.00", "270.00", "180.00"]


def test_some_agents_start_as_they_would_with_the_whole_batch(grid):
    """``initial_state(agents=...)`` (what a departure starts from) is those agents' rows
    of the whole batch's initial state: pose, sensors' draws and filter."""
    from fleet import rows

    _, routes = grid
    n = 12
    batch = noisy_fleet(routes, np.arange(n) % len(routes), np.zeros(n)).batch
    station = np.linspace(0.0, 60.0, n)
    idx = np.array([0, 5, 11])
    whole = rows.take(batch.initial_state(station=station), idx, n)
    part = batch.initial_state(station=station[idx], agents=idx)

    def leaves(value, prefix="state"):
        if isinstance(value, np.ndarray):
            yield prefix, value
        elif hasattr(value, "__dataclass_fields__"):
            for name in value.__dataclass_fields__:
                yield from leaves(getattr(value, name), f"{prefix}.{name}")

    pairs = list(zip(leaves(whole), leaves(part)))
    assert len(pairs) > 20 and any("gyro_bias" in name for (name, _), _ in pairs)
    for (name, a), (_, b) in pairs:
        np.testing.assert_array_equal(a, b, err_msg=name)


def test_the_compiled_lane_positions_and_stretches_are_the_plain_ones(grid):
    """SUMO's lane positions of path stations (:meth:`RouteLanes.lane_position`, one compiled
    pass) are :meth:`RouteLanes.lane_position_plain`'s on every stretch of the grid's routes,
    before, within and past each stretch's samples, on the lane and running on; and each
    station's stretch is the one a forward walk finds."""
    _, routes = grid
    fleet = Fleet(routes, np.arange(len(routes)), car_params(len(routes)), Controller(dt=0.1))
    lanes = RouteLanes(fleet.routes, fleet.stretch_first)
    rng = np.random.default_rng(9)
    k = rng.integers(0, fleet.stretch_start.size, 5000)
    length = fleet.stretch_end[k] - fleet.stretch_start[k]
    s = fleet.stretch_start[k] + rng.uniform(-0.3, 1.3, k.size) * length
    for on_lane in (False, True):
        compiled, plain = lanes.lane_position(k, s, on_lane), lanes.lane_position_plain(k, s, on_lane)
        np.testing.assert_allclose(compiled, plain, rtol=1e-12, atol=1e-9)
    route = rng.integers(0, len(routes), 5000)
    start = fleet.stretch_first[route]
    station = rng.uniform(0.0, 1.0, route.size) * np.array([r.path.length for r in routes])[route]
    walked = start.copy()
    last = fleet.stretch_last[route]
    while ((walked < last) & (station >= fleet.stretch_end[walked])).any():
        walked += (walked < last) & (station >= fleet.stretch_end[walked])
    found = fleet.locate_stretch(start, station, route)
    assert np.array_equal(found, walked) and (found > start).sum() > 1000
