"""Exact geometry and projection (thesis §2.2, Appendix B step 4)."""

import numpy as np
import pytest

from fleet.path import PackedPaths, Path, PathError, Segment, chain, wrap_angle


def random_arc(rng, sweep_max=1.9 * np.pi):
    k = rng.choice([-1, 1]) * rng.uniform(0.01, 2.0)
    length = rng.uniform(0.1, sweep_max / abs(k))
    return Segment(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-np.pi, np.pi), length, k)


def test_arc_positions_lie_on_their_circle():
    rng = np.random.default_rng(1)
    for _ in range(50):
        seg = random_arc(rng)
        centre = (seg.x - np.sin(seg.heading) / seg.curvature, seg.y + np.cos(seg.heading) / seg.curvature)
        s = np.linspace(0, seg.length, 101)
        x, y = seg.position(s)
        radius = np.hypot(x - centre[0], y - centre[1])
        assert np.max(np.abs(radius - 1 / abs(seg.curvature))) < 1e-12
        # arc length between samples matches the angle swept
        chord = np.hypot(np.diff(x), np.diff(y))
        assert np.allclose(
            chord, 2 / abs(seg.curvature) * np.sin(abs(seg.curvature) * np.diff(s) / 2), atol=1e-12
        )


def test_projection_onto_arcs_is_exact():
    rng = np.random.default_rng(2)
    worst = 0.0
    for _ in range(200):
        seg = random_arc(rng)
        path = Path([seg])
        s = rng.uniform(0, seg.length, 20)
        e = rng.uniform(-0.4, 0.4, 20) / max(1.0, abs(seg.curvature))
        x, y = seg.position(s)
        h = seg.heading_at(s)
        px, py = x - np.sin(h) * e, y + np.cos(h) * e
        s_hat, e_hat = path.project(px, py)
        worst = max(worst, np.max(np.abs(s_hat - s)), np.max(np.abs(e_hat - e)))
    assert worst < 1e-9


@pytest.mark.parametrize("k", [0.0, 1e-14, 1e-9, 1e-6, -1e-6])
def test_projection_stays_exact_as_curvature_vanishes(k):
    seg = Segment(0, 0, 0.3, 100.0, k)
    x, y = seg.position(50.0)
    h = seg.heading_at(50.0)
    s, e = Path([seg]).project(x - np.sin(h) * 0.3, y + np.cos(h) * 0.3)
    assert abs(s[0] - 50.0) < 1e-9 and abs(e[0] - 0.3) < 1e-9


def test_pose_matches_closed_form_on_the_appendix_c_path():
    path = chain(0, 0, 0, [(10, 0), (np.pi, 0.5), (10, 0)])
    x, y, h = path.pose([0, 5, 10, 10 + np.pi / 2, 10 + np.pi, path.length])
    assert np.allclose(x, [0, 5, 10, 10 + 2 * np.sin(np.pi / 4), 12, 12], atol=1e-12)
    assert np.allclose(y, [0, 0, 0, 2 - 2 * np.cos(np.pi / 4), 2, 12], atol=1e-12)
    assert np.allclose(h, [0, 0, 0, np.pi / 4, np.pi / 2, np.pi / 2], atol=1e-12)
    assert path.curvature(11.0) == 0.5 and path.curvature(1.0) == 0.0


def test_non_tangent_chain_is_refused_naming_the_segment():
    a = Segment(0, 0, 0, 10, 0)
    with pytest.raises(PathError, match="segment 1 starts with a heading jump"):
        Path([a, Segment(10, 0, 0.1, 5, 0)])
    with pytest.raises(PathError, match="segment 1 starts 0.5 m from the end of segment 0"):
        Path([a, Segment(10.5, 0, 0, 5, 0)])


@pytest.mark.parametrize("length", [0.0, -1.0])
def test_non_positive_length_is_refused_naming_the_segment(length):
    with pytest.raises(PathError, match=r"segment 2: length .* is not positive"):
        chain(0, 0, 0, [(1, 0), (1, 0.1), (length, 0)])


def test_heading_wraps_between_segments_are_tangent():
    # A segment may restate its heading with a 2*pi offset; that is still tangent.
    arc = Segment(0, 0, np.pi - 0.1, 1, 0.2)  # turns by 0.2 rad to pi + 0.1
    path = Path([arc, Segment(*arc.end_pose()[:2], np.pi + 0.1 - 2 * np.pi, 1, 0)])
    # The line carries on from the arc's end along heading pi + 0.1, by the closed form.
    x_end, y_end = arc.end_pose()[:2]
    x, y = path.position(np.array([2.0]))
    assert abs(x[0] - (x_end + np.cos(np.pi + 0.1))) < 1e-12
    assert abs(y[0] - (y_end + np.sin(np.pi + 0.1))) < 1e-12
    assert abs(float(wrap_angle(path.heading(np.array([1.5]))[0] - (np.pi + 0.1)))) < 1e-12


def test_windowed_projection_picks_the_stretch_the_vehicle_is_on():
    # A loop that passes its start again: (0, 0) is both s = 0 and s = 2*pi*R.
    r = 5.0
    path = chain(0, 0, 0, [(np.pi * r, 1 / r), (np.pi * r, 1 / r), (5.0, 0)])
    s_early, _ = path.project([0.0], [0.01], s_last=0.5, window=(2.0, 2.0))
    s_late, _ = path.project([0.0], [0.01], s_last=2 * np.pi * r - 0.5, window=(2.0, 2.0))
    assert abs(s_early[0]) < 0.02
    assert abs(s_late[0] - 2 * np.pi * r) < 0.02


