"""SUMO's side of the coupling: libsumo started in-process, and each agent's vehicle
commanded and read back.

:class:`SumoTraffic` is the only place that calls libsumo during a coupled run: the
speeds asked for (``setSpeed``, with every SUMO safety check on), the lane changes
requested (``changeLane``), the resyncs (``moveTo``, behind the guard of
:meth:`SumoTraffic.resync_refusal`), and one SUMO step with each vehicle's speed, odometer
and front bumper read back by getters (libsumo's subscriptions slow SUMO's own step more
than the calls cost). What it says in SUMO's terms (lane ids, lane positions) the
caller gets from :mod:`fleet.traffic.lanes`; the step's recipe is
:mod:`fleet.traffic.coupled`.

libsumo holds one simulation per process: parallel runs use processes.
"""

from __future__ import annotations

import math
import time
from collections import Counter, deque
from dataclasses import dataclass, field
from pathlib import Path as FsPath

import numpy as np

from fleet.traffic.contacts import SumoCollisions


class TrafficError(ValueError):
    """SUMO refused a scenario or failed during a run; the message names the cause."""


@dataclass
class StepEvents:
    """What one SUMO step reported for the agents (indices into the agent arrays)."""

    time: float  # SUMO's clock after the step [s]
    departed: np.ndarray
    arrived: np.ndarray
    cap: np.ndarray  # the speed SUMO plans for each agent's vehicle [m/s]; inf if none


#: SUMO's lane changes take this long [s] (``--lanechange.duration``), alone as coupled:
#: the vehicle occupies both lanes meanwhile, as an agent on its S-curve does (a 40 m
#: change at 13.9 m/s takes 2.9 s). Agents' vehicles change at their agent's pace.
LANE_CHANGE_DURATION = 3.0


@dataclass
class SumoRun:
    """The files and options of one coupled run."""

    net_file: FsPath
    route_file: FsPath
    additional_files: list[FsPath] = field(default_factory=list)
    begin: float = 0.0
    end: float = math.inf
    dt: float = 0.1
    seed: int = 0
    fcd_file: FsPath | None = None
    tripinfo_file: FsPath | None = None
    lane_change_duration: float = LANE_CHANGE_DURATION

    def arguments(self) -> list[str]:
        args = ["sumo", "-n", str(self.net_file), "-r", str(self.route_file)]
        if self.additional_files:
            args += ["-a", ",".join(str(f) for f in self.additional_files)]
        args += ["--begin", f"{self.begin:g}", "--step-length", f"{self.dt:g}", "--seed", str(self.seed)]
        if math.isfinite(self.end):
            args += ["--end", f"{self.end:g}"]
        args += ["--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true"]
        args += ["--collision.action", "warn", "--collision.check-junctions", "true"]
        # Positions advance by the mean of the old and new speeds, as the agents' do.
        args += ["--step-method.ballistic", "true"]
        if self.lane_change_duration > 0:
            args += ["--lanechange.duration", f"{self.lane_change_duration:g}"]
        if self.fcd_file is not None:
            args += ["--fcd-output", str(self.fcd_file)]
        if self.tripinfo_file is not None:
            args += ["--tripinfo-output", str(self.tripinfo_file)]
        return args


def first_line(exc: BaseException) -> str:
    """The first line of an error SUMO raised (its messages run on), or the error's type."""
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


class Journal:
    """What a run reports as it goes: its phase, SUMO's time against the window, the
    vehicles on the road, the steps made and the last SUMO calls (each stamped with SUMO's
    time), for the progress display and a crash's record. This one keeps them in memory;
    the sweep's runner mirrors them where they outlive a crashed process."""

    def __init__(self, keep: int = 24):
        self.calls: deque[str] = deque(maxlen=keep)
        self.current_phase = ""
        self.time, self.begin, self.end = math.nan, math.nan, math.nan
        self.vehicles = self.steps = 0

    def phase(self, name: str) -> None:
        self.current_phase = name

    def window(self, begin: float, end: float) -> None:
        self.begin, self.end = begin, end

    def step(self, sumo_time: float, vehicles: int) -> None:
        self.time, self.vehicles, self.steps = sumo_time, vehicles, self.steps + 1

    def call(self, text: str) -> None:
        self.calls.append(f"t={self.time:.2f} {text}")


