"""Agent-steps per second and memory per agent of the fleet, beside highway-env and libsumo.

    python benchmarks/fleet.py [--agents 1000 10000 100000] [--json]

pathfleet runs the full stack for every agent: time-optimal profile, steering,
bicycle plant, GPS (1 m, 4 Hz) and 4-slot wheel encoders, the default EKF, leaders,
lane changes, junctions and the bundled grid's traffic lights. Agents start spread
along 50 random routes of ``networks/data/grid.net.xml``, already on the road; at
10,000 and 100,000 agents that is denser than the grid could hold, so those rows
measure compute, not traffic. Peers, timed in the same run: highway-env's
``highway-v0`` road with 50 vehicles (``road.act()`` and ``road.step()``, no
rendering) and libsumo on the same network with the same number of vehicles
requested (plain ``simulationStep``; SUMO inserts only what fits, and its rate is per
vehicle actually running). ``bytes_per_agent`` is the traced peak of the fleet's
state and one step, per agent, beyond the shared geometry.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

# benchmarks/fleet.py would shadow the fleet package: keep this folder off the path.
sys.path = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import numpy as np  # noqa: E402

from experiments.tables import emit, single_core  # noqa: E402
from experiments.thesis import NOISE_CASES  # noqa: E402
from fleet.agent import AgentParams, Controller  # noqa: E402
from fleet.fleet import Fleet, RouteGeometry, SignalPlan  # noqa: E402
from fleet.vehicle import preset  # noqa: E402
from networks.routes import build_route, random_routes  # noqa: E402
from networks.sumo import RoadNetwork  # noqa: E402

single_core()

GRID = Path(__file__).resolve().parents[1] / "networks" / "data" / "grid.net.xml"


def build_routes(count=50, seed=1):
    net = RoadNetwork(GRID)
    radius = preset("passenger").min_radius
    edges = random_routes(net, count, seed)
    return net, edges, [RouteGeometry.from_route(build_route(net, e, radius), net) for e in edges]


def pathfleet_row(n, net, routes, steps=10):
    rng = np.random.default_rng(0)
    route_of = np.arange(n) % len(routes)
    station = rng.uniform(0.0, 1.0, n) * np.array([r.path.length for r in routes])[route_of]
    params = AgentParams.broadcast(
        n,
        vmax=13.9,
        amaxlat=3.0,
        amaxlon=3.0,
        k_path=3000.0,
        k_heading=4500.0,
        mass=1500.0,
        vehicle_preset="passenger",
        error_bound=0.5,
    )
    tracemalloc.start()
    fleet = Fleet(
        routes,
        route_of,
        params,
        Controller(dt=0.1),
        signals=SignalPlan.from_network(net.net),
        sensors=NOISE_CASES["gps4hz"],
        localizer="default",
    )
    base = tracemalloc.get_traced_memory()[0]
    tracemalloc.reset_peak()
    state = fleet.initial_state(station=station, on_road=True)
    state = fleet.step(state)
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    for _ in range(2):
        state = fleet.step(state)
    best = 0.0
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(steps):
            state = fleet.step(state)
        best = max(best, n * steps / (time.perf_counter() - start))
    return {"system": "pathfleet", "agents": n, "agent_steps_per_s": best, "bytes_per_agent": peak / n}


def highway_row(vehicles=50, steps=60):
    import gymnasium as gym
    import highway_env  # noqa: F401

    env = gym.make("highway-v0", config={"vehicles_count": vehicles, "simulation_frequency": 15})
    env.reset(seed=0)
    road = env.unwrapped.road
    n = len(road.vehicles)
    best = 0.0
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(steps):
            road.act()
            road.step(1 / 15)
        best = max(best, n * steps / (time.perf_counter() - start))
    return {"system": "highway-env", "agents": n, "agent_steps_per_s": best, "bytes_per_agent": float("nan")}


def libsumo_row(n, edges, steps=20):
    import libsumo

    with tempfile.TemporaryDirectory() as tmp:
        rou = Path(tmp) / "fleet.rou.xml"
        with open(rou, "w") as fh:
            fh.write("<routes>\n")
            for i, e in enumerate(edges):
                fh.write(f'<route id="r{i}" edges="{" ".join(e)}"/>\n')
            for k in range(n):
                fh.write(
                    f'<vehicle id="v{k}" route="r{k % len(edges)}" depart="{k * 0.01:.2f}" '
                    'departPos="random_free" departLane="best" departSpeed="max"/>\n'
                )
            fh.write("</routes>\n")
        libsumo.start(
            [
                "sumo",
                "-n",
                str(GRID),
                "-r",
                str(rou),
                "--no-step-log",
                "--no-warnings",
                "--step-length",
                "0.1",
                "--time-to-teleport",
                "-1",
                "--max-depart-delay",
                "1",
            ]
        )
        for _ in range(int(n * 0.1) + 20):  # until every vehicle has been inserted or given up
            libsumo.simulationStep()
        running = libsumo.vehicle.getIDCount()
        start = time.perf_counter()
        for _ in range(steps):
            libsumo.simulationStep()
        elapsed = time.perf_counter() - start
        running = (running + libsumo.vehicle.getIDCount()) / 2
        libsumo.close()
    return {
        "system": "libsumo",
        "agents": int(round(running)),
        "agents_requested": n,
        "agent_steps_per_s": running * steps / elapsed,
        "bytes_per_agent": float("nan"),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--agents", type=int, nargs="+", default=[1000, 10_000, 100_000])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    net, edges, routes = build_routes()
    rows = [highway_row()]
    for n in args.agents:
        rows.append(pathfleet_row(n, net, routes))
        rows.append(libsumo_row(n, edges))
    peer = rows[0]["agent_steps_per_s"]
    for row in rows:
        row["ratio_to_highway_env"] = row["agent_steps_per_s"] / peer
        row["us_per_agent_step"] = 1e6 / row["agent_steps_per_s"]
    columns = [
        ("system", "system", ""),
        ("agents", "agents", ","),
        ("agent_steps_per_s", "agent-steps/s", ",.0f"),
        ("us_per_agent_step", "us/agent-step", ".2f"),
        ("bytes_per_agent", "bytes/agent", ",.0f"),
        ("ratio_to_highway_env", "x highway-env", ".1f"),
    ]
    notes = []
    pf = {r["agents"]: r for r in rows if r["system"] == "pathfleet"}
    if 10_000 in pf and 100_000 in pf:
        notes.append(
            f"cost per agent-step at 100,000 / at 10,000: "
            f"{pf[10_000]['agent_steps_per_s'] / pf[100_000]['agent_steps_per_s']:.2f}"
        )
    for r in rows:
        asked = r.get("agents_requested")
        if r["system"] == "libsumo" and asked in pf:
            notes.append(
                f"pathfleet ({asked:,} agents) / libsumo ({r['agents']:,} of {asked:,} inserted), "
                f"per agent-step: {pf[asked]['agent_steps_per_s'] / r['agent_steps_per_s']:.2f}"
            )
    emit(rows, columns, args.json, notes)
    return 0


if __name__ == "__main__":
    sys.exit(main())
