"""The frontier (fastest setting per grade and bound) and the error-bounded speed tune."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from experiments.analysis import frontier, frontier_grid, load
from experiments.config import load_experiment
from experiments.runner import run_experiment

TUNE = Path(__file__).resolve().parent / "data" / "tune.toml"


def agents(grade, scale, errors, ratio, completed=None):
    n = len(errors)
    return pd.DataFrame(
        {
            "localization": grade,
            "speed_scale": scale,
            "max_cross_track_m": errors,
            "time_ratio": ratio,
            "completed": [True] * n if completed is None else completed,
            "run_id": f"{grade}-{scale}",
        }
    )


def test_frontier_of_a_hand_made_frame():
    """Two grades, three scales, 20 agents each: at p95, one agent of 20 may exceed a
    bound and two may not."""
    low = np.full(20, 0.05)
    df = pd.concat(
        [
            agents("rtk", 0.5, low, 2.0),
            agents("rtk", 0.8, np.r_[np.full(19, 0.15), 9.0], 1.25),  # one outlier: p95 is 0.15
            agents("rtk", 1.0, np.r_[np.full(18, 0.15), 0.4, 0.4], 1.0),  # two at 0.4: p95 is 0.4
            agents("gps", 0.5, np.full(20, 1.5), 2.0),
            agents("gps", 0.8, np.full(20, 0.3), 1.25, completed=[True] * 18 + [False] * 2),
            agents("gps", 1.0, np.full(20, 3.0), 1.0),
        ]
    )
    table = frontier(df, bounds=[0.1, 0.2, 0.5, 2.0, 5.0], quantile=0.95)
    got = {(r.localization, r.bound_m): (r.time_ratio, r.speed_scale) for r in table.itertuples()}
    assert got[("rtk", 0.1)] == (2.0, 0.5)
    assert got[("rtk", 0.2)] == (1.25, 0.8)  # the outlier is within the 5 %
    assert got[("rtk", 0.5)] == (1.0, 1.0)
    assert got[("gps", 2.0)] == (2.0, 0.5)  # 0.8 has 10 % incomplete: they count as failing
    assert got[("gps", 5.0)] == (1.0, 1.0)
    assert list(table.localization.drop_duplicates()) == ["rtk", "gps"]  # best grade first
    miss = table[(table.localization == "gps") & (table.bound_m == 0.5)].iloc[0]
    assert np.isnan(miss.time_ratio) and "speed_scale=0.5" in miss.reason and "1.5 m" in miss.reason
    for _, part in table.groupby("localization"):
        ratios = part.sort_values("bound_m").time_ratio.fillna(1e9).to_numpy()  # unreachable: slowest
        assert np.all(np.diff(ratios) <= 0)  # monotone: never slower for a looser bound
    grid = frontier_grid(table)
    assert grid.loc[grid.localization == "rtk", "0.2 m"].item() == "1.250 (0.8)"
    assert grid.loc[grid.localization == "gps", "0.1 m"].item() == "-"


@pytest.mark.parametrize("bounds, quantile", [([0.0], 0.95), ([0.1], 1.0), ([0.1], 0.0)])
def test_frontier_refuses_bad_bounds_and_quantiles(bounds, quantile):
    with pytest.raises(ValueError):
        frontier(agents("rtk", 1.0, [0.1], 1.0), bounds, quantile)


@pytest.fixture(scope="module")
def tuned(tmp_path_factory):
    out = tmp_path_factory.mktemp("tune")
    cmd = [sys.executable, "-m", "experiments.cli", "tune", str(TUNE), "--bound", "0.003", "--out", str(out)]
    done = subprocess.run([*cmd, "--json", "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    (row,) = json.loads(done.stdout)
    return out, row, cmd


def holds(df, bound, share=0.95):
    """At least ``share`` of the agents completed within ``bound``."""
    return ((df["max_cross_track_m"] <= bound) & df["completed"]).mean() >= share


def test_tune_finds_a_scale_that_holds_the_bound_and_10_percent_more_does_not(tuned, tmp_path):
    _, row, _ = tuned
    scale = row["speed_scale"]
    assert 0.1 < scale < 0.9 and row["quantile_error_m"] <= 0.003 and row["agents"] == 40
    assert row["runs"] <= 2 + int(np.ceil(np.log2(1 / 0.01)))  # bisection, not a scan
    exp = load_experiment(TUNE)
    exp.grid["speed_scale"] = [scale, round(1.1 * scale, 4)]
    run_experiment(exp, tmp_path, progress=False)  # a plain run at the scale and at 1.1x
    df = load(tmp_path)
    at, above = (df[df.speed_scale == s] for s in exp.grid["speed_scale"])
    assert holds(at, 0.003) and not holds(above, 0.003)
    assert abs(at["time_ratio"].mean() - row["time_ratio"]) < 1e-12  # the same run as the probe


def test_a_tune_resumes_from_its_probes(tuned):
    out, row, cmd = tuned
    again = subprocess.run([*cmd, "--json", "--quiet"], capture_output=True, text=True)
    assert json.loads(again.stdout) == [row]
    assert len(list((out / "runs").glob("*.parquet"))) == row["runs"]  # no new probe ran


def test_a_tune_whose_every_agent_fails_says_why_and_exits_1(tmp_path):
    exp = tmp_path / "short.toml"
    text = TUNE.read_text().replace("max_time_s = 400", "max_time_s = 2")
    exp.write_text(text.replace("../../networks", str(TUNE.parents[2] / "networks")))
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "experiments.cli",
            "tune",
            str(exp),
            "--bound",
            "0.1",
            "--out",
            str(tmp_path / "o"),
        ],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 1
    assert "no scale holds the bound: no scale tried lets 95% of agents finish" in done.stdout
    assert "raise max_time_s" in done.stdout


def test_an_interrupted_tune_prints_a_resume_with_every_setting_it_ran_with(monkeypatch, capsys):
    import signal

    import experiments.tune
    from experiments.cli import build_parser, main
    from experiments.interrupts import Interrupted

    def interrupted(*_args, **_kwargs):
        raise Interrupted(signal.SIGINT)

    monkeypatch.setattr(experiments.tune, "tune", interrupted)
    argv = ["tune", str(TUNE), "--bound", "0.2", "--quantile", "0.9", "--tolerance", "0.05", "--workers", "2"]
    assert main([*argv, "--out", "somewhere"]) == 130
    resume = capsys.readouterr().out.split("resume with: ")[1].split()
    assert resume[0] == "pathfleet"
    given, resumed = (
        build_parser().parse_args([*argv, "--out", "somewhere"]),
        build_parser().parse_args(resume[1:]),
    )
    for key in ("experiment", "bound", "quantile", "tolerance", "workers", "out"):
        assert getattr(resumed, key) == getattr(given, key), key


def test_censored_agents_count_with_their_error_so_far_and_stay_out_of_the_time_ratio():
    """A hand-made traffic frame with a known answer. At full speed 8 agents complete
    (errors 1-8 cm, time ratio 1.1), one is still driving when the window closes (15 cm so
    far, its time ratio 5 must not count), one collided (it exceeds every bound) and one
    never departed (it is not counted). The 90 % quantile of the 10 that drove is the 9th
    smallest: 15 cm, so full speed holds 0.2 m; counted as a failure, the censored agent
    would make it infinite. Half speed: 10 agents complete within 5 cm at ratio 2.0."""

    def agent(scale, error, reason, ratio):
        done = reason == "arrived"
        return {"localization": "rtk", "speed_scale": scale, "max_cross_track_m": error, "completed": done,
                "reason": reason, "time_ratio": ratio, "run_id": f"r{scale}"}  # fmt: skip

    rows = [agent(1.0, e / 100, "arrived", 1.1) for e in range(1, 9)]
    rows += [agent(1.0, 0.15, "window_end", 5.0), agent(1.0, 0.03, "collision", np.nan)]
    rows += [agent(1.0, 0.0, "never departed", np.nan)]
    rows += [agent(0.5, e / 200, "arrived", 2.0) for e in range(1, 11)]
    table = frontier(pd.DataFrame(rows), bounds=[0.1, 0.2], quantile=0.9).set_index("bound_m")
    assert table.loc[0.1, "speed_scale"] == 0.5 and table.loc[0.1, "time_ratio"] == pytest.approx(2.0)
    assert table.loc[0.2, "speed_scale"] == 1.0 and table.loc[0.2, "time_ratio"] == pytest.approx(1.1)
    assert table.loc[0.2, "quantile_error_m"] == pytest.approx(0.15)
    assert (table.loc[0.2, "agents"], table.loc[0.2, "censored"]) == (10, 1)


def test_in_traffic_the_frontier_ranks_against_sumo_alone_within_the_overlap_bound():
    """A hand-made traffic frame at two shares. Per share, full speed is faster against
    SUMO alone (1.05) but overlaps 200 times per 1,000 agent-km over its two runs (4 and
    0 episodes in 10 km each); 0.8 is slower (1.10) with 50 (1 in 20 km). Without a
    safety bound the frontier takes full speed, with ``max_overlaps`` 100 it takes 0.8,
    with 10 none, saying why. Every agent is within 5 cm."""
    rows = []
    for share in (0.5, 1.0):
        for scale, ratio, events, km in ((1.0, 1.05, (4, 0), 10.0), (0.8, 1.10, (1,), 20.0)):
            for run, count in enumerate(events):
                rate = 1000.0 * count / km
                for k in range(10):  # 10 agents a run, km / 10 each
                    rows.append({"localization": "rtk", "agent_share": share, "speed_scale": scale,
                                 "max_cross_track_m": 0.01 + k / 500, "completed": True, "reason": "arrived",
                                 "time_ratio": 2.0 * ratio, "time_ratio_vs_sumo": ratio,
                                 "distance_m": 100.0 * km, "overlaps_per_1000_km": rate,
                                 "run_id": f"{share}-{scale}-{run}"})  # fmt: skip
    df = pd.DataFrame(rows)
    free = frontier(df, bounds=[0.1], quantile=0.95).set_index("agent_share")
    assert (free["speed_scale"] == 1.0).all()
    assert free["time_ratio_vs_sumo"].tolist() == pytest.approx([1.05, 1.05])
    assert free["overlaps_per_1000_km"].tolist() == pytest.approx([200.0, 200.0])  # 4 in 20 km
    safe = frontier(df, bounds=[0.1], quantile=0.95, max_overlaps=100).set_index("agent_share")
    assert (safe["speed_scale"] == 0.8).all() and safe["overlaps_per_1000_km"].tolist() == pytest.approx(
        [50, 50]
    )
    assert (safe["agents"] == 10).all() and safe["time_ratio"].tolist() == pytest.approx([2.2, 2.2])
    none = frontier(df, bounds=[0.1], quantile=0.95, max_overlaps=10)
    assert none["time_ratio_vs_sumo"].isna().all()
    assert (
        none["reason"].str.contains("every setting that holds 0.1 m has over 10 overlaps per 1,000 km").all()
    )
    grid = frontier_grid(safe.reset_index())
    assert (
        list(grid.columns) == ["localization", "agent_share", "0.1 m"]
        and grid["0.1 m"][0] == "1.100 (0.8), 50/1000 km, 10 agents"
    )


def test_the_tune_says_when_the_error_is_not_monotone_in_speed():
    """The issue's measurement: RTK's p95 error 0.074 m at full speed, 0.086 m at a quarter."""
    from experiments.tune import Probe, monotonicity

    probes = [Probe(1.0, True, 0.074, 1.1, 100, 100), Probe(0.25, True, 0.086, 2.9, 100, 100)]
    note = monotonicity(probes, 0.95)
    assert "not monotone in speed: 0.074 m at speed_scale 1, 0.086 m at 0.25" in note
    falling = [Probe(1.0, True, 0.074, 1.1, 100, 100), Probe(0.5, True, 0.050, 1.9, 100, 100)]
    assert monotonicity(falling, 0.95) == ""
