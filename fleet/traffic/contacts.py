"""Contacts between vehicles in a coupled run, counted as events: body-overlap episodes,
SUMO's own collisions, and how far each agent's body is from its SUMO vehicle.

An episode starts when two bodies first overlap and ends when they part; it counts once,
however many steps it lasts (issue 21 item 4). SUMO's collisions are counted the same
way, as distinct pairs and episodes.
"""

from __future__ import annotations

import json
import math

import numpy as np

from fleet.jit import kernel
from fleet.traffic.bodies import centres, overlap_depths, overlapping_pairs, pair_names

#: The columns of a run's overlap records (``runs/<id>.overlaps.parquet``): when the episode
#: began [s, SUMO's clock], both vehicles and which are agents, their lanes (``:``-prefixed:
#: a junction's internal lane), its deepest penetration [m], how long it lasted [s] (to the
#: window's end, if it had not ended) and the vehicles' relative speed when it began [m/s].
OVERLAP_FIELDS = (
    "time_s", "vehicle_a", "vehicle_b", "a_is_agent", "b_is_agent", "lane_a", "lane_b", "junction",
    "depth_m", "duration_s", "relative_speed_mps",
)  # fmt: skip

#: Bin edges [m] of the agent-to-vehicle separation (front bumpers), 1 cm to 1 km.
SEPARATION_BINS = np.geomspace(0.01, 1000.0, 101)
#: Issue 21's bound on the separation's 99th percentile [m]; the agent-steps beyond it are
#: counted by lane (:class:`Separation`). One of :data:`SEPARATION_BINS`' edges.
SEPARATION_BOUND_M = 1.0
#: The lanes with the most agent-steps beyond the bound that a run's totals name.
SEPARATION_LANES_NAMED = 10


class SumoCollisions:
    """SUMO's own collisions as events: ``simulation.getCollisions()`` reports a lasting
    contact every step it lasts, so a pair's episode starts when it first appears and ends
    when a step no longer reports it; ``episodes`` counts episodes, ``pairs`` the distinct
    pairs, ``steps`` the pair-steps SUMO reported."""

    def __init__(self):
        self.now: set = set()
        self.pairs: set = set()
        self.episodes = self.steps = 0

    def add(self, collisions) -> None:
        now = {tuple(sorted((c.collider, c.victim))) for c in collisions}
        self.episodes += len(now - self.now)
        self.pairs |= now
        self.steps += len(now)
        self.now = now


class Separation:
    """How far each agent's front bumper is from its SUMO vehicle's, over a run: the
    distance, and its parts along and across the agent's heading (the distance feedback
    closes the first; the second is where the path leaves its lane by more than the lane's room
    for SUMO's vehicle to follow it, :mod:`fleet.traffic.sideways`), each binned
    (:data:`SEPARATION_BINS`), with the largest distance, and the lanes (the agent's front's,
    indices into ``lane_names``) of the agent-steps beyond :data:`SEPARATION_BOUND_M`."""

    def __init__(self, lane_names=()):
        size = SEPARATION_BINS.size + 1
        self.counts, self.along, self.across = (np.zeros(size, np.int64) for _ in range(3))
        self.largest = 0.0
        self.lane_names = list(lane_names)
        self.beyond_by_lane = np.zeros(len(self.lane_names), np.int64)

    def add(self, dx, dy, heading) -> np.ndarray:
        """This step's offsets of the vehicles' fronts from the agents' [m] and the agents'
        headings [rad] (NaN offsets: not measured); returns which are beyond the bound,
        for :meth:`add_lanes`."""
        dx, dy, heading = (np.ascontiguousarray(a, float) for a in (dx, dy, heading))
        beyond = np.zeros(dx.size, np.bool_)
        largest = _bin_separations(dx, dy, heading, SEPARATION_BINS, SEPARATION_BOUND_M,
                                   self.counts, self.along, self.across, beyond)  # fmt: skip
        self.largest = max(self.largest, largest)
        return beyond

    def add_lanes(self, lanes) -> None:
        """The lanes (indices into ``lane_names``) of this step's agent-steps beyond the bound."""
        np.add.at(self.beyond_by_lane, lanes, 1)

    def quantiles(self) -> dict:
        """p50 and p99 of the distance and p99 of its parts (the upper edge of their bin),
        the largest distance, the share of agent-steps beyond the bound and the lanes with
        the most of them (JSON: lane to agent-steps)."""
        out = {"separation_max_m": float(self.largest)}
        for q in (50, 99):
            out[f"separation_p{q}_m"] = _upper_edge(self.counts, q)
        out["separation_along_p99_m"] = _upper_edge(self.along, 99)
        out["separation_across_p99_m"] = _upper_edge(self.across, 99)
        total = int(self.counts.sum())
        beyond = int(self.counts[np.searchsorted(SEPARATION_BINS, SEPARATION_BOUND_M) + 1 :].sum())
        out["separation_beyond_share"] = beyond / total if total else float("nan")
        worst = np.argsort(-self.beyond_by_lane, kind="stable")[:SEPARATION_LANES_NAMED]
        named = {self.lane_names[k]: int(self.beyond_by_lane[k]) for k in worst if self.beyond_by_lane[k]}
        out["separation_beyond_lanes"] = json.dumps(named)
        return out


