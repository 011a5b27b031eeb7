"""Control-step compute time of the truck's drive loop, p50 and p99, with the thesis loop as peer.

    python benchmarks/drive_loop.py [--json]

Runs the built-in HIL example (RC10T3, Appendix C path, 0.02 m / 10 Hz receiver) over
pseudo-terminals at twice real time and times every cycle of the drive loop: port
reads, NMEA parsing, the default EKF, the agent's control law and the servo writes.
The target is 1 ms or less at the 20 Hz control rate. The peer, timed in the same
run, is one step of the scalar Appendix C loop (benchmarks/thesis_loop.py).
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import time
from pathlib import Path

_HERE = Path(__file__).resolve().parent
sys.path = [p for p in sys.path if Path(p or ".").resolve() != _HERE]


def _sibling(name):
    spec = importlib.util.spec_from_file_location(name, _HERE / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


import numpy as np  # noqa: E402

import fleet.hardware.drive as drive_module  # noqa: E402
from fleet.hardware.hil import run_hil  # noqa: E402

_common = _sibling("_common")
thesis_loop = _sibling("thesis_loop")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    captured = {}

    class Timed(drive_module.Drive):
        def run(self, max_time=120.0):
            out = super().run(max_time)
            captured["compute"] = np.array(self.compute_s)
            return out

    original = drive_module.Drive
    drive_module.Drive = Timed
    try:
        summary, _ = run_hil(drive_module.example_config(), time_scale=2.0, max_time=40.0)
    finally:
        drive_module.Drive = original
    compute = captured["compute"] * 1e3
    steps, _ = thesis_loop.run(thesis_loop.APPENDIX_C)
    start = time.perf_counter()
    for _ in range(20):
        thesis_loop.run(thesis_loop.APPENDIX_C)
    peer_ms = (time.perf_counter() - start) / (20 * steps) * 1e3
    rows = [
        {
            "system": "pathfleet drive loop",
            "cycles": int(compute.size),
            "p50_ms": float(np.percentile(compute, 50)),
            "p99_ms": float(np.percentile(compute, 99)),
            "max_ms": float(compute.max()),
            "completed": summary["completed"],
        },
        {
            "system": "scalar Appendix C step",
            "cycles": steps * 20,
            "p50_ms": peer_ms,
            "p99_ms": float("nan"),
            "max_ms": float("nan"),
            "completed": True,
        },
    ]
    columns = [
        ("system", "system", ""),
        ("cycles", "cycles", ","),
        ("p50_ms", "p50 [ms]", ".3f"),
        ("p99_ms", "p99 [ms]", ".3f"),
        ("max_ms", "max [ms]", ".3f"),
    ]
    _common.emit(rows, columns, args.json, ["target: p99 <= 1 ms per 50 ms cycle"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
