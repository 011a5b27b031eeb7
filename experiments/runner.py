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
import math
import os
import platform
import signal
import subprocess
import tempfile
import time
import traceback
from collections import Counter
from dataclasses import dataclass, replace
from importlib import metadata
from pathlib import Path

from experiments.config import ConfigError, Experiment, usable_workers
from experiments.interrupts import Interrupted, interrupts_raise
from experiments.run_spec import AloneFigures, CoupledOutputs, RunSpec, run_spec

RUNS = "runs"
#: A run's rows are ``runs/<id>.parquet``; in traffic its overlap episodes, ``runs/<id>.overlaps.parquet``.
OVERLAPS_SUFFIX = ".overlaps.parquet"
#: Bumped whenever a change to the code changes the rows a run gives.
#: 9: a route's lane changes on the first edge with room for them (networks.sumo.plan_lanes).
RESULTS_VERSION = 9
#: Bumped whenever a change to the coupling to SUMO changes the rows of a run in traffic
#: (only such runs' identities hold it, so independent runs keep their ids and draws).
#: 1: the odometers trued up to the bodies' positions (fleet.traffic.coupled).
#: 2: two agents waiting for each other's lane, one drives on (fleet.traffic.lane_changes.swap_ahead).
#: 3: each agent's vehicle moved sideways to where the agent's body is (fleet.traffic.sideways).
#: 4: each agent starts on the lane SUMO alone inserts its vehicle on (networks.sumo.plan_lanes).
COUPLING_VERSION = 4


@dataclass
class RunOutput:
    """What one run gives: a row per agent, and in traffic a row per overlap episode
    (:data:`fleet.traffic.contacts.OVERLAP_FIELDS`, with the run's id), or ``None`` alone."""

    rows: object  # pandas.DataFrame
    overlaps: object = None


