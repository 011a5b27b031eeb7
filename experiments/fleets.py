"""The fleet of one run point: its routes fitted, its agents' settings, sensors and gains,
and with traffic its SUMO scenario (``fleet.traffic``).

Routes come three ways: ``count`` random routes, a SUMO route file (``file``), or a SUMO
scenario (``scenario``, a ``.sumocfg``: its network, route files, additional files and
times). A route shared by many vehicles is fitted once per worker process. With
``interactions = true`` a run is coupled to SUMO: every vehicle of the demand is a SUMO
vehicle, and ``agent_share`` of them (a seeded draw on their ids) are pathfleet agents.
"""

from __future__ import annotations

import hashlib
import json
import tempfile
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

#: In traffic the fit may leave a junction's internal lane by at most this much [m]
#: (2 m alone): a wider cut meets the car waiting on the lane beside.
TRAFFIC_JUNCTION_TOLERANCE = 1.0
#: The SUMO vType of agents on random routes: the vehicle preset's limits and body, no
#: dawdling (``sigma`` 0), SUMO's defaults for the rest (``minGap`` 2.5 m, ``tau`` 1 s).
AGENT_VTYPE = "pathfleet"


@dataclass
class RouteSet:
    """An experiment's vehicles and their fitted routes (cached per worker process).

    ``geometries[i]`` is fitted route ``i``; ``demands`` are a route file's or scenario's
    vehicles with the route index each one drives (-1: SUMO drives it, background), or
    ``None`` for random routes; ``skipped`` names the vehicles left out, and why.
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


def routes_key(exp: dict) -> str:
    """What fixes an experiment's vehicles and routes, as the cache key of ``route_set``."""
    spec = {**exp["routes"], "network": exp["network"], "scenario": exp.get("scenario")}
    spec["agent_share"], spec["agent_seed"] = exp["fleet"].get("agent_share", 1.0), exp["seed"]
    return json.dumps(spec, sort_keys=True)


def traffic_experiment(
    *, network: str = "", scenario: str | None = None, agents: int = 100, depart_every_s: float = 1.0,
    route_count: int = 40, dt: float = 0.1, max_time_s: float = 900.0,
) -> dict:  # fmt: skip
    """A resolved experiment with SUMO's traffic (as ``load_experiment`` hands one to a run)
    for the scripts that build their own: the validation against SUMO alone and the
    traffic benchmark. ``agents`` random routes' vehicles, or a scenario's."""
    return {
        "network": str(network),
        "scenario": scenario,
        "routes": {"count": route_count, "seed": 1, "on_error": "skip", "allow_turnarounds": False},
        "fleet": {
            "agents": agents,
            "depart_every_s": depart_every_s,
            "vehicle": "passenger",
            "interactions": True,
            "agent_share": 1.0,
        },  # fmt: skip
        "seed": 1,
        "dt": dt,
        "max_time_s": max_time_s,
        "agents_given": False,
        "geometry": "g2",
        "error_bound_m": float("inf"),
    }


def is_agent(vehicle_id: str, share: float, seed: int) -> bool:
    """Whether a vehicle is a pathfleet agent: a seeded draw on its id, stable across runs."""
    if share >= 1.0:
        return True
    digest = hashlib.sha256(f"{seed}:{vehicle_id}".encode()).digest()
    return int.from_bytes(digest[:8], "big") / 2**64 < share


