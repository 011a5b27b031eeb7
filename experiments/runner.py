"""Run an experiment: every grid point as a fleet run, one parquet file each, resumable.

A run's id hashes the whole resolved experiment that makes its rows: the network's and
a route file's contents, the routes, fleet, vehicle, ``dt``, ``max_time_s``, seeds,
geometry, every agent setting of the point, and the results version of this code.
Its seed derives from the experiment seed and that id, so the same file gives the
same runs, bit for bit, on local processes or on Dask. A run's parquet file is
written to a temporary name and renamed, so a file that exists is complete;
rerunning skips those. The folder's ``manifest.json`` is written once; a folder that
holds another experiment's runs is refused, naming what differs. A run that fails
writes ``<id>.error.json``, its reason reaches the console, and the others land.
SIGINT and SIGTERM stop the sweep cleanly: completed runs stay, no partial file is
left, and the command that resumes is printed.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import signal
import subprocess
import tempfile
import time
import traceback
from collections import Counter
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from importlib import metadata
from pathlib import Path

from experiments.config import ConfigError, Experiment

RUNS = "runs"
#: Bumped whenever a change to the code changes the rows a run gives.
RESULTS_VERSION = 2


class Interrupted(BaseException):
    """SIGINT or SIGTERM during a sweep; ``code`` is the exit status (130 or 143). A
    BaseException, like KeyboardInterrupt, so that a run's failure guard lets it through."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.code = 128 + signum


