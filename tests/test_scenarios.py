"""Real city scenarios loaded as SUMO loads them: a TAPAS trip file whose vType lives in
its own route file is routed by SUMO's router, a bus is an agent with the bus preset, the
presets' bodies are SUMO's vClass defaults, and speed factors are drawn as SUMO draws them."""

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from experiments.config import resco_home
from experiments.point_fleet import route_set
from experiments.run_spec import RouteSource
from fleet.vehicle import PRESETS, preset, preset_for_vclass
from networks.route_files import DEFAULT_SPEED_DEV, Demand, speed_factor

PASSENGER = preset("passenger")


def scenario_key(name: str, max_time_s: float, dt: float = 1.0, home=None) -> RouteSource:
    """A scenario's routes; SUMO's insertion routes come from a run at step ``dt`` (1 s
    here, ten times cheaper than the runs' 0.1 s, where a test needs no other)."""
    from networks.scenario import read_sumocfg

    cfg = read_sumocfg((resco_home() if home is None else home) / name)
    return RouteSource(network=cfg.net_file, scenario=cfg, agent_seed=1, max_time_s=max_time_s, dt=dt)


def sumo_at_insertion(run, until_s: float) -> dict:
    """Each vehicle's vType, route and lane as SUMO inserts it: SUMO alone in libsumo (a
    child process), with ``run``'s options, stepped until ``until_s``: ``id -> [vtype,
    edges, lane index]``."""
    import subprocess
    import sys

    script = (
        "import json, sys, libsumo as s\n"
        "s.start(sys.argv[2:])\n"
        "seen = {}\n"
        "while s.simulation.getTime() < float(sys.argv[1]) - 1e-6:\n"
        "    s.simulationStep()\n"
        "    for v in s.simulation.getDepartedIDList():\n"
        "        seen[v] = [s.vehicle.getTypeID(v), list(s.vehicle.getRoute(v)), s.vehicle.getLaneIndex(v)]\n"
        "print(json.dumps(seen))\n"
    )
    args = [sys.executable, "-c", script, str(until_s), *run.arguments(), "--ignore-route-errors", "true"]
    return json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout)


def test_a_tapas_trip_file_with_its_own_vtype_is_routed_by_sumo_with_nothing_skipped():
    """cologne1's 2,015 trips use vType ``pkw``, defined in their own route file: the router
    pathfleet started knew only the network and skipped every trip ('The vehicle type
    'pkw' is not known'). SUMO alone routes them all."""
    routes = route_set(scenario_key("cologne1/cologne1.sumocfg", 600.0), PASSENGER, "g2", True)
    assert routes.skipped == []
    assert len(routes.demands) > 250  # the trips of the first 10 minutes
    assert all(d.vtype == "pkw" for d in routes.demands)
    agents = routes.route_of_demand >= 0
    assert agents.mean() > 0.9, routes.sumo_driven[:3]
    assert all(why for _, why in routes.sumo_driven)  # each one left to SUMO says why


def test_buses_drive_as_agents_with_the_bus_preset():
    routes = route_set(scenario_key("ingolstadt1/ingolstadt1.sumocfg", 900.0), PASSENGER, "g2", True)
    kinds = {d.vclass for d in routes.demands}
    assert {"passenger", "bus"} <= kinds
    bus_routes = {routes.presets[r].name for d, r in zip(routes.demands, routes.route_of_demand)
                  if d.vclass == "bus" and r >= 0}  # fmt: skip
    assert bus_routes == {"bus"}


def test_each_vclass_becomes_its_preset_or_stays_sumos():
    assert [preset_for_vclass(c).name for c in ("passenger", "bus", "truck", "delivery")] == [
        "passenger", "bus", "truck", "delivery"]  # fmt: skip
    assert preset_for_vclass("passenger", preset("rc10t3")).name == "rc10t3"  # the experiment's own vehicle
    assert all(preset_for_vclass(c) is None for c in ("bicycle", "pedestrian", "rail", "emergency", "tram"))


