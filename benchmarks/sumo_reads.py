"""What the coupling's libsumo calls cost SUMO, with no pathfleet code in the loop.

    python benchmarks/sumo_reads.py [--vehicles 1000 ...] [--routes 200] [--scenario FILE.sumocfg] [--json]

The same route file and options as ``benchmarks/traffic.py`` (``town`` with N vehicles on
random routes for 90 s, or a scenario as shipped for ``--max-time``), run by libsumo alone
in four ways, alternately, the best of ``--repeats`` each:

* ``plain``: ``simulationStep`` only (SUMO alone, the benchmark's peer);
* ``subscribed``: every vehicle subscribed at insertion to the three variables the coupling
  reads (speed, odometer, position), its results read every step, as the coupling did up to
  issue 23's last round;
* ``getters``: the same three values read by one getter call each, as the coupling does now;
* ``getters+setSpeed``: that, and a ``setSpeed`` and lane-change mode per vehicle as the
  coupling gives each agent's vehicle (here its own speed plus 0.3 m/s; it changes the
  traffic, so its vehicle-steps differ);
* ``coupled``: the co-simulation itself, every vehicle an agent, run once in a child process
  (after an untimed warm-up run of :data:`WARM_UP_S`) that records every command it gives
  SUMO's vehicles (speeds, lane changes, lane-change modes, lateral offsets and speeds,
  moves), step by step;
* ``replayed``: those commands given to libsumo alone, each before the step it came before,
  and the same reads as ``getters``: the same traffic as ``coupled``, to the vehicle-step and
  to the vehicles' positions at the end (``traffic_print``), with no pathfleet code between
  SUMO's steps. Its ``step_s`` against ``coupled``'s is what
  pathfleet's work between the steps costs SUMO's own step (its caches: on Ingolstadt,
  replayed in a fresh process, 10 s against 21 s inside the co-simulation).

``step_s`` is the wall time inside ``simulationStep``, ``calls_s`` the rest (for ``coupled``,
everything pathfleet does); the cost is per vehicle-step against ``plain`` in the same run.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import pickle
import sys
import tempfile
import time
from pathlib import Path

from experiments import point_fleet
from experiments.tables import emit, single_core
from fleet.traffic.coupled import START_UP_STAGE
from fleet.traffic.sumo import AGENT_LANE_CHANGE_MODE, start_with
from networks.data.make_networks import town

single_core()

MODES = ("plain", "subscribed", "getters", "getters+setSpeed", "replayed")
DT = 0.1
#: The co-simulation runs this long [s] untimed first, in the same process.
WARM_UP_S = 20.0
#: The vehicle commands the co-simulation gives SUMO (``libsumo.vehicle``'s setters it calls).
COMMANDS = ("setSpeed", "changeLane", "setLaneChangeMode", "setMaxSpeedLat", "setLateralLanePosition",
            "moveTo", "remove")  # fmt: skip


def traffic_print(s) -> float:
    """The vehicles' positions summed [m]: two runs whose traffic is the same to the
    vehicle give the same sum."""
    return float(sum(sum(s.vehicle.getPosition(v)) for v in s.vehicle.getIDList()))


def sumo_run(vehicles: int, scenario: Path | None, max_time_s: float, routes: int = 200):
    """The SUMO files and options the co-simulation would start (``SumoRun``) and its steps."""
    coupled, _, steps = co_simulation(vehicles, scenario, max_time_s, routes)
    return coupled.traffic.run, steps


def co_simulation(vehicles: int, scenario: Path | None, max_time_s: float, routes: int = 200):
    """The co-simulation the benchmark's SUMO runs stand for, every vehicle an agent (not
    started), its agents' start and its steps."""
    if scenario is not None:
        exp = point_fleet.traffic_experiment(scenario=str(scenario.resolve()), dt=DT, max_time_s=max_time_s)
        point = {"Mp": 0.1, "ts": 2.0, "amaxlat": 5.5, "steer_rate_margin": 1.0}
    else:
        exp = point_fleet.traffic_experiment(
            network=town(), agents=vehicles, depart_every_s=60.0 / vehicles, route_count=routes, dt=DT,
            max_time_s=max_time_s,
        )  # fmt: skip
        point = {"Mp": 0.05, "ts": 3.0, "agents": vehicles}
    built = point_fleet.build(exp, point, seed=1)
    coupled = point_fleet.traffic_for(exp, point, built, 1, None, Path(tempfile.mkdtemp()))
    return coupled, point_fleet.start_state(built), int(round(max_time_s / DT))