def _upper_edge(counts, q: float) -> float:
    """The upper edge [m] of the bin that holds a histogram's ``q``-th percentile."""
    total = counts.sum()
    if total == 0:
        return float("nan")
    k = int(np.searchsorted(np.cumsum(counts), q / 100 * total))
    return float(SEPARATION_BINS[min(k, SEPARATION_BINS.size - 1)])


@kernel
def _bin_separations(dx, dy, heading, edges, bound, counts, along, across, beyond):
    """One pass of :meth:`Separation.add`: each finite offset's distance and its parts
    along and across the heading into their bins (``np.searchsorted``'s left side, as the
    edges are read), ``beyond`` where the distance exceeds ``bound``; the largest."""
    largest = 0.0
    for i in range(dx.size):
        if not (math.isfinite(dx[i]) and math.isfinite(dy[i])):
            continue
        gap = math.hypot(dx[i], dy[i])
        c, s = math.cos(heading[i]), math.sin(heading[i])
        counts[np.searchsorted(edges, gap)] += 1
        along[np.searchsorted(edges, abs(dx[i] * c + dy[i] * s))] += 1
        across[np.searchsorted(edges, abs(dy[i] * c - dx[i] * s))] += 1
        beyond[i] = gap > bound
        largest = max(largest, gap)
    return largest


class OverlapEpisodes:
    """Body-overlap episodes between vehicles, step by step. ``agent_index`` maps an
    agent's vehicle id to its index; ``records`` holds every episode's record
    (:data:`OVERLAP_FIELDS`) in the order they began, ``events`` counts them and
    ``agent_events`` counts each agent's."""

    def __init__(self, agent_index: dict, dt: float):
        self.agent_index, self.dt = agent_index, dt
        self.now: dict[tuple[str, str], dict] = {}  # the pairs overlapping now: their episode
        self.records: list[dict] = []
        self.events = 0
        self.agent_events = np.zeros(len(agent_index), np.int64)

    def add(self, time_s: float, names, fx, fy, heading, length, width, speed, lane_of) -> None:
        """This step's bodies (front bumpers ``fx``, ``fy`` [m], as SUMO places vehicles):
        a pair that overlaps now and did not before opens an episode, whose record keeps
        its deepest penetration; ``lane_of(id)`` is a vehicle's lane (``""`` if gone)."""
        cx, cy = centres(fx, fy, heading, length)
        i, j = overlapping_pairs(cx, cy, heading, length, width)
        self.add_pairs(time_s, names, cx, cy, heading, length, width, speed, i, j, lane_of)

    def add_pairs(self, time_s: float, names, cx, cy, heading, length, width, speed, i, j, lane_of) -> None:
        """:meth:`add` of bodies by their centres ``cx``, ``cy`` [m] whose overlapping pairs
        ``(i, j)`` are found (:func:`~fleet.traffic.bodies.overlapping_pairs`); ``names``
        may be a callable that gives them (made only when a pair overlaps now or did)."""
        if not i.size and not self.now:  # nothing overlaps, nor did
            return
        names = names() if callable(names) else names
        depth = overlap_depths(cx, cy, heading, length, width, i, j)
        vx, vy = speed * np.cos(heading), speed * np.sin(heading)
        relative = np.hypot(vx[i] - vx[j], vy[i] - vy[j])
        now = {}
        for pair, d, dv in zip(pair_names(names, i, j), depth.tolist(), relative.tolist()):
            episode = self.now.get(pair) or self._open(pair, time_s, dv, lane_of)
            episode["depth_m"] = max(episode["depth_m"], d)
            episode["duration_s"] = time_s - episode["time_s"] + self.dt
            now[pair] = episode
        self.now = now

    def _open(self, pair, time_s: float, relative_speed: float, lane_of) -> dict:
        """A new episode's record: both vehicles, which are agents, their lanes."""
        agents = [vid in self.agent_index for vid in pair]
        lanes = [lane_of(vid) for vid in pair]
        record = dict(
            time_s=time_s, vehicle_a=pair[0], vehicle_b=pair[1], a_is_agent=agents[0], b_is_agent=agents[1],
            lane_a=lanes[0], lane_b=lanes[1], junction=any(lane.startswith(":") for lane in lanes),
            depth_m=0.0, duration_s=self.dt, relative_speed_mps=relative_speed,
        )  # fmt: skip
        self.records.append(record)
        self.events += 1
        for vid in pair:
            k = self.agent_index.get(vid)
            if k is not None:
                self.agent_events[k] += 1
        return record
