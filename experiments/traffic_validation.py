"""Validation of the SUMO coupling against SUMO alone, on matched scenarios.

    python -m experiments.traffic_validation [--cases grid,cross ...] [--json]

Each case runs twice on the same route file and SUMO options (step length, ballistic
update, collision checks): once coupled, every vehicle a pathfleet agent with exact
localization, and once SUMO alone. Compared per case:

* ``time_ratio``: mean over vehicles that arrived in both runs of the coupled travel
  time over SUMO's (tripinfo ``duration``);
* ``arrived``: vehicles that arrived, in each run;
* ``teleports``: SUMO's teleports of stuck vehicles, in each run;
* ``overlaps_per_1000``: new body overlaps between two vehicles per 1,000 vehicles,
  counted from each run's FCD with the same check (oriented rectangles,
  :func:`fleet.traffic.bodies.overlapping_pairs`): the coupled FCD has agents at their true poses.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from experiments.tables import format_table
from fleet.traffic.bodies import centres, overlapping_pairs, pair_names

ROOT = Path(__file__).resolve().parents[1]
NETS = ROOT / "networks" / "data"


#: name -> (experiment keys); random routes on the bundled grids, SUMO's own scenarios.
CASES = {
    "grid": {"network": NETS / "grid.net.xml", "agents": 200},
    "grid_priority": {"network": NETS / "grid_priority.net.xml", "agents": 200},
    "grid_rbl": {"network": NETS / "grid_rbl.net.xml", "agents": 120},
    "cross": {"scenario": "cross"},
    "grid6": {"scenario": "grid6"},
    "fkk_in": {"scenario": "fkk_in"},
    "corridor": {"scenario": "corridor"},
    # Real cities as shipped (RESCO's cuts in the sumo-rl wheel), 15 minutes of their demand.
    "cologne8": {"resco": "cologne8/cologne8.sumocfg"},
    "cologne3": {"resco": "cologne3/cologne3.sumocfg"},
    "ingolstadt21": {"resco": "ingolstadt21/ingolstadt21.sumocfg"},
    # make test's real city: Ingolstadt's first five minutes (multi-lane links, buses).
    "ingolstadt21_5min": {"resco": "ingolstadt21/ingolstadt21.sumocfg", "max_time_s": 300.0},
    "cologne8_5min": {"resco": "cologne8/cologne8.sumocfg", "max_time_s": 300.0},
}
#: The cases of ``make test``'s and the README's table (the real cities take minutes each).
DEFAULT_CASES = ("grid", "grid_priority", "grid_rbl", "cross", "grid6", "fkk_in", "corridor")
COLUMNS = [
    ("case", "case", ""),
    ("vehicles", "vehicles", ""),
    ("time_ratio", "time ratio", ".3f"),
    ("arrived_sumo", "arrived SUMO", ""),
    ("arrived_coupled", "arrived coupled", ""),
    ("teleports_sumo", "teleports SUMO", ""),
    ("teleports_coupled", "teleports coupled", ""),
    ("overlaps_per_1000_sumo", "overlaps/1000 SUMO", ".1f"),
    ("overlaps_per_1000_coupled", "overlaps/1000 coupled", ".1f"),
    ("sumo_collisions_sumo", "SUMO collisions SUMO", ""),
    ("sumo_collisions_coupled", "SUMO collisions coupled", ""),
    ("separation_p99_m", "separation p99 [m]", ".2f"),
    ("sumo_driven", "SUMO-driven", ""),
]


#: The agents' setting: gains for 10 % overshoot and a 2 s settling time, and the vehicle
#: SUMO's network assumes. netconvert gives each junction's internal lanes the speed of a
#: 5.5 m/s^2 turn (``--junctions.limit-turn-speed``), and SUMO's vehicles steer at once:
#: the matched agent turns at that lateral acceleration and plans at its full steering
#: rate, so that what differs between the runs is the traffic, not the car. Localization
#: is exact.
MATCHED_POINT = {"Mp": 0.1, "ts": 2.0, "amaxlat": 5.5, "steer_rate_margin": 1.0, "localization": "truth"}


def experiment(case: str):
    """The :class:`~experiments.run_spec.RunSpec` of a case, as a sweep hands one to a run."""
    from experiments.config import RESCO_PREFIX, SUMO_PREFIX, scenario_path
    from experiments.point_fleet import traffic_experiment

    spec = CASES[case]
    game = f"{SUMO_PREFIX}tools/game/{spec.get('scenario')}.sumocfg"
    scenario = str(scenario_path(ROOT, game)) if "scenario" in spec else None
    if "resco" in spec:
        scenario = str(scenario_path(ROOT, RESCO_PREFIX + spec["resco"]))
    return traffic_experiment(
        network=spec.get("network", ""), scenario=scenario, agents=spec.get("agents", 100),
        max_time_s=spec.get("max_time_s", 900.0),
    )  # fmt: skip


def run_case(case: str, work: Path, point: dict | None = None) -> dict:
    """A case coupled and SUMO alone, compared."""
    from experiments import point_fleet
    from experiments.run_spec import CoupledOutputs
    from fleet.traffic.alone import run_alone

    exp = experiment(case)
    point = point or {**MATCHED_POINT, "agents": exp.agents}
    built = point_fleet.build(exp, point, seed=1)
    crowd, routes, car = built.crowd, built.routes, built.car
    outputs = CoupledOutputs(fcd=work / "coupled.fcd.xml", tripinfo=work / "coupled.tripinfo.xml")
    result, coupled = point_fleet.run_in_traffic(exp, point, built, 1, outputs, work)
    run = coupled.traffic.run
    alone_run = type(run)(**{**run.__dict__, "tripinfo_file": work / "alone.tripinfo.xml", "fcd_file": None})
    alone = run_alone(alone_run, work / "alone.fcd.xml", int(exp.max_time_s / exp.dt) + 10)
    bodies = _bodies(crowd, routes, car)
    coupled_trips, alone_trips = _trips(outputs.tripinfo), _trips(work / "alone.tripinfo.xml")
    both = sorted(set(coupled_trips) & set(alone_trips))
    ratio = np.array([coupled_trips[v] / alone_trips[v] for v in both]) if both else np.array([np.nan])
    return {
        "case": case,
        "vehicles": len(crowd.demands),
        "agents": len(crowd.ids),
        "time_ratio": float(np.mean(ratio)),
        "time_ratio_p5": float(np.percentile(ratio, 5)),
        "time_ratio_p95": float(np.percentile(ratio, 95)),
        "arrived_sumo": len(alone_trips),
        "arrived_coupled": len(coupled_trips),
        "teleports_sumo": alone["teleports"],
        "teleports_coupled": result.meta["teleports"],
        "overlaps_per_1000_sumo": overlaps_per_1000(work / "alone.fcd.xml", bodies),
        "overlaps_per_1000_coupled": overlaps_per_1000(outputs.fcd, bodies),
        "overlap_events_during_run": result.collision_events,
        "lost": int(np.sum(np.asarray(result.columns["reason"]) == "lost")),
        "sumo_collisions_sumo": alone["sumo_collisions"],
        "sumo_collisions_coupled": result.meta["sumo_collisions"],
        "sumo_driven": len(routes.sumo_driven),
        "resyncs": result.meta["resyncs"],
        "resyncs_refused": result.meta["resyncs_refused"],
        **{k: result.meta[k] for k in ("separation_p50_m", "separation_p99_m", "separation_max_m")},
    }


def _bodies(crowd, routes, car) -> dict:
    """Each vehicle's (length, width), from its vType (the preset's if it gives none)."""
    out = {}
    for d in crowd.demands:
        vtype = routes.vtypes.get(d.vtype, {})
        out[d.id] = (float(vtype.get("length", car.length)), float(vtype.get("width", car.width)))
    return out


def _trips(file: Path) -> dict:
    """Each arrived vehicle's travel time [s] from a tripinfo file."""
    if not Path(file).exists():
        return {}
    return {t.get("id"): float(t.get("duration")) for t in ET.parse(file).getroot().iter("tripinfo")}


