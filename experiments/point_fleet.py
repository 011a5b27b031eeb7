"""The one builder of a run point's fleet: its routes fitted, its agents' settings, sensors
and gains, and with traffic its SUMO side (:mod:`fleet.traffic`), from the experiment's
:class:`~experiments.run_spec.RunSpec` and the point's settings.

Routes come three ways: ``count`` random routes, a SUMO route file (``file``), or a SUMO
scenario (``scenario``, a ``.sumocfg``: its network, route files, additional files and
times). A route shared by many vehicles is fitted once per worker process. With
``interactions = true`` a run is coupled to SUMO: every vehicle of the demand is a SUMO
vehicle, and ``agent_share`` of them (a seeded draw on their ids) are pathfleet agents.
"""

from __future__ import annotations

import hashlib
import tempfile
from collections import Counter
from dataclasses import dataclass, field, fields
from functools import lru_cache
from pathlib import Path

import numpy as np

from experiments.baseline import cache_root, content_key, read_cached, write_cached
from experiments.fit_cache import FitCache
from experiments.run_spec import CoupledOutputs, RouteSource, RunSpec
from fleet.agent import AgentParams, Controller
from fleet.fleet import Fleet, RouteGeometry
from fleet.sensors import localization, on_vehicle
from fleet.traffic.coupled import CoupledFleet
from fleet.traffic.lanes import RouteLanes
from fleet.traffic.sumo import SumoRun, SumoTraffic
from fleet.vehicle import VehiclePreset, front_reach, preset, preset_for_vclass, rear_overhang, stacked
from networks.route_files import Demand, read_route_file, speed_factor
from networks.routes import build_route, lane_check, random_routes
from networks.scenario import (
    Inserted,
    insertion_routes,
    read_sumocfg,
    sumo_router,
    vtype_ids,
    write_route_file,
)
from networks.sumo import NetworkError, RoadNetwork

#: In traffic the fit may leave a junction's internal lane by at most this much [m]
#: (2 m alone): a wider cut meets the car waiting on the lane beside.
TRAFFIC_JUNCTION_TOLERANCE = 1.0
#: The SUMO vType of agents on random routes: the vehicle preset's limits and body, no
#: dawdling (``sigma`` 0), SUMO's defaults for the rest (``minGap`` 2.5 m, ``tau`` 1 s).
AGENT_VTYPE = "pathfleet"


@dataclass
class RouteSet:
    """An experiment's vehicles and their fitted routes (cached per worker process).

    ``geometries[i]`` is fitted route ``i``, for the vehicle preset ``presets[i]`` (a
    :class:`~fleet.vehicle.VehiclePreset`; a route is fitted once per preset that drives
    it); ``demands`` are a route file's or scenario's vehicles with the route index each
    one drives (-1: SUMO drives it, background), or ``None`` for random routes;
    ``skipped`` names the vehicles left out, and why; ``sumo_driven`` the would-be agents
    SUMO drives instead, and why.
    """

    geometries: list
    demands: list | None
    route_of_demand: np.ndarray | None
    vtypes: dict
    skipped: list
    net_file: str
    additional_files: list = field(default_factory=list)
    begin: float = 0.0
    end: float = float("inf")
    presets: list = field(default_factory=list)
    sumo_driven: list = field(default_factory=list)


def traffic_experiment(
    *, network: str = "", scenario: str | None = None, agents: int = 100, depart_every_s: float = 1.0,
    route_count: int = 40, route_files=(), dt: float = 0.1, max_time_s: float = 900.0,
) -> RunSpec:  # fmt: skip
    """An experiment with SUMO's traffic (as a sweep hands one to a run) for the scripts
    and tests that build their own: the validation against SUMO alone and the traffic
    benchmark. ``agents`` random routes' vehicles, a route file's, or a scenario's."""
    files = tuple(Path(f) for f in route_files)
    sumo = read_sumocfg(scenario) if scenario else None
    source = RouteSource(
        network=sumo.net_file if sumo else Path(network), scenario=sumo, files=files,
        count=None if files or scenario else route_count, seed=1, agent_seed=1, max_time_s=max_time_s, dt=dt,
    )  # fmt: skip
    return RunSpec(name="traffic", routes=source, vehicle=preset("passenger"), agents=agents,
                   depart_every_s=depart_every_s, seed=1, dt=dt, max_time_s=max_time_s)  # fmt: skip