#: The distance feedback's time constant [s]: a gap between vehicle and agent closes in about this.
SYNC_TIME = 1.0
#: A vehicle this far [m] from its agent along the route is put back at the agent.
RESYNC_DISTANCE = 3.0
#: How fast [s] the odometers are trued up to the bodies' positions
#: (:meth:`fleet.traffic.coupled.CoupledFleet._front_feedback`): an
#: offset the lane maps cannot see fades in about this.
TRUE_UP_TIME = 2.0
#: Trued up only where the agent's front is this close [m] sideways to its vehicle's, on a
#: lane (not a junction's) and not in a lane change: there its heading is the lane's.
TRUE_UP_LATERAL = 0.3
#: ... and where both move faster than this [m/s].
TRUE_UP_SPEED = 2.0
#: SUMO's lane-change mode for agents: TraCI requests only, respecting others' gaps and
#: adapting speed to fulfil them (bits 8-9 = 2); no changes of SUMO's own.
AGENT_LANE_CHANGE_MODE = 2 << 8
#: SUMO's default lane-change mode (its own strategic, cooperative, speed-gain and keep-right
#: changes), for a vehicle handed back to SUMO.
SUMO_LANE_CHANGE_MODE = 0b011001010101


#: The libsumo vehicle functions the loop calls for every vehicle each step, bound once
#: (:func:`vehicle_function`) when SUMO starts.
PER_VEHICLE_CALLS = ("getPosition", "getSpeed", "getDistance", "getAngle", "setSpeed",
                     "getLateralLanePosition", "setLateralLanePosition")  # fmt: skip

#: SUMO gives a vehicle off the road (teleporting) this position (``INVALID_DOUBLE_VALUE``, -2^30 m).
INVALID_COORDINATE = -1e9
#: SUMO's lateral speed [m/s] while it waits for the agent's S-curve, and at most.
MIN_SPEED_LAT = 0.01
MAX_SPEED_LAT = 5.0
#: A lateral offset [m] that shows SUMO has begun the manoeuvre (it moves at MIN_SPEED_LAT at first).
MANEUVER_STARTED = 1e-4


