"""The pathfleet command, run as a user runs it."""

import json
import math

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


def appendix_c_bound(vmax=8.0, a=7.35, radius=2.0, straight=10.0):
    """The time-optimal traversal of the Appendix C path, by hand: on each straight,
    accelerate to ``vmax``, cruise, brake to the arc's ``sqrt(a*R)`` (or the reverse)."""
    v_arc = math.sqrt(a * radius)
    ramps = (vmax**2 / (2 * a), (vmax**2 - v_arc**2) / (2 * a))
    leg = vmax / a + (vmax - v_arc) / a + (straight - sum(ramps)) / vmax
    return 2 * leg + (math.pi * radius / 2) / v_arc


def test_thesis_table_shows_each_runs_figures():
    table, as_json = pathfleet("thesis"), pathfleet("thesis", "--json")
    assert table.returncode == 0 and as_json.returncode == 0
    runs = json.loads(as_json.stdout)
    assert [r["name"] for r in runs] == ["thesis-appc", "thesis-table3", "default-appc", "default-table3"]
    lines = {line.split()[0]: line.split() for line in table.stdout.strip().splitlines()[2:]}
    for r in runs:
        cells = lines[r["name"]]
        assert cells[1:4] == [
            f"{r['traversal_time_s']:.3f}",
            f"{r['time_optimal_s']:.3f}",
            f"{r['time_ratio']:.4f}",
        ]
    # The bound column is the closed form on the Appendix C runs (4.703 s).
    for name in ("thesis-appc", "default-appc"):
        assert abs(float(lines[name][2]) - appendix_c_bound()) < 5e-4


def test_unknown_command_exits_2():
    out = pathfleet("fly")
    assert out.returncode == 2 and "invalid choice" in out.stderr