@pytest.fixture(scope="module")
def sumo_types(tmp_path_factory):
    """SUMO's own defaults for a vType that gives only its vClass, and its speed-factor draws
    for 2,000 vehicles of each."""
    import libsumo

    work = tmp_path_factory.mktemp("vclass")
    classes = ("passenger", "bus", "truck", "delivery")
    types = "".join(f'<vType id="{c}" vClass="{c}"/>' for c in classes)
    (work / "t.add.xml").write_text(f"<additional>{types}</additional>")
    net = str(resco_home().parent / "2x2grid" / "2x2.net.xml")
    libsumo.start(["sumo", "-n", net, "-a", str(work / "t.add.xml"), "--no-step-log", "true", "--seed", "5"])
    try:
        edge = libsumo.edge.getIDList()[0]
        libsumo.route.add("r", [edge])
        found = {}
        for c in classes:
            vt = libsumo.vehicletype
            factors = []
            for k in range(2000):
                libsumo.vehicle.add(f"{c}{k}", "r", typeID=c, depart="now")
                factors.append(libsumo.vehicle.getSpeedFactor(f"{c}{k}"))
            found[c] = dict(length=vt.getLength(c), width=vt.getWidth(c), accel=vt.getAccel(c),
                            dev=vt.getSpeedDeviation(c), factors=np.array(factors))  # fmt: skip
    finally:
        libsumo.close()
    return found


@pytest.mark.parametrize("vclass", ["passenger", "bus", "truck", "delivery"])
def test_presets_have_sumos_body_and_acceleration_for_their_class(sumo_types, vclass):
    car, sumo = PRESETS[vclass], sumo_types[vclass]
    assert (car.length, car.width) == pytest.approx((sumo["length"], sumo["width"]))
    if vclass != "passenger":  # the car keeps the thesis study's 3 m/s^2 (SUMO: 2.6)
        assert car.amaxlon == pytest.approx(sumo["accel"])
    assert car.min_radius < 12.0  # every preset turns within a city junction


@pytest.mark.parametrize("vclass", ["passenger", "bus", "truck", "delivery"])
def test_speed_factors_are_drawn_as_sumo_draws_them(sumo_types, vclass):
    sumo = sumo_types[vclass]
    assert DEFAULT_SPEED_DEV.get(vclass, 0.1) == pytest.approx(sumo["dev"])
    ours = np.array([speed_factor(Demand(f"v{k}", 0.0, vclass, (), {}, vclass), {}, 7) for k in range(2000)])
    # Same mean and spread as SUMO's own draws, to their sampling error (2,000 each) and
    # the 0.01 rounding.
    assert ours.mean() == pytest.approx(sumo["factors"].mean(), abs=0.01)
    assert ours.std() == pytest.approx(sumo["factors"].std(), abs=0.01)
    own = Demand("x", 0.0, vclass, (), {"speedFactor": "1.234"}, vclass)  # a vehicle's own factor wins
    assert json.dumps(speed_factor(own, {}, 7)) == "1.23"


