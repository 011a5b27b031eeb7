"""SUMO as the traffic: the co-simulation against SUMO alone on matched scenarios, body
overlaps against shapely, a SUMO scenario with background vehicles and SUMO's outputs."""

import functools
import gzip
import json
import math
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import shapely
from pathfleet_cli import pathfleet

from experiments.runner import row_files
from experiments.traffic_validation import run_case
from fleet.traffic.bodies import centres, overlap_depths, overlapping_pairs
from fleet.traffic.lane_changes import SWAP_REACH, swap_ahead


@functools.cache
def validated(case: str) -> dict:
    """One case of the validation, run once per test session."""
    with tempfile.TemporaryDirectory() as tmp:
        return run_case(case, Path(tmp))


@pytest.mark.parametrize("case", ["grid", "grid_priority", "grid_rbl", "corridor"])
def test_the_coupled_fleet_drives_like_sumo_alone(case):
    """Issue 11's numbers, every vehicle an agent with exact localization, against SUMO alone
    on the same route file and options: the signalled grid, the priority-road grid, the
    right-before-left grid (1.32 times SUMO alone's time while lane changes were put off to
    each route's last edge), and SUMO's own ``corridor`` scenario (whose insertions SUMO
    teleports in both runs)."""
    row = validated(case)
    assert 0.9 <= row["time_ratio"] <= 1.2, row
    assert row["arrived_coupled"] >= row["arrived_sumo"], row
    if row["teleports_sumo"] == 0:
        assert row["teleports_coupled"] == 0 and row["arrived_sumo"] == row["vehicles"], row
    assert row["overlaps_per_1000_coupled"] <= row["overlaps_per_1000_sumo"] + 1.0, row


def test_two_agents_waiting_for_each_others_lane_do_not_wait_for_ever():
    """``grid``'s gridlock: agents 129 and 180 stood side by side at their changes' start
    on ``B0B1``, each wanting the other's lane, for 300 s. Of such a pair, the one changing
    from the lane with the lower number drives on; one waiting for a gap that is not the
    other's, or still moving, waits."""
    lane_now = np.array([3, 7, 3, 5, 7])  # lanes as indices into the lane tables
    target = np.array([7, 3, 5, 9, 3])
    to_start = np.array([0.2, 0.4, 0.1, 0.0, 0.3])
    v = np.zeros(5)
    # 3 -> 7 and 7 -> 3 wait on each other: the 3 -> 7s drive on; 3 -> 5 and 5 -> 9 wait on no one.
    assert swap_ahead(lane_now, target, to_start, v).tolist() == [True, False, False, False, False]
    pair = [0, 1]
    assert swap_ahead(lane_now[pair], target[pair], to_start[pair], v[pair]).tolist() == [True, False]
    # not standing at the start yet, or still moving: no one is stuck
    assert not swap_ahead(lane_now[pair], target[pair], to_start[pair] + 2 * SWAP_REACH, v[pair]).any()
    assert not swap_ahead(lane_now[pair], target[pair], to_start[pair], np.array([1.0, 0.0])).any()


def test_an_agent_whose_vehicle_sumo_teleports_is_lost_and_sumo_drives_it_on():
    """``corridor``'s first vehicles are stuck at insertion and teleported, alone as coupled:
    those agents end as ``lost`` and their vehicles still arrive, as SUMO's own."""
    row = validated("corridor")
    assert row["teleports_coupled"] == row["teleports_sumo"] > 0
    assert row["lost"] == row["teleports_coupled"] and row["arrived_coupled"] == row["arrived_sumo"]


def test_body_overlaps_are_shapelys_rectangle_intersections():
    rng = np.random.default_rng(7)
    n = 400
    fx, fy = rng.uniform(0, 120, n), rng.uniform(0, 120, n)
    heading = rng.uniform(-np.pi, np.pi, n)
    length, width = rng.uniform(3.0, 12.0, n), rng.uniform(1.5, 2.6, n)
    cx, cy = centres(fx, fy, heading, length)
    i, j = overlapping_pairs(cx, cy, heading, length, width)
    found = {(min(a, b), max(a, b)) for a, b in zip(i.tolist(), j.tolist())}

    def box(k):
        c, s = np.cos(heading[k]), np.sin(heading[k])
        corners = [(sl * length[k] / 2, sw * width[k] / 2) for sl, sw in ((1, 1), (1, -1), (-1, -1), (-1, 1))]
        return shapely.Polygon([(cx[k] + c * u - s * v, cy[k] + s * u + c * v) for u, v in corners])

    boxes = [box(k) for k in range(n)]
    expected = {
        (a, b) for a in range(n) for b in range(a + 1, n) if boxes[a].intersection(boxes[b]).area > 1e-9
    }
    assert len(expected) > 20 and found == expected
    # the front bumper is where SUMO's FCD puts a vehicle: half a length ahead of the centre
    assert np.allclose(np.hypot(fx - cx, fy - cy), length / 2)
    cx[17] = np.nan  # a diverged vehicle is no body: the caller must drop it
    with pytest.raises(ValueError, match="poses must be finite"):
        overlapping_pairs(cx, cy, heading, length, width)


