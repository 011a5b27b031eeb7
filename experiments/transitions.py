"""Continuous curvature against lines and arcs: path error and time on real networks.

    python -m experiments.transitions [--networks curvy DRT] [--routes 1000] [--json]

For each network, 1,000 random routes (seed 0), each driven by one agent of the
``passenger`` preset (0.6 rad/s steering rate) with no interactions: the same routes
fitted as G2 chains (clothoid transitions, the default) and as the thesis's line/arc
chains (``g1``), under the localization grades of :func:`fleet.sensors.localization`
and two steering-rate margins. Gains are designed for 5 % overshoot and a 3 s
settling time at 13.9 m/s and scheduled with speed, as the experiment runner does.
``DRT`` is SUMO's own city network from the eclipse-sumo wheel.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from experiments.tables import format_table
from fleet.agent import AgentParams, Controller
from fleet.fleet import Fleet, RouteGeometry
from fleet.sensors import localization
from fleet.vehicle import preset
from networks.routes import build_route, random_routes
from networks.sumo import NetworkError, RoadNetwork

BUNDLED = Path(__file__).resolve().parents[1] / "networks" / "data"
#: (geometry, localization grade, steer_rate_margin): the issue's cases.
CASES = (
    ("g2", "truth", 1.0),
    ("g2", "truth", 0.5),
    ("g2", "rtk", 0.5),
    ("g2", "gps10hz+imu", 0.5),
    ("g1", "truth", 0.5),
    ("g1", "rtk", 0.5),
)
DESIGN = {"Mp": 0.05, "ts": 3.0}
COLUMNS = [
    ("network", "network", ""),
    ("geometry", "geometry", ""),
    ("localization", "localization", ""),
    ("steer_rate_margin", "margin", ".1f"),
    ("agents", "agents", ","),
    ("p95_max_error_m", "p95 max |e| [m]", ".3f"),
    ("mean_max_error_m", "mean max |e| [m]", ".3f"),
    ("within_0_2_share", "within 0.2 m", ".3f"),
    ("mean_time_s", "mean time [s]", ".1f"),
    ("time_vs_g1", "time / g1", ".3f"),
]


def network_path(name: str) -> Path:
    if (BUNDLED / f"{name}.net.xml").exists():
        return BUNDLED / f"{name}.net.xml"
    import sumo

    return Path(sumo.SUMO_HOME) / "tools" / "game" / name / "osm.net.xml"


def fitted_routes(net: RoadNetwork, edges, geometry: str):
    out = []
    for route in edges:
        try:
            out.append(RouteGeometry.from_route(build_route(net, route, "passenger", geometry)))
        except NetworkError:
            out.append(None)  # kept in place, so both geometries drive the same routes
    return out


def drive(routes, grade: str, margin: float, seed: int = 2001) -> dict:
    """Each route driven by one agent; returns the run's figures."""
    car = preset("passenger")
    n = len(routes)
    params = AgentParams.designed(
        n, DESIGN["Mp"], DESIGN["ts"], vehicle_preset=car, steer_rate_margin=margin
    )
    sensors = localization(grade, car, seed)
    fleet = Fleet(
        routes,
        np.arange(n),
        params,
        Controller(dt=0.1),
        sensors=sensors,
        localizer=None if sensors is None else "default",
    )
    cols = fleet.run(600.0).columns
    done = cols["completed"]
    error = cols["max_cross_track_m"][done]
    return {
        "agents": int(n),
        "completed": int(done.sum()),
        "p95_max_error_m": float(np.quantile(error, 0.95)),
        "mean_max_error_m": float(error.mean()),
        "within_0_2_share": float(np.mean(error <= 0.2)),
        "mean_time_s": float(np.mean(cols["traversal_time_s"][done])),
        "traversal_time_s": cols["traversal_time_s"],
    }


def study(names, count: int = 1000, seed: int = 0) -> list[dict]:
    rows = []
    for name in names:
        net = RoadNetwork(network_path(name))
        edges = random_routes(net, count, seed)
        fitted = {g: fitted_routes(net, edges, g) for g in ("g2", "g1")}
        both = [i for i in range(count) if fitted["g2"][i] is not None and fitted["g1"][i] is not None]
        runs = {}
        for geometry, grade, margin in CASES:
            start = time.perf_counter()
            result = drive([fitted[geometry][i] for i in both], grade, margin)
            runs[geometry, grade, margin] = result
            rows.append(
                {
                    "network": name,
                    "geometry": geometry,
                    "localization": grade,
                    "steer_rate_margin": margin,
                    **{k: v for k, v in result.items() if k != "traversal_time_s"},
                    "seconds": time.perf_counter() - start,
                }
            )
        for row in rows[-len(CASES) :]:
            g1 = runs["g1", "rtk" if row["localization"] != "truth" else "truth", 0.5]
            mine = runs[row["geometry"], row["localization"], row["steer_rate_margin"]]
            same = np.isfinite(mine["traversal_time_s"]) & np.isfinite(g1["traversal_time_s"])
            row["time_vs_g1"] = float(
                mine["traversal_time_s"][same].mean() / g1["traversal_time_s"][same].mean()
            )
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--networks", nargs="+", default=["curvy", "DRT"])
    parser.add_argument("--routes", type=int, default=1000)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    rows = study(args.networks, args.routes)
    print(json.dumps(rows, indent=2) if args.json else format_table(rows, COLUMNS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
