"""Many agents on a road network, stepped together: departures, gaps, signals, metrics.

A :class:`Fleet` wraps one :class:`~fleet.agent.AgentBatch` (the thesis follower for
every agent) with what traffic adds, all as array code over the agent axis:

* **Departures** are staggered; an agent enters when its time has come and its start
  lane is clear. Arrived agents leave the road.
* **Gaps.** Leaders are found per lane by sorting agents on ``(lane, position)``,
  not by an all-pairs search, looking up to :data:`LOOKAHEAD_STRETCHES` lanes ahead
  along each route. A leader caps the follower's speed at the Gipps safe speed,
  ``-a*dt + sqrt((a*dt)^2 + 2*a*(gap - min_gap + v_L^2/(2*a_L)))``, so that the follower
  can always stop behind it, even if it brakes fully.
* **Signals.** The network's static ``tlLogic`` programs; an agent stops at the stop
  line of a red or yellow link it can still stop for.
* **Collisions** are counted: overlaps with the leader on a lane every step, and any
  two agents closer than a vehicle width (a sorted cell grid, :mod:`fleet.proximity`) every second.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from fleet.agent import AgentBatch, AgentParams, AgentState, Controller
from fleet.path import PackedPaths
from fleet.proximity import has_neighbour
from fleet.sensors import SensorModel

#: Lanes ahead of the current one searched for a leader.
LOOKAHEAD_STRETCHES = 4
#: Standstill gap kept to a leader or a stop line [m] (SUMO's default minGap).
DEFAULT_MIN_GAP = 2.5
#: Lane index scale in the combined sort key ``lane*LANE_KEY + position`` [m].
LANE_KEY = 1e7
#: A passenger car in town traffic, for :meth:`AgentParams.broadcast`: 50 km/h, 3 m/s^2
#: either way, gains for its 1,500 kg, and a 0.5 m error bound (the fleet benchmark's).
CITY_CAR = dict(
    vmax=13.9,
    amaxlat=3.0,
    amaxlon=3.0,
    k_path=3000.0,
    k_heading=4500.0,
    mass=1500.0,
    vehicle_preset="passenger",
    error_bound=0.5,
)
#: A lane change waits unless its target lane is clear this far behind the entry [m].
LANE_CHANGE_CLEAR_BEHIND = 35.0
#: No agent may be this close to a start position when an agent departs there [m].
INSERTION_RADIUS = 15.0
#: How often all agents are checked for cross-lane collisions [s].
COLLISION_CHECK_PERIOD = 1.0


@dataclass
class RouteGeometry:
    """What the fleet needs of a fitted route: its path and which lane each stretch follows.

    ``stretch_start`` [m] are path stations where stretches start; ``lane`` the SUMO
    lane id of each; ``lane_offset`` [m] the lane position at each stretch start;
    ``tl``/``link`` the signal of internal-lane stretches (``""``/``-1`` if none).
    """

    path: object
    stretch_start: np.ndarray
    lane: list[str]
    lane_offset: np.ndarray
    tl: list[str]
    link: np.ndarray
    from_lane: list[str] = field(default_factory=list)

    @classmethod
    def from_route(cls, route, net) -> RouteGeometry:
        """From a :class:`networks.routes.FittedRoute` on ``net`` (a ``RoadNetwork``)."""
        offsets = []
        for st in route.stretches:
            lane = net.net.getLane(st.lane)
            x, y = route.path.position(st.start)
            pos, _ = lane.getClosestLanePosAndDist((float(x), float(y)))
            offsets.append(float(pos))
        return cls(
            route.path,
            np.array([s.start for s in route.stretches]),
            [s.lane for s in route.stretches],
            np.array(offsets),
            [s.tl for s in route.stretches],
            np.array([s.link for s in route.stretches], dtype=np.int64),
            [s.from_lane for s in route.stretches],
        )


class SignalPlan:
    """Static SUMO ``tlLogic`` programs: the state of every link at any time."""

    def __init__(self, programs: dict[str, list[tuple[float, str]]], offsets: dict[str, float] | None = None):
        self.ids = sorted(programs)
        self.index = {tl: i for i, tl in enumerate(self.ids)}
        width = max((len(state) for phases in programs.values() for _, state in phases), default=1)
        # Every program packed into arrays, so that the table at any time is a few array
        # operations: phase ends (padded with inf) and stop flags per phase and link.
        phases = max((len(programs[tl]) for tl in self.ids), default=1)
        self.ends = np.full((len(self.ids), phases), np.inf)
        self.states = np.zeros((len(self.ids), phases, width), bool)
        self.cycle = np.ones(len(self.ids))
        self.last_phase = np.zeros(len(self.ids), np.int64)
        for i, tl in enumerate(self.ids):
            durations = np.array([d for d, _ in programs[tl]], dtype=float)
            self.ends[i, : durations.size] = np.cumsum(durations)
            stop = [[ch in "ryu" for ch in state.ljust(width, "G")] for _, state in programs[tl]]
            self.states[i, : durations.size] = stop
            self.cycle[i] = float(durations.sum())
            self.last_phase[i] = durations.size - 1
        self.offset = np.array([float((offsets or {}).get(tl, 0.0)) for tl in self.ids])

    @classmethod
    def from_network(cls, net) -> SignalPlan:
        """The first program of each traffic light of a sumolib network."""
        programs, offsets = {}, {}
        for tls in net.getTrafficLights():
            progs = tls.getPrograms()
            if not progs:
                continue
            prog = progs[sorted(progs)[0]]
            programs[tls.getID()] = [(float(ph.duration), ph.state) for ph in prog.getPhases()]
            offsets[tls.getID()] = float(prog._offset) if hasattr(prog, "_offset") else 0.0
        return cls(programs, offsets)

    def stop_table(self, t: float) -> np.ndarray:
        """``(n_tl, n_links)`` bool: links that show red, yellow or red-yellow at time ``t``."""
        if not self.ids:
            return np.zeros((1, 1), dtype=bool)
        into_cycle = (t + self.offset) % self.cycle
        phase = np.minimum((self.ends <= into_cycle[:, None]).sum(axis=1), self.last_phase)
        return self.states[np.arange(len(self.ids)), phase]


@dataclass
class FleetState:
    agents: AgentState
    departed: np.ndarray
    depart_time: np.ndarray
    stretch: np.ndarray  # current global stretch per agent
    signal: np.ndarray  # next global signal index per agent
    collisions: np.ndarray
    colliding: np.ndarray
    diverged: np.ndarray  # taken off the road: its state stopped being finite
    steps: int = 0
    last_collision_check: float = -np.inf
    near: np.ndarray | None = None


@dataclass(frozen=True)
class Caps:
    """What the interactions decide for one step, per agent.

    Attributes:
        speed: the highest end-of-step speed allowed by leaders, lane changes,
            junctions and signals [m/s].
        gap: bumper gap to the leader, on the agent's lane or looked up ahead [m].
        same_lane_gap: the gap to a leader on the agent's own lane only (a negative
            one is an overlap: a collision) [m].
        leader: the leader's index, or -1.
    """

    speed: np.ndarray
    gap: np.ndarray
    same_lane_gap: np.ndarray
    leader: np.ndarray


@dataclass
class FleetResult:
    """Per-agent results (arrays over agents) and fleet totals."""

    columns: dict
    collision_events: int
    steps: int
    trace: object = None
    meta: dict = field(default_factory=dict)

    def to_pandas(self):
        import pandas as pd

        return pd.DataFrame(self.columns)


class Fleet:
    """Agents on routes of one network, stepped together.

    Args:
        routes: route geometries (identical routes are given once and shared).
        route_of_agent: route index per agent.
        params: per-agent :class:`~fleet.agent.AgentParams`.
        controller: the shared :class:`~fleet.agent.Controller`.
        depart: departure time per agent [s].
        signals: the network's :class:`SignalPlan` (or ``None`` for no signals).
        length: vehicle length per agent [m]; min_gap: standstill gap [m].
        sensors, localizer: as in :class:`~fleet.agent.AgentBatch`.
        agent_ids: noise stream ids (default ``0..N-1``).
        interactions: with ``False`` agents ignore each other and the signals: N
            independent samples of the follower, as a controller study wants.
    """

    def __init__(
        self,
        routes: list[RouteGeometry],
        route_of_agent,
        params: AgentParams,
        controller: Controller,
        depart=0.0,
        signals: SignalPlan | None = None,
        length=5.0,
        min_gap=DEFAULT_MIN_GAP,
        width=1.8,
        sensors: SensorModel | None = None,
        localizer: str | None = None,
        agent_ids=None,
        interactions: bool = True,
    ):
        self.routes = routes
        self.interactions = interactions
        self.route_of_agent = np.asarray(route_of_agent, dtype=np.int64)
        n = self.route_of_agent.size
        self.batch = AgentBatch(
            [r.path for r in routes],
            self.route_of_agent,
            params,
            controller,
            sensors=sensors,
            localizer=localizer,
            agent_ids=agent_ids,
        )
        self.params, self.controller = params, controller
        self.depart = np.broadcast_to(np.asarray(depart, float), (n,)).copy()
        self.length = np.broadcast_to(np.asarray(length, float), (n,)).copy()
        self.width = float(np.max(width))
        self.min_gap = float(min_gap)
        self.signals = signals or SignalPlan({})
        # Stretches of all routes, packed with per-route offsets (like PackedPaths).
        lanes = sorted({lane for r in routes for lane in (*r.lane, *r.from_lane) if lane})
        self.lane_ids = {lane: i for i, lane in enumerate(lanes)}
        first, starts, lane_idx, lane_off, tl_idx, link, second = [], [], [], [], [], [], []
        for r in routes:
            first.append(len(starts))
            from_lanes = r.from_lane or [""] * len(r.lane)
            second.extend(self.lane_ids[lane] if lane else -1 for lane in from_lanes)
            starts.extend(r.stretch_start)
            lane_idx.extend(self.lane_ids[lane] for lane in r.lane)
            lane_off.extend(r.lane_offset)
            tl_idx.extend(self.signals.index.get(tl, -1) for tl in r.tl)
            link.extend(r.link)
        self.stretch_first = np.asarray(first, dtype=np.int64)
        self.stretch_last = np.append(self.stretch_first[1:], len(starts)) - 1
        self.stretch_start = np.asarray(starts, float)
        ends = np.append(self.stretch_start[1:], 0.0)
        path_len = np.array([r.path.length for r in routes])
        ends[self.stretch_last] = path_len
        self.stretch_end = ends
        self.stretch_lane = np.asarray(lane_idx, dtype=np.int64)
        self.stretch_offset = np.asarray(lane_off, float)
        self.stretch_tl = np.asarray(tl_idx, dtype=np.int64)
        self.stretch_link = np.asarray(link, dtype=np.int64)
        self.stretch_second_lane = np.asarray(second, dtype=np.int64)  # lane also occupied, or -1
        edges = sorted({lane.rsplit("_", 1)[0] for lane in lanes})
        self.lane_edge = np.array([edges.index(lane.rsplit("_", 1)[0]) for lane in lanes], dtype=np.int64)
        # Junctions: each internal-lane stretch belongs to the junction in its lane id
        # (":<junction>_<link>_<lane>") and is approached from the lane before it.
        junctions = sorted({junction_of(lane) for r in routes for lane in r.lane if lane.startswith(":")})
        self.junction_ids = {j: i for i, j in enumerate(junctions)}
        j_idx, approach = [], []
        for r in routes:
            prev = -1
            for lane in r.lane:
                if lane.startswith(":"):
                    j_idx.append(self.junction_ids[junction_of(lane)])
                    approach.append(prev)
                else:
                    j_idx.append(-1)
                    approach.append(-1)
                    prev = self.lane_ids[lane]
        self.stretch_junction = np.asarray(j_idx, dtype=np.int64)
        # For a junction stretch: the first normal stretch after it (the exit lane).
        exit_stretch = np.arange(len(j_idx))
        for i in range(len(j_idx) - 2, -1, -1):
            if j_idx[i] >= 0 and i + 1 < len(j_idx):
                exit_stretch[i] = exit_stretch[i + 1]
        self.stretch_exit = exit_stretch
        self.stretch_approach = np.asarray(approach, dtype=np.int64)
        signalled = self.stretch_tl >= 0
        self.signal_stretch = np.flatnonzero(signalled)  # global signal index -> stretch

    @property
    def n(self) -> int:
        return self.route_of_agent.size

    @property
    def packed(self) -> PackedPaths:
        return self.batch.packed

    def initial_state(self, station=0.0, on_road: bool = False) -> FleetState:
        """Agents at ``station`` [m] of their routes; with ``on_road`` they are already
        driving there at t = 0 (no departure wait), as in the fleet benchmark."""
        agents = self.batch.initial_state(station=station)
        stretch = self._locate_stretch(self.stretch_first[self.route_of_agent], agents.truth.s)
        signal = np.searchsorted(self.signal_stretch, stretch)
        n = self.n
        departed = np.full(n, bool(on_road))
        depart = np.zeros(n) if on_road else self.depart
        zeros = np.zeros(n, bool)
        return FleetState(agents, departed, depart, stretch, signal, np.zeros(n, np.int64), zeros, zeros)

    def spread_stations(self, spacing: float, seed: int = 0, rounds: int = 300) -> np.ndarray:
        """Stations [m] that put each agent on its route at least ``spacing`` [m] from any
        other agent on the same lane, off junctions and lane changes, for a fleet that
        starts already on the road (``initial_state(station, on_road=True)``).

        Random sequential placement: every agent draws a station uniformly along its
        route; of two too close on a lane, one already placed keeps its place and the
        other draws again, for up to ``rounds`` rounds.
        """
        rng = np.random.default_rng(seed)
        n, route = self.n, self.route_of_agent
        room = np.maximum(np.array([r.path.length for r in self.routes])[route] - spacing, 0.0)
        station = np.zeros(n)
        placed = np.zeros(n, bool)
        for _ in range(rounds):
            todo = np.flatnonzero(~placed)
            if not todo.size:
                return station
            station[todo] = rng.uniform(0.0, 1.0, todo.size) * room[todo]
            k = self._locate_stretch(self.stretch_first[route], station)
            plain = (self.stretch_junction[k] < 0) & (self.stretch_second_lane[k] < 0)
            key = self.stretch_lane[k] * LANE_KEY + station - self.stretch_start[k] + self.stretch_offset[k]
            fresh = np.flatnonzero(~placed & plain)
            # Fresh agents too close to a placed one draw again...
            taken = np.sort(key[placed])
            at = np.searchsorted(taken, key[fresh])
            ahead = taken[np.minimum(at, taken.size - 1)] if taken.size else np.full(fresh.size, np.inf)
            behind = taken[np.maximum(at - 1, 0)] if taken.size else np.full(fresh.size, -np.inf)
            clear = (np.abs(ahead - key[fresh]) >= spacing) & (np.abs(key[fresh] - behind) >= spacing)
            fresh = fresh[clear]
            # ...and of the rest, each one too close to the one before it on the lane.
            fresh = fresh[np.argsort(key[fresh])]
            first = np.diff(key[fresh], prepend=-np.inf) >= spacing
            placed[fresh[first]] = True
        left = int(np.count_nonzero(~placed))
        if left:
            raise ValueError(
                f"spread_stations: {left} of {n} agents found no room {spacing} m from the others "
                f"after {rounds} rounds; use fewer agents, a smaller spacing or a larger network"
            )
        return station

    def _locate_stretch(self, k, s):
        last = self.stretch_last[self.route_of_agent]
        while True:
            ahead = (k < last) & (s >= self.stretch_end[k])
            if not ahead.any():
                return k
            k = k + ahead

    # -- interactions ------------------------------------------------------------------

    def _lane_keys(self, state: FleetState, on_road):
        """Agents on the road as sorted lane entries: ``(agent, lane, pos)`` arrays.

        An agent changing lanes has an entry on both lanes: it occupies both.
        """
        k = state.stretch
        s = state.agents.nav.s
        lane = self.stretch_lane[k]
        pos = s - self.stretch_start[k] + self.stretch_offset[k]
        idx = np.flatnonzero(on_road)
        second = self.stretch_second_lane[k[idx]]
        changing = second >= 0
        if changing.any():
            both = idx[changing]
            agent = np.concatenate([idx, both])
            lanes = np.concatenate([lane[idx], second[changing]])
            where = np.concatenate([pos[idx], pos[both]])
        else:
            agent, lanes, where = idx, lane[idx], pos[idx]
        # One float key, (lane, position). Not a stable sort: 6x faster, and equal keys
        # are two agents in one place, a collision whatever their order.
        order = np.argsort(lanes * LANE_KEY + where)
        return agent[order], lanes[order], where[order]

    def speed_caps(self, state: FleetState, on_road) -> Caps:
        """Each agent's safe speed behind its leader and before red stop lines [m/s]."""
        p, dt = self.params, self.controller.dt
        a = p.amaxlon
        n = self.n
        agent, lane_e, pos_e = self._lane_keys(state, on_road)
        k_now = state.stretch
        gap = np.full(n, np.inf)
        leader_v = np.zeros(n)
        leader_a = np.ones(n)
        leader = np.full(n, -1)
        same_lane_gap = gap
        v = state.agents.v
        if agent.size:
            same = (lane_e[1:] == lane_e[:-1]) & (agent[1:] != agent[:-1])
            f, ldr = agent[:-1][same], agent[1:][same]
            g = pos_e[1:][same] - pos_e[:-1][same] - self.length[ldr]
            if agent.size > np.count_nonzero(on_road):  # lane changers stand on two lanes
                # An agent on two lanes keeps the nearer leader.
                np.minimum.at(gap, f, g)
                nearer = g <= gap[f]
                f, ldr, g = f[nearer], ldr[nearer], g[nearer]
            gap[f] = g
            leader_v[f], leader_a[f] = v[ldr], a[ldr]
            leader[f] = ldr
            same_lane_gap = gap.copy()  # overlaps here are collisions; look-ahead gaps are not
            # Look ahead along the route: on each next lane, the first agent at or past
            # the point where this route enters it (a searchsorted on (lane, position)).
            key_road = lane_e * LANE_KEY + pos_e
            # Only agents with no leader on their own lane look ahead, and only they are touched.
            idx = np.flatnonzero(on_road & ~np.isfinite(gap))
            k = k_now[idx]
            dist = self.stretch_end[k] - state.agents.nav.s[idx]
            own, own2 = self.stretch_lane[k], self.stretch_second_lane[k]
            last = self.stretch_last[self.route_of_agent[idx]]
            for _ in range(LOOKAHEAD_STRETCHES):
                more = k < last
                idx, k, dist, own, own2, last = (
                    idx[more],
                    k[more] + 1,
                    dist[more],
                    own[more],
                    own2[more],
                    last[more],
                )
                if not idx.size:
                    break
                lane_k = self.stretch_lane[k]
                at = np.searchsorted(key_road, lane_k * LANE_KEY + self.stretch_offset[k])
                at_c = np.minimum(at, key_road.size - 1)
                cand = agent[at_c]
                # A lane already searched (the one the agent is on) has no new leader.
                found = (at < key_road.size) & (lane_e[at_c] == lane_k) & (lane_k != own) & (lane_k != own2)
                found &= cand != idx
                hit, c = idx[found], cand[found]
                gap[hit] = dist[found] + (pos_e[at_c][found] - self.stretch_offset[k][found]) - self.length[c]
                leader_v[hit], leader_a[hit], leader[hit] = v[c], a[c], c
                keep = ~found
                idx, k, own, own2, last = idx[keep], k[keep], own[keep], own2[keep], last[keep]
                dist = dist[keep] + self.stretch_end[k] - self.stretch_start[k]
        cap = gipps_speed(gap - self.min_gap, leader_v, leader_a, a, dt)
        if agent.size:
            cap = np.minimum(cap, self._lane_change_caps(state, on_road, agent, key_road, a, dt))
        # Signals: the stop line is the start of the signalled internal lane.
        if self.signal_stretch.size:
            sig = np.minimum(state.signal, self.signal_stretch.size - 1)
            k_sig = self.signal_stretch[sig]
            mine = (state.signal < self.signal_stretch.size) & (
                k_sig <= self.stretch_last[self.route_of_agent]
            )
            mine &= k_sig >= self.stretch_first[self.route_of_agent]
            to_line = self.stretch_start[k_sig] - state.agents.nav.s
            table = self.signals.stop_table(state.agents.t)
            red = table[
                np.maximum(self.stretch_tl[k_sig], 0),
                np.clip(self.stretch_link[k_sig], 0, table.shape[1] - 1),
            ]
            can_stop = v * v / (2 * a) <= to_line - 0.1
            stop = on_road & mine & red & can_stop
            cap = np.where(stop, np.minimum(cap, gipps_speed(to_line - 0.5, 0.0, 1.0, a, dt)), cap)
        # Room at the start of each occupied lane: where its rearmost agent's rear is.
        tail_room = np.full(len(self.lane_ids), np.inf)
        if agent.size:
            starts = np.flatnonzero(np.r_[True, lane_e[1:] != lane_e[:-1]])
            tail_room[lane_e[starts]] = pos_e[starts] - self.length[agent[starts]]
        cap = np.minimum(cap, self._junction_caps(state, on_road, a, dt, tail_room))
        return Caps(cap, gap, same_lane_gap, leader)

    def _lane_change_caps(self, state: FleetState, on_road, agent, key_road, a, dt):
        """Gap acceptance: wait at the start of a lane change until the target lane is clear
        from :data:`LANE_CHANGE_CLEAR_BEHIND` metres behind the entry to a car length ahead,
        and the agent behind the entry there could stop behind it."""
        cap = np.full(self.n, np.inf)
        k = state.stretch
        nxt = np.minimum(k + 1, self.stretch_last[self.route_of_agent])
        changing = on_road & (nxt > k) & (self.stretch_second_lane[nxt] >= 0)
        if not changing.any():
            return cap
        idx = np.flatnonzero(changing)
        target = self.stretch_lane[nxt[idx]]
        entry = target * LANE_KEY + self.stretch_offset[nxt[idx]]
        lo = np.searchsorted(key_road, entry - LANE_CHANGE_CLEAR_BEHIND)
        hi = np.searchsorted(key_road, entry + self.length[idx] + self.min_gap)
        busy = hi > lo
        to_start = self.stretch_start[nxt[idx]] - state.agents.nav.s[idx]
        v = state.agents.v[idx]
        brake = v * v / (2 * a[idx])
        # One lane change per edge at a time: none while another is under way there, and
        # of those about to start, the one with the least room to stop goes.
        edge = self.lane_edge[target]
        blending = on_road & (self.stretch_second_lane[k] >= 0)
        under_way = np.zeros(self.lane_edge.max() + 1, bool)
        under_way[self.lane_edge[self.stretch_lane[k[blending]]]] = True
        claim = to_start <= brake + v * dt + 3.0
        c = np.flatnonzero(claim)  # only those that must decide now can be held back
        busy[c] |= self._cut_in(state, agent, key_road, a, dt, idx[c], target[c], to_start[c])
        slack = np.where(claim, to_start - brake, np.inf)
        first = np.zeros(idx.size, bool)
        order = np.lexsort((idx, slack, edge))
        take = np.r_[True, edge[order][1:] != edge[order][:-1]]
        first[order[take]] = True
        busy |= under_way[edge] | ~(first & claim)
        wait = busy & (brake <= to_start - 0.1)
        cap[idx[wait]] = gipps_speed(to_start[wait] - 0.5, 0.0, 1.0, a[idx[wait]], dt)
        return cap

    def _cut_in(self, state: FleetState, agent, key_road, a, dt, idx, target, to_start):
        """Whether changing into lane ``target`` now would cut in on the agent behind the
        entry there: driving on while the changer reaches the entry (at no more than its
        planned speed there, which is low before the S-curve of a wide change), that agent
        could not stop behind it (Gipps)."""
        change = state.stretch[idx] + 1
        entry = target * LANE_KEY + self.stretch_offset[change]
        v = state.agents.v[idx]
        v_entry = np.minimum(v, self.batch.planned_speed(state.agents, idx, self.stretch_start[change]))
        behind = np.maximum(np.searchsorted(key_road, entry) - 1, 0)
        follower = agent[behind]
        has_follower = (key_road[behind] < entry) & (key_road[behind] >= target * LANE_KEY)
        v_f = state.agents.v[follower]
        reach_time = to_start / np.maximum(0.5 * (v + v_entry), 0.5)
        gap_then = (entry - self.length[idx]) - (key_road[behind] + v_f * reach_time)
        need = np.maximum(v_f * v_f / (2 * a[follower]) - v_entry * v_entry / (2 * a[idx]), 0.0)
        return has_follower & (gap_then < need + v_f * dt + self.min_gap)

    def _junction_caps(self, state: FleetState, on_road, a, dt, tail_room):
        """One approach at a time in each junction: others wait at the line.

        Occupants are agents on a junction's internal lanes; claimants are agents
        close enough to the next junction that they must decide now (their braking
        distance plus a step). The approach of the claimant with the least room to
        stop wins; agents of any other approach that can still stop, stop.
        """
        n_j = len(self.junction_ids)
        cap = np.full(self.n, np.inf)
        if n_j == 0:
            return cap
        s, v = state.agents.nav.s, state.agents.v
        k = state.stretch
        last = self.stretch_last[self.route_of_agent]
        inside = on_road & (self.stretch_junction[k] >= 0)
        nxt = np.minimum(k + 1, last)
        ahead = on_road & ~inside & (k < last) & (self.stretch_junction[nxt] >= 0)
        j_in, j_next = self.stretch_junction[k], self.stretch_junction[nxt]
        to_line = self.stretch_start[nxt] - s
        brake = v * v / (2.0 * a)
        claim = ahead & (to_line <= brake + v * dt + 3.0)
        # Occupying approaches per junction (min and max: equal when there is one).
        big = np.iinfo(np.int64).max
        occ_min = np.full(n_j, big)
        occ_max = np.full(n_j, -1)
        np.minimum.at(occ_min, j_in[inside], self.stretch_approach[k][inside])
        np.maximum.at(occ_max, j_in[inside], self.stretch_approach[k][inside])
        mine = self.stretch_approach[nxt]
        jn = np.where(ahead, j_next, 0)
        busy_other = ahead & (occ_max[jn] >= 0) & ((occ_min[jn] != mine) | (occ_max[jn] != mine))
        # Among claimants of a free junction, the one with the least room to stop wins
        # for its approach (one that can no longer stop always wins).
        slack = to_line - brake
        best = np.full(n_j, np.inf)
        np.minimum.at(best, j_next[claim], slack[claim])
        winner_approach = np.full(n_j, -1)
        is_best = claim & (slack <= best[jn])
        winner_approach[j_next[is_best]] = mine[is_best]
        lost = claim & ~busy_other & (occ_max[jn] < 0) & (winner_approach[jn] != mine)
        exit_k = self.stretch_exit[nxt]
        room = tail_room[self.stretch_lane[exit_k]] - self.stretch_offset[exit_k]
        full = ahead & (room < self.length + self.min_gap)
        wait = (busy_other | lost | full) & (brake <= to_line - 0.1)
        return np.where(wait, gipps_speed(to_line - 0.5, 0.0, 1.0, a, dt), cap)

    def _insertion_clear(self, state: FleetState, waiting, on_road):
        """Whether each waiting agent's start position is clear of agents on its lane."""
        if not waiting.any():
            return waiting
        agent, lane_e, pos_e = self._lane_keys(state, on_road)
        key_road = lane_e * LANE_KEY + pos_e
        k = state.stretch
        key = self.stretch_lane[k] * LANE_KEY + (
            state.agents.nav.s - self.stretch_start[k] + self.stretch_offset[k]
        )
        need_ahead = self.length + self.min_gap + 1.0
        need_behind = 30.0  # room for a follower to react
        lo = np.searchsorted(key_road, key - need_behind)
        hi = np.searchsorted(key_road, key + need_ahead)
        clear = waiting & (hi == lo)
        # Also nobody about to come out of a junction onto the start: a radius check.
        idx, road = np.flatnonzero(clear), np.flatnonzero(on_road)
        if idx.size and road.size:
            from scipy.spatial import cKDTree

            a = state.agents
            tree = cKDTree(np.column_stack([a.x[road], a.y[road]]))
            near = tree.query_ball_point(
                np.column_stack([a.x[idx], a.y[idx]]), INSERTION_RADIUS, return_length=True
            )
            clear[idx[near > 0]] = False
        # One departure per start lane per step: the longest waiting goes first.
        idx = np.flatnonzero(clear)
        if idx.size > 1:
            lane = self.stretch_lane[state.stretch[idx]]
            order = np.lexsort((state.depart_time[idx], lane))
            first = np.r_[True, lane[order][1:] != lane[order][:-1]]
            clear[:] = False
            clear[idx[order[first]]] = True
        return clear

    def _collisions(self, state: FleetState, same_lane_gap, on_road) -> dict:
        """New overlaps per agent: with the leader each step, and with anyone closer than
        a vehicle width at each KD-tree check (which holds until the next). Returns the
        collision fields of the next :class:`FleetState`."""
        t = state.agents.t
        near, last_check = state.near, state.last_collision_check
        if t - last_check >= COLLISION_CHECK_PERIOD - 1e-9:
            near = np.zeros(self.n, bool)
            idx = np.flatnonzero(on_road)
            if idx.size > 1:
                near[idx] = has_neighbour(state.agents.x[idx], state.agents.y[idx], self.width)
            last_check = t
        overlap = on_road & (same_lane_gap < 0)
        if near is not None:
            overlap |= on_road & near
        return {
            "collisions": state.collisions + (overlap & ~state.colliding),
            "colliding": overlap,
            "near": near,
            "last_collision_check": last_check,
        }

    # -- the step ------------------------------------------------------------------------

    def step(self, state: FleetState) -> FleetState:
        """One control period for the whole fleet. An agent whose state stops being finite
        (a diverged plant or filter) leaves the road, is reported as ``diverged``, and
        takes no part in the others' interactions."""
        agents = state.agents
        diverged = _diverged(state)
        on_road = state.departed & ~agents.arrived & ~diverged
        waiting = ~state.departed & ~diverged & (agents.t + 1e-9 >= state.depart_time)
        if self.interactions:
            entering = self._insertion_clear(state, waiting, on_road)
            on_road = on_road | entering
            caps = self.speed_caps(state, on_road)
            cap = caps.speed
            collision_fields = self._collisions(state, caps.same_lane_gap, on_road)
        else:
            entering, cap = waiting, None
            on_road = on_road | entering
            collision_fields = {}
        departed = state.departed | entering
        new_agents, _ = self.batch.step(agents, active=on_road, speed_cap=cap)
        # Arrival time counts from departure; the batch clock counts from zero.
        stretch = self._locate_stretch(state.stretch, new_agents.nav.s)
        signal = state.signal
        if self.signal_stretch.size:
            passed = (signal < self.signal_stretch.size) & (
                self.stretch_start[self.signal_stretch[np.minimum(signal, self.signal_stretch.size - 1)]]
                < new_agents.nav.s - 1e-9
            )
            signal = signal + passed
        depart_time = np.where(entering, agents.t, state.depart_time)
        return replace(
            state,
            agents=new_agents,
            departed=departed,
            depart_time=depart_time,
            stretch=stretch,
            signal=signal,
            diverged=diverged,
            steps=state.steps + 1,
            **collision_fields,
        )

    def run(self, max_time: float, trace_agents=None, state: FleetState | None = None) -> FleetResult:
        """Step until every agent has arrived or ``max_time`` [s]; per-agent results."""
        state = self.initial_state() if state is None else state
        idx = None if trace_agents is None else np.asarray(trace_agents, dtype=np.int64)
        rows = []
        for _ in range(int(np.ceil(max_time / self.controller.dt - 1e-9))):
            if (state.agents.arrived | _diverged(state)).all():
                break
            state = self.step(state)
            if idx is not None:
                a = state.agents
                rows.append(
                    (
                        a.t,
                        a.x[idx].copy(),
                        a.y[idx].copy(),
                        a.heading[idx].copy(),
                        a.v[idx].copy(),
                        a.truth.s[idx].copy(),
                        a.truth.e[idx].copy(),
                        (state.departed & ~a.arrived)[idx],
                        state.stretch[idx].copy(),
                    )
                )
        trace = None
        if rows:
            cols = list(zip(*rows))
            trace = {
                name: np.asarray(c)
                for name, c in zip(("t", "x", "y", "heading", "v", "s", "e", "on_road", "stretch"), cols)
            }
            trace["agents"] = idx
        return FleetResult(self.results(state), int(state.collisions.sum()), state.steps, trace)

    def results(self, state: FleetState) -> dict:
        """Per-agent metrics: time, bound, ratio, errors, limits, completion."""
        a, m = state.agents, state.agents.metrics
        traversal = a.arrival_time - state.depart_time
        bound = self.batch.time_optimal()
        reason = np.where(a.arrived, "arrived", np.where(state.departed, "timeout", "never departed"))
        reason = np.where(
            state.collisions > 0, np.where(a.arrived, "arrived after collision", "collision"), reason
        )
        reason = np.where(_diverged(state), "diverged", reason)
        return {
            "agent": np.arange(self.n),
            "route": self.route_of_agent,
            "depart_s": state.depart_time,
            "completed": a.arrived,
            "reason": reason,
            "traversal_time_s": traversal,
            "time_optimal_s": bound,
            "time_ratio": traversal / bound,
            "max_cross_track_m": m.max_abs_cross_track,
            "rms_cross_track_m": m.rms_cross_track,
            "p95_cross_track_m": m.cross_track_quantile(0.95),
            "max_lateral_accel_mps2": m.peak_lateral_accel,
            "speed_violations": m.speed_violations,
            "lateral_violations": m.lateral_violations,
            "longitudinal_violations": m.longitudinal_violations,
            "bound_violations": m.bound_violations,
            "max_estimate_error_m": m.max_estimate_error,
            "collisions": state.collisions,
        }


def junction_of(internal_lane: str) -> str:
    """The junction id of an internal lane id ``:<junction>_<link>_<lane>``."""
    return internal_lane[1:].rsplit("_", 2)[0]


def _diverged(state: FleetState) -> np.ndarray:
    """Agents that have diverged: before, or now, with a pose, speed or estimated
    station that is not a finite number (and not yet arrived)."""
    a = state.agents
    return state.diverged | (~a.arrived & ~np.isfinite(a.x + a.y + a.heading + a.v + a.nav.s))


def gipps_speed(gap, leader_v, leader_a, a, dt):
    """The highest speed from which the follower can still stop behind a braking leader [m/s].

    With one step of reaction: ``v*dt + v^2/(2a) <= gap + v_L^2/(2a_L)``.
    """
    room = gap + leader_v * leader_v / (2.0 * leader_a)
    return np.where(room > 0, -a * dt + np.sqrt((a * dt) ** 2 + 2.0 * a * np.maximum(room, 0.0)), 0.0)
