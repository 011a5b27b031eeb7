"""Each fitted route's stretches as SUMO lanes: which lane a stretch follows, and where on
that lane (and along SUMO's route) a path station is.

SUMO knows a vehicle by its lane, its position on the lane and its distance along its
route; the agent knows a path station. :class:`RouteLanes` maps between them for all
agents at once, from each stretch's samples of (station, lane position) that the fitter
recorded (:class:`fleet.fleet.RouteGeometry`). The stretches are numbered as the
fleet numbers them (:attr:`fleet.fleet.Fleet.stretch_first`).
"""

from __future__ import annotations

import numpy as np

from fleet.fleet import RouteGeometry
from fleet.jit import argument, inline, kernel, np_max, np_min

#: Stretch index scale in the key ``stretch*_STRETCH_KEY + station`` of the lane maps [m].
_STRETCH_KEY = 1e7


def edge_and_index(lane: str) -> tuple[str, int]:
    """A SUMO lane id ``<edge>_<index>`` as its edge and its index on the edge (SUMO's
    ``laneIndex``)."""
    edge, index = lane.rsplit("_", 1)
    return edge, int(index)


def lanes_left_from(lanes) -> dict[str, int]:
    """The lane index a sequence of lanes leaves each normal edge from (its last lane
    there; a junction's internal lanes are left out)."""
    return dict(edge_and_index(lane) for lane in lanes if not lane.startswith(":"))


