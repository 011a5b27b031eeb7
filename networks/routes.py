"""Routes: seeded random routes on the mutually reachable part of a network, and
:func:`build_route`, which turns an edge route into a fitted, annotated path. Route
files are read by :mod:`networks.route_files`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleet.vehicle import VehiclePreset, preset
from networks.drivable import drivable_passages
from networks.fit import (
    DEFAULT_JUNCTION_TOLERANCE,
    DEFAULT_LANE_TOLERANCE,
    GEOMETRIES,
    Fit,
    Transitions,
    fit_polyline,
)
from networks.sumo import DEFAULT_LANE_CHANGE_LENGTH, NetworkError, RoadNetwork, RoutePolyline


def reachable_core(net: RoadNetwork) -> list[str]:
    """The largest set of edges that can all reach each other (without turnarounds
    unless the network allows them): the strongly connected component of the edge graph."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    ids = sorted(net.edges)
    index = {e: i for i, e in enumerate(ids)}
    rows, cols = [], []
    for e, nxt in net.successors.items():
        for n in nxt:
            rows.append(index[e])
            cols.append(index[n])
    graph = csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(len(ids), len(ids)))
    _, labels = connected_components(graph, directed=True, connection="strong")
    biggest = np.bincount(labels).argmax()
    return [e for e, lab in zip(ids, labels) if lab == biggest]


def random_routes(net: RoadNetwork, count: int, seed: int = 0) -> list[list[str]]:
    """``count`` shortest routes between seeded random distinct edges of the reachable core."""
    core = reachable_core(net)
    if len(core) < 2:
        raise NetworkError(f"{net.path}: fewer than two mutually reachable edges; no routes to draw")
    rng = np.random.default_rng(seed)
    routes = []
    for _ in range(count):
        o, d = rng.choice(len(core), 2, replace=False)
        routes.append(net.shortest_route(core[o], core[d]))
    return routes


def lane_positions(points, shape, lane_length: float) -> np.ndarray:
    """SUMO lane positions [m] of points: each projected onto the nearest segment of the
    lane's shape, its distance along the shape scaled to the lane's length, as SUMO's
    own positions are."""
    pts = np.asarray(points, float)
    poly = np.asarray(shape, float)[:, :2]
    a, d = poly[:-1], np.diff(poly, axis=0)
    seg_len = np.hypot(d[:, 0], d[:, 1])
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    rel = pts[:, None, :] - a[None, :, :]
    u = np.clip((rel * d[None]).sum(axis=2) / np.maximum(seg_len**2, 1e-12), 0.0, 1.0)
    nearest = a[None] + u[..., None] * d[None]
    dist = np.hypot(*(pts[:, None, :] - nearest).transpose(2, 0, 1))
    best = dist.argmin(axis=1)
    along = cum[best] + u[np.arange(len(pts)), best] * seg_len[best]
    return along * (lane_length / max(cum[-1], 1e-9))


@dataclass
class LaneStretch:
    """Stations ``[start, end)`` [m] of a fitted path that follow one SUMO lane.

    ``tl``/``link`` name the traffic light and link index of the connection an
    internal lane belongs to (``""``/``-1`` if none).
    """

    start: float
    end: float
    lane: str
    internal: bool
    tl: str = ""
    link: int = -1
    from_lane: str = ""
    lane_pos: float = 0.0  # the lane position [m] where the stretch starts
    lane_map: tuple = ()  # (path stations, SUMO lane positions) at the stretch's ends [m]


@dataclass
class FittedRoute:
    """A route fitted as a drivable chain, with the SUMO lane of each stretch."""

    edges: list[str]
    polyline: RoutePolyline
    fit: Fit
    stretches: list[LaneStretch]
    speed_limit: float = float("inf")  # the highest speed limit of its lanes [m/s]

    @property
    def path(self):
        return self.fit.path