def test_packed_paths_keep_each_agent_on_its_own_path():
    p0 = chain(0, 0, 0, [(10, 0), (np.pi, 0.5), (10, 0)])
    p1 = chain(100, 0, np.pi / 2, [(1.0, 0)] * 30)  # many short segments
    packed = PackedPaths([p0, p1])
    assert list(packed.first) == [0, 3] and list(packed.last) == [2, 32]
    # both agents jump far ahead in one step; the window slides forward to catch up
    x = np.array([12.0, 100.0])
    y = np.array([5.0, 17.3])
    s, e, seg = packed.track(np.array([0, 3]), x, y)
    assert seg[0] == 2 and abs(s[0] - (10 + np.pi + 3.0)) < 1e-12 and abs(e[0]) < 1e-12
    assert seg[1] == 3 + 17 and abs(s[1] - 17.3) < 1e-12


def test_agents_off_the_road_keep_their_projection_and_the_others_track_as_before():
    p0 = chain(0, 0, 0, [(10, 0), (np.pi, 0.5), (10, 0)])
    p1 = chain(100, 0, np.pi / 2, [(1.0, 0)] * 30)
    packed = PackedPaths([p0, p1])
    x, y, start = np.array([12.0, 100.0]), np.array([5.0, 17.3]), np.array([0, 3])
    s_all, e_all, seg_all = packed.track(start, x, y)
    kept_s, kept_e = np.array([1.5, 2.5]), np.array([0.25, -0.5])
    s, e, seg = packed.track(start, x, y, np.array([False, True]), kept_s, kept_e)
    assert (seg[0], s[0], e[0]) == (0, 1.5, 0.25)  # the idle agent: as it came
    assert (seg[1], s[1], e[1]) == (seg_all[1], s_all[1], e_all[1])  # the active one: tracked
    assert kept_s[0] == 1.5 and kept_e[1] == -0.5  # its inputs untouched


def test_wrap_angle_range():
    raw = np.array([-3 * np.pi, -np.pi, 0, 0.5, np.pi, 3 * np.pi + 0.1, 1e4])
    a = wrap_angle(raw)
    assert np.all(np.abs(a) <= np.pi)
    assert np.allclose(np.cos(a), np.cos(raw)) and np.allclose(np.sin(a), np.sin(raw))


def test_tracking_passes_joints_far_down_a_long_route():
    # At stations of tens of km, a station's round-off (3.6e-12 m at 20 km) exceeds a
    # fixed 1e-12 m tolerance: whether a foot point sits at a segment's end must come
    # from the projection itself, or an agent sticks at the joint and drives off the road.
    rng = np.random.default_rng(5)
    lead, lengths = rng.uniform(1e4, 3e4, 300), rng.uniform(100.0, 2000.0, 300)
    paths = [
        chain(0, 0, 0, [(float(a), 0.0), (5.0, 0.02), (float(b), 0.0), (20.0, 0.01)])
        for a, b in zip(lead, lengths)
    ]
    packed = PackedPaths(paths)
    joint = lead + 5.0 + lengths
    for ahead in (0.5, 1e-6):
        x, y, _ = packed.pose(packed.first + 3, joint + ahead)
        s, e, seg = packed.track(packed.first + 2, x, y)
        assert np.array_equal(seg, packed.first + 3)
        assert np.max(np.abs(s - (joint + ahead))) < 1e-9


def test_a_span_search_bounded_by_its_likely_segment_finds_what_the_full_search_finds():
    """``closest_in_span`` with a likely segment skips segments that cannot be closer; its
    answer must be the full search's to the bit, whatever segment it is told is likely, and
    no farther than the closest of 20,000 points sampled along the span (independently of
    the projection)."""
    from fleet.path import closest_in_span

    rng = np.random.default_rng(7)
    pieces = []
    for _ in range(40):  # lines, arcs and clothoids between them, as the fitter builds
        k = rng.choice([-1, 1]) * rng.uniform(0.02, 0.25)
        pieces += [(rng.uniform(0.5, 20), 0.0), (rng.uniform(0.5, 6), 0.0, k), (rng.uniform(0.2, 8), k),
                   (rng.uniform(0.5, 6), k, 0.0)]  # fmt: skip
    path = chain(0.0, 0.0, 0.0, pieces)
    frames = PackedPaths([path]).frames
    n = len(path)
    for _ in range(400):
        first = int(rng.integers(0, n))
        last = int(rng.integers(first, min(first + 25, n)))
        s_true = rng.uniform(path.starts[first], path.starts[last] + path.lengths[last])
        x, y, h = path.pose(s_true)
        off = rng.normal(0.0, 3.0)
        px, py = float(x - np.sin(h) * off), float(y + np.cos(h) * off)
        full = closest_in_span(first, last, px, py, frames)
        for likely in (first, last, int(rng.integers(first, last + 1)), int(rng.integers(0, n))):
            assert closest_in_span(first, last, px, py, frames, likely) == full
        span = np.linspace(path.starts[first], path.starts[last] + path.lengths[last], 20_000)
        sx, sy = path.position(span)
        fx, fy = path.position(full[0])
        step = span[1] - span[0]
        assert np.hypot(fx - px, fy - py) <= np.min(np.hypot(sx - px, sy - py)) + 1e-9
        assert np.min(np.hypot(sx - fx, sy - fy)) <= step  # the foot point is on the span
