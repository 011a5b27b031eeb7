"""Fit many routes of a network and summarise how well they fit: ``pathfleet net``."""

from __future__ import annotations

import math
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fleet.path import wrap_angle
from fleet.vehicle import preset
from networks import drivable
from networks.fit import (
    DEFAULT_JUNCTION_TOLERANCE,
    DEFAULT_LANE_TOLERANCE,
    Fit,
)
from networks.routes import FittedRoute, build_route, random_routes
from networks.sumo import DEFAULT_LANE_CHANGE_LENGTH, NetworkError, RoadNetwork, RoutePolyline


@dataclass
class RouteResult:
    edges: list[str]
    route: FittedRoute | None = None
    failure: str = ""

    @property
    def fit(self) -> Fit | None:
        return None if self.route is None else self.route.fit

    @property
    def polyline(self) -> RoutePolyline | None:
        return None if self.route is None else self.route.polyline


@dataclass
class Report:
    network: str
    lanes: int
    min_radius: float
    geometry: str = "g2"
    turnarounds: bool = False
    results: list[RouteResult] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def fitted(self) -> list[RouteResult]:
        return [r for r in self.results if r.fit is not None]

    def summary(self) -> dict:
        fits = [r.fit for r in self.fitted]
        # A route counts once under each cause it has.
        flagged = Counter(cause for f in fits for cause in sorted({flag.cause for flag in f.flags}))
        failures = Counter(r.failure for r in self.results if r.fit is None)
        total_km = sum(f.path.length for f in fits) / 1000.0
        shortfalls = [flag.excess_m for f in fits for flag in f.flags if flag.cause == "short-ramp"]
        shapes = Counter(
            junction_shape(r.polyline, worst, self.min_radius)
            for r in self.fitted
            if (worst := beyond(r.fit)) is not None
        )
        return {
            "network": self.network,
            "lanes": self.lanes,
            "min_radius_m": self.min_radius,
            "geometry": self.geometry,
            "turnarounds": self.turnarounds,
            "routes_tried": len(self.results),
            "routes_fitted": len(fits),
            "routes_flagged": sum(f.flagged for f in fits),
            "flagged_share": sum(f.flagged for f in fits) / len(fits) if fits else 0.0,
            "flagged_by_cause": dict(flagged),
            "routes_beyond_0_25m": sum(shapes.values()),
            "beyond_by_junction_shape": dict(shapes.most_common()),
            "short_ramps": len(shortfalls),
            "max_ramp_shortfall_m": max(shortfalls, default=0.0),
            "failures": dict(failures),
            "max_lane_deviation_m": max((f.max_lane_deviation for f in fits if not f.flagged), default=0.0),
            "max_junction_deviation_m": max(
                (f.max_junction_deviation for f in fits if not f.flagged), default=0.0
            ),
            "max_heading_jump_rad": max((heading_jump(f) for f in fits), default=0.0),
            "max_curvature_jump_per_m": max((curvature_jump(f) for f in fits), default=0.0),
            "max_curvature_per_m": max((f.max_curvature for f in fits), default=0.0),
            "shortest_segment_m": min((f.shortest_segment for f in fits), default=0.0),
            "segments_per_km": sum(len(f.path) for f in fits) / total_km if total_km else 0.0,
            "seconds": self.seconds,
        }


#: A route counts as beyond its allowance where its fit leaves it by more than this [m].
BEYOND_M = 0.25
#: Junction shapes, for :func:`junction_shape`.
KINK_RAD = math.radians(35.0)  # a vertex of an internal lane turning more than this
HAIRPIN_RAD = math.radians(120.0)
JUNCTION_SHAPES = (
    "turnaround or hairpin junction",
    "short lane between close junctions",
    "kinked internal lane",
    "lane shift",
    "turn sharper than the car's circle",
    "other junction",
    "bends on a lane, no junction near",
)


def beyond(fit: Fit):
    """The fit's worst flag beyond its allowance by more than :data:`BEYOND_M` (a short
    ramp is not: it is within the allowance), or ``None``."""
    over = [f for f in fit.flags if f.cause != "short-ramp" and f.excess_m > BEYOND_M]
    return max(over, key=lambda f: f.excess_m, default=None)


def junction_shape(poly: RoutePolyline, flag, min_radius: float) -> str:
    """What in the network makes ``flag``: the shape of the junction passage (a run of
    internal lanes) nearest it, within a circle's length of ``min_radius``; one of
    :data:`JUNCTION_SHAPES`, tested in that order: a turn of more than 120 degrees; a
    passage less than a circle's diameter from the next one; an internal lane with a vertex
    turning more than 35 degrees; a lane shift (under 20 degrees of turn, over 1 m beside
    both lanes, :func:`networks.drivable.shift_offset`); a turn whose internal lanes are
    shorter than the car's circle needs."""
    pts = poly.points
    station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    at = station[int(np.argmin(np.hypot(pts[:, 0] - flag.x, pts[:, 1] - flag.y)))]
    passages = [(first, last) for first, last, _ in drivable.passages(poly)]
    if not passages:
        return "bends on a lane, no junction near"
    gaps = [max(station[a] - at, at - station[b], 0.0) for a, b in passages]
    near = int(np.argmin(gaps))
    if gaps[near] > 2 * math.pi * min_radius:
        return "bends on a lane, no junction near"
    a, b = passages[near]
    h_in = _chord_heading(pts, max(a - 1, 0))
    h_out = _chord_heading(pts, min(b, len(pts) - 2))
    turn = abs(float(wrap_angle(h_out - h_in)))
    before = [station[a] - station[end] for _, end in passages[:near]]
    after = [station[start] - station[b] for start, _ in passages[near + 1 :]]
    close = min(before[-1:] + after[:1], default=math.inf)
    inside = pts[max(a - 1, 0) : b + 2]
    heads = np.arctan2(*np.diff(inside, axis=0).T[::-1])
    kink = float(np.max(np.abs(wrap_angle(np.diff(heads))), initial=0.0))
    headings = np.array([[math.cos(h_in), math.sin(h_in)], [math.cos(h_out), math.sin(h_out)]])
    sideways = drivable.shift_offset(*headings, pts[b] - pts[a])
    length = station[b] - station[a]
    if turn > HAIRPIN_RAD:
        return "turnaround or hairpin junction"
    if close < 2 * min_radius:
        return "short lane between close junctions"
    if kink > KINK_RAD:
        return "kinked internal lane"
    if turn < drivable.SHIFT_TURN_RAD and sideways > drivable.SHIFT_MIN_M:
        return "lane shift"
    if turn > 1e-3 and length / turn < min_radius:
        return "turn sharper than the car's circle"
    return "other junction"


