"""SUMO as the traffic: each agent's SUMO vehicle in lockstep with the agent, in-process.

SUMO (through libsumo, no socket) runs the traffic: insertion, car following, right of
way, signals, lane changes and every background vehicle. pathfleet runs what SUMO does
not have: each agent's fitted path, thesis follower, speed profile, sensors and estimate.
SUMO drives each agent's vehicle along the agent's route, and the agent drives its
path with SUMO's speed as its cap, the two kept level by a distance feedback. One step of
:meth:`CoupledFleet.run` is this recipe:

1. **Commands** (:meth:`SumoTraffic.command`): each agent's vehicle asks for the speed the
   agent's own plan wants this step, corrected by how far the vehicle is behind or ahead
   of the agent (``setSpeed``, with every SUMO safety check on: leaders, right of way,
   signals). A lane change under way goes at the agent's pace
   (:func:`~fleet.traffic.lane_changes.steer_lane_changes`); out of lane changes, each
   vehicle moves sideways to where its agent's body is, as far as its lane has room
   (:func:`~fleet.traffic.sideways.follow_sideways`). A vehicle more than
   :data:`~fleet.traffic.sumo.RESYNC_DISTANCE` off its agent is put back at the agent
   (``moveTo``, where the guard allows).
2. **SUMO's step** (:meth:`SumoTraffic.advance`): SUMO inserts vehicles and moves all of
   them by its car following, right of way and signals: an agent's vehicle at the lower
   of its wish and what SUMO allows. Each vehicle's speed, odometer and front bumper are
   read back by getters (cheaper than subscriptions: :meth:`SumoTraffic._read_agents`).
3. **Insertions and arrivals**: agents whose vehicles SUMO inserted start where SUMO put
   them; those SUMO arrived end.
4. **Caps**: the speed SUMO gave each vehicle, less the distance feedback, and a stop
   before a lane change that SUMO has not begun
   (:func:`~fleet.traffic.lane_changes.hold_for_lane_changes`).
5. **The agents' step** (:meth:`fleet.fleet.Fleet.step`) under those caps: pathfleet's
   follower steers the path, senses and estimates; SUMO decides how fast.
6. **Contacts**: body overlaps between any two vehicles (agents at their true poses,
   background vehicles where SUMO has them) as episodes (:mod:`fleet.traffic.contacts`),
   and the FCD output, if any, of the same vehicles.

SUMO moves each vehicle itself, so its junction, link and leader bookkeeping stay its
own; pathfleet sets only its speed, its lane changes and its lateral offset on its lane.
pathfleet's own poses are the agents' true poses, for the overlap check and in the FCD
output. SUMO's own lane changes are off for agents (only the agent's requests are made).
SUMO's own collision check stays on (``--collision.action warn``) and its count is
reported beside ours.

The fleet below knows nothing of SUMO: this module composes it with
:class:`~fleet.traffic.sumo.SumoTraffic` and :class:`~fleet.traffic.lanes.RouteLanes`,
and nothing calls back up.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np

from fleet.agent import TraceRecorder
from fleet.fleet import Fleet, FleetResult, FleetState, locate_stretch_one
from fleet.jit import kernel
from fleet.traffic.bodies import _grid_pairs
from fleet.traffic.contacts import (
    SEPARATION_BINS,
    SEPARATION_BOUND_M,
    OverlapEpisodes,
    Separation,
    _bin_separations,
)
from fleet.traffic.fcd import FcdStream
from fleet.traffic.lane_changes import hold_for_lane_changes, steer_lane_changes
from fleet.traffic.lanes import RouteLanes, lane_position_one
from fleet.traffic.sideways import follow_sideways
from fleet.traffic.sumo import (
    RESYNC_DISTANCE,
    SYNC_TIME,
    TRUE_UP_LATERAL,
    TRUE_UP_SPEED,
    TRUE_UP_TIME,
    StepEvents,
    SumoTraffic,
)  # fmt: skip

#: The clock's stage outside the loop: starting SUMO and closing it.
START_UP_STAGE = "SUMO's start-up and close"


class CoupledFleet:
    """A fleet whose agents drive in SUMO's traffic.

    Args:
        fleet: the agents (:class:`~fleet.fleet.Fleet`).
        traffic: their SUMO side, agent ``i``'s vehicle being ``traffic.agent_ids[i]``.
        lanes: the fleet's routes as SUMO lanes (made here if not given).
        fcd_file: where to write every vehicle's floating car data (``.gz``: compressed),
            or ``None``.
    """

    def __init__(self, fleet: Fleet, traffic: SumoTraffic, lanes: RouteLanes | None = None, fcd_file=None):
        self.fleet, self.traffic, self.fcd_file = fleet, traffic, fcd_file
        self.lanes = RouteLanes(fleet.routes, fleet.stretch_first) if lanes is None else lanes
        self.episodes = OverlapEpisodes(traffic.index, traffic.run.dt)
        self.separation = Separation(self.lanes.lane_names)
        self.fcd: FcdStream | None = None
        self.stretch_width = np.zeros(len(self.lanes.stretch_lane))  # each stretch's lane's, from SUMO [m]
        self._route_last = fleet.stretch_last[fleet.route_of_agent]  # each agent's route's last stretch

    def run(self, max_time: float, state: FleetState | None = None, trace_agents=None) -> FleetResult:
        """The coupled loop (the module's recipe) for ``max_time`` [s], or until no agent
        is on the road and SUMO has no vehicle left to run; per-agent results, the run's
        totals and its overlap episodes. The stages' wall times, SUMO's start-up and close
        among them, are ``traffic.stages`` (:class:`~fleet.traffic.sumo.StageClock`)."""
        fleet, traffic = self.fleet, self.traffic
        state = fleet.initial_state() if state is None else state
        recorder = TraceRecorder(trace_agents)
        lap = traffic.stages.lap
        traffic.stages.start()
        with traffic:
            self.stretch_width = traffic.lane_widths(self.lanes.lane_names)[self.lanes.stretch_lane]
            self.fcd = None if self.fcd_file is None else FcdStream(self.fcd_file)
            lap(START_UP_STAGE)
            try:
                for _ in range(fleet.steps_for(max_time)):
                    lap("trace recording")
                    state, done = self._step(state, lap)
                    if done:
                        break
                    recorder.add(state.agents, fleet.on_road(state), state.stretch)
            finally:
                if self.fcd is not None:
                    self.fcd.close()
                lap("trace recording")
        lap(START_UP_STAGE)
        columns = fleet.results(state, self.episodes.agent_events, censored=True)
        return FleetResult(columns, self.episodes.events, state.steps, recorder.trace(), self.totals(),
                           list(self.episodes.records))  # fmt: skip

    def _step(self, state: FleetState, lap) -> tuple[FleetState, bool]:
        """One coupled step; ``done`` when no agent is on the road and SUMO has no
        vehicle left."""
        fleet, traffic = self.fleet, self.traffic
        idx = np.flatnonzero(fleet.on_road(state))
        distance, ahead, sideways = self._front_feedback(state, idx)
        planned = fleet.plan(state.agents, idx)  # once: SUMO's wish now, the agents' step below
        lap("plan and route distances")
        far = traffic.command(idx, planned[0][idx], distance[idx])
        steer_lane_changes(fleet, traffic, state)
        follow_sideways(traffic, fleet, self.lanes, state, idx, -sideways, self.stretch_width)
        self.resync(state, far)
        lap("commands to SUMO")
        events = traffic.advance()
        lap("SUMO's step and reads")
        state = _sumo_arrivals(state, events)
        if not fleet.on_road(state).any() and traffic.finished():
            return state, True
        state = self._start_departures(state, events.departed)
        planned = _unplanned(planned, events.departed)  # they plan from their start, in the step
        self._start_odometers(state, events.departed)
        traffic.odometer_zero[events.departed[traffic.placed[events.departed]]] = np.nan  # after the step
        lap("insertions and arrivals")
        cap = _caps(traffic, events.cap, distance)
        hold_for_lane_changes(fleet, self.lanes, traffic, state, cap)
        lap("caps and lane-change holds")
        entering = np.zeros(fleet.n, bool)
        entering[events.departed] = True
        clock = events.time - fleet.controller.dt  # the step SUMO just made started here
        state = fleet.step(state, entering, cap, clock, traffic.emergency_decel, planned)
        lap("agents' step")
        traffic.remove(np.flatnonzero(state.agents.arrived & ~traffic.gone))  # its end came first
        # A vehicle moved back to its agent: zero its distance now that both have stepped.
        self._start_odometers(state, np.flatnonzero(np.isnan(traffic.odometer_zero) & fleet.on_road(state)))
        lap("insertions and arrivals")
        self._observe(state)
        state = replace(state, lost=state.lost | traffic.lost)
        lap("overlap check")
        return state, False

    def totals(self) -> dict:
        """The run's totals: SUMO's teleports and collisions, the separation, the resyncs."""
        traffic = self.traffic
        return {
            "teleports": traffic.teleports,
            "sumo_collisions": traffic.sumo_collisions.episodes,
            "sumo_collision_pairs": len(traffic.sumo_collisions.pairs),
            "sumo_collision_steps": traffic.sumo_collisions.steps,
            **self.separation.quantiles(),
            "resyncs": traffic.resyncs,
            "resyncs_refused": int(sum(traffic.resyncs_refused.values())),
            "resyncs_refused_by_reason": json.dumps(dict(traffic.resyncs_refused.most_common())),
            "vehicle_steps": traffic.vehicle_steps,
        }

    # -- the stages -------------------------------------------------------------------------

    def _front_stations(self, state: FleetState, idx):
        """Agents ``idx``'s front bumpers as path stations [m], and the stretch of each."""
        s = state.agents.truth.s[idx] + self.traffic.front_offset[idx]
        return self.fleet.locate_stretch(state.stretch[idx], s, self.fleet.route_of_agent[idx]), s

    def front_lanes(self, state: FleetState, idx):
        """Agents ``idx``'s front bumpers as SUMO has them: the lane of each one's path
        there, and the position on that lane [m]."""
        k, s = self._front_stations(state, idx)
        return self.lanes.lane_of(k), self.lanes.lane_position(k, s)

    def _front_distances(self, state: FleetState, idx) -> np.ndarray:
        """Agents ``idx``'s front bumpers' distances along their routes, as SUMO measures [m]."""
        return self.lanes.route_distance(*self._front_stations(state, idx))

    def _front_feedback(self, state: FleetState, idx):
        """Stage 1's measures, one compiled pass (:func:`_front_feedback`): each agent's
        front along its route before the step [m] (NaN off the road, as SUMO measures:
        :meth:`_front_distances`), agents ``idx``'s vehicles' front bumpers from the agents'
        [m], along the agents' headings (the vehicle ahead: +) and across them (the vehicle
        left: +), and the distance feedback's odometers trued up to the bodies' positions
        (issue 21 item 3).

        The feedback compares route distances from the lane maps with SUMO's odometer, and
        so cannot see an offset they agree on: a vehicle inserted at the end of a first lane
        shorter than itself, or a lane change between lanes whose positions do not line up
        (SUMO keeps the lane position). Where the agent's front is on a plain lane
        (:attr:`RouteLanes.stretch_plain`) within :data:`TRUE_UP_LATERAL` sideways of its
        vehicle's front, neither is changing lanes and both move (at more than
        :data:`TRUE_UP_SPEED`: a queue's standstill at a junction was slower trued up, 1.52
        against 1.27 times SUMO alone's time on ``grid_rbl``), the gap along the agent's
        heading is measured from their positions, and each odometer's zero moves towards it
        with time constant :data:`TRUE_UP_TIME` (infinite: no true-up)."""
        a, traffic, lanes, fleet = state.agents, self.traffic, self.lanes, self.fleet
        distance = np.full(fleet.n, np.nan)
        ahead, sideways = np.empty(idx.size), np.empty(idx.size)
        heading = a.heading[idx]
        gain = min(fleet.controller.dt / TRUE_UP_TIME, 1.0)
        _front_feedback(
            idx, np.cos(heading), np.sin(heading), a.truth.s, a.x, a.y, a.v, traffic.front_offset,
            state.stretch, self._route_last, fleet.stretch_end, lanes.stretch_distance,
            lanes.stretch_lane_start, lanes.stretch_plain, lanes.map_key, lanes.map_pos, traffic.position,
            traffic.distance, traffic.speed, traffic.maneuver, traffic.gone, traffic.odometer_zero, gain,
            distance, ahead, sideways,
        )  # fmt: skip
        return distance, ahead, sideways

    def resync(self, state: FleetState, far) -> None:
        """Agents ``far``'s vehicles put back at their agents' front bumpers, where the guard
        allows (:meth:`SumoTraffic.resync`)."""
        if len(far):
            self.traffic.resync(far, *self.front_lanes(state, far))

    def _start_departures(self, state: FleetState, departed) -> FleetState:
        """Agents whose vehicles SUMO inserted now start (:meth:`Fleet.place`): where they
        stand, or, inserted by their demand's ``departPos`` / ``departSpeed``, where SUMO put
        their vehicles (front bumper on the path's first lane) at SUMO's speed. A vehicle
        whose rear SUMO puts before the lane's start has its agent start at the start (the
        distance feedback closes the gap)."""
        if not departed.size:
            return state
        fleet, traffic = self.fleet, self.traffic
        station = state.agents.truth.s[departed]
        speed = fleet.params.v_start[departed].copy()
        placed = traffic.placed[departed]
        if placed.any():
            idx = departed[placed]
            front, speed[placed] = traffic.insertions(idx)
            first = fleet.stretch_first[fleet.route_of_agent[idx]]
            # SUMO inserted them at the end of its step; the agents' step that follows ends there.
            at = self.lanes.station_at(first, front) - traffic.front_offset[idx]
            at -= speed[placed] * fleet.controller.dt
            station[placed] = np.maximum(at, 0.0)
        return fleet.place(state, departed, station, speed)

    def _start_odometers(self, state: FleetState, departed) -> None:
        """Agents inserted (or moved back) now: their route distance where SUMO's distance
        for their vehicle is 0."""
        if departed.size:
            zero = self._front_distances(state, departed) - self.traffic.distance[departed]
            self.traffic.odometer_zero[departed] = zero

    def _observe(self, state: FleetState) -> None:
        """This step's bodies, agents' and background vehicles' (front bumpers, as SUMO
        places vehicles): the FCD output's rows, each agent's separation from its vehicle,
        and the overlap episodes. One compiled pass (:func:`_step_bodies`) lays out the
        bodies, measures the separations and finds the overlapping pairs; the names are
        made only when FCD is written or a pair overlaps."""
        traffic, a = self.traffic, state.agents
        idx = np.flatnonzero(self.fleet.on_road(state))
        bx, by, bh, bl, bw, bv, background = traffic.background_fronts()
        heading = np.concatenate([a.heading[idx], bh])
        cos_h, sin_h = np.cos(heading), np.sin(heading)
        sep = self.separation
        fx, fy, length, width, v, cx, cy, beyond, largest, i, j = _step_bodies(
            idx, a.x, a.y, a.v, traffic.front_offset, traffic.length, traffic.width, traffic.gone,
            traffic.position, bx, by, bl, bw, bv, heading, cos_h, sin_h, SEPARATION_BINS, SEPARATION_BOUND_M,
            sep.counts, sep.along, sep.across,
        )  # fmt: skip
        if i.size and i[0] < 0:
            raise ValueError("overlapping_pairs: poses must be finite; drop diverged vehicles first")
        sep.largest = max(sep.largest, largest)
        if beyond.size:  # where the agent-steps beyond the bound are: the lanes of their fronts
            stretch, _ = self._front_stations(state, beyond)
            sep.add_lanes(self.lanes.stretch_lane[stretch])

        def names():
            return np.concatenate([traffic.id_array[idx], background])

        if self.fcd is not None:
            traffic.stages.lap("overlap check")
            self.fcd.step(traffic.time(), names(), fx, fy, heading, v)
            traffic.stages.lap("FCD output")
        if i.size or self.episodes.now:
            self.episodes.add_pairs(traffic.time(), names, cx, cy, heading, length, width, v, i, j,
                                    traffic.lane_id)  # fmt: skip


def _unplanned(planned, idx):
    """``planned`` with rows ``idx`` NaN: the fleet's step plans them afresh."""
    if not len(idx):
        return planned
    out = tuple(p.copy() for p in planned)
    for p in out:
        p[idx] = np.nan
    return out


def _caps(traffic: SumoTraffic, speed, distance):
    """Each agent's cap: its vehicle's speed, less the distance feedback when the agent
    is ahead of its vehicle, more when behind (the vehicle has room ahead of it).
    ``distance`` is each agent's route distance before the step (NaN off the road): the
    agents have not stepped yet, so they are compared with where SUMO's vehicles were."""
    cap = speed.copy()
    idx = np.flatnonzero(np.isfinite(distance) & np.isfinite(traffic.odometer_zero) & ~traffic.gone)
    if idx.size:
        ahead = traffic.lead(idx, distance[idx], traffic.distance_before)
        lead = np.clip(ahead, -RESYNC_DISTANCE, RESYNC_DISTANCE)
        cap[idx] = np.maximum(speed[idx] - lead / SYNC_TIME, 0.0)
    return cap


def _sumo_arrivals(state: FleetState, events: StepEvents) -> FleetState:
    """Agents SUMO arrived (their front passed the route's end) end there, at SUMO's time."""
    if not events.arrived.size:
        return state
    a = state.agents
    arrived, arrival = a.arrived.copy(), a.arrival_time.copy()
    fresh = events.arrived[~arrived[events.arrived]]
    arrived[fresh], arrival[fresh] = True, events.time
    agents = replace(a, arrived=arrived, arrival_time=arrival, v=np.where(arrived, 0.0, a.v))
    return replace(state, agents=agents)


@kernel
def _front_feedback(
    idx, cos_heading, sin_heading, station, x, y, v, front_offset, stretch, route_last, stretch_end,
    stretch_distance, stretch_lane_start, stretch_plain, keys, positions, position, odometer, sumo_speed,
    maneuver, gone, odometer_zero, gain, distance, ahead, sideways,
):  # fmt: skip
    """:meth:`CoupledFleet._front_feedback` per agent ``idx[j]`` (``cos_heading``,
    ``sin_heading`` of its heading by numpy, as the numpy stages had them): the front's
    route distance (:meth:`RouteLanes.route_distance` of its stretch, searched forward),
    the vehicle's offsets, and the odometer's zero trued up, in place."""
    for j in range(idx.size):
        i = idx[j]
        s = station[i] + front_offset[i]
        k = locate_stretch_one(stretch[i], s, route_last[i], stretch_end)
        d = stretch_distance[k] + lane_position_one(k, s, keys, positions, False) - stretch_lane_start[k]
        distance[i] = d
        c, sn = cos_heading[j], sin_heading[j]
        dx = position[i, 0] - (x[i] + front_offset[i] * c)
        dy = position[i, 1] - (y[i] + front_offset[i] * sn)
        along, across = dx * c + dy * sn, -dx * sn + dy * c
        ahead[j], sideways[j] = along, across
        error = d - odometer_zero[i] - odometer[i] + along  # what the maps miss: 0 when they agree
        plain = stretch_plain[stretch[i]] and maneuver[i] < 0
        near = abs(across) < TRUE_UP_LATERAL and abs(along) < RESYNC_DISTANCE
        moving = v[i] > TRUE_UP_SPEED and sumo_speed[i] > TRUE_UP_SPEED
        if plain and near and moving and not gone[i] and math.isfinite(error):
            odometer_zero[i] += error * gain


@kernel
def _step_bodies(
    idx, x, y, v, front_offset, agent_length, agent_width, gone, position, bx, by, bl, bw, bv, heading,
    cos_h, sin_h, bins, bound, counts, along, across,
):  # fmt: skip
    """:meth:`CoupledFleet._observe`'s bodies in one pass: the agents ``idx`` (their fronts
    from their rear axles, :func:`~fleet.traffic.bodies.fronts`) then the background
    vehicles, with ``heading`` and its cosine and sine (numpy's) for all of them in that
    order; each agent's separation from its vehicle binned (:func:`_bin_separations`; the
    agents whose vehicle is ``gone`` are not measured); the bodies' centres and their
    overlapping pairs (:func:`_grid_pairs`). Returns the fronts, lengths, widths, speeds,
    centres, the agents beyond the separation bound, the largest separation and the pairs
    (one pair ``(-1, -1)`` if a pose is not finite)."""
    k, m = idx.size, idx.size + bx.size
    fx, fy, length, width, speed = np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    cx, cy = np.empty(m), np.empty(m)
    here = 0
    for j in range(k):
        if not gone[idx[j]]:
            here += 1
    dx, dy, h_here, measured = np.empty(here), np.empty(here), np.empty(here), np.empty(here, np.int64)
    n_here = 0
    for j in range(m):
        if j < k:
            i = idx[j]
            fx[j] = x[i] + front_offset[i] * cos_h[j]
            fy[j] = y[i] + front_offset[i] * sin_h[j]
            length[j], width[j], speed[j] = agent_length[i], agent_width[i], v[i]
            if not gone[i]:
                dx[n_here], dy[n_here] = position[i, 0] - fx[j], position[i, 1] - fy[j]
                h_here[n_here], measured[n_here] = heading[j], i
                n_here += 1
        else:
            b = j - k
            fx[j], fy[j], length[j], width[j], speed[j] = bx[b], by[b], bl[b], bw[b], bv[b]
        cx[j] = fx[j] - 0.5 * length[j] * cos_h[j]
        cy[j] = fy[j] - 0.5 * length[j] * sin_h[j]
    beyond_mask = np.zeros(here, np.bool_)
    largest = _bin_separations(dx, dy, h_here, bins, bound, counts, along, across, beyond_mask)
    beyond = measured[beyond_mask]
    if m < 2:
        empty = np.zeros(0, np.int64)
        return fx, fy, length, width, speed, cx, cy, beyond, largest, empty, empty
    i_pairs, j_pairs, count = _grid_pairs(cx, cy, heading, length, width)
    if count < 0:
        bad = np.full(1, -1, np.int64)
        return fx, fy, length, width, speed, cx, cy, beyond, largest, bad, bad
    return fx, fy, length, width, speed, cx, cy, beyond, largest, i_pairs[:count], j_pairs[:count]