def test_in_a_real_city_every_agents_path_stays_on_its_own_lanes_and_turnarounds_are_sumos():
    """An independent check of every agent's fit on cologne8 (shapely's Hausdorff distance
    between the path and its lanes' centre lines as sumolib reads them) within 5 m: the 2 m
    junction allowance, plus a corner's unavoidable cut (under 3 m at the car's turning
    circle), plus the check's 0.5 m slack. Unchecked, fits here strayed 4 to 600 m (median
    88 m) from their lanes, cutting out turnarounds' legs. And the vehicles whose
    routes turn around, which a car cannot do within its lanes, are SUMO's, saying so."""
    import shapely
    import sumolib

    routes = route_set(scenario_key("cologne8/cologne8.sumocfg", 900.0), PASSENGER, "g2", True)
    net = sumolib.net.readNet(routes.net_file, withInternal=True)
    worst = 0.0
    for geometry in routes.geometries:
        s = np.linspace(0.0, geometry.path.length, int(geometry.path.length) + 2)
        x, y = geometry.path.position(s)
        path = shapely.LineString(np.column_stack([x, y]))
        ids = dict.fromkeys(lane for lane in (*geometry.lane, *geometry.from_lane) if lane)  # a change: both
        lanes = shapely.MultiLineString([net.getLane(lane).getShape() for lane in ids])
        worst = max(worst, shapely.hausdorff_distance(path, lanes))
    assert worst <= 5.0, worst
    turning = [why for _, why in routes.sumo_driven if why.startswith(("the U-turn", "a turnaround after"))]
    assert len(turning) >= 0.8 * len(routes.sumo_driven) > 0
    assert len(routes.sumo_driven) <= 0.2 * len(routes.demands)


def test_sumo_collisions_and_overlaps_count_episodes_not_steps():
    from types import SimpleNamespace

    from fleet.traffic.contacts import SumoCollisions

    hit = [SimpleNamespace(collider="a", victim="b")]
    counted = SumoCollisions()
    for step in [hit] * 251 + [[]] + [hit] + [[SimpleNamespace(collider="b", victim="a")]]:
        counted.add(step)
    assert (counted.episodes, len(counted.pairs), counted.steps) == (2, 1, 253)


def test_a_trip_drives_the_route_sumo_gave_it_at_insertion(tmp_path, monkeypatch):
    """SUMO routes a trip when it inserts it, with the travel times of the traffic then on
    the road, not free-flow ones: Ingolstadt's free-flow routes (``findRoute``) differed
    for 17 % of its trips, and SUMO alone on them arrived 683 vehicles where it arrives
    720 on its own demand. Checked against SUMO itself: the same demand, options and seed
    in libsumo here, each vehicle's route read as it departs. The routes are cached: a
    second build runs no SUMO, and an edited demand routes again."""

    import experiments.point_fleet as point_fleet
    from fleet.traffic.sumo import SumoRun
    from networks.scenario import read_sumocfg, sumo_router

    monkeypatch.setenv("PATHFLEET_CACHE", str(tmp_path / "cache"))
    cfg = read_sumocfg(resco_home() / "ingolstadt21/ingolstadt21.sumocfg")
    key = scenario_key("ingolstadt21/ingolstadt21.sumocfg", 150.0, dt=0.1)
    point_fleet.route_set.cache_clear()
    demands = {d.id: d.edges for d in route_set(key, PASSENGER, "g2", True).demands}
    run = SumoRun(cfg.net_file, ",".join(map(str, cfg.route_files)), begin=cfg.begin, end=cfg.begin + 151.0,
                  dt=0.1, seed=1)  # fmt: skip
    sumo = {v: edges for v, (_, edges, _) in sumo_at_insertion(run, cfg.begin + 151.0).items()}
    assert len(sumo) > 100
    assert all(demands[v] == tuple(edges) for v, edges in sumo.items())
    with sumo_router(cfg.net_file, [], cfg.route_files) as free_flow:  # what trips took before
        types = {d.id: d.vtype for d in route_set(key, PASSENGER, "g2", True).demands}
        free = {v: free_flow(edges[0], edges[-1], types[v]) for v, edges in sumo.items()}
    assert sum(free[v] != tuple(edges) for v, edges in sumo.items()) > 0  # free-flow routes would fail

    def no_sumo(*_, **__):
        raise AssertionError("the cached routes were not used")

    monkeypatch.setattr("experiments.point_fleet.insertion_routes", no_sumo)
    point_fleet.route_set.cache_clear()
    assert {d.id: d.edges for d in route_set(key, PASSENGER, "g2", True).demands} == demands
    calls = []
    monkeypatch.setattr("experiments.point_fleet.insertion_routes", lambda *a, **k: calls.append(a) or {})
    edited = tmp_path / "edited.rou.xml"
    edited.write_text(cfg.route_files[0].read_text().replace("57600.30", "57600.40"))
    point_fleet.insertion_routes_cached(cfg.net_file, [edited], [], cfg.begin, cfg.begin + 151.0, 0.1, 1)
    assert len(calls) == 1  # an edited file is routed again
    for file in (tmp_path / "cache" / "insertion-routes").glob("*.json"):  # entries of another shape
        file.write_text(json.dumps({"v": ["pkw", ["e1", "e2"]]}))  # (an older version's: no lane)
    point_fleet.insertion_routes_cached(cfg.net_file, [edited], [], cfg.begin, cfg.begin + 151.0, 0.1, 1)
    assert len(calls) == 2  # are routed again, not read
    point_fleet.route_set.cache_clear()


