"""Each agent's SUMO vehicle kept level with the agent's body sideways, as the distance
feedback keeps it level along the route.

SUMO (without its sublane model) drives a vehicle on its lane's centre line, but an
agent drives its fitted path, which leaves that line where SUMO's lanes kink or turn
tighter than a car steers: through junctions, by up to 1.8 m at the soak's worst one
(README, "Where the separation comes from"). SUMO keeps a lateral offset it is given
(``setLateralLanePosition``) from lane to lane, so each step the offset of each agent's
vehicle moves by the sideways gap between the agent's front bumper and its vehicle's.
SUMO's picture then has the vehicle where the agent's body is (issue 21 item 3, the
separation): its junction collision check, its FCD and its TraCI positions, with its
car following, right of way and signals unchanged (they go by lane positions).

Not near a lane change: there SUMO's own manoeuvre moves the vehicle sideways at the
agent's pace (:mod:`fleet.traffic.lane_changes`), and its start is read from the offset,
so the offset returns to the lane's centre first.
"""

from __future__ import annotations

import numpy as np

from fleet.fleet import Fleet, FleetState
from fleet.traffic.bodies import fronts
from fleet.traffic.lane_changes import next_lane_change
from fleet.traffic.lanes import RouteLanes
from fleet.traffic.sumo import SumoTraffic

#: A vehicle's offset is moved when the agent is this far [m] from it sideways (a call
#: saved on the straight lanes, where the path holds the centre line within centimetres).
SIDEWAYS_DEADBAND = 0.05


def follow_sideways(
    fleet: Fleet, lanes: RouteLanes, traffic: SumoTraffic, state: FleetState, idx, lane_width
) -> None:
    """Agents ``idx`` (on the road) have their vehicles' lateral offsets moved to their
    front bumpers', as far as the body stays on its lane (``lane_width`` [m], by lane of
    ``lanes``), or back to the centre line where a lane change is near or under way.

    A body over its lane's edge is, to SUMO with ``--lanechange.duration``, a lane change
    under way: it gets a shadow on the next lane, which that lane's vehicles brake for
    (unbounded offsets: Ingolstadt's arrivals fell from 715 to 318 of SUMO alone's 720)."""
    if not len(idx):
        return
    a = state.agents
    h = a.heading[idx]
    fx, fy = fronts(a.x[idx], a.y[idx], h, traffic.front_offset[idx])
    dx, dy = fx - traffic.position[idx, 0], fy - traffic.position[idx, 1]
    left = -dx * np.sin(h) + dy * np.cos(h)  # the agent left of its vehicle [m]
    now = traffic.lateral[idx]
    changing = (next_lane_change(fleet, lanes, state)[idx] >= 0) | (traffic.maneuver[idx] >= 0)
    room = np.maximum(0.5 * (lane_width[lanes.stretch_lane[state.stretch[idx]]] - traffic.width[idx]), 0.0)
    wanted = np.where(changing, 0.0, np.clip(now + left, -room, room))
    move = np.where(changing, now != 0.0, np.abs(wanted - now) > SIDEWAYS_DEADBAND)
    move &= np.isfinite(wanted) & ~traffic.gone[idx]
    traffic.set_lateral_offsets(idx[move], wanted[move])
