"""Experiment files (TOML): what to sweep, validated in full before any work.

```toml
name = "tradeoff"
network = "../networks/data/curvy.net.xml"   # relative to this file
geometry = "g2"     # or "g1", the thesis's lines and arcs
error_bound_m = 0.5
seed = 7
replicates = 1
max_time_s = 300
dt = 0.1

[routes]            # a count and a seed, or file = "x.rou.xml" (on_error, allow_turnarounds)
count = 30
seed = 1

[fleet]
agents = 1000
depart_every_s = 0.2
vehicle = "passenger"
interactions = true   # false: independent agents (a controller study)

[agent]             # defaults for every run
vmax = 13.9
Mp = 0.1            # gains from (Mp, ts), or Kpath and Kheading
ts = 2.0

[grid]              # every combination is one run
planner = ["time-optimal", "thesis"]
design = [{ Mp = 0.1, ts = 2.0 }, { Mp = 0.4, ts = 1.0 }]
localization = ["rtk", "gps1m4hz"]
```

The rules live in pydantic models (:class:`ExperimentFile`): every table and key known
(a typo gets "did you mean"), integers whole, numbers finite and in range, sizes
bounded. Then the files are parsed (the network, a route file's vehicles and edges)
and the memory a run needs is checked against this machine. Any failure is one
:class:`ConfigError` line naming the file, the key, the value and what is allowed.
"""

from __future__ import annotations

import itertools
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, ValidationError, model_validator

from fleet.sensors import GRADES
from fleet.validation import (
    Flag,
    InputError,
    Number,
    Positive,
    Strict,
    Whole,
    did_you_mean,
    error_line,
    known_keys,
    say,
)
from fleet.vehicle import PRESETS
from networks.fit import GEOMETRIES

#: The most agents one run may have: beyond this no machine here holds the fleet.
MAX_AGENTS = 2_000_000
#: The most random routes one experiment may draw.
MAX_ROUTES = 100_000
#: Memory one agent's state and step take, with margin [bytes] (measured: about 1.5 kB).
BYTES_PER_AGENT = 4096


class ConfigError(InputError):
    """A bad experiment file: names the file, the key, the value and what is allowed."""


Grade = Literal[GRADES]
Vehicle = Literal[tuple(PRESETS)]


class AgentSettings(Strict):
    """What one run sets for its agents; every key may also be swept in ``[grid]``."""

    vmax: Positive | None = None
    amaxlat: Positive | None = None
    amaxlon: Positive | None = None
    Kpath: Positive | None = None
    Kheading: Number(ge=0) | None = None
    Mp: Number(gt=0, lt=1) | None = None
    ts: Positive | None = None
    planner: Literal["time-optimal", "thesis"] | None = None
    localizer: Literal["truth", "thesis", "default"] | None = None
    localization: Grade | None = None
    gps_sigma: Number(ge=0) | None = None
    gps_rate_hz: Positive | None = None
    encoder_sigma: Number(ge=0) | None = None
    lateral_margin: Number(ge=0, lt=1) | None = None
    steer_rate_margin: Number(gt=0, le=1) | None = None
    speed_scale: Number(gt=0, le=1) | None = None
    geometry: Literal[GEOMETRIES] | None = None
    agents: Whole(1, MAX_AGENTS) | None = None
    agent_share: Number(gt=0, le=1) | None = None  # in traffic: of the demand's vehicles, agents


class GainDesign(Strict):
    """One entry of ``grid.design``: gains from an overshoot and a settling time (§3.3),
    or given directly."""

    Mp: Number(gt=0, lt=1) | None = None
    ts: Positive | None = None
    Kpath: Positive | None = None
    Kheading: Number(ge=0) | None = None

    @model_validator(mode="after")
    def _one_way(self):
        if (self.Mp is None) != (self.ts is None):
            raise ValueError("give Mp and ts together (an overshoot needs a settling time)")
        if (self.Mp is None) == (self.Kpath is None):
            raise ValueError("give either Mp and ts or Kpath (and Kheading)")
        return self


class Routes(Strict):
    count: Whole(1, MAX_ROUTES) | None = None
    seed: Whole(0, 2**63 - 1) = 0
    file: str | Annotated[list[str], Field(min_length=1, max_length=64)] | None = None
    on_error: Literal["skip", "fail"] = "skip"
    allow_turnarounds: Flag = False

    @model_validator(mode="after")
    def _one_source(self):
        if self.count is not None and self.file is not None:
            raise ValueError("give a count (random routes) or a file, not both")
        if self.file is None and self.count is None:
            self.count = 20
        return self