class SumoTraffic:
    """The SUMO side of a coupled fleet.

    Args:
        run: the files and options SUMO starts with.
        agent_ids: the SUMO vehicle id of each agent (index ``i`` is agent ``i``).
        front_offset: rear axle to front bumper of each agent [m].
        length, width: each agent's body [m].
    """

    def __init__(self, run: SumoRun, agent_ids, front_offset, length, width, journal=None, placed=None):
        self.run = run
        self.journal = Journal() if journal is None else journal
        self.agent_ids = list(agent_ids)
        self.id_array = np.array(self.agent_ids, dtype=object)  # for gathering by index
        self.index = {vid: i for i, vid in enumerate(self.agent_ids)}
        n = len(self.agent_ids)
        self.front_offset = np.broadcast_to(np.asarray(front_offset, float), (n,)).copy()
        self.length = np.broadcast_to(np.asarray(length, float), (n,)).copy()
        self.width = np.broadcast_to(np.asarray(width, float), (n,)).copy()
        self.speed = np.full(n, np.inf)  # each agent's vehicle's speed after the last step [m/s]
        self.distance = np.zeros(n)  # its distance along the route [m]
        self.distance_before = np.zeros(n)  # the same, before the last step
        self.position = np.full((n, 2), np.nan)  # its front bumper [m] after the last step
        # Agents whose demand sets departPos or departSpeed: placed where SUMO inserts them.
        self.placed = np.zeros(n, bool) if placed is None else np.asarray(placed, bool)
        self.inserted = np.zeros(n, bool)  # SUMO has inserted the agent's vehicle
        self.maneuver = np.full(n, -1, np.int64)  # the lane-change stretch SUMO is steered through
        self.change_side = np.zeros(n)  # +1: that change goes left, -1 right
        self.lateral = np.zeros(n)  # the lateral offset on its lane last given to each vehicle [m]
        self.emergency_decel = np.full(n, 9.0)  # each vehicle's, read at insertion [m/s^2]
        self.odometer_zero = np.full(n, np.nan)  # the agent's route distance at insertion [m]
        self.background: dict[str, tuple[float, float]] = {}  # id -> (length, width)
        self.lost = np.zeros(n, bool)  # SUMO removed the agent's vehicle before it arrived
        self.gone = np.zeros(n, bool)  # the agent's vehicle has left SUMO (arrived or removed)
        self.resyncs = 0
        self.resyncs_refused: Counter = Counter()  # resyncs the guard did not make, by reason
        self.vehicle_steps = 0  # vehicles in SUMO, summed over steps
        self.stages = StageClock()
        self.teleports = 0
        self.sumo_collisions = SumoCollisions()
        self.sumo = None
        self.call: dict = {}  # libsumo's per-vehicle functions by name, bound when SUMO starts

    # -- lifecycle ----------------------------------------------------------------------

    def __enter__(self):
        self.journal.phase("starting SUMO")
        self.sumo = start_with(self.run, [])
        self.errors = self.sumo.TraCIException
        self.journal.window(self.run.begin, self.run.end)
        self.journal.phase("running")
        s = self.sumo
        s.simulation.subscribe(
            [s.VAR_DEPARTED_VEHICLES_IDS, s.VAR_ARRIVED_VEHICLES_IDS, s.VAR_TELEPORT_STARTING_VEHICLES_IDS]
        )
        self.call = {name: vehicle_function(s, name) for name in PER_VEHICLE_CALLS}
        return self

    def __exit__(self, *exc):
        if self.sumo is not None:
            self.sumo.close()
            self.sumo = None
        return False

    # -- one step -------------------------------------------------------------------------

    def command(self, idx, wish, route_distance) -> np.ndarray:
        """Stage 1 for agents ``idx`` on the road: each vehicle asks for ``wish`` [m/s],
        more when it is behind the agent's ``route_distance`` [m] and less when ahead (the
        agent's cap does the same the other way, so a gap closes from both sides). Returns
        the agents whose vehicles are more than :data:`RESYNC_DISTANCE` off, for
        :meth:`resync`."""
        behind = self.lead(idx, route_distance)
        far = np.abs(behind) > RESYNC_DISTANCE
        ask = np.maximum(wish + np.where(far, 0.0, behind) / SYNC_TIME, 0.0)
        set_speed = self.call["setSpeed"]
        for i, v in zip(np.asarray(idx).tolist(), ask.tolist()):
            try:
                set_speed(self.agent_ids[i], v)
            except self.errors:  # SUMO no longer has the vehicle
                self.lost[i] = self.gone[i] = True
        self.journal.call(f"vehicle.setSpeed x {len(ask)}")
        return np.asarray(idx)[far]

    def lead(self, idx, route_distance, odometer=None) -> np.ndarray:
        """How far [m] agents ``idx``'s fronts, at ``route_distance`` along their routes, are
        ahead of their vehicles by the lane maps: less the odometer's zero and SUMO's
        odometer (``odometer``, by default after the last step; negative: behind)."""
        odometer = self.distance if odometer is None else odometer
        return route_distance - self.odometer_zero[idx] - odometer[idx]

    def resync(self, idx, lanes, pos) -> None:
        """Put agents ``idx``'s vehicles, far from their agents, back at them (a stall): at
        ``pos`` [m] on ``lanes``, where each agent's front bumper is, if
        :meth:`resync_refusal` finds it safe; a refused move is counted by reason."""
        for i, lane, p in zip(np.asarray(idx).tolist(), lanes, np.asarray(pos).tolist()):
            vid = self.agent_ids[i]
            try:
                refused = self.resync_refusal(i, lane, p)
                if refused is None:
                    self.journal.call(f"vehicle.moveTo({vid!r}, {lane!r}, {p:.2f})")
                    self.sumo.vehicle.moveTo(vid, lane, p)
                    self.resyncs += 1
                    self.odometer_zero[i] = np.nan  # a move restarts SUMO's distance: zero it again
            except self.errors as exc:
                refused = f"SUMO refused: {first_line(exc)}"[:60]
            if refused is not None:
                self.resyncs_refused[refused] += 1

    def resync_refusal(self, i: int, lane: str, pos: float) -> str | None:
        """Why agent ``i``'s vehicle must not be moved to ``pos`` [m] on ``lane``, or ``None``.

        The guard against a SUMO 1.28 crash: a ``moveTo`` of a vehicle in a continuous
        lane change (``--lanechange.duration`` > 0) to a position clamped to its lane's end
        lands it on the junction's internal lane mid-manoeuvre, and a second such move, then
        a sideways step, segfaults SUMO. So a vehicle is never moved while it changes lanes
        (SUMO has moved it sideways since pathfleet last set its lateral offset) or while it
        is on a junction's internal lane,
        never to a position off the lane, and never into a gap SUMO's own insertion would
        refuse (a vehicle on the lane within a car length and its gap)."""
        vehicle = self.sumo.vehicle
        vid = self.agent_ids[i]
        if self.maneuver[i] >= 0 or self._moved_by_sumo(i, vehicle.getLateralLanePosition(vid)):
            return "in a lane change"
        if vehicle.getLaneID(vid).startswith(":") or lane.startswith(":"):
            return "on a junction"
        if not 0.0 <= pos <= self.sumo.lane.getLength(lane):
            return "off the lane"
        gap = self.length[i] + vehicle.getMinGap(vid)
        for other in self.sumo.lane.getLastStepVehicleIDs(lane):
            if other != vid and abs(vehicle.getLanePosition(other) - pos) < gap + vehicle.getLength(other):
                return "no gap"
        return None

    def advance(self) -> StepEvents:
        """One SUMO step, and what it reported (stage 2)."""
        s = self.sumo
        self.journal.call("simulationStep()")
        try:
            s.simulationStep()
        except (s.TraCIException, s.FatalTraCIError) as exc:
            when = f"t = {s.simulation.getTime():g} s"
            raise TrafficError(f"SUMO failed at {when}: {first_line(exc)}") from None
        sim = s.simulation.getSubscriptionResults()
        departed = self._departures(sim.get(s.VAR_DEPARTED_VEHICLES_IDS, ()))
        arrived = self._arrivals(sim.get(s.VAR_ARRIVED_VEHICLES_IDS, ()))
        teleported = sim.get(s.VAR_TELEPORT_STARTING_VEHICLES_IDS, ())
        self.teleports += len(teleported)
        self._hand_back(teleported)
        self.sumo_collisions.add(s.simulation.getCollisions())
        self.distance_before = self.distance.copy()  # where the vehicles were as the agents are now
        self._read_agents()
        vehicles = s.vehicle.getIDCount()
        self.vehicle_steps += vehicles
        self.journal.step(s.simulation.getTime(), vehicles)
        return StepEvents(s.simulation.getTime(), departed, arrived, self.speed.copy())

    def _read_agents(self) -> None:
        """Front bumper, speed and odometer of each agent's vehicle in SUMO
        (:func:`read_vehicles`); a vehicle SUMO no longer has keeps its last values."""
        idx = np.flatnonzero(self.inserted & ~self.gone)
        getters = [self.call[name] for name in ("getPosition", "getSpeed", "getDistance")]
        kept, position, (speed, distance) = read_vehicles(self.id_array[idx].tolist(), getters, self.errors)
        idx = idx[kept]
        self.position[idx], self.speed[idx], self.distance[idx] = position, speed, distance

    def _departures(self, ids) -> np.ndarray:
        s = self.sumo
        agents = []
        for vid in ids:
            i = self.index.get(vid)
            if i is None:
                self.background[vid] = (s.vehicle.getLength(vid), s.vehicle.getWidth(vid))
            else:
                agents.append(i)
                self.inserted[i] = True
                self.emergency_decel[i] = s.vehicle.getEmergencyDecel(vid)
                s.vehicle.setLaneChangeMode(vid, AGENT_LANE_CHANGE_MODE)
        return np.asarray(agents, dtype=np.int64)

    def _hand_back(self, ids) -> None:
        """Agents whose vehicles SUMO teleports (stuck past ``--time-to-teleport``) end
        there as ``lost``; SUMO drives their vehicles on as its own, as it would alone, so
        the scenario's arrivals stay SUMO's."""
        s = self.sumo
        for vid in ids:
            i = self.index.get(vid)
            if i is None or self.gone[i]:
                continue
            self.lost[i] = self.gone[i] = True
            self.speed[i] = np.inf
            self.background[vid] = (float(self.length[i]), float(self.width[i]))
            try:
                s.vehicle.setSpeed(vid, -1)  # SUMO's car following again
                s.vehicle.setLaneChangeMode(vid, SUMO_LANE_CHANGE_MODE)
                self.journal.call(f"handed {vid!r} back to SUMO (teleported)")
            except self.errors:  # SUMO no longer has the vehicle
                self.background.pop(vid, None)

    def _arrivals(self, ids) -> np.ndarray:
        agents = []
        for vid in ids:
            i = self.index.get(vid)
            if i is None or vid in self.background:
                self.background.pop(vid, None)
            elif not self.gone[i]:
                agents.append(i)
                self.gone[i] = True
                self.speed[i] = np.inf
        return np.asarray(agents, dtype=np.int64)

    def insertions(self, idx):
        """Agents ``idx``'s vehicles' front lane positions [m] and speeds [m/s] as SUMO
        inserted them (read for departures that SUMO placed by the demand's own rules)."""
        vehicle = self.sumo.vehicle
        ids = [self.agent_ids[i] for i in np.asarray(idx).tolist()]
        positions = np.array([vehicle.getLanePosition(v) for v in ids])
        return positions, np.array([vehicle.getSpeed(v) for v in ids])

    def lane_widths(self, lanes) -> np.ndarray:
        """The widths [m] of ``lanes`` (SUMO lane ids)."""
        return np.array([self.sumo.lane.getWidth(lane) for lane in lanes], float)

    def finished(self) -> bool:
        """SUMO has no vehicle on the road or still to insert."""
        return self.sumo.simulation.getMinExpectedNumber() == 0

    def lane_states(self, idx):
        """Agents ``idx``'s vehicles' lane indices and lateral offsets on them [m] (a change
        under way), read for agents near a lane change only (-1 if SUMO no longer has it)."""
        lane, lateral = np.full(len(idx), -1, np.int64), np.zeros(len(idx))
        for n, i in enumerate(np.asarray(idx).tolist()):
            try:
                vid = self.agent_ids[i]
                lane[n], lateral[n] = (
                    self.sumo.vehicle.getLaneIndex(vid),
                    self.sumo.vehicle.getLateralLanePosition(vid),
                )
            except self.errors:  # SUMO no longer has the vehicle: lane -1
                continue
        return lane, lateral

    def request_lane(self, i: int, lane_index: int, stretch: int, lane_now: int) -> None:
        """Ask SUMO to move agent ``i``'s vehicle to ``lane_index`` of its edge, when its
        gaps allow (SUMO's own check), for the lane change of its path's ``stretch``."""
        self.maneuver[i] = stretch
        self.change_side[i] = 1.0 if lane_index > lane_now else -1.0  # SUMO's left: +
        self.journal.call(f"vehicle.changeLane({self.agent_ids[i]!r}, {lane_index}, 1e6)")
        try:
            self.sumo.vehicle.setMaxSpeedLat(self.agent_ids[i], MIN_SPEED_LAT)
            self.sumo.vehicle.changeLane(self.agent_ids[i], lane_index, 1e6)
        except self.errors:  # SUMO no longer has the vehicle; its arrival ends the agent
            self.maneuver[i] = -1

    def front_poses(self, idx):
        """SUMO's front bumpers ``(x, y)`` [m] and headings [rad] of agents ``idx``'s
        vehicles (only agents in a lane change need them: read one by one)."""
        out = np.zeros((3, len(idx)))
        for n, i in enumerate(np.asarray(idx).tolist()):
            try:
                x, y = self.sumo.vehicle.getPosition(self.agent_ids[i])
                out[:, n] = x, y, math.radians(90.0 - self.sumo.vehicle.getAngle(self.agent_ids[i]))
            except self.errors:  # SUMO no longer has the vehicle
                out[:, n] = np.nan
        return out

    def set_lateral_offsets(self, idx, offset) -> None:
        """Agents ``idx``'s vehicles moved sideways to ``offset`` [m] from their lanes' centre
        lines (SUMO's left: +; ``setLateralLanePosition``, which SUMO keeps from lane to lane
        and through a ``moveTo``). A vehicle SUMO has moved sideways itself since its offset
        was last set (a lane change of its own still under way) is left as it is, its
        offset noted, until SUMO is done."""
        lateral_of, set_lateral = self.call["getLateralLanePosition"], self.call["setLateralLanePosition"]
        moved = 0
        for i, lat in zip(np.asarray(idx).tolist(), np.asarray(offset).tolist()):
            vid = self.agent_ids[i]
            try:
                now = lateral_of(vid)
                if self._moved_by_sumo(i, now):
                    self.lateral[i] = now
                    continue
                set_lateral(vid, lat)
                self.lateral[i] = lat
                moved += 1
            except self.errors:  # SUMO no longer has the vehicle; its arrival ends the agent
                continue
        if moved:
            self.journal.call(f"vehicle.setLateralLanePosition x {moved}")

    def _moved_by_sumo(self, i: int, lateral_now: float) -> bool:
        """Whether SUMO has moved agent ``i``'s vehicle sideways (a lane change of its own)
        since pathfleet last set its lateral offset."""
        return abs(lateral_now - self.lateral[i]) > MANEUVER_STARTED

    def set_lateral_speed(self, idx, speed) -> None:
        """The lateral speed [m/s] of agents ``idx``'s vehicles in their lane changes."""
        for i, v in zip(np.asarray(idx).tolist(), np.asarray(speed).tolist()):
            try:
                self.sumo.vehicle.setMaxSpeedLat(self.agent_ids[i], v)
            except self.errors:  # SUMO no longer has the vehicle; its arrival ends the agent
                self.maneuver[i] = -1
        if len(idx):
            self.journal.call(f"vehicle.setMaxSpeedLat x {len(idx)}")

    def remove(self, idx) -> None:
        """Take agents' vehicles out of SUMO, as arrived (pathfleet's end came first)."""
        for i in np.asarray(idx).tolist():
            self.journal.call(f"vehicle.remove({self.agent_ids[i]!r})")
            try:
                self.sumo.vehicle.remove(self.agent_ids[i], self.sumo.REMOVE_ARRIVED)
            except self.errors:  # already gone
                self.journal.call(f"{self.agent_ids[i]!r} was gone already")
            self.gone[i] = True
            self.speed[i] = np.inf

    def lane_id(self, vid: str) -> str:
        """A vehicle's lane (``""`` if it has just left SUMO)."""
        try:
            return self.sumo.vehicle.getLaneID(vid)
        except self.errors:
            return ""

    def time(self) -> float:
        """SUMO's clock [s]."""
        return self.sumo.simulation.getTime()

    def background_fronts(self):
        """Background vehicles' front bumpers, headings [rad], lengths, widths, speeds and
        ids, as SUMO has them now (:func:`read_vehicles`: one off the road is left out)."""
        ids = list(self.background)
        getters = [self.call[name] for name in ("getPosition", "getAngle", "getSpeed")]
        kept, position, (sumo_angle, v) = read_vehicles(ids, getters, self.errors)
        ids = [ids[k] for k in kept.tolist()]
        dims = np.array([self.background[vid] for vid in ids], float).reshape(-1, 2)
        x, y = position.T
        return x, y, np.radians(90.0 - sumo_angle), dims[:, 0], dims[:, 1], v, np.array(ids, dtype=object)


