"""Real SUMO route files: the scenarios shipped in the eclipse-sumo wheel, with their
unroutable trips skipped and reported, and every demand element pathfleet reads."""

import json
from pathlib import Path

import pytest
import sumo
from pathfleet_cli import pathfleet

from experiments.runner import row_files
from networks.route_files import read_route_file
from networks.sumo import NetworkError, RoadNetwork

GAME = Path(sumo.__file__).parent / "tools" / "game"
FOKR = GAME / "fokr_bs_demo"
FOKR_FILES = [FOKR / "vtypes_default.add.xml", FOKR / "15_16_veh.trips.xml.gz"]


@pytest.fixture(scope="module")
def fokr():
    return RoadNetwork(FOKR / "fokr_bs.net.xml.gz")


def test_a_city_scenarios_trips_with_unroutable_ones_skipped_and_named(fokr):
    """Braunschweig's 15:00-16:00 trips: 2,325 <trip from= to=>, vTypes from an additional file."""
    routes = read_route_file(fokr, FOKR_FILES)
    assert len(routes.demands) + len(routes.skipped) == 2325
    assert len(routes.skipped) == 7  # no route without a turnaround, as sumolib's router agrees
    for vid, why in routes.skipped:
        assert "without turnarounds" in why
        trip = next(t for t in _trips() if t["id"] == vid)
        with_turnarounds = RoadNetwork(FOKR / "fokr_bs.net.xml.gz", allow_turnarounds=True)
        assert with_turnarounds.shortest_route(trip["from"], trip["to"])  # routable through a turnaround
    assert len(routes.routes) == 42 < len(routes.demands)  # shared routes are fitted once
    assert [d.depart for d in routes.demands] == sorted(d.depart for d in routes.demands)


def _trips():
    import sumolib

    for t in sumolib.xml.parse(str(FOKR_FILES[1]), ["trip"]):
        yield {"id": t.id, "from": t.attr_from, "to": t.to}


def test_sumolib_agrees_the_skipped_trips_need_a_turnaround(fokr):
    """An independent check: sumolib's own router on the same network finds each skipped
    trip a route, and every such route takes a turnaround (``t``) connection."""
    skipped = dict(read_route_file(fokr, FOKR_FILES).skipped)
    net = fokr.net

    def turnaround(a, b):
        conns = [c for c in a.getOutgoing().get(b, []) if c.getFromLane().allows("passenger")]
        return all(c.getDirection() == "t" for c in conns)

    for trip in (t for t in _trips() if t["id"] in skipped):
        path, _ = net.getShortestPath(net.getEdge(trip["from"]), net.getEdge(trip["to"]), vClass="passenger")
        assert path is not None and any(turnaround(a, b) for a, b in zip(path, path[1:]))


def test_the_scenario_runs_and_reports_its_skipped_trips(tmp_path):
    exp = tmp_path / "fokr.toml"
    exp.write_text(
        f'network = "{FOKR / "fokr_bs.net.xml.gz"}"\nmax_time_s = 120\n'
        f"[routes]\nfile = {json.dumps([str(f) for f in FOKR_FILES])}\n"
        '[fleet]\nagents = 60\ninteractions = false\n[agent]\nMp = 0.1\nts = 2.0\nlocalization = "rtk"\n'
    )
    out = tmp_path / "out"
    done = pathfleet("run", exp, "--out", out, "--quiet")
    assert done.returncode == 0, done.stderr
    # Without SUMO a motorcycle has no vehicle preset to drive with, and a trip with no route
    # but through a turnaround cannot be driven: both are skipped, each kind counted.
    assert "fokr: 92 vehicles skipped (85x vClass motorcycle has no vehicle preset" in done.stdout
    assert "7x no route from edge" in done.stdout
    assert "1 runs done, 0 already complete, 0 failed, 92 vehicles skipped" in done.stdout
    manifest = json.loads((out / "manifest.json").read_text())
    unroutable = [s for s in manifest["skipped"] if s["reason"].startswith("no route")]
    assert len(unroutable) == 7 and all("without turnarounds" in s["reason"] for s in unroutable)
    import pandas as pd

    df = pd.read_parquet(row_files(out / "runs")[0])
    assert (
        len(df) == 60
        and df["vehicle_id"].iloc[0]
        == read_route_file(RoadNetwork(FOKR / "fokr_bs.net.xml.gz"), FOKR_FILES).demands[0].id
    )
    assert df["completed"].sum() > 0 and df.loc[df.completed, "max_cross_track_m"].max() < 1.0


