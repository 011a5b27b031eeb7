"""SUMO networks as drivable routes (issues: networks, continuous curvature), checked independently."""

import functools
import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest
from pathfleet_cli import pathfleet
from scipy.integrate import quad
from scipy.optimize import brentq, minimize_scalar
from scipy.spatial import cKDTree
from scipy.special import fresnel

from fleet.path import wrap_angle
from fleet.vehicle import preset
from networks.fit import Transitions, fit_polyline, polyline_distance, unavoidable_cuts
from networks.inspect import JUNCTION_SHAPES, inspect_network, segment_records
from networks.route_files import read_route_file
from networks.routes import build_route, lane_check, random_routes
from networks.sumo import NetworkError, RoadNetwork

DATA = Path(__file__).resolve().parents[1] / "networks" / "data"
BUNDLED = {name: DATA / f"{name}.net.xml" for name in ("grid", "spider", "curvy")}
CAR = preset("passenger")
R_CAR = CAR.min_radius
# The issue's design: the wheel turns at no more than the default planner's share of the
# passenger car's 0.6 rad/s at the speed planned in a curve, min(13.9, sqrt(3*R)) m/s.
RAMP_RATE = 0.5 * CAR.max_steer_rate
TRANSITIONS = Transitions.for_vehicle(CAR)
# The issue's allowances: 5 cm along lanes, 2 m on a junction's internal lanes and a few
# metres (here 3) around their joints, plus each corner's unavoidable cut.
LANE_TOL, JUNCTION_TOL, JUNCTION_MARGIN = 0.05, 2.0, 3.0


def sumo_net(name):
    import sumo

    return Path(sumo.SUMO_HOME) / "tools" / "game" / name / "osm.net.xml"


def chord_steps(points, spacing):
    """How many points of ``spacing`` or less each chord of ``points`` is cut into."""
    return np.maximum(1, np.ceil(np.hypot(*np.diff(points, axis=0).T) / spacing).astype(int))


def dense(points, spacing):
    """``points`` with each chord cut into :func:`chord_steps` equal steps."""
    steps = chord_steps(points, spacing)
    chord = np.repeat(np.arange(steps.size), steps)
    u = (np.arange(steps.sum()) - np.repeat(np.cumsum(steps) - steps, steps) + 1) / steps[chord]
    a, b = points[:-1][chord], points[1:][chord]
    return np.vstack([points[:1], a + u[:, None] * (b - a)])


def segment_end(seg):
    """A segment's end pose and curvature by quadrature of its heading, independently of
    the package's geometry: x' = cos(h + k0 u + c u^2/2), y' = sin(...)."""
    length, k0 = seg["length"], seg["curvature"]
    c = (seg["curvature_end"] - k0) / length
    heading = lambda u: seg["heading"] + k0 * u + 0.5 * c * u * u  # noqa: E731
    dx = quad(lambda u: math.cos(heading(u)), 0.0, length, epsabs=1e-13, epsrel=1e-13, limit=200)[0]
    dy = quad(lambda u: math.sin(heading(u)), 0.0, length, epsabs=1e-13, epsrel=1e-13, limit=200)[0]
    return seg["x"] + dx, seg["y"] + dy, heading(length), seg["curvature_end"]


def check_joints(segments, tolerance=1e-9):
    """Position, heading and curvature continuous at every joint (G2), by quadrature."""
    for a, b in zip(segments[:-1], segments[1:]):
        x, y, h, k = segment_end(a)
        assert math.hypot(b["x"] - x, b["y"] - y) < tolerance
        assert abs(float(wrap_angle(b["heading"] - h))) < tolerance
        assert abs(b["curvature"] - k) < tolerance


def segment_dicts(path):
    """The segments as the ``net routes`` JSON records them (all the checks read)."""
    return segment_records(path)


def check_ramps(fit, margin_m=30.0):
    """Every clothoid lets the wheel follow at the speed planned in its curve: within the
    vehicle's steering rate, unless the fit flagged a short ramp there. (The fit aims at
    half of it, the default planner's share; shorter ramps the profile takes slower.)"""
    short = np.array([(f.x, f.y) for f in fit.flags if f.cause == "short-ramp"]).reshape(-1, 2)
    for seg in fit.path.segments:
        if seg.kind != "clothoid":
            continue
        kappa = max(abs(seg.curvature), abs(seg.curvature_end))
        v = min(CAR.vmax, math.sqrt(CAR.amaxlat / kappa))
        rate = v * CAR.wheelbase * abs(seg.sharpness)  # the wheel's rate where curvature is least
        if short.size and np.min(np.hypot(short[:, 0] - seg.x, short[:, 1] - seg.y)) < margin_m:
            continue
        assert rate <= CAR.max_steer_rate * (1 + 1e-6)


def stations(points):
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])


