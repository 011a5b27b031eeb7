"""Control-step compute time of the truck's drive loop, p50 and p99, with the thesis loop as peer.

    python benchmarks/drive_loop.py [--json]

Two rows. ``in HIL``: every cycle of the built-in HIL example (RC10T3, Appendix C path,
0.02 m / 10 Hz receiver) over pseudo-terminals at twice real time: port reads, NMEA
parsing, the default EKF, the control law, servo writes; the simulated truck shares
the Python process (and its lock), as no real truck would. ``replayed``: the same
cycles again, fed the bytes the HIL run read from its ports, with no truck beside
them: the control step's own compute. Target: 1 ms or less per 50 ms cycle. The peer,
timed in the same run, is one step of the scalar Appendix C loop.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import fleet.hardware.drive as drive_module
from experiments.tables import emit, load_script
from fleet.hardware.hil import run_hil

thesis_loop = load_script(Path(__file__).resolve().parent / "thesis_loop.py")


class _Replay:
    """A port that hands back, one cycle at a time, the bytes a real port delivered."""

    def __init__(self, chunks):
        self.chunks = list(chunks)

    @property
    def in_waiting(self):
        return len(self.chunks[0]) if self.chunks else 0

    def read(self, _n):
        return self.chunks.pop(0) if self.chunks else b""


class _Sink:
    def write(self, *_):
        pass


def replay_cycles(gps_chunks, encoder_chunks, repeats=5) -> np.ndarray:
    """Seconds per cycle of fresh drives fed the recorded bytes (best of ``repeats`` per cycle)."""
    best = None
    for _ in range(repeats):
        drive = drive_module.Drive(
            drive_module.example_config(), _Replay(gps_chunks), _Replay(encoder_chunks), _Sink()
        )
        times = []
        for _ in range(len(gps_chunks)):
            start = time.perf_counter()
            try:
                drive.cycle()
            except drive_module.Stop:
                break
            times.append(time.perf_counter() - start)
        t = np.array(times)
        best = t if best is None else np.minimum(best[: t.size], t[: best.size])
    return best


def recorded_hil():
    """The HIL example's run: its summary, each cycle's compute [ms] and the bytes each
    cycle read from the GPS and encoder ports."""
    captured = {}

    class Recorded(drive_module.Drive):
        """Keeps what each cycle read from each port, for the replay."""

        def _read(self, port):
            data = super()._read(port)
            captured.setdefault(id(port), []).append(data)
            return data

        def run(self, max_time=120.0):
            captured["ports"] = (id(self.gps_port), id(self.encoder_port))
            out = super().run(max_time)
            captured["compute"] = np.array(self.compute_s)
            return out

    original = drive_module.Drive
    drive_module.Drive = Recorded
    try:
        summary, _ = run_hil(drive_module.example_config(), time_scale=2.0, max_time=40.0)
    finally:
        drive_module.Drive = original
    gps, encoders = (captured[port] for port in captured["ports"])
    return summary, captured["compute"] * 1e3, gps, encoders


def peer_step_ms(repeats: int = 20):
    """Milliseconds per step of the scalar Appendix C loop, and the steps timed."""
    steps, _ = thesis_loop.run(thesis_loop.APPENDIX_C)
    start = time.perf_counter()
    for _ in range(repeats):
        thesis_loop.run(thesis_loop.APPENDIX_C)
    return (time.perf_counter() - start) / (repeats * steps) * 1e3, steps * repeats


def timing_row(system: str, ms: np.ndarray, completed: bool) -> dict:
    return {
        "system": system,
        "cycles": int(ms.size),
        "p50_ms": float(np.percentile(ms, 50)),
        "p99_ms": float(np.percentile(ms, 99)),
        "max_ms": float(ms.max()),
        "completed": completed,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    summary, compute, gps, encoders = recorded_hil()
    replay = replay_cycles(gps, encoders) * 1e3
    peer_ms, peer_steps = peer_step_ms()
    nan = float("nan")
    rows = [
        timing_row("pathfleet drive loop, in HIL", compute, summary["completed"]),
        timing_row("pathfleet drive loop, replayed", replay, summary["completed"]),
        {
            "system": "scalar Appendix C step",
            "cycles": peer_steps,
            "p50_ms": peer_ms,
            "p99_ms": nan,
            "max_ms": nan,
            "completed": True,
        },  # fmt: skip
    ]
    columns = [
        ("system", "system", ""),
        ("cycles", "cycles", ","),
        ("p50_ms", "p50 [ms]", ".3f"),
        ("p99_ms", "p99 [ms]", ".3f"),
        ("max_ms", "max [ms]", ".3f"),
    ]
    emit(rows, columns, args.json, ["target: p99 <= 1 ms per 50 ms cycle"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