@lru_cache(maxsize=8)
def route_set(routes_key: str, vehicle: str, geometry: str, coupled: bool) -> RouteSet:
    """The routes of an experiment (``routes_key``: its resolved ``[routes]``, network and
    scenario as JSON), fitted for ``vehicle`` with ``geometry``."""
    from fleet.vehicle import preset
    from networks.routes import random_routes
    from networks.sumo import NetworkError, RoadNetwork

    spec = json.loads(routes_key)
    sumo = _scenario(spec)
    net_file = sumo.net_file if sumo else spec["network"]
    turnarounds = spec.get("allow_turnarounds", False) or sumo is not None  # SUMO routes through them
    net = RoadNetwork(net_file, allow_turnarounds=turnarounds)
    car = preset(vehicle)
    tolerance = TRAFFIC_JUNCTION_TOLERANCE if coupled else None
    if "file" not in spec and sumo is None:
        edge_routes = [tuple(r) for r in random_routes(net, spec["count"], spec["seed"])]
        geometries, index, failed = _fit(net, edge_routes, car, geometry, tolerance)
        if not geometries:
            raise NetworkError(f"{net_file}: none of the {len(edge_routes)} routes could be fitted")
        return RouteSet(geometries, None, None, {}, [], str(net_file))
    demands, vtypes, skipped = _read_demand(net, spec, sumo)
    share, seed = float(spec.get("agent_share", 1.0)), int(spec.get("agent_seed", 0))
    agents = [d for d in demands if is_agent(d.id, share, seed)]
    geometries, index, failed = _fit(
        net, list(dict.fromkeys(d.edges for d in agents)), car, geometry, tolerance
    )
    if failed and spec.get("on_error") == "fail":
        edges, why = next(iter(failed.items()))
        raise NetworkError(f"route {' '.join(edges)} cannot be fitted: {why}")
    route_of, kept = [], []
    for d in demands:
        if is_agent(d.id, share, seed) and d.edges not in index:
            if not coupled:  # without SUMO a vehicle that cannot be fitted cannot drive
                skipped.append((d.id, failed[d.edges]))
                continue
            skipped.append((d.id, f"driven by SUMO, not an agent: {failed[d.edges]}"))
        kept.append(d)
        route_of.append(index.get(d.edges, -1) if is_agent(d.id, share, seed) else -1)
    if not coupled:
        kept, route_of = [d for d, r in zip(kept, route_of) if r >= 0], [r for r in route_of if r >= 0]
    if not geometries:
        raise NetworkError(f"{net_file}: none of the routes could be fitted ({len(skipped)} skipped)")
    extra = (
        {"additional_files": [str(f) for f in sumo.additional_files], "begin": sumo.begin, "end": sumo.end}
        if sumo
        else {}
    )
    return RouteSet(geometries, kept, np.asarray(route_of, np.int64), vtypes, skipped, str(net_file), **extra)


def _scenario(spec: dict):
    from networks.scenario import read_sumocfg

    return read_sumocfg(spec["scenario"]) if spec.get("scenario") else None


def _read_demand(net, spec: dict, sumo):
    """A route file's or scenario's vehicles; a scenario's trips routed by SUMO's own router."""
    from networks.route_files import read_route_file

    on_error, seed = spec.get("on_error", "skip"), spec.get("seed", 0)
    if sumo is None:
        found = read_route_file(net, spec["file"], on_error, seed)
    else:
        from networks.scenario import sumo_router

        files = [*sumo.additional_files, *sumo.route_files]  # vTypes may come with the additional files
        with sumo_router(sumo.net_file) as router:
            found = read_route_file(net, files, on_error, seed, router=router, until=sumo.end)
    return found.demands, found.vtypes, list(found.skipped)


def _fit(net, edge_routes, car, geometry: str, junction_tol):
    """Each distinct route fitted once: ``(geometries, index by edges, failures by edges)``."""
    from fleet.fleet import RouteGeometry
    from networks.routes import build_route
    from networks.sumo import NetworkError

    geometries, index, failed = [], {}, {}
    options = {} if junction_tol is None else {"junction_tol": junction_tol}
    for edges in edge_routes:
        try:
            fitted = build_route(net, list(edges), car, geometry, **options)
        except NetworkError as exc:
            failed[tuple(edges)] = str(exc).split(": ", 1)[-1]
            continue
        index[tuple(edges)] = len(geometries)
        geometries.append(RouteGeometry.from_route(fitted))
    return geometries, index, failed


# ----------------------------------------------------------------------------- agents


def point_limit(point: dict, car, name: str) -> float:
    """A limit (``vmax``, ``amaxlat``, ``amaxlon``) as the point sets it, else the preset's."""
    return float(point.get(name, getattr(car, name)))