def test_agents_depart_on_their_paths_first_lane_and_as_their_demand_says(tmp_path):
    from networks.route_files import Demand
    from networks.scenario import write_route_file

    keys = {"departPos": "random", "departSpeed": "max", "departLane": "best"}
    demands = [
        Demand("agent", 0.0, "car", ("e1",), dict(keys)),
        Demand("bg", 1.0, "car", ("e1",), dict(keys)),
        Demand("plain", 2.0, "car", ("e1",), {}),
    ]
    lanes = {"agent": 1, "plain": 0}
    root = ET.parse(write_route_file(tmp_path / "r.rou.xml", demands, {}, lanes)).getroot()
    agent, background, plain = root.findall("vehicle")
    departure = ("departPos", "departSpeed", "departLane")
    assert tuple(agent.get(k) for k in departure) == ("random", "max", "1")
    assert {k: background.get(k) for k in keys} == keys
    assert (plain.get("departPos"), plain.get("departSpeed"), plain.get("departLane")) == ("base", "0", "0")


def test_an_agent_starts_where_and_as_fast_as_sumo_inserts_its_vehicle(tmp_path):
    """``departPos`` and ``departSpeed="max"``, as SUMO
    honours them: each agent starts at its vehicle's front bumper and speed at insertion,
    not at rest at the route's start."""
    from experiments import point_fleet

    net = Path(__file__).resolve().parents[1] / "networks" / "data" / "grid.net.xml"
    where = ["25", "60", "12", "40", "30", "80"]  # front bumper positions on the first lane [m]
    trips = "".join(f'<vehicle id="v{k}" depart="{2 * k}" departPos="{p}" departSpeed="max">'
                    f'<route edges="A0A1 A1A2 A2A3"/></vehicle>' for k, p in enumerate(where))  # fmt: skip
    (tmp_path / "r.rou.xml").write_text(f"<routes>{trips}</routes>")
    exp = point_fleet.traffic_experiment(network=str(net), max_time_s=80.0,
                                         route_files=[tmp_path / "r.rou.xml"])
    point = {"Mp": 0.1, "ts": 2.0, "agents": 6, "localization": "truth"}
    built = point_fleet.build(exp, point, seed=1)
    result, coupled = point_fleet.run_in_traffic(exp, point, built, 1, None, tmp_path)
    assert result.meta["separation_p99_m"] <= 1.0 and result.meta["resyncs"] == 0, result.meta
    first = {}
    for row in ET.parse(tmp_path / "vehicles.rou.xml").getroot().iter("vehicle"):
        first[row.get("id")] = (row.get("departPos"), row.get("departSpeed"))
    assert [departure for departure, _ in first.values()] == where
    assert {speed for _, speed in first.values()} == {"max"}
    # The same trips as SUMO alone on the same route file drives them (tripinfo durations).
    from fleet.traffic.alone import run_alone

    run = coupled.traffic.run
    alone_run = type(run)(**{**run.__dict__, "tripinfo_file": tmp_path / "alone.xml"})
    run_alone(alone_run, None, 800)
    alone = {t.get("id"): float(t.get("duration")) for t in ET.parse(tmp_path / "alone.xml").getroot()}
    times = dict(zip(built.crowd.ids, np.asarray(result.columns["traversal_time_s"])))
    assert set(alone) == set(times) and all(np.isfinite(list(times.values())))
    ratio = np.array([times[v] / alone[v] for v in alone])
    assert 0.9 <= ratio.mean() <= 1.1 and 0.8 < ratio.min() and ratio.max() < 1.2, ratio  # issue 21's band


