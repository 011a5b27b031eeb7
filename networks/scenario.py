"""SUMO scenarios as files: a ``.sumocfg``'s inputs and times, and the route file pathfleet
writes for SUMO (every vehicle with its route, departure and vType).

A scenario's trips are routed once, before the run, as SUMO routes them at insertion
(:func:`insertion_routes`, SUMO's own router :func:`sumo_router` for the rest), and
written with explicit routes: SUMO then drives
exactly the routes the agents' paths were fitted to, and SUMO alone can run the same file
for validation.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path as FsPath
from typing import NamedTuple
from xml.sax.saxutils import quoteattr

from fleet.traffic.sumo import first_line
from networks.route_files import Demand
from networks.sumo import NetworkError


@dataclass(frozen=True)
class SumoConfig:
    """What a ``.sumocfg`` names: its network, route and additional files (absolute), and
    its begin and end times [s] (``end`` is ``inf`` when the file sets none). Read once
    (:func:`read_sumocfg`), when the experiment is loaded, and passed on as it is."""

    file: FsPath
    net_file: FsPath
    route_files: tuple[FsPath, ...]
    additional_files: tuple[FsPath, ...] = ()
    begin: float = 0.0
    end: float = float("inf")


def read_sumocfg(path) -> SumoConfig:
    """A ``.sumocfg``, its files checked to exist; errors name the file and the option."""
    file = FsPath(path)
    if not file.is_file():
        raise NetworkError(f"{file}: no such SUMO configuration; give the path of a .sumocfg")
    try:
        root = ET.parse(file).getroot()
    except ET.ParseError as exc:
        raise NetworkError(f"{file}: malformed XML ({exc}); is it a .sumocfg?") from None
    if root.tag != "sumoConfiguration" and root.tag != "configuration":
        raise NetworkError(f"{file}: the root element is <{root.tag}>, not <sumoConfiguration>")
    options = {elem.tag: elem.get("value", "") for elem in root.iter() if elem.get("value") is not None}

    def files(option: str) -> list[FsPath]:
        names = [n.strip() for n in options.get(option, "").split(",") if n.strip()]
        out = [(file.parent / name).resolve() for name in names]
        for name, path in zip(names, out):
            if not path.is_file():
                raise NetworkError(f"{file}: {option} names {name!r}, which does not exist ({path})")
        return out

    nets = files("net-file")
    if not nets:
        raise NetworkError(f"{file}: no net-file; a scenario needs a network")
    return SumoConfig(
        file=file,
        net_file=nets[0],
        route_files=tuple(files("route-files")),
        additional_files=tuple(f for f in files("additional-files") if not _outputs_only(f)),
        begin=_time(file, "begin", options.get("begin", "0")),
        end=_time(file, "end", options.get("end", "inf")),
    )


#: Loads a scenario in libsumo and stops: what :func:`check_with_sumo` runs in a child
#: process (libsumo holds one simulation per process, and a run may want this one's).
_LOAD_ONLY = """
import sys, libsumo
try:
    libsumo.start(sys.argv[1:])
except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:
    print(str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__, file=sys.stderr)
    sys.exit(1)