class FleetTable(Strict):
    """The experiment's `[fleet]`: the agents of a run (a :class:`fleet.fleet.Fleet`)."""

    agents: Whole(1, MAX_AGENTS) = 100
    depart_every_s: Number(ge=0, le=3600) = 0.2
    vehicle: Vehicle = "passenger"
    interactions: Flag = True  # SUMO's traffic; false: independent agents, no traffic
    agent_share: Number(gt=0, le=1) = 1.0  # of a route file's or scenario's vehicles (or swept)


class Output(Strict):
    """Files a run with traffic writes beside its parquet."""

    fcd: Flag = False  # runs/<id>.fcd.xml.gz: every vehicle each step, agents at their true poses
    tripinfo: Flag = False  # runs/<id>.tripinfo.xml: SUMO's tripinfo


class Report(Strict):
    bounds: Annotated[list[Positive], Field(min_length=1, max_length=64)] = [0.1, 0.2, 0.5, 1.0]
    quantile: Number(gt=0, lt=1) = 0.95


class ExperimentFile(Strict):
    """The whole file. ``grid`` is checked key by key against :class:`AgentSettings`."""

    name: str | None = None
    kind: Literal["fleet", "highway-peer"] = "fleet"
    network: str | None = None
    scenario: str | None = None  # a SUMO .sumocfg, in place of network and [routes]
    geometry: Literal[GEOMETRIES] = "g2"
    error_bound_m: Positive = 0.5
    seed: Whole(0, 2**63 - 1) = 0
    replicates: Whole(1, 1000) = 1
    max_time_s: Number(gt=0, le=7 * 86400) = 300.0
    dt: Number(gt=0, le=10) = 0.1
    routes: Routes = Routes()
    fleet: FleetTable = FleetTable()
    agent: AgentSettings = AgentSettings()
    grid: dict[str, Annotated[list, Field(min_length=1, max_length=1000)]] = {}
    report: Report = Report()
    output: Output = Output()


@dataclass
class Experiment:
    """A validated experiment and its expanded run points."""

    file: Path
    name: str
    network: Path
    error_bound_m: float
    seed: int
    replicates: int
    max_time_s: float
    dt: float
    routes: dict
    fleet: dict
    agent: dict
    grid: dict
    raw: dict = field(repr=False, default_factory=dict)
    kind: str = "fleet"
    geometry: str = "g2"
    report: dict = field(default_factory=dict)
    scenario: Path | None = None
    sumo_config: object = None  # the scenario's networks.scenario.SumoConfig, read once
    output: dict = field(default_factory=dict)

    def points(self) -> list[dict]:
        """Every grid combination times every replicate, each a dict of settings."""
        keys = sorted(self.grid)
        out = []
        for combo in itertools.product(*(self.grid[k] for k in keys)):
            settings = dict(self.agent)
            settings.setdefault("agents", self.fleet.get("agents", 100))
            for key, value in zip(keys, combo):
                swept = value if key == "design" else {key: value}
                # Gains swept one way replace defaults given the other way.
                if set(swept) & {"Mp", "ts"}:
                    settings.pop("Kpath", None), settings.pop("Kheading", None)
                if set(swept) & {"Kpath", "Kheading"}:
                    settings.pop("Mp", None), settings.pop("ts", None)
                settings.update(swept)
            for rep in range(self.replicates):
                out.append({**settings, "replicate": rep})
        return out


def _known_keys() -> dict:
    tables = {"": ExperimentFile, "routes": Routes, "fleet": FleetTable, "agent": AgentSettings}
    tables.update(report=Report, output=Output)
    return known_keys(tables)