def test_allow_turnarounds_routes_the_trips_that_need_one():
    net = RoadNetwork(FOKR / "fokr_bs.net.xml.gz", allow_turnarounds=True)
    assert read_route_file(net, FOKR_FILES).skipped == []


def test_a_vtype_distribution_draws_its_members_with_their_probabilities():
    """``cross``'s vehicles are of a nested ``vTypeDistribution`` (passenger 20, bus 2,
    truck/trailer 1): each gets a member, drawn in those proportions."""
    cross = GAME / "cross"
    demands = read_route_file(RoadNetwork(cross / "cross.net.xml"), cross / "cross.rou.xml").demands
    counts = {t: sum(d.vtype == t for d in demands) for t in ("passenger", "bus", "truck/trailer")}
    assert sum(counts.values()) == len(demands) > 10_000
    for member, p in (("passenger", 20 / 23), ("bus", 2 / 23), ("truck/trailer", 1 / 23)):
        assert abs(counts[member] / len(demands) - p) < 0.01, counts


def test_on_error_fail_names_the_trip(fokr):
    with pytest.raises(NetworkError, match="'1695568534732474' cannot be driven: no route from edge"):
        read_route_file(fokr, FOKR_FILES, on_error="fail")


def test_a_taxi_and_bicycles_are_skipped_with_their_reason(fokr):
    bikes = read_route_file(fokr, [FOKR_FILES[0], FOKR / "15_16_bicycle.trips.xml"])
    assert bikes.demands == [] and bikes.skipped
    assert {why for _, why in bikes.skipped} == {"vClass bicycle is not a road vehicle"}
    drt = RoadNetwork(GAME / "DRT" / "osm.net.xml")
    routes = read_route_file(drt, GAME / "DRT" / "drt.rou.xml")
    assert routes.demands == [] and routes.skipped[0][0] == "DRT2"
    assert "no from/to edges" in routes.skipped[0][1]


def test_flows_give_their_departures(tmp_path):
    net = RoadNetwork(GAME / "corridor" / "corridor.net.xml")
    corridor = read_route_file(net, GAME / "corridor" / "corridor.rou.xml", seed=1)
    again = read_route_file(net, GAME / "corridor" / "corridor.rou.xml", seed=1)
    assert [d.depart for d in corridor.demands] == [d.depart for d in again.demands]  # seeded
    file = tmp_path / "flows.rou.xml"
    edge = next(iter(net.edges))
    file.write_text(
        f'<routes><route id="r" edges="{edge}"/>'
        '<flow id="p" route="r" begin="0" end="100" period="10"/>'
        '<flow id="n" route="r" begin="0" end="100" number="4"/>'
        '<flow id="h" route="r" begin="0" end="3600" vehsPerHour="120"/>'
        '<flow id="x" route="r" begin="0" end="10000" period="exp(0.5)"/></routes>'
    )
    demands = read_route_file(net, file, seed=3).demands
    by_flow = {k: [d.depart for d in demands if d.id.startswith(k + ".")] for k in "pnhx"}
    assert by_flow["p"] == [10.0 * k for k in range(10)]
    assert by_flow["n"] == [0.0, 25.0, 50.0, 75.0]
    assert len(by_flow["h"]) == 120
    mean, sd = 0.5 * 10000, (0.5 * 10000) ** 0.5  # Poisson: count ~ rate x time
    assert abs(len(by_flow["x"]) - mean) < 4 * sd
    gaps = [b - a for a, b in zip(by_flow["x"], by_flow["x"][1:])]
    assert abs(sum(gaps) / len(gaps) - 2.0) < 0.1  # exponential gaps of mean 1/rate
