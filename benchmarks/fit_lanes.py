"""Time to fit every lane and internal lane of a network, beside libsumo loading it.

    python benchmarks/fit_lanes.py [NET.xml] [--json]

Default network: SUMO's own DRT city network (``sumo/tools/game/DRT/osm.net.xml``
in the eclipse-sumo wheel). Each lane's polyline is fitted on its own at the
passenger car's minimum radius (lane tolerance on normal lanes, junction tolerance
on internal ones), each the best of three passes, once as the default G2 chain (clothoid transitions for the
passenger car's steering rate) and once as the thesis's line/arc chain (``g1``).
The peer is libsumo starting a simulation on the same file (parsing and building
it), timed in the same run.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from experiments.tables import emit, single_core
from fleet.vehicle import preset
from networks.fit import Transitions, fit_polyline
from networks.sumo import load

single_core()


def drt_network() -> Path:
    import sumo

    return Path(sumo.SUMO_HOME) / "tools" / "game" / "DRT" / "osm.net.xml"


def fit_all(net_path: Path, transitions, repeats: int = 3) -> tuple[float, int, int, float]:
    net = load(net_path)
    shapes = [
        (np.asarray(lane.getShape())[:, :2], edge.getFunction() == "internal")
        for edge in net.getEdges(withInternal=True)
        for lane in edge.getLanes()
    ]
    radius = preset("passenger").min_radius
    best = np.inf
    for _ in range(repeats):  # the least disturbed of a few passes: the machine is shared
        start = time.perf_counter()
        segments = 0
        for points, internal in shapes:
            if len(points) < 2 or np.hypot(*(points[-1] - points[0])) < 1e-6 and len(points) == 2:
                continue
            fit = fit_polyline(
                points, np.full(len(points), internal), radius, measure=False, transitions=transitions
            )
            segments += len(fit.path)
        best = min(best, time.perf_counter() - start)
    return best, len(shapes), segments, radius


def libsumo_load(net_path: Path, repeats: int = 3) -> float:
    import libsumo

    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        libsumo.start(["sumo", "-n", str(net_path), "--no-step-log", "--no-warnings", "--end", "1"])
        best = min(best, time.perf_counter() - start)
        libsumo.close()
    return best


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("net", nargs="?", type=Path, default=None)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    net_path = args.net or drt_network()
    fits = {
        geometry: fit_all(net_path, transitions)
        for geometry, transitions in (
            ("g2", Transitions.for_vehicle(preset("passenger"))),
            ("g1", None),
        )
    }
    load_s = libsumo_load(net_path)
    rows = [
        {
            "system": f"pathfleet-fit-all-lanes-{geometry}",
            "network": net_path.name,
            "lanes": lanes,
            "segments": segments,
            "seconds": fit_s,
            "ratio_to_libsumo_load": fit_s / load_s,
        }
        for geometry, (fit_s, lanes, segments, radius) in fits.items()
    ]
    rows.append(
        {
            "system": "libsumo-load",
            "network": net_path.name,
            "lanes": rows[0]["lanes"],
            "segments": 0,
            "seconds": load_s,
            "ratio_to_libsumo_load": 1.0,
        }
    )
    columns = [
        ("system", "system", ""),
        ("network", "network", ""),
        ("lanes", "lanes", ","),
        ("segments", "segments", ","),
        ("seconds", "seconds", ".3f"),
        ("ratio_to_libsumo_load", "x libsumo load", ".2f"),
    ]
    emit(rows, columns, args.json, [f"min radius {preset('passenger').min_radius:.2f} m (passenger)"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