class RouteLanes:
    """The SUMO lanes of every stretch of ``routes``, their stretches numbered from
    ``stretch_first`` (each route's first stretch, as the fleet numbers them).

    ``stretch_lane`` is each stretch's lane (an index into ``lane_names``),
    ``stretch_second_lane`` the lane a lane change also occupies (-1 if none), and
    ``lane_number`` each lane's index on its edge (SUMO's ``laneIndex``).
    """

    def __init__(self, routes: list[RouteGeometry], stretch_first: np.ndarray):
        self.stretch_first = np.asarray(stretch_first, dtype=np.int64)
        lanes = sorted({lane for r in routes for lane in (*r.lane, *r.from_lane) if lane})
        ids = {lane: i for i, lane in enumerate(lanes)}
        own, second = [], []
        for r in routes:
            own.extend(ids[lane] for lane in r.lane)
            second.extend(ids[lane] if lane else -1 for lane in (r.from_lane or [""] * len(r.lane)))
        self.lane_names = lanes
        self.stretch_lane = np.asarray(own, dtype=np.int64)
        self.stretch_second_lane = np.asarray(second, dtype=np.int64)
        # A stretch on a plain lane: not a junction's internal lane, not a lane change.
        internal = np.array([lane.startswith(":") for lane in lanes] or [False], dtype=bool)
        self.stretch_plain = ~internal[self.stretch_lane] & (self.stretch_second_lane < 0)
        # Each lane's index on its edge (SUMO's laneIndex), from its id ``<edge>_<index>``.
        self.lane_number = np.array([edge_and_index(lane)[1] for lane in lanes], dtype=np.int64)
        self._pack_lane_maps(routes)

    def _pack_lane_maps(self, routes: list[RouteGeometry]) -> None:
        """Every stretch's samples of (path station, lane position), keyed by stretch, so
        that :meth:`lane_position` interpolates for all agents at once."""
        keys, values, edges = [], [], []
        k = 0
        for r in routes:
            maps = r.lane_maps or [()] * len(r.lane)
            edges.extend(edge_and_index(lane)[0] for lane in r.lane)
            for j, pair in enumerate(maps):
                if pair:
                    stations, positions = pair
                else:  # no samples: the lane position runs with the station
                    stations, positions = np.array([r.stretch_start[j]]), np.array([r.lane_offset[j]])
                keys.append(k * _STRETCH_KEY + np.asarray(stations, float))
                values.append(np.asarray(positions, float))
                k += 1
        # The lane maps' samples, all stretches' in one sorted array: stretch * key + station,
        # and the lane position at each.
        self.map_key = np.concatenate(keys) if keys else np.zeros(0)
        self.map_pos = np.concatenate(values) if values else np.zeros(0)
        # SUMO's distance along each route where each stretch starts: the lane advance of
        # the stretches before it, summed per route. Along one edge the advance runs in
        # lane positions, which its lanes share: SUMO's vehicle keeps its lane position
        # through a lane change and its odometer counts each edge at its length, so a
        # change between lanes whose shapes differ in length (a curved edge) jumps the
        # route distance by what their positions differ there, instead of adding it to
        # every metre after (Ingolstadt's lane 4 of ``137133006#0``: 1.1 m for the rest of
        # each trip that changed onto it, which the feedback held as a gap).
        first = np.searchsorted(self.map_key, np.arange(k) * _STRETCH_KEY)
        last = np.searchsorted(self.map_key, (np.arange(k) + 1) * _STRETCH_KEY) - 1
        self.stretch_lane_start = self.map_pos[first] if k else np.zeros(0)
        advance = self.map_pos[last] - self.map_pos[first] if k else np.zeros(0)
        route_of = np.searchsorted(self.stretch_first, np.arange(k), side="right") - 1
        same_edge = (route_of[1:] == route_of[:-1]) & (np.array(edges[1:]) == np.array(edges[:-1]))
        advance[:-1][same_edge] = (self.stretch_lane_start[1:] - self.stretch_lane_start[:-1])[same_edge]
        cum = np.concatenate([[0.0], np.cumsum(advance)])
        self.stretch_distance = cum[:-1] - cum[self.stretch_first[route_of]]

    def start_lane(self, route: int) -> int:
        """The index of the SUMO lane a route's path starts on, within its edge."""
        return int(self.lane_number[self.stretch_lane[self.stretch_first[route]]])

    def lane_of(self, k) -> list[str]:
        """The SUMO lane id of each stretch ``k``."""
        return [self.lane_names[i] for i in self.stretch_lane[np.asarray(k)].tolist()]

    def route_distance(self, k, s) -> np.ndarray:
        """SUMO's distance along the route [m] to path station ``s`` on stretch ``k``."""
        return self.stretch_distance[k] + self.lane_position(k, s) - self.stretch_lane_start[k]

    def station_at(self, k, lane_pos) -> np.ndarray:
        """The path station [m] of SUMO lane position ``lane_pos`` [m] on stretch ``k``: the
        inverse of :meth:`lane_position` over the stretch's samples, one metre per metre past
        them."""
        first = np.searchsorted(self.map_key, k * _STRETCH_KEY)
        last = np.searchsorted(self.map_key, (k + 1) * _STRETCH_KEY) - 1
        s0, s1 = self.map_key[first] - k * _STRETCH_KEY, self.map_key[last] - k * _STRETCH_KEY
        p0, p1 = self.map_pos[first], self.map_pos[last]
        inside = s0 + (lane_pos - p0) * (s1 - s0) / np.maximum(p1 - p0, 1e-9)
        return np.where(lane_pos <= p1, inside, s1 + (lane_pos - p1))

    def lane_position(self, k, s, on_lane: bool = False) -> np.ndarray:
        """The SUMO lane position [m] of path station ``s`` on stretch ``k``: interpolated
        from the stretch's samples, continued past the last one at one metre per metre (a
        route distance runs on), or with ``on_lane`` held within the stretch's samples (a
        position SUMO would report on that lane). One compiled pass (:func:`_lane_positions`;
        :meth:`lane_position_plain` is its reference)."""
        k = np.asarray(k, dtype=np.int64)
        out = np.empty(k.shape)
        stations = argument(np.broadcast_to(s, k.shape).reshape(-1), k.size)
        _lane_positions(argument(k.reshape(-1), k.size, np.int64), stations, self.map_key, self.map_pos,
                        on_lane, out.reshape(-1))  # fmt: skip
        return out

    def lane_position_plain(self, k, s, on_lane: bool = False) -> np.ndarray:
        """:meth:`lane_position` in numpy, the reference it is tested against."""
        key = k * _STRETCH_KEY + s
        hi = np.clip(np.searchsorted(self.map_key, key, side="right"), 1, self.map_key.size - 1)
        lo = hi - 1
        same = (self.map_key[lo] // _STRETCH_KEY == k) & (self.map_key[hi] // _STRETCH_KEY == k)
        span = np.where(same, self.map_key[hi] - self.map_key[lo], 1.0)
        u = np.where(same, np.clip((key - self.map_key[lo]) / span, 0.0, 1.0), 0.0)
        pos = self.map_pos[lo] + u * (self.map_pos[hi] - self.map_pos[lo])
        # Before the first sample of the stretch or past its last: run with the station.
        first = np.searchsorted(self.map_key, k * _STRETCH_KEY)
        start_key = self.map_key[first]
        before = key < start_key
        pos = np.where(before, self.map_pos[first] + (key - start_key), pos)
        last = np.searchsorted(self.map_key, (k + 1) * _STRETCH_KEY) - 1
        after = key > self.map_key[last]
        pos = np.where(after, self.map_pos[last] + (key - self.map_key[last]), pos)
        return np.clip(pos, self.map_pos[first], self.map_pos[last]) if on_lane else pos


@inline
def lane_position_one(k, s, keys, positions, on_lane):
    """:meth:`RouteLanes.lane_position_plain` of station ``s`` on stretch ``k``, for kernels."""
    key = k * _STRETCH_KEY + s
    hi = min(max(np.searchsorted(keys, key, side="right"), 1), keys.size - 1)
    lo = hi - 1
    u = 0.0
    if keys[lo] // _STRETCH_KEY == k and keys[hi] // _STRETCH_KEY == k:
        u = np_min(np_max((key - keys[lo]) / (keys[hi] - keys[lo]), 0.0), 1.0)
    pos = positions[lo] + u * (positions[hi] - positions[lo])
    first = np.searchsorted(keys, k * _STRETCH_KEY)
    last = np.searchsorted(keys, (k + 1) * _STRETCH_KEY) - 1
    if key < keys[first]:  # before the stretch's first sample or past its last: with the station
        pos = positions[first] + (key - keys[first])
    if key > keys[last]:
        pos = positions[last] + (key - keys[last])
    return np_min(np_max(pos, positions[first]), positions[last]) if on_lane else pos


@kernel
def _lane_positions(k, s, keys, positions, on_lane, out):
    """:func:`lane_position_one` per agent: on stretch ``k[i]``, station ``s[i]``."""
    for i in range(k.size):
        out[i] = lane_position_one(k[i], s[i], keys, positions, on_lane)