def agent_params(point: dict, car, crowd, error_bound: float, coupled: bool):
    """Every agent's :class:`AgentParams`: the vehicle preset's limits unless the point
    sets them, the vType's speed limit, and the gains given (``Kpath``, ``Kheading``) or
    designed from ``(Mp, ts)`` at the point's ``vmax`` (§3.3) and scheduled with speed.

    In SUMO's traffic an agent arrives at speed, as SUMO's vehicles do (their default
    ``arrivalSpeed`` is the current one); alone it stops at the route's end, as the
    thesis's profile does (§4.2)."""
    from fleet.agent import AgentParams

    keys = ("lateral_margin", "steer_rate_margin", "speed_scale")
    values = dict(
        vmax=crowd.vmax,
        amaxlat=point.get("amaxlat"),  # None: the preset's
        amaxlon=point.get("amaxlon"),
        vehicle_preset=car,
        error_bound=error_bound,
        v_end=crowd.vmax if coupled else 0.0,
        **{k: float(point[k]) for k in keys if k in point},
    )
    n = crowd.route_of.size
    if "Kpath" in point:
        return AgentParams.broadcast(
            n, k_path=float(point["Kpath"]), k_heading=float(point.get("Kheading", 0.0)), **values
        )
    design_speed = point_limit(point, car, "vmax")
    return AgentParams.designed(
        n, float(point["Mp"]), float(point["ts"]), design_speed=design_speed, **values
    )


def sensors(point: dict, car, seed: int):
    """``(SensorModel or None, localizer name)``: a localization grade, or the separate keys."""
    from fleet.sensors import localization, on_vehicle

    if "localization" in point:
        model = localization(point["localization"], car, seed)
        return model, (None if model is None else point.get("localizer", "default"))
    localizer = point.get("localizer", "default")
    if localizer == "truth":
        return None, None
    model = on_vehicle(
        car,
        seed=seed,
        encoder_sigma=float(point.get("encoder_sigma", np.inf)),
        gps_sigma=float(point.get("gps_sigma", 1.0)),
        gps_rate_hz=float(point.get("gps_rate_hz", 4.0)),
    )
    return model, localizer


@dataclass
class Agents:
    """Each agent's route, departure [s], speed limit [m/s], body [m] and vehicle id; with
    traffic, the background vehicles' demands too."""

    route_of: np.ndarray
    depart: np.ndarray
    vmax: np.ndarray
    length: np.ndarray
    width: np.ndarray
    ids: list
    demands: list = field(default_factory=list)  # every SUMO vehicle, agents first


def agents(exp: dict, point: dict, routes: RouteSet, seed: int, car) -> Agents:
    """A route file's or scenario's agents (departures, vTypes' ``maxSpeed``, ``length``,
    ``width``), or ``agents`` agents on random routes departing ``depart_every_s`` apart."""
    from networks.route_files import Demand

    vmax = point_limit(point, car, "vmax")
    if routes.demands is None:
        n = int(point["agents"])
        route_of = np.random.default_rng(seed).integers(0, len(routes.geometries), n)
        depart = np.arange(n) * float(exp["fleet"]["depart_every_s"])
        ids = [str(i) for i in range(n)]
        edges = [tuple(routes.geometries[r].edges) for r in route_of]
        demands = [Demand(i, float(t), AGENT_VTYPE, e) for i, t, e in zip(ids, depart, edges)]
        return Agents(
            route_of, depart, np.full(n, vmax), np.full(n, car.length), np.full(n, car.width), ids, demands
        )
    chosen = np.flatnonzero(routes.route_of_demand >= 0)
    if exp["agents_given"]:
        chosen = chosen[: int(point["agents"])]
    picked = [routes.demands[i] for i in chosen]
    vtype = [routes.vtypes.get(d.vtype, {}) for d in picked]
    cap = np.array([float(v.get("maxSpeed", np.inf)) for v in vtype])
    depart = np.array([d.depart for d in picked])
    if not exp["fleet"]["interactions"] and depart.size:
        depart -= depart.min()  # a scenario's clock (often hours past midnight) from its first departure
    background = [d for d, r in zip(routes.demands, routes.route_of_demand) if r < 0]
    return Agents(
        routes.route_of_demand[chosen],
        depart,
        np.minimum(vmax, cap),
        np.array([float(v.get("length", car.length)) for v in vtype]),
        np.array([float(v.get("width", car.width)) for v in vtype]),
        [d.id for d in picked],
        picked + background,
    )


