"""An agent's lane changes, made together with its SUMO vehicle's.

SUMO's own lane changes are off for agents: an agent's path changes lane on an S-curve
(a lane-change stretch of its fitted route), and its vehicle is asked to change there
too, with SUMO's gap checks. Two stages of the coupled step
(:mod:`fleet.traffic.coupled`) do it:

* :func:`hold_for_lane_changes` (with the caps): the agent waits before its change until
  SUMO's vehicle has begun it, and asks for it in time;
* :func:`steer_lane_changes` (with the commands): SUMO's manoeuvre goes at the agent's
  pace, so its vehicle is where the agent's body is, across both lanes.
"""

from __future__ import annotations

import numpy as np

from fleet.fleet import Fleet, FleetState
from fleet.jit import inline, kernel
from fleet.traffic.bodies import fronts
from fleet.traffic.lanes import RouteLanes
from fleet.traffic.sumo import MANEUVER_STARTED, MAX_SPEED_LAT, MIN_SPEED_LAT, SumoTraffic

#: How many stretches ahead an agent looks for its path's next lane change: the change
#: starts a tenth of the way along its edge, just past a junction, so an agent coming
#: through the junction must already be able to stop before it.
LOOK_AHEAD = 3
#: The agent asks SUMO for a change this long [s] before its braking distance runs out.
REQUEST_LEAD_S = 0.5
#: An agent this close [m] to its change's start and this slow [m/s] stands there waiting
#: (:func:`swap_ahead`).
SWAP_REACH, SWAP_SPEED = 1.0, 0.1


def hold_for_lane_changes(
    fleet: Fleet, lanes: RouteLanes, traffic: SumoTraffic, state: FleetState, cap
) -> None:
    """The agents' lane changes, made with SUMO's (on the step's caps, in place):

    * an agent with a lane change of its path within :data:`LOOK_AHEAD` stretches is
      capped to stop before it, until SUMO's vehicle has begun the change;
    * on the change's edge, within braking distance of it, the agent asks SUMO for the
      change (``changeLane`` with SUMO's gap checks; SUMO makes it when the target lane
      lets it in, as its own drivers would), with the lateral speed held near zero so
      that the agent's S-curve sets the pace (:func:`steer_lane_changes`).
    """
    a, k = state.agents, state.stretch
    nxt = next_lane_change(fleet, lanes, state)
    idx = np.flatnonzero(fleet.on_road(state) & (nxt >= 0))
    if not idx.size:
        return
    target = lanes.lane_number[lanes.stretch_lane[nxt[idx]]]
    lane_now, lateral = traffic.lane_states(idx)
    waiting = ~change_begun(lane_now, lateral, target)
    idx, target, lane_now, change = idx[waiting], target[waiting], lane_now[waiting], nxt[idx[waiting]]
    v, amax = a.v[idx], fleet.params.amaxlon[idx]
    to_start = fleet.stretch_start[change] - a.truth.s[idx]
    braking = v**2 / (2.0 * amax) + v * REQUEST_LEAD_S + 1.0
    ask = (change == k[idx] + 1) & (to_start <= braking) & (traffic.maneuver[idx] != change)
    for i, lane, stretch, now in zip(idx[ask].tolist(), target[ask].tolist(), change[ask].tolist(),
                                     lane_now[ask].tolist()):  # fmt: skip
        traffic.request_lane(i, lane, stretch, now)
    stop = np.maximum(to_start - 0.5, 0.0)
    held = np.maximum(np.sqrt(2.0 * amax * stop) - amax * fleet.controller.dt, 0.0)
    go = swap_ahead(lanes.stretch_lane[k[idx]], lanes.stretch_lane[change], to_start, v)
    cap[idx[~go]] = np.minimum(cap[idx[~go]], held[~go])