@pytest.mark.parametrize("true_up", [True, False], ids=["trued-up", "maps-only"])
def test_an_offset_the_lane_maps_cannot_see_is_closed_from_the_positions(tmp_path, monkeypatch, true_up):
    """A first lane shorter than the car: SUMO inserts the vehicle with its front at the
    lane's end, 1.5 m short of the agent's front, and the route distances from the lane
    maps agree with SUMO's odometer all the same. Trued up from the positions, the agent
    and its vehicle are together within 0.2 m at the median (issue 21 item 3); by the maps
    alone, the 1.5 m stay."""
    import subprocess
    import sys

    from experiments import point_fleet
    from fleet.traffic import coupled

    if not true_up:  # the control: no true-up at all (an odometer's zero never moves)
        monkeypatch.setattr(coupled, "TRUE_UP_TIME", math.inf)
    bindir = Path(sys.executable).parent
    (tmp_path / "n.nod.xml").write_text('<nodes><node id="A" x="0" y="0"/><node id="B" x="3.5" y="0"/>'
                                        '<node id="C" x="400" y="0"/></nodes>')  # fmt: skip
    (tmp_path / "n.edg.xml").write_text('<edges><edge id="AB" from="A" to="B" speed="13.9"/>'
                                        '<edge id="BC" from="B" to="C" speed="13.9"/></edges>')  # fmt: skip
    net = tmp_path / "short.net.xml"
    nodes, edges = str(tmp_path / "n.nod.xml"), str(tmp_path / "n.edg.xml")
    options = ["-n", nodes, "-e", edges, "-o", str(net), "--no-turnarounds", "true"]
    subprocess.run([str(bindir / "netconvert"), *options], check=True, capture_output=True)
    trips = tmp_path / "v.rou.xml"
    trips.write_text('<routes><vehicle id="v" depart="0"><route edges="AB BC"/></vehicle></routes>')
    exp = point_fleet.traffic_experiment(network=str(net), max_time_s=30.0, route_files=[trips])
    point = {"Mp": 0.1, "ts": 2.0, "agents": 1, "localization": "truth"}
    built = point_fleet.build(exp, point, seed=1)
    result, _ = point_fleet.run_in_traffic(exp, point, built, 1, None, tmp_path)
    median = result.meta["separation_p50_m"]
    assert (median <= 0.2) if true_up else (median > 1.0), result.meta


@pytest.fixture(scope="module")
def cross_run(tmp_path_factory):
    """SUMO's own ``cross`` scenario, three in ten of its vehicles agents with the 1 m receiver
    (its contacts give the overlap records something to record), with FCD and tripinfo."""
    tmp = tmp_path_factory.mktemp("cross")
    exp = tmp / "cross.toml"
    exp.write_text(
        'scenario = "sumo:tools/game/cross.sumocfg"\nmax_time_s = 240\n'
        "[fleet]\ninteractions = true\nagent_share = 0.3\n"
        '[agent]\nMp = 0.1\nts = 2.0\nlocalization = "gps1m4hz"\n[output]\nfcd = true\ntripinfo = true\n'
    )
    out = tmp / "out"
    done = pathfleet("run", exp, "--out", out, "--quiet")
    assert done.returncode == 0, done.stdout + done.stderr
    return out, done.stdout


def test_a_sumo_scenario_runs_with_its_own_vehicles_as_background(cross_run):
    import pandas as pd

    out, _ = cross_run
    df = pd.read_parquet(row_files(out / "runs")[0])
    on_road = _fcd_ids(out)  # every vehicle SUMO drove, agent or not
    departed = df[np.isfinite(df["depart_s"])]
    assert set(departed["vehicle_id"]) <= on_road
    assert 0.15 * len(on_road) < len(departed) < 0.45 * len(on_road)  # agent_share 0.3
    trips = {t.get("id"): t for t in ET.parse(next((out / "runs").glob("*.tripinfo.xml"))).getroot()}
    done = df[df["completed"]]
    assert len(done) > 5
    for _, row in done.iterrows():  # the agent's times are SUMO's, as tripinfo has them
        trip = trips[row["vehicle_id"]]
        assert abs(row["depart_s"] - float(trip.get("depart"))) < 0.11
        assert abs(row["traversal_time_s"] - float(trip.get("duration"))) < 0.11
        assert abs(row["arrival_s"] - float(trip.get("arrival"))) < 0.11
    background = set(trips) - set(df["vehicle_id"])
    assert background, "SUMO's own vehicles drove too"
    # The agents still driving when the 240 s window closed are censored, not failed.
    still = {v.get("id") for v in _fcd(out).findall("timestep")[-1].iter("vehicle")} & set(df["vehicle_id"])
    reasons = set(df.set_index("vehicle_id").loc[sorted(still), "reason"])
    assert still and reasons <= {"window_end", "collision"}, reasons
    assert "timeout" not in set(df["reason"])