def issue_allowances(points, junction, fit, min_radius, transitions):
    """Each polyline point's allowance by the issues' rules, computed here: its tolerance
    plus the least cut of any corner whose curve reaches it (the cut spans the corner's
    points and its curve's tangent length either side). A ``g1`` corner is the turn within
    ``min_radius`` of a vertex, cut ``R*(1/cos(d/2) - 1)`` with tangent length
    ``R*tan(d/2)``; a ``g2`` corner is a curve the fit took (``fit.bends``: its turn and
    points), cut as :func:`least_cut` finds it."""
    s = stations(points)
    tol = np.where(junction, JUNCTION_TOL, LANE_TOL)
    if junction.any():
        near = np.min(np.abs(s[:, None] - s[junction][None, :]), axis=1) <= JUNCTION_MARGIN
        tol = np.where(near, JUNCTION_TOL, tol)
    if transitions is None:
        signed = np.zeros(len(points))
        heading = np.arctan2(*np.diff(points, axis=0).T[::-1])
        signed[1:-1] = wrap_angle(np.diff(heading))
        corners = []
        for j in np.flatnonzero(signed):
            window = np.abs(s - s[j]) <= min_radius
            turn = min(max(abs(signed[window].sum()), abs(signed[j])), math.radians(178.0))
            half = 0.5 * turn
            corners.append((j, j, min_radius * (1 / math.cos(half) - 1), min_radius * math.tan(half)))
    else:
        table = least_cut_table(min_radius, transitions)
        corners = [(int(a), int(b), *table(turn)) for turn, a, b in fit.bends]
    allow = tol.astype(float)
    for first, last, cut, reach in corners:
        span = (s >= s[first] - reach) & (s <= s[last] + reach)
        allow[span] = np.maximum(allow[span], tol[span] + cut)
    return allow


def check_route(points, junction, fit, min_radius, flagged, transitions=TRANSITIONS):
    """G2 joints by quadrature, the curvature bound, deviations both ways within the
    allowances."""
    if transitions is not None:
        check_joints(segment_dicts(fit.path))
    assert np.all(np.abs(fit.path.curvatures) <= (1 + 1e-9) / min_radius)
    assert np.all(np.abs(fit.path.curvature_ends) <= (1 + 1e-9) / min_radius)
    if flagged:
        return
    spacing = 0.005
    s = np.arange(0.0, fit.path.length, spacing)
    chain = np.column_stack(fit.path.position(np.append(s, fit.path.length)))
    poly = dense(points, spacing)
    allow = issue_allowances(points, junction, fit, min_radius, transitions)
    # allowance of every dense polyline point: the larger of its chord's two ends
    chord_allow = np.maximum(allow[:-1], allow[1:])
    per_point = np.concatenate([chord_allow[:1], np.repeat(chord_allow, chord_steps(points, spacing))])
    # The fit measures itself every 0.25 m; between samples a curve of the least radius
    # strays up to 0.25^2/(8 R) from a chord: that, and this check's own spacing, is slack.
    slack = spacing + 0.25**2 / (8 * min_radius)
    # Each dense point within its allowance of the other curve's dense points: proved
    # cheaply where it holds with room to spare, measured point by point elsewhere.
    unproved = unproved_by_coarse_points(poly, chain, per_point + slack)
    d_poly, _ = cKDTree(chain).query(poly[unproved])
    assert np.all(d_poly <= per_point[unproved] + slack)
    unproved = unproved_by_coarse_points(chain, poly, np.full(len(chain), per_point.min() + slack))
    d_chain, nearest = cKDTree(poly).query(chain[unproved])
    assert np.all(d_chain <= per_point[nearest] + slack)


def unproved_by_coarse_points(queries, targets, limit, step=5):
    """Which ``queries`` are not proved within ``limit`` of ``targets`` by every
    ``step``-th of each: a query's distance to all the targets is at most its
    representative's distance to every ``step``-th target plus the two points' distance
    (the triangle inequality). Those shown within their limit that way are within it by
    the full check too; the rest are left to it."""
    reps = np.arange(0, len(queries), step)
    d_rep, _ = cKDTree(targets[::step]).query(queries[reps])
    owner = np.minimum(np.rint(np.arange(len(queries)) / step).astype(int), len(reps) - 1)
    bound = d_rep[owner] + np.hypot(*(queries - queries[reps[owner]]).T)
    return bound > limit


@pytest.mark.parametrize("name", ["grid", "spider", "curvy", "DRT"])
def test_every_fitted_route_passes_the_independent_check(name):
    path = BUNDLED.get(name) or sumo_net(name)
    net = RoadNetwork(path)
    checked = 0
    for edges in random_routes(net, 40, seed=3):
        try:
            route = build_route(net, edges)
        except NetworkError:
            continue
        deviates = any(f.cause != "short-ramp" for f in route.fit.flags)
        check_route(route.polyline.points, route.polyline.junction, route.fit, R_CAR, deviates)
        check_ramps(route.fit)
        checked += 1
    assert checked >= 39


@pytest.mark.parametrize("name", ["grid", "spider", "curvy", "DRT"])
def test_inspect_fits_99_percent_and_counts_every_flag(name):
    path = BUNDLED.get(name) or sumo_net(name)
    summary = inspect_network(path, routes=1000, seed=0, vehicle="passenger").summary()
    assert summary["routes_tried"] == 1000
    assert summary["routes_fitted"] >= 990
    assert sum(summary["failures"].values()) == 1000 - summary["routes_fitted"]
    # a route counts under each cause it has, and every flagged route has one
    assert summary["routes_flagged"] <= sum(summary["flagged_by_cause"].values())
    assert set(summary["flagged_by_cause"]) <= {"hairpin", "tight-junction", "s-bend", "short-ramp"}
    assert summary["routes_beyond_0_25m"] <= summary["routes_flagged"]
    assert set(summary["beyond_by_junction_shape"]) <= set(JUNCTION_SHAPES)
    assert summary["max_heading_jump_rad"] < 1e-9
    assert summary["max_curvature_jump_per_m"] < 1e-9  # G2: no curvature jump anywhere
    assert summary["max_curvature_per_m"] <= 1 / R_CAR + 1e-9


