"""Which link SUMO's vehicle takes from a lane to the next edge of its route.

Where a lane has links to two lanes of the next edge, SUMO's vehicle takes the one its
strategic lane plan prefers (``MSVehicle::updateBestLanes``, SUMO 1.2x): looking ahead a
window of edges, each lane gets the distance it can be driven without a change
(``length``) and the changes it then needs (``offset``); from its lane the vehicle takes
the link to the next lane with the longest length, then the fewest changes, then the
rightmost. A path that takes another link leaves the agent a lane from its vehicle after
the junction (in Ingolstadt, 3.2 m and an overlap with every car it passed). This module
restates that rule on plain data; tests check it against SUMO driving the routes itself.
Left out: stops, changes a lane forbids, link priorities (ties then go rightmost).
"""

from __future__ import annotations

from dataclasses import dataclass

#: SUMO looks ahead at least this many edges, and on until this far [m] ...
SEEN_EDGES, SEEN_LENGTH = 4, 3000.0
#: ... but past this many edges, only as far as a passenger car's braking look-ahead [m]:
#: its lane, plus a headway at SUMO's default car's top speed, its brake gap from there and
#: its minGap (``maxBrakeDist``; top speed 55.56 m/s, decel 4.5 m/s^2, tau 1 s, minGap 2.5 m:
#: 456.6 m). The brake gap is the ballistic update's, ``v (tau + v / 2b)``, which pathfleet's
#: SUMO runs use (:class:`fleet.traffic.sumo.SumoRun`) at any step; Euler's is shorter (429 m at
#: 1 s). With 400 m the window ended an edge short where SUMO's reached a lane drop: SUMO took
#: Ingolstadt's ``:gneJ136_0_1`` for the lane it needed 450 m on, the path the other link.
_TOP_SPEED, _DECEL, _TAU, _MIN_GAP = 55.56, 4.5, 1.0, 2.5
FAR_EDGES = 8
CAR_BRAKE_LOOKAHEAD = _TAU * _TOP_SPEED + _TOP_SPEED * (_TAU + _TOP_SPEED / (2 * _DECEL)) + _MIN_GAP


@dataclass
class _Lane:
    length: float
    continues: bool
    offset: int = 0
    next: int | None = None


@dataclass(frozen=True)
class EdgeLanes:
    """One route edge as the rule needs it: its length, the length of its first lane (what
    SUMO adds up for its look-ahead), which of its lanes the vehicle may use, and the
    links to the next route edge as ``(from lane index, to lane index)``."""

    length: float
    first_lane_length: float
    allowed: tuple[bool, ...]
    links: frozenset = frozenset()
    continues: bool = True  # the route goes on past this edge


def window(edges: list[EdgeLanes], start: int) -> list[EdgeLanes]:
    """The route edges SUMO's vehicle on ``edges[start]`` weighs."""
    seen, seen_length, end = 0, 0.0, start
    reach = edges[start].first_lane_length + CAR_BRAKE_LOOKAHEAD
    while True:
        seen += 1
        seen_length += edges[end].first_lane_length
        end += 1
        near = seen <= SEEN_EDGES or seen_length < max(reach, SEEN_LENGTH)
        far = seen <= FAR_EDGES or seen_length < max(reach, 200.0)
        if not (near and far) or end == len(edges):
            return edges[start:end]


def next_lanes(edges: list[EdgeLanes]) -> dict[int, int]:
    """For each lane of ``edges[0]`` that goes on, the lane of ``edges[1]`` SUMO's vehicle
    on it drives onto (``edges``: a :func:`window`)."""
    plan = [[_Lane(e.length if ok else 0.0, _goes_on(e, j)) for j, ok in enumerate(e.allowed)] for e in edges]
    last = plan[-1]
    best = max(q.length for q in last)
    ties = [j for j, q in enumerate(last) if q.length == best]
    _offsets(last, ties[0], ties[-1])
    for k in range(len(plan) - 2, -1, -1):
        _back(plan[k], plan[k + 1], edges[k], edges[k + 1])
    return {j: q.next for j, q in enumerate(plan[0]) if q.next is not None}


def _goes_on(edge: EdgeLanes, j: int) -> bool:
    return not edge.continues or any(a == j for a, _ in edge.links)


def _offsets(lanes: list[_Lane], lo: int, hi: int) -> None:
    """Each lane worse than the best ones (``lo`` .. ``hi``) gets the changes to the nearer."""
    best = lanes[lo]
    for j, q in enumerate(lanes):
        if q.length < best.length or (q.length == best.length and abs(q.offset) > abs(best.offset)):
            q.offset = lo - j if abs(lo - j) < abs(hi - j) else hi - j
        else:
            q.offset = 0


def _better(b: _Lane | None, m: _Lane) -> bool:
    return b is None or b.length < m.length or (b.length == m.length and abs(b.offset) > abs(m.offset))


def _back(lanes: list[_Lane], ahead: list[_Lane], edge: EdgeLanes, nxt: EdgeLanes) -> None:
    """One step of the backward pass: each lane's length and link from the next edge's."""
    reached = {m for _, m in edge.links}
    connected = max((ahead[m].length for m in reached), default=-1.0)
    longest = max(q.length for q in ahead)
    lo = hi = 0
    if connected <= 0:  # nothing ahead is worth anything: the least changes
        pairs = [(abs(ahead[m].offset), j, m) for j, m in sorted(edge.links) if lanes[j].continues]
        if pairs:
            _, lo, m = min(pairs)
            hi = lo
            lanes[lo].length += ahead[m].length
            lanes[lo].next = m
    else:
        for j, q in enumerate(lanes):
            b = None
            if q.continues:
                for m in sorted(m for a, m in edge.links if a == j and nxt.allowed[m]):
                    if _better(None if b is None else ahead[b], ahead[m]):
                        b = m
                if b is not None:
                    as_good = ahead[b].length == connected and abs(ahead[b].offset) < 2
                    q.length += longest if as_good else ahead[b].length
                    q.offset = ahead[b].offset
            if b is not None and (ahead[b].continues or ahead[b].length > 0):
                q.next = b
            else:
                q.continues = False
            top = lanes[lo]
            if top.length < q.length or (top.length == q.length and abs(top.offset) > abs(q.offset)):
                lo = hi = j
            elif top.length == q.length and abs(top.offset) == abs(q.offset):
                hi = j
    _offsets(lanes, lo, hi)