def is_agent(vehicle_id: str, share: float, seed: int) -> bool:
    """Whether a vehicle is a pathfleet agent: a seeded draw on its id, stable across runs."""
    if share >= 1.0:
        return True
    digest = hashlib.sha256(f"{seed}:{vehicle_id}".encode()).digest()
    return int.from_bytes(digest[:8], "big") / 2**64 < share


@lru_cache(maxsize=8)
def route_set(source: RouteSource, vehicle: VehiclePreset, geometry: str, coupled: bool) -> RouteSet:
    """The routes of an experiment's ``source``, fitted with ``geometry`` for each
    vehicle's preset: ``vehicle`` for random routes and for a demand's passenger cars, the
    vClass's own preset for its buses, trucks and delivery vans
    (:data:`fleet.vehicle.VCLASS_PRESETS`). Other classes are never agents: SUMO drives
    them (coupled) or they are skipped (independent). Cached per process: a sweep's runs
    share one source."""
    sumo = source.scenario
    net_file = source.network
    # SUMO's router routes a demand's trips through turnarounds where the network has them.
    from_sumo = sumo is not None or (coupled and bool(source.files))
    net = RoadNetwork(net_file, allow_turnarounds=source.allow_turnarounds or from_sumo)
    tolerance = TRAFFIC_JUNCTION_TOLERANCE if coupled else None
    if not source.files and sumo is None:
        edge_routes = [(tuple(r), vehicle, None) for r in random_routes(net, source.count, source.seed)]
        geometries, index, failed = _fit(net, edge_routes, geometry, tolerance)
        if not geometries:
            raise NetworkError(f"{net_file}: none of the {len(edge_routes)} routes could be fitted")
        return RouteSet(geometries, None, None, {}, [], str(net_file), presets=[vehicle] * len(geometries))
    demands, vtypes, skipped = _read_demand(net, source, coupled)
    chosen = {d.id for d in demands if is_agent(d.id, source.agent_share, source.agent_seed)}
    wants = {d.id: preset_for_vclass(d.vclass, vehicle) if d.id in chosen else None for d in demands}
    key_of = {d.id: _route_key(net, d, wants[d.id]) for d in demands if wants[d.id]}
    geometries, index, failed = _fit(net, list(dict.fromkeys(key_of.values())), geometry, tolerance)
    if failed and source.on_error == "fail":
        (edges, *_), why = next(iter(failed.items()))
        raise NetworkError(f"route {' '.join(edges)} cannot be fitted: {why}")
    route_of, kept, sumo_driven = [], [], []
    for d in demands:
        key = key_of.get(d.id)
        if not coupled and wants[d.id] is None:  # no SUMO to drive it
            skipped.append((d.id, f"vClass {d.vclass} has no vehicle preset; it is not an agent"))
            continue
        if wants[d.id] and key not in index:
            if not coupled:  # without SUMO a vehicle that cannot be fitted cannot drive
                skipped.append((d.id, failed[key]))
                continue
            sumo_driven.append((d.id, failed[key]))
        kept.append(d)
        route_of.append(index.get(key, -1) if wants[d.id] else -1)
    if not geometries:
        why = Counter(why for _, why in skipped + sumo_driven).most_common(1)
        raise NetworkError(
            f"{net_file}: none of the routes could be fitted ({len(skipped)} skipped, "
            f"{len(sumo_driven)} left to SUMO{'; most: ' + why[0][0] if why else ''})"
        )
    extra = {}
    if sumo:
        extra = {"additional_files": list(sumo.additional_files), "begin": sumo.begin, "end": sumo.end}
    presets = [car for (_, car, _), _ in sorted(index.items(), key=lambda item: item[1])]
    return RouteSet(geometries, kept, np.asarray(route_of, np.int64), vtypes, skipped, str(net_file),
                    presets=presets, sumo_driven=sumo_driven, **extra)  # fmt: skip


def _route_key(net, demand, car) -> tuple:
    """What a demand's fit depends on: its edges, its preset, and where its first edge has
    lanes to choose from, the lane SUMO alone inserted it on (``None``: the cheapest,
    :meth:`~networks.sumo.RoadNetwork.plan_lanes`). So an agent starts where SUMO's own
    rule (``departLane`` ``best_prob``) puts its vehicle, not on the rightmost of the lanes
    its route may start on: on cologne3's ``319261593#12`` that put every straight-on agent
    in the queue for the right turn, which SUMO alone's drivers spread over both lanes."""
    lane = demand.depart_lane
    if lane < 0 or len(net.edge(demand.edges[0]).getLanes()) < 2:
        lane = None
    return demand.edges, car, lane