def _heading(a, b) -> float:
    return math.atan2(b[1] - a[1], b[0] - a[0])


def _turns(points):
    """Each inner vertex's turn [rad] of a polyline (a repeated point is one vertex)."""
    chords = np.diff(np.asarray(points, float)[:, :2], axis=0)
    chords = chords[np.hypot(*chords.T) > 1e-9]
    return np.abs(wrap_angle(np.diff(np.arctan2(chords[:, 1], chords[:, 0]))))


def test_routes_beyond_their_allowance_are_counted_once_each_under_the_junction_shape_sumolib_reads():
    """Ingolstadt, 300 routes: every route whose worst flag is over 0.25 m beyond its
    allowance (counted here from the flags) is counted under one shape, and the shapes
    are SUMO's, read with sumolib: for a route called kinked, the junction passage nearest
    the flag (its internal lanes, with the lanes either side) turns by over 35 degrees at a
    vertex; one called a turnaround has a connection whose lanes meet at over 120 degrees.
    No route of the 300 is beyond at a turnaround any more, so that label is checked on the
    hairpin at node 370357925 as SUMO draws it (the fit cut it by 22.6 m before)."""
    import sumolib

    from experiments.config import resco_home
    from networks.fit import Flag
    from networks.inspect import junction_shape

    path = resco_home() / "ingolstadt21" / "ingolstadt21.net.xml"
    report = inspect_network(path, routes=300, seed=0, vehicle="passenger")
    summary = report.summary()
    beyond = [
        r for r in report.fitted if any(f.cause != "short-ramp" and f.excess_m > 0.25 for f in r.fit.flags)
    ]
    assert summary["routes_beyond_0_25m"] == len(beyond) == sum(summary["beyond_by_junction_shape"].values())
    assert len(beyond) <= 0.10 * 300  # issue 25: at most 10 % of a city's routes (it found 70); now 7
    net = sumolib.net.readNet(str(path), withInternal=True)
    seen = set()
    for r in beyond:
        worst = max((f for f in r.fit.flags if f.cause != "short-ramp"), key=lambda f: f.excess_m)
        shape = junction_shape(r.polyline, worst, report.min_radius)
        _check_junction_label(net, r.polyline, worst, shape)
        seen.add(shape)
    assert "kinked internal lane" in seen
    drawn = RoadNetwork(path).route_polyline(["201956820", "124812856#0"], 40.0)
    k = next(k for k, st in enumerate(drawn.stretches) if st.lane.startswith(":370357925_"))
    x, y = drawn.points[drawn.stretches[k].start + 2]
    at_hairpin = Flag("hairpin", float(x), float(y), 22.6)
    shape = junction_shape(drawn, at_hairpin, report.min_radius)
    assert shape == "turnaround or hairpin junction"
    _check_junction_label(net, drawn, at_hairpin, shape)


def _check_junction_label(net, poly, flag, shape) -> None:
    """The label ``shape`` of ``flag`` on ``poly`` holds for SUMO's lanes, read by sumolib."""
    import shapely

    lanes = [st.lane for st in poly.stretches]
    passages = [(i, j) for i in range(1, len(lanes)) for j in range(i, len(lanes) - 1)
                if lanes[i].startswith(":") and not lanes[i - 1].startswith(":")
                and lanes[j].startswith(":") and not lanes[j + 1].startswith(":")
                and all(lane.startswith(":") for lane in lanes[i : j + 1])]  # fmt: skip
    if shape == "kinked internal lane":  # the junction passage nearest the flag, by shapely
        chains = [[*net.getLane(lanes[i - 1]).getShape()[-2:],
                   *[p for lane in lanes[i : j + 1] for p in net.getLane(lane).getShape()],
                   *net.getLane(lanes[j + 1]).getShape()[:2]] for i, j in passages]  # fmt: skip
        point = shapely.Point(flag.x, flag.y)
        nearest = min(chains, key=lambda c: shapely.LineString(np.asarray(c)[:, :2]).distance(point))
        assert np.max(_turns(nearest)) > math.radians(35), poly.edges
    if shape == "turnaround or hairpin junction":
        meets = []
        for i, j in passages:
            before, after = net.getLane(lanes[i - 1]).getShape(), net.getLane(lanes[j + 1]).getShape()
            turn = wrap_angle(_heading(after[0], after[1]) - _heading(before[-2], before[-1]))
            meets.append(abs(float(turn)))
        assert max(meets, default=0.0) > math.radians(120), poly.edges


@pytest.mark.parametrize("name", ["grid", "spider", "curvy"])
def test_the_thesis_line_arc_fit_stays_available_and_flags_at_most_10_percent(name):
    summary = inspect_network(BUNDLED[name], routes=300, seed=0, geometry="g1").summary()
    assert summary["geometry"] == "g1" and summary["routes_fitted"] >= 297
    assert summary["routes_flagged"] <= 30
    assert summary["max_heading_jump_rad"] < 1e-9
    assert summary["max_curvature_jump_per_m"] > 0.01  # lines and arcs: jumps at the joints