def test_a_vehicle_of_a_vtype_distribution_is_the_member_sumo_drew_for_it():
    """``fkk_in``'s flows draw their vType from a distribution that holds bicycles: a route
    SUMO gave a bicycle at insertion takes lanes a car may not, and with pathfleet's own
    draw SUMO refused the coupled run ('has no valid route'). Each vehicle SUMO alone
    inserts is the member SUMO drew for it, with the route it got, checked against libsumo
    with the same options and seed."""

    import sumo

    from fleet.traffic.sumo import SumoRun
    from networks.scenario import read_sumocfg

    sumocfg = Path(sumo.SUMO_HOME) / "tools" / "game" / "fkk_in.sumocfg"
    source = scenario_key(sumocfg.name, 300.0, home=sumocfg.parent)
    demands = {d.id: d for d in route_set(source, PASSENGER, "g2", True).demands}
    cfg = read_sumocfg(sumocfg)  # its window: [0, 180] s
    run = SumoRun(cfg.net_file, ",".join(map(str, cfg.route_files)), [*cfg.additional_files], begin=cfg.begin,
                  end=cfg.end + 1.0, dt=1.0, seed=1)  # fmt: skip
    seen = sumo_at_insertion(run, cfg.end)  # those departing within the window
    assert len(seen) > 50 and len({vtype for vtype, *_ in seen.values()}) >= 3  # bicycles, buses, cars, ...
    assert all(demands[v].vtype == vtype for v, (vtype, *_) in seen.items())
    assert all(demands[v].edges == tuple(edges) for v, (_, edges, _) in seen.items())


def test_an_agent_starts_on_the_lane_sumo_alone_inserts_its_vehicle_on():
    """SUMO 1.29 inserts a vehicle with no ``departLane`` by ``best_prob``: of the lanes
    that go on furthest along its route, the one with the most room. Each agent's path now
    starts on the lane SUMO alone inserted its vehicle on, read here from SUMO itself.
    Before, every agent started on the rightmost of its cheapest lanes. On cologne3 that
    put every straight-on agent of ``319261593#12`` in the right-turn queue, which SUMO
    alone's drivers share over both lanes: 1.213 times SUMO alone's time, 1.177 now (one draw)."""
    from fleet.traffic.sumo import SumoRun

    key = scenario_key("cologne3/cologne3.sumocfg", 300.0)
    routes = route_set(key, PASSENGER, "g2", True)
    cfg = key.scenario
    run = SumoRun(cfg.net_file, ",".join(map(str, cfg.route_files)), begin=cfg.begin, end=cfg.begin + 301.0,
                  dt=key.dt, seed=key.agent_seed)  # the options pathfleet reads its insertions with
    sumo = {v: lane for v, (_, _, lane) in sumo_at_insertion(run, cfg.begin + 300.0).items()}
    from networks.sumo import RoadNetwork

    net = RoadNetwork(cfg.net_file, allow_turnarounds=True)
    starts, sumos = [], []
    for d, r in zip(routes.demands, routes.route_of_demand):
        if r >= 0 and d.id in sumo and len(net.edge(d.edges[0]).getLanes()) > 1:
            starts.append(int(routes.geometries[r].lane[0].rsplit("_", 1)[1]))
            sumos.append(sumo[d.id])
    starts, sumos = np.array(starts), np.array(sumos)
    assert starts.size > 100
    assert (sumos > 0).mean() > 0.2  # SUMO does not start them all on the rightmost lane ...
    assert (starts == sumos).mean() > 0.95  # ... and the agents start where SUMO does