def _read_demand(net, source: RouteSource, coupled: bool):
    """A route file's or scenario's vehicles. With SUMO's traffic, each trip takes the
    route SUMO gives it at insertion in SUMO alone on the same demand, options and seed
    (:func:`insertion_routes_cached`); one that SUMO alone does not insert in the window
    is routed by SUMO's own router for its vType and vClass (the vTypes of every file
    known); every vehicle class is kept for SUMO to drive. Independent agents' trips
    take the network's shortest route."""
    sumo, on_error, seed = source.scenario, source.on_error, source.seed
    if sumo is None and not coupled:
        found = read_route_file(net, list(source.files), on_error, seed)
        return found.demands, found.vtypes, list(found.skipped)
    window = source.max_time_s  # vehicles that depart within the run's window
    if sumo is None:
        additional, route_files, until, since = [], list(source.files), window, -np.inf
    else:
        additional, route_files, since = list(sumo.additional_files), list(sumo.route_files), sumo.begin
        until = min(sumo.end, sumo.begin + window)
    files = [*additional, *route_files]  # vTypes may come with the additional files
    begin = since if np.isfinite(since) else 0.0
    inserted = insertion_routes_cached(net.path, route_files, additional, begin, until + 1.0, source.dt,
                                       source.agent_seed)  # fmt: skip
    with sumo_router(net.path, additional, route_files) as router:
        found = read_route_file(net, files, on_error, seed, router=router, until=until, every_class=True,
                                since=since, inserted=inserted)  # fmt: skip
    return found.demands, found.vtypes, list(found.skipped)


#: Bumped whenever a change makes :func:`networks.scenario.insertion_routes` give other routes
#: (4: and the lanes SUMO inserts on; 3 was a trial that never landed).
INSERTION_ROUTES_VERSION = 4


def insertion_routes_cached(net_file, route_files, additional, begin, end, dt, seed) -> dict:
    """SUMO's vTypes and routes at insertion (:func:`networks.scenario.insertion_routes`), run once
    and kept beside the baselines (:func:`experiments.baseline.cache_root`'s
    ``insertion-routes``), keyed by the SHA-256 of every input file, the window, step,
    seed and :data:`INSERTION_ROUTES_VERSION`: every run of a sweep and every probe of a
    tune reads them, and an edited file routes again."""
    seed = int(seed) % 2**31
    options = [float(begin), float(end), float(dt), seed]
    key = content_key([net_file, *route_files, *additional], options, INSERTION_ROUTES_VERSION)
    file = cache_root() / "insertion-routes" / f"{key}.json"
    cached = read_cached(file)
    try:  # an entry of another shape (a damaged file, a trial's) is routed again
        return {vid: Inserted(str(t), tuple(edges), int(lane)) for vid, (t, edges, lane) in cached.items()}
    except (AttributeError, TypeError, ValueError):
        pass
    routes = insertion_routes(net_file, route_files, additional, begin, end, dt, seed)
    write_cached(file, routes)
    return routes


def _fit(net, keys, geometry: str, junction_tol):
    """Each distinct ``(edges, preset, start lane)`` fitted once, or read from the fits kept on disk
    (:mod:`experiments.fit_cache`): ``(geometries, index by key, failures by key)``. In
    traffic (``junction_tol`` given) a fit must also pass
    :func:`networks.routes.lane_check` against its own lanes."""
    cache = FitCache(net, geometry, junction_tol)
    outcomes = cache.read(keys)
    fresh = {key: _fit_one(net, key, geometry, junction_tol) for key in keys if key not in outcomes}
    cache.write(fresh)
    outcomes.update(fresh)
    FIT_COUNTS["fitted"] += len(fresh)
    FIT_COUNTS["cached"] += len(keys) - len(fresh)
    geometries, index, failed = [], {}, {}
    for key in keys:
        kind, value = outcomes[key]
        if kind == "failed":
            failed[key] = value
        else:
            index[key] = len(geometries)
            geometries.append(value)
    return geometries, index, failed


#: Routes this process fitted, and read from the fits kept on disk.
FIT_COUNTS = Counter()


