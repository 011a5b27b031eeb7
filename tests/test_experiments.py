"""Experiments: TOML validation, resumable parquet runs, Dask, analysis with plain pandas."""

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from experiments.analysis import frontier, load, pareto, summarize
from experiments.config import load_experiment
from experiments.interrupts import Interrupted, interrupts_raise
from experiments.runner import run_experiment
from fleet.vehicle import preset

SMALL = Path(__file__).resolve().parent / "data" / "small.toml"
SPIDER = Path(__file__).resolve().parents[1] / "networks" / "data" / "spider.net.xml"
VOLATILE = ["run_seconds"]


def tally(counts):
    return {key: counts[key] for key in ("done", "skipped", "failed")}


def rows(directory):
    df = load(directory).drop(columns=VOLATILE)
    return df.sort_values(["run_id", "agent"]).reset_index(drop=True)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("reference")
    counts = run_experiment(load_experiment(SMALL), out, workers=1, progress=False)
    assert tally(counts) == {"done": 6, "skipped": 0, "failed": 0}
    return out


def test_runs_are_parquet_with_config_columns_and_a_manifest(reference):
    files = sorted((reference / "runs").glob("*.parquet"))
    assert len(files) == 6
    df = pd.read_parquet(files[0])  # plain pandas
    assert len(df) == 40 and {"gps_sigma", "planner", "Kpath", "time_ratio", "max_cross_track_m"} <= set(
        df.columns
    )
    manifest = (reference / "manifest.json").read_text()
    assert '"git_revision"' in manifest and '"numpy"' in manifest and '"seed": 11' in manifest


def test_rerun_skips_complete_runs(reference):
    counts = run_experiment(load_experiment(SMALL), reference, workers=1, progress=False)
    assert tally(counts) == {"done": 0, "skipped": 6, "failed": 0}


def test_sigkill_mid_sweep_then_resume_gives_exactly_the_uninterrupted_rows(reference, tmp_path):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "experiments.cli", "run", str(SMALL), "--out", str(out), "--quiet"]
    proc = subprocess.Popen(cmd, start_new_session=True)
    deadline = time.time() + 120
    while time.time() < deadline:
        done = list((out / "runs").glob("*.parquet")) if (out / "runs").is_dir() else []
        if 1 <= len(done) < 6:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = len(list((out / "runs").glob("*.parquet")))
    assert 1 <= partial < 6  # it really died mid-sweep
    resumed = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert f"{6 - partial} runs done, {partial} already complete" in resumed.stdout
    pd.testing.assert_frame_equal(rows(out), rows(reference))


def test_dask_local_cluster_gives_the_same_rows_bit_for_bit(reference, tmp_path):
    counts = run_experiment(load_experiment(SMALL), tmp_path, dask_local=2, progress=False)
    assert counts["done"] == 6
    pd.testing.assert_frame_equal(rows(tmp_path), rows(reference))


def test_local_processes_give_the_same_rows(reference, tmp_path):
    run_experiment(load_experiment(SMALL), tmp_path, workers=2, progress=False)
    pd.testing.assert_frame_equal(rows(tmp_path), rows(reference))


def test_pareto_and_frontier_on_real_runs(reference):
    df = load(reference)
    summary = summarize(df, 0.95, bound=1.0)
    assert len(summary) == 6
    front = pareto(summary)
    # nothing on the frontier is beaten on both time and error by another configuration
    for _, f in front.iterrows():
        better = summary[
            (summary.time_ratio_mean < f.time_ratio_mean) & (summary.max_error_q95_m < f.max_error_q95_m)
        ]
        assert better.empty
    table = frontier(df, bounds=[0.5, 1.0, 2.0, 5.0], quantile=0.95)
    assert set(table.localization) == {"gps_sigma=0.05", "gps_sigma=0.5", "gps_sigma=1"}
    for row in table.itertuples():
        grade = df[df.gps_sigma == float(row.localization.split("=")[1])]
        share = grade.assign(ok=grade.completed & (grade.max_cross_track_m <= row.bound_m))
        held = share.groupby("planner")["ok"].mean() >= 0.95  # checked here without the module
        if np.isnan(row.time_ratio):
            assert not held.any()
            continue
        assert held[row.planner]
        ratio = grade[grade.completed].groupby("planner")["time_ratio"].mean()
        assert ratio[row.planner] == pytest.approx(row.time_ratio)
        assert all(ratio[p] >= row.time_ratio - 1e-12 for p in held.index[held])


