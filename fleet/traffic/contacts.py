"""Contacts between vehicles in a coupled run, counted as events: body-overlap episodes,
SUMO's own collisions, and how far each agent's body is from its SUMO vehicle.

An episode starts when two bodies first overlap and ends when they part; it counts once,
however many steps it lasts (issue 21 item 4). SUMO's collisions are counted the same
way, as distinct pairs and episodes.
"""

from __future__ import annotations

import numpy as np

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
    """How far each agent's front bumper is from its SUMO vehicle's, binned over a run
    (:data:`SEPARATION_BINS`), with the largest."""

    def __init__(self):
        self.counts = np.zeros(SEPARATION_BINS.size + 1, np.int64)
        self.largest = 0.0

    def add(self, gap) -> None:
        gap = np.asarray(gap, float)
        gap = gap[np.isfinite(gap)]
        if gap.size:
            self.counts += np.bincount(np.searchsorted(SEPARATION_BINS, gap), minlength=self.counts.size)
            self.largest = max(self.largest, float(gap.max()))

    def quantiles(self) -> dict:
        """p50 and p99 (the upper edge of their bin) and the max of the separations [m]."""
        total = self.counts.sum()
        out = {"separation_max_m": float(self.largest)}
        for q in (50, 99):
            if total == 0:
                out[f"separation_p{q}_m"] = float("nan")
                continue
            k = int(np.searchsorted(np.cumsum(self.counts), q / 100 * total))
            out[f"separation_p{q}_m"] = float(SEPARATION_BINS[min(k, SEPARATION_BINS.size - 1)])
        return out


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
        if not i.size and not self.now:  # nothing overlaps, nor did
            return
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
