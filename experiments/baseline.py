"""SUMO alone on an experiment's own demand: the traffic baseline, run once and cached.

A traffic engineer checks a coupled run against SUMO alone on the same scenario. For an
experiment with SUMO's traffic and a demand of its own (a ``.sumocfg``, or a network and
route files), pathfleet runs SUMO alone once on those files as shipped, with the options
of its coupled runs (:class:`fleet.traffic.sumo.SumoRun`: step length, window, ballistic
update, ``--lanechange.duration``, collision checks) and the experiment's seed, in a
child process (a native crash there loses nothing). It measures what the coupled runs
report, in the same way: each vehicle's travel time (tripinfo's ``duration``: arrival
less actual departure), teleports, SUMO's collisions as episodes, and body-overlap
episodes between vehicles (:func:`fleet.traffic.bodies.overlapping_pairs` on SUMO's poses) per
1,000 vehicle-km.

The result is cached under ``$PATHFLEET_CACHE`` (default ``~/.cache/pathfleet``,
:func:`cache_root`) by the
SHA-256 of every input file, the options and :data:`BASELINE_VERSION`: a second
experiment on the same scenario reuses it, and an edited file makes a new one.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: Bumped whenever a change here changes what the baseline measures.
BASELINE_VERSION = 2  # 2: each vehicle's lanes (``lanes``)
#: SUMO alone must finish within this [s] (a city's hour runs in minutes).
TIMEOUT_S = 3600.0


def cache_root() -> Path:
    """Where pathfleet keeps what it runs SUMO alone for: ``$PATHFLEET_CACHE``, else
    ``$XDG_CACHE_HOME/pathfleet`` (default ``~/.cache/pathfleet``)."""
    given = os.environ.get("PATHFLEET_CACHE")
    if given:
        return Path(given)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "pathfleet"


def cache_dir() -> Path:
    """Where baselines are kept: :func:`cache_root`'s ``sumo-alone``."""
    return cache_root() / "sumo-alone"


def content_key(files, options, version: int) -> str:
    """A cache key from every input file's contents, the options and a version."""
    from experiments.runner import file_digest

    blob = {"files": [file_digest(f) for f in files], "options": options, "version": version}
    return hashlib.sha256(json.dumps(blob, sort_keys=True).encode()).hexdigest()[:16]


def write_cached(file: Path, value: dict) -> None:
    """Keep ``value`` as ``file``, whole or not at all: a parallel worker may read it.
    Where nothing can be kept (a read-only home, a cache path that is a file), nothing is:
    the next run computes it again."""
    tmp = file.with_name(f".{file.stem}.{os.getpid()}.tmp")
    try:
        file.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_text(json.dumps(value))
        os.replace(tmp, file)
    except OSError:
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)


def read_cached(file: Path) -> dict | None:
    """A cached entry, or ``None`` when there is none; a damaged one is removed, to be redone."""
    if not file.exists():
        return None
    try:
        return json.loads(file.read_text())
    except (OSError, json.JSONDecodeError):
        file.unlink(missing_ok=True)
        return None


def baseline_spec(spec) -> dict | None:
    """What SUMO alone runs for an experiment's :class:`~experiments.run_spec.RunSpec`: its
    network, route and additional files, window, step and seed, as the cache records them;
    ``None`` without traffic or without a demand of its own (random routes are
    pathfleet's, not a scenario's)."""
    if not spec.interactions:
        return None
    window = spec.max_time_s
    source = spec.routes
    if source.scenario is not None:
        cfg = source.scenario
        net, routes, additional, begin = cfg.net_file, cfg.route_files, cfg.additional_files, cfg.begin
        end = min(cfg.end, cfg.begin + window + 1.0)  # as the coupled run's window
    elif source.files:
        net, routes, additional, begin, end = source.network, source.files, [], 0.0, window + 1.0
    else:
        return None
    return {
        "net": str(net),
        "routes": [str(f) for f in routes],
        "additional": [str(f) for f in additional],
        "begin": float(begin),
        "end": float(end),
        "dt": float(spec.dt),
        "seed": int(spec.seed) % 2**31,
    }


def cache_key(spec: dict) -> str:
    """The baseline's key: every input file's contents, the options and the version."""
    files = [spec["net"], *spec["routes"], *spec["additional"]]
    return content_key(files, {k: spec[k] for k in ("begin", "end", "dt", "seed")}, BASELINE_VERSION)


def sumo_alone(spec: dict, say=None) -> dict:
    """The baseline of ``spec`` (:func:`baseline_spec`), from the cache or run now:
    ``{"key", "cached", "durations" (vehicle id -> s), "lanes" (vehicle id -> edge -> the
    lane index it left each edge of more than one lane from), "departed", "arrived",
    "teleports", "sumo_collisions", "overlap_events", "vehicle_km",
    "overlaps_per_1000_km", "wall_s"}``."""
    key = cache_key(spec)
    file = cache_dir() / f"{key}.json"
    cached = read_cached(file)
    if cached is not None:  # the same contents elsewhere (another checkout): this spec's paths
        return {**cached, "spec": spec, "cached": True}
    if say:
        window = spec["end"] - spec["begin"]
        say(f"SUMO alone on {Path(spec['routes'][0]).name}, {window:g} s: the baseline, once")
    with tempfile.TemporaryDirectory(prefix="pathfleet-baseline-") as work:
        out = Path(work) / "baseline.json"
        done = subprocess.run(
            [sys.executable, "-m", "experiments.baseline", json.dumps(spec), str(out)],
            capture_output=True, text=True, timeout=TIMEOUT_S, cwd=Path(__file__).resolve().parents[1],
        )  # fmt: skip
        if done.returncode != 0 or not out.exists():
            lines = [line for line in (done.stderr or "").splitlines() if line.strip()]
            why = lines[-1] if lines else f"exit status {done.returncode}"
            raise RuntimeError(f"{spec['routes'][0]}: SUMO alone (the baseline) failed: {why}")
        result = {**json.loads(out.read_text()), "key": key}
    write_cached(file, result)
    return {**result, "cached": False}


def summary(baseline: dict) -> dict:
    """A baseline without its per-vehicle times and lanes: what the manifest records."""
    return {k: v for k, v in baseline.items() if k not in ("durations", "lanes")}


def measure(spec: dict) -> dict:
    """SUMO alone on ``spec`` (:func:`fleet.traffic.alone.run_alone`, measuring), in this process."""
    from fleet.traffic.alone import run_alone
    from fleet.traffic.sumo import SumoRun

    run = SumoRun(Path(spec["net"]), ",".join(spec["routes"]), [Path(f) for f in spec["additional"]],
                  begin=spec["begin"], end=spec["end"], dt=spec["dt"], seed=spec["seed"])  # fmt: skip
    start = time.perf_counter()
    steps = math.ceil((spec["end"] - spec["begin"]) / spec["dt"] - 1e-9)
    alone = run_alone(run, None, steps, measure=True, extra=["--ignore-route-errors", "true"])
    keep = ("durations", "lanes", "departed", "arrived", "teleports", "sumo_collisions", "overlap_events",
            "vehicle_km", "overlaps_per_1000_km")  # fmt: skip
    return {**{k: alone[k] for k in keep}, "wall_s": time.perf_counter() - start, "spec": spec}


if __name__ == "__main__":  # the child process of :func:`sumo_alone`
    out = Path(sys.argv[2])
    out.write_text(json.dumps(measure(json.loads(sys.argv[1]))))