def test_a_change_across_two_lanes_is_one_s_curve_per_lane_as_sumo_makes_it():
    """SUMO changes one lane per manoeuvre. In Ingolstadt, routes that enter a four-lane
    edge on lane 1 and leave it on lane 3 were one S-curve across both lanes: SUMO's
    vehicle made the first change, found no gap for the second behind a queue, and stayed
    a lane short while the agent drove on through the queue (3.2 m from its vehicle, 26
    overlap events in the first 150 s). Each lane crossed is now its own stretch, from one
    lane to its neighbour on the same edge, so the agent waits before each."""
    routes = route_set(scenario_key("ingolstadt21/ingolstadt21.sumocfg", 150.0), PASSENGER, "g2", True)
    crossed, multi = [], 0
    for geometry in routes.geometries:
        changes = [(lane, left) for lane, left in zip(geometry.lane, geometry.from_lane) if left]
        for (lane, left), (_, nxt) in zip(changes, changes[1:] + [("", "")]):
            edge, index = lane.rsplit("_", 1)
            left_edge, left_index = left.rsplit("_", 1)
            assert edge == left_edge
            crossed.append(abs(int(index) - int(left_index)))
            multi += nxt == lane  # the next change leaves the lane this one entered
    assert crossed and set(crossed) == {1}
    assert multi > 0  # the city has routes that cross two lanes at once


def test_sumo_itself_takes_every_link_the_path_takes(tmp_path):
    """Where a lane has two links to the next edge, SUMO's vehicle takes the one its
    bestLanes prefer (the longest continuation within its look-ahead, then the rightmost),
    whatever the path took: in Ingolstadt the path took the other and the agent drove a
    lane away from its vehicle. SUMO alone, with its own lane changes off, drives each
    fitted route from the path's first lane: every lane it is on before the path's first
    lane change is one of the path's. The routes include trip ``h3204c1:3``, whose lane
    drop lies 450 m on, just within SUMO's look-ahead: with the look-ahead's headway left
    out (400 m) the path took the other link at ``gneJ136``."""
    import subprocess
    import sys
    from types import SimpleNamespace

    from networks.sumo import RoadNetwork

    routes = route_set(scenario_key("ingolstadt21/ingolstadt21.sumocfg", 150.0), PASSENGER, "g2", True)
    trip = ["124812856#0", "124812856#1", "201956821#0", "201956821#1.68", "201963537#1", "104010475#0",
            "104012170", "-32124745", "-32124743", "-32124744", "-201089423#2", "22716549#0", "24634509#0",
            "24634509#1"]  # fmt: skip
    stretches = RoadNetwork(routes.net_file).route_polyline(trip).stretches
    planned = SimpleNamespace(
        edges=trip, lane=[s.lane for s in stretches], from_lane=[s.from_lane for s in stretches]
    )
    geometries = [*routes.geometries, planned]
    assert len(geometries) > 60
    vehicles = "".join(
        f'<vehicle id="v{n}" type="straight" depart="{2 * n}" departLane="{g.lane[0].rsplit("_", 1)[1]}">'
        f'<route edges="{" ".join(g.edges)}"/></vehicle>'
        for n, g in enumerate(geometries)
    )  # fmt: skip
    no_changes = 'lcStrategic="-1" lcCooperative="0" lcSpeedGain="0" lcKeepRight="0"'
    (tmp_path / "r.rou.xml").write_text(
        f'<routes><vType id="straight" vClass="passenger" {no_changes}/>{vehicles}</routes>'
    )
    fcd = tmp_path / "fcd.xml"
    sumo = str(Path(sys.executable).parent / "sumo")
    args = ["-n", routes.net_file, "-r", str(tmp_path / "r.rou.xml"), "--fcd-output", str(fcd)]
    args += ["--time-to-teleport", "-1", "--end", "1200", "--no-step-log", "true", "--no-warnings", "true"]
    args += ["--step-method.ballistic", "true"]  # as the coupled runs (its look-ahead depends on it)
    subprocess.run([sumo, *args], check=True, capture_output=True)
    visited = {}  # each vehicle's lanes, in the order it drove them
    for vehicle in ET.parse(fcd).getroot().iter("vehicle"):
        lanes = visited.setdefault(vehicle.get("id"), [])
        if not lanes or lanes[-1] != vehicle.get("lane"):
            lanes.append(vehicle.get("lane"))
    assert len(visited) > 0.9 * len(geometries)
    strays = {}
    for vid, lanes in visited.items():
        g = geometries[int(vid[1:])]
        change = next((k for k, lane in enumerate(g.from_lane) if lane), len(g.lane))
        before = set(g.lane[:change])  # the path's lanes up to its first lane change
        edge = g.lane[change].rsplit("_", 1)[0] if change < len(g.lane) else None
        for lane in lanes:
            if lane not in before:
                strays[vid] = lane
            if lane.rsplit("_", 1)[0] == edge or lane not in before:
                break  # SUMO's vehicle makes no change of its own: compare no further
    with_changes = sum(any(g.from_lane) for g in geometries)
    assert with_changes > 20
    assert not strays, f"{len(strays)} of {len(visited)}: {list(strays.items())[:3]}"