def vehicle_function(sumo, name: str):
    """libsumo's ``vehicle.<name>`` as its compiled function, without the Python wrapper
    libsumo puts around it (a Python call less per vehicle and value, a fifth of a read's
    cost: issue 23); the wrapper where there is no compiled one (TraCI)."""
    native = getattr(getattr(sumo, "_libsumo", None), f"vehicle_{name}", None)
    return getattr(sumo.vehicle, name) if native is None else native


def read_vehicles(ids: list, getters, errors) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each vehicle's values by ``getters`` (libsumo's, the position's first, then one value
    each): which of ``ids`` SUMO has on the road (indices), their positions ``(k, 2)`` and
    the other values ``(len(getters), k)``. Read a value at a time for all the vehicles,
    not a vehicle at a time (no tuple per vehicle).

    Getters, one call a value, not subscriptions: SUMO computes every subscribed value
    inside its own step, and on ``town`` at 1,000 vehicles three variables subscribed for
    every vehicle made that step 2.4 times as slow; the same values by getters cost a
    third of that (``benchmarks/sumo_reads.py``). A vehicle that has left SUMO (``errors``)
    or is teleporting (at SUMO's invalid position) is left out."""
    try:
        columns, kept = [[get(vid) for vid in ids] for get in getters], np.arange(len(ids))
    except errors:  # one has left SUMO unannounced: read the others one by one
        columns, kept = [[] for _ in getters], []
        for k, vid in enumerate(ids):
            try:
                row = [get(vid) for get in getters]
            except errors:
                continue
            for column, value in zip(columns, row):
                column.append(value)
            kept.append(k)
        kept = np.asarray(kept, dtype=np.int64)
    position = np.array(columns[0], float).reshape(len(kept), 2)
    values = np.array(columns[1:], float).reshape(len(getters) - 1, len(kept))
    on_road = position[:, 0] > INVALID_COORDINATE
    if on_road.all():  # the usual step: none teleporting
        return kept, position, values
    return kept[on_road], position[on_road], values[:, on_road]


class StageClock:
    """Wall time [s] of each stage of the coupled loop, summed over its steps
    (``benchmarks/traffic.py`` prints them): :meth:`lap` charges the time since the last
    lap to a stage."""

    def __init__(self):
        self.seconds: dict[str, float] = {}
        self.start()

    def start(self) -> None:
        """Time from now (the loop's first step)."""
        self._last = time.perf_counter()

    def lap(self, stage: str) -> None:
        now = time.perf_counter()
        self.seconds[stage] = self.seconds.get(stage, 0.0) + now - self._last
        self._last = now


def start_with(run: SumoRun, extra: list[str]):
    """Start SUMO with a run's options and ``extra`` ones; its refusal is one line."""
    import libsumo

    try:
        libsumo.start(run.arguments() + extra)
    except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:  # the text is SUMO's
        raise TrafficError(f"{run.route_file}: SUMO refused the scenario: {first_line(exc)}") from None
    return libsumo
