"""SUMO route files as the vehicles pathfleet drives: ids, departures, vTypes and edge
routes, with the trips that cannot be driven skipped, named and counted.

Read, as SUMO reads them (several files in order, like ``--route-files``; an
additional file of ``<vType>`` elements may be among them):

* ``<vType>``: kept by id with its attributes (``maxSpeed``, ``length``, ``width``);
* ``<route id= edges=>``, and a vehicle's own nested ``<route>``;
* ``<vehicle>`` with a route of its own or a ``route=`` reference;
* ``<trip from= to=>``, routed here without turnarounds unless the network allows them;
* ``<flow>`` of either kind, with ``period`` (also SUMO's ``exp(rate)``, seeded),
  ``number``, ``vehsPerHour`` or ``probability``.

Skipped, as SUMO would skip or pathfleet cannot drive: a trip with no route between
its edges, a trip without ``from``/``to`` (a taxi or a trip by its stops), a vehicle of
a class that is not a road vehicle (pedestrian, bicycle, rail, ship), a departure that
is not a time (``triggered``). Errors (:class:`NetworkError`, naming the file and the
element): an edge not in the network, an undefined route or vType, a malformed file.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path as FsPath

import numpy as np

from networks.sumo import READ_ERRORS, NetworkError, RoadNetwork

#: Elements of a SUMO route file that pathfleet reads.
DEMAND_ELEMENTS = ("vType", "vTypeDistribution", "route", "vehicle", "trip", "flow")
#: More vehicles than this in one experiment is not a sweep this machine can run.
MAX_DEMANDS = 1_000_000
#: vClasses that are not road vehicles: their trips are skipped.
NOT_DRIVEN = ("pedestrian", "bicycle", "rail", "rail_urban", "rail_electric", "rail_fast", "tram", "ship")
DEFAULT_VTYPE = "DEFAULT_VEHTYPE"
#: SUMO's vehicle classes (``vClass``), as SUMO 1.28 knows them.
VCLASSES = (
    "ignoring", "private", "emergency", "authority", "army", "vip", "pedestrian", "passenger", "hov",
    "taxi", "bus", "coach", "delivery", "truck", "trailer", "motorcycle", "moped", "bicycle", "evehicle",
    "tram", "rail_urban", "rail", "rail_electric", "rail_fast", "ship", "container", "cable_car", "subway",
    "aircraft", "wheelchair", "scooter", "drone", "custom1", "custom2",
)  # fmt: skip


@dataclass
class Demand:
    """One vehicle of a route file: id, departure [s], vType id, and its edges (given, or
    routed from a trip's ``from``/``to``); with SUMO alone's insertions known, the lane
    SUMO alone inserted it on (``-1``: not known)."""

    id: str
    depart: float
    vtype: str
    edges: tuple[str, ...]
    attributes: dict = field(default_factory=dict, repr=False)  # the element's other attributes
    vclass: str = "passenger"  # its vType's vehicle class
    depart_lane: int = -1


@dataclass
class RouteFile:
    """Route files as pathfleet drives them: the vehicles in order of departure, the
    vTypes, and the vehicles skipped (id and why)."""

    files: list[FsPath]
    demands: list[Demand]
    vtypes: dict[str, dict]
    skipped: list[tuple[str, str]]

    @property
    def routes(self) -> list[tuple[str, ...]]:
        """The distinct edge routes, in order of first use: each is fitted once."""
        return list(dict.fromkeys(d.edges for d in self.demands))


#: Routes a trip: ``router(origin, destination, vtype)`` gives its edges, or raises a
#: NetworkError saying why there is no route.
Router = Callable[[str, str, str], tuple]


def read_route_file(
    net: RoadNetwork,
    paths,
    on_error: str = "skip",
    seed: int = 0,
    router: Router | None = None,
    until: float = np.inf,
    every_class: bool = False,
    since: float = -np.inf,
    inserted: dict | None = None,
) -> RouteFile:
    """The vehicles of one SUMO route file or several (a path or a list of paths) that
    depart in ``[since, until)`` [s] (a scenario's begin and its window's end; one that
    departs before ``since`` is skipped and named: SUMO never inserts it).

    Trips are routed by ``router`` (default the network's shortest route without
    turnarounds), but a trip in ``inserted`` (vehicle id -> its vType and edges as SUMO
    inserted it, :class:`networks.scenario.Inserted`) takes that route. A vehicle of a
    ``vTypeDistribution`` gets the member SUMO drew for it there, or, if SUMO alone did not
    insert it, a member by a seeded draw with the distribution's probabilities. A trip
    that cannot be driven is skipped and named unless ``on_error`` is ``"fail"``; with
    ``every_class`` (SUMO drives the traffic) vehicles that are not road vehicles are
    kept too, for SUMO to drive.
    """
    files = [FsPath(p) for p in ([paths] if isinstance(paths, (str, FsPath)) else paths)]
    router = router or (lambda origin, destination, vtype: net.shortest_route(origin, destination))
    reader = _Reader(net, on_error, np.random.default_rng(seed), router, until, every_class, since, inserted)
    for file in files:
        reader.read(file)
    if not reader.demands and not reader.skipped:
        names = ", ".join(str(f) for f in files)
        raise NetworkError(f"{names}: no <vehicle>, <trip> or <flow> elements; nothing to drive")
    reader.demands.sort(key=lambda d: d.depart)
    return RouteFile(files, reader.demands, reader.vtypes, reader.skipped)


class _Reader:
    """Route files' elements, one at a time, into demands and skips."""

    def __init__(self, net, on_error: str, rng, router: Router, until: float, every_class=False,
                 since=-np.inf, inserted=None):  # fmt: skip
        self.net, self.on_error, self.rng = net, on_error, rng
        self.router, self.until, self.every_class, self.since = router, until, every_class, since
        self.vtypes: dict[str, dict] = {DEFAULT_VTYPE: {}}
        self.distributions: dict[str, tuple[list[str], np.ndarray]] = {}  # id -> (members, probabilities)
        self.recent_vtypes: list[str] = []  # vType ids in the order read
        self.named: dict[str, tuple[str, ...]] = {}
        self.demands: list[Demand] = []
        self.skipped: list[tuple[str, str]] = []
        self.anonymous = None  # a vehicle's own <route>, which sumolib yields just before it
        self.routed: dict = {}
        self.inserted: dict = inserted or {}  # vehicle id -> Inserted: its vType and route from SUMO
        self.file = FsPath()

    def read(self, file: FsPath) -> None:
        import sumolib

        self.file = file
        if not file.is_file():
            raise NetworkError(f"{file}: no such route file; give the path of a SUMO .rou.xml")
        try:
            for elem in sumolib.xml.parse(str(file), list(DEMAND_ELEMENTS)):
                get = _getter(elem)
                if elem.name == "vType":
                    self._vtype(get)
                elif elem.name == "vTypeDistribution":
                    self._distribution(elem, get)
                elif elem.name == "route":
                    self._route(get)
                else:
                    self._vehicle(elem.name, get)
        except NetworkError:
            raise
        except READ_ERRORS as exc:
            raise NetworkError(f"{file}: not a readable SUMO route file ({exc})") from None

    def _vtype(self, get) -> None:
        vclass = get("vClass", "passenger")
        if vclass not in VCLASSES:
            raise NetworkError(
                f"{self.file}: vType {get('id')!r} has vClass {vclass!r}, which SUMO does not know; "
                f"use one of {', '.join(VCLASSES)}"
            )
        self.vtypes[get("id")] = dict(get.element.getAttributes())
        self.recent_vtypes.append(get("id"))

    def _distribution(self, elem, get) -> None:
        """A ``vTypeDistribution``: nested vTypes with their ``probability`` (sumolib yields
        them, read in full, just before their distribution), or ``vTypes`` ids with
        ``probabilities`` (default equal)."""
        did = get("id")
        nested = sum(1 for child in (elem.getChildList() or []) if child.name == "vType")
        if nested:
            members = self.recent_vtypes[-nested:]
            weights = [self.vtypes[v].get("probability", "1") for v in members]
        else:
            members = get("vTypes", "").split()
            weights = get("probabilities", " ".join(["1"] * len(members))).split()
        for member in members:
            if member not in self.vtypes:
                raise NetworkError(
                    f"{self.file}: vTypeDistribution {did!r} names vType {member!r}, which no file "
                    "before it defines; define the vType first"
                )
        try:
            p = np.array([float(w) for w in weights], float)
        except ValueError:
            p = np.array([np.nan])
        usable = len(p) == len(members) and members and np.all(np.isfinite(p)) and np.all(p >= 0)
        if not usable or p.sum() <= 0:
            raise NetworkError(
                f"{self.file}: vTypeDistribution {did!r}: probabilities {' '.join(weights) or '(none)'} "
                f"for {len(members)} vTypes; give one non-negative probability per vType, "
                "summing to more than 0"
            )
        self.distributions[did] = (members, p / p.sum())

    def _route(self, get) -> None:
        edges = self._edges(get("edges", "").split(), f"route {get('id', '(a vehicle)')!r}")
        if get("id") is None:
            self.anonymous = edges
        else:
            self.named[get("id")] = edges

    def _vehicle(self, kind: str, get) -> None:
        """A ``<vehicle>``, ``<trip>`` or ``<flow>``: its route (or trip ends), then each
        departure it makes."""
        vid, vtype = get("id"), get("type", DEFAULT_VTYPE)
        if vtype not in self.vtypes and vtype not in self.distributions:
            raise NetworkError(
                f"{self.file}: {vid!r} has type {vtype!r}, which no file before it defines; "
                "define the vType (or vTypeDistribution) first, or list the file that does first"
            )
        edges, self.anonymous = self._route_of(kind, vid, get), None
        departs = self._flow_departs(get) if kind == "flow" else [get("depart", "0")]
        attributes = dict(elem_attributes(get))
        for k, depart in enumerate(departs):
            if _is_time(depart) and float(depart) >= self.until:
                break
            name = f"{vid}.{k}" if kind == "flow" else vid
            self._add(name, depart, vtype, edges, get, attributes)

    def _route_of(self, kind: str, vid: str, get):
        """The edges a vehicle drives; ``None`` for trip ends to route."""
        if get("route") is not None:
            if get("route") not in self.named:
                raise NetworkError(
                    f"{self.file}: {vid!r} uses route {get('route')!r}, which the file does not define"
                )
            return self.named[get("route")]
        if kind == "trip" or (kind == "flow" and get("attr_from") is not None):
            return None
        if self.anonymous is None and kind == "vehicle":
            raise NetworkError(f"{self.file}: vehicle {vid!r} has no route; give route= or a <route>")
        return self.anonymous

    def _add(self, name: str, depart, vtype: str, edges, get, attributes: dict) -> None:
        seen = self.inserted.get(name)  # as SUMO alone inserted it
        if vtype in self.distributions:  # SUMO draws a member for each vehicle: its own draw, if known
            members, p = self.distributions[vtype]
            known = seen is not None and seen.vtype in members
            vtype = seen.vtype if known else members[int(self.rng.choice(len(members), p=p))]
        vclass = self.vtypes[vtype].get("vClass", "passenger")
        if _is_time(depart) and float(depart) < self.since:  # not an error: SUMO never inserts it
            why = f"departs at {float(depart):g} s, before the scenario begins at {self.since:g} s"
            self.skipped.append((name, why))
            return
        reason = None
        if vclass in NOT_DRIVEN and not self.every_class:
            reason = f"vClass {vclass} is not a road vehicle"
        elif not _is_time(depart):
            reason = f"depart {depart!r} is not a time"

        elif edges is None and (get("attr_from") is None or get("to") is None):
            reason = "no from/to edges (a taxi, or a trip by its stops); give from= and to="
        elif edges is None:
            origin, destination = self._edges([get("attr_from"), get("to")], f"trip {name!r}")
            try:
                routed = seen.edges if seen is not None else self._trip_route(origin, destination, vtype)
                edges = tuple(routed)
            except NetworkError as exc:
                reason = str(exc).split(": ", 1)[-1]
        if reason is not None:
            if self.on_error == "fail":
                raise NetworkError(f"{self.file}: {name!r} cannot be driven: {reason}")
            self.skipped.append((name, reason))
            return
        lane = seen.lane if seen is not None and tuple(seen.edges) == tuple(edges) else -1
        self.demands.append(Demand(name, float(depart), vtype, edges, attributes, vclass, lane))
        if len(self.demands) > MAX_DEMANDS:
            raise NetworkError(f"{self.file}: more than {MAX_DEMANDS:,} vehicles; split the demand")

    def _trip_route(self, origin: str, destination: str, vtype: str) -> tuple[str, ...]:
        """A trip's route, once per origin, destination and vType."""
        key = (origin, destination, vtype)
        if key not in self.routed:
            try:
                self.routed[key] = tuple(self.router(origin, destination, vtype))
            except NetworkError as exc:
                self.routed[key] = exc
        found = self.routed[key]
        if isinstance(found, NetworkError):
            raise found
        return found

    def _edges(self, edges, what: str) -> tuple[str, ...]:
        for eid in edges:
            if not self.net.net.hasEdge(eid):
                raise NetworkError(
                    f"{self.file}: {what} names edge {eid!r}, which is not in {self.net.path.name}"
                )
        return tuple(edges)

    def _flow_departs(self, get) -> list[float]:
        """Departures of a ``<flow>`` between ``begin`` and ``end``."""
        begin, end = float(get("begin", 0.0)), float(get("end", 3600.0))
        period = get("period")
        if period is not None and (rate := re.fullmatch(r"\s*exp\(\s*([^)]+)\)\s*", period)):
            return self._poisson(begin, end, float(rate.group(1)), get("id"))
        if period is not None:
            step = float(period)
        elif get("number") is not None:
            count = int(get("number"))
            return [begin + (end - begin) * k / count for k in range(count)]
        elif get("vehsPerHour") is not None:
            step = 3600.0 / float(get("vehsPerHour"))
        elif get("probability") is not None:
            p = float(get("probability"))
            return [float(t) for t in np.arange(begin, end) if self.rng.random() < p]
        else:
            raise NetworkError(
                f"{self.file}: flow {get('id')!r}: give period, number, vehsPerHour or probability"
            )
        if not step > 0:
            raise NetworkError(f"{self.file}: flow {get('id')!r}: period must be positive")
        count = min(int(np.ceil((end - begin) / step - 1e-9)), MAX_DEMANDS + 1)
        return [begin + k * step for k in range(count)]

    def _poisson(self, begin: float, end: float, rate: float, fid) -> list[float]:
        """SUMO's ``period="exp(rate)"``: exponential gaps of mean ``1/rate`` [s]."""
        if not rate > 0:
            raise NetworkError(f"{self.file}: flow {fid!r}: exp(rate) needs a positive rate")
        times, t = [], begin
        while len(times) <= MAX_DEMANDS:
            gaps = self.rng.exponential(1.0 / rate, int(rate * (end - begin)) + 16)
            arrivals = t + np.cumsum(gaps)
            times += [float(x) for x in arrivals[arrivals < end]]
            if arrivals[-1] >= end:
                return times
            t = float(arrivals[-1])
        return times


#: SUMO 1.28's default ``speedDev`` by vClass (read from ``vehicletype.getSpeedDeviation``
#: of a vType that gives only its class); 0.1 for the others.
DEFAULT_SPEED_DEV = {"bus": 0.0, "truck": 0.05, "trailer": 0.05, "delivery": 0.05, "coach": 0.05}
#: SUMO's default bounds of a drawn speed factor (``normc(mean, dev, 0.2, 2)``).
SPEED_FACTOR_BOUNDS = (0.2, 2.0)


def speed_factor(demand: Demand, vtype: dict, seed: int) -> float:
    """A vehicle's ``speedFactor`` (its multiplier of lane speed limits) drawn as SUMO draws
    it: the vehicle's own ``speedFactor`` if it gives one, else from its vType's
    ``speedFactor`` (a mean, or ``norm(mean, dev)`` / ``normc(mean, dev, min, max)``) and
    ``speedDev`` (default by vClass), a normal distribution re-drawn outside its bounds.
    Seeded by the vehicle's id, rounded to 0.01 (agents with the same route and factor share
    a speed profile)."""
    own = demand.attributes.get("speedFactor")
    if own is not None:
        return round(float(own), 2)
    spec = str(vtype.get("speedFactor", "1")).strip()
    mean, dev = 1.0, DEFAULT_SPEED_DEV.get(demand.vclass, 0.1)
    low, high = SPEED_FACTOR_BOUNDS
    if (found := re.fullmatch(r"normc?\(([^)]*)\)", spec)) is not None:
        numbers = [float(x) for x in found.group(1).split(",")]
        mean, dev = numbers[0], numbers[1] if len(numbers) > 1 else dev
        if len(numbers) >= 4:
            low, high = numbers[2], numbers[3]
    else:
        mean = float(spec)
    if "speedDev" in vtype:
        dev = float(vtype["speedDev"])
    if dev <= 0:
        return round(mean, 2)
    digest = int.from_bytes(hashlib.sha256(f"{seed}:{demand.id}".encode()).digest()[:8], "big")
    rng = np.random.default_rng(digest)
    for _ in range(100):
        draw = rng.normal(mean, dev)
        if low <= draw <= high:
            return round(float(draw), 2)
    return round(float(np.clip(mean, low, high)), 2)


def _is_time(depart) -> bool:
    try:
        return bool(np.isfinite(float(depart)))
    except (TypeError, ValueError):
        return False


def _getter(elem):
    """``get(key, default)`` for a sumolib element's attribute; ``get.element`` is the element."""

    def get(key, default=None):
        return elem.getAttribute(key) if elem.hasAttribute(key) else default

    get.element = elem
    return get


def elem_attributes(get) -> dict:
    """A sumolib element's attributes by their SUMO names (``from``, not ``attr_from``)."""
    return {k.removeprefix("attr_"): v for k, v in get.element.getAttributes()}