def file_digest(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def identity(exp: Experiment) -> dict:
    """Everything besides a point's own settings that decides its rows, normalized."""
    routes = dict(exp.routes)
    if "file" in routes:
        routes["file_sha256"] = [file_digest(f) for f in routes["file"]]
        routes["file"] = [Path(f).name for f in routes["file"]]
    scenario = None
    if exp.sumo_config:
        cfg = exp.sumo_config
        files = [cfg.file, *cfg.route_files, *cfg.additional_files]
        scenario = {"file": cfg.file.name, "sha256": [file_digest(f) for f in files]}
    coupling = {"coupling_version": COUPLING_VERSION} if exp.fleet.get("interactions") else {}
    return {
        **coupling,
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


def identity_text(ident: dict) -> str:
    """An experiment's identity (:func:`identity`) as the JSON text that run ids hash."""
    return json.dumps(ident, sort_keys=True, default=float)


def run_id(point: dict, identity: str = "{}") -> str:
    """A stable id for a run point of an experiment (``identity``: its
    :func:`identity_text`): 12 hex digits of the hash of both, as the JSON of
    ``{"experiment": identity, "point": point}`` with sorted keys."""
    point_text = json.dumps(point, sort_keys=True, default=float)
    blob = f'{{"experiment": {identity}, "point": {point_text}}}'
    return hashlib.sha256(blob.encode()).hexdigest()[:12]


def run_seed(experiment_seed: int, rid: str) -> int:
    return int(hashlib.sha256(f"{experiment_seed}:{rid}".encode()).hexdigest()[:8], 16)


def _version(pkg):
    try:
        return metadata.version(pkg)
    except metadata.PackageNotFoundError:
        return None


# ----------------------------------------------------------------------------- one run


def run_point(spec: RunSpec, point: dict, journal=None):
    """One fleet run: ``(run id, RunOutput)``, one row per agent with the settings as
    columns (``agents``: the run's own count of agents), and in traffic its overlap
    episodes. ``journal`` (a :class:`fleet.traffic.sumo.Journal`) hears where the run is."""
    import pandas as pd

    from experiments import point_fleet
    from fleet.traffic.sumo import Journal

    journal = Journal() if journal is None else journal
    rid = run_id(point, spec.identity)
    seed = run_seed(spec.seed, rid)
    journal.phase("fitting routes")
    built = point_fleet.build(spec, point, seed)
    start = time.perf_counter()
    journal.phase("running")
    if spec.interactions:
        result = _run_coupled(spec, point, built, seed, rid, journal)
    else:
        result = built.fleet.run(spec.max_time_s)
    df = pd.DataFrame(result.columns)
    df["vehicle_id"] = built.crowd.ids
    for key, value in sorted(point.items()):
        df[key] = value
    df["agents"] = len(df)  # the point's ``agents`` is a cap; a demand may have fewer
    df["sumo_driven"] = len(built.routes.sumo_driven)
    df["warning"] = run_warning(df)
    params = built.fleet.params
    df["Kpath"], df["Kheading"] = params.k_path, params.k_heading
    df["planner"], df["localizer"] = point.get("planner", "time-optimal"), built.localizer or "truth"
    df["geometry"] = built.geometry
    df["run_id"], df["seed"] = rid, seed
    df["run_seconds"] = time.perf_counter() - start
    df["collision_events"] = result.collision_events
    for key, value in result.meta.items():
        df[key] = value
    overlaps = None
    if spec.interactions:
        df["agent_share"] = spec.route_source(point).agent_share
        overlaps = overlap_frame(result.overlaps, rid)
        df["overlaps_per_1000_km"] = overlaps_per_1000_km(overlaps, df["distance_m"].sum())
    if spec.sumo_alone is not None:
        _against_sumo_alone(df, spec.sumo_alone)
        df["alone_lane_edges"], df["alone_lanes_agree"] = lanes_as_sumo_alone(
            built.fleet, df["vehicle_id"], dict(spec.sumo_alone.lanes)
        )
    return rid, RunOutput(df, overlaps)


def _against_sumo_alone(df, alone: AloneFigures) -> None:
    """Each agent's travel time against its own vehicle's in SUMO alone (NaN where either
    did not arrive), and SUMO alone's safety figures beside the run's."""
    import numpy as np

    df["sumo_alone_time_s"] = df["vehicle_id"].map(dict(alone.durations)).astype(float)
    df["time_ratio_vs_sumo"] = (df["traversal_time_s"] / df["sumo_alone_time_s"]).where(
        df["completed"], np.nan
    )
    for key in ("overlaps_per_1000_km", "sumo_collisions", "teleports", "arrived"):
        df[f"sumo_alone_{key}"] = getattr(alone, key)


def lanes_as_sumo_alone(fleet, vehicle_ids, alone_lanes: dict):
    """How often each agent's path is on the lane its vehicle drove in SUMO alone: of the
    edges of more than one lane both drove (``alone_lanes``: vehicle id -> ((edge, lane
    index), ...), from the baseline), how many, and on how many the path leaves the edge
    from the lane SUMO alone's vehicle left it from. A path's lanes are fixed when it is
    fitted (:meth:`networks.sumo.RoadNetwork.plan_lanes`); SUMO's drivers also change lanes
    for speed, to keep right and to let others in, which this measures."""
    import numpy as np

    from fleet.traffic.lanes import lanes_left_from

    leaves = [lanes_left_from(route.lane) for route in fleet.routes]  # once per route, not per agent
    edges, agree = np.zeros(len(vehicle_ids), np.int64), np.zeros(len(vehicle_ids), np.int64)
    for i, vid in enumerate(vehicle_ids):
        theirs = dict(alone_lanes.get(vid, ()))
        ours = leaves[fleet.route_of_agent[i]]
        both = theirs.keys() & ours.keys()
        edges[i] = len(both)
        agree[i] = sum(ours[e] == theirs[e] for e in both)
    return edges, agree


def overlap_frame(records: list, rid: str):
    """A run's overlap episodes as a frame, typed even when there are none."""
    import pandas as pd

    from fleet.traffic.contacts import OVERLAP_FIELDS

    frame = pd.DataFrame(records, columns=list(OVERLAP_FIELDS))
    kinds = {"time_s": float, "depth_m": float, "duration_s": float, "relative_speed_mps": float,
             "a_is_agent": bool, "b_is_agent": bool, "junction": bool}  # fmt: skip
    frame = frame.astype({**dict.fromkeys(OVERLAP_FIELDS, str), **kinds})
    frame.insert(0, "run_id", rid)
    return frame


def overlaps_per_1000_km(overlaps, agent_distance_m: float) -> float:
    """Overlap episodes that involve an agent per 1,000 km its agents drove (NaN for none
    driven): the safety figure of a run in traffic."""
    involved = int((overlaps["a_is_agent"] | overlaps["b_is_agent"]).sum())
    km = agent_distance_m / 1000.0
    return 1000.0 * involved / km if km > 0 else float("nan")


def run_warning(df) -> str:
    """A run's warning, or ``""``: no agent departed, or none arrived."""
    if not len(df):
        return "no agents"
    if not df["depart_s"].notna().any():
        return "no agent departed in max_time_s; raise max_time_s"
    if not df["completed"].any():
        return "no agent arrived in max_time_s; raise max_time_s"
    return ""


def _run_coupled(spec: RunSpec, point, built, seed, rid, journal):
    """A run in SUMO's traffic; its outputs (FCD, tripinfo) go beside the run's parquet,
    complete files only, as the parquet."""
    import shutil

    from experiments import point_fleet

    outputs = CoupledOutputs.of_run(spec, Path(spec.out) / RUNS, rid)
    if outputs.files():
        (Path(spec.out) / RUNS).mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="pathfleet-sumo-"))
    try:
        result, _ = point_fleet.run_in_traffic(spec, point, built, seed, outputs, work, journal)
    except BaseException:
        outputs.discard()  # no partial output stays behind
        raise
    finally:
        shutil.rmtree(work, ignore_errors=True)
    outputs.publish()
    return result


