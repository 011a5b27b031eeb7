"""Continuous curvature on a real network (issue: clothoid transitions), with the issue's numbers."""

import pytest

from experiments.transitions import study


@pytest.fixture(scope="module")
def rows():
    return {(r["geometry"], r["localization"], r["steer_rate_margin"]): r for r in study(["curvy"], count=30)}


def test_perfect_localization_holds_5_cm_no_slower_than_lines_and_arcs(rows):
    g2 = rows["g2", "truth", 1.0]
    assert g2["p95_max_error_m"] <= 0.05 and g2["time_vs_g1"] <= 1.03
    assert rows["g1", "truth", 0.5]["p95_max_error_m"] > 10 * g2["p95_max_error_m"]  # the jumps cost metres


def test_rtk_with_the_default_margin_holds_20_cm_and_a_gyro_10_cm(rows):
    rtk = rows["g2", "rtk", 0.5]
    assert rtk["p95_max_error_m"] <= 0.2 and rtk["time_vs_g1"] <= 1.08
    assert rows["g2", "gps10hz+imu", 0.5]["p95_max_error_m"] <= 0.1
