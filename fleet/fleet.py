"""Many agents on fitted routes of one network, stepped together: departures, arrivals,
metrics and results.

A :class:`Fleet` wraps one :class:`~fleet.agent.AgentBatch` (the thesis follower for
every agent). It has no traffic model of its own and knows nothing of SUMO:

* **Independent agents** (:meth:`Fleet.run`): each agent departs at its time and drives
  its route alone, ignoring the others and the signals. N independent samples of the
  follower, as a controller study (and the throughput benchmark) wants.
* **SUMO's traffic** is composed from above (:func:`fleet.traffic.coupled.run_coupled`):
  SUMO inserts each agent's vehicle, and its car following, right of way and signals
  cap the agent's speed through :meth:`Fleet.step`'s arguments.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from fleet import rows
from fleet.agent import AgentBatch, AgentParams, AgentState, Controller, Trace, TraceRecorder
from fleet.jit import argument, inline, kernel
from fleet.sensors import SensorModel

#: The agents on the road (and those due to depart) step as a batch of their own when they
#: are at most this share of the fleet and at least this many others are idle: beyond that,
#: gathering their rows costs more than the idle ones' work, which the compiled passes
#: mostly skip anyway (measured: 2.8x faster with a tenth of 10,000 on the road, 1.5x with a
#: quarter, slower with a third of town's 10,000 in SUMO).
ACTIVE_SET_SHARE = 0.5
ACTIVE_SET_MIN_IDLE = 1000
#: A pool of agents stepping on their own also takes those due to depart within this [s]...
POOL_LOOKAHEAD_S = 30.0
#: ... and is made again once it holds more than twice the agents on the road and this many.
POOL_SLACK = 64
#: Why an agent's run ended, as its ``reason`` column says.
REASONS = {
    "arrived": "reached the end of its route",
    "arrived after collision": "reached the end, its body having overlapped another vehicle's on the way",
    "collision": "its body overlapped another vehicle's, and it did not arrive in max_time_s",
    "timeout": "on the road when max_time_s ran out (alone: a failure)",
    "window_end": "in traffic, on the road when the run's window closed: censored, neither done nor failed",
    "never departed": "not yet inserted when max_time_s ran out (SUMO inserts only where there is room)",
    "diverged": "its pose, speed or estimate stopped being a finite number; it left the road",
    "lost": "SUMO teleported its vehicle, stuck, before it arrived; SUMO drove it on as its own",
}


@dataclass
class RouteGeometry:
    """What the fleet needs of a fitted route: its path and which lane each stretch follows.

    ``stretch_start`` [m] are path stations where stretches start; ``lane`` the SUMO lane
    id of each, ``from_lane`` the lane a lane change leaves (``""`` if none), and
    ``lane_offset`` [m] the lane position at each stretch start.
    """

    path: object
    stretch_start: np.ndarray
    lane: list[str]
    lane_offset: np.ndarray
    from_lane: list[str] = field(default_factory=list)
    lane_maps: list = field(default_factory=list)  # per stretch: (stations, lane positions)
    edges: tuple = ()  # the SUMO edges of the route
    speed_limit: float = np.inf  # the highest speed limit of its lanes [m/s]

    @classmethod
    def from_route(cls, route) -> RouteGeometry:
        """From a :class:`networks.routes.FittedRoute`."""
        return cls(
            route.path,
            np.array([s.start for s in route.stretches]),
            [s.lane for s in route.stretches],
            np.array([s.lane_pos for s in route.stretches]),
            [s.from_lane for s in route.stretches],
            [s.lane_map for s in route.stretches],
            tuple(route.edges),
            route.speed_limit,
        )


@dataclass(frozen=True)
class FleetState:
    """The fleet between steps, arrays over agents. A step returns a new one and may write
    its agents' rows into the arrays of the one it stepped from (:meth:`Fleet._step_agents`):
    keep the newest only, or a deep copy.

    There is one arrival time, the agents' own (``agents.arrival_time``): the batch
    interpolates it within the step, and :meth:`Fleet.step` puts it on the fleet's clock
    (SUMO's, when coupled) as the agent arrives."""

    agents: AgentState
    departed: np.ndarray
    depart_time: np.ndarray  # [s], the fleet's clock
    stretch: np.ndarray  # current global stretch per agent
    diverged: np.ndarray  # taken off the road: its state stopped being finite
    lost: np.ndarray  # SUMO removed its vehicle first
    steps: int = 0


@dataclass
class FleetResult:
    """Per-agent results (arrays over agents), fleet totals and, in traffic, the overlap
    episodes (:data:`fleet.traffic.contacts.OVERLAP_FIELDS`)."""

    columns: dict
    collision_events: int
    steps: int
    trace: Trace | None = None
    meta: dict = field(default_factory=dict)
    overlaps: list = field(default_factory=list)  # in traffic: each overlap episode's record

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
        depart: departure time per agent [s] (independent agents; SUMO decides when coupled).
        sensors, localizer: as in :class:`~fleet.agent.AgentBatch`.
        agent_ids: noise stream ids (default ``0..N-1``).
    """

    def __init__(
        self,
        routes: list[RouteGeometry],
        route_of_agent,
        params: AgentParams,
        controller: Controller,
        depart=0.0,
        sensors: SensorModel | None = None,
        localizer: str | None = None,
        agent_ids=None,
    ):
        self.routes = routes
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
        self._pool = self._pool_batch = None  # the agents stepping as a batch of their own (_pool_for)
        self._pack_stretches(routes)

    def _pack_stretches(self, routes: list[RouteGeometry]) -> None:
        """Stretches of all routes in flat arrays with per-route offsets (as PackedPaths):
        each route's first and last stretch, and where each stretch starts and ends [m]."""
        first, starts = [], []
        for r in routes:
            first.append(len(starts))
            starts.extend(r.stretch_start)
        self.stretch_first = np.asarray(first, dtype=np.int64)
        self.stretch_last = np.append(self.stretch_first[1:], len(starts)) - 1
        self.stretch_start = np.asarray(starts, float)
        ends = np.append(self.stretch_start[1:], 0.0)
        ends[self.stretch_last] = [r.path.length for r in routes]
        self.stretch_end = ends

    @property
    def n(self) -> int:
        return self.route_of_agent.size

    def initial_state(self, station=0.0, on_road: bool = False) -> FleetState:
        """Agents at ``station`` [m] of their routes; with ``on_road`` they are already
        driving there at t = 0 (no departure wait), as in the fleet benchmark."""
        agents = self.batch.initial_state(station=station)
        stretch = self._locate_stretch(self.stretch_first[self.route_of_agent], agents.truth.s)
        n = self.n
        depart = np.zeros(n) if on_road else self.depart.copy()
        no = np.zeros(n, bool)
        return FleetState(agents, np.full(n, bool(on_road)), depart, stretch, no, no)

    def place(self, state: FleetState, idx, station=None, speed=None) -> FleetState:
        """Agents ``idx`` start afresh, as they depart: at ``station`` [m] of their routes
        (default where they stand) at ``speed`` [m/s] (default ``v_start``), their sensors,
        filter and metrics new. A coupled fleet's departures are placed where and as fast
        as SUMO inserted their vehicles; what an agent's sensors and filter did while it
        waited is gone, so it does not matter whether it waited in the whole batch or
        idle outside the pool (:meth:`_pool_for`). The other agents are untouched; ``state``
        is spent (its agents' arrays are written into)."""
        idx = np.asarray(idx, dtype=np.int64)
        if not idx.size:
            return state
        station = state.agents.truth.s[idx] if station is None else station
        fresh = self.batch.initial_state(station=station, speed=speed, agents=idx)
        agents = rows.put(state.agents, fresh, idx, self.n, in_place=True, keep_scalars=True)
        stretch = state.stretch.copy()
        route = self.route_of_agent[idx]
        stretch[idx] = self.locate_stretch(self.stretch_first[route], agents.truth.s[idx], route)
        return replace(state, agents=agents, stretch=stretch)

    def _locate_stretch(self, k, s):
        return self.locate_stretch(k, s, self.route_of_agent)

    def locate_stretch(self, k, s, route):
        """The stretch of station ``s`` on each agent's ``route``, searched forward from ``k``
        (one compiled pass)."""
        k = np.asarray(k, dtype=np.int64)
        out = np.empty(k.size, np.int64)
        _locate_stretches(argument(k, k.size, np.int64), argument(s, k.size), self.stretch_last[route],
                          self.stretch_end, out)  # fmt: skip
        return out

    # -- the step ------------------------------------------------------------------------

    def on_road(self, state: FleetState) -> np.ndarray:
        return state.departed & ~state.agents.arrived & ~state.diverged & ~state.lost

    def step(
        self,
        state: FleetState,
        entering=None,
        speed_cap=None,
        clock: float | None = None,
        cap_brake=None,
        planned=None,
    ) -> FleetState:
        """One control period for the whole fleet: departures, the agents' step, arrivals.

        Independent agents enter at their departure times; a coupled fleet is told who
        ``entering`` (SUMO inserted them) and each agent's ``speed_cap`` (met braking at
        up to ``cap_brake``), on ``clock`` (SUMO's time), and may pass the agents'
        ``planned`` speed command (:meth:`AgentBatch.control`). An agent whose state stops
        being finite (a diverged plant or filter) leaves the road and is reported as
        ``diverged``.
        """
        clock = state.agents.t if clock is None else clock
        diverged = _diverged(state)
        if entering is None:
            entering = ~state.departed & ~diverged & (state.agents.t + 1e-9 >= state.depart_time)
            state = self.place(state, np.flatnonzero(entering))
        entering = entering & ~state.departed
        agents = state.agents
        departed = state.departed | entering
        active = departed & ~agents.arrived & ~diverged & ~state.lost
        arrived_before, t_before = agents.arrived.copy(), agents.t
        due = ~departed & ~diverged & (state.depart_time <= clock + POOL_LOOKAHEAD_S)
        new_agents = self._step_agents(agents, active, due, speed_cap, cap_brake, planned)  # agents is spent
        arrived_now = new_agents.arrived & ~arrived_before
        if arrived_now.any():  # on the fleet's clock from now on
            arrival = new_agents.arrival_time
            arrival = np.where(arrived_now, clock + (arrival - t_before), arrival)
            new_agents = replace(new_agents, arrival_time=arrival)
        return replace(
            state,
            agents=new_agents,
            departed=departed,
            depart_time=np.where(entering, clock, state.depart_time),
            stretch=self._locate_stretch(state.stretch, new_agents.nav.s),
            diverged=diverged,
            steps=state.steps + 1,
        )

    def _step_agents(self, agents: AgentState, active, due, speed_cap, cap_brake, planned) -> AgentState:
        """The agents' step (:meth:`AgentBatch.step`) for the ``active`` ones. In a large
        fleet with few of them on the road, only the pool's agents (:meth:`_pool_for`)
        step, as a batch of their own on their rows of the state, put back into
        ``agents``' arrays (``agents`` is spent): the others do no work (issue 23 item 1).
        Otherwise the whole batch steps, and inside it the idle agents' plan, control law,
        plant, projections, sensors and filter skip them; the gyro still runs over every
        row, which is harmless: an agent starts afresh when it departs (:meth:`place`), and
        an arrived one counts no more. ``planned`` rows that are NaN are planned here."""
        pool = None if active.all() else self._pool_for(active, due)
        if pool is None:
            planned = self._planned(agents, planned, active)
            return self.batch.step(agents, active, speed_cap, cap_brake, planned, spent=True)[0]
        own = rows.take(agents, pool, self.n)
        mine = None if planned is None else tuple(p[pool] for p in planned)
        stepped, _ = self._pool_batch.step(
            own, active[pool], _rows_of(speed_cap, pool), _rows_of(cap_brake, pool),
            self._planned(own, mine, active[pool], self._pool_batch), spent=True,
        )  # fmt: skip
        return rows.put(agents, stepped, pool, self.n, in_place=True)

    def _planned(self, agents: AgentState, planned, active, batch: AgentBatch | None = None):
        """``planned`` with its ``active`` rows that are NaN (all ``active`` ones, if
        ``None``) planned by ``batch`` (default the fleet's) from ``agents``."""
        batch = self.batch if batch is None else batch
        if planned is None:
            return batch.speed_command(agents.nav, agents.v, active)
        missing = np.isnan(planned[0]) & active
        if not missing.any():
            return planned
        fresh = batch.speed_command(agents.nav, agents.v, missing)
        return tuple(np.where(missing, new, old) for new, old in zip(fresh, planned))

    def _pool_for(self, active, due) -> np.ndarray | None:
        """The agents that step as a batch of their own (sorted indices, every ``active``
        one among them), or ``None`` when too many are active for that to pay. The pool,
        and its batch (:meth:`AgentBatch.subset`), is made again only when an agent
        outside it becomes active or when it is mostly idle: then it takes the active
        agents and those ``due`` to depart (within :data:`POOL_LOOKAHEAD_S`), so that a
        departure rarely costs a new batch."""
        def pays(size: int) -> bool:
            return size <= ACTIVE_SET_SHARE * self.n and self.n - size >= ACTIVE_SET_MIN_IDLE

        k = int(np.count_nonzero(active))
        pool = self._pool
        if pays(k) and pool is not None and pool.size <= 2 * k + POOL_SLACK and active[pool].sum() == k:
            return pool
        pool = np.flatnonzero(active | due)
        if not (pays(k) and pays(pool.size)):
            self._pool = self._pool_batch = None
            return None
        self._pool, self._pool_batch = pool, self.batch.subset(pool)
        return pool

    def plan(self, agents: AgentState, idx):
        """The agents' own speed plan (:meth:`AgentBatch.speed_command`: end speed, distance,
        moving time) as arrays over all agents, for agents ``idx``, NaN for the rest
        (:meth:`step` plans any of them that it steps): by the pool stepping on its own if
        it holds them all, else by the whole batch, whose other agents do no work."""
        pool = self._pool
        wanted = np.zeros(self.n, bool)
        wanted[idx] = True
        if pool is None or wanted[pool].sum() != len(idx):
            return self.batch.speed_command(agents.nav, agents.v, wanted)
        nav = rows.take(agents.nav, pool, self.n)
        own = self._pool_batch.speed_command(nav, agents.v[pool], wanted[pool])
        out = tuple(np.full(self.n, np.nan) for _ in range(3))
        for whole, part in zip(out, own):
            whole[pool] = part
        return out

    def run(self, max_time: float, trace_agents=None, state: FleetState | None = None) -> FleetResult:
        """Independent agents: step until every agent has arrived or ``max_time`` [s];
        per-agent results."""
        state = self.initial_state() if state is None else state
        recorder = TraceRecorder(trace_agents)
        for _ in range(self.steps_for(max_time)):
            if (state.agents.arrived | _diverged(state)).all():
                break
            state = self.step(state)
            recorder.add(state.agents, self.on_road(state), state.stretch)
        return FleetResult(self.results(state), 0, state.steps, recorder.trace())

    def steps_for(self, max_time: float) -> int:
        """Control periods in ``max_time`` [s]."""
        return int(np.ceil(max_time / self.controller.dt - 1e-9))

    def results(self, state: FleetState, collisions=None, censored: bool = False) -> dict:
        """Per-agent metrics: departure, arrival, time, bound, ratio, errors, limits, why it
        ended. ``collisions``: each agent's overlap episodes (in traffic); with ``censored``
        an agent still driving at the end was cut off by the run's window (in traffic, as
        every city window does), not timed out (alone, ``max_time_s`` is its own limit)."""
        a, m = state.agents, state.agents.metrics
        arrival = a.arrival_time
        traversal = arrival - state.depart_time
        bound = self.batch.time_optimal()
        collisions = np.zeros(self.n, np.int64) if collisions is None else np.asarray(collisions, np.int64)
        ended = "window_end" if censored else "timeout"
        reason = np.where(a.arrived, "arrived", np.where(state.departed, ended, "never departed"))
        reason = np.where(collisions > 0, np.where(a.arrived, "arrived after collision", "collision"), reason)
        reason = np.where(state.lost & ~a.arrived, "lost", reason)
        reason = np.where(_diverged(state), "diverged", reason)
        return {
            "agent": np.arange(self.n),
            "route": self.route_of_agent,
            "depart_s": np.where(state.departed, state.depart_time, np.nan),
            "arrival_s": arrival,
            "completed": a.arrived & ~_diverged(state),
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
            "collisions": collisions,
            "distance_m": m.distance,
        }


@inline
def locate_stretch_one(g, s, last, end):
    """The stretch of station ``s`` on a route, searched forward from stretch ``g`` to the
    route's ``last``, for kernels."""
    while g < last and s >= end[g]:
        g += 1
    return g


@kernel
def _locate_stretches(k, s, last, end, out):
    for i in range(k.size):
        out[i] = locate_stretch_one(k[i], s[i], last[i], end)


def _rows_of(values, idx):
    """Rows ``idx`` of a per-agent array (a scalar or ``None`` is everyone's)."""
    return values if values is None or np.ndim(values) == 0 else np.asarray(values)[idx]


def _diverged(state: FleetState) -> np.ndarray:
    """Agents that have diverged: before, or now, with a pose, speed or estimated
    station that is not a finite number (and not yet arrived)."""
    a = state.agents
    return state.diverged | (~a.arrived & ~np.isfinite(a.x + a.y + a.heading + a.v + a.nav.s))


__all__ = ["REASONS", "Fleet", "FleetResult", "FleetState", "RouteGeometry", "AgentParams"]