libsumo.close()
"""


def check_with_sumo(config: SumoConfig, timeout_s: float = 300.0) -> None:
    """Let SUMO itself load a scenario's network, routes (all of them, ``--route-steps
    0``) and additional files before any run, simulating nothing. SUMO's refusal becomes
    one :class:`NetworkError` line naming the files and SUMO's words, which name the
    element (a vType's attribute, a route's unknown edge)."""
    import subprocess
    import sys

    args = ["sumo", "-n", str(config.net_file)]
    if config.route_files:
        args += ["-r", ",".join(str(f) for f in config.route_files)]
    if config.additional_files:
        args += ["-a", ",".join(str(f) for f in config.additional_files)]
    args += ["--begin", f"{config.begin:g}", "--route-steps", "0", "--no-step-log", "true"]
    args += ["--no-warnings", "true", "--xml-validation", "never"]
    done = subprocess.run([sys.executable, "-c", _LOAD_ONLY, *args], capture_output=True, text=True,
                          timeout=timeout_s)  # fmt: skip
    if done.returncode != 0:
        lines = [line for line in done.stderr.splitlines() if line.strip()]
        errors = [line for line in lines if line.startswith("Error:")] or lines[-1:]  # SUMO's own first
        why = errors[0].removeprefix("Error:").strip() if errors else f"SUMO exited with {done.returncode}"
        files = ", ".join(str(f) for f in [*config.route_files, *config.additional_files])
        raise NetworkError(f"{files}: SUMO refused it: {why}")


#: Additional-file elements that only ask SUMO to write outputs: such a file is left out
#: (its outputs would land beside the scenario, and a run writes its own).
OUTPUT_ELEMENTS = {"timedEvent", "edgeData", "laneData", "meandata", "edgeRelation", "tazRelation"}


def _outputs_only(path: FsPath) -> bool:
    try:
        tags = {child.tag for child in ET.parse(path).getroot()}
    except ET.ParseError:
        return False
    return bool(tags) and tags <= OUTPUT_ELEMENTS


def vtype_ids(paths) -> set[str]:
    """The vType ids that files define (SUMO refuses a vType defined twice)."""
    ids = set()
    for path in paths:
        try:
            ids |= {elem.get("id") for elem in ET.parse(path).getroot().iter("vType")}
        except ET.ParseError:
            continue
    return ids


def _time(file, option: str, text: str) -> float:
    """A SUMO time: seconds, or ``h:m:s`` / ``d:h:m:s``."""
    try:
        parts = [float(p) for p in text.split(":")]
    except ValueError:
        raise NetworkError(f"{file}: {option} = {text!r} is not a time (seconds or h:m:s)") from None
    seconds = 0.0
    for part, unit in zip(reversed(parts), (1.0, 60.0, 3600.0, 86400.0)):
        seconds += part * unit
    return seconds


#: Vehicle attributes a written route file keeps from the original demand.
KEPT_ATTRIBUTES = ("departLane", "departPos", "departSpeed", "arrivalLane", "arrivalPos", "arrivalSpeed")


def write_route_file(
    path, demands: list[Demand], vtypes: dict[str, dict], lanes: dict[str, int], defined=frozenset(),
    speed_factors: dict[str, float] | None = None,
) -> FsPath:
    """Every demand as a ``<vehicle>`` with its own ``<route>``, in order of departure.

    ``lanes`` gives an agent's start lane (its fitted path starts there), which replaces
    the demand's ``departLane``; an agent keeps its demand's ``departPos`` and
    ``departSpeed`` (the run places the agent where SUMO inserts it), else departs with its
    rear bumper at the route's start, at rest. That is not SUMO's own default speed
    (``--default.departspeed avg`` in SUMO 1.29: the lane's speed when it is free; see the
    README's soak for what taking it changed). It gets the speed factor its agent drives
    with (``speed_factors``). The others keep their own attributes. vTypes in
    ``defined`` (by the scenario's additional files) are not written again.
    """
    speed_factors = speed_factors or {}
    file = FsPath(path)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
    for vid, attrs in vtypes.items():
        if (vid == "DEFAULT_VEHTYPE" and not attrs) or vid in defined:
            continue
        body = " ".join(f"{k}={quoteattr(str(v))}" for k, v in attrs.items() if k != "id")
        lines.append(f"    <vType id={quoteattr(vid)} {body}/>")
    for d in sorted(demands, key=lambda d: d.depart):
        attrs = {k: v for k, v in d.attributes.items() if k in KEPT_ATTRIBUTES}
        if d.id in lanes:  # an agent starts on its path's first lane, SUMO's defaults else
            attrs = {"departPos": "base", "departSpeed": "0", **attrs, "departLane": str(lanes[d.id])}
        if d.id in speed_factors:
            attrs["speedFactor"] = f"{speed_factors[d.id]:g}"
        extra = "".join(f" {k}={quoteattr(str(v))}" for k, v in attrs.items())
        lines.append(
            f'    <vehicle id={quoteattr(d.id)} type={quoteattr(d.vtype)} depart="{d.depart:.2f}"{extra}>'
            f"<route edges={quoteattr(' '.join(d.edges))}/></vehicle>"
        )
    lines.append("</routes>")
    file.write_text("\n".join(lines) + "\n")
    return file


def write_vtypes(path, route_files, defined=frozenset()) -> FsPath | None:
    """The ``<vType>`` and ``<vTypeDistribution>`` elements of route files, as an additional
    file SUMO loads before any vehicle (its router needs a trip's vType); ``None`` if the
    files define none beyond ``defined`` (by the scenario's additional files)."""
    found = []
    for file in route_files:
        try:
            root = ET.parse(file).getroot()
        except (ET.ParseError, OSError):
            continue  # the route reader names what is wrong with it
        for elem in root:
            if elem.tag in ("vType", "vTypeDistribution") and elem.get("id") not in defined:
                found.append(ET.tostring(elem, encoding="unicode").strip())
    if not found:
        return None
    file = FsPath(path)
    file.write_text("<additional>\n" + "\n".join(found) + "\n</additional>\n")
    return file


#: Runs SUMO alone (libsumo, in a child process) and writes the vType and route each vehicle
#: had when SUMO inserted it, as JSON: what :func:`insertion_routes` runs.
_INSERTION_ROUTES = """
import json, sys, libsumo
out, steps = sys.argv[1], int(sys.argv[2])
libsumo.start(sys.argv[3:])
routes = {}
for _ in range(steps):
    libsumo.simulationStep()
    for vid in libsumo.simulation.getDepartedIDList():
        routes[vid] = [libsumo.vehicle.getTypeID(vid), list(libsumo.vehicle.getRoute(vid)),
                       libsumo.vehicle.getLaneIndex(vid)]
    if libsumo.simulation.getMinExpectedNumber() == 0:
        break
libsumo.close()
open(out, "w").write(json.dumps(routes))
"""


class Inserted(NamedTuple):
    """A vehicle as SUMO inserted it: the vType it drew (a ``vTypeDistribution``'s member),
    the route it was given, and the lane of its first edge SUMO put it on (``-1``: not
    known). Without a ``departLane`` SUMO 1.29 takes ``best_prob``: of the lanes that go on
    furthest along the route, the one with the most room behind its last vehicle
    (``MSEdge::getProbableLane``), which only the traffic of that moment decides."""

    vtype: str
    edges: tuple[str, ...]
    lane: int = -1


def insertion_routes(net_file, route_files, additional_files, begin: float, end: float, dt: float,
                     seed: int, timeout_s: float = 3600.0) -> dict[str, Inserted]:  # fmt: skip
    """The vType and route SUMO gives each vehicle of a demand when it inserts it, running
    the demand alone over ``[begin, end]`` with the coupled runs' options
    (:class:`fleet.traffic.sumo.SumoRun`) and ``seed``, in a child process.

    SUMO routes a trip at insertion with the travel times of the traffic then on the
    road (its rerouting device), so its routes are not ``findRoute``'s free-flow ones: on
    Ingolstadt's 15 minutes they differ for 17 % of the trips, and SUMO alone on the
    free-flow routes arrives 683 vehicles where it arrives 720 on its own. A route holds
    for the vType SUMO drew: ``fkk_in``'s flows draw bicycles too, whose routes take
    lanes a car may not. Vehicles that SUMO alone does not insert within the window are
    not in the result."""
    import json
    import math
    import subprocess
    import sys
    import tempfile

    from fleet.traffic.sumo import SumoRun

    run = SumoRun(FsPath(net_file), ",".join(str(f) for f in route_files),
                  [FsPath(f) for f in additional_files], begin=begin, end=end, dt=dt, seed=seed)  # fmt: skip
    steps = math.ceil((end - begin) / dt - 1e-9) if math.isfinite(end) else 10**9
    with tempfile.TemporaryDirectory(prefix="pathfleet-routes-") as work:
        out = FsPath(work) / "routes.json"
        args = [*run.arguments()[1:], "--ignore-route-errors", "true"]
        done = subprocess.run([sys.executable, "-c", _INSERTION_ROUTES, str(out), str(steps), "sumo", *args],
                              capture_output=True, text=True, timeout=timeout_s)  # fmt: skip
        if done.returncode != 0 or not out.exists():
            lines = [line for line in done.stderr.splitlines() if line.strip()]
            why = lines[-1] if lines else f"exit status {done.returncode}"
            files = ", ".join(str(f) for f in route_files)
            raise NetworkError(f"{files}: SUMO alone could not route the demand: {why}")
        found = json.loads(out.read_text())
        return {vid: Inserted(vtype, tuple(edges), lane) for vid, (vtype, edges, lane) in found.items()}


@contextmanager
def sumo_router(net_file, additional_files=(), route_files=()):
    """A trip router that is SUMO's own (``simulation.findRoute``, free-flow travel times,
    as SUMO routes a trip at insertion), as a context manager giving ``router(origin,
    destination, vtype) -> edges``. SUMO knows the vTypes and vTypeDistributions of the
    ``additional_files`` and the ``route_files``, so a trip is routed for its own vType and
    vClass."""
    import tempfile

    import libsumo

    args = ["sumo", "-n", str(net_file), "--no-step-log", "true", "--no-warnings", "true"]
    with tempfile.TemporaryDirectory(prefix="pathfleet-router-") as work:
        defined = vtype_ids(additional_files)
        from_routes = write_vtypes(FsPath(work) / "vtypes.add.xml", route_files, defined)
        vtype_files = [str(f) for f in additional_files] + ([str(from_routes)] if from_routes else [])
        if vtype_files:
            args += ["-a", ",".join(vtype_files)]
        try:
            libsumo.start(args)
        except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:
            raise NetworkError(f"{net_file}: SUMO could not load the network: {first_line(exc)}") from None

        def route(origin: str, destination: str, vtype: str):
            try:
                found = libsumo.simulation.findRoute(origin, destination, vType=vtype)
            except libsumo.TraCIException as exc:
                why = first_line(exc)
                raise NetworkError(f"no route from edge {origin!r} to {destination!r}: {why}") from None
            if not found.edges:
                raise NetworkError(
                    f"no route from edge {origin!r} to {destination!r}: SUMO cannot route it either"
                )
            return tuple(found.edges)

        try:
            yield route
        finally:
            libsumo.close()
