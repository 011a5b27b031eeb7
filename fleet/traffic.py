"""SUMO as the traffic: each agent's SUMO vehicle in lockstep with the agent, in-process.

SUMO (through libsumo, no socket) runs the traffic: insertion, car following, right of
way, signals, lane changes and every background vehicle. pathfleet runs what SUMO does
not have: each agent's fitted path, thesis follower, speed profile, sensors and estimate.
SUMO drives each agent's vehicle along the agent's route, and the agent drives its
path with SUMO's speed as its cap, the two kept level by a distance feedback. One step of
the coupled fleet is this recipe:

1. :meth:`SumoTraffic.command`: each agent's vehicle asks for the speed the agent's own
   plan wants this step, corrected by how far the vehicle is behind or ahead of the
   agent (``setSpeed``, with every SUMO safety check on: leaders, right of way, signals).
   Before a lane change of its path the agent asks SUMO for it (``changeLane``, with
   SUMO's gap checks) and waits before the change until SUMO has made it.
2. :meth:`SumoTraffic.advance`: one SUMO step. SUMO inserts vehicles and moves all of
   them by its car following, right of way and signals: an agent's vehicle at the lower
   of its wish and what SUMO allows. Everything comes back in bulk through
   subscriptions.
3. The agents step with the speed SUMO gave each vehicle (less the distance feedback)
   as their cap: pathfleet's follower steers the path, senses and estimates; SUMO
   decides how fast. A vehicle more than :data:`RESYNC_DISTANCE` off its agent is put
   back at the agent (``moveTo``).

SUMO moves each vehicle itself, so its junction, link and leader bookkeeping stay its
own; it keeps vehicles on the lane's centre line, so pathfleet's own poses (a few
centimetres off it) are the agents' true poses, for the overlap check and in the FCD
output. SUMO's own lane changes are off for agents (only the agent's requests are made).

Body overlaps between any two vehicles (agents and background) are counted every step
as oriented rectangles (:mod:`fleet.bodies`); SUMO's own collision check stays on
(``--collision.action warn``) and its count is reported beside ours.

libsumo holds one simulation per process: parallel runs use processes.
"""

from __future__ import annotations

import json
import math
import time
from collections import Counter, deque
from dataclasses import dataclass, field, replace
from pathlib import Path as FsPath

import numpy as np

from fleet.bodies import centres, overlap_depths, overlapping_pairs, pair_names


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


def separation_quantiles(counts, largest: float) -> dict:
    """p50 and p99 (the upper edge of their bin) and the max of the binned separations [m]."""
    total = counts.sum()
    out = {"separation_max_m": float(largest)}
    for q in (50, 99):
        if total == 0:
            out[f"separation_p{q}_m"] = float("nan")
            continue
        k = int(np.searchsorted(np.cumsum(counts), q / 100 * total))
        out[f"separation_p{q}_m"] = float(SEPARATION_BINS[min(k, SEPARATION_BINS.size - 1)])
    return out


#: The distance feedback's time constant [s]: a gap between vehicle and agent closes in about this.
SYNC_TIME = 1.0
#: A vehicle this far [m] from its agent along the route is put back at the agent.
RESYNC_DISTANCE = 3.0
#: SUMO's lane-change mode for agents: TraCI requests only, respecting others' gaps and
#: adapting speed to fulfil them (bits 8-9 = 2); no changes of SUMO's own.
AGENT_LANE_CHANGE_MODE = 2 << 8
#: SUMO's default lane-change mode (its own strategic, cooperative, speed-gain and keep-right
#: changes), for a vehicle handed back to SUMO.
SUMO_LANE_CHANGE_MODE = 0b011001010101


