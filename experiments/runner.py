"""Run an experiment: every grid point as a fleet run, one parquet file each, resumable.

Each run point gets a stable id (a hash of its settings) and a seed derived from the
experiment seed and that id, so the same file gives the same runs, bit for bit, on
local processes or on Dask. A run's parquet file is written to a temporary name and
renamed, so a file that exists is complete; rerunning skips those. A run that fails
writes ``<id>.error.json`` and the sweep goes on.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import subprocess
import time
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from functools import lru_cache
from importlib import metadata
from pathlib import Path

import numpy as np

from experiments.config import Experiment

RUNS = "runs"


def run_id(point: dict) -> str:
    """A stable id for a run point: 12 hex digits of the hash of its settings."""
    blob = json.dumps(point, sort_keys=True, default=float)
    return hashlib.sha256(blob.encode()).hexdigest()[:12]


def run_seed(experiment_seed: int, rid: str) -> int:
    return int(hashlib.sha256(f"{experiment_seed}:{rid}".encode()).hexdigest()[:8], 16)


@lru_cache(maxsize=8)
def _network_routes(network: str, routes_key: str, vehicle: str, geometry: str = "g2"):
    """Fitted routes of a network, cached per worker process."""
    from fleet.fleet import RouteGeometry, SignalPlan
    from fleet.vehicle import preset
    from networks.routes import build_route, random_routes, read_route_file
    from networks.sumo import NetworkError, RoadNetwork

    spec = json.loads(routes_key)
    net = RoadNetwork(network)
    car = preset(vehicle)
    edge_routes = (
        read_route_file(net, spec["file"])
        if "file" in spec
        else random_routes(net, int(spec.get("count", 20)), int(spec.get("seed", 0)))
    )
    geometries = []
    for edges in edge_routes:
        try:
            geometries.append(RouteGeometry.from_route(build_route(net, edges, car, geometry), net))
        except NetworkError:
            continue  # reported by `pathfleet net inspect`; the sweep uses the routes that fit
    return geometries, SignalPlan.from_network(net.net)


def run_point(exp_dict: dict, point: dict):
    """One fleet run: returns a pandas DataFrame, one row per agent, config columns included."""
    import pandas as pd

    from fleet.agent import AgentParams, Controller
    from fleet.fleet import Fleet
    from fleet.sensors import SensorModel
    from fleet.steering import design_gains
    from fleet.vehicle import preset

    rid = run_id(point)
    seed = run_seed(exp_dict["seed"], rid)
    vehicle = exp_dict["fleet"].get("vehicle", "passenger")
    car = preset(vehicle)
    geometry = point.get("geometry", "g2")
    routes, signals = _network_routes(
        exp_dict["network"], json.dumps(exp_dict["routes"], sort_keys=True), vehicle, geometry
    )
    n = int(point["agents"])
    vmax = float(point.get("vmax", 13.9))
    if "Kpath" in point:
        k_path, k_heading = float(point["Kpath"]), float(point.get("Kheading", 0.0))
        design_speed = 0.0
    else:  # designed at vmax, the heading gain scheduled with speed
        k_path, k_heading = design_gains(float(point["Mp"]), float(point["ts"]), car.mass, vmax)
        design_speed = vmax
    params = AgentParams.broadcast(
        n,
        vmax=vmax,
        amaxlat=float(point.get("amaxlat", 3.0)),
        amaxlon=float(point.get("amaxlon", 3.0)),
        k_path=k_path,
        k_heading=k_heading,
        vehicle_preset=car,
        error_bound=exp_dict["error_bound_m"],
        design_speed=design_speed,
        **{key: float(point[key]) for key in ("lateral_margin", "steer_rate_margin") if key in point},
    )
    planner = point.get("planner", "time-optimal")
    controller = (
        Controller(dt=exp_dict["dt"])
        if planner == "time-optimal"
        else Controller(dt=exp_dict["dt"], planner="thesis")
    )
    localizer = point.get("localizer", "default")
    sensors = None
    if localizer != "truth":
        sensors = SensorModel(
            gps_sigma=float(point.get("gps_sigma", 1.0)),
            gps_rate_hz=float(point.get("gps_rate_hz", 4.0)),
            encoder_sigma=float(point.get("encoder_sigma", np.inf)),
            encoder_slots=car.encoder_slots,
            wheel_diameter=car.wheel_diameter,
            track=car.track,
            slip_sigma=0.01,
            seed=seed,
        )
    rng = np.random.default_rng(seed)
    route_of = rng.integers(0, len(routes), n)
    depart = np.arange(n) * float(exp_dict["fleet"].get("depart_every_s", 0.2))
    fleet = Fleet(
        routes,
        route_of,
        params,
        controller,
        depart=depart,
        signals=signals,
        length=car.length,
        width=car.width,
        sensors=sensors,
        localizer=None if localizer == "truth" else localizer,
        interactions=bool(exp_dict["fleet"].get("interactions", True)),
    )
    start = time.perf_counter()
    result = fleet.run(exp_dict["max_time_s"])
    df = pd.DataFrame(result.columns)
    for key, value in sorted(point.items()):
        df[key] = value
    df["Kpath"], df["Kheading"] = k_path, k_heading
    df["planner"], df["localizer"] = planner, localizer
    df["run_id"], df["seed"] = rid, seed
    df["run_seconds"] = time.perf_counter() - start
    df["collision_events"] = result.collision_events
    return rid, df


def _write_run(out: Path, rid: str, df) -> None:
    runs = out / RUNS
    runs.mkdir(parents=True, exist_ok=True)
    tmp = runs / f".{rid}.parquet.tmp"
    df.to_parquet(tmp, index=False)
    os.replace(tmp, runs / f"{rid}.parquet")  # atomic: a file that exists is complete


def _write_error(out: Path, rid: str, point: dict, error: str) -> None:
    runs = out / RUNS
    runs.mkdir(parents=True, exist_ok=True)
    (runs / f"{rid}.error.json").write_text(
        json.dumps({"run_id": rid, "point": point, "error": error}, indent=2)
    )


def _guarded(exp_dict, point):
    """Run a point; on failure return the traceback instead of raising."""
    try:
        return run_point(exp_dict, point)
    except Exception:  # one failed run must not lose the others
        return run_id(point), traceback.format_exc()


def manifest(exp: Experiment, points: list[dict]) -> dict:
    def version(pkg):
        try:
            return metadata.version(pkg)
        except metadata.PackageNotFoundError:
            return None

    try:
        rev = (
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
        rev = None
    return {
        "experiment": str(exp.file),
        "config": exp.raw,
        "seed": exp.seed,
        "runs": [{"run_id": run_id(p), "seed": run_seed(exp.seed, run_id(p)), "point": p} for p in points],
        "packages": {
            p: version(p)
            for p in ("pathfleet", "numpy", "pandas", "pyarrow", "sumolib", "filterpy", "dask", "distributed")
        },
        "python": platform.python_version(),
        "git_revision": rev,
    }


def exp_as_dict(exp: Experiment) -> dict:
    return {
        "network": str(exp.network),
        "routes": exp.routes,
        "fleet": exp.fleet,
        "seed": exp.seed,
        "dt": exp.dt,
        "max_time_s": exp.max_time_s,
        "error_bound_m": exp.error_bound_m,
    }


def run_experiment(
    exp: Experiment,
    out,
    workers: int = 1,
    scheduler: str | None = None,
    dask_local: int | None = None,
    progress: bool = True,
) -> dict:
    """Run every point not yet done; returns counts ``{"done", "skipped", "failed"}``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    points = exp.points()
    (out / "manifest.json").write_text(json.dumps(manifest(exp, points), indent=2, default=str))
    done_ids = {p.stem for p in (out / RUNS).glob("*.parquet")} if (out / RUNS).is_dir() else set()
    todo = [p for p in points if run_id(p) not in done_ids]
    counts = {"done": 0, "skipped": len(points) - len(todo), "failed": 0}
    exp_dict = exp_as_dict(exp)
    bar = _progress(len(todo), progress, exp.name)

    def settle(rid, outcome, point):
        if isinstance(outcome, str):
            _write_error(out, rid, point, outcome)
            counts["failed"] += 1
        else:
            _write_run(out, rid, outcome)
            stale = out / RUNS / f"{rid}.error.json"
            if stale.exists():
                stale.unlink()
            counts["done"] += 1
        bar.update(1)

    if scheduler or dask_local:
        from distributed import Client, LocalCluster

        cluster = (
            LocalCluster(n_workers=dask_local, threads_per_worker=1, processes=True) if dask_local else None
        )
        client = Client(cluster if cluster else scheduler)
        try:
            futures = {client.submit(_guarded, exp_dict, p, pure=False): p for p in todo}
            from distributed import as_completed as dask_completed

            for fut in dask_completed(futures):
                rid, outcome = fut.result()
                settle(rid, outcome, futures[fut])
        finally:
            client.close()
            if cluster:
                cluster.close()
    elif workers > 1:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(_guarded, exp_dict, p): p for p in todo}
            for fut in as_completed(futures):
                rid, outcome = fut.result()
                settle(rid, outcome, futures[fut])
    else:
        for p in todo:
            rid, outcome = _guarded(exp_dict, p)
            settle(rid, outcome, p)
    bar.close()
    return counts


def _progress(total, enabled, name):
    try:
        from tqdm import tqdm

        return tqdm(total=total, desc=name, unit="run", disable=not enabled)
    except ImportError:  # pragma: no cover - tqdm is a dependency

        class _Null:
            def update(self, _):
                pass

            def close(self):
                pass

        return _Null()