def _fcd(out):
    with gzip.open(next((out / "runs").glob("*.fcd.xml.gz"))) as fh:
        return ET.parse(fh).getroot()


def _fcd_ids(out) -> set:
    return {v.get("id") for v in _fcd(out).iter("vehicle")}


def test_the_fcd_output_has_every_vehicle_in_sumos_terms(cross_run):
    out, _ = cross_run
    root = _fcd(out)
    steps = root.findall("timestep")
    ids = {v.get("id") for t in steps for v in t.findall("vehicle")}
    trips = {t.get("id") for t in ET.parse(next((out / "runs").glob("*.tripinfo.xml"))).getroot()}
    assert root.tag == "fcd-export" and trips <= ids
    times = [float(t.get("time")) for t in steps]
    assert np.allclose(np.diff(times), 0.1)
    # angles are navigational degrees: 0 north, clockwise, within [0, 360)
    angles = np.array([float(v.get("angle")) for t in steps for v in t.findall("vehicle")])
    assert angles.min() >= 0.0 and angles.max() < 360.0


def test_the_manifest_names_the_scenario_and_skips_no_trip_of_it(cross_run):
    out, stdout = cross_run
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["identity"]["scenario"]["file"] == "cross.sumocfg"
    # every cross vehicle has a route SUMO and the fit can drive: none left out
    assert manifest["skipped"] == [] and "1 runs done, 0 already complete, 0 failed" in stdout


def test_the_separation_and_its_parts_are_binned_as_numpy_quantiles_say():
    """Issue 21's separation: its p50/p99 and the p99 of its parts along and across the
    agent's heading are the upper edges of the bins numpy's own percentiles (inverted CDF)
    fall in, the share beyond 1 m is the exact count, and an offset SUMO did not measure
    (NaN) is left out."""
    from fleet.traffic.contacts import SEPARATION_BINS, Separation

    rng = np.random.default_rng(7)
    sep = Separation()
    all_dx, all_dy, all_h = [], [], []
    for _ in range(40):  # steps of 50 agents: mostly close, a few metres off now and then
        far = rng.choice([1.0, 8.0], 50, p=[0.95, 0.05])
        dx, dy = rng.normal(0.0, 0.3, 50), rng.normal(0.0, 0.2, 50) * far
        h = rng.normal(0.0, 0.2, 50)  # near east: along is mostly dx, across mostly dy
        dx[rng.integers(50)] = np.nan
        sep.add(dx, dy, h)
        all_dx.append(dx), all_dy.append(dy), all_h.append(h)
    dx, dy, h = (np.concatenate(a) for a in (all_dx, all_dy, all_h))
    keep = np.isfinite(dx)
    dx, dy, h = dx[keep], dy[keep], h[keep]
    gap = np.hypot(dx, dy)
    along, across = np.abs(dx * np.cos(h) + dy * np.sin(h)), np.abs(dy * np.cos(h) - dx * np.sin(h))

    def edge(values, q):  # the upper edge of the bin holding numpy's percentile
        value = np.percentile(values, q, method="inverted_cdf")
        return SEPARATION_BINS[np.searchsorted(SEPARATION_BINS, value)]

    figures = sep.quantiles()
    assert figures["separation_p50_m"] == edge(gap, 50) and figures["separation_p99_m"] == edge(gap, 99)
    assert figures["separation_along_p99_m"] == edge(along, 99)
    assert figures["separation_across_p99_m"] == edge(across, 99)
    assert figures["separation_max_m"] == pytest.approx(gap.max())
    assert figures["separation_beyond_share"] == pytest.approx(np.mean(gap > 1.0))
    assert np.allclose(np.hypot(along, across), gap)


def test_a_runs_separation_names_its_parts_and_the_lanes_beyond_1_m(cross_run):
    """On ``cross`` with the 1 m receiver: the parts' p99 are at most the distance's (each
    part is at most the distance, step by step), the share beyond 1 m says on which side
    of 1 m the p99 lies, and the lanes named for the agent-steps beyond it are lanes of
    the agents' routes, with no more agent-steps than there were beyond 1 m."""
    import sumolib

    from experiments import traffic_validation

    df, _ = _rows_and_overlaps(cross_run[0])
    row = df.iloc[0]
    p99, share = row["separation_p99_m"], row["separation_beyond_share"]
    assert row["separation_along_p99_m"] <= p99 and row["separation_across_p99_m"] <= p99, row
    assert (p99 <= 1.0) == (share <= 0.01), (p99, share)
    lanes = json.loads(row["separation_beyond_lanes"])
    assert share > 0 and lanes, "the 1 m receiver puts some agent-steps beyond 1 m"
    net_file = traffic_validation.experiment("cross").routes.network
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    assert all(net.getLane(lane) is not None and steps > 0 for lane, steps in lanes.items()), lanes


