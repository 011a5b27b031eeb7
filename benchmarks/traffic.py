"""Vehicle-steps per second of SUMO's traffic, alone and with every vehicle a pathfleet agent.

    python benchmarks/traffic.py [--vehicles 1000 10000] [--routes 200] [--json]
    python benchmarks/traffic.py --scenario FILE.sumocfg [--max-time 900] [--fcd] [--json]

Both systems run the bundled ``town`` (a 12x12 grid of 4 km three-lane avenues with
traffic lights, ``networks/data/town.net.xml.gz``) with the same route file: N vehicles
on random routes, inserted over the first minute, for 90 s of simulated time at a 0.1 s
step, with the same SUMO options (ballistic update, continuous lane changes, collision
checks).

* ``sumo``: SUMO alone (``simulationStep``), the vehicles of the agents' vType.
* ``pathfleet+sumo``: the co-simulation (:mod:`fleet.traffic.coupled`) with every vehicle an
  agent on the full stack: its fitted route, time-optimal profile, steering, bicycle
  plant, GPS at 1 m and 4 Hz, wheel encoders and the default EKF, SUMO capping its speed,
  body overlaps counted every step.

``vehicle_steps_per_s`` is the vehicles in SUMO summed over the steps, over the wall time
of the run (set-up excluded), so both rates count the same vehicles, and the best of
``--repeats`` runs of each, alternating; the ratio to SUMO alone is the cost of the
co-simulation per vehicle-step.

``--scenario`` runs the user's own ``.sumocfg`` instead, as shipped, every vehicle an
agent, over ``--max-time`` seconds of its window: SUMO alone with the options the
co-simulation gives SUMO, and the co-simulation, the best of ``--repeats`` runs of each,
alternating (one fit: the fit is timed once). Its rows add ``fit_s`` (the routes
fitted with an empty fit cache), ``build_s`` (the fleet built again, its fits from the
cache), ``wall_s`` (the loop), the whole run's cost against SUMO alone's wall time, cold
and with fits cached, and the loop's wall time per stage (``stage:<name>``). With
``--fcd`` both write their FCD (SUMO alone its ``--fcd-output``, the co-simulation
:class:`fleet.traffic.fcd.FcdStream`), every figure includes it, and ``fcd_s`` is what writing
it cost each: SUMO alone against a run of it without, the co-simulation its FCD stage.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path
from unittest import mock

import numpy as np

from experiments import point_fleet
from experiments.tables import emit, single_core
from fleet.traffic.alone import run_alone
from networks.data.make_networks import town

single_core()

SIM_TIME_S = 90.0
INSERT_OVER_S = 60.0
DT = 0.1


def rows_for(vehicles: int, routes: int, repeats: int) -> list[dict]:
    """SUMO alone and the co-simulation on the same route file, the best of ``repeats``."""
    exp = point_fleet.traffic_experiment(
        network=town(), agents=vehicles, depart_every_s=INSERT_OVER_S / vehicles, route_count=routes, dt=DT,
        max_time_s=SIM_TIME_S,
    )  # fmt: skip
    point = {"Mp": 0.05, "ts": 3.0, "agents": vehicles, "localization": "gps1m4hz"}
    alone_s = coupled_s = np.inf
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(repeats):  # alternating, the best of each: this machine is shared
            built = point_fleet.build(exp, point, seed=1)
            coupled_fleet = point_fleet.traffic_for(exp, point, built, 1, None, Path(tmp))
            start = time.perf_counter()
            alone = run_alone(coupled_fleet.traffic.run, None, int(SIM_TIME_S / DT))
            alone_s = min(alone_s, time.perf_counter() - start)
            state = point_fleet.start_state(built)
            start = time.perf_counter()
            result = coupled_fleet.run(SIM_TIME_S, state=state)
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


def scenario_rows(
    sumocfg: Path, max_time_s: float, fcd: bool = False, repeats: int = 1
) -> list[dict]:
    """SUMO alone and the co-simulation on a scenario of the user's, every vehicle an agent;
    with ``fcd`` each writes its FCD too, and SUMO alone also runs without it. ``repeats``
    runs of each, alternating, the best of each counting (the co-simulation's stages are
    its best run's): on a shared machine one run of each can be minutes apart in load."""
    exp = point_fleet.traffic_experiment(scenario=str(sumocfg.resolve()), dt=DT, max_time_s=max_time_s)
    point = {"Mp": 0.1, "ts": 2.0, "amaxlat": 5.5, "steer_rate_margin": 1.0, "localization": "gps1m4hz"}
    steps = int(max_time_s / DT)
    with (
        tempfile.TemporaryDirectory() as tmp,
        mock.patch.dict(os.environ, {"PATHFLEET_CACHE": f"{tmp}/cache"}),
    ):
        point_fleet.build(exp, point, seed=1)  # SUMO's routes at insertion, once: only the fit is timed below
        point_fleet.route_set.cache_clear()
        (Path(tmp) / "cache" / "fits.sqlite").unlink(missing_ok=True)
        start = time.perf_counter()
        built = point_fleet.build(exp, point, seed=1)
        fit_s = time.perf_counter() - start
        point_fleet.route_set.cache_clear()
        start = time.perf_counter()
        built = point_fleet.build(exp, point, seed=1)
        build_s = time.perf_counter() - start
        alone_s = fcd_alone_s = coupled_s = np.inf
        for _ in range(repeats):
            coupled_fleet = point_fleet.traffic_for(exp, point, built, 1, None, Path(tmp))
            start = time.perf_counter()
            alone = run_alone(coupled_fleet.traffic.run, None, steps)
            plain_s = time.perf_counter() - start
            if fcd:  # both write FCD: SUMO alone its own, timed against the run without
                start = time.perf_counter()
                run_alone(coupled_fleet.traffic.run, Path(tmp) / "alone.fcd.xml", steps)
                with_fcd_s = time.perf_counter() - start
                if with_fcd_s < alone_s:
                    alone_s, fcd_alone_s = with_fcd_s, with_fcd_s - plain_s
                coupled_fleet.fcd_file = Path(tmp) / "coupled.fcd.xml"
            else:
                alone_s = min(alone_s, plain_s)
            state = point_fleet.start_state(built)
            start = time.perf_counter()
            run = coupled_fleet.run(max_time_s, state=state)
            if time.perf_counter() - start < coupled_s:
                coupled_s, result, stages = time.perf_counter() - start, run, coupled_fleet.traffic.stages
    vehicles = len(built.crowd.demands)
    sumo = {"system": "sumo", "vehicles": vehicles, "agents": 0, "vehicle_steps": alone["vehicle_steps"],
            "wall_s": alone_s, "fit_s": 0.0, "build_s": 0.0}  # fmt: skip
    if fcd:
        sumo["fcd_s"] = fcd_alone_s
    coupled = {"system": "pathfleet+sumo", "vehicles": vehicles, "agents": len(built.crowd.ids),
               "vehicle_steps": result.meta["vehicle_steps"], "wall_s": coupled_s, "fit_s": fit_s,
               "build_s": build_s}  # fmt: skip
    for row in (sumo, coupled):
        row["vehicle_steps_per_s"] = row["vehicle_steps"] / row["wall_s"]
        row["cost_per_vehicle_step_x_sumo"] = sumo["vehicle_steps_per_s"] / row["vehicle_steps_per_s"]
        row["run_cold_x_sumo"] = (row["fit_s"] + row["wall_s"]) / alone_s
        row["run_cached_x_sumo"] = (row["build_s"] + row["wall_s"]) / alone_s
    coupled.update({f"stage:{k}": v for k, v in stages.seconds.items()})
    if fcd:
        coupled["fcd_s"] = coupled.get("stage:FCD output", 0.0)
    return [sumo, coupled]


SCENARIO_COLUMNS = [
    ("system", "system", ""),
    ("vehicles", "vehicles", ","),
    ("agents", "agents", ","),
    ("vehicle_steps", "vehicle-steps", ","),
    ("vehicle_steps_per_s", "vehicle-steps/s", ",.0f"),
    ("wall_s", "loop [s]", ".1f"),
    ("fit_s", "fit cold [s]", ".1f"),
    ("build_s", "build cached [s]", ".1f"),
    ("cost_per_vehicle_step_x_sumo", "cost x SUMO", ".2f"),
    ("run_cold_x_sumo", "run cold x SUMO", ".2f"),
    ("run_cached_x_sumo", "run cached x SUMO", ".2f"),
]


def stage_table(row: dict) -> list[dict]:
    """The co-simulation's loop by stage: seconds and share."""
    stages = {k.split(":", 1)[1]: v for k, v in row.items() if k.startswith("stage:")}
    total = sum(stages.values())
    return [
        {"stage": k, "s": v, "share": v / total} for k, v in sorted(stages.items(), key=lambda kv: -kv[1])
    ]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--vehicles", type=int, nargs="+", default=[1000, 10_000])
    parser.add_argument("--routes", type=int, default=200, help="random routes the vehicles share")
    parser.add_argument("--repeats", type=int, default=2, help="runs of each system; the best counts")
    parser.add_argument("--scenario", type=Path, metavar="FILE.sumocfg", help="time this scenario instead")
    parser.add_argument("--max-time", type=float, default=900.0, help="with --scenario: its window [s]")
    parser.add_argument("--fcd", action="store_true", help="with --scenario: both systems write FCD")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.scenario is not None:
        if not args.scenario.is_file():
            parser.error(f"--scenario {args.scenario}: no such file; give a SUMO .sumocfg")
        rows = scenario_rows(args.scenario, args.max_time, args.fcd, args.repeats)
        columns = SCENARIO_COLUMNS + ([("fcd_s", "FCD [s]", ".2f")] if args.fcd else [])
        emit(rows, columns, args.json)
        if not args.json:
            print()
            emit(
                stage_table(rows[1]),
                [("stage", "stage", ""), ("s", "s", ".2f"), ("share", "share", ".0%")],
                False,
            )
        return 0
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