def build_route(
    net: RoadNetwork,
    edges: list[str],
    vehicle: VehiclePreset | str = "passenger",
    geometry: str = "g2",
    min_radius: float | None = None,
    lane_tol: float = DEFAULT_LANE_TOLERANCE,
    junction_tol: float = DEFAULT_JUNCTION_TOLERANCE,
    lane_change_length: float = DEFAULT_LANE_CHANGE_LENGTH,
    start_lane: int | None = None,
) -> FittedRoute:
    """Lanes, polyline and fit of one edge route from ``start_lane`` (default the
    cheapest, :meth:`~networks.sumo.RoadNetwork.plan_lanes`); each lane's stretch mapped
    onto the fit.

    The fit is ``geometry`` (``"g2"``: clothoid transitions sized for the ``vehicle``'s
    steering rate; ``"g1"``: the thesis's lines and arcs) with curvature at most
    ``1/min_radius`` (default the vehicle's). A stretch starts where the first point of
    its lane projects onto the fitted path (searched near the same share of the
    route's length).
    """
    car = preset(vehicle) if isinstance(vehicle, str) else vehicle
    if geometry not in GEOMETRIES:
        raise ValueError(f"geometry {geometry!r} is unknown; choose one of {list(GEOMETRIES)}")
    transitions = Transitions.for_vehicle(car) if geometry == "g2" else None
    radius = car.min_radius if min_radius is None else min_radius
    poly = drivable_passages(net.route_polyline(edges, lane_change_length, start_lane), radius)
    fit = fit_polyline(poly.points, poly.junction, radius, lane_tol, junction_tol, transitions=transitions)
    seg = np.hypot(*np.diff(poly.points, axis=0).T)
    station = np.concatenate([[0.0], np.cumsum(seg)])
    scale = fit.path.length / max(station[-1], 1e-9)
    firsts = np.array([poly.points[s.start] for s in poly.stretches])
    guess = np.array([station[s.start] for s in poly.stretches]) * scale
    starts, _ = fit.path.project(firsts[:, 0], firsts[:, 1], s_last=guess, window=(20.0, 20.0))
    starts[0] = 0.0
    starts = np.maximum.accumulate(starts)
    ends = np.append(starts[1:], fit.path.length)
    stretches = []
    edge_of = [st.lane.rsplit("_", 1)[0] for st in poly.stretches]
    x, y = fit.path.position(np.column_stack([starts, ends]))
    for j, (a, b, st) in enumerate(zip(starts, ends, poly.stretches)):
        lane = net.net.getLane(st.lane)
        ends_pos = lane_positions(np.column_stack([x[j], y[j]]), lane.getShape(), lane.getLength())
        # A stretch entered from another edge starts at its lane's start, and one that
        # leaves for another edge ends at its lane's end, exactly: the fit's corners cut
        # a junction, SUMO's lanes do not. Only a lane change's pieces end mid-lane.
        if j == 0 or edge_of[j - 1] != edge_of[j]:
            ends_pos[0] = 0.0
        if j == len(poly.stretches) - 1 or edge_of[j + 1] != edge_of[j]:
            ends_pos[1] = lane.getLength()
        stretch = LaneStretch(float(a), float(b), st.lane, st.internal, st.tl, st.link, st.from_lane)
        stretch.lane_pos = float(ends_pos[0])
        stretch.lane_map = (np.array([a, b]), np.maximum.accumulate(ends_pos))
        stretches.append(stretch)
    limit = max(net.net.getLane(st.lane).getSpeed() for st in poly.stretches)
    return FittedRoute(list(edges), poly, fit, stretches, float(limit))


#: Flags that say a fit leaves its allowance (``short-ramp`` only slows the profile).
ALLOWANCE_FLAGS = ("hairpin", "tight-junction", "s-bend")
#: A fit may leave its stated allowance by at most this much [m] and still be driven as an
#: agent in traffic: a wider cut puts the body into the next lane or the junction's far side.
LANE_CHECK_SLACK = 0.5


def lane_check(
    route: FittedRoute, slack: float = LANE_CHECK_SLACK, car: VehiclePreset | None = None, net=None
) -> str | None:
    """Why a fitted route must not be driven as its lanes (``None``: it may).

    The fit against its own lanes, before anything drives it: the greatest distance both
    ways between the lanes' centre lines and the path must stay within the allowance the
    fitter states (its flags say by how much it does not), and each stretch's length on
    the path must match its lane's length within what cutting a corner can change (a
    stretch the fit collapsed, or one whose lane positions run past its lane, maps the
    agent to a place its SUMO vehicle is not). A U-turn the car cannot make within its
    lanes, driven round a keyhole (:mod:`networks.drivable`), fails too: in traffic SUMO's
    vehicle takes the turn as SUMO draws it, metres from where the agent would be, and
    where the car cannot make the turn the vehicle is SUMO's (issue 21). In the soak,
    keyhole agents put cologne8's separation p99 at 11.2 m (0.89 m without them). With the
    ``car``, a refusal names its turning radius, and with its
    :class:`~networks.sumo.RoadNetwork` ``net`` the turnaround a refused route takes."""
    circle = "the car cannot make within its lanes"
    if car is not None:
        circle = f"the {car.name} cannot make within its lanes (turning radius {car.min_radius:.1f} m)"
    if route.polyline.keyholes:
        return (f"the U-turn through {route.polyline.keyholes[0]} is one {circle}: its path swings out "
                "of them round a keyhole, so SUMO drives it as drawn")  # fmt: skip
    why = _fit_refusal(route, slack)
    if why is not None and net is not None and (turn := net.turnaround_in(route.edges)) is not None:
        return f"a turnaround after edge {turn!r} {circle}; {why}"
    return why


def _fit_refusal(route: FittedRoute, slack: float) -> str | None:
    """Why the fit itself does not follow its lanes (:func:`lane_check`), or ``None``."""
    worst = max((f for f in route.fit.flags if f.cause in ALLOWANCE_FLAGS), key=lambda f: f.excess_m,
                default=None)  # fmt: skip
    if worst is not None and worst.excess_m > slack:
        return (f"the fit leaves its lanes: {worst.cause} {worst.excess_m:.1f} m beyond its allowance "
                f"near ({worst.x:.0f}, {worst.y:.0f})")  # fmt: skip
    for st in route.stretches:
        stations, positions = st.lane_map
        on_path = float(stations[-1] - stations[0])
        on_lane = float(positions[-1] - positions[0])
        if abs(on_path - on_lane) > max(5.0, 0.5 * on_lane):
            return (f"stretch on lane {st.lane} is {on_path:.1f} m of path for {on_lane:.1f} m of lane; "
                    "the fit does not follow the lane")  # fmt: skip
    return None