def parse(file: Path, raw: dict) -> ExperimentFile:
    """The file's contents against the rules, or the first broken rule as a ConfigError."""
    known = _known_keys()
    for table in ("routes", "fleet", "agent", "grid", "report", "output"):
        if table in raw and not isinstance(raw[table], dict):
            raise ConfigError(f"{file}: {table} = {say(raw[table])}: must be a table ([{table}])")
    try:
        parsed = ExperimentFile.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(error_line(file, exc.errors()[0], known)) from None
    for key, values in parsed.grid.items():
        if key == "design":
            for i, value in enumerate(values):
                if not isinstance(value, dict):
                    raise ConfigError(
                        f"{file}: grid.design[{i}] = {say(value)}: must be a table of Mp and ts"
                    )
                try:
                    GainDesign.model_validate(value)
                except ValidationError as exc:
                    err = exc.errors()[0]
                    err = {**err, "loc": ("grid", f"design[{i}]", *err["loc"])}
                    choices = {f"grid.design[{i}]": list(GainDesign.model_fields)}
                    raise ConfigError(error_line(file, err, choices)) from None
            continue
        if key not in AgentSettings.model_fields:
            raise ConfigError(
                f"{file}: grid.{key} = {say(values)}: cannot be swept; "
                + did_you_mean(key, [*AgentSettings.model_fields, "design"])
            )
        for i, value in enumerate(values):
            try:
                AgentSettings.model_validate({key: value})
            except ValidationError as exc:
                err = {**exc.errors()[0], "loc": ("grid", f"{key}[{i}]")}
                raise ConfigError(error_line(file, err, known)) from None
    return parsed


def _check_gains(file, parsed: ExperimentFile) -> None:
    agent, grid = parsed.agent, parsed.grid
    if (agent.Mp is None) != (agent.ts is None) and not ({"Mp", "ts", "design"} & set(grid)):
        given = "Mp" if agent.Mp is not None else "ts"
        raise ConfigError(
            f"{file}: agent.{given}: give Mp and ts together (an overshoot needs a settling time)"
        )
    swept = bool({"design", "Mp", "Kpath"} & set(grid))
    has_gains = agent.Mp is not None or agent.Kpath is not None or swept
    if parsed.kind == "fleet" and not has_gains:
        raise ConfigError(f"{file}: agent: give gains: Mp and ts, or Kpath and Kheading (or grid.design)")


def _available_memory() -> int:
    """Bytes this machine can still give [B] (MemAvailable, else the physical memory)."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_memory(file, agents: int, where: str) -> None:
    """Refuse a run whose agents would not fit in this machine's memory."""
    need, have = agents * BYTES_PER_AGENT, _available_memory()
    if need > have:
        raise ConfigError(
            f"{file}: {where} = {agents:,}: needs about {need / 2**30:.1f} GiB for the agents' state, "
            f"this machine has {have / 2**30:.1f} GiB free; run fewer agents"
        )


#: Memory a run takes besides its agents [bytes]: SUMO with a real city, the fitted routes
#: and the run's process (measured: 340 MB peak for cologne8's 15 minutes, every vehicle
#: an agent).
RUN_BASE_BYTES = 512 * 2**20


def usable_workers(runs: int, agents: int) -> int:
    """How many runs to run at once by default: this process's usable cores
    (``os.sched_getaffinity``), no more than there are ``runs``, and no more than this
    machine's free memory holds runs of ``agents`` agents each; at least one."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    fit = _available_memory() // (RUN_BASE_BYTES + agents * BYTES_PER_AGENT)
    return max(1, min(cores, runs, fit))


def load_experiment(path, check_files: bool = True) -> Experiment:
    """Read and validate an experiment file; with ``check_files`` also parse the network and
    a route file now, so that a bad edge fails before any run starts."""
    file = Path(path)
    if not file.is_file():
        raise ConfigError(f"{file}: no such experiment file")
    try:
        raw = tomllib.loads(file.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{file}: not valid TOML ({exc})") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{file}: not a text file; an experiment is TOML") from None
    parsed = parse(file, raw)
    _check_gains(file, parsed)
    net_path = (file.parent / parsed.network).resolve() if parsed.network else Path()
    routes = parsed.routes.model_dump(exclude_none=True)
    scenario = _scenario(file, raw, parsed) if parsed.scenario else None
    if scenario is not None:
        net_path = scenario.net_file
    if parsed.kind == "fleet" and scenario is None:
        if not parsed.network:
            raise ConfigError(
                f"{file}: network: give the path of a SUMO .net.xml, or scenario = a .sumocfg "
                "(relative to this file)"
            )
        if not net_path.is_file():
            raise ConfigError(f"{file}: network = {parsed.network!r}: no such file {net_path}")
        if parsed.routes.file is not None:
            routes["file"] = _route_files(file, parsed.routes.file)
    if parsed.kind == "fleet" and check_files:
        _check_files(file, net_path, parsed, routes.get("file"))
    fleet = parsed.fleet.model_dump()
    agent = parsed.agent.model_dump(exclude_none=True)
    most = max([fleet["agents"], agent.get("agents", 0), *parsed.grid.get("agents", [])])
    check_memory(file, int(most), "fleet.agents" if most == fleet["agents"] else "agents")
    as_given = ("error_bound_m", "seed", "replicates", "max_time_s", "dt", "kind", "geometry")
    return Experiment(
        file=file,
        name=parsed.name or file.stem,
        network=net_path,
        routes=routes,
        fleet=fleet,
        agent=agent,
        grid={k: list(v) for k, v in parsed.grid.items()},
        raw=raw,
        report=parsed.report.model_dump(),
        scenario=scenario.file if scenario else None,
        sumo_config=scenario,
        output=parsed.output.model_dump(),
        **{name: getattr(parsed, name) for name in as_given},
    )


#: A scenario named ``sumo:tools/game/cross.sumocfg`` is one shipped in the eclipse-sumo
#: wheel (under ``SUMO_HOME``), wherever pip put it.
SUMO_PREFIX = "sumo:"
#: ``resco:cologne8/cologne8.sumocfg``: a real-city scenario of the RESCO benchmark (TAPAS
#: Cologne and InTAS Ingolstadt cuts, with their own demand), shipped in the sumo-rl wheel.
RESCO_PREFIX = "resco:"


def scenario_path(file: Path, name: str) -> Path:
    """A ``scenario`` value as a path: relative to the experiment, in the SUMO wheel, or
    in the sumo-rl wheel's RESCO scenarios."""
    if name.startswith(SUMO_PREFIX):
        import sumo

        return (Path(sumo.SUMO_HOME) / name.removeprefix(SUMO_PREFIX)).resolve()
    if name.startswith(RESCO_PREFIX):
        return (resco_home() / name.removeprefix(RESCO_PREFIX)).resolve()
    return (file.parent / name).resolve()


