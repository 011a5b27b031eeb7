"""Per-agent metrics, accumulated by a compiled pass, against plain numpy over the whole record."""

import numpy as np

from fleet.metrics import HIST_EDGES, Metrics


def test_accumulated_metrics_equal_the_record_reduced_at_the_end():
    rng = np.random.default_rng(4)
    n, steps = 40, 300
    e = rng.lognormal(-2.0, 1.5, (steps, n)) * rng.choice([-1, 1], (steps, n))
    speed, lat, lon, est = (rng.uniform(0, 2, (steps, n)) for _ in range(4))
    active = rng.random((steps, n)) < 0.8
    active[:, 0] = False  # never active: everything stays zero
    vmax, amaxlat, amaxlon, bound = 1.5, np.full(n, 1.8), 1.9, rng.uniform(0.05, 0.5, n)
    m = Metrics.zeros(n)
    for k in range(steps):
        m = m.update(active[k], e[k], speed[k], lat[k], lon[k], vmax, amaxlat, amaxlon, est[k], bound)
    on = active
    absent = np.where(on, np.abs(e), 0.0)
    assert np.array_equal(m.steps, on.sum(axis=0))
    assert np.array_equal(m.max_abs_cross_track, absent.max(axis=0))
    assert np.allclose(m.sum_sq_cross_track, (absent**2).sum(axis=0), rtol=1e-12)
    assert np.array_equal(m.peak_speed, np.where(on, speed, 0).max(axis=0))
    assert np.array_equal(m.peak_lateral_accel, np.where(on, lat, 0).max(axis=0))
    assert np.array_equal(m.max_estimate_error, np.where(on, est, 0).max(axis=0))
    over = 1.0 + 1e-6
    assert np.array_equal(m.speed_violations, (on & (speed > vmax * over)).sum(axis=0))
    assert np.array_equal(m.lateral_violations, (on & (lat > amaxlat * over)).sum(axis=0))
    assert np.array_equal(m.longitudinal_violations, (on & (lon > amaxlon * over)).sum(axis=0))
    assert np.array_equal(m.bound_violations, (on & (np.abs(e) > bound)).sum(axis=0))
    assert m.histogram.sum() == on.sum() and m.histogram[0].sum() == 0
    # p95 is its bin's upper edge: at or above the exact quantile, by at most one bin (9.6 %).
    p95 = m.cross_track_quantile(0.95)
    assert np.isnan(p95[0])
    for i in range(1, n):
        exact = np.quantile(np.abs(e[active[:, i], i]), 0.95, method="inverted_cdf")
        if HIST_EDGES[0] < exact < HIST_EDGES[-1]:
            assert exact <= p95[i] <= exact * (HIST_EDGES[1] / HIST_EDGES[0]) * (1 + 1e-12)


def test_a_diverged_agent_shows_nan_and_the_others_are_untouched():
    m = Metrics.zeros(3)
    one = np.ones(3)
    for e in (np.array([0.1, np.nan, 0.2]), np.array([0.3, 0.1, 0.1])):
        m = m.update(np.ones(3, bool), e, one, one, one, 5.0, 5.0, 5.0, one)
    assert np.isnan(m.max_abs_cross_track[1])
    assert m.max_abs_cross_track[0] == 0.3 and m.max_abs_cross_track[2] == 0.2
    assert m.histogram[1, -1] == 1  # the NaN step counts as beyond the last edge


def test_every_metric_of_a_real_step_moves():
    """Each per-agent metric, driven above zero by a run of the follower itself (not by
    synthetic numbers). The bound counter would stay at zero if the step did not hand
    the agents' error bound to the metrics (it once did not)."""
    from fleet.agent import AgentBatch, Controller, simulate
    from fleet.path import appendix_c_path
    from fleet.thesis_cases import APPENDIX_C, NOISE_CASES

    path = appendix_c_path()
    # The thesis's loop overshoots vmax and takes the curve above amaxlat (§5).
    thesis = AgentBatch([path], [0], APPENDIX_C.params(1), Controller.thesis(APPENDIX_C.dt))
    state, _ = simulate(thesis, thesis.initial_state(), 30.0)
    m = state.metrics
    assert m.speed_violations[0] > 0 and m.peak_speed[0] > APPENDIX_C.vmax
    assert m.lateral_violations[0] > 0 and m.peak_lateral_accel[0] > APPENDIX_C.amaxlat
    assert m.peak_longitudinal_accel[0] > 0 and m.steps[0] > 0
    # Both planners accelerate and brake at amaxlon at most (the step floors any cap there).
    assert m.longitudinal_violations[0] == 0
    # Started 0.2 m off the path with a 5 cm bound: the steps beyond it count.
    params = APPENDIX_C.params(2, error_bound=[0.05, np.inf])
    batch = AgentBatch([path, path], [0, 1], params, Controller(dt=APPENDIX_C.dt))
    state, _ = simulate(batch, batch.initial_state(lateral_offset=0.2), 30.0)
    m = state.metrics
    assert m.bound_violations[0] > 0 and m.bound_violations[1] == 0
    assert m.max_abs_cross_track[0] >= 0.2 and m.sum_sq_cross_track[0] > 0
    # With sensors the estimate is off the truth.
    noisy = AgentBatch(
        [path], [0], APPENDIX_C.params(1), Controller(dt=APPENDIX_C.dt),
        sensors=NOISE_CASES["gps4hz"], localizer="default",
    )  # fmt: skip
    state, _ = simulate(noisy, noisy.initial_state(), 30.0)
    assert state.metrics.max_estimate_error[0] > 0.01 and state.metrics.sum_sq_estimate_error[0] > 0