class SumoTraffic:
    """The SUMO side of a coupled fleet.

    Args:
        run: the files and options SUMO starts with.
        agent_ids: the SUMO vehicle id of each agent (index ``i`` is agent ``i``).
        front_offset: rear axle to front bumper of each agent [m].
        length, width: each agent's body [m].
    """

    def __init__(self, run: SumoRun, agent_ids, front_offset, length, width, fcd_file=None, journal=None,
                 placed=None):  # fmt: skip
        self.run = run
        self.journal = Journal() if journal is None else journal
        self.fcd_file, self.fcd = fcd_file, None
        self.agent_ids = list(agent_ids)
        self._id_array = np.array(self.agent_ids, dtype=object)  # for gathering by index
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
        self.reported: dict = {}  # SUMO's subscription results of the last step
        self.maneuver = np.full(n, -1, np.int64)  # the lane-change stretch SUMO is steered through
        self.change_side = np.zeros(n)  # +1: that change goes left, -1 right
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
        self.separation = np.zeros(SEPARATION_BINS.size + 1, np.int64)  # agent-to-vehicle distances, binned
        self.separation_max = 0.0
        self.overlaps: dict[tuple[str, str], dict] = {}  # the pairs overlapping now: their episode
        self.overlap_records: list[dict] = []  # every overlap episode (OVERLAP_FIELDS), in order
        self.collision_events = 0
        self.agent_collisions = np.zeros(n, np.int64)
        self.sumo = None

    # -- lifecycle ----------------------------------------------------------------------

    def __enter__(self):
        self.journal.phase("starting SUMO")
        self.sumo = start_with(self.run, [])
        self.errors = self.sumo.TraCIException
        self.journal.window(self.run.begin, self.run.end)
        self.journal.phase("running")
        if self.fcd_file is not None:
            from fleet.fcd import FcdStream

            self.fcd = FcdStream(self.fcd_file)
        s = self.sumo
        s.simulation.subscribe(
            [s.VAR_DEPARTED_VEHICLES_IDS, s.VAR_ARRIVED_VEHICLES_IDS, s.VAR_TELEPORT_STARTING_VEHICLES_IDS]
        )
        return self

    def __exit__(self, *exc):
        if self.fcd is not None:
            self.fcd.close()
            self.fcd = None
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
        behind = route_distance - self.odometer_zero[idx] - self.distance[idx]
        far = np.abs(behind) > RESYNC_DISTANCE
        ask = np.maximum(wish + np.where(far, 0.0, behind) / SYNC_TIME, 0.0)
        set_speed = self.sumo.vehicle.setSpeed
        for i, v in zip(np.asarray(idx).tolist(), ask.tolist()):
            try:
                set_speed(self.agent_ids[i], v)
            except self.errors:  # SUMO no longer has the vehicle
                self.lost[i] = self.gone[i] = True
        self.journal.call(f"vehicle.setSpeed x {len(ask)}")
        return np.asarray(idx)[far]

    def resync(self, fleet, state, idx) -> None:
        """Put agents ``idx``'s vehicles, far from their agents, back at them (a stall),
        where :meth:`resync_refusal` finds it safe; a refused move is counted by reason."""
        if not len(idx):
            return
        lanes, pos = front_lanes(fleet, state, idx, self.front_offset[idx])
        for i, lane, p in zip(idx.tolist(), lanes, pos.tolist()):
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
        (SUMO reports it off its lane's centre) or while it is on a junction's internal lane,
        never to a position off the lane, and never into a gap SUMO's own insertion would
        refuse (a vehicle on the lane within a car length and its gap)."""
        vehicle = self.sumo.vehicle
        vid = self.agent_ids[i]
        if self.maneuver[i] >= 0 or abs(vehicle.getLateralLanePosition(vid)) > MANEUVER_STARTED:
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
        speed, dist, pos = s.VAR_SPEED, s.VAR_DISTANCE, s.VAR_POSITION
        self.distance_before = self.distance.copy()  # where the vehicles were as the agents are now
        self.reported = s.vehicle.getAllSubscriptionResults()
        self.vehicle_steps += len(self.reported)  # every vehicle is subscribed from its insertion
        index = self.index
        agents = [(i, values) for vid, values in self.reported.items()
                  if (i := index.get(vid)) is not None and speed in values]  # fmt: skip
        if agents:  # set in bulk: a numpy element set costs more than building the lists
            idx = [i for i, _ in agents]
            self.speed[idx] = [values[speed] for _, values in agents]
            self.distance[idx] = [values[dist] for _, values in agents]
            self.position[idx] = [values[pos] for _, values in agents]
        self.journal.step(s.simulation.getTime(), len(self.reported))
        return StepEvents(s.simulation.getTime(), departed, arrived, self.speed.copy())

    def _departures(self, ids) -> np.ndarray:
        s = self.sumo
        agents = []
        for vid in ids:
            i = self.index.get(vid)
            if i is None:
                self.background[vid] = (s.vehicle.getLength(vid), s.vehicle.getWidth(vid))
                s.vehicle.subscribe(vid, [s.VAR_POSITION, s.VAR_ANGLE, s.VAR_SPEED])
            else:
                agents.append(i)
                self.emergency_decel[i] = s.vehicle.getEmergencyDecel(vid)
                s.vehicle.subscribe(vid, [s.VAR_SPEED, s.VAR_DISTANCE, s.VAR_POSITION])  # read in bulk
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
                s.vehicle.subscribe(vid, [s.VAR_POSITION, s.VAR_ANGLE, s.VAR_SPEED])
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
                self.sumo.vehicle.unsubscribe(self.agent_ids[i])
                self.sumo.vehicle.remove(self.agent_ids[i], self.sumo.REMOVE_ARRIVED)
            except self.errors:  # already gone
                self.journal.call(f"{self.agent_ids[i]!r} was gone already")
            self.gone[i] = True
            self.speed[i] = np.inf

    # -- collisions -----------------------------------------------------------------------

    def count_overlaps(self, idx, x, y, heading, speed) -> None:
        """Body overlaps this step between any two vehicles: agents ``idx`` at their
        rear-axle poses, and every background vehicle where SUMO has it. An episode starts
        when a pair first overlaps and ends when it parts; it counts once, and its record
        (:data:`OVERLAP_FIELDS`) keeps its deepest penetration. The FCD output, if any, gets
        the same vehicles."""
        bx, by, bh, bl, bw, bv, background = self._background_fronts()
        names = np.concatenate([self._id_array[idx], background])
        f = self.front_offset[idx]
        fx = np.concatenate([x + f * np.cos(heading), bx])  # front bumpers, as SUMO places vehicles
        fy = np.concatenate([y + f * np.sin(heading), by])
        h, length = np.concatenate([heading, bh]), np.concatenate([self.length[idx], bl])
        width, v = np.concatenate([self.width[idx], bw]), np.concatenate([speed, bv])
        now_s = self.sumo.simulation.getTime()
        if self.fcd is not None:
            self.stages.lap("overlap check")
            self.fcd.step(now_s, names, fx, fy, h, v)
            self.stages.lap("FCD output")
        self._measure_separation(idx, fx[: len(idx)], fy[: len(idx)])
        cx, cy = centres(fx, fy, h, length)
        i, j = overlapping_pairs(cx, cy, h, length, width)
        if not i.size and not self.overlaps:  # nothing overlaps, nor did
            return
        depth = overlap_depths(cx, cy, h, length, width, i, j)
        vx, vy = v * np.cos(h), v * np.sin(h)
        relative = np.hypot(vx[i] - vx[j], vy[i] - vy[j])
        now = {}
        for pair, d, dv in zip(pair_names(names, i, j), depth.tolist(), relative.tolist()):
            episode = self.overlaps.get(pair) or self._open_episode(pair, now_s, dv)
            episode["depth_m"] = max(episode["depth_m"], d)
            episode["duration_s"] = now_s - episode["time_s"] + self.run.dt
            now[pair] = episode
        self.overlaps = now

    def _open_episode(self, pair, time_s: float, relative_speed: float) -> dict:
        """A new overlap episode's record: both vehicles, which are agents, their lanes."""
        agents = [vid in self.index for vid in pair]
        lanes = []
        for vid in pair:
            try:
                lanes.append(self.sumo.vehicle.getLaneID(vid))
            except self.errors:  # its vehicle has just left SUMO
                lanes.append("")
        record = dict(
            time_s=time_s, vehicle_a=pair[0], vehicle_b=pair[1], a_is_agent=agents[0], b_is_agent=agents[1],
            lane_a=lanes[0], lane_b=lanes[1], junction=any(lane.startswith(":") for lane in lanes),
            depth_m=0.0, duration_s=self.run.dt, relative_speed_mps=relative_speed,
        )  # fmt: skip
        self.overlap_records.append(record)
        self.collision_events += 1
        for vid in pair:
            k = self.index.get(vid)
            if k is not None:
                self.agent_collisions[k] += 1
        return record

    def _measure_separation(self, idx, fx, fy) -> None:
        """How far each agent's front bumper is from its SUMO vehicle's, binned."""
        sx, sy = self.position[idx, 0], self.position[idx, 1]
        gap = np.hypot(fx - sx, fy - sy)
        gap = gap[np.isfinite(gap) & ~self.gone[idx]]
        if gap.size:
            binned = np.searchsorted(SEPARATION_BINS, gap)
            self.separation += np.bincount(binned, minlength=self.separation.size)
            self.separation_max = max(self.separation_max, float(gap.max()))

    def _background_fronts(self):
        """Background vehicles' front bumpers, headings [rad], lengths, widths, speeds and
        ids as SUMO reported them."""
        s = self.sumo
        pos_key, angle_key, speed_key = s.VAR_POSITION, s.VAR_ANGLE, s.VAR_SPEED
        rows = [
            (vid, values[pos_key], values[angle_key], values[speed_key])
            for vid, values in self.reported.items()
            if vid in self.background and pos_key in values
        ]
        if not rows:
            return (*(np.zeros(0),) * 6, np.zeros(0, dtype=object))
        dims = np.array([self.background[r[0]] for r in rows])
        return (
            np.array([r[1][0] for r in rows]),
            np.array([r[1][1] for r in rows]),
            np.radians(90.0 - np.array([r[2] for r in rows])),
            dims[:, 0],
            dims[:, 1],
            np.array([r[3] for r in rows]),
            np.array([r[0] for r in rows], dtype=object),
        )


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


def run_coupled(fleet, state, steps: int, recorder):
    """The coupled loop (the module's recipe) for ``steps`` steps, or until no agent is on
    the road and SUMO has no vehicle left to run. Returns the final state and run totals;
    the stages' wall times are ``fleet.traffic.stages`` (:class:`StageClock`)."""
    traffic = fleet.traffic
    lap = traffic.stages.lap
    with traffic:
        traffic.stages.start()
        for _ in range(steps):
            lap("trace recording")
            idx = np.flatnonzero(fleet.on_road(state))
            front = state.agents.truth.s[idx] + traffic.front_offset[idx]
            distance = np.full(fleet.n, np.nan)  # each agent's front along its route, before the step [m]
            distance[idx] = fleet.route_distance(
                fleet.locate_stretch(state.stretch[idx], front, fleet.route_of_agent[idx]), front
            )
            # The agents' own plan, once: SUMO's wish now, and the agents' step below.
            planned = fleet.plan(state.agents, idx)
            lap("plan and route distances")
            far = traffic.command(idx, planned[0][idx], distance[idx])
            _steer_lane_changes(fleet, state, traffic)
            traffic.resync(fleet, state, far)
            lap("commands to SUMO")
            events = traffic.advance()
            lap("SUMO's step and subscriptions")
            state = _sumo_arrivals(state, events)
            if not fleet.on_road(state).any() and traffic.finished():
                break
            state = _start_departures(fleet, state, traffic, events.departed)
            planned = _unplanned(planned, events.departed)  # they plan from their start, in the step
            _start_odometers(fleet, state, traffic, events.departed)
            traffic.odometer_zero[events.departed[traffic.placed[events.departed]]] = np.nan  # after the step
            lap("insertions and arrivals")
            cap = _caps(traffic, events.cap, distance)
            _hold_for_lane_changes(fleet, state, cap)
            lap("caps and lane-change holds")
            entering = np.zeros(fleet.n, bool)
            entering[events.departed] = True
            clock = events.time - fleet.controller.dt  # the step SUMO just made started here
            state = fleet.step(state, entering, cap, clock, traffic.emergency_decel, planned)
            lap("agents' step")
            traffic.remove(np.flatnonzero(state.agents.arrived & ~traffic.gone))  # its end came first
            # A vehicle moved back to its agent: zero its distance now that both have stepped.
            _start_odometers(
                fleet, state, traffic, np.flatnonzero(np.isnan(traffic.odometer_zero) & fleet.on_road(state))
            )
            lap("insertions and arrivals")
            on_road = fleet.on_road(state)
            idx = np.flatnonzero(on_road)
            a = state.agents
            traffic.count_overlaps(idx, a.x[idx], a.y[idx], a.heading[idx], a.v[idx])
            state = replace(state, lost=state.lost | traffic.lost)
            lap("overlap check")
            recorder.add(state.agents, on_road, state.stretch)
    totals = {
        "teleports": traffic.teleports,
        "sumo_collisions": traffic.sumo_collisions.episodes,
        "sumo_collision_pairs": len(traffic.sumo_collisions.pairs),
        "sumo_collision_steps": traffic.sumo_collisions.steps,
        **separation_quantiles(traffic.separation, traffic.separation_max),
        "resyncs": traffic.resyncs,
        "resyncs_refused": int(sum(traffic.resyncs_refused.values())),
        "resyncs_refused_by_reason": json.dumps(dict(traffic.resyncs_refused.most_common())),
        "vehicle_steps": traffic.vehicle_steps,
    }
    return state, totals


def _start_departures(fleet, state, traffic, departed):
    """Agents whose vehicles SUMO inserted now start (:meth:`Fleet.place`): where they
    stand, or, inserted by their demand's ``departPos`` / ``departSpeed``, where SUMO put
    their vehicles (front bumper on the path's first lane) at SUMO's speed. A vehicle
    whose rear SUMO puts before the lane's start has its agent start at the start (the
    distance feedback closes the gap)."""
    if not departed.size:
        return state
    station = state.agents.truth.s[departed]
    speed = fleet.params.v_start[departed].copy()
    placed = traffic.placed[departed]
    if placed.any():
        idx = departed[placed]
        front, speed[placed] = traffic.insertions(idx)
        first = fleet.stretch_first[fleet.route_of_agent[idx]]
        # SUMO inserted them at the end of its step; the agents' step that follows ends there.
        at = fleet.station_at(first, front) - traffic.front_offset[idx] - speed[placed] * fleet.controller.dt
        station[placed] = np.maximum(at, 0.0)
    return fleet.place(state, departed, station, speed)


def _unplanned(planned, idx):
    """``planned`` with rows ``idx`` NaN: the fleet's step plans them afresh."""
    if not len(idx):
        return planned
    out = tuple(p.copy() for p in planned)
    for p in out:
        p[idx] = np.nan
    return out


def _start_odometers(fleet, state, traffic, departed) -> None:
    """Agents inserted (or moved back) now: their route distance where SUMO's distance
    for their vehicle is 0."""
    if not departed.size:
        return
    front = state.agents.truth.s[departed] + traffic.front_offset[departed]
    k = fleet.locate_stretch(state.stretch[departed], front, fleet.route_of_agent[departed])
    traffic.odometer_zero[departed] = fleet.route_distance(k, front) - traffic.distance[departed]


def _caps(traffic, speed, distance):
    """Each agent's cap: its vehicle's speed, less the distance feedback when the agent
    is ahead of its vehicle, more when behind (the vehicle has room ahead of it).
    ``distance`` is each agent's route distance before the step (NaN off the road): the
    agents have not stepped yet, so they are compared with where SUMO's vehicles were."""
    cap = speed.copy()
    idx = np.flatnonzero(np.isfinite(distance) & np.isfinite(traffic.odometer_zero) & ~traffic.gone)
    if idx.size:
        ahead = distance[idx] - traffic.odometer_zero[idx] - traffic.distance_before[idx]
        lead = np.clip(ahead, -RESYNC_DISTANCE, RESYNC_DISTANCE)
        cap[idx] = np.maximum(speed[idx] - lead / SYNC_TIME, 0.0)
    return cap


def _sumo_arrivals(state, events: StepEvents):
    """Agents SUMO arrived (their front passed the route's end) end there, at SUMO's time."""
    if not events.arrived.size:
        return state
    a = state.agents
    arrived, arrival = a.arrived.copy(), a.arrival_time.copy()
    fresh = events.arrived[~arrived[events.arrived]]
    arrived[fresh], arrival[fresh] = True, a.t
    times = state.arrival_time.copy()
    times[fresh] = events.time
    agents = replace(a, arrived=arrived, arrival_time=arrival, v=np.where(arrived, 0.0, a.v))
    return replace(state, agents=agents, arrival_time=times)


def front_lanes(fleet, state, idx, front_offset):
    """Each agent's front bumper as SUMO has it: the lane of its path there and the
    position on that lane."""
    s = state.agents.truth.s[idx] + front_offset
    k = fleet.locate_stretch(state.stretch[idx], s, fleet.route_of_agent[idx])
    return [fleet.lane_names[i] for i in fleet.stretch_lane[k].tolist()], fleet.lane_position(k, s)


def _hold_for_lane_changes(fleet, state, cap) -> None:
    """The agents' lane changes, made with SUMO's (stage 3's caps):

    * an agent with a lane change of its path within :data:`LOOK_AHEAD` stretches is
      capped to stop before it, until SUMO's vehicle has begun the change;
    * on the change's edge, within braking distance of it, the agent asks SUMO for the
      change (``changeLane`` with SUMO's gap checks; SUMO makes it when the target lane
      lets it in, as its own drivers would), with the lateral speed held near zero so
      that the agent's S-curve sets the pace (:func:`_steer_lane_changes`).
    """
    traffic, a = fleet.traffic, state.agents
    k = state.stretch
    last = fleet.stretch_last[fleet.route_of_agent]
    is_change = fleet.stretch_second_lane >= 0
    nxt = np.full_like(k, -1)
    for ahead in range(LOOK_AHEAD, 0, -1):  # the nearest change ahead wins
        cand = np.minimum(k + ahead, last)
        nxt = np.where((cand > k) & is_change[cand], cand, nxt)
    idx = np.flatnonzero(fleet.on_road(state) & (nxt >= 0))
    if not idx.size:
        return
    target = fleet.lane_number[fleet.stretch_lane[nxt[idx]]]
    lane_now, lateral = traffic.lane_states(idx)
    waiting = ~_change_begun(lane_now, lateral, target)
    idx, target, lane_now, change = idx[waiting], target[waiting], lane_now[waiting], nxt[idx[waiting]]
    v, amax = a.v[idx], fleet.params.amaxlon[idx]
    to_start = fleet.stretch_start[change] - a.truth.s[idx]
    braking = v**2 / (2.0 * amax) + v * REQUEST_LEAD_S + 1.0
    ask = (change == k[idx] + 1) & (to_start <= braking) & (traffic.maneuver[idx] != change)
    for i, lane, stretch, now in zip(idx[ask].tolist(), target[ask].tolist(), change[ask].tolist(),
                                     lane_now[ask].tolist()):  # fmt: skip
        traffic.request_lane(i, lane, stretch, now)
    stop = np.maximum(to_start - 0.5, 0.0)
    cap[idx] = np.minimum(cap[idx], np.maximum(np.sqrt(2.0 * amax * stop) - amax * fleet.controller.dt, 0.0))


def _change_begun(lane_now, lateral, target):
    """Whether SUMO's vehicle has begun (or made) the change to lane ``target``: it is on
    it, or on its neighbour and moving sideways towards it. A vehicle still finishing the
    change before (two in a row, one lane each) has not begun this one: it is a lane
    short, or moving back to its new lane's centre, away from the target."""
    toward = np.sign(target - lane_now) * lateral  # SUMO's lateral offset: left is +
    return (lane_now == target) | ((np.abs(target - lane_now) == 1) & (toward > MANEUVER_STARTED))


#: How many stretches ahead an agent looks for its path's next lane change: the change
#: starts a tenth of the way along its edge, just past a junction, so an agent coming
#: through the junction must already be able to stop before it.
LOOK_AHEAD = 3
#: The agent asks SUMO for a change this long [s] before its braking distance runs out.
REQUEST_LEAD_S = 0.5
#: SUMO's lateral speed [m/s] while it waits for the agent's S-curve, and at most.
MIN_SPEED_LAT = 0.01
MAX_SPEED_LAT = 5.0
#: A lateral offset [m] that shows SUMO has begun the manoeuvre (it moves at MIN_SPEED_LAT at first).
MANEUVER_STARTED = 1e-4


def _steer_lane_changes(fleet, state, traffic) -> None:
    """SUMO's lane-change manoeuvre goes at the agent's pace (stage 1).

    With ``--lanechange.duration`` SUMO's vehicle takes time to change and occupies both
    lanes until it has (a shadow on the other lane that both lanes' followers see). Each
    step its lateral speed is what closes the sideways gap between it and the agent's
    front bumper, so SUMO's vehicle is where the agent's body is, across both lanes, even
    when the agent stops half-way."""
    idx = np.flatnonzero((traffic.maneuver >= 0) & fleet.on_road(state))
    if not idx.size:
        return
    a = state.agents
    f = traffic.front_offset[idx]
    fx = a.x[idx] + f * np.cos(a.heading[idx])
    fy = a.y[idx] + f * np.sin(a.heading[idx])
    sx, sy, h = traffic.front_poses(idx)
    left = np.nan_to_num(-np.sin(h) * (fx - sx) + np.cos(h) * (fy - sy))
    done = state.stretch[idx] > traffic.maneuver[idx]
    wanted = np.clip(left * traffic.change_side[idx] / fleet.controller.dt, MIN_SPEED_LAT, MAX_SPEED_LAT)
    traffic.set_lateral_speed(idx, np.where(done, MAX_SPEED_LAT, wanted))
    traffic.maneuver[idx[done]] = -1


def run_alone(run: SumoRun, fcd_file, max_steps: int, measure: bool = False, extra=()) -> dict:
    """SUMO alone on the same files and options as a coupled run (the peer a traffic
    engineer checks against), writing its FCD if ``fcd_file``; returns its totals. With
    ``measure`` it also measures what a coupled run reports, the same way: each vehicle's
    travel time (``durations``: arrival less actual departure, as tripinfo's), the vehicles
    departed, the vehicle-km driven and the body-overlap episodes between vehicles
    (:func:`fleet.bodies.overlapping_pairs` on SUMO's poses). ``extra``: more SUMO options."""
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
    """SUMO alone's vehicles, step by step: departures and arrivals, distance driven and
    body-overlap episodes (for :func:`run_alone`)."""

    def __init__(self, sumo, dt: float):
        self.sumo, self.dt = sumo, dt
        self.keys = (sumo.VAR_POSITION, sumo.VAR_ANGLE, sumo.VAR_SPEED)
        self.departed, self.durations, self.body = {}, {}, {}
        self.overlapping: set = set()
        self.episodes, self.metres = 0, 0.0

    def step(self) -> None:
        s, (position, angle, speed) = self.sumo, self.keys
        now = s.simulation.getTime()
        for vid in s.simulation.getDepartedIDList():
            self.departed[vid] = now
            self.body[vid] = (s.vehicle.getLength(vid), s.vehicle.getWidth(vid))
            s.vehicle.subscribe(vid, list(self.keys))
        for vid in s.simulation.getArrivedIDList():
            if vid in self.departed:
                self.durations[vid] = round(now - self.departed[vid], 6)
        rows = [(vid, r) for vid, r in s.vehicle.getAllSubscriptionResults().items() if position in r]
        ids = [vid for vid, _ in rows]
        fx = np.array([r[position][0] for _, r in rows])
        fy = np.array([r[position][1] for _, r in rows])
        heading = np.radians(90.0 - np.array([r[angle] for _, r in rows]))
        self.metres += float(sum(r[speed] for _, r in rows)) * self.dt
        dims = np.array([self.body[vid] for vid in ids]).reshape(-1, 2)
        cx, cy = centres(fx, fy, heading, dims[:, 0])
        now_pairs = set(pair_names(ids, *overlapping_pairs(cx, cy, heading, dims[:, 0], dims[:, 1])))
        self.episodes += len(now_pairs - self.overlapping)
        self.overlapping = now_pairs

    def totals(self) -> dict:
        km = self.metres / 1000.0
        return {
            "durations": self.durations,
            "departed": len(self.departed),
            "arrived": len(self.durations),
            "overlap_events": self.episodes,
            "vehicle_km": km,
            "overlaps_per_1000_km": 1000.0 * self.episodes / km if km > 0 else float("nan"),
        }


def start_with(run: SumoRun, extra: list[str]):
    """Start SUMO with a run's options and ``extra`` ones; its refusal is one line."""
    import libsumo

    try:
        libsumo.start(run.arguments() + extra)
    except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:  # the text is SUMO's
        raise TrafficError(f"{run.route_file}: SUMO refused the scenario: {first_line(exc)}") from None
    return libsumo