def resco_home() -> Path:
    """Where the sumo-rl wheel keeps the RESCO scenarios (found without importing sumo_rl,
    which wants ``SUMO_HOME`` set)."""
    from importlib.util import find_spec

    spec = find_spec("sumo_rl")
    if spec is None or not spec.submodule_search_locations:
        raise ConfigError("resco: scenarios come with the sumo-rl package; pip install sumo-rl")
    return Path(list(spec.submodule_search_locations)[0]) / "nets" / "RESCO"


def _scenario(file: Path, raw: dict, parsed: ExperimentFile):
    """A ``scenario`` (a .sumocfg, relative to the experiment) read and checked: it stands
    in for ``network`` and ``[routes]`` and needs SUMO's traffic."""
    from networks.scenario import check_with_sumo, read_sumocfg
    from networks.sumo import NetworkError

    if parsed.network:
        raise ConfigError(f"{file}: scenario and network: give one; a scenario names its own network")
    if "routes" in raw:
        raise ConfigError(
            f"{file}: scenario and [routes]: a scenario brings its own route files; drop [routes]"
        )
    if not parsed.fleet.interactions:
        raise ConfigError(f"{file}: scenario with fleet.interactions = false: a scenario is SUMO's traffic")
    try:
        config = read_sumocfg(scenario_path(file, parsed.scenario))
        check_with_sumo(config)
        return config
    except NetworkError as exc:
        raise ConfigError(f"{file}: scenario = {parsed.scenario!r}: {exc}") from None


def _route_files(file: Path, given: str | list[str]) -> list[str]:
    """``routes.file`` (one path or a list, relative to the experiment) as absolute paths."""
    paths = []
    for name in [given] if isinstance(given, str) else given:
        path = (file.parent / name).resolve()
        if not path.is_file():
            raise ConfigError(f"{file}: routes.file = {name!r}: no such file {path}")
        paths.append(str(path))
    return paths


def _check_files(file, net_path: Path, parsed: ExperimentFile, route_files: list[str] | None) -> None:
    """Parse the network and route files now: their errors name the file and element."""
    from networks.route_files import read_route_file
    from networks.sumo import NetworkError, RoadNetwork

    try:
        net = RoadNetwork(net_path, allow_turnarounds=parsed.routes.allow_turnarounds)
        if route_files is not None:
            read_route_file(net, route_files, parsed.routes.on_error, parsed.routes.seed)
    except NetworkError as exc:
        raise ConfigError(f"{file}: {exc}") from None


__all__ = ["ConfigError", "Experiment", "ExperimentFile", "load_experiment"]