def _rows_and_overlaps(out):
    import pandas as pd

    (rows,) = row_files(out / "runs")
    return pd.read_parquet(rows), pd.read_parquet(rows.with_name(rows.stem + ".overlaps.parquet"))


def test_each_overlap_episode_is_recorded_once_as_the_fcd_shows_it(cross_run):
    """The run's overlap records against its count, and against the episodes found again
    from its FCD (every vehicle each step, agents at their true poses)."""
    out, _ = cross_run
    df, overlaps = _rows_and_overlaps(out)
    assert len(overlaps) == df["collision_events"].iloc[0] >= 1
    assert set(overlaps["run_id"]) == set(df["run_id"])
    agents = set(df["vehicle_id"])
    assert (overlaps["a_is_agent"] == overlaps["vehicle_a"].isin(agents)).all()
    assert (overlaps["b_is_agent"] == overlaps["vehicle_b"].isin(agents)).all()
    assert (overlaps["depth_m"] > 0).all() and (overlaps["duration_s"] >= 0.1 - 1e-9).all()
    # the same episodes from the FCD, each vehicle's body from its vType: a pair's first
    # step of overlap (the FCD rounds poses to 1 cm, so a graze shallower may differ)
    bodies = _cross_bodies(out.parent / "cross.toml")
    starts, previous = {}, set()
    for step in _fcd(out).findall("timestep"):
        rows = step.findall("vehicle")
        ids = [r.get("id") for r in rows]
        fx, fy = (np.array([float(r.get(k)) for r in rows]) for k in ("x", "y"))
        heading = np.radians(90.0 - np.array([float(r.get("angle")) for r in rows]))
        dims = np.array([bodies[v] for v in ids]).reshape(-1, 2)
        cx, cy = centres(fx, fy, heading, dims[:, 0])
        i, j = overlapping_pairs(cx, cy, heading, dims[:, 0], dims[:, 1])
        depth = overlap_depths(cx, cy, heading, dims[:, 0], dims[:, 1], i, j)
        now = {tuple(sorted((ids[a], ids[b]))): float(d) for a, b, d in zip(i.tolist(), j.tolist(), depth)}
        for pair in now.keys() - previous:
            starts.setdefault(pair, []).append((float(step.get("time")), now[pair]))
        previous = set(now)
    deep = overlaps[overlaps["depth_m"] > 0.02]
    for r in deep.itertuples():
        assert any(abs(r.time_s - t) < 0.11 for t, _ in starts[(r.vehicle_a, r.vehicle_b)]), r
    # and every episode the FCD shows that no record starts is a graze there, as deep as
    # the 1 cm rounding of its poses (cross: one of 3.7 mm between two deep ones)
    recorded = {(r.vehicle_a, r.vehicle_b): [] for r in overlaps.itertuples()}
    for r in overlaps.itertuples():
        recorded[(r.vehicle_a, r.vehicle_b)].append(r.time_s)
    for pair, episodes in starts.items():
        for t, d in episodes:
            if not any(abs(t - rt) < 0.11 for rt in recorded.get(pair, [])):
                assert d <= 0.02, (pair, t, d)


def _cross_built(exp_file):
    """The run's fleet, built again (its routes are the demand's, fitted the same)."""
    from experiments import point_fleet
    from experiments.config import load_experiment
    from experiments.run_spec import run_spec
    from experiments.runner import identity, identity_text

    exp = load_experiment(exp_file)
    spec = run_spec(exp, identity_text(identity(exp)), exp_file.parent)
    return point_fleet.build(spec, exp.points()[0], 1)


def _cross_bodies(exp_file) -> dict:
    """Each vehicle's (length, width) from its vType, as the run had them."""
    from experiments.traffic_validation import _bodies

    built = _cross_built(exp_file)
    return _bodies(built.crowd, built.routes, built.car)