@pytest.fixture(scope="module")
def cologne8_by_grade(tmp_path_factory):
    """cologne8's first five minutes (TAPAS demand, 146 vehicles), every vehicle an agent,
    coupled and SUMO alone on the same route file and options, per localization grade."""
    from experiments.traffic_validation import MATCHED_POINT, experiment, run_case

    agents = experiment("cologne8_5min").agents
    return {
        grade: run_case("cologne8_5min", tmp_path_factory.mktemp(grade),
                        {**MATCHED_POINT, "agents": agents, "localization": grade})
        for grade in ("truth", "rtk", "gps1m4hz")
    }  # fmt: skip


def test_in_a_real_city_the_coupled_fleet_drives_like_sumo_alone(cologne8_by_grade):
    """Issue 21's criteria with perfect localization, against SUMO alone: overlap events per
    1,000 vehicles at most SUMO alone's plus 1, SUMO's distinct collisions at most its own
    alone, per-vehicle travel time 0.9-1.2 times SUMO's, each agent within 1 m of its SUMO
    vehicle at the 99th percentile, and 97 % of SUMO alone's arrivals."""
    truth = cologne8_by_grade["truth"]
    assert truth["overlaps_per_1000_coupled"] <= truth["overlaps_per_1000_sumo"] + 1.0, truth
    assert truth["sumo_collisions_coupled"] <= truth["sumo_collisions_sumo"], truth
    assert 0.9 <= truth["time_ratio"] <= 1.2, truth
    assert truth["separation_p99_m"] <= 1.0, truth
    assert truth["arrived_coupled"] >= 0.97 * truth["arrived_sumo"], truth
    assert truth["resyncs"] == 0 and truth["teleports_coupled"] <= truth["teleports_sumo"], truth


def test_in_a_real_city_overlaps_measure_the_localization(cologne8_by_grade):
    """RTK at most SUMO alone's overlaps plus 2 per 1,000; 1 m GPS more than RTK."""
    rtk, gps = cologne8_by_grade["rtk"], cologne8_by_grade["gps1m4hz"]
    assert rtk["overlaps_per_1000_coupled"] <= rtk["overlaps_per_1000_sumo"] + 2.0, rtk
    assert gps["overlaps_per_1000_coupled"] > rtk["overlaps_per_1000_coupled"], (gps, rtk)


