"""Vehicle-steps per second of SUMO's traffic, alone and with every vehicle a pathfleet agent.

    python benchmarks/traffic.py [--vehicles 1000 10000] [--routes 200] [--json]

Both systems run the bundled ``town`` (a 12x12 grid of 4 km three-lane avenues with
traffic lights, ``networks/data/town.net.xml.gz``) with the same route file: N vehicles
on random routes, inserted over the first minute, for 90 s of simulated time at a 0.1 s
step, with the same SUMO options (ballistic update, continuous lane changes, collision
checks).

* ``sumo``: SUMO alone (``simulationStep``), the vehicles of the agents' vType.
* ``pathfleet+sumo``: the co-simulation (:mod:`fleet.traffic`) with every vehicle an
  agent on the full stack: its fitted route, time-optimal profile, steering, bicycle
  plant, GPS at 1 m and 4 Hz, wheel encoders and the default EKF, SUMO capping its speed,
  body overlaps counted every step.

``vehicle_steps_per_s`` is the vehicles in SUMO summed over the steps, over the wall time
of the run (set-up excluded), so both rates count the same vehicles, and the best of
``--repeats`` runs of each, alternating; the ratio to SUMO alone is the cost of the
co-simulation per vehicle-step.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from experiments import fleets
from experiments.tables import emit, single_core
from fleet.traffic import run_alone
from networks.data.make_networks import town

single_core()

SIM_TIME_S = 90.0
INSERT_OVER_S = 60.0
DT = 0.1


def rows_for(vehicles: int, routes: int, repeats: int) -> list[dict]:
    """SUMO alone and the co-simulation on the same route file, the best of ``repeats``."""
    exp = fleets.traffic_experiment(network=town(), agents=vehicles, depart_every_s=INSERT_OVER_S / vehicles,
                                    route_count=routes, dt=DT, max_time_s=SIM_TIME_S)  # fmt: skip
    point = {"Mp": 0.05, "ts": 3.0, "agents": vehicles, "localization": "gps1m4hz"}
    alone_s = coupled_s = np.inf
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(repeats):  # alternating, the best of each: this machine is shared
            built = fleets.build(exp, point, seed=1)
            fleet = built.fleet
            fleet.traffic, _ = fleets.traffic_for(exp, point, built, 1, {}, Path(tmp))
            start = time.perf_counter()
            alone = run_alone(fleet.traffic.run, None, int(SIM_TIME_S / DT))
            alone_s = min(alone_s, time.perf_counter() - start)
            state = fleets.start_state(built)
            start = time.perf_counter()
            result = fleet.run(SIM_TIME_S, state=state)
            coupled_s = min(coupled_s, time.perf_counter() - start)
    crowd = built.crowd
    sumo = {
        "system": "sumo",
        "vehicles": vehicles,
        "agents": 0,
        "vehicle_steps_per_s": alone["vehicle_steps"] / alone_s,
        "mean_vehicles_running": alone["vehicle_steps"] / alone["steps"],
        "collision_events": float("nan"),
        "sumo_collisions": alone["sumo_collisions"],
    }
    coupled = {
        "system": "pathfleet+sumo",
        "vehicles": vehicles,
        "agents": len(crowd.ids),
        "vehicle_steps_per_s": result.meta["vehicle_steps"] / coupled_s,
        "mean_vehicles_running": result.meta["vehicle_steps"] / max(result.steps, 1),
        "collision_events": result.collision_events,
        "sumo_collisions": result.meta["sumo_collisions"],
    }
    for row in (sumo, coupled):
        row["steps_per_s"] = row["vehicle_steps_per_s"] / max(row["mean_vehicles_running"], 1e-9)
        row["cost_per_vehicle_step_x_sumo"] = sumo["vehicle_steps_per_s"] / row["vehicle_steps_per_s"]
    return [sumo, coupled]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--vehicles", type=int, nargs="+", default=[1000, 10_000])
    parser.add_argument("--routes", type=int, default=200, help="random routes the vehicles share")
    parser.add_argument("--repeats", type=int, default=2, help="runs of each system; the best counts")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    rows = [row for n in args.vehicles for row in rows_for(n, args.routes, args.repeats)]
    columns = [
        ("system", "system", ""),
        ("vehicles", "vehicles", ","),
        ("agents", "agents", ","),
        ("mean_vehicles_running", "mean running", ",.0f"),
        ("vehicle_steps_per_s", "vehicle-steps/s", ",.0f"),
        ("steps_per_s", "steps/s", ".2f"),
        ("cost_per_vehicle_step_x_sumo", "cost x SUMO", ".2f"),
        ("collision_events", "collision events", ","),
        ("sumo_collisions", "SUMO collisions", ","),
    ]
    emit(rows, columns, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