def test_the_baseline_is_sumo_alone_as_its_own_binary_runs_the_scenario(cross_run):
    """Each agent's ``sumo_alone_time_s`` is its vehicle's tripinfo duration when the
    ``sumo`` binary runs the scenario's own files with the same options."""
    import subprocess
    import sys

    from experiments.baseline import baseline_spec
    from experiments.config import load_experiment
    from experiments.run_spec import run_spec
    from experiments.runner import identity, identity_text
    from fleet.traffic.sumo import SumoRun

    out, _ = cross_run
    exp = load_experiment(out.parent / "cross.toml")
    spec = baseline_spec(run_spec(exp, identity_text(identity(exp)), out))
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["sumo_alone"]["spec"] == spec
    run = SumoRun(Path(spec["net"]), ",".join(spec["routes"]), [Path(f) for f in spec["additional"]],
                  begin=spec["begin"], end=spec["end"], dt=spec["dt"], seed=spec["seed"])  # fmt: skip
    tripinfo, fcd = out.parent / "alone.tripinfo.xml", out.parent / "alone.fcd.xml"
    args = [*run.arguments()[1:], "--ignore-route-errors", "true", "--tripinfo-output", str(tripinfo)]
    args += ["--fcd-output", str(fcd)]
    subprocess.run([str(Path(sys.executable).parent / "sumo"), *args], check=True, capture_output=True)
    durations = {t.get("id"): float(t.get("duration")) for t in ET.parse(tripinfo).getroot()}
    df, _ = _rows_and_overlaps(out)
    timed = df.dropna(subset=["sumo_alone_time_s"])
    assert len(timed) > 5 and manifest["sumo_alone"]["arrived"] == len(durations)
    for row in timed.itertuples():
        assert abs(row.sumo_alone_time_s - durations[row.vehicle_id]) < 1e-6
    done = df[df["completed"] & df["sumo_alone_time_s"].notna()]
    assert np.allclose(done["time_ratio_vs_sumo"], done["traversal_time_s"] / done["sumo_alone_time_s"])
    # Each agent's lanes against its vehicle's in SUMO alone, read from SUMO's own FCD: the
    # lane it was last on on each edge of more than one lane, where its path leaves from.
    import sumolib

    net = sumolib.net.readNet(spec["net"])
    theirs = {}
    for step in ET.parse(fcd).getroot():
        for v in step:
            edge, index = v.get("lane").rsplit("_", 1)
            if not edge.startswith(":") and len(net.getEdge(edge).getLanes()) > 1:
                theirs.setdefault(v.get("id"), {})[edge] = int(index)
    fleet = _cross_built(out.parent / "cross.toml").fleet
    for i, row in enumerate(df.itertuples()):
        ours = {}
        for lane in fleet.routes[fleet.route_of_agent[i]].lane:
            if not lane.startswith(":"):
                ours[lane.rsplit("_", 1)[0]] = int(lane.rsplit("_", 1)[1])
        both = ours.keys() & theirs.get(row.vehicle_id, {}).keys()
        assert row.alone_lane_edges == len(both)
        assert row.alone_lanes_agree == sum(ours[e] == theirs[row.vehicle_id][e] for e in both)
    assert (df["alone_lane_edges"] >= 1).all()  # every approach of cross has two or three lanes


def test_without_room_for_a_cache_the_baseline_is_run_all_the_same(tmp_path, monkeypatch):
    import sumo

    from experiments.baseline import sumo_alone

    (tmp_path / "a file").write_text("not a folder")
    monkeypatch.setenv("PATHFLEET_CACHE", str(tmp_path / "a file"))  # nothing can be kept there
    game = Path(sumo.SUMO_HOME) / "tools" / "game" / "cross"
    spec = {"net": str(game / "cross.net.xml"), "routes": [str(game / "cross.rou.xml")],
            "additional": [str(game / "cross.tls.add.xml")], "begin": 0.0, "end": 30.0, "dt": 0.1,
            "seed": 3}  # fmt: skip
    first, again = sumo_alone(spec), sumo_alone(spec)
    assert not first["cached"] and not again["cached"] and first["durations"] == again["durations"]
    assert first["departed"] > 0