def _chord_heading(pts, i: int) -> float:
    return math.atan2(pts[i + 1, 1] - pts[i, 1], pts[i + 1, 0] - pts[i, 0])


def heading_jump(fit: Fit) -> float:
    """Largest heading change across a joint of the fitted chain [rad] (0 for a G1 chain)."""
    segs = fit.path.segments
    return max(
        (abs(float(wrap_angle(b.heading - a.end_pose()[2]))) for a, b in zip(segs[:-1], segs[1:])),
        default=0.0,
    )


def curvature_jump(fit: Fit) -> float:
    """Largest curvature change across a joint of the fitted chain [1/m] (0 for a G2 chain)."""
    return float(np.max(fit.path.curvature_jumps, initial=0.0))


def failure_reason(message: str) -> str:
    """A short, countable reason from a routing error message."""
    text = message.split(": ", 1)[-1]
    for key, reason in (
        ("needs a lane change", "lane change: no edge long enough"),
        ("needs a change from lane", "lane change: no edge long enough"),
        ("no route", "unconnected"),
        ("no lane sequence", "no lane sequence"),
        ("connection", "no connection"),
    ):
        if key in text:
            return reason
    return text[:60]


def min_radius_for(vehicle: str | None, min_radius: float | None) -> float:
    if min_radius is not None:
        if not min_radius > 0:
            raise ValueError(f"--min-radius {min_radius!r} must be positive")
        return float(min_radius)
    return float(preset(vehicle or "passenger").min_radius)


def inspect_network(
    path,
    routes: int = 100,
    seed: int = 0,
    vehicle: str | None = "passenger",
    min_radius: float | None = None,
    lane_tol: float = DEFAULT_LANE_TOLERANCE,
    junction_tol: float = DEFAULT_JUNCTION_TOLERANCE,
    lane_change_length: float = DEFAULT_LANE_CHANGE_LENGTH,
    geometry: str = "g2",
    turnarounds: bool = False,
) -> Report:
    """Draw ``routes`` seeded random routes (using the network's turnarounds if
    ``turnarounds``), build and fit each (``geometry`` ``"g2"`` or ``"g1"``), and report."""
    start = time.perf_counter()
    radius = min_radius_for(vehicle, min_radius)
    car = preset(vehicle or "passenger")
    net = RoadNetwork(path, allow_turnarounds=turnarounds)
    report = Report(str(path), net.lane_count, radius, geometry, turnarounds)
    for edges in random_routes(net, routes, seed):
        result = RouteResult(edges)
        try:
            result.route = build_route(
                net, edges, car, geometry, radius, lane_tol, junction_tol, lane_change_length
            )
        except NetworkError as exc:
            result.failure = failure_reason(str(exc))
        report.results.append(result)
    report.seconds = time.perf_counter() - start
    return report


SEGMENT_FIELDS = ("kind", "x", "y", "heading", "length", "curvature", "curvature_end")


def segment_records(path) -> list[dict]:
    """Each segment of a path as the JSON of ``pathfleet net routes`` gives it."""
    return [{name: getattr(s, name) for name in SEGMENT_FIELDS} for s in path.segments]


def route_records(report: Report) -> list[dict]:
    """Every route tried, for ``pathfleet net routes``: edges, polyline, and segments or the failure."""
    out = []
    for r in report.results:
        rec = {"edges": list(r.edges)}
        if r.polyline is not None:
            rec["polyline"] = np.round(r.polyline.points, 4).tolist()
            rec["junction"] = [bool(j) for j in r.polyline.junction]
        if r.fit is None:
            rec["failure"] = r.failure
        else:
            rec["segments"] = segment_records(r.fit.path)
            rec["flags"] = [vars(f) for f in r.fit.flags]
        out.append(rec)
    return out


def plot_report(report: Report, net_path, out_file) -> None:
    """Draw the network's lanes in grey and each fitted route over them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    net = RoadNetwork(net_path)
    fig, ax = plt.subplots(figsize=(9, 9))
    for edge in net.net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape())
            ax.plot(shape[:, 0], shape[:, 1], color="0.8", lw=0.6)
    for r in report.fitted:
        s = np.linspace(0.0, r.fit.path.length, max(2, int(r.fit.path.length)))
        x, y = r.fit.path.position(s)
        ax.plot(x, y, lw=1.2, color="tab:red" if r.fit.flagged else None)
    ax.set_aspect("equal")
    ax.set_title(f"{Path(net_path).name}: {len(report.fitted)} fitted routes (red: flagged)")
    fig.tight_layout()
    fig.savefig(out_file, dpi=110)
    plt.close(fig)