def test_a10kw_flags_are_counted_by_cause():
    summary = inspect_network(sumo_net("A10KW"), routes=300, seed=0).summary()
    assert summary["routes_fitted"] + sum(summary["failures"].values()) == 300
    assert set(summary["flagged_by_cause"]) <= {"hairpin", "tight-junction", "s-bend", "short-ramp"}
    assert summary["routes_flagged"] > 0  # a hard network: tiny drivable parts, hairpins


def spiral_curve(turn, radius, ramp):
    """Tangent length and cut of a symmetric clothoid-arc-clothoid, from Fresnel's integrals."""
    theta = ramp / (2 * radius)
    c = 1.0 / (radius * ramp)
    # x = int_0^ramp cos(c u^2/2) du, y likewise with sin: Fresnel's integrals at ramp*sqrt(c/pi)
    scale = math.sqrt(math.pi / c)
    ys, xs = (scale * f for f in fresnel(ramp / scale))
    shift = ys - radius * (1 - math.cos(theta))
    k = xs - radius * math.sin(theta)
    return k + (radius + shift) * math.tan(turn / 2), (radius + shift) / math.cos(turn / 2) - radius


def least_curve(turn, min_radius=R_CAR, transitions=TRANSITIONS):
    """``(cut, tangent length)`` of the curve turning by ``turn`` that cuts least, among
    those of radius at least ``min_radius`` whose ramps let the wheel follow at the design
    rate, ``Ls = l*v/(R*rate)``, ``v = min(vmax, sqrt(amaxlat*R))``, with ``2*theta <= turn``:
    scanned over the radius, then refined with scipy."""
    tr = transitions

    def ramp(radius):
        return tr.wheelbase * min(tr.vmax, math.sqrt(tr.amaxlat * radius)) / (radius * tr.steer_rate)

    def room(radius):  # positive where the two ramps fit in the turn
        return radius * turn - ramp(radius)

    low = min_radius if room(min_radius) >= 0 else brentq(room, min_radius, 1e4, xtol=1e-12)

    def curve(log_r):
        r = max(math.exp(log_r), low)
        return spiral_curve(turn, r, ramp(r))

    grid = np.linspace(math.log(low), math.log(1e4), 400)
    best = int(np.argmin([curve(g)[1] for g in grid]))
    lo, hi = grid[max(best - 1, 0)], grid[min(best + 1, grid.size - 1)]
    found = minimize_scalar(
        lambda g: curve(g)[1], bounds=(lo, hi), method="bounded", options={"xatol": 1e-10}
    )
    pick = found.x if found.fun < curve(grid[best])[1] else grid[best]
    tangent, cut = curve(pick)
    return cut, tangent


def least_cut(turn):
    return least_curve(turn)[0]


@functools.cache
def least_cut_table(min_radius, transitions):
    """:func:`least_curve` over turns from 0.5 to 178 degrees, read at the next larger turn
    (the cut and the tangent length grow with the turn, so this errs on the loose side by
    at most a 0.5-degree step's worth)."""
    turns = np.radians(np.arange(0.5, 178.01, 0.5))
    cuts, tangents = np.array([least_curve(t, min_radius, transitions) for t in turns]).T

    def at(turn):
        i = min(int(np.searchsorted(turns, abs(turn) - 1e-12)), turns.size - 1)
        return cuts[i], tangents[i]

    return at


@pytest.mark.parametrize("degrees", [10, 45, 90, 135])
def test_a_lone_corner_is_cut_by_its_least_clothoid_cut_and_no_more(degrees):
    turn = math.radians(degrees)
    corner = np.array([[0.0, 0.0], [80.0, 0.0], [80.0 + 80.0 * math.cos(turn), 80.0 * math.sin(turn)]])
    fit = fit_polyline(corner, min_radius=R_CAR, transitions=TRANSITIONS)
    assert not fit.flags
    check_joints(segment_dicts(fit.path))
    cut = least_cut(turn)
    s = np.linspace(0.0, fit.path.length, 400001)
    # The cut is the vertex's distance from the curve, the farthest any polyline point is.
    deepest = np.max(cKDTree(np.column_stack(fit.path.position(s))).query(dense(corner, 0.005))[0])
    # No full-ramp curve cuts less; the fit takes at most 90 % of the 5 cm lane tolerance more.
    assert cut - 1e-6 <= deepest <= cut + 0.9 * 0.05 + 1e-3
    kinds = [seg.kind for seg in fit.path.segments]
    assert kinds.count("clothoid") == 2 and kinds[0] == kinds[-1] == "line"


def test_fit_follows_a_sampled_circle_within_tolerance_and_radius():
    theta = np.linspace(0, np.pi, 60)
    points = np.column_stack([20 * np.cos(theta), 20 * np.sin(theta)])
    for transitions in (TRANSITIONS, None):
        fit = fit_polyline(points, min_radius=5.0, transitions=transitions)
        # Within the tolerance everywhere; a 1 m sampling leaves G2 ramps short in places
        # (each vertex ramps down and up again), which is flagged, never silent.
        assert {f.cause for f in fit.flags} <= ({"short-ramp"} if transitions else set())
        check_route(points, np.zeros(len(points), bool), fit, 5.0, False, transitions)
        # the chain's length matches the sampled arc's: within the sagitta effects for the
        # arcs, 0.2 % for clothoid pairs that ramp down and up at each vertex
        assert abs(fit.path.length - 20 * np.pi) < (0.002 * 20 * np.pi if transitions else 0.05)