def overlaps_per_1000(fcd: Path, bodies: dict) -> float:
    """New body overlaps between two vehicles per 1,000 vehicles, from an FCD file."""
    events, previous, seen = 0, set(), set()
    for _, elem in ET.iterparse(fcd, events=("end",)):
        if elem.tag != "timestep":
            continue
        rows = elem.findall("vehicle")
        ids = [r.get("id") for r in rows]
        seen.update(ids)
        now = set()
        if len(rows) > 1:
            fx = np.array([float(r.get("x")) for r in rows])
            fy = np.array([float(r.get("y")) for r in rows])
            heading = np.radians(90.0 - np.array([float(r.get("angle")) for r in rows]))
            dims = np.array([bodies.get(v, (5.0, 1.8)) for v in ids])
            cx, cy = centres(fx, fy, heading, dims[:, 0])
            i, j = overlapping_pairs(cx, cy, heading, dims[:, 0], dims[:, 1])
            now = set(pair_names(ids, i, j))
        events += len(now - previous)
        previous = now
        elem.clear()
    return 1000.0 * events / max(len(seen), 1)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    choices = ", ".join(CASES)
    parser.add_argument("--cases", default=",".join(DEFAULT_CASES), help=f"comma-separated, of {choices}")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    rows = []
    for case in args.cases.split(","):
        with tempfile.TemporaryDirectory() as tmp:
            rows.append(run_case(case, Path(tmp)))
    print(json.dumps(rows, indent=2) if args.json else format_table(rows, COLUMNS))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