def file_digest(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def identity(exp: Experiment) -> dict:
    """Everything besides a point's own settings that decides its rows, normalized."""
    routes = dict(exp.routes)
    if "file" in routes:
        routes["file_sha256"] = [file_digest(f) for f in routes["file"]]
        routes["file"] = [Path(f).name for f in routes["file"]]
    scenario = None
    if exp.scenario:
        from networks.scenario import read_sumocfg

        cfg = read_sumocfg(exp.scenario)
        files = [cfg.file, *cfg.route_files, *cfg.additional_files]
        scenario = {"file": cfg.file.name, "sha256": [file_digest(f) for f in files]}
    return {
        "network": exp.network.name,
        "network_sha256": file_digest(exp.network),
        "scenario": scenario,
        "output": exp.output,
        "routes": routes,
        "fleet": exp.fleet,
        "geometry": exp.geometry,
        "dt": exp.dt,
        "max_time_s": exp.max_time_s,
        "seed": exp.seed,
        "error_bound_m": exp.error_bound_m,
        "results_version": RESULTS_VERSION,
        "pathfleet": _version("pathfleet"),
    }


def run_id(point: dict, ident: dict | None = None) -> str:
    """A stable id for a run point of an experiment: 12 hex digits of the hash of both."""
    blob = json.dumps({"experiment": ident or {}, "point": point}, sort_keys=True, default=float)
    return hashlib.sha256(blob.encode()).hexdigest()[:12]


def run_seed(experiment_seed: int, rid: str) -> int:
    return int(hashlib.sha256(f"{experiment_seed}:{rid}".encode()).hexdigest()[:8], 16)


def _version(pkg):
    try:
        return metadata.version(pkg)
    except metadata.PackageNotFoundError:
        return None


# ----------------------------------------------------------------------------- one run


def run_point(exp: dict, point: dict):
    """One fleet run: ``(run id, DataFrame)``, one row per agent, the settings as columns."""
    import pandas as pd

    from experiments import fleets

    rid = run_id(point, exp["identity"])
    seed = run_seed(exp["seed"], rid)
    built = fleets.build(exp, point, seed)
    start = time.perf_counter()
    if exp["fleet"]["interactions"]:
        result = _run_coupled(exp, point, built, seed, rid)
    else:
        result = built.fleet.run(exp["max_time_s"])
    df = pd.DataFrame(result.columns)
    df["vehicle_id"] = built.crowd.ids
    for key, value in sorted(point.items()):
        df[key] = value
    params = built.fleet.params
    df["Kpath"], df["Kheading"] = params.k_path, params.k_heading
    df["planner"], df["localizer"] = point.get("planner", "time-optimal"), built.localizer or "truth"
    df["geometry"] = built.geometry
    df["run_id"], df["seed"] = rid, seed
    df["run_seconds"] = time.perf_counter() - start
    df["collision_events"] = result.collision_events
    for key, value in result.meta.items():
        df[key] = value
    return rid, df


def _run_coupled(exp, point, built, seed, rid):
    """A run in SUMO's traffic; its outputs (FCD, tripinfo) go beside the run's parquet."""
    import shutil

    from experiments import fleets

    runs = Path(exp["out"]) / RUNS
    outputs = {}
    if exp.get("output", {}).get("fcd"):
        outputs["fcd"] = runs / f".{rid}.fcd.xml.gz"
    if exp.get("output", {}).get("tripinfo"):
        outputs["tripinfo"] = runs / f".{rid}.tripinfo.xml"
    if outputs:
        runs.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="pathfleet-sumo-"))
    try:
        result, _ = fleets.run_in_traffic(exp, point, built, seed, outputs, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for tmp in outputs.values():  # complete files only, as the parquet
        os.replace(tmp, runs / tmp.name[1:])
    return result


def _reason(exc: BaseException) -> str:
    """A failure's reason in one line: its kind and its message's first line."""
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return f"{type(exc).__name__}: {text}"[:200]


def _guarded(exp: dict, point: dict):
    """Run a point; on failure return ``(id, (reason, traceback))`` instead of raising."""
    try:
        return run_point(exp, point)
    except Exception as exc:  # one failed run must not lose the others
        return run_id(point, exp["identity"]), (_reason(exc), traceback.format_exc())


def _worker_init():
    # Workers leave interrupts to the sweep, which stops them.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


# ----------------------------------------------------------------------------- the folder


def _write_run(out: Path, rid: str, df) -> None:
    runs = out / RUNS
    runs.mkdir(parents=True, exist_ok=True)
    tmp = runs / f".{rid}.parquet.tmp"
    df.to_parquet(tmp, index=False)
    os.replace(tmp, runs / f"{rid}.parquet")  # atomic: a file that exists is complete


def _write_error(out: Path, rid: str, point: dict, reason: str, trace: str) -> None:
    runs = out / RUNS
    runs.mkdir(parents=True, exist_ok=True)
    (runs / f"{rid}.error.json").write_text(
        json.dumps({"run_id": rid, "point": point, "reason": reason, "error": trace}, indent=2)
    )


def _clean_partial(out: Path) -> None:
    """Remove temporary files a killed sweep left behind."""
    for tmp in (out / RUNS).glob(".*.tmp") if (out / RUNS).is_dir() else ():
        tmp.unlink(missing_ok=True)


def _git_revision():
    try:
        return (
            subprocess.run(
                ["git", "rev-parse", "HEAD"],
                capture_output=True,
                text=True,
                check=False,
                cwd=Path(__file__).resolve().parent,
            ).stdout.strip()
            or None
        )
    except OSError:
        return None


def manifest(exp: Experiment, points: list[dict], ident: dict, skipped) -> dict:
    return {
        "experiment": str(exp.file),
        "identity": ident,
        "config": exp.raw,
        "points": sorted(json.dumps(p, sort_keys=True, default=float) for p in points),
        "seed": exp.seed,
        "runs": [
            {"run_id": run_id(p, ident), "seed": run_seed(exp.seed, run_id(p, ident)), "point": p}
            for p in points
        ],
        "skipped": [{"vehicle": vid, "reason": why} for vid, why in skipped],
        "packages": {
            p: _version(p)
            for p in ("pathfleet", "numpy", "pandas", "pyarrow", "sumolib", "filterpy", "dask", "distributed")
        },
        "python": platform.python_version(),
        "git_revision": _git_revision(),
    }


def _differences(old: dict, new: dict, prefix: str = "") -> list[str]:
    keys = []
    for key in sorted(set(old) | set(new)):
        a, b = old.get(key), new.get(key)
        name = f"{prefix}{key}"
        if isinstance(a, dict) and isinstance(b, dict):
            keys += _differences(a, b, name + ".")
        elif a != b:
            keys.append(name)
    return keys


def claim_folder(out: Path, exp: Experiment, points, ident: dict, skipped, force_new: bool) -> None:
    """Write the manifest of a new folder; check an existing one holds this experiment.

    A folder whose manifest describes another experiment is refused (a
    :class:`ConfigError` naming the differing keys), or with ``force_new`` moved aside
    to ``replaced-<time>/`` first: nothing is overwritten or lost.
    """
    path = out / "manifest.json"
    fresh = manifest(exp, points, ident, skipped)
    if path.exists():
        try:
            old = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError):
            old = {}
        same = {"identity": old.get("identity"), "points": old.get("points")}
        differ = _differences(same, {"identity": ident, "points": fresh["points"]})
        differ = [d.replace("points", "grid/agent settings") for d in differ]
        if not differ:
            return
        if not force_new:
            raise ConfigError(
                f"{out}: holds the runs of another experiment (differs in {', '.join(differ[:6])}); "
                "give a new --out folder, or --force-new to move them aside"
            )
        aside = out / f"replaced-{time.strftime('%Y%m%d-%H%M%S')}"
        aside.mkdir()
        for item in (path, out / RUNS):
            if item.exists():
                item.rename(aside / item.name)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / ".manifest.json.tmp"
    tmp.write_text(json.dumps(fresh, indent=2, default=str))
    os.replace(tmp, path)


