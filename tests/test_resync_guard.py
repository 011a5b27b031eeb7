# ruff: noqa: E501 (the child script keeps the reproduction's lines whole)
"""The guard against SUMO 1.28's lane-change ``moveTo`` segfault, through pathfleet's own
resync path: a vehicle in a continuous lane change whose agent is far ahead, near its
lane's end, is never moved (the crash's trigger: a ``moveTo`` mid-manoeuvre to a position
clamped to the lane's end, a second one, then a sideways step), and SUMO survives the
sideways steps that follow. Run in a child process, so that a crash fails the test
instead of killing pytest."""

import json
import subprocess
import sys
import textwrap

SCRIPT = textwrap.dedent(
    """
    import json, subprocess, sys
    from pathlib import Path
    import numpy as np
    from fleet.agent import AgentParams, Controller
    from fleet.fleet import Fleet, RouteGeometry
    from fleet.traffic.coupled import CoupledFleet
    from fleet.traffic.sumo import SumoRun, SumoTraffic
    from fleet.vehicle import front_reach, preset, rear_overhang
    from networks.routes import build_route
    from networks.sumo import RoadNetwork

    work = Path(sys.argv[1])
    bindir = Path(sys.executable).parent
    # The reproduction's network: AB has two lanes, BC one, and only AB_1 continues.
    (work / "n.nod.xml").write_text('<nodes><node id="A" x="0" y="0"/><node id="B" x="100" y="0" '
                                    'type="priority"/><node id="C" x="200" y="0"/></nodes>')
    (work / "n.edg.xml").write_text('<edges><edge id="AB" from="A" to="B" numLanes="2" speed="13.9"/>'
                                    '<edge id="BC" from="B" to="C" numLanes="1" speed="13.9"/></edges>')
    subprocess.run([str(bindir / "netconvert"), "-n", str(work / "n.nod.xml"), "-e", str(work / "n.edg.xml"),
                    "-o", str(work / "two.net.xml"), "--no-turnarounds", "true"], check=True, capture_output=True)
    (work / "v.rou.xml").write_text('<routes><vehicle id="v" depart="0" departLane="1"><route edges="AB BC"/></vehicle>'
                                    '<vehicle id="w" depart="0" departLane="1"><route edges="AB BC"/></vehicle></routes>')
    # The two agents, built from fleet and networks alone (no experiment).
    car = preset("passenger")
    route = RouteGeometry.from_route(build_route(RoadNetwork(work / "two.net.xml"), ["AB", "BC"], car))
    params = AgentParams.designed(2, 0.1, 2.0, vehicle_preset=car, vmax=13.9, v_end=13.9)
    fleet = Fleet([route], [0, 0], params, Controller(dt=0.1))
    run = SumoRun(work / "two.net.xml", work / "v.rou.xml", end=61.0, dt=0.1, seed=1)
    length = np.full(2, car.length)
    traffic = SumoTraffic(run, ["v", "w"], front_reach(length, car.wheelbase), length, np.full(2, car.width))
    coupled = CoupledFleet(fleet, traffic)
    state = fleet.initial_state(station=rear_overhang(length, car.wheelbase))
    ls = None
    with traffic:
        ls = traffic.sumo
        for _ in range(3):
            traffic.advance()
        v, w = traffic.agent_ids.index("v"), traffic.agent_ids.index("w")
        # The reproduction's state: v on AB_0 at 40 m, changing left continuously (pathfleet's
        # own lane-change request and lateral speed); w ahead on AB_1 with room behind it.
        ls.vehicle.moveTo("v", "AB_0", 40.0)
        ls.vehicle.moveTo("w", "AB_1", 60.0)
        traffic.advance()
        traffic.request_lane(v, 1, 0, 0)
        traffic.advance()
        traffic.set_lateral_speed(np.array([v]), np.array([3.0]))
        traffic.advance()
        changing = abs(ls.vehicle.getLateralLanePosition("v")) > 0
        # Both agents far ahead of their vehicles, v's front at its lane's end: resync them.
        far = fleet.initial_state(station=np.array([88.0, 10.0]))
        lanes, pos = coupled.front_lanes(far, np.array([v]))
        coupled.resync(far, np.array([v]))  # the first moveTo of the reproduction
        traffic.advance()
        traffic.advance()
        coupled.resync(far, np.array([v]))  # the second
        traffic.advance()
        traffic.set_lateral_speed(np.array([v]), np.array([3.0]))
        for _ in range(3):  # the sideways steps that crashed SUMO
            traffic.advance()
        moved_v = traffic.resyncs
        past_end = traffic.resync_refusal(w, "AB_1", ls.lane.getLength("AB_1") + 0.5)
        coupled.resync(far, np.array([w]))  # not changing lanes, room to move into
        traffic.advance()
        print(json.dumps({"changing": changing, "moved_v": moved_v, "moved_w": traffic.resyncs - moved_v,
                          "refused": dict(traffic.resyncs_refused), "past_end": past_end, "lane": lanes[0], "pos": float(pos[0]),
                          "w_lane": ls.vehicle.getLaneID("w"), "w_pos": ls.vehicle.getLanePosition("w")}))
    """
)


def test_pathfleets_resync_never_moves_a_vehicle_mid_lane_change_and_sumo_survives(tmp_path):
    done = subprocess.run([sys.executable, "-c", SCRIPT, str(tmp_path)], capture_output=True, text=True,
                          timeout=300)  # fmt: skip
    assert done.returncode == 0, f"exit {done.returncode}: {done.stderr[-2000:]}"  # -11: SUMO segfaulted
    out = json.loads(done.stdout.strip().splitlines()[-1])
    assert out["changing"], out  # the vehicle really was in a continuous lane change
    assert out["lane"].startswith("AB_") and out["pos"] > 80.0, out  # its agent near the lane's end
    assert out["moved_v"] == 0 and out["refused"].get("in a lane change", 0) == 2, out
    assert out["past_end"] == "off the lane", out  # never a position clamped to the lane's end
    # The guard refuses only what it must: a vehicle in its lane with room is moved.
    assert out["moved_w"] == 1 and out["w_lane"].startswith("AB_"), out