def test_a_sharp_lane_corner_gets_the_unavoidable_cut_and_no_more():
    corner = np.array([[0.0, 0.0], [30.0, 0.0], [30.0, 30.0]])
    fit = fit_polyline(corner, min_radius=5.0)
    cut = 5.0 * (1 / math.cos(math.pi / 4) - 1)
    assert not fit.flagged
    assert cut < fit.max_lane_deviation <= cut + 0.05
    # it turns about as tight as allowed: the 5 cm tolerance leaves a slightly wider arc
    assert 0.95 / 5.0 < fit.max_curvature <= 1 / 5.0


def test_an_undrivable_s_bend_is_still_produced_and_flagged():
    s_bend = np.array([[0.0, 0.0], [20.0, 0.0], [21.0, 3.0], [41.0, 3.0]])
    for transitions in (TRANSITIONS, None):
        fit = fit_polyline(s_bend, min_radius=5.0, transitions=transitions)
        causes = {f.cause for f in fit.flags}
        assert "s-bend" in causes and all(f.excess_m > 0 for f in fit.flags)
        check_route(s_bend, np.zeros(4, bool), fit, 5.0, True, transitions)  # drivable all the same


def test_an_edge_too_short_for_the_ramps_is_fitted_and_flagged_where_and_by_how_much():
    # Two opposite 45-degree lane corners 4 m apart: each curve needs over 5 m of ramp
    # either side at the speed it allows (half the 0.6 rad/s wheel rate), the S-bend
    # cannot merge within 5 cm, and the chord holds two arcs but not their ramps.
    d = 4.0 / math.sqrt(2.0)
    zigzag = np.array([[0.0, 0.0], [40.0, 0.0], [40.0 + d, d], [80.0 + d, d]])
    fit = fit_polyline(zigzag, min_radius=R_CAR, transitions=TRANSITIONS)
    ramps = [f for f in fit.flags if f.cause == "short-ramp"]
    assert ramps and all(f.excess_m > 0 for f in ramps)
    at_vertex = [min(math.hypot(f.x - x, f.y - y) for x, y in zigzag[1:3]) for f in ramps]
    assert max(at_vertex) < 1e-9  # named at a vertex of the route
    check_joints(segment_dicts(fit.path))  # still G2, with the shortest ramps that fit


def test_routing_avoids_turnarounds_unless_asked():
    net = RoadNetwork(BUNDLED["grid"])
    back = {}
    for allow in (False, True):
        net = RoadNetwork(BUNDLED["grid"], allow_turnarounds=allow)
        route = net.shortest_route("A0A1", "A1A0")
        back[allow] = route
        for a, b in zip(route[:-1], route[1:]):
            dirs = {c.getDirection() for c in net._connections(a, b)}
            assert allow or "t" not in dirs
    assert back[True] == ["A0A1", "A1A0"]
    assert len(back[False]) > 2


def test_lane_changes_become_smooth_s_curves():
    net = RoadNetwork(BUNDLED["grid"])
    changed = None
    for edges in random_routes(net, 200, seed=5):
        poly = net.route_polyline(edges)
        if poly.lane_changes:
            changed = build_route(net, edges)
            break
    assert changed is not None
    lanes = [s.lane for s in changed.stretches if not s.internal]
    assert len(set(lane.rsplit("_", 1)[0] for lane in lanes)) < len(lanes)  # one edge, two lanes
    check_route(changed.polyline.points, changed.polyline.junction, changed.fit, R_CAR, changed.fit.flagged)


def test_stretches_map_lanes_and_signals_onto_the_fitted_path():
    net = RoadNetwork(BUNDLED["grid"])
    route = build_route(net, ["A0A1", "A1A2", "A2A3"])
    assert route.polyline.lane_changes == 0  # a blend stretch lies between two lanes
    starts = [s.start for s in route.stretches]
    assert starts[0] == 0 and np.all(np.diff(starts) >= 0) and route.stretches[-1].end == route.path.length
    signals = [s for s in route.stretches if s.tl]
    assert signals and all(s.internal and s.link >= 0 for s in signals)
    for s in route.stretches:  # each stretch's middle lies on its lane
        if s.end - s.start > 1.0 and not s.internal:
            x, y = route.path.position(0.5 * (s.start + s.end))
            lane = net.net.getLane(s.lane)
            _, dist = lane.getClosestLanePosAndDist((float(x), float(y)))
            assert dist < 2.0


def test_route_files_routes_vehicles_and_trips(tmp_path):
    net = RoadNetwork(BUNDLED["grid"])
    file = tmp_path / "r.rou.xml"
    file.write_text(
        '<routes><route id="r0" edges="A0A1 A1A2"/>'
        '<vehicle id="v" depart="0"><route edges="B0B1 B1B2"/></vehicle>'
        '<trip id="t" depart="0" from="A0A1" to="C3C2"/></routes>'
    )
    routes = read_route_file(net, file).routes
    assert routes[0] == ("B0B1", "B1B2")  # the vehicle's own route
    assert routes[1][0] == "A0A1" and routes[1][-1] == "C3C2"  # the trip, routed
    assert len(routes) == 2  # a <route> no vehicle uses is not driven