# ----------------------------------------------------------------------------- the sweep


def exp_as_dict(exp: Experiment, ident: dict, out) -> dict:
    raw_fleet = exp.raw.get("fleet", {}) if isinstance(exp.raw.get("fleet"), dict) else {}
    return {
        "network": str(exp.network),
        "routes": exp.routes,
        "fleet": exp.fleet,
        "seed": exp.seed,
        "dt": exp.dt,
        "max_time_s": exp.max_time_s,
        "error_bound_m": exp.error_bound_m,
        "geometry": exp.geometry,
        "scenario": str(exp.scenario) if exp.scenario else None,
        "output": exp.output,
        "identity": ident,
        "out": str(out),
        "agents_given": "agents" in raw_fleet or "agents" in exp.agent or "agents" in exp.grid,
    }


def run_experiment(
    exp: Experiment,
    out,
    workers: int = 1,
    scheduler: str | None = None,
    dask_local: int | None = None,
    progress: bool = True,
    force_new: bool = False,
    say=print,
) -> dict:
    """Run every point not yet done; returns ``{"done", "skipped", "failed", "reasons",
    "trips_skipped"}`` (``reasons``: failures counted by reason). Raises
    :class:`Interrupted` on SIGINT or SIGTERM, after the completed runs are saved."""
    sweep = Sweep.open(exp, out, exp.points(), force_new, say)
    return sweep.run(exp.points(), workers, scheduler, dask_local, progress)


