"""highway-env road networks as segment chains.

A ``StraightLane`` becomes a line and a ``CircularLane`` an arc, both exactly: the
same start point, heading, length and curvature (``direction/radius``, since
highway-env advances the phase by ``direction*s/radius``). Other lane types are
sampled and fitted with :mod:`networks.fit`.

A route through several lanes is exact where the lanes join tangentially. Where
they do not (the racetrack joins some lanes with a one-degree kink), the route is
sampled and fitted, so that it stays a tangent chain.
"""

from __future__ import annotations

import math

import numpy as np

from fleet.path import JOINT_HEADING_TOLERANCE, JOINT_POSITION_TOLERANCE, Path, PathError, Segment, wrap_angle
from networks.fit import fit_polyline


def make_road(env_id: str, seed: int = 0):
    """The road of a highway-env environment such as ``racetrack-v0`` or ``roundabout-v0``."""
    import gymnasium as gym
    import highway_env  # noqa: F401  (registers the environments)

    env = gym.make(env_id)
    env.reset(seed=seed)
    return env.unwrapped.road


def lane_segments(lane, fit_spacing: float = 0.5, min_radius: float = 1.0) -> list[Segment]:
    """Segments of one highway-env lane: exact for straight and circular lanes, fitted otherwise."""
    from highway_env.road.lane import CircularLane, StraightLane

    if isinstance(lane, StraightLane):
        x, y = lane.start
        heading = math.atan2(lane.end[1] - lane.start[1], lane.end[0] - lane.start[0])
        return [Segment(float(x), float(y), heading, float(lane.length), 0.0)]
    if isinstance(lane, CircularLane):
        x, y = lane.position(0.0, 0.0)
        return [
            Segment(
                float(x),
                float(y),
                float(lane.heading_at(0.0)),
                float(lane.length),
                lane.direction / lane.radius,
            )
        ]
    s = np.linspace(0.0, lane.length, max(3, int(lane.length / fit_spacing) + 1))
    points = np.array([lane.position(v, 0.0) for v in s])
    return list(fit_polyline(points, min_radius=min_radius, measure=False).path.segments)


def route_lanes(road, route: list[str], lane_index: int = 0):
    """The lanes along node ids ``route`` (e.g. ``["a", "b", "c"]``), one lane index throughout."""
    graph = road.network.graph
    lanes = []
    for a, b in zip(route[:-1], route[1:]):
        try:
            lanes.append(graph[a][b][lane_index])
        except (KeyError, IndexError):
            raise ValueError(f"highway-env road has no lane {lane_index} from {a!r} to {b!r}") from None
    return lanes


def loop_route(road) -> list[str]:
    """Node ids of the first closed loop through the road graph, following the first successor."""
    graph = road.network.graph
    start = next(iter(graph))
    route, node = [start], start
    while True:
        node = next(iter(graph[node]))
        route.append(node)
        if node == start or len(route) > len(graph) + 1:
            return route


def route_path(road, route: list[str], lane_index: int = 0, min_radius: float | None = None) -> Path:
    """A tangent chain along ``route``: exact lanes if they join tangentially, else fitted.

    The fit's minimum radius defaults to 0.9 of the tightest lane radius on the route,
    so that smoothing a kinked joint never makes the route tighter than its lanes.
    """
    lanes = route_lanes(road, route, lane_index)
    segments = [seg for lane in lanes for seg in lane_segments(lane)]
    if _tangent(segments):
        return Path(segments)
    if min_radius is None:
        curved = [abs(s.curvature) for s in segments if s.curvature]
        min_radius = 0.9 / max(curved) if curved else 10.0
    points = []
    for lane in lanes:
        s = np.linspace(0.0, lane.length, max(3, int(lane.length / 0.5) + 1))
        pts = np.array([lane.position(v, 0.0) for v in s])
        points.append(pts if not points else pts[1:])
    return fit_polyline(np.vstack(points), min_radius=min_radius, measure=False).path


def _tangent(segments) -> bool:
    for a, b in zip(segments[:-1], segments[1:]):
        x, y, h = a.end_pose()
        if (
            math.hypot(b.x - x, b.y - y) > JOINT_POSITION_TOLERANCE
            or abs(wrap_angle(b.heading - h)) > JOINT_HEADING_TOLERANCE
        ):
            return False
    return True


__all__ = ["PathError", "lane_segments", "loop_route", "make_road", "route_lanes", "route_path"]