def _fit_one(net, key, geometry: str, junction_tol) -> tuple[str, object]:
    """``("fitted", RouteGeometry)`` or ``("failed", why)`` for one ``(edges, preset,
    start lane)``."""
    edges, car, start_lane = key
    options = {} if junction_tol is None else {"junction_tol": junction_tol}
    try:
        fitted = build_route(net, list(edges), car, geometry, start_lane=start_lane, **options)
    except NetworkError as exc:
        return "failed", str(exc).split(": ", 1)[-1]
    if junction_tol is not None and (why := lane_check(fitted, car=car, net=net)) is not None:
        return "failed", why  # in traffic a fit off its lanes is SUMO's to drive
    return "fitted", RouteGeometry.from_route(fitted)


# ----------------------------------------------------------------------------- agents


def point_limit(point: dict, car, name: str) -> float:
    """A limit (``vmax``, ``amaxlat``, ``amaxlon``) as the point sets it, else the preset's."""
    return float(point.get(name, getattr(car, name)))


def agent_params(point: dict, car, crowd, error_bound: float, coupled: bool):
    """Every agent's :class:`AgentParams`: its vehicle preset's limits (the point's, for
    agents of the experiment's own preset ``car``), its own speed limit, and the gains
    given (``Kpath``, ``Kheading``) or designed from ``(Mp, ts)`` at the preset's ``vmax``
    (§3.3) and scheduled with speed; agents of several presets get each preset's numbers.

    In SUMO's traffic an agent arrives at speed, as SUMO's vehicles do (their default
    ``arrivalSpeed`` is the current one); alone it stops at the route's end, as the
    thesis's profile does (§4.2)."""
    names = np.array([c.name for c in crowd.presets], dtype=object)
    n = crowd.route_of.size
    groups = [(c, np.flatnonzero(names == c.name)) for c in dict.fromkeys(crowd.presets)]
    if len(groups) == 1:
        return _preset_params(point, groups[0][0], car, crowd, slice(None), n, error_bound, coupled)
    parts = [(idx, _preset_params(point, vehicle, car, crowd, idx, idx.size, error_bound, coupled))
             for vehicle, idx in groups]  # fmt: skip
    values = {}
    for f in fields(AgentParams):
        column = np.empty(n, dtype=getattr(parts[0][1], f.name).dtype)
        for idx, part in parts:
            column[idx] = getattr(part, f.name)
        values[f.name] = column
    return AgentParams(**values)


def _preset_params(point, vehicle, car, crowd, idx, n, error_bound, coupled):
    """The parameters of agents ``idx``, all of preset ``vehicle``: the point's limits
    apply to the experiment's own preset ``car``, every other preset keeps its own."""
    own = vehicle.name == car.name
    keys = ("lateral_margin", "steer_rate_margin", "speed_scale")
    values = dict(
        vmax=crowd.vmax[idx],
        amaxlat=point.get("amaxlat") if own else None,  # None: the preset's
        amaxlon=point.get("amaxlon") if own else None,
        vehicle_preset=vehicle,
        error_bound=error_bound,
        v_end=crowd.vmax[idx] if coupled else 0.0,
        **{k: float(point[k]) for k in keys if k in point and (own or k == "speed_scale")},
    )
    if "Kpath" in point:
        return AgentParams.broadcast(
            n, k_path=float(point["Kpath"]), k_heading=float(point.get("Kheading", 0.0)), **values
        )
    design_speed = point_limit(point, vehicle, "vmax") if own else vehicle.vmax
    return AgentParams.designed(
        n, float(point["Mp"]), float(point["ts"]), design_speed=design_speed, **values
    )


def sensors(point: dict, vehicle, seed: int):
    """``(SensorModel or None, localizer name)``: a localization grade, or the separate keys,
    on ``vehicle`` (a preset, or :func:`fleet.vehicle.stacked` presets, one per agent)."""
    if "localization" in point:
        model = localization(point["localization"], vehicle, seed)
        return model, (None if model is None else point.get("localizer", "default"))
    localizer = point.get("localizer", "default")
    if localizer == "truth":
        return None, None
    model = on_vehicle(
        vehicle,
        seed=seed,
        encoder_sigma=float(point.get("encoder_sigma", np.inf)),
        gps_sigma=float(point.get("gps_sigma", 1.0)),
        gps_rate_hz=float(point.get("gps_rate_hz", 4.0)),
    )
    return model, localizer


