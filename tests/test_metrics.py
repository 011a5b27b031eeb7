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