def test_the_baseline_is_cached_by_its_files_and_redone_when_one_changes(tmp_path, monkeypatch):
    import shutil

    import sumo

    from experiments.baseline import cache_key, sumo_alone

    monkeypatch.setenv("PATHFLEET_CACHE", str(tmp_path / "cache"))
    game = Path(sumo.SUMO_HOME) / "tools" / "game" / "cross"
    here = tmp_path / "cross"
    shutil.copytree(game, here)
    spec = {"net": str(here / "cross.net.xml"), "routes": [str(here / "cross.rou.xml")],
            "additional": [str(here / "cross.tls.add.xml")], "begin": 0.0, "end": 90.0, "dt": 0.1,
            "seed": 3}  # fmt: skip
    first = sumo_alone(spec)
    again = sumo_alone(spec)
    assert not first["cached"] and again["cached"] and again["key"] == first["key"] and again["spec"] == spec
    assert again["durations"] == first["durations"] and first["arrived"] > 0
    assert len(list((tmp_path / "cache" / "sumo-alone").glob("*.json"))) == 1
    # an edited route file (every flow departs later) is another baseline
    routes = here / "cross.rou.xml"
    routes.write_text(routes.read_text().replace('begin="0"', 'begin="5"'))
    edited = sumo_alone(spec)
    assert not edited["cached"] and edited["key"] != first["key"]
    assert first["key"] == cache_key({**spec, "routes": [str(game / "cross.rou.xml")]})  # contents, not paths
    assert edited["durations"] != first["durations"]


def test_the_agents_on_the_road_stepping_alone_drive_as_the_whole_batch_does(tmp_path, monkeypatch):
    """Issue 23 item 1 in traffic: the same coupled run (RTK, departures spread, some placed
    where SUMO inserts them) with the agents on the road always stepping as a batch of
    their own, and never: SUMO gets the same commands, so every agent's trip is the same."""
    import fleet.fleet as module
    from experiments import point_fleet

    net = Path(__file__).resolve().parents[1] / "networks" / "data" / "grid.net.xml"
    exp = point_fleet.traffic_experiment(network=str(net), agents=30, depart_every_s=3.0, route_count=12,
                                    max_time_s=400.0)  # fmt: skip
    point = {"Mp": 0.1, "ts": 2.0, "agents": 30, "localization": "rtk"}
    results = {}
    for pool, share in (("always", 1.0), ("never", 0.0)):
        monkeypatch.setattr(module, "ACTIVE_SET_MIN_IDLE", 0)
        monkeypatch.setattr(module, "ACTIVE_SET_SHARE", share)
        built = point_fleet.build(exp, point, seed=1)
        (tmp_path / pool).mkdir()
        results[pool], _ = point_fleet.run_in_traffic(exp, point, built, 1, None, tmp_path / pool)
    always, never = results["always"], results["never"]
    # Trips overlap: some arrive before the last departs, and every one ended in the window.
    assert np.nanmin(always.columns["arrival_s"]) < np.nanmax(always.columns["depart_s"])
    assert np.isfinite(always.columns["arrival_s"]).sum() >= 20
    for name in ("depart_s", "arrival_s", "traversal_time_s", "max_cross_track_m", "max_estimate_error_m"):
        np.testing.assert_allclose(always.columns[name], never.columns[name], rtol=1e-9, atol=1e-9,
                                   err_msg=name)  # fmt: skip
    assert always.meta["vehicle_steps"] == never.meta["vehicle_steps"]
    assert always.meta["separation_p99_m"] == never.meta["separation_p99_m"]


def test_vehicles_read_by_getters_leave_out_one_gone_and_one_teleporting():
    """``read_vehicles``: a vehicle SUMO no longer has (its getter raises SUMO's error) and
    one teleporting (at SUMO's invalid position) are left out; the others keep their rows."""
    import libsumo

    from fleet.traffic.sumo import read_vehicles

    def position(vid):
        if vid == "gone":
            raise libsumo.TraCIException(f"Vehicle '{vid}' is not known")
        return (-1073741824.0 if vid == "teleporting" else float(len(vid))), 2.0

    getters = [position, lambda vid: 3.0, lambda vid: float(len(vid)) + 0.5]
    kept, xy, values = read_vehicles(["a", "gone", "teleporting", "dddd"], getters, libsumo.TraCIException)
    assert kept.tolist() == [0, 3] and xy[:, 0].tolist() == [1.0, 4.0] and xy.shape == (2, 2)
    assert values.tolist() == [[3.0, 3.0], [1.5, 4.5]]
    kept, xy, values = read_vehicles([], getters, libsumo.TraCIException)
    assert kept.size == 0 and xy.shape == (0, 2) and values.shape == (2, 0)


