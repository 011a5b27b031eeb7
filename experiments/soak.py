"""The soak: real city scenarios as shipped, every vehicle an agent, against SUMO alone.

``python -m experiments.soak experiments/soak/*.toml [--out DIR] [--workers N] [--json]``
runs each experiment (a ``.sumocfg`` with its own demand) into ``DIR/<name>``, resuming,
then SUMO alone on the same ``.sumocfg`` over the same window, its own options and step
length as the experiment's, and prints per run: crashes and refusals, the vehicles
skipped against SUMO alone's (vehicles that depart before the scenario begins, which
SUMO drops too, apart), arrivals against SUMO alone's and the wall time.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd

from experiments.tables import format_table

COLUMNS = [
    ("scenario", "scenario", ""),
    ("localization", "localization", ""),
    ("vehicles", "vehicles", ""),
    ("agents", "agents", ""),
    ("sumo_driven", "SUMO-driven", ""),
    ("failed", "crashed/failed", ""),
    ("skipped", "skipped", ""),
    ("skipped_alone", "skipped alone", ""),
    ("before_begin", "before begin", ""),
    ("arrived", "arrived", ""),
    ("arrived_alone", "arrived alone", ""),
    ("arrived_share", "arrived / alone", ".3f"),
    ("overlaps_per_1000", "overlaps/1000", ".1f"),
    ("sumo_collisions", "SUMO collisions", ""),
    ("separation_p99_m", "separation p99 [m]", ".2f"),
    ("separation_along_p99_m", "along p99 [m]", ".2f"),
    ("separation_beyond_share", "beyond 1 m", ".4f"),
    ("lanes_as_alone", "lanes as alone", ".3f"),
    ("time_ratio_vs_alone", "time / alone", ".3f"),
    ("wall_s", "wall [s]", ".0f"),
]


def sumo_alone(sumocfg: Path, begin: float, end: float, dt: float, seed: int) -> dict:
    """SUMO alone on a scenario's own ``.sumocfg`` over ``[begin, end]`` with step ``dt``:
    vehicles inserted, arrived (tripinfo) and the trips SUMO could not route."""
    with tempfile.TemporaryDirectory() as tmp:
        tripinfo = Path(tmp) / "tripinfo.xml"
        args = ["-c", str(sumocfg), "--begin", f"{begin:g}", "--end", f"{end:g}", "--step-length", f"{dt:g}"]
        args += ["--seed", str(seed), "--no-step-log", "true", "--tripinfo-output", str(tripinfo)]
        args += ["--ignore-route-errors", "true", "--duration-log.statistics", "true"]
        sumo = str(Path(sys.executable).parent / "sumo")
        done = subprocess.run([sumo, *args], capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{sumocfg}: SUMO alone failed: {done.stderr.strip().splitlines()[-1:]}")
        text = done.stdout + done.stderr
        unroutable = sum(1 for line in text.splitlines() if "No connection between edge" in line)
        inserted = next((int(line.split()[1]) for line in text.splitlines()
                         if line.strip().startswith("Inserted:")), None)  # fmt: skip
        durations = _durations(tripinfo)
    return {"inserted": inserted, "arrived": len(durations), "unroutable": unroutable, "durations": durations}


def _durations(tripinfo: Path) -> dict:
    return {t.get("id"): float(t.get("duration")) for t in ET.parse(tripinfo).getroot().iter("tripinfo")}


def _time_ratio(tripinfo: Path, alone: dict) -> float:
    """Mean per-vehicle travel time against SUMO alone's, over vehicles that arrived in both."""
    if not tripinfo.exists():
        return float("nan")
    mine = _durations(tripinfo)
    both = sorted(set(mine) & set(alone))
    return sum(mine[v] / alone[v] for v in both) / len(both) if both else float("nan")


def _lanes_as_alone(df) -> float:
    """The share of agents' edges of more than one lane on which the path leaves the edge
    from the lane SUMO alone's vehicle left it from (``alone_lanes_agree``); NaN for a run
    written before it was measured."""
    if "alone_lane_edges" not in df:
        return float("nan")
    edges = int(df["alone_lane_edges"].sum())
    return int(df["alone_lanes_agree"].sum()) / edges if edges else float("nan")


