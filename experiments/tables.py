"""Text tables and the helpers the benchmark scripts share (timing, JSON, single core)."""

from __future__ import annotations

import importlib.util
import json
import os
import time
from pathlib import Path


def format_table(rows: list[dict], columns: list[tuple[str, str, str]]) -> str:
    """Rows as an aligned text table; ``columns`` are ``(key, header, format)``. A missing
    value (``None``) shows as ``-``."""
    cells = [[h for _, h, _ in columns]]
    for row in rows:
        cells.append([_cell(row[k], f) for k, _, f in columns])
    widths = [max(len(r[i]) for r in cells) for i in range(len(columns))]
    lines = ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _cell(value, spec: str) -> str:
    if value is None:
        return "-"
    return format(value, spec) if spec else str(value)


def emit(rows: list[dict], columns, as_json: bool, notes=()) -> None:
    """Print benchmark rows as a table (and notes), or as a JSON list with ``--json``."""
    if as_json:
        print(json.dumps(rows, indent=2))
        return
    print(format_table(rows, columns))
    for note in notes:
        print(note)


def single_core() -> None:
    """Keep any BLAS-backed numpy call single-threaded, as the benchmark targets say."""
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


def load_script(path, name: str | None = None):
    """Import a script by file (the benchmarks' peers), without putting its folder on sys.path."""
    path = Path(path)
    spec = importlib.util.spec_from_file_location(name or path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