def agent_vtype(car, vmax: float, amaxlon: float) -> dict:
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

    fleet: object  # fleet.fleet.Fleet
    routes: RouteSet
    crowd: Agents
    car: object  # the vehicle preset
    localizer: str | None
    geometry: str


def build(exp: dict, point: dict, seed: int) -> PointFleet:
    """The fleet of one run point: its routes, agents, settings, controller and sensors."""
    from fleet.agent import Controller
    from fleet.fleet import Fleet
    from fleet.vehicle import preset

    car = preset(exp["fleet"]["vehicle"])
    geometry = point.get("geometry", exp["geometry"])
    coupled = bool(exp["fleet"]["interactions"])
    routes = route_set(routes_key(exp), car.name, geometry, coupled)
    crowd = agents(exp, point, routes, seed, car)
    params = agent_params(point, car, crowd, exp["error_bound_m"], coupled)
    controller = Controller(dt=exp["dt"], planner=point.get("planner", "time-optimal"))
    model, localizer = sensors(point, car, seed)
    fleet = Fleet(routes.geometries, crowd.route_of, params, controller, depart=crowd.depart,
                  sensors=model, localizer=localizer)  # fmt: skip
    return PointFleet(fleet, routes, crowd, car, localizer, geometry)


def run_in_traffic(exp: dict, point: dict, built: PointFleet, seed: int, outputs: dict, work=None):
    """A coupled run of a built fleet (:func:`traffic_for`, then the run); ``work`` holds
    the route file written for SUMO. Each agent starts where SUMO inserts its vehicle
    (``departPos`` ``base``: the rear bumper at the route's start, :func:`start_state`)."""
    fleet = built.fleet
    fleet.traffic, work = traffic_for(exp, point, built, seed, outputs, work)
    return fleet.run(exp["max_time_s"], state=start_state(built)), work


def start_state(built: PointFleet):
    """A coupled fleet's first state: each agent with its rear bumper at its route's start."""
    from fleet.vehicle import rear_overhang

    return built.fleet.initial_state(station=rear_overhang(built.crowd.length, built.car.wheelbase))


def traffic_for(exp: dict, point: dict, built: PointFleet, seed: int, outputs: dict, work=None):
    """The SUMO side of a coupled run: the route file written for SUMO (every vehicle with
    its route; agents on the lane their path starts on) and the :class:`SumoTraffic`."""
    from fleet.traffic import SumoRun, SumoTraffic
    from fleet.vehicle import front_reach
    from networks.scenario import vtype_ids, write_route_file

    routes, crowd, car = built.routes, built.crowd, built.car
    vtypes = dict(routes.vtypes)
    if routes.demands is None:
        vtypes[AGENT_VTYPE] = agent_vtype(
            car, point_limit(point, car, "vmax"), point_limit(point, car, "amaxlon")
        )
    lanes = {vid: built.fleet.start_lane(int(r)) for vid, r in zip(crowd.ids, crowd.route_of)}
    work = Path(tempfile.mkdtemp(prefix="pathfleet-sumo-")) if work is None else Path(work)
    defined = vtype_ids(routes.additional_files)
    route_file = write_route_file(work / "vehicles.rou.xml", crowd.demands, vtypes, lanes, defined)
    run = SumoRun(
        Path(routes.net_file),
        route_file,
        [Path(f) for f in routes.additional_files],
        begin=routes.begin,
        end=min(routes.end, routes.begin + float(exp["max_time_s"]) + 1.0),
        dt=float(exp["dt"]),
        seed=seed % 2**31,
        tripinfo_file=outputs.get("tripinfo"),
    )
    front = front_reach(crowd.length, car.wheelbase)
    traffic = SumoTraffic(run, crowd.ids, front, crowd.length, crowd.width, outputs.get("fcd"))
    return traffic, work