def test_junctions_drawn_in_short_chords_leave_room_for_ramps():
    """SUMO draws an internal lane in many short chords. A curve per chord left no room for
    the clothoids, and the profile slowed each short ramp to what the steering rate
    allows: through Ingolstadt's left turn onto ``-164051413`` the car crawled at 0.6 m/s
    where SUMO's lane speed is 10.1 m/s (netconvert's, for 5.5 m/s^2), the left-turn queue
    grew and the city arrived 83 % of SUMO alone's vehicles. The junction's polyline is now
    redrawn with fewer vertices first; every fit still passes its own lanes' check."""
    from fleet.speed import Limits, SpeedProfile
    from networks.routes import build_route, lane_check
    from networks.sumo import RoadNetwork

    routes = route_set(scenario_key("ingolstadt21/ingolstadt21.sumocfg", 150.0), PASSENGER, "g2", True)
    net = RoadNetwork(routes.net_file, allow_turnarounds=True)
    car = PRESETS["passenger"]
    limits = Limits(vmax=13.9, amaxlat=5.5, amaxlon=2.6, v_end=13.9, steer_rate=car.max_steer_rate,
                    wheelbase=car.wheelbase)  # fmt: skip
    driven = sorted({d.edges for d, r in zip(routes.demands, routes.route_of_demand) if r >= 0})[:80]
    crawls = 0
    for edges in driven:
        fitted = build_route(net, list(edges), car, junction_tol=1.0)
        assert lane_check(fitted) is None
        speed = SpeedProfile(fitted.path, limits).speed(np.arange(10.0, fitted.path.length - 10.0, 0.5))
        crawls += bool((speed < 2.0).any())
    assert crawls <= 0.15 * len(driven), f"{crawls} of {len(driven)} routes crawl below 2 m/s"
    turn = ["201956821#1.68", "201963537#1", "-164051413", "-653473569#5"]
    fitted = build_route(net, turn, car, junction_tol=1.0)
    internal = [s for s in fitted.stretches if s.lane.startswith(":")]
    stations = np.linspace(internal[0].start, internal[-1].end, 200)
    lane_speed = min(net.net.getLane(s.lane).getSpeed() for s in internal)
    assert SpeedProfile(fitted.path, limits).speed(stations).min() >= 0.5 * lane_speed


def test_a_lane_change_is_planned_on_the_edge_where_sumos_own_driver_makes_it(tmp_path):
    """Of lane plans with equally few changes, the path changes on the first edge with room
    for it, as SUMO's drivers change when their lane plan says. This Ingolstadt route
    needs lane 2 of ``201201950#4``; put off to that last edge, the agents stopped at the
    back of its turning queue to change and blocked the lane behind them (arrivals 0.961
    of SUMO alone's in the soak, 0.994 changing early). SUMO's own car, alone on the road
    from lane 1, changes on ``201201950#0``."""
    import subprocess
    import sys

    from networks.sumo import RoadNetwork

    net_file = resco_home() / "ingolstadt21" / "ingolstadt21.net.xml"
    edges = ["315392062#0", "201238718#0", "201238718#1", "201201950#0", "201201950#1", "201201950#2",
             "201201950#3", "201201950#4", "272042145"]  # fmt: skip
    arrive, leave, _ = RoadNetwork(net_file, allow_turnarounds=True).plan_lanes(edges)
    planned = [edges[i] for i in range(len(edges)) if arrive[i] != leave[i]]
    (tmp_path / "r.rou.xml").write_text(
        f'<routes><vehicle id="v" depart="0" departLane="{arrive[0]}"><route edges="{" ".join(edges)}"/>'
        "</vehicle></routes>"
    )
    changes = tmp_path / "lanechanges.xml"
    args = ["-n", str(net_file), "-r", str(tmp_path / "r.rou.xml"), "--lanechange-output", str(changes)]
    args += ["--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true"]
    subprocess.run([str(Path(sys.executable).parent / "sumo"), *args], check=True, capture_output=True)
    sumos = [c.get("from").rsplit("_", 1)[0] for c in ET.parse(changes).getroot().iter("change")]
    assert planned == sumos == ["201201950#0"]