@dataclass
class Agents:
    """Each agent's route, departure [s], speed limit [m/s], body [m], vehicle id, preset
    and speed factor (SUMO's ``speedFactor``, written for its vehicle); with traffic, the
    background vehicles' demands too."""

    route_of: np.ndarray
    depart: np.ndarray
    vmax: np.ndarray
    length: np.ndarray
    width: np.ndarray
    ids: list
    demands: list = field(default_factory=list)  # every SUMO vehicle, agents first
    presets: list = field(default_factory=list)  # each agent's VehiclePreset
    speed_factor: np.ndarray | None = None


def agents(spec: RunSpec, point: dict, routes: RouteSet, seed: int) -> Agents:
    """A route file's or scenario's agents (departures, vTypes' ``maxSpeed``, ``length``,
    ``width``, and with traffic each one's ``speedFactor`` drawn as SUMO draws it), or
    ``agents`` agents on random routes departing ``depart_every_s`` apart."""
    car = spec.vehicle
    if routes.demands is None:
        vmax = point_limit(point, car, "vmax")
        n = int(point["agents"])
        route_of = np.random.default_rng(seed).integers(0, len(routes.geometries), n)
        depart = np.arange(n) * spec.depart_every_s
        ids = [str(i) for i in range(n)]
        edges = [tuple(routes.geometries[r].edges) for r in route_of]
        demands = [Demand(i, float(t), AGENT_VTYPE, e) for i, t, e in zip(ids, depart, edges)]
        return Agents(route_of, depart, np.full(n, vmax), np.full(n, car.length), np.full(n, car.width),
                      ids, demands, [car] * n, np.ones(n))  # fmt: skip
    chosen = np.flatnonzero(routes.route_of_demand >= 0)
    if spec.agents_given:
        chosen = chosen[: int(point["agents"])]
    picked = [routes.demands[i] for i in chosen]
    route_of = routes.route_of_demand[chosen]
    cars = [routes.presets[r] for r in route_of]
    vtype = [routes.vtypes.get(d.vtype, {}) for d in picked]
    coupled = spec.interactions
    factor = np.array([speed_factor(d, v, spec.seed) if coupled else 1.0 for d, v in zip(picked, vtype)])
    cap = np.array([float(v.get("maxSpeed", np.inf)) for v in vtype])
    # In traffic SUMO's vehicles drive at speedFactor x each lane's limit: so do the agents.
    own = [routes.geometries[r].speed_limit for r in route_of] if coupled else [c.vmax for c in cars]
    top = np.array([float(point.get("vmax", v)) if c.name == car.name else v for c, v in zip(cars, own)])
    depart = np.array([d.depart for d in picked])
    if not coupled and depart.size:
        depart -= depart.min()  # a scenario's clock (often hours past midnight) from its first departure
    background = [d for d, r in zip(routes.demands, routes.route_of_demand) if r < 0]
    return Agents(
        route_of,
        depart,
        np.minimum(top * factor, cap),
        np.array([float(v.get("length", c.length)) for v, c in zip(vtype, cars)]),
        np.array([float(v.get("width", c.width)) for v, c in zip(vtype, cars)]),
        [d.id for d in picked],
        picked + background,
        cars,
        factor,
    )


def agent_vtype(car: VehiclePreset, vmax: float, amaxlon: float) -> dict:
    """The SUMO vType of agents on random routes, matched to the vehicle preset."""
    a = f"{amaxlon:g}"
    return {
        "id": AGENT_VTYPE, "accel": a, "decel": a, "emergencyDecel": a, "maxSpeed": f"{vmax:g}",
        "length": f"{car.length:g}", "width": f"{car.width:g}", "minGap": "2.5", "sigma": "0",
        "tau": "1", "speedFactor": "1",
    }  # fmt: skip


@dataclass
class PointFleet:
    """One run point's fleet and what built it."""

    fleet: Fleet
    routes: RouteSet
    crowd: Agents
    car: VehiclePreset  # the experiment's vehicle preset
    localizer: str | None
    geometry: str


