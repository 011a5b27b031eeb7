"""SUMO alone on the same files and options as a coupled run: the peer a traffic engineer
checks the co-simulation against, measured the way a coupled run measures itself."""

from __future__ import annotations

import numpy as np

from fleet.traffic.bodies import centres, overlapping_pairs, pair_names
from fleet.traffic.contacts import SumoCollisions
from fleet.traffic.lanes import edge_and_index
from fleet.traffic.sumo import SumoRun, read_vehicles, start_with, vehicle_function


def run_alone(run: SumoRun, fcd_file, max_steps: int, measure: bool = False, extra=()) -> dict:
    """SUMO alone on the same files and options as a coupled run (the peer a traffic
    engineer checks against), writing its FCD if ``fcd_file``; returns its totals. With
    ``measure`` it also measures what a coupled run reports, the same way: each vehicle's
    travel time (``durations``: arrival less actual departure, as tripinfo's), the vehicles
    departed, the vehicle-km driven and the body-overlap episodes between vehicles
    (:func:`fleet.traffic.bodies.overlapping_pairs` on SUMO's poses). ``extra``: more SUMO options."""
    sumo = start_with(run, [*extra, *(["--fcd-output", str(fcd_file)] if fcd_file else [])])
    teleports = steps = vehicle_steps = 0
    collisions = SumoCollisions()
    bodies = _AloneBodies(sumo, run.dt) if measure else None
    try:
        while steps < max_steps and sumo.simulation.getMinExpectedNumber() > 0:
            sumo.simulationStep()
            teleports += sumo.simulation.getStartingTeleportNumber()
            collisions.add(sumo.simulation.getCollisions())
            vehicle_steps += sumo.vehicle.getIDCount()
            steps += 1
            if bodies is not None:
                bodies.step()
    finally:
        sumo.close()
    totals = dict(
        teleports=teleports, sumo_collisions=collisions.episodes, sumo_collision_pairs=len(collisions.pairs),
        steps=steps, vehicle_steps=vehicle_steps,
    )  # fmt: skip
    return totals if bodies is None else {**totals, **bodies.totals()}


class _AloneBodies:
    """SUMO alone's vehicles, step by step: departures and arrivals, distance driven,
    body-overlap episodes and the lanes they drive (for :func:`run_alone`)."""

    def __init__(self, sumo, dt: float):
        self.sumo, self.dt = sumo, dt
        self.departed, self.durations, self.body = {}, {}, {}
        self.in_sumo: dict[str, None] = {}  # in insertion order
        self.overlapping: set = set()
        self.episodes, self.metres = 0, 0.0
        self.lanes: dict[str, dict[str, int]] = {}  # vehicle -> edge -> lane it left it from
        self._lane_count: dict[str, int] = {}

    def step(self) -> None:
        s = self.sumo
        now = s.simulation.getTime()
        for vid in s.simulation.getDepartedIDList():
            self.departed[vid] = now
            self.body[vid] = (s.vehicle.getLength(vid), s.vehicle.getWidth(vid))
            self.in_sumo[vid] = None
        for vid in s.simulation.getArrivedIDList():
            self.in_sumo.pop(vid, None)
            if vid in self.departed:
                self.durations[vid] = round(now - self.departed[vid], 6)
        ids = list(self.in_sumo)
        getters = [vehicle_function(s, name) for name in ("getPosition", "getAngle", "getSpeed")]
        kept, position, (sumo_angle, v) = read_vehicles(ids, getters, s.TraCIException)
        ids = [ids[k] for k in kept.tolist()]
        fx, fy = position.T
        heading = np.radians(90.0 - sumo_angle)
        self.metres += float(v.sum()) * self.dt
        dims = np.array([self.body[vid] for vid in ids]).reshape(-1, 2)
        cx, cy = centres(fx, fy, heading, dims[:, 0])
        now_pairs = set(pair_names(ids, *overlapping_pairs(cx, cy, heading, dims[:, 0], dims[:, 1])))
        self.episodes += len(now_pairs - self.overlapping)
        self.overlapping = now_pairs
        self._record_lanes(ids)

    def _record_lanes(self, ids) -> None:
        """Each vehicle's lane on each edge of more than one lane: the last it was on there,
        the lane it leaves the edge from (set beside the agents' paths' lanes by the runner)."""
        lane_of, count = self.sumo.vehicle.getLaneID, self._lane_count
        for vid in ids:
            lane = lane_of(vid)
            if not lane or lane[0] == ":":
                continue
            edge, index = edge_and_index(lane)
            lanes = count.get(edge)
            if lanes is None:
                lanes = count[edge] = self.sumo.edge.getLaneNumber(edge)
            if lanes > 1:
                self.lanes.setdefault(vid, {})[edge] = index

    def totals(self) -> dict:
        km = self.metres / 1000.0
        return {
            "durations": self.durations,
            "departed": len(self.departed),
            "arrived": len(self.durations),
            "overlap_events": self.episodes,
            "vehicle_km": km,
            "overlaps_per_1000_km": 1000.0 * self.episodes / km if km > 0 else float("nan"),
            "lanes": self.lanes,
        }