def test_route_distances_count_each_edge_at_its_length_as_sumos_odometer_does(tmp_path):
    """SUMO's vehicle keeps its lane position through a lane change, so its odometer
    counts each edge at the length all its lanes share, whichever lanes it drove. Lane 4 of
    Ingolstadt's curved ``137133006#0`` is drawn 102.1 m long, lane 3 102.7 m, for the edge's
    103.34 m: a path that changes between them must still be at SUMO's distance where the
    next edge begins (before, it ran 1.1 m ahead from there to the route's end, and the
    feedback held each such agent 1.1 m behind its vehicle). Checked against SUMO's own
    odometer: its FCD ``distance`` less ``pos`` on each lane of the same route."""
    import subprocess
    import sys

    from fleet.fleet import RouteGeometry
    from fleet.traffic.lanes import RouteLanes
    from networks.routes import build_route
    from networks.sumo import RoadNetwork

    net_file = resco_home() / "ingolstadt21" / "ingolstadt21.net.xml"
    net = RoadNetwork(net_file, allow_turnarounds=True)
    edges = ["-170018165#1", "-170018165#0", "137133006#0", "137133006#1", "201238730"]
    route = build_route(net, edges, PASSENGER, junction_tol=1.0)
    assert any(st.from_lane.startswith("137133006#0_") for st in route.stretches)  # the change is there
    lanes = RouteLanes([RouteGeometry.from_route(route)], np.array([0]))
    edge_of = [st.lane.rsplit("_", 1)[0] for st in route.stretches]
    firsts = [j for j in range(len(edge_of)) if j == 0 or edge_of[j] != edge_of[j - 1]]
    ours = lanes.route_distance(np.array(firsts), np.array([route.stretches[j].start for j in firsts]))
    lengths = [net.net.getLane(route.stretches[j].lane).getLength() for j in firsts]
    np.testing.assert_allclose(ours, np.concatenate([[0.0], np.cumsum(lengths[:-1])]), atol=1e-6)

    (tmp_path / "r.rou.xml").write_text(
        f'<routes><vehicle id="v" depart="0" departLane="{route.stretches[0].lane.rsplit("_", 1)[1]}">'
        f'<route edges="{" ".join(edges)}"/></vehicle></routes>'
    )
    script = (  # SUMO's odometer less its lane position where its vehicle's front is on each edge
        "import json, sys, libsumo as s\n"
        "s.start(sys.argv[1:])\n"
        "entered = {}\n"
        "while s.simulation.getMinExpectedNumber() > 0:\n"
        "    s.simulationStep()\n"
        "    if 'v' in s.vehicle.getIDList():\n"
        "        edge = s.vehicle.getLaneID('v').rsplit('_', 1)[0]\n"
        "        entered.setdefault(edge, s.vehicle.getDistance('v') - s.vehicle.getLanePosition('v'))\n"
        "s.close()\n"
        "print(json.dumps(entered))\n"
    )
    args = ["sumo", "-n", str(net_file), "-r", str(tmp_path / "r.rou.xml"), "--step-length", "0.1",
            "--no-step-log", "true", "--no-warnings", "true"]  # fmt: skip
    done = subprocess.run([sys.executable, "-c", script, *args], check=True, capture_output=True, text=True)
    entered = json.loads(done.stdout.splitlines()[-1])
    sumo = np.array([entered[edge_of[j]] for j in firsts[1:]])
    np.testing.assert_allclose(np.diff(ours[1:]), np.diff(sumo), atol=0.01)  # SUMO counts from insertion