def build(spec: RunSpec, point: dict, seed: int) -> PointFleet:
    """The fleet of one run point: its routes, agents, settings, controller and sensors."""
    car = spec.vehicle
    geometry = point.get("geometry", spec.geometry)
    coupled = spec.interactions
    routes = route_set(spec.route_source(point), car, geometry, coupled)
    crowd = agents(spec, point, routes, seed)
    params = agent_params(point, car, crowd, spec.error_bound_m, coupled)
    controller = Controller(dt=spec.dt, planner=point.get("planner", "time-optimal"))
    vehicle = car if all(c == car for c in crowd.presets) else stacked(crowd.presets)
    model, localizer = sensors(point, vehicle, seed)
    fleet = Fleet(routes.geometries, crowd.route_of, params, controller, depart=crowd.depart,
                  sensors=model, localizer=localizer)  # fmt: skip
    return PointFleet(fleet, routes, crowd, car, localizer, geometry)


def run_in_traffic(
    spec: RunSpec, point: dict, built: PointFleet, seed: int, outputs: CoupledOutputs | None = None,
    work=None, journal=None,
):  # fmt: skip
    """A coupled run of a built fleet (:func:`traffic_for`, then the run): its result and
    the :class:`~fleet.traffic.coupled.CoupledFleet` that ran it. ``work`` holds the route
    file written for SUMO. Each agent starts where SUMO inserts its vehicle (``departPos``
    ``base``: the rear bumper at the route's start, :func:`start_state`)."""
    coupled = traffic_for(spec, point, built, seed, outputs, work, journal)
    return coupled.run(spec.max_time_s, state=start_state(built)), coupled


def start_state(built: PointFleet):
    """A coupled fleet's first state: each agent with its rear bumper at its route's start."""
    wheelbase = built.fleet.params.wheelbase
    return built.fleet.initial_state(station=rear_overhang(built.crowd.length, wheelbase))


def _placed_by_sumo(attributes: dict) -> bool:
    """Whether a demand's ``departPos`` or ``departSpeed`` puts its vehicle anywhere but at
    rest with its rear bumper at the route's start (what pathfleet writes for an agent whose
    demand gives neither, :func:`networks.scenario.write_route_file`): its agent starts
    where SUMO inserts it."""
    position = attributes.get("departPos", "base")
    speed = attributes.get("departSpeed", "0")
    return position != "base" or not (speed.replace(".", "").strip("0") == "")


def traffic_for(
    spec: RunSpec, point: dict, built: PointFleet, seed: int, outputs: CoupledOutputs | None = None,
    work=None, journal=None,
) -> CoupledFleet:  # fmt: skip
    """A built fleet coupled to SUMO (:class:`~fleet.traffic.coupled.CoupledFleet`): the
    route file written for SUMO into ``work`` (every vehicle with its route; agents on the
    lane their path starts on, with their speed factor) and the SUMO side, writing
    ``outputs``."""
    outputs = CoupledOutputs() if outputs is None else outputs
    routes, crowd, car = built.routes, built.crowd, built.car
    vtypes = dict(routes.vtypes)
    if routes.demands is None:
        vtypes[AGENT_VTYPE] = agent_vtype(
            car, point_limit(point, car, "vmax"), point_limit(point, car, "amaxlon")
        )
    route_lanes = RouteLanes(built.fleet.routes, built.fleet.stretch_first)
    lanes = {vid: route_lanes.start_lane(int(r)) for vid, r in zip(crowd.ids, crowd.route_of)}
    factors = {} if routes.demands is None else dict(zip(crowd.ids, crowd.speed_factor.tolist()))
    work = Path(tempfile.mkdtemp(prefix="pathfleet-sumo-")) if work is None else Path(work)
    defined = vtype_ids(routes.additional_files)
    route_file = write_route_file(work / "vehicles.rou.xml", crowd.demands, vtypes, lanes, defined, factors)
    run = SumoRun(
        Path(routes.net_file),
        route_file,
        [Path(f) for f in routes.additional_files],
        begin=routes.begin,
        end=min(routes.end, routes.begin + spec.max_time_s + 1.0),
        dt=spec.dt,
        seed=seed % 2**31,
        tripinfo_file=outputs.tripinfo,
    )
    front = front_reach(crowd.length, built.fleet.params.wheelbase)
    own = {d.id: d.attributes for d in crowd.demands}
    placed = [_placed_by_sumo(own.get(vid, {})) for vid in crowd.ids]
    traffic = SumoTraffic(run, crowd.ids, front, crowd.length, crowd.width, journal, placed)
    return CoupledFleet(built.fleet, traffic, route_lanes, outputs.fcd)
