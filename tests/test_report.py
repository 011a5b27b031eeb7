"""``pathfleet report`` on every kind of folder ``pathfleet run`` writes: all failed, one
point, all censored in traffic and without any overlap, folders combined, and folders of
different scenarios refused. Each folder is a real run."""

import json
from pathlib import Path

import pandas as pd
import pytest
from pathfleet_cli import pathfleet

from experiments.config import load_experiment
from experiments.runner import row_files, run_experiment

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "tests" / "data" / "small.toml"


def small_folder(out: Path, max_time_s: float = 120.0, grid=None) -> Path:
    exp = load_experiment(SMALL)
    exp.max_time_s, exp.grid = max_time_s, {} if grid is None else grid
    run_experiment(exp, out, progress=False, say=lambda *_: None)
    return out


def report(*args):
    done = pathfleet("report", *args)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stdout + done.stderr
    return done


def test_a_folder_where_every_agent_failed_gets_a_summary_that_says_so(tmp_path):
    out = small_folder(tmp_path / "none", max_time_s=1.0)
    report(out)
    text = (out / "summary.md").read_text()
    assert "None of the 40 agents completed its route" in text and "raise max_time_s" in text
    table = pd.read_csv(out / "frontier.csv")
    assert table["time_ratio"].isna().all() and table["reason"].str.contains("under 95% of agents").all()
    assert "No frontier plot" in text and not (out / "frontier.png").exists()


def test_one_point_gives_a_frontier_of_one_setting(tmp_path):
    out = small_folder(tmp_path / "one")
    report(out, "--bounds", "0.5", "5")
    table = pd.read_csv(out / "frontier.csv")
    assert len(table) == 2 and table.loc[1, "agents"] == 40
    assert table.loc[1, "time_ratio"] >= 1.0  # against the time-optimal bound, which no agent beats
    assert (out / "frontier.png").read_bytes()[:4] == b"\x89PNG"


def test_folders_of_one_network_combine_and_of_two_are_refused(tmp_path):
    a = small_folder(tmp_path / "a", grid={"gps_sigma": [0.05]})
    b = small_folder(tmp_path / "b", grid={"gps_sigma": [1.0]})
    both = tmp_path / "both"
    report(a, b, "--out", both, "--bounds", "0.5", "5")
    table = pd.read_csv(both / "frontier.csv")
    assert set(table["localization"]) == {"gps_sigma=0.05", "gps_sigma=1"}
    assert "80 agent runs in 2 runs" in (both / "summary.md").read_text()
    # a folder of another network is refused, in one line naming it
    other = tmp_path / "other"
    other.mkdir()
    manifest = json.loads((a / "manifest.json").read_text())
    manifest["identity"]["network_sha256"] = "0" * 64
    (other / "manifest.json").write_text(json.dumps(manifest))
    (other / "runs").mkdir()
    for f in (a / "runs").glob("*.parquet"):
        (other / "runs" / f.name).write_bytes(f.read_bytes())
    done = pathfleet("report", a, other, "--out", tmp_path / "mixed")
    assert done.returncode == 2 and "a report combines folders of one scenario" in done.stderr
    assert str(other) in done.stderr and len(done.stderr.strip().splitlines()) == 1


@pytest.fixture(scope="module")
def censored(tmp_path_factory):
    """SUMO's ``cross`` for 12 s: every agent that departs is still driving when the window
    closes, and no two bodies overlap."""
    tmp = tmp_path_factory.mktemp("censored")
    exp = tmp / "cross.toml"
    exp.write_text(
        'scenario = "sumo:tools/game/cross.sumocfg"\nmax_time_s = 12\n'
        '[fleet]\ninteractions = true\n[agent]\nMp = 0.1\nts = 2.0\nlocalization = "rtk"\n'
    )
    out = tmp / "out"
    done = pathfleet("run", exp, "--out", out, "--quiet")
    assert done.returncode == 0, done.stdout + done.stderr
    return out


def test_traffic_where_every_agent_is_censored_and_none_overlaps(censored):
    df = pd.read_parquet(row_files(censored / "runs")[0])
    assert not df["completed"].any() and (df["reason"].isin({"window_end", "never departed"})).all()
    assert (df["reason"] == "window_end").sum() > 0 and df["overlaps_per_1000_km"].iloc[0] == 0.0
    report(censored)  # at the default quantile: the report that once crashed on a log axis
    table = pd.read_csv(censored / "frontier.csv")
    # the quantile rests on the censored agents' errors so far; nothing can be timed
    departed = int((df["reason"] == "window_end").sum())
    assert table["time_ratio"].isna().all() and (table["agents"] == 0).all()
    loose = table.iloc[-1]["reason"]  # 1 m: held by the errors so far, but nothing to time
    assert f"over {departed} agents, {departed} still driving when the window closed" in loose
    assert "none completed: nothing to time" in loose
    text = (censored / "summary.md").read_text()
    assert "no overlap in any run" in text and "## Against SUMO alone" in text


def test_a_folder_whose_every_run_failed_says_where_the_reasons_are(tmp_path):
    import experiments.runner as runner

    def failing(exp, point, journal=None):
        raise RuntimeError("injected failure")

    exp = load_experiment(SMALL)
    exp.grid = {}
    original, runner.run_point = runner.run_point, failing
    try:
        run_experiment(exp, tmp_path, progress=False, say=lambda *_: None)
    finally:
        runner.run_point = original
    done = pathfleet("report", tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert "no run results, 1 runs failed (their reasons: runs/*.error.json)" in done.stderr


def test_a_grid_of_a_named_setting_and_speed_scales_is_labelled_by_name(tmp_path):
    """A planner swept with the speed scale: the lines of the plots and the price of
    slowing down are labelled by the planner's name (a number format once crashed here)."""
    out = small_folder(
        tmp_path / "planners", grid={"planner": ["time-optimal", "thesis"], "speed_scale": [0.6, 1.0]}
    )
    report(out, "--bounds", "0.5", "5")
    text = (out / "summary.md").read_text()
    slowing = text.split("## The price of slowing down")[1].split("\n\n")[1].splitlines()
    assert len(slowing) == 2  # one grade, two planners
    assert sum(line.startswith("- default, planner thesis: speed scale 1 -> 0.6") for line in slowing) == 1
    assert (out / "speed_scale.png").read_bytes()[:4] == b"\x89PNG"


def test_the_soak_reads_a_run_written_before_the_separations_parts():
    """A soak resumed on a folder whose runs predate the separation's parts shows NaN and
    names no lanes, and one that has them names its worst lanes in order."""
    import math

    from experiments.soak import _separation, beyond_lines

    old = _separation(pd.DataFrame({"separation_p99_m": [0.9]}))
    assert math.isnan(old["separation_along_p99_m"]) and old["separation_beyond_lanes"] == {}
    lanes = json.dumps({":J_0_0": 9, "a_0": 4, "b_1": 2, "c_0": 1})
    new = _separation(pd.DataFrame({"separation_along_p99_m": [0.35], "separation_beyond_share": [0.007],
                                    "separation_beyond_lanes": [lanes]}))  # fmt: skip
    rows = [{"scenario": "old", "localization": "truth", **old},
            {"scenario": "city", "localization": "rtk", **new}]  # fmt: skip
    assert beyond_lines(rows) == ["city rtk: :J_0_0 (9), a_0 (4), b_1 (2)"]
