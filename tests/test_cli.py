"""The pathfleet command, run as a user runs it."""

import json

from pathfleet_cli import pathfleet

KEYS = {
    "name",
    "traversal_time_s",
    "time_optimal_s",
    "max_cross_track_m",
    "rms_cross_track_m",
    "peak_speed_mps",
    "peak_lateral_accel_mps2",
}


def test_thesis_json_lists_the_four_runs(tmp_path):
    out = pathfleet("thesis", "--json", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    rows = json.loads(out.stdout)
    assert [r["name"] for r in rows] == ["thesis-appc", "thesis-table3", "default-appc", "default-table3"]
    for row in rows:
        assert KEYS <= set(row)
    for row in rows[2:]:
        assert row["traversal_time_s"] <= 1.02 * row["time_optimal_s"]
        assert row["peak_lateral_accel_mps2"] <= 1.02 * 7.35
    for name in ("fig17_path.png", "fig18_error.png", "fig19_speed.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_thesis_table_prints_one_row_per_run():
    out = pathfleet("thesis")
    assert out.returncode == 0
    lines = out.stdout.strip().splitlines()
    assert "ratio" in lines[0] and len(lines) == 6


def test_unknown_command_exits_2():
    out = pathfleet("fly")
    assert out.returncode == 2 and "invalid choice" in out.stderr