def failure_reason(exc: BaseException) -> str:
    """A failure's reason in one line: its kind and its message's first line."""
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return f"{type(exc).__name__}: {text}"[:200]


def _guarded(spec: RunSpec, point: dict):
    """Run a point; on failure return ``(id, (reason, traceback))`` instead of raising."""
    try:
        return run_point(spec, point)
    except Exception as exc:  # a run's failure, of any kind, is its record: the others must land
        return run_id(point, spec.identity), (failure_reason(exc), traceback.format_exc())


# ----------------------------------------------------------------------------- the folder


def row_files(folder) -> list[Path]:
    """A folder's run files (``runs/<id>.parquet``): each run's rows, not its overlap records."""
    return sorted(f for f in Path(folder).glob("*.parquet") if not f.name.endswith(OVERLAPS_SUFFIX))


def _write_run(out: Path, rid: str, output: RunOutput) -> None:
    runs = out / RUNS
    runs.mkdir(parents=True, exist_ok=True)
    if output.overlaps is not None:  # first: the rows' file says the run is complete
        tmp = runs / f".{rid}{OVERLAPS_SUFFIX}.tmp"
        output.overlaps.to_parquet(tmp, index=False)
        os.replace(tmp, runs / f"{rid}{OVERLAPS_SUFFIX}")
    tmp = runs / f".{rid}.parquet.tmp"
    output.rows.to_parquet(tmp, index=False)
    os.replace(tmp, runs / f"{rid}.parquet")  # atomic: a file that exists is complete


def _write_error(out: Path, rid: str, point: dict, reason: str, details) -> None:
    """``<id>.error.json``: the reason, and a Python traceback (``details`` as text) or a
    dead process's record (a dict: the signal, its journal of SUMO's time, the step and
    the last SUMO calls, and its native stack)."""
    runs = out / RUNS
    runs.mkdir(parents=True, exist_ok=True)
    record = {"run_id": rid, "point": point, "reason": reason}
    record.update(details if isinstance(details, dict) else {"error": details})
    tmp = runs / f".{rid}.error.json.tmp"
    tmp.write_text(json.dumps(record, indent=2, default=str))
    os.replace(tmp, runs / f"{rid}.error.json")
    _clean_partial(out, rid)


