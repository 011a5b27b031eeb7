"""SUMO road networks: load a ``.net.xml`` and turn edge routes into driven lane polylines.

A route is a list of edge ids, as in a SUMO ``.rou.xml``. The vehicle drives one lane
per edge and the junction-internal lanes (ids starting ``:``) of the connections
between them, following the network's real connections. Where the next connection
leaves from another lane of the same edge, the polyline includes a lane change: a
smooth S-curve over ``lane_change_length`` metres of the edge.

What leaves this module is plain geometry (:class:`RoutePolyline`): points, which
of them lie in junctions, and which SUMO lane and traffic-light link each stretch
belongs to. sumolib objects stay inside.
"""

from __future__ import annotations

import heapq
import math
import xml.sax
import zlib
from dataclasses import dataclass, field
from pathlib import Path as FsPath
from xml.etree import ElementTree

import numpy as np

from networks import best_lanes

#: What sumolib's readers (and the conversions of what they read) raise on broken content:
#: XML errors, missing or malformed attributes, a value of the wrong kind, an unreadable or
#: cut-off (gzip) file.
READ_ERRORS = (xml.sax.SAXException, ElementTree.ParseError, ValueError, KeyError, TypeError, AttributeError,
               IndexError, RuntimeError, OSError, EOFError, zlib.error)  # fmt: skip


class NetworkError(ValueError):
    """Bad network input or an impossible route; the message names the item."""


#: Default vehicle class for lane permissions.
DEFAULT_VCLASS = "passenger"
#: Lane changes use at least this much of an edge per lane crossed [m]: an edge shorter
#: than that cannot host the change.
DEFAULT_LANE_CHANGE_LENGTH = 10.0
#: Where the edge has room, a change takes this much per lane crossed [m]: about 3 s at
#: 50 km/h, so that the S-curve does not force the car far below the speed limit (a
#: 10 m change across a 3.2 m lane needs a 6 m radius).
COMFORT_LANE_CHANGE_LENGTH = 40.0
#: A lane change takes at most this share of its edge, leaving the ends for the junctions.
LANE_CHANGE_SHARE = 0.8
#: A lane change starts this share of the way along its edge (or later, to fit): early,
#: where the edge is clear, not where the queue before the next junction stands.
LANE_CHANGE_START = 0.1


def load(path, with_internal: bool = True):
    """Read a SUMO network with sumolib, internal lanes included.

    Raises :class:`NetworkError` for a missing file, malformed XML or a network
    without lanes.
    """
    import sumolib

    file = FsPath(path)
    if not file.is_file():
        raise NetworkError(f"{file}: no such network file; give the path of a SUMO .net.xml")
    try:
        net = sumolib.net.readNet(str(file), withInternal=with_internal, withPrograms=True)
    except xml.sax.SAXParseException as exc:
        raise NetworkError(
            f"{file}: malformed XML at line {exc.getLineNumber()}, column {exc.getColumnNumber()}: "
            f"{exc.getMessage()}; regenerate it with netconvert"
        ) from None
    except KeyError as exc:  # sumolib reads attributes by key
        raise NetworkError(
            f"{file}: not a SUMO network: an element lacks the attribute {exc}; "
            "give a .net.xml written by netconvert or netgenerate"
        ) from None
    except READ_ERRORS as exc:
        raise NetworkError(f"{file}: not a readable SUMO network ({exc})") from None
    if not net.getEdges(withInternal=False):
        raise NetworkError(f"{file}: the network has no edges; is it a SUMO .net.xml?")
    return net


@dataclass
class Stretch:
    """A piece of a route polyline: points ``[start, stop)`` came from ``lane`` (``start`` may be
    the joint point it shares with the previous stretch).

    ``tl`` and ``link`` name the traffic light and its link index controlling the
    connection an internal lane belongs to (``""`` and ``-1`` if none).
    """

    lane: str
    start: int
    stop: int
    internal: bool
    tl: str = ""
    link: int = -1
    from_lane: str = ""  # on a lane change: the lane being left (the vehicle spans both)


@dataclass
class RoutePolyline:
    """The polyline a vehicle drives along a route, with its provenance."""

    edges: list[str]
    points: np.ndarray  # (M, 2)
    junction: np.ndarray  # (M,) bool: point lies on an internal lane
    stretches: list[Stretch] = field(default_factory=list)
    lane_changes: int = 0
    #: The internal lanes whose U-turns were redrawn as keyholes (:mod:`networks.drivable`).
    keyholes: tuple[str, ...] = ()


