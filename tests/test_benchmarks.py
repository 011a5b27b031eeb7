"""Benchmark scripts run and print the documented JSON rows (figures are measured, not asserted)."""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def json_rows(script, *args):
    """Run ``benchmarks/<script>`` with ``--json`` and the arguments; its rows."""
    cmd = [sys.executable, str(ROOT / "benchmarks" / script), "--json", *args]
    return json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)


def test_agent_step_rows_are_every_variant_with_its_ratio_to_the_peer():
    rows = json_rows("agent_step.py", "--agents", "1", "50")
    peer = next(r for r in rows if r["system"] == "scalar-appendix-c")
    variants = [("pathfleet-default", False), ("pathfleet-thesis", False), ("pathfleet-default", True)]
    asked = sorted((system, n, sensors) for n in (1, 50) for system, sensors in variants)
    assert sorted((r["system"], r["agents"], r["sensors"]) for r in rows if r is not peer) == asked
    for row in rows:  # each ratio is of two rates timed in this run
        assert row["agent_steps_per_s"] > 0
        assert abs(row["ratio_to_peer"] * peer["agent_steps_per_s"] / row["agent_steps_per_s"] - 1) < 1e-12


def test_scalar_port_follows_the_path_like_the_batched_thesis_loop():
    from experiments.tables import load_script
    from experiments.thesis import APPENDIX_C, run

    thesis_loop = load_script(ROOT / "benchmarks" / "thesis_loop.py")

    steps, max_error = thesis_loop.run(thesis_loop.APPENDIX_C)
    batched = run(APPENDIX_C, "thesis")
    # same algorithm, point-sampled instead of exact geometry: same step count, similar error
    assert abs(steps - round(batched.traversal_time_s / APPENDIX_C.dt)) <= 2
    assert abs(max_error - batched.max_cross_track_m) < 0.01


def test_fleet_scale_benchmark_json_rows():
    rows = json_rows("fleet_scale.py", "--agents", "300", "--routes=20", "--waiting", "1500")
    waiting = ["pathfleet, 10% on the road", "pathfleet, 10% on the road, whole batch stepped"]
    assert {r["system"] for r in rows} == {"pathfleet", "highway-env", "libsumo", *waiting}
    for name in waiting:  # timed while the tenth that departed drives
        row = next(r for r in rows if r["system"] == name)
        assert row["agents"] == 1500 and row["mean_speed_m_s"] > 5.0
    for row in rows:
        assert row["agent_steps_per_s"] > 0
    fleet = next(r for r in rows if r["system"] == "pathfleet")
    # timed while driving: the fleet is moving, and SUMO ran the same number of vehicles
    assert fleet["agents"] == 300 and fleet["mean_speed_m_s"] > 5.0
    assert next(r for r in rows if r["system"] == "libsumo")["agents"] == 300


def test_traffic_benchmark_runs_the_same_vehicles_in_both_systems():
    rows = json_rows("traffic.py", "--vehicles", "200", "--routes=20", "--repeats=1")
    sumo, coupled = (next(r for r in rows if r["system"] == name) for name in ("sumo", "pathfleet+sumo"))
    assert coupled["agents"] == coupled["vehicles"] == sumo["vehicles"] == 200
    # the same demand on the road: within a fifth of each other on average over the run
    assert abs(coupled["mean_vehicles_running"] / sumo["mean_vehicles_running"] - 1.0) < 0.2
    assert sumo["sumo_collisions"] == 0 and coupled["sumo_collisions"] == 0


def test_drive_loop_benchmark_reports_p50_and_p99():
    rows = json_rows("drive_loop.py")
    replay = next(r for r in rows if r["system"].endswith("replayed"))
    assert replay["cycles"] > 100 and 0 < replay["p50_ms"] <= replay["p99_ms"] and replay["completed"]


def test_traffic_benchmark_on_a_users_scenario_times_both_systems_and_every_stage():
    from experiments.config import resco_home

    cfg = resco_home() / "cologne8" / "cologne8.sumocfg"
    rows = json_rows("traffic.py", "--scenario", str(cfg), "--max-time", "60")
    sumo, coupled = (next(r for r in rows if r["system"] == name) for name in ("sumo", "pathfleet+sumo"))
    assert coupled["vehicles"] == sumo["vehicles"] > 0 and coupled["agents"] > 0.8 * coupled["vehicles"]
    # the same demand: the vehicle-steps of the two runs within a fifth of each other
    assert abs(coupled["vehicle_steps"] / sumo["vehicle_steps"] - 1.0) < 0.2
    for row in rows:
        assert row["vehicle_steps_per_s"] == row["vehicle_steps"] / row["wall_s"]
    assert coupled["fit_s"] > coupled["build_s"] > 0  # the second build read its fits from disk
    stages = [v for k, v in coupled.items() if k.startswith("stage:")]
    assert len(stages) == 9 and 0.9 * coupled["wall_s"] <= sum(stages) <= coupled["wall_s"]


def test_sumo_reads_benchmark_times_each_way_of_reading_on_the_same_traffic():
    rows = json_rows("sumo_reads.py", "--vehicles", "150", "--routes=20", "--max-time", "30", "--repeats=1")
    by_mode = {r["mode"]: r for r in rows}
    assert list(by_mode) == ["plain", "subscribed", "getters", "getters+setSpeed", "replayed", "coupled"]
    # reading SUMO's values, by subscription or by getter, does not change its traffic
    steps = {by_mode[m]["vehicle_steps"] for m in ("plain", "subscribed", "getters")}
    assert len(steps) == 1 and steps.pop() > 150 * 10
    # SUMO alone given the co-simulation's recorded commands drives the co-simulation's traffic,
    # to the vehicle-step: every command pathfleet gives SUMO is recorded
    assert by_mode["replayed"]["vehicle_steps"] == by_mode["coupled"]["vehicle_steps"]
    # and to every vehicle's position at the end (SUMO's own drivers end elsewhere)
    assert abs(by_mode["replayed"]["traffic_print"] - by_mode["coupled"]["traffic_print"]) < 1e-6
    assert abs(by_mode["plain"]["traffic_print"] - by_mode["coupled"]["traffic_print"]) > 1.0
    assert by_mode["plain"]["cost_x_plain"] == 1.0
    for row in rows:
        assert abs(row["step_s"] + row["calls_s"] - row["wall_s"]) < 1e-9 and row["step_s"] > 0