def next_lane_change(fleet: Fleet, lanes: RouteLanes, state: FleetState) -> np.ndarray:
    """Each agent's nearest lane-change stretch within :data:`LOOK_AHEAD` stretches ahead
    of its own, or -1."""
    out = np.empty(fleet.n, np.int64)
    _next_changes(state.stretch, fleet.stretch_last, fleet.route_of_agent, lanes.stretch_second_lane, out)
    return out


@inline
def nearest_change(k, last, second_lane):
    """The nearest lane-change stretch (one with a ``second_lane``) of the
    :data:`LOOK_AHEAD` after stretch ``k``, up to the route's ``last``, or -1."""
    for ahead in range(1, LOOK_AHEAD + 1):
        candidate = k + ahead
        if candidate > last:
            break
        if second_lane[candidate] >= 0:
            return candidate
    return -1


@kernel
def _next_changes(stretch, stretch_last, route_of_agent, second_lane, out):
    for i in range(stretch.size):
        out[i] = nearest_change(stretch[i], stretch_last[route_of_agent[i]], second_lane)


def swap_ahead(lane_now, target, to_start, v) -> np.ndarray:
    """Which waiting agents drive on past their change's start (the rest wait there).

    Two agents that stand at their changes' starts, each wanting the other's lane, wait
    for ever: the changes start at the same place on an edge, so each stands in the gap
    the other needs (``grid``: a gridlock from 205 s to 500 s). Of each such pair of
    lanes, the agents changing one way (from the lane with the lower lane number in
    pathfleet's tables) drive on: their own change waits for its gap further along the
    S-curve, and the gap they leave lets the others change. ``lane_now``, ``target``:
    each waiting agent's lane and the lane it changes to (indices into the tables),
    ``to_start`` [m] how far it is from the change's start, ``v`` [m/s] its speed."""
    stuck = (to_start < SWAP_REACH) & (v < SWAP_SPEED)
    if stuck.sum() < 2:
        return np.zeros(len(v), bool)
    width = int(max(lane_now.max(), target.max())) + 1
    wants = lane_now * width + target
    mutual = stuck & np.isin(target * width + lane_now, wants[stuck])
    return mutual & (lane_now < target)


def change_begun(lane_now, lateral, target):
    """Whether SUMO's vehicle has begun (or made) the change to lane ``target``: it is on
    it, or on its neighbour and moving sideways towards it. A vehicle still finishing the
    change before (two in a row, one lane each) has not begun this one: it is a lane
    short, or moving back to its new lane's centre, away from the target."""
    toward = np.sign(target - lane_now) * lateral  # SUMO's lateral offset: left is +
    return (lane_now == target) | ((np.abs(target - lane_now) == 1) & (toward > MANEUVER_STARTED))


def steer_lane_changes(fleet: Fleet, traffic: SumoTraffic, state: FleetState) -> None:
    """SUMO's lane-change manoeuvre goes at the agent's pace.

    With ``--lanechange.duration`` SUMO's vehicle takes time to change and occupies both
    lanes until it has (a shadow on the other lane that both lanes' followers see). Each
    step its lateral speed is what closes the sideways gap between it and the agent's
    front bumper, so SUMO's vehicle is where the agent's body is, across both lanes, even
    when the agent stops half-way."""
    idx = np.flatnonzero((traffic.maneuver >= 0) & fleet.on_road(state))
    if not idx.size:
        return
    a = state.agents
    fx, fy = fronts(a.x[idx], a.y[idx], a.heading[idx], traffic.front_offset[idx])
    sx, sy, h = traffic.front_poses(idx)
    left = np.nan_to_num(-np.sin(h) * (fx - sx) + np.cos(h) * (fy - sy))
    done = state.stretch[idx] > traffic.maneuver[idx]
    wanted = np.clip(left * traffic.change_side[idx] / fleet.controller.dt, MIN_SPEED_LAT, MAX_SPEED_LAT)
    traffic.set_lateral_speed(idx, np.where(done, MAX_SPEED_LAT, wanted))
    traffic.maneuver[idx[done]] = -1