def record_coupled(setup: tuple, out: str) -> None:
    """Run the co-simulation of ``setup`` (:func:`co_simulation`'s arguments) and pickle
    to ``out`` its row and every command it gave SUMO's vehicles, as ``(steps done before it,
    name, arguments)``. Run in a child process (:func:`coupled_row`), so that the parent's
    SUMO runs share no memory with pathfleet's."""
    import libsumo

    vehicles, scenario, max_time_s, routes = setup
    warm, warm_state, warm_steps = co_simulation(vehicles, scenario, min(WARM_UP_S, max_time_s), routes)
    warm.run(warm_steps * DT, state=warm_state)  # the compiled passes loaded from disk, not in the timed loop
    coupled, state, steps = co_simulation(*setup)
    calls, clock = [], {"steps": 0, "step_s": 0.0, "vehicle_steps": 0}
    step = libsumo.simulationStep

    def timed_step(*args):
        before = time.perf_counter()
        step(*args)
        clock["step_s"] += time.perf_counter() - before
        clock["steps"] += 1
        clock["vehicle_steps"] += libsumo.vehicle.getIDCount()
        if clock["steps"] == steps:  # the last step: the traffic as it ends
            clock["traffic_print"] = traffic_print(libsumo)

    def recorded(name, command):
        def call(*args):
            calls.append((clock["steps"], name, args))
            return command(*args)

        return call

    libsumo.simulationStep = timed_step
    # The coupling calls libsumo's compiled functions where it has them (sumo.vehicle_function),
    # which libsumo's wrappers call too: those are what is recorded.
    native = getattr(libsumo, "_libsumo", None)
    for name in COMMANDS:
        owner, attribute = libsumo.vehicle, name
        if native is not None and hasattr(native, f"vehicle_{name}"):
            owner, attribute = native, f"vehicle_{name}"
        setattr(owner, attribute, recorded(name, getattr(owner, attribute)))
    coupled.run(steps * DT, state=state)
    stages = coupled.traffic.stages.seconds
    wall_s = sum(v for k, v in stages.items() if k != START_UP_STAGE)  # the loop, as the other modes time
    row = {"mode": "coupled", "vehicle_steps": clock["vehicle_steps"], "wall_s": wall_s,
           "step_s": clock["step_s"], "calls_s": wall_s - clock["step_s"],
           "traffic_print": clock.get("traffic_print", math.nan)}  # fmt: skip
    Path(out).write_bytes(pickle.dumps((row, calls)))