class Sweep:
    """An experiment's results folder, claimed for it: run points into it, resumably."""

    def __init__(self, exp: Experiment, out: Path, ident: dict, skipped: list, say):
        self.exp, self.out, self.ident, self.skipped, self.say = exp, out, ident, skipped, say
        self.exp_dict = exp_as_dict(exp, ident, out)

    @classmethod
    def open(cls, exp: Experiment, out, points: list[dict], force_new: bool = False, say=print, extra=None):
        """Fit the routes, claim ``out`` for the experiment (``extra``: more identity, such as
        a tune's bound) and report the trips skipped."""
        out, ident = Path(out), {**identity(exp), **(extra or {})}
        skipped = []
        if exp.kind == "fleet":
            from experiments.fleets import route_set, routes_key

            key = routes_key(exp_as_dict(exp, ident, out))
            skipped = route_set(
                key, exp.fleet["vehicle"], exp.geometry, bool(exp.fleet["interactions"])
            ).skipped
        claim_folder(out, exp, points, ident, skipped, force_new)
        _clean_partial(out)
        if skipped:
            names = ", ".join(vid for vid, _ in skipped[:5]) + (" ..." if len(skipped) > 5 else "")
            say(f"{exp.name}: {len(skipped)} trips skipped, as SUMO would ({names}); see manifest.json")
        return cls(exp, out, ident, skipped, say)

    def run_id(self, point: dict) -> str:
        return run_id(point, self.ident)

    def done_ids(self) -> set[str]:
        runs = self.out / RUNS
        return {p.stem for p in runs.glob("*.parquet")} if runs.is_dir() else set()

    def run(self, points, workers=1, scheduler=None, dask_local=None, progress=True) -> dict:
        """Run the points not yet done, each into its own parquet file."""
        done_ids = self.done_ids()
        todo = [p for p in points if self.run_id(p) not in done_ids]
        counts = {"done": 0, "skipped": len(points) - len(todo), "failed": 0, "reasons": Counter()}
        counts["trips_skipped"] = len(self.skipped)
        bar = _progress(len(todo), progress, self.exp.name)

        def settle(rid, outcome, point):
            if isinstance(outcome, tuple):
                reason, trace = outcome
                _write_error(self.out, rid, point, reason, trace)
                counts["failed"] += 1
                counts["reasons"][reason] += 1
                (bar.write if hasattr(bar, "write") else self.say)(f"run {rid} failed: {reason}")
            else:
                _write_run(self.out, rid, outcome)
                (self.out / RUNS / f"{rid}.error.json").unlink(missing_ok=True)
                counts["done"] += 1
            bar.update(1)

        try:
            with _signals_raise_interrupted():
                _execute(self.exp_dict, todo, settle, workers, scheduler, dask_local)
        except (Interrupted, KeyboardInterrupt) as exc:
            _clean_partial(self.out)
            raise exc if isinstance(exc, Interrupted) else Interrupted(signal.SIGINT) from None
        finally:
            bar.close()
        return counts


@contextmanager
def _signals_raise_interrupted():
    """SIGINT and SIGTERM raise :class:`Interrupted` inside the block (main thread only)."""

    def interrupt(signum, _frame):
        raise Interrupted(signum)

    previous = {}
    try:
        for sig in (signal.SIGINT, signal.SIGTERM):
            previous[sig] = signal.signal(sig, interrupt)
    except ValueError:  # not the main thread: the caller handles signals
        previous = {}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _execute(exp_dict, todo, settle, workers, scheduler, dask_local) -> None:
    if scheduler or dask_local:
        _execute_dask(exp_dict, todo, settle, scheduler, dask_local)
    elif workers > 1:
        pool = ProcessPoolExecutor(max_workers=workers, initializer=_worker_init)
        try:
            futures = {pool.submit(_guarded, exp_dict, p): p for p in todo}
            for fut in as_completed(futures):
                rid, outcome = fut.result()
                settle(rid, outcome, futures[fut])
        except BaseException:
            for process in list(getattr(pool, "_processes", {}).values()):
                process.terminate()  # running points are lost, completed ones are saved
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown()
    else:
        for p in todo:
            rid, outcome = _guarded(exp_dict, p)
            settle(rid, outcome, p)


def _execute_dask(exp_dict, todo, settle, scheduler, dask_local) -> None:
    from distributed import Client, LocalCluster
    from distributed import as_completed as dask_completed

    cluster = LocalCluster(n_workers=dask_local, threads_per_worker=1, processes=True) if dask_local else None
    client = Client(cluster if cluster else scheduler)
    try:
        futures = {client.submit(_guarded, exp_dict, p, pure=False): p for p in todo}
        for fut in dask_completed(futures):
            rid, outcome = fut.result()
            settle(rid, outcome, futures[fut])
    finally:
        client.close()
        if cluster:
            cluster.close()


def _progress(total, enabled, name):
    from tqdm import tqdm

    return tqdm(total=total, desc=name, unit="run", disable=not enabled)