def _turns_sideways(tmp_path, monkeypatch, follow: bool):
    """Five agents turning through the grid's junctions, exact localization: the run's
    figures, and per agent-step SUMO's own view of each vehicle (its lateral offset, how far
    its body reaches over its lane's edge, and the sideways gap from SUMO's position to the
    agent's front bumper) where the offset is pathfleet's; ``free`` marks the steps where
    the lane leaves room for the agent's offset and no lane change is near."""
    from experiments import point_fleet
    from fleet.traffic import coupled
    from fleet.traffic.lane_changes import next_lane_change
    from fleet.traffic.sideways import SIDEWAYS_DEADBAND

    tmp_path.mkdir()
    if not follow:  # the control: SUMO's vehicles on their lanes' centre lines
        monkeypatch.setattr(coupled, "follow_sideways", lambda *args: None)
    net = Path(__file__).resolve().parents[1] / "networks" / "data" / "grid.net.xml"
    routes = ["A0A1 A1B1 B1B2", "B0B1 B1A1 A1A2", "A3A2 A2B2 B2B1", "C0C1 C1B1 B1B0", "D1C1 C1C2 C2B2"]
    trips = "".join(f'<vehicle id="v{k}" depart="{3 * k}"><route edges="{r}"/></vehicle>'
                    for k, r in enumerate(routes))  # fmt: skip
    (tmp_path / "r.rou.xml").write_text(f"<routes>{trips}</routes>")
    trip_file = tmp_path / "r.rou.xml"
    exp = point_fleet.traffic_experiment(network=str(net), max_time_s=120.0, route_files=[trip_file])
    point = {"Mp": 0.1, "ts": 2.0, "agents": len(routes), "localization": "truth", "amaxlat": 5.5,
             "steer_rate_margin": 1.0}  # fmt: skip
    seen = []
    observe = coupled.CoupledFleet._observe

    def watched(self, state):
        traffic, a, sumo = self.traffic, state.agents, self.traffic.sumo
        near_change = next_lane_change(self.fleet, self.lanes, state) >= 0
        for i in np.flatnonzero(self.fleet.on_road(state) & ~traffic.gone).tolist():
            vid = traffic.agent_ids[i]
            lateral, lane = sumo.vehicle.getLateralLanePosition(vid), sumo.vehicle.getLaneID(vid)
            if lateral != traffic.lateral[i]:
                continue  # SUMO's own lane change moves it
            room = 0.5 * (sumo.lane.getWidth(lane) - traffic.width[i])
            x, y = sumo.vehicle.getPosition(vid)
            h, reach = a.heading[i], traffic.front_offset[i]
            fx, fy = a.x[i] + reach * np.cos(h), a.y[i] + reach * np.sin(h)
            left = -(fx - x) * np.sin(h) + (fy - y) * np.cos(h)  # the agent left of SUMO's vehicle
            changing = near_change[i] or traffic.maneuver[i] >= 0
            free = abs(lateral + left) < room - SIDEWAYS_DEADBAND and not changing
            seen.append((lateral, abs(lateral) - room, abs(left), free))
        return observe(self, state)

    monkeypatch.setattr(coupled.CoupledFleet, "_observe", watched)
    built = point_fleet.build(exp, point, seed=1)
    result, _ = point_fleet.run_in_traffic(exp, point, built, 1, None, tmp_path)
    return result, np.array(seen, float)


def test_sumo_has_each_agents_vehicle_where_its_body_is_sideways(tmp_path, monkeypatch):
    """Issue 21 item 3: the agents' paths leave SUMO's centre lines through the junctions,
    and SUMO's vehicles follow them sideways as far as their bodies stay on their lanes
    (read back from SUMO itself: its lateral offsets, positions and lane widths). Where the
    lane has room, SUMO's vehicle is within the issue's 1 m of the agent sideways; the
    separation across the heading falls below the control's, with SUMO's vehicles on
    their centre lines; and the trips take the same time."""
    result, seen = _turns_sideways(tmp_path / "follow", monkeypatch, True)
    monkeypatch.undo()
    control, centred = _turns_sideways(tmp_path / "control", monkeypatch, False)
    lateral, over_edge, gap, free = seen.T
    assert (lateral != 0).sum() > 200  # SUMO's vehicles left their centre lines
    assert over_edge.max() <= 1e-9  # no body over its lane's edge: SUMO sees no lane change
    assert gap[free == 1].max() <= 1.0
    across, across_centred = (r.meta["separation_across_p99_m"] for r in (result, control))
    assert across < across_centred, (result.meta, control.meta)
    assert np.abs(centred[:, 0]).max() == 0.0  # the control's vehicles kept to their centre lines
    assert centred[:, 2][centred[:, 3] == 1].max() > gap[free == 1].max()
    times = (r.columns["traversal_time_s"] for r in (result, control))
    np.testing.assert_allclose(*times, rtol=0.05)