def test_report_writes_the_frontier_summary_and_plots(reference):
    out = subprocess.run(
        [sys.executable, "-m", "experiments.cli", "report", str(reference), "--bounds", "0.5", "2"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "summary.md" in out.stdout
    text = (reference / "summary.md").read_text()
    assert "## Frontier" in text and "| 0.5 m" in text and "| 2 m" in text
    table = pd.read_csv(reference / "frontier.csv")  # plain pandas
    assert len(table) == 3 * 2 and list(table.columns[:4]) == [
        "localization",
        "bound_m",
        "quantile",
        "time_ratio",
    ]
    assert {"quantile_error_m", "agents", "censored", "reason"} <= set(table.columns)
    for png in ("frontier.png", "pareto.png", "error_cdf.png"):
        assert (reference / png).read_bytes()[:4] == b"\x89PNG"


def test_a_failing_run_is_recorded_and_the_others_land(tmp_path, monkeypatch):
    import experiments.runner as runner

    real = runner.run_point

    def flaky(exp_dict, point, journal=None):
        if point["gps_sigma"] == 0.5 and point["planner"] == "thesis":
            raise RuntimeError("injected failure")
        return real(exp_dict, point, journal)

    monkeypatch.setattr(runner, "run_point", flaky)
    counts = run_experiment(load_experiment(SMALL), tmp_path, workers=1, progress=False)
    assert tally(counts) == {"done": 5, "skipped": 0, "failed": 1}
    errors = list((tmp_path / "runs").glob("*.error.json"))
    assert len(errors) == 1 and "injected failure" in errors[0].read_text()
    monkeypatch.setattr(runner, "run_point", real)
    # A resume reports the failed run as failed, without running it again ...
    again = run_experiment(load_experiment(SMALL), tmp_path, progress=False)
    assert tally(again) == {"done": 0, "skipped": 5, "failed": 1} and again["failed_before"] == 1
    # ... and --retry-failed runs only the failed point again.
    retried = run_experiment(load_experiment(SMALL), tmp_path, progress=False, retry_failed=True)
    assert tally(retried) == {"done": 1, "skipped": 5, "failed": 0}
    assert not list((tmp_path / "runs").glob("*.error.json"))


def test_highway_peer_races_highway_envs_controlled_vehicle():
    from experiments.config import load_experiment as load_exp
    from experiments.highway_peer import run_highway_peer

    exp = load_exp(Path(__file__).resolve().parents[1] / "experiments" / "highway_peer.toml")
    exp.grid["vmax"] = [15.0]
    rows = {r["follower"]: r for r in run_highway_peer(exp)}
    ours, theirs = rows["pathfleet default"], rows["highway-env ControlledVehicle"]
    from networks.highway import loop_route, make_road, route_path

    road = make_road("racetrack-v0")
    lap = route_path(road, loop_route(road)).length  # both laps are timed on this chain
    assert 340.0 < lap < 348.2  # racetrack lane 0 is 348.2 m; the chain cuts its kinks
    # Held at 15 m/s on the path: the closed form, to the time its small errors cost.
    assert abs(ours["lap_time_s"] * 15.0 / lap - 1) < 1e-4
    assert abs(theirs["lap_time_s"] * 15.0 / lap - 1) < 0.02  # the same speed, another line
    assert ours["max_cross_track_m"] < 0.1 < theirs["max_cross_track_m"]


def edited(tmp_path, old: str, new: str) -> Path:
    """The small experiment with one line changed, next to a copy of its network."""
    text = SMALL.read_text().replace(
        '"../../networks/data/spider.net.xml"', f'"{SMALL.parents[2]}/networks/data/spider.net.xml"'
    )
    assert old in text
    file = tmp_path / "small.toml"
    file.write_text(text.replace(old, new))
    return file


@pytest.mark.parametrize(
    "old, new, key",
    [
        ("max_time_s = 120", "max_time_s = 100", "identity.max_time_s"),
        ("dt = 0.1", "dt = 0.05", "identity.dt"),
        ("seed = 11", "seed = 12", "identity.seed"),
        ("seed = 2", "seed = 3", "identity.routes.seed"),
        ("agents = 40", "agents = 30", "identity.fleet.agents"),
        ("depart_every_s = 0.5", "depart_every_s = 0.4", "identity.fleet.depart_every_s"),
        ("spider.net.xml", "grid.net.xml", "identity.network"),
        ("vmax = 10.0", "vmax = 9.0", "grid/agent settings"),
    ],
)
def test_an_edited_experiment_into_the_same_folder_does_not_reuse_its_runs(
    reference, tmp_path, capsys, old, new, key
):
    from experiments.cli import main

    before = sorted(p.name for p in (reference / "runs").iterdir())
    manifest = (reference / "manifest.json").read_bytes()
    code = main(["run", str(edited(tmp_path, old, new)), "--out", str(reference), "--quiet"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert "holds the runs of another experiment" in err and key in err and "--force-new" in err
    assert sorted(p.name for p in (reference / "runs").iterdir()) == before  # nothing reused or lost
    assert (reference / "manifest.json").read_bytes() == manifest  # the manifest is never rewritten


def test_force_new_moves_the_old_runs_aside_and_runs_the_edited_experiment(reference, tmp_path):
    import shutil

    out = tmp_path / "out"
    shutil.copytree(reference, out)
    exp = load_experiment(edited(tmp_path, "max_time_s = 120", "max_time_s = 100"))
    counts = run_experiment(exp, out, progress=False, force_new=True)
    assert tally(counts) == {"done": 6, "skipped": 0, "failed": 0}
    (aside,) = out.glob("replaced-*")
    assert len(list((aside / "runs").glob("*.parquet"))) == 6  # the old runs are kept
    assert '"max_time_s": 100' in (out / "manifest.json").read_text()
    assert not set(rows(out)["run_id"]) & set(rows(reference)["run_id"])


def test_fits_are_kept_on_disk_a_second_run_fits_nothing_and_an_edited_network_refits(tmp_path, monkeypatch):
    import shutil

    from experiments import point_fleet

    monkeypatch.setenv("PATHFLEET_CACHE", str(tmp_path / "cache"))
    net = tmp_path / "spider.net.xml"
    shutil.copy(SPIDER, net)
    key = point_fleet.traffic_experiment(network=str(net), route_count=12).routes

    def fit():
        point_fleet.route_set.cache_clear()  # this process's own cache: the disk's is under test
        before = dict(point_fleet.FIT_COUNTS)
        routes = point_fleet.route_set(key, preset("passenger"), "g2", False)
        return routes, {k: point_fleet.FIT_COUNTS[k] - before.get(k, 0) for k in ("fitted", "cached")}

    cold, counted = fit()
    assert counted == {"fitted": 12, "cached": 0}
    warm, counted = fit()
    assert counted == {"fitted": 0, "cached": 12}
    for a, b in zip(cold.geometries, warm.geometries, strict=True):
        s = np.linspace(0.0, a.path.length, 200)
        assert np.array_equal(np.column_stack(a.path.position(s)), np.column_stack(b.path.position(s)))
        assert a.lane == b.lane and np.array_equal(a.stretch_start, b.stretch_start)
    net.write_text(net.read_text() + "<!-- edited -->\n")
    _, counted = fit()
    assert counted == {"fitted": 12, "cached": 0}


def test_the_fit_cache_keeps_only_this_fitters_fits(tmp_path, monkeypatch):
    import sqlite3

    from experiments import fit_cache, point_fleet

    monkeypatch.setenv("PATHFLEET_CACHE", str(tmp_path / "cache"))
    key = point_fleet.traffic_experiment(network=str(SPIDER), route_count=4).routes
    for fitter in ("an older fitter", fit_cache.fitter_digest()):
        monkeypatch.setattr(fit_cache, "fitter_digest", lambda fitter=fitter: fitter)
        point_fleet.route_set.cache_clear()
        point_fleet.route_set(key, preset("passenger"), "g2", False)
    with sqlite3.connect(fit_cache.cache_file()) as db:
        kept = db.execute("SELECT fitter, COUNT(*) FROM fits GROUP BY fitter").fetchall()
    assert kept == [(fitter, 4)]  # the older fitter's 4 fits went as this one's were written


def test_without_room_for_the_fit_cache_routes_are_fitted_all_the_same(tmp_path, monkeypatch):
    from experiments import point_fleet

    (tmp_path / "a file").write_text("not a folder")
    monkeypatch.setenv("PATHFLEET_CACHE", str(tmp_path / "a file"))  # no cache can go there
    point_fleet.route_set.cache_clear()
    before = point_fleet.FIT_COUNTS["fitted"]
    key = point_fleet.traffic_experiment(network=str(SPIDER), route_count=3).routes
    routes = point_fleet.route_set(key, preset("passenger"), "g2", False)
    assert len(routes.geometries) == 3 and point_fleet.FIT_COUNTS["fitted"] - before == 3


def test_a_sweep_with_its_fits_from_disk_gives_the_rows_of_one_that_fitted(reference, tmp_path, monkeypatch):
    monkeypatch.setenv("PATHFLEET_CACHE", str(tmp_path / "cache"))
    for folder in ("cold", "warm"):
        cmd = [sys.executable, "-m", "experiments.cli", "run", str(SMALL), "--out", str(tmp_path / folder)]
        subprocess.run([*cmd, "--quiet"], check=True, capture_output=True)
    assert (tmp_path / "cache" / "fits.sqlite").is_file()
    pd.testing.assert_frame_equal(rows(tmp_path / "warm"), rows(tmp_path / "cold"))
    pd.testing.assert_frame_equal(rows(tmp_path / "cold"), rows(reference))


def test_by_default_a_sweep_uses_the_usable_cores_at_most_one_per_run_as_memory_allows(monkeypatch):
    from experiments import config

    monkeypatch.setattr(config.os, "sched_getaffinity", lambda _pid: {0, 1, 2, 3})
    per_run = config.RUN_BASE_BYTES + 1000 * config.BYTES_PER_AGENT
    monkeypatch.setattr(config, "_available_memory", lambda: 100 * per_run)
    assert config.usable_workers(runs=12, agents=1000) == 4  # the cores
    assert config.usable_workers(runs=3, agents=1000) == 3  # the runs
    monkeypatch.setattr(config, "_available_memory", lambda: 2 * per_run + per_run // 2)
    assert config.usable_workers(runs=12, agents=1000) == 2  # the memory: two runs fit, not three
    monkeypatch.setattr(config, "_available_memory", lambda: 0)
    assert config.usable_workers(runs=12, agents=1000) == 1  # never none


def test_a_signal_while_held_back_is_raised_once_the_block_ends_and_prints_nothing(capfd):
    # The CI failure this guards: SIGTERM taken by a BLAS thread, its handler run inside
    # os.fork's at-fork hook, where the exception was printed and swallowed.
    with pytest.raises(Interrupted) as stop, interrupts_raise() as interrupts:
        with interrupts.held_back():
            threading.Thread(target=os.kill, args=(os.getpid(), signal.SIGTERM)).start()
            deadline = time.time() + 10
            while not interrupts.caught and time.time() < deadline:
                time.sleep(0.001)
            pid = os.fork()  # the at-fork hooks run with the signal caught
            if pid == 0:
                os._exit(0)
            os.waitpid(pid, 0)
            finished_block = True
    assert finished_block and stop.value.code == 128 + signal.SIGTERM
    assert interrupts.caught == [signal.SIGTERM]
    assert capfd.readouterr().err == ""
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # restored


@pytest.mark.parametrize("signum, workers", [(signal.SIGINT, 1), (signal.SIGTERM, 2)])
def test_an_interrupt_mid_sweep_keeps_the_done_runs_and_a_resume_gives_the_uninterrupted_rows(
    reference, tmp_path, signum, workers
):
    out = tmp_path / "interrupted"
    cmd = [sys.executable, "-m", "experiments.cli", "run", str(SMALL), "--out", str(out), "--quiet"]
    cmd += ["--workers", str(workers)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline:
        done = list((out / "runs").glob("*.parquet")) if (out / "runs").is_dir() else []
        if 1 <= len(done) < 6:
            break
        time.sleep(0.02)
    proc.send_signal(signum)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signum, stderr
    assert "Traceback" not in stdout + stderr
    kept = len(list((out / "runs").glob("*.parquet")))
    assert 1 <= kept < 6  # it really stopped mid-sweep
    assert not [p for p in (out / "runs").iterdir() if not p.name.endswith(".parquet")]  # no partial file
    (resume,) = [line.split("resume with: ")[1] for line in stdout.splitlines() if "resume with: " in line]
    assert resume.startswith("pathfleet run ") and f"--out {out}" in resume
    resumed = subprocess.run(
        [sys.executable, "-m", "experiments.cli", *resume.split()[1:], "--quiet"],
        capture_output=True,
        text=True,
    )
    assert resumed.returncode == 0, resumed.stderr
    assert f"{6 - kept} runs done, {kept} already complete" in resumed.stdout
    pd.testing.assert_frame_equal(rows(out), rows(reference))


def test_a_run_in_which_no_agent_arrives_warns_and_counts_its_own_agents(tmp_path):
    exp = load_experiment(SMALL)
    exp.max_time_s, exp.grid = 1.0, {}
    counts = run_experiment(exp, tmp_path, progress=False, say=lambda *_: None)
    assert counts["warnings"] == {"no agent arrived in max_time_s; raise max_time_s": 1}
    df = load(tmp_path)
    assert set(df["warning"]) == {"no agent arrived in max_time_s; raise max_time_s"}
    assert set(df["agents"]) == {len(df)} == {40}
