"""Each run in a process of its own: a run killed by a signal (as a native crash inside SUMO
kills it) leaves its ``.error.json`` with SUMO's time, the step and the last SUMO calls, the
other runs land, a resume reports it as failed, and ``--retry-failed`` runs it again."""

import json
import os
import signal
import threading
import time
from pathlib import Path

from pathfleet_cli import pathfleet

from experiments.config import load_experiment
from experiments.runner import Sweep, row_files

ROOT = Path(__file__).resolve().parents[1]
COUPLED = """
name = "coupled"
network = "{net}"
max_time_s = 40
dt = 0.1
seed = 3
[routes]
count = 6
seed = 1
[fleet]
agents = 12
depart_every_s = 1.0
interactions = true
[agent]
Mp = 0.1
ts = 2.0
localization = "truth"
[grid]
speed_scale = [0.6, 0.8, 1.0]
"""


def test_a_run_killed_by_sigsegv_leaves_its_record_and_the_others_land(tmp_path):
    file = tmp_path / "coupled.toml"
    file.write_text(COUPLED.format(net=ROOT / "networks" / "data" / "grid.net.xml"))
    exp = load_experiment(file)
    out = tmp_path / "out"
    sweep = Sweep.open(exp, out, exp.points(), say=lambda *_: None)
    victim = {}

    def started(job):
        """Kill the first run's process with SIGSEGV once SUMO has made 50 steps in it."""
        if victim:
            return
        victim["rid"] = job.rid

        def kill_when_stepping():
            deadline = time.time() + 120
            while job.journal()["step"] < 50 and time.time() < deadline:
                time.sleep(0.01)
            os.kill(job.process.pid, signal.SIGSEGV)

        threading.Thread(target=kill_when_stepping, daemon=True).start()

    counts = sweep.run(exp.points(), workers=1, progress=False, started=started)
    assert (counts["done"], counts["failed"]) == (2, 1)
    runs = out / "runs"
    record = json.loads((runs / f"{victim['rid']}.error.json").read_text())
    assert record["signal"] == "SIGSEGV" and "SIGSEGV" in record["reason"]
    journal = record["journal"]
    assert journal["step"] >= 50 and journal["sumo_time_s"] >= 5.0  # SUMO's time, 0.1 s steps
    assert any(call.endswith("simulationStep()") for call in journal["last_sumo_calls"])
    assert "Fatal Python error: Segmentation fault" in record["native_stack"]
    assert len(row_files(runs)) == 2 and len(list(runs.glob("*.overlaps.parquet"))) == 2
    assert not [p.name for p in runs.iterdir() if p.name.startswith(".")]  # no partial file

    resumed = pathfleet("run", file, "--out", out, "--quiet")
    assert resumed.returncode == 1
    assert f"run {victim['rid']} failed before (killed by SIGSEGV" in resumed.stdout
    assert "0 runs done, 2 already complete, 1 failed" in resumed.stdout

    retried = pathfleet("run", file, "--out", out, "--quiet", "--retry-failed")
    assert retried.returncode == 0, retried.stderr
    assert "1 runs done, 2 already complete, 0 failed" in retried.stdout
    assert not list(runs.glob("*.error.json"))


def test_a_run_that_hangs_is_killed_by_the_watchdog_and_recorded(tmp_path):
    file = tmp_path / "coupled.toml"
    file.write_text(COUPLED.format(net=ROOT / "networks" / "data" / "grid.net.xml"))
    exp = load_experiment(file)
    points = exp.points()[:1]
    sweep = Sweep.open(exp, tmp_path / "out", exp.points(), say=lambda *_: None)

    def freeze(job):  # SIGSTOP: alive, but making no progress
        os.kill(job.process.pid, signal.SIGSTOP)

    counts = sweep.run(points, progress=False, watchdog_s=2.0, started=freeze)
    assert counts["failed"] == 1
    (error,) = (tmp_path / "out" / "runs").glob("*.error.json")
    assert "hung: no progress for" in json.loads(error.read_text())["reason"]