def _clean_partial(out: Path, rid: str = "") -> None:
    """Remove the hidden partial files (``.<id>.*``) a killed run or sweep left behind."""
    for tmp in (out / RUNS).glob(f".{rid}*") if (out / RUNS).is_dir() else ():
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


def manifest(exp: Experiment, points: list[dict], ident: dict, skipped, sumo_driven=()) -> dict:
    text = identity_text(ident)
    return {
        "experiment": str(exp.file),
        "identity": ident,
        "config": exp.raw,
        "points": sorted(json.dumps(p, sort_keys=True, default=float) for p in points),
        "seed": exp.seed,
        "runs": [
            {"run_id": rid, "seed": run_seed(exp.seed, rid), "point": p}
            for p, rid in ((p, run_id(p, text)) for p in points)
        ],
        "skipped": [{"vehicle": vid, "reason": why} for vid, why in skipped],
        "sumo_driven": [{"vehicle": vid, "reason": why} for vid, why in sumo_driven],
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


def claim_folder(
    out: Path, exp: Experiment, points, ident: dict, skipped, force_new: bool, sumo_driven=()
) -> None:
    """Write the manifest of a new folder; check an existing one holds this experiment.

    A folder whose manifest describes another experiment is refused (a
    :class:`ConfigError` naming the differing keys), or with ``force_new`` moved aside
    to ``replaced-<time>/`` first: nothing is overwritten or lost.
    """
    path = out / "manifest.json"
    fresh = manifest(exp, points, ident, skipped, sumo_driven)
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


def run_experiment(
    exp: Experiment,
    out,
    workers: int | None = None,
    scheduler: str | None = None,
    dask_local: int | None = None,
    progress: bool = True,
    force_new: bool = False,
    say=print,
    retry_failed: bool = False,
    watchdog_s: float | None = None,
) -> dict:
    """Run every point not yet done (nor failed, unless ``retry_failed``); returns
    ``{"done", "skipped", "failed", "failed_before", "reasons", "trips_skipped",
    "warnings"}`` (``reasons``: failures counted by reason). Raises :class:`Interrupted`
    on SIGINT or SIGTERM, after the completed runs are saved."""
    points = exp.points()
    sweep = Sweep.open(exp, out, points, force_new, say)
    return sweep.run(points, workers, scheduler, dask_local, progress, retry_failed, watchdog_s)


def skip_summary(skipped) -> str:
    """Skipped vehicles counted by the kind of reason (its words before the first quoted
    name), the commonest first."""
    counts = Counter(why.split(" '")[0] for _, why in skipped)
    shown = "; ".join(f"{n}x {why}" for why, n in counts.most_common(3))
    return shown + ("; ..." if len(counts) > 3 else "")


class Sweep:
    """An experiment's results folder, claimed for it: run points into it, resumably."""

    def __init__(self, exp: Experiment, out: Path, spec: RunSpec, skipped: list, say):
        self.exp, self.out, self.spec, self.skipped, self.say = exp, out, spec, skipped, say

    @classmethod
    def open(cls, exp: Experiment, out, points: list[dict], force_new: bool = False, say=print, extra=None):
        """Fit the routes, claim ``out`` for the experiment (``extra``: more identity, such as
        a tune's bound) and report the trips skipped and the vehicles left to SUMO."""
        out, ident = Path(out), {**identity(exp), **(extra or {})}
        spec = run_spec(exp, identity_text(ident), out)
        skipped, sumo_driven = [], []
        if exp.kind == "fleet":
            from experiments.point_fleet import route_set

            widest = max(points, key=lambda p: p.get("agent_share", exp.fleet["agent_share"]), default=None)
            source = spec.route_source(widest)  # the most would-be agents
            routes = route_set(source, spec.vehicle, spec.geometry, spec.interactions)
            skipped, sumo_driven = routes.skipped, routes.sumo_driven
        claim_folder(out, exp, points, ident, skipped, force_new, sumo_driven)
        _clean_partial(out)
        sweep = cls(exp, out, spec, skipped, say)
        sweep.measure_sumo_alone()
        if skipped:
            say(f"{exp.name}: {len(skipped)} vehicles skipped ({skip_summary(skipped)}); see manifest.json")
        if sumo_driven:
            say(f"{exp.name}: {len(sumo_driven)} vehicles driven by SUMO, not agents "
                f"({skip_summary(sumo_driven)}); see manifest.json")  # fmt: skip
        return sweep

    def measure_sumo_alone(self) -> None:
        """With traffic on a demand of its own, SUMO alone's baseline (cached, run once):
        its per-vehicle times go to every run, its totals to the manifest."""
        from experiments.baseline import baseline_spec, summary, sumo_alone

        baseline = baseline_spec(self.spec) if self.exp.kind == "fleet" else None
        if baseline is None:
            return
        try:
            alone = sumo_alone(baseline, say=lambda text: self.say(f"{self.exp.name}: {text}"))
        except (RuntimeError, subprocess.TimeoutExpired) as exc:  # the runs go on without it
            self.say(f"{self.exp.name}: warning: no SUMO-alone baseline: {failure_reason(exc)}")
            return
        self.spec = replace(self.spec, sumo_alone=AloneFigures.of(alone))
        path = self.out / "manifest.json"
        record = json.loads(path.read_text())
        record["sumo_alone"] = summary(alone)
        tmp = self.out / ".manifest.json.tmp"
        tmp.write_text(json.dumps(record, indent=2, default=str))
        os.replace(tmp, path)

    def run_id(self, point: dict) -> str:
        return run_id(point, self.spec.identity)

    def _ids(self, suffix: str) -> set[str]:
        runs = self.out / RUNS
        return {p.name.removesuffix(suffix) for p in runs.glob(f"*{suffix}")} if runs.is_dir() else set()

    def done_ids(self) -> set[str]:
        return {f.name.removesuffix(".parquet") for f in row_files(self.out / RUNS)}

    def failed_ids(self) -> set[str]:
        return self._ids(".error.json")

    def run(self, points, workers=None, scheduler=None, dask_local=None, progress=True, retry_failed=False,
            watchdog_s=None, started=None) -> dict:  # fmt: skip
        """Run the points not yet done, each into its own parquet file. A point that
        failed before is reported as failed again, not rerun, unless ``retry_failed``.
        ``started(job)`` hears each run's :class:`experiments.isolation.Job` as it starts.
        ``workers``: runs at once, by default :func:`experiments.config.usable_workers`."""
        done_ids, failed_ids = self.done_ids(), set() if retry_failed else self.failed_ids()
        todo = [p for p in points if self.run_id(p) not in done_ids | failed_ids]
        failed_before = [p for p in points if self.run_id(p) in failed_ids - done_ids]
        counts = {"done": 0, "skipped": len(points) - len(todo) - len(failed_before), "failed": 0}
        counts.update(failed_before=len(failed_before), reasons=Counter(), warnings=Counter())
        counts["trips_skipped"] = len(self.skipped)
        for point in failed_before:
            rid = self.run_id(point)
            reason = _error_reason(self.out / RUNS / f"{rid}.error.json")
            counts["failed"] += 1
            counts["reasons"][reason] += 1
            self.say(f"run {rid} failed before ({reason}); --retry-failed runs it again")
        if workers is None:
            workers = usable_workers(len(todo), max((int(p.get("agents", 0)) for p in todo), default=0))
        bar = _progress(len(todo), progress, self.exp.name)
        write = bar.write if hasattr(bar, "write") else self.say

        def settle(rid, outcome, point):
            if isinstance(outcome, tuple):
                reason, details = outcome
                _write_error(self.out, rid, point, reason, details)
                counts["failed"] += 1
                counts["reasons"][reason] += 1
                write(f"run {rid} failed: {reason}")
            else:
                _write_run(self.out, rid, outcome)
                (self.out / RUNS / f"{rid}.error.json").unlink(missing_ok=True)
                counts["done"] += 1
                rows = outcome.rows
                warning = rows["warning"].iloc[0] if "warning" in rows and len(rows) else ""
                if warning:
                    counts["warnings"][warning] += 1
                    write(f"run {rid}: warning: {warning}")
            bar.update(1)

        try:
            with interrupts_raise() as interrupts:
                _execute(
                    self, todo, settle, interrupts, workers, scheduler, dask_local, started, bar, watchdog_s
                )
                interrupts.raise_if_caught()
        except (Interrupted, KeyboardInterrupt) as exc:
            _clean_partial(self.out)
            raise exc if isinstance(exc, Interrupted) else Interrupted(signal.SIGINT) from None
        finally:
            bar.close()
        return counts


def _error_reason(file: Path) -> str:
    try:
        return json.loads(file.read_text())["reason"]
    except (OSError, ValueError, KeyError):
        return "unreadable error record"


def _show_running(bar, jobs) -> None:
    """The progress bar's note: each running run's phase, or SUMO's time in its window and
    the vehicles on the road."""
    notes = []
    for job in jobs:
        j = job.journal()
        begin, end = j["window_s"]
        if j["sumo_time_s"] is None or not math.isfinite(begin):
            notes.append(f"{job.rid[:6]} {j['phase'] or 'starting'}")
        else:
            window = f"/{end - begin:.0f}" if math.isfinite(end) else ""
            clock = f"{j['sumo_time_s'] - begin:.0f}{window} s"
            notes.append(f"{job.rid[:6]} {clock}, {j['vehicles_on_road']} on road")
    if hasattr(bar, "set_postfix_str"):
        bar.set_postfix_str("; ".join(notes), refresh=True)


def _execute(
    sweep, todo, settle, interrupts, workers, scheduler, dask_local, started, bar, watchdog_s
) -> None:
    """Local runs each in a process of their own (:mod:`experiments.isolation`), or Dask's."""
    if scheduler or dask_local:
        _execute_dask(sweep.spec, todo, settle, interrupts, scheduler, dask_local)
        return
    from experiments.isolation import WATCHDOG_S, Isolated

    pool = Isolated(sweep.spec, workers, WATCHDOG_S if watchdog_s is None else watchdog_s)
    pool.run(todo, sweep.run_id, settle, interrupts, started, lambda jobs: _show_running(bar, jobs))


def _execute_dask(spec: RunSpec, todo, settle, interrupts, scheduler, dask_local) -> None:
    from concurrent.futures import CancelledError

    from distributed import Client, KilledWorker, LocalCluster
    from distributed import as_completed as dask_completed

    cluster = LocalCluster(n_workers=dask_local, threads_per_worker=1, processes=True) if dask_local else None
    client = Client(cluster if cluster else scheduler)
    try:
        futures = {client.submit(_guarded, spec, p, pure=False): p for p in todo}
        for fut in dask_completed(futures):
            point = futures[fut]
            try:
                rid, outcome = fut.result()
            except (KilledWorker, CancelledError, OSError) as exc:  # the worker died: that run fails alone
                rid = run_id(point, spec.identity)
                outcome = (failure_reason(exc), traceback.format_exc())
            settle(rid, outcome, point)
            interrupts.raise_if_caught()  # one a finalizer swallowed: stop now
    finally:
        client.close()
        if cluster:
            cluster.close()


def _progress(total, enabled, name):
    from tqdm import tqdm

    return tqdm(total=total, desc=name, unit="run", disable=not enabled)
