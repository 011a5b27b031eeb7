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

import math

import numpy as np

from fleet.fleet import Fleet, FleetState
from fleet.jit import kernel
from fleet.traffic.lane_changes import nearest_change
from fleet.traffic.lanes import RouteLanes
from fleet.traffic.sumo import SumoTraffic

#: A vehicle's offset is moved when the agent is this far [m] from it sideways (a call
#: saved on the straight lanes, where the path holds the centre line within centimetres).
SIDEWAYS_DEADBAND = 0.05


def follow_sideways(traffic: SumoTraffic, fleet: Fleet, lanes: RouteLanes, state: FleetState, idx,
                    left, stretch_width) -> None:  # fmt: skip
    """Agents ``idx`` (on the road), each ``left`` [m] of its vehicle's front bumper across
    its heading, have their vehicles' lateral offsets moved to their front bumpers', as far
    as the body stays on its lane and the next (``stretch_width`` [m], the width of each
    stretch's lane), or back to the centre line where a lane change is near
    (:func:`~fleet.traffic.lane_changes.nearest_change`) or under way; one compiled pass
    (:func:`_sideways_targets`), then a libsumo call for each vehicle that moves.

    A body over its lane's edge is, to SUMO with ``--lanechange.duration``, a lane change
    under way: it gets a shadow on the next lane, which that lane's vehicles brake for
    (unbounded offsets: Ingolstadt's arrivals fell from 715 to 318 of SUMO alone's 720)."""
    if not len(idx):
        return
    wanted = np.empty(len(idx))
    move = np.zeros(len(idx), np.bool_)
    _sideways_targets(np.asarray(idx, np.int64), np.asarray(left, float), traffic.lateral, traffic.width,
                      traffic.maneuver, traffic.gone, state.stretch, fleet.stretch_last, fleet.route_of_agent,
                      lanes.stretch_second_lane, stretch_width, SIDEWAYS_DEADBAND, wanted, move)  # fmt: skip
    if move.any():
        traffic.set_lateral_offsets(idx[move], wanted[move])


@kernel
def _sideways_targets(idx, left, lateral, width, maneuver, gone, stretch, stretch_last, route_of_agent,
                      second_lane, stretch_width, deadband, wanted, move):  # fmt: skip
    """Each agent ``idx[n]``'s vehicle's wanted lateral offset [m] (SUMO's left: +): its
    offset now plus the agent's sideways gap ``left[n]`` from it, clipped to the lane's
    room; and whether to ``move`` it there."""
    for n in range(idx.size):
        i = idx[n]
        k = stretch[i]
        changing = maneuver[i] >= 0 or nearest_change(k, stretch_last[route_of_agent[i]], second_lane) >= 0
        if changing:
            wanted[n] = 0.0
            move[n] = lateral[i] != 0.0 and not gone[i]
            continue
        # The lane ahead too: the front bumper, which SUMO places, may be on it already.
        lane_width = min(stretch_width[k], stretch_width[min(k + 1, stretch_last[route_of_agent[i]])])
        room = max(0.5 * (lane_width - width[i]), 0.0)
        target = min(max(lateral[i] + left[n], -room), room)
        wanted[n] = target
        move[n] = math.isfinite(target) and abs(target - lateral[i]) > deadband and not gone[i]
