"""The thesis's §5 simulations (:mod:`experiments.thesis`): the Appendix C and Table 3
runs, faithful and default, and the noisy runs of Figs. 20-21."""

import pytest

from experiments.thesis import run
from fleet.thesis_cases import APPENDIX_C, NOISE_CASES, TABLE_3


@pytest.mark.parametrize("settings", [APPENDIX_C, TABLE_3], ids=["appc", "table3"])
def test_default_runs_reach_the_bound_within_the_limits(settings):
    result = run(settings, "default")
    assert result.completed
    assert 1.0 <= result.time_ratio < 1.02
    assert result.peak_lateral_accel_mps2 <= 1.02 * settings.amaxlat
    assert result.peak_speed_mps <= settings.vmax * (1 + 1e-9)
    assert result.max_cross_track_m < 0.02


@pytest.mark.parametrize("settings", [APPENDIX_C, TABLE_3], ids=["appc", "table3"])
def test_thesis_runs_follow_closely_but_break_the_lateral_limit(settings):
    result = run(settings, "thesis")
    assert result.completed
    assert result.max_cross_track_m < 0.05  # "the vehicle follows closely" (Fig. 17)
    assert result.peak_lateral_accel_mps2 > 1.2 * settings.amaxlat
    assert result.limits_exceeded


def test_fig21_encoder_noise_is_erratic_with_the_thesis_filter():
    fig20 = run(APPENDIX_C, "default", sensors=NOISE_CASES["fig20"], localizer="thesis")
    fig21 = run(APPENDIX_C, "default", sensors=NOISE_CASES["fig21"], localizer="thesis")
    assert fig21.max_cross_track_m >= 2 * fig20.max_cross_track_m


def test_default_filter_estimates_fig20_better_than_the_thesis_filter():
    thesis = run(APPENDIX_C, "default", sensors=NOISE_CASES["fig20"], localizer="thesis")
    default = run(APPENDIX_C, "default", sensors=NOISE_CASES["fig20"], localizer="default")
    assert default.rms_estimate_error_m < 0.5 * thesis.rms_estimate_error_m