def footpath_net(tmp_path):
    """A real two-node network whose only lane is a footpath, built with netconvert."""
    import sumo

    (tmp_path / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="50" y="0"/></nodes>'
    )
    (tmp_path / "e.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" allow="pedestrian"/></edges>')
    out = tmp_path / "walk.net.xml"
    subprocess.run(
        [
            str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"),
            "-n",
            str(tmp_path / "n.nod.xml"),
            "-e",
            str(tmp_path / "e.edg.xml"),
            "-o",
            str(out),
        ],
        check=True,
        capture_output=True,
    )
    return out


def test_bad_inputs_name_the_item_and_exit_2(tmp_path):
    bad_xml = tmp_path / "bad.net.xml"
    bad_xml.write_text('<net version="1.20"><edge id="a" function="normal"><lane id="a_0"')
    cases = [
        ([str(tmp_path / "missing.net.xml")], "no such network file"),
        ([str(bad_xml)], "malformed XML"),
    ]
    for args, message in cases:
        out = pathfleet("net", "inspect", *args, "--routes", "5")
        assert out.returncode == 2 and message in out.stderr and "Traceback" not in out.stderr
    walkway = footpath_net(tmp_path)
    with pytest.raises(NetworkError, match="no lanes allow vehicle class 'passenger'"):
        RoadNetwork(walkway)
    net = RoadNetwork(BUNDLED["grid"])
    with pytest.raises(NetworkError, match="edge 'nope' is not in the network"):
        net.route_polyline(["A0A1", "nope"])
    with pytest.raises(NetworkError, match="has no 'passenger' connection"):
        net.route_polyline(["A0A1", "C3C2"])


def test_net_routes_json_lets_anyone_check_a_fit(tmp_path):
    out_file = tmp_path / "routes.json"
    out = pathfleet(
        "net", "routes", str(BUNDLED["spider"]), "--routes", "5", "--seed", "2", "--out", str(out_file)
    )
    assert out.returncode == 0, out.stderr
    records = json.loads(out_file.read_text())
    assert len(records) == 5
    for rec in records:
        assert rec["edges"] and len(rec["polyline"]) == len(rec["junction"])
        seg = rec["segments"]
        assert abs(seg[0]["x"] - rec["polyline"][0][0]) < 1.0
        # the JSON alone is enough to check the chain: G2 at every joint, by quadrature
        check_joints(seg)
        kinds = {s["kind"] for s in seg}
        assert "clothoid" in kinds and kinds <= {"line", "arc", "clothoid"}
        for s in seg:
            assert (s["kind"] == "clothoid") == (s["curvature"] != s["curvature_end"])


def test_net_inspect_json_and_plot(tmp_path):
    out = pathfleet("net", "inspect", str(BUNDLED["grid"]), "--routes", "20", "--json")
    summary = json.loads(out.stdout)
    keys = {
        "routes_tried",
        "routes_fitted",
        "routes_flagged",
        "failures",
        "max_lane_deviation_m",
        "max_junction_deviation_m",
        "max_heading_jump_rad",
        "max_curvature_per_m",
        "segments_per_km",
        "seconds",
    }
    assert keys <= set(summary) and summary["routes_tried"] == 20
    png = tmp_path / "net.png"
    out = pathfleet("net", "plot", str(BUNDLED["grid"]), "--routes", "5", "--out", str(png))
    assert out.returncode == 0 and png.read_bytes()[:4] == b"\x89PNG"


def test_highway_racetrack_lanes_are_exact():
    from networks.highway import lane_segments, loop_route, make_road, route_lanes, route_path

    road = make_road("racetrack-v0")
    route = loop_route(road)
    lanes = route_lanes(road, route)
    segments = [seg for lane in lanes for seg in lane_segments(lane)]
    assert abs(sum(s.length for s in segments) - sum(lane.length for lane in lanes)) < 1e-12
    for lane, seg in zip(lanes, segments):
        for s in np.linspace(0.0, lane.length, 9):
            x, y = seg.position(s)
            assert np.hypot(*(lane.position(s, 0.0) - np.array([x, y]))) < 1e-9
            assert abs(wrap_angle(lane.heading_at(s) - seg.heading_at(s))) < 1e-12
    lap = route_path(road, route)
    assert abs(lap.length - sum(lane.length for lane in lanes)) / lap.length < 0.01


@pytest.mark.parametrize(
    "where, edges",
    [
        ("grid", ["A0A1", "A1A0"]),  # a turnaround between a two-lane road's two directions
        ("ingolstadt", ["24634510#16", "201238726#0", "201238726#0.117", "201238726#1", "201238719#0",
                        "137133006#0", "137133006#1", "-201238726#1", "-201238726#0"]),  # fmt: skip
    ],
)
def test_a_u_turn_narrower_than_the_cars_circle_is_driven_round_not_cut_short(where, edges):
    """A U-turn whose lanes end closer than the car's turning circle (issue 25, item 3):
    the fit goes round it, past both lane ends, instead of turning back early. Checked
    against the lanes as sumolib reads them: every point of the route's own lanes (not the
    U-turn's internal lanes) lies within the junction tolerance, 2 m, of the fit; the fit
    is at least as long as those lanes; its curvature stays within 1/R. The fit before the
    keyhole turned back about 100 m early on Ingolstadt."""
    import sumolib

    from experiments.config import resco_home

    path = BUNDLED["grid"] if where == "grid" else resco_home() / "ingolstadt21" / "ingolstadt21.net.xml"
    net = RoadNetwork(path, allow_turnarounds=True)
    route = build_route(net, edges, CAR)
    sumo_net = sumolib.net.readNet(str(path), withInternal=True)
    lanes = [sumo_net.getLane(st.lane) for st in route.stretches if not st.internal]
    meets = [abs(float(wrap_angle(_heading(*b.getShape()[:2]) - _heading(*a.getShape()[-2:]))))
             for i, a in enumerate(lanes) for b in lanes[i + 1 :]]  # fmt: skip
    assert max(meets) > math.radians(150)  # the route does turn back
    s = np.linspace(0.0, route.path.length, int(route.path.length / 0.2) + 2)
    tree = cKDTree(np.column_stack(route.path.position(s)))
    points = np.vstack([_densify(np.asarray(lane.getShape())[:, :2], 0.5) for lane in lanes])
    distance, _ = tree.query(points)
    assert distance.max() <= 2.0, f"{distance.max():.2f} m from the fit at {points[distance.argmax()]}"
    assert route.path.length >= sum(lane.getLength() for lane in lanes)
    assert route.fit.max_curvature <= 1.0 / R_CAR * (1 + 1e-9)
    # In traffic the car cannot make this turn within its lanes: SUMO's (issue 21, item 2).
    why = lane_check(route)
    assert why is not None and route.polyline.keyholes[0] in why and "keyhole" in why


def test_a_turnaround_drawn_zigzagging_back_is_driven_round_not_dropped():
    """Ingolstadt's dead end at node 1423242665 turns round through an internal lane that
    SUMO draws zigzagging back on itself (172, then 173 degrees) between lane ends 1.9 m
    apart; its ends' headings differ by only 73 degrees. It was not taken for a U-turn, and
    the fitter's clean-up dropped the reversal point by point down the whole way back: a
    3.2 m fit for 212 m of lanes (25 of 1,000 random routes pass there). Now: the fit is
    at least as long as the route's own lanes; every point of them farther than 3 R from the node lies
    within the junction tolerance, 2 m, of the fit, and those nearer within R (there the
    lanes themselves turn 143 degrees in 10 m, round faster than the car can); the
    independent check of the allowances holds."""
    import sumolib

    from experiments.config import resco_home

    path = resco_home() / "ingolstadt21" / "ingolstadt21.net.xml"
    edges = ["24634517#4", "24634518#0", "-24634518#2", "-24634518#1", "-24634518#0", "-24634517#5"]
    route = build_route(RoadNetwork(path), edges, CAR)
    sumo_net = sumolib.net.readNet(str(path), withInternal=True)
    lanes = [sumo_net.getLane(st.lane) for st in route.stretches if not st.internal]
    assert route.path.length >= sum(lane.getLength() for lane in lanes)
    s = np.linspace(0.0, route.path.length, int(route.path.length / 0.2) + 2)
    distance, _ = cKDTree(np.column_stack(route.path.position(s))).query(
        points := np.vstack([_densify(np.asarray(lane.getShape())[:, :2], 0.5) for lane in lanes])
    )
    near = np.hypot(*(points - np.asarray(sumo_net.getNode("1423242665").getCoord()[:2])).T) <= 3 * R_CAR
    assert distance[~near].max() <= 2.0
    assert distance[near].max() <= R_CAR
    deviates = any(f.cause != "short-ramp" for f in route.fit.flags)
    assert not deviates
    check_route(route.polyline.points, route.polyline.junction, route.fit, R_CAR, deviates)


def test_a_passage_drawn_swinging_out_between_lanes_in_line_is_driven_straight():
    """Ingolstadt's node 30624890 joins two lanes in line (0.34 m apart) by an internal lane
    and a 0.2 m edge that SUMO draws swinging 3 m out and back; the fit, 1.3 m beyond the
    1 m junction tolerance of traffic there, left 61 of the city's 1,030 vehicles to SUMO in
    the soak. Now the car drives straight through: the route passes its own lanes' check
    at that tolerance; the lanes either side, beyond the blend's 5 m, lie within 5 cm (and
    the fit's sampling) of the path; no point of the passage as drawn is more than its
    swing, 3.0 m as shapely measures it from the straight line, from the path."""
    import shapely
    import sumolib

    from experiments.config import resco_home

    path = resco_home() / "ingolstadt21" / "ingolstadt21.net.xml"
    edges = ["315358244", "164078530", "379897806", "315358250#0"]
    route = build_route(RoadNetwork(path), edges, CAR, junction_tol=1.0)
    assert lane_check(route) is None
    net = sumolib.net.readNet(str(path), withInternal=True)
    s = np.linspace(0.0, route.path.length, int(route.path.length / 0.1) + 2)
    tree = cKDTree(np.column_stack(route.path.position(s)))
    passage = [":30624890_3_0", "164078530_1", ":3214665956_2_0"]
    drawn = np.vstack([np.asarray(net.getLane(lane).getShape())[:, :2] for lane in passage])
    line = shapely.LineString([drawn[0], drawn[-1]])
    swing = max(line.distance(shapely.Point(p)) for p in drawn)
    assert 2.9 < swing < 3.1
    assert tree.query(_densify(drawn, 0.2))[0].max() <= swing + 0.05
    ends = shapely.MultiPoint([drawn[0], drawn[-1]])
    for lane in ("315358244_1", "379897806_1"):
        pts = _densify(np.asarray(net.getLane(lane).getShape())[:, :2], 0.2)
        far = np.array([ends.distance(shapely.Point(p)) > 5.0 for p in pts])
        assert tree.query(pts[far])[0].max() <= 0.05 + 0.01


def test_a_lane_shift_drawn_as_a_sideways_step_is_driven_as_an_s_curve():
    """Ingolstadt's node gneJ26 joins a lane to the one beside its continuation by an
    internal lane that steps 3.2 m sideways in 3.2 m (issue 25: 8 % of the city's random
    routes left their allowance there by 2.3 m). The fit spreads the step over the lanes
    either side, as a driver does. Checked against the lanes as sumolib reads them: every
    point of the route's lanes within 25 m of the step lies within the junction tolerance,
    2 m, of the fit, and within half the step (the S-curve's midpoint, where SUMO's vehicle
    jumps) plus the lane tolerance; the fit keeps to its allowance; the route passes the lane check that lets
    an agent drive it in traffic; its curvature stays within 1/R."""
    import sumolib

    from experiments.config import resco_home
    from networks.inspect import beyond

    path = resco_home() / "ingolstadt21" / "ingolstadt21.net.xml"
    edges = ["-26677216#0", "-26677214#4", "-26677214#3", "-26677214#2", "-26677213#5", "136436468#1",
             "-201201945#1", "-201201945#0", "-201201945#0.78", "201201953#0", "201201953#2",
             "201201953#4", "201201953#10", "201201953#12", "176550246", "-201238726#1"]  # fmt: skip
    route = build_route(RoadNetwork(path), edges, CAR)
    sumo_net = sumolib.net.readNet(str(path), withInternal=True)
    assert ":gneJ26_0_0" in [st.lane for st in route.stretches]  # the sideways step
    step = sumo_net.getLane(":gneJ26_0_0").getShape()
    sideways = math.hypot(step[-1][0] - step[0][0], step[-1][1] - step[0][1])
    assert sideways > 3.0
    lanes = [sumo_net.getLane(st.lane) for st in route.stretches if not st.internal]
    s = np.linspace(0.0, route.path.length, int(route.path.length / 0.2) + 2)
    tree = cKDTree(np.column_stack(route.path.position(s)))
    points = np.vstack([_densify(np.asarray(lane.getShape())[:, :2], 0.5) for lane in lanes])
    middle = 0.5 * (np.asarray(step[0]) + np.asarray(step[-1]))[:2]
    points = points[np.hypot(*(points - middle).T) <= 25.0]  # the shift's lanes, not the corners beyond
    distance, _ = tree.query(points)
    worst = f"{distance.max():.2f} m from the fit at {points[distance.argmax()]}"
    assert distance.max() <= min(JUNCTION_TOL, 0.5 * sideways + LANE_TOL), worst
    assert distance.max() >= 0.5 * sideways - 0.2  # it does shift across, not stay in one lane
    assert beyond(route.fit) is None
    assert lane_check(route) is None
    assert route.fit.max_curvature <= 1.0 / R_CAR * (1 + 1e-9)


def _densify(points, spacing: float):
    """Points along a polyline at most ``spacing`` [m] apart, its vertices included."""
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        k = max(1, int(math.ceil(math.hypot(*(b - a)) / spacing)))
        out.append(a + (b - a) * (np.arange(1, k + 1) / k)[:, None])
    return np.vstack(out)


def test_the_back_distance_is_shapelys_distance_to_the_polyline():
    """``polyline_distance`` over the whole polyline against shapely's, on a random walk of
    chords (some of zero length) and points around it."""
    import shapely

    rng = np.random.default_rng(4)
    steps = rng.normal(0.0, 3.0, (300, 2))
    steps[rng.random(300) < 0.05] = 0.0  # repeated points: chords of zero length
    points = np.cumsum(steps, axis=0)
    queries = points[rng.integers(0, 300, 2000)] + rng.normal(0.0, 4.0, (2000, 2))
    line = shapely.LineString(points)
    expected = shapely.distance(line, shapely.points(queries))
    assert np.max(np.abs(polyline_distance(points, queries, chunk=256) - expected)) < 1e-9


def test_the_merge_loop_reuses_only_the_cuts_a_merge_left_alone():
    """The merge loop's cuts after a merge (two vertices become one, the turns either side
    kept) are :func:`unavoidable_cuts` of the new turns, to the bit, for clothoid curves
    and for the thesis's arcs."""
    from networks.fit import _cuts_after_merge

    rng = np.random.default_rng(5)
    for transitions in (TRANSITIONS, None):
        for _ in range(50):
            before = rng.uniform(-2.5, 2.5, int(rng.integers(3, 40)))
            j = int(rng.integers(0, before.size - 1))  # vertices j and j + 1 merge
            after = np.concatenate([before[:j], [before[j] + before[j + 1]], before[j + 2 :]])
            if rng.random() < 0.5 and j > 0:
                after[j - 1] += 0.1  # the merged point moved: its neighbour's turn changed too
            known = (before, *unavoidable_cuts(before, R_CAR, transitions)[:2])
            turn, cut, reach = _cuts_after_merge(after, known, R_CAR, transitions)
            fresh_cut, fresh_reach, _ = unavoidable_cuts(after, R_CAR, transitions)
            assert np.array_equal(cut, fresh_cut) and np.array_equal(reach, fresh_reach)
