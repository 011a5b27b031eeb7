"""Shared helpers for the benchmark scripts: timing, single-core setup, table and JSON output."""

from __future__ import annotations

import json
import os
import time

# One core: keep any BLAS-backed numpy call single-threaded, as the targets say.
for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")


def best_rate(work, units: int, repeats: int = 3, min_seconds: float = 0.3) -> float:
    """Units per second of ``work()``, best of ``repeats`` timed batches (the least disturbed)."""
    best = 0.0
    for _ in range(repeats):
        calls, start = 0, time.perf_counter()
        while True:
            work()
            calls += 1
            elapsed = time.perf_counter() - start
            if elapsed >= min_seconds:
                break
        best = max(best, calls * units / elapsed)
    return best


def emit(rows: list[dict], columns: list[tuple[str, str, str]], as_json: bool, notes: list[str] = ()) -> None:
    """Print ``rows`` as a table, or as a JSON list with ``--json``."""
    if as_json:
        print(json.dumps(rows, indent=2))
        return
    header = [h for _, h, _ in columns]
    body = [[format(r[k], f) if f else str(r[k]) for k, _, f in columns] for r in rows]
    widths = [max(len(x) for x in col) for col in zip(header, *body)]
    print("  ".join(h.rjust(w) for h, w in zip(header, widths)))
    print("  ".join("-" * w for w in widths))
    for line in body:
        print("  ".join(c.rjust(w) for c, w in zip(line, widths)))
    for note in notes:
        print(note)