def _separation(df) -> dict:
    """A run's separation figures beyond its p99: the p99 along the agent's heading, the
    share of agent-steps beyond 1 m and the lanes with the most of them; NaN and none for
    a run written before they were measured."""

    def first(name, default):
        return df[name].iloc[0] if name in df else default

    return {
        "separation_along_p99_m": float(first("separation_along_p99_m", float("nan"))),
        "separation_beyond_share": float(first("separation_beyond_share", float("nan"))),
        "separation_beyond_lanes": json.loads(first("separation_beyond_lanes", "{}")),
    }


def beyond_lines(rows: list[dict], named: int = 3) -> list[str]:
    """Per run, the lanes with the most agent-steps more than 1 m from their vehicles."""
    lines = []
    for row in rows:
        lanes = list(row["separation_beyond_lanes"].items())[:named]
        if lanes:
            text = ", ".join(f"{lane} ({steps:,})" for lane, steps in lanes)
            lines.append(f"{row['scenario']} {row['localization']}: {text}")
    return lines


def soak_rows(exp_file: Path, out: Path, workers: int) -> list[dict]:
    """One experiment run (resumed) and compared with SUMO alone, a row per run."""
    from experiments.config import load_experiment
    from experiments.runner import row_files, run_experiment

    exp = load_experiment(exp_file)
    folder = out / exp.name
    counts = run_experiment(exp, folder, workers=workers, progress=False, say=lambda *_: None)
    manifest = json.loads((folder / "manifest.json").read_text())
    cfg = exp.sumo_config
    end = min(cfg.end, cfg.begin + exp.max_time_s)
    alone = sumo_alone(exp.scenario, cfg.begin, end, exp.dt, exp.seed)
    skipped = [s["reason"] for s in manifest.get("skipped", [])]
    early = sum(1 for why in skipped if "before the scenario begins" in why)  # SUMO alone drops them too
    rows = []
    for file in row_files(folder / "runs"):
        df = pd.read_parquet(file)
        tripinfo = file.with_name(file.stem + ".tripinfo.xml")
        arrived = (len(list(ET.parse(tripinfo).getroot().iter("tripinfo"))) if tripinfo.exists()
                   else int(df["completed"].sum()))  # fmt: skip
        departed = max(int(df["depart_s"].notna().sum()), 1)
        rows.append({
            "scenario": exp.name, "localization": df["localization"].iloc[0],
            "vehicles": len(df) + len(manifest.get("sumo_driven", [])) + len(manifest.get("skipped", [])),
            "agents": int(df["agents"].iloc[0]), "sumo_driven": len(manifest.get("sumo_driven", [])),
            "failed": counts["failed"], "skipped": len(skipped) - early, "before_begin": early,
            "skipped_alone": alone["unroutable"], "arrived": arrived, "arrived_alone": alone["arrived"],
            "arrived_share": arrived / max(alone["arrived"], 1), "wall_s": float(df["run_seconds"].iloc[0]),
            "resyncs": int(df["resyncs"].iloc[0]), "resyncs_refused": int(df["resyncs_refused"].iloc[0]),
            "overlaps_per_1000": 1000.0 * df["collision_events"].iloc[0] / departed,
            "sumo_collisions": int(df["sumo_collisions"].iloc[0]),
            "separation_p99_m": float(df["separation_p99_m"].iloc[0]), **_separation(df),
            "lanes_as_alone": _lanes_as_alone(df),
            "time_ratio_vs_alone": _time_ratio(tripinfo, alone["durations"]),
            "warning": df["warning"].iloc[0],
        })  # fmt: skip
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("experiments", nargs="+", type=Path, metavar="EXP.toml", help="scenario experiments")
    parser.add_argument("--out", type=Path, default=Path("results/soak"), help="default results/soak")
    parser.add_argument("--workers", type=int, default=2, help="runs at once (default 2)")
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")
    args = parser.parse_args(argv)
    rows = [row for file in args.experiments for row in soak_rows(file, args.out, args.workers)]
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        print(format_table(rows, COLUMNS))
        lines = beyond_lines(rows)
        if lines:
            print("\nagent-steps more than 1 m from their SUMO vehicles, the lanes with the most:")
            print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