class RoadNetwork:
    """A SUMO network seen by one vehicle class: its drivable lanes and connections.

    Args:
        path: the ``.net.xml``.
        vclass: SUMO vehicle class whose permissions apply (``passenger`` for a car).
        allow_turnarounds: whether routing may use turnaround (``t``) connections.
    """

    def __init__(self, path, vclass: str = DEFAULT_VCLASS, allow_turnarounds: bool = False):
        self.path = FsPath(path)
        self.net = load(path)
        self.vclass = vclass
        self.allow_turnarounds = allow_turnarounds
        self.edges = {
            e.getID(): e
            for e in self.net.getEdges(withInternal=False)
            if e.getFunction() == "" and any(lane.allows(vclass) for lane in e.getLanes())
        }
        if not self.edges:
            raise NetworkError(f"{self.path}: no lanes allow vehicle class {vclass!r}; nothing to drive")
        self._lengths: dict[str, float] = {}
        # Edge graph: successor edges reachable through an allowed lane-to-lane connection.
        self.successors: dict[str, list[str]] = {}
        for eid, edge in self.edges.items():
            nxt = []
            for to, conns in edge.getOutgoing().items():
                if to.getID() in self.edges and any(self._usable(c) for c in conns):
                    nxt.append(to.getID())
            self.successors[eid] = sorted(set(nxt))

    def _usable(self, conn) -> bool:
        if not (conn.getFromLane().allows(self.vclass) and conn.getToLane().allows(self.vclass)):
            return False
        return self.allow_turnarounds or conn.getDirection() != "t"

    def turnaround_in(self, edges) -> str | None:
        """The first edge of ``edges`` that the route leaves by a turnaround (a ``t``
        connection to the next edge), or ``None``."""
        for a, b in zip(edges, edges[1:]):
            conns = self.net.getEdge(a).getOutgoing().get(self.net.getEdge(b), [])
            if conns and all(c.getDirection() == "t" for c in conns):
                return a
        return None

    @property
    def lane_count(self) -> int:
        return sum(1 for e in self.edges.values() for lane in e.getLanes() if lane.allows(self.vclass))

    def edge(self, eid: str):
        try:
            return self.edges[eid]
        except KeyError:
            known = self.net.hasEdge(eid)
            why = f"does not allow {self.vclass!r}" if known else "is not in the network"
            raise NetworkError(f"{self.path}: edge {eid!r} {why}; check the route's edge ids") from None

    # -- routing ---------------------------------------------------------------------

    def edge_length(self, eid: str) -> float:
        """Drawn length of an edge's first allowed lane [m] (the length attribute is unreliable)."""
        if eid not in self._lengths:
            lane = next(lane for lane in self.edges[eid].getLanes() if lane.allows(self.vclass))
            self._lengths[eid] = polyline_length(lane.getShape())
        return self._lengths[eid]

    def shortest_route(self, origin: str, destination: str) -> list[str]:
        """Shortest edge route by drawn length, without turnarounds unless allowed."""
        self.edge(origin), self.edge(destination)
        dist, prev = {origin: 0.0}, {}
        heap = [(0.0, origin)]
        while heap:
            d, eid = heapq.heappop(heap)
            if eid == destination:
                break
            if d > dist.get(eid, math.inf):
                continue
            for nxt in self.successors[eid]:
                nd = d + self.edge_length(nxt)
                if nd < dist.get(nxt, math.inf):
                    dist[nxt], prev[nxt] = nd, eid
                    heapq.heappush(heap, (nd, nxt))
        if destination not in dist:
            raise NetworkError(
                f"{self.path}: no route from edge {origin!r} to {destination!r} for {self.vclass!r}"
                + ("" if self.allow_turnarounds else " without turnarounds")
            )
        route = [destination]
        while route[-1] != origin:
            route.append(prev[route[-1]])
        return route[::-1]

    # -- lanes -----------------------------------------------------------------------

    def _connections(self, from_edge: str, to_edge: str):
        edge = self.edge(from_edge)
        target = self.edge(to_edge)
        conns = [c for c in edge.getOutgoing().get(target, []) if self._usable(c)]
        if not conns:
            raise NetworkError(
                f"{self.path}: edge {from_edge!r} has no {self.vclass!r} connection to {to_edge!r}"
                + ("" if self.allow_turnarounds else " (turnarounds excluded)")
            )
        return conns

    def plan_lanes(self, edges: list[str], lane_change_length: float = DEFAULT_LANE_CHANGE_LENGTH,
                   start_lane: int | None = None):  # fmt: skip
        """Lane per edge and connection per junction with the fewest lane changes, each made
        on the first edge with room for it.

        Returns ``(arrive, leave, conns)``: the lane index the vehicle arrives on and
        leaves from on each edge, and the connection used after each edge but the last.
        Dynamic programming over (edge, arrival lane), cost = lanes crossed; a change
        needs ``lane_change_length`` metres of edge per lane crossed. The vehicle starts on
        the lane with the fewest changes: ``start_lane`` (the lane SUMO inserts it on) if
        it is one of them, else the rightmost. A start lane that costs a change more is
        not taken: an agent waits for its gap at rest where SUMO's driver changes moving
        (Ingolstadt's soak: 22 such agents, 19 of them on ``315358244``, cost 24 of SUMO
        alone's 720 arrivals and put the separation p99 at 1.12 m).
        """
        for eid in edges:
            self.edge(eid)
        n = len(edges)
        allowed = [
            [lane.getIndex() for lane in self.edges[e].getLanes() if lane.allows(self.vclass)] for e in edges
        ]
        conns = [self._connections(edges[i], edges[i + 1]) for i in range(n - 1)]
        route_lanes = self._route_lanes(edges, conns)
        # best[i][lane] = (cost from arriving on `lane` of edge i to the end, choice)
        best = [dict() for _ in range(n)]
        room = [
            polyline_length(self.edges[e].getLanes()[allowed[i][0]].getShape()) for i, e in enumerate(edges)
        ]
        for lane in allowed[-1]:
            best[-1][lane] = (0, None)
        for i in range(n - 2, -1, -1):
            # From each lane, the link SUMO's vehicle on it takes; the path takes the same.
            taken = best_lanes.next_lanes(best_lanes.window(route_lanes, i))
            links = {}
            for c in conns[i]:
                leave, nxt = c.getFromLane().getIndex(), c.getToLane().getIndex()
                if taken.get(leave) == nxt and leave in allowed[i] and nxt in best[i + 1]:
                    links[leave] = c
            for arrive in allowed[i]:
                options = []
                for leave, c in links.items():
                    change = abs(leave - arrive)
                    if change * lane_change_length > room[i]:
                        continue
                    options.append((change + best[i + 1][c.getToLane().getIndex()][0], leave, c))
                if options:
                    # Of equally few changes, the earliest, as SUMO's drivers change as soon as
                    # their lane plan says. Put off to the last edge, the agents stopped to
                    # change at the back of its turning queue and blocked the lane behind them
                    # (Ingolstadt's soak: 692 of SUMO alone's 720 arrivals, 715 early). The start
                    # lane, the cheapest, never changes on the first edge: starting on the lane
                    # it would change to costs that change less.
                    cost, leave, c = min(options, key=lambda o: (o[0], o[1] == arrive))
                    best[i][arrive] = (cost, (leave, c))
        start = [lane for lane in allowed[0] if lane in best[0]]
        if not start:
            raise NetworkError(
                f"{self.path}: route {edges[0]!r} .. {edges[-1]!r} needs a lane change but no edge on the "
                f"way is {lane_change_length:.0f} m long per lane to change"
            )
        lane = min(start, key=lambda la: best[0][la][0])
        if start_lane in start and best[0][start_lane][0] == best[0][lane][0]:
            lane = start_lane  # where SUMO inserts it, if that costs no more changes
        arrive, leave, used = [], [], []
        for i in range(n):
            arrive.append(lane)
            choice = best[i][lane][1]
            if choice is None:
                leave.append(lane)
                break
            out, c = choice
            leave.append(out)
            used.append(c)
            lane = c.getToLane().getIndex()
        return arrive, leave, used

    def _route_lanes(self, edges, conns) -> list[best_lanes.EdgeLanes]:
        """The route's edges as :mod:`networks.best_lanes` reads them."""
        out = []
        for i, eid in enumerate(edges):
            lanes = self.edges[eid].getLanes()
            links = conns[i] if i < len(conns) else []
            pairs = frozenset((c.getFromLane().getIndex(), c.getToLane().getIndex()) for c in links)
            allowed = tuple(lane.allows(self.vclass) for lane in lanes)
            length = self.edges[eid].getLength()
            out.append(best_lanes.EdgeLanes(length, lanes[0].getLength(), allowed, pairs, i < len(conns)))
        return out

    def route_polyline(self, edges: list[str], lane_change_length: float = DEFAULT_LANE_CHANGE_LENGTH,
                       start_lane: int | None = None):  # fmt: skip
        """The polyline driven along ``edges`` from ``start_lane`` (:meth:`plan_lanes`):
        lanes, lane changes and internal lanes."""
        arrive, leave, conns = self.plan_lanes(edges, lane_change_length, start_lane)
        points, junction, stretches = [], [], []
        changes = 0

        def add(shape, lane_id, internal, tl="", link=-1, from_lane=""):
            shape = [tuple(p[:2]) for p in shape]
            if not shape:  # a lane change that ends where its edge does leaves nothing after it
                return
            first = len(points)
            if points and np.hypot(shape[0][0] - points[-1][0], shape[0][1] - points[-1][1]) < 1e-9:
                shape = shape[1:]  # the joint point is shared with the previous stretch
                first -= 1
            if not shape and not points:
                return
            stretches.append(Stretch(lane_id, first, len(points) + len(shape), internal, tl, link, from_lane))
            points.extend(shape)
            junction.extend([internal] * len(shape))

        for i, eid in enumerate(edges):
            lanes = self.edges[eid].getLanes()
            a, b = lanes[arrive[i]], lanes[leave[i]]
            if a.getIndex() == b.getIndex():
                add(a.getShape(), a.getID(), False)
            else:
                changes += abs(a.getIndex() - b.getIndex())
                length = polyline_length(a.getShape())
                need = lane_change_length * abs(a.getIndex() - b.getIndex())
                if length < need:
                    raise NetworkError(
                        f"{self.path}: route needs a change from lane {a.getID()!r} to {b.getID()!r} "
                        f"over {need:.0f} m, but edge {eid!r} is only {length:.1f} m long"
                    )
                lanes_crossed = abs(a.getIndex() - b.getIndex())
                comfortable = min(COMFORT_LANE_CHANGE_LENGTH * lanes_crossed, LANE_CHANGE_SHARE * length)
                step = 1 if b.getIndex() > a.getIndex() else -1
                crossed = [lanes[k] for k in range(a.getIndex(), b.getIndex() + step, step)]
                first, middles, last = lane_change([ln.getShape() for ln in crossed], max(need, comfortable))
                add(first, a.getID(), False)
                for left, entered, middle in zip(crossed, crossed[1:], middles):
                    add(middle, entered.getID(), False, from_lane=left.getID())
                add(last, b.getID(), False)
            if i < len(conns):
                c = conns[i]
                via = c.getViaLaneID()
                tl, link = c.getTLSID() or "", c.getTLLinkIndex()
                while via:
                    vlane = self.net.getLane(via)
                    add(vlane.getShape(), via, True, tl, link)
                    onward = [
                        o for o in vlane.getOutgoing() if o.getToLane().getID() == c.getToLane().getID()
                    ]
                    via = onward[0].getViaLaneID() if onward else ""
        pts = np.asarray(points, dtype=float)
        return RoutePolyline(list(edges), pts, np.asarray(junction, dtype=bool), stretches, changes)