def coupled_row(setup: tuple) -> tuple[dict, dict]:
    """The co-simulation's row and its commands by step (:func:`record_coupled`, in a child
    process)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "calls.pickle")
        child = multiprocessing.get_context("spawn").Process(target=record_coupled, args=(setup, out))
        child.start()
        child.join()
        if child.exitcode != 0:
            raise RuntimeError(f"the co-simulation's recording run failed (exit status {child.exitcode})")
        row, calls = pickle.loads(Path(out).read_bytes())
    by_step: dict[int, list] = {}
    for k, name, args in calls:
        by_step.setdefault(k, []).append((name, args))
    return row, by_step


def time_mode(run, steps: int, mode: str, commands: dict | None = None) -> dict:
    """One run of libsumo in ``mode``: vehicle-steps and wall times; ``commands`` are the
    co-simulation's by step, for ``replayed``."""
    s = start_with(run, [])
    s.simulation.subscribe([s.VAR_DEPARTED_VEHICLES_IDS, s.VAR_ARRIVED_VEHICLES_IDS])
    variables = [s.VAR_SPEED, s.VAR_DISTANCE, s.VAR_POSITION]
    live: dict[str, None] = {}
    vehicle_steps, step_s = 0, 0.0
    start = time.perf_counter()
    try:
        for k in range(steps):
            for name, args in (commands or {}).get(k, ()):
                try:
                    getattr(s.vehicle, name)(*args)
                except s.TraCIException:  # as in the co-simulation, where it failed too
                    pass
                if name == "remove":  # SUMO reports no arrival for it
                    live.pop(args[0], None)
            before = time.perf_counter()
            s.simulationStep()
            step_s += time.perf_counter() - before
            vehicle_steps += s.vehicle.getIDCount()
            if mode == "plain":
                continue
            events = s.simulation.getSubscriptionResults()
            for vid in events.get(s.VAR_DEPARTED_VEHICLES_IDS, ()):
                live[vid] = None
                if mode == "subscribed":
                    s.vehicle.subscribe(vid, variables)
                if mode == "getters+setSpeed":
                    s.vehicle.setLaneChangeMode(vid, AGENT_LANE_CHANGE_MODE)
            for vid in events.get(s.VAR_ARRIVED_VEHICLES_IDS, ()):
                live.pop(vid, None)
            if mode == "subscribed":
                s.vehicle.getAllSubscriptionResults()
                continue
            speed, distance, position = s.vehicle.getSpeed, s.vehicle.getDistance, s.vehicle.getPosition
            values = [(speed(v), distance(v), position(v)) for v in live]
            if mode == "getters+setSpeed":
                set_speed = s.vehicle.setSpeed
                for vid, (v, _, _) in zip(live, values):
                    set_speed(vid, v + 0.3)
        wall_s = time.perf_counter() - start
        fingerprint = traffic_print(s)  # untimed: the traffic as the last step left it
    finally:
        s.close()
    return {"mode": mode, "vehicle_steps": vehicle_steps, "wall_s": wall_s, "step_s": step_s,
            "calls_s": wall_s - step_s, "traffic_print": fingerprint}  # fmt: skip


def rows_for(run, steps: int, repeats: int, label: str, setup: tuple) -> list[dict]:
    """Each mode's best of ``repeats`` (alternating), with its cost against ``plain``; the
    co-simulation (``coupled``) once."""
    coupled, commands = coupled_row(setup)
    best: dict[str, dict] = {"coupled": coupled}
    for _ in range(repeats):
        for mode in MODES:
            row = time_mode(run, steps, mode, commands if mode == "replayed" else None)
            if mode not in best or row["wall_s"] < best[mode]["wall_s"]:
                best[mode] = row
    plain = best["plain"]
    rows = []
    for mode in (*MODES, "coupled"):
        row = {"run": label, **best[mode]}
        row["us_per_vehicle_step"] = per_vehicle_step_us(row)
        row["cost_x_plain"] = row["us_per_vehicle_step"] / per_vehicle_step_us(plain)
        rows.append(row)
    return rows


def per_vehicle_step_us(row: dict) -> float:
    return 1e6 * row["wall_s"] / max(row["vehicle_steps"], 1)


COLUMNS = [
    ("run", "run", ""),
    ("mode", "mode", ""),
    ("vehicle_steps", "vehicle-steps", ","),
    ("wall_s", "wall [s]", ".2f"),
    ("step_s", "in simulationStep [s]", ".2f"),
    ("calls_s", "calls [s]", ".2f"),
    ("us_per_vehicle_step", "us/vehicle-step", ".2f"),
    ("cost_x_plain", "cost x plain", ".2f"),
]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--vehicles", type=int, nargs="+", default=[1000], help="town's vehicles")
    parser.add_argument("--routes", type=int, default=200, help="random routes town's vehicles share")
    parser.add_argument("--scenario", type=Path, metavar="FILE.sumocfg", help="a scenario instead of town")
    parser.add_argument(
        "--max-time",
        type=float,
        help="the window [s] (default: 90 on town, 900 for a scenario)",
    )
    parser.add_argument("--repeats", type=int, default=2, help="runs of each mode; the best counts")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.scenario is not None and not args.scenario.is_file():
        parser.error(f"--scenario {args.scenario}: no such file; give a SUMO .sumocfg")
    rows = []
    setups = [(n, None, args.max_time or 90.0, args.routes) for n in args.vehicles]
    if args.scenario is not None:
        setups = [(0, args.scenario, args.max_time or 900.0, args.routes)]
    for setup in setups:
        run, steps = sumo_run(*setup)
        label = setup[1].stem if setup[1] is not None else f"town {setup[0]:,}"
        rows += rows_for(run, steps, args.repeats, label, setup)
    emit(rows, COLUMNS, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
