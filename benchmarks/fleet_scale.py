"""Agent-steps per second and memory per agent of independent agents, beside highway-env
and libsumo.

    python benchmarks/fleet_scale.py [--agents 1000 10000 100000] [--routes 200]
        [--waiting 10000] [--on-road-share 0.1] [--json]

pathfleet runs the full stack for every agent: time-optimal profile, steering, bicycle
plant, GPS (1 m, 4 Hz) and 4-slot wheel encoders, the default EKF. The agents are
independent (``interactions = false``): no traffic, each drives its route alone, as a
controller study does (``benchmarks/traffic.py`` times SUMO's traffic). The network is
``town`` (a 12x12 grid of 4 km three-lane avenues, 6,274 km of lane: the bundled
``networks/data/town.net.xml.gz``). Agents start on 200 random routes (each route
getting agents in proportion to its length), at random stations along them, and drive
from rest: the timed steps follow a warm-up of 30 steps (3 s). Peers, timed in the same
run: highway-env's ``highway-v0`` road with 50 vehicles (``road.act()`` and
``road.step()``, no rendering) and libsumo on the same network and routes with the same
number of vehicles, all departing at t = 0 at random free places (plain
``simulationStep``; its rate is per vehicle actually running). ``bytes_per_agent`` is
the traced peak of the fleet's state and one step, per agent, beyond the shared
geometry.

The ``--waiting`` rows are fleets where only ``--on-road-share`` of the agents drive and
the rest wait to depart, as in a city's demand: timed with the active set (only the
agents on the road step, issue 23) and with the whole batch stepping; their rates count
the driving agents' steps.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

from experiments.tables import emit, single_core
from fleet.agent import AgentParams, Controller
from fleet.fleet import Fleet, RouteGeometry
from fleet.thesis_cases import NOISE_CASES
from fleet.vehicle import preset
from networks.data.make_networks import town
from networks.routes import build_route, random_routes
from networks.sumo import RoadNetwork

single_core()

WARMUP_STEPS = 30
WHOLE_BATCH = ", whole batch stepped"


def build_routes(count=200, seed=1):
    net = RoadNetwork(town())
    edges = random_routes(net, count, seed)
    return net, edges, [RouteGeometry.from_route(build_route(net, e)) for e in edges]


def town_fleet(n, routes, depart=0.0):
    """``n`` agents on the routes (each getting agents in proportion to its length, so that
    long and short ones are as full) at random stations, departing at ``depart`` [s]."""
    length = np.array([r.path.length for r in routes])
    route_of = np.random.default_rng(0).choice(len(routes), n, p=length / length.sum())
    car = preset("passenger")
    params = AgentParams.designed(n, 0.05, 3.0, vehicle_preset=car)
    station = np.random.default_rng(1).uniform(0.0, 0.9, n) * length[route_of]
    fleet = Fleet(routes, route_of, params, Controller(dt=0.1), sensors=NOISE_CASES["gps4hz"],
                  localizer="default", depart=depart)  # fmt: skip
    return fleet, station


def best_steps_per_s(fleet, state, agents_per_step: int, steps: int):
    """The best of three runs of ``steps`` steps, as agent-steps per second; and the state."""
    best = 0.0
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(steps):
            state = fleet.step(state)
        best = max(best, agents_per_step * steps / (time.perf_counter() - start))
    return best, state


def pathfleet_row(n, net, routes, steps=10):
    tracemalloc.start()
    fleet, station = town_fleet(n, routes)
    fleet.step(fleet.initial_state(station=station, on_road=True))  # loads the compiled kernels
    base = tracemalloc.get_traced_memory()[0]
    tracemalloc.reset_peak()
    state = fleet.initial_state(station=station, on_road=True)
    state = fleet.step(state)
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    for _ in range(WARMUP_STEPS - 1):
        state = fleet.step(state)
    best, state = best_steps_per_s(fleet, state, n, steps)
    return {
        "system": "pathfleet",
        "agents": n,
        "agent_steps_per_s": best,
        "bytes_per_agent": peak / n,
        "mean_speed_m_s": float(state.agents.v.mean()),
    }


def waiting_row(n, routes, on_road_share: float, active_set: bool, steps=10):
    """``n`` agents of which ``on_road_share`` drive and the rest wait to depart (after the
    run), as a city's demand spreads its departures; agent-steps count the ones driving.
    Without ``active_set`` the whole batch steps (what the fleet does when most agents
    drive, and what every fleet did before issue 23)."""
    import fleet.fleet as module

    driving = int(round(on_road_share * n))
    depart = np.where(np.arange(n) < driving, 0.0, 1e9)
    fleet, station = town_fleet(n, routes, depart)
    saved = module.ACTIVE_SET_SHARE
    module.ACTIVE_SET_SHARE = saved if active_set else 0.0
    try:
        state = fleet.initial_state(station=station)
        for _ in range(WARMUP_STEPS):
            state = fleet.step(state)
        best, state = best_steps_per_s(fleet, state, driving, steps)
    finally:
        module.ACTIVE_SET_SHARE = saved
    return {
        "system": f"pathfleet, {on_road_share:.0%} on the road" + ("" if active_set else WHOLE_BATCH),
        "agents": n,
        "agent_steps_per_s": best,
        "bytes_per_agent": float("nan"),
        "mean_speed_m_s": float(state.agents.v[:driving].mean()),
    }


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
    return {
        "system": "highway-env",
        "agents": n,
        "agent_steps_per_s": best,
        "bytes_per_agent": float("nan"),
        "mean_speed_m_s": float(np.mean([v.speed for v in road.vehicles])),
    }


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
                    f'<vehicle id="v{k}" route="r{k % len(edges)}" depart="0" '
                    'departPos="random_free" departLane="best" departSpeed="0"/>\n'
                )
            fh.write("</routes>\n")
        libsumo.start(
            [
                "sumo",
                "-n",
                str(town()),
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
        for _ in range(WARMUP_STEPS):  # inserted at t = 0 where they fit; the rest give up
            libsumo.simulationStep()
        running = libsumo.vehicle.getIDCount()
        start = time.perf_counter()
        for _ in range(steps):
            libsumo.simulationStep()
        elapsed = time.perf_counter() - start
        running = (running + libsumo.vehicle.getIDCount()) / 2
        speed = float(np.mean([libsumo.vehicle.getSpeed(v) for v in libsumo.vehicle.getIDList()]))
        libsumo.close()
    return {
        "system": "libsumo",
        "agents": int(round(running)),
        "agents_requested": n,
        "agent_steps_per_s": running * steps / elapsed,
        "bytes_per_agent": float("nan"),
        "mean_speed_m_s": speed,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--agents", type=int, nargs="+", default=[1000, 10_000, 100_000])
    parser.add_argument("--routes", type=int, default=200, help="random routes to spread the agents over")
    parser.add_argument("--waiting", type=int, nargs="*", default=[10_000],
                        help="fleets of these sizes with most agents waiting to depart")
    parser.add_argument("--on-road-share", type=float, default=0.1, help="their share on the road")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    net, edges, routes = build_routes(args.routes)
    rows = [highway_row()]
    for n in args.agents:
        rows.append(pathfleet_row(n, net, routes))
        rows.append(libsumo_row(n, edges))
    for n in args.waiting:
        rows += [waiting_row(n, routes, args.on_road_share, active) for active in (True, False)]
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
        ("mean_speed_m_s", "mean speed m/s", ".1f"),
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
    for n in args.waiting:
        own, whole = (r for r in rows if r["system"].startswith("pathfleet,") and r["agents"] == n)
        notes.append(
            f"{n:,} agents, {args.on_road_share:.0%} on the road: the active set / the whole batch, "
            f"per driving agent-step: {own['agent_steps_per_s'] / whole['agent_steps_per_s']:.2f}"

        )  # fmt: skip
    emit(rows, columns, args.json, notes)
    return 0


if __name__ == "__main__":
    sys.exit(main())