def polyline_length(shape) -> float:
    pts = np.asarray(shape, dtype=float)[:, :2]
    return float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0


def resample(shape, stations):
    """Points at arc-length ``stations`` along a polyline (clamped to its ends)."""
    pts = np.asarray(shape, dtype=float)[:, :2]
    seg = np.hypot(*np.diff(pts, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    stations = np.clip(stations, 0.0, cum[-1])
    return np.column_stack([np.interp(stations, cum, pts[:, 0]), np.interp(stations, cum, pts[:, 1])])


def blend_weight(u):
    """The smooth weight ``(1 - cos(pi*u))/2`` of a lane change at share ``u`` of it: 0 to 1,
    tangent at both ends."""
    return 0.5 * (1.0 - np.cos(np.pi * np.asarray(u, float)))


def lane_change(shapes, length, samples_per_m: float = 1.0):
    """Split a change across the lanes ``shapes`` (the lane left, each lane crossed, the
    lane entered) over ``length`` metres, starting :data:`LANE_CHANGE_START` of the way
    along the edge, into the polyline before it, one S-curve per lane crossed, and the
    polyline after it.

    SUMO changes one lane per manoeuvre, so a change across two lanes is two S-curves in
    a row, each its own stretch: an agent waits before each until SUMO's vehicle has
    begun it (a single S-curve across both would leave the vehicle a lane short when the
    second lane has no gap). Over each S-curve the vehicle blends from one lane to the
    next with the smooth weight ``(1 - cos(pi*u))/2`` (tangent at both ends).
    """
    pts = [np.asarray(shape, dtype=float)[:, :2] for shape in shapes]
    cums = [np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))]) for p in pts]
    scales = [c[-1] / max(cums[0][-1], 1e-9) for c in cums]  # station on the first lane -> on each
    start = min(LANE_CHANGE_START * cums[0][-1], cums[0][-1] - length)
    piece = length / (len(shapes) - 1)
    middles = []
    for k in range(len(shapes) - 1):
        a = start + k * piece
        stations = np.linspace(a, a + piece, max(8, int(piece * samples_per_m) + 1))
        weight = blend_weight((stations - a) / piece)
        left = resample(shapes[k], stations * scales[k])
        entered = resample(shapes[k + 1], stations * scales[k + 1])
        middles.append([*((1 - weight)[:, None] * left + weight[:, None] * entered)])
    first = [*pts[0][cums[0] < start - 1e-6]]
    last = [*pts[-1][cums[-1] / max(scales[-1], 1e-9) > start + length + 1e-6]]
    return first, middles, last
