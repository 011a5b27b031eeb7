"""Experiment files (TOML): what to sweep, validated with errors that name file, key and value.

```toml
name = "tradeoff"
network = "../networks/data/curvy.net.xml"   # relative to this file
error_bound_m = 0.5
seed = 7
replicates = 1
max_time_s = 300
dt = 0.1

[routes]            # a count and a seed, or file = "x.rou.xml"
count = 30
seed = 1

[fleet]
agents = 1000
depart_every_s = 0.2
vehicle = "passenger"
interactions = true   # false: independent agents (a controller study)

[agent]             # defaults for every run
vmax = 13.9
amaxlat = 3.0
amaxlon = 3.0
Mp = 0.1            # gains from (Mp, ts), or Kpath and Kheading
ts = 2.0

[grid]              # every combination is one run
planner = ["time-optimal", "thesis"]
design = [{ Mp = 0.1, ts = 2.0 }, { Mp = 0.4, ts = 1.0 }]
gps_sigma = [0.02, 1.0]
```
"""

from __future__ import annotations

import itertools
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

#: Parameters a run may set, with their checks.
AGENT_KEYS = {
    "vmax": "positive",
    "amaxlat": "positive",
    "amaxlon": "positive",
    "Kpath": "positive",
    "Kheading": "non-negative",
    "Mp": "fraction",
    "ts": "positive",
    "planner": ("time-optimal", "thesis"),
    "localizer": ("truth", "thesis", "default"),
    "gps_sigma": "non-negative",
    "gps_rate_hz": "positive",
    "encoder_sigma": "non-negative",
    "agents": "count",
    "lateral_margin": "share",
    "steer_rate_margin": "portion",
    "geometry": ("g2", "g1"),
}
GRID_KEYS = set(AGENT_KEYS) | {"design"}


class ConfigError(ValueError):
    """A bad experiment file: names the file, the key, the value and what is allowed."""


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


def _fail(file, key, value, allowed):
    raise ConfigError(f"{file}: {key} = {value!r}: {allowed}")


def _check(file, key, value, rule):
    if isinstance(rule, tuple):
        if value not in rule:
            _fail(file, key, value, f"must be one of {list(rule)}")
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(file, key, value, "must be a number")
    if rule == "positive" and not value > 0:
        _fail(file, key, value, "must be positive")
    if rule == "non-negative" and not value >= 0:
        _fail(file, key, value, "must be zero or positive")
    if rule == "fraction" and not 0 < value < 1:
        _fail(file, key, value, "must lie strictly between 0 and 1 (0.1 for 10 % overshoot)")
    if rule == "share" and not 0 <= value < 1:
        _fail(file, key, value, "must lie in [0, 1)")
    if rule == "portion" and not 0 < value <= 1:
        _fail(file, key, value, "must lie in (0, 1]")
    if rule == "count" and not (int(value) == value and value >= 1):
        _fail(file, key, value, "must be a whole number of at least 1")


def load_experiment(path) -> Experiment:
    """Read and validate an experiment file."""
    file = Path(path)
    if not file.is_file():
        raise ConfigError(f"{file}: no such experiment file")
    try:
        raw = tomllib.loads(file.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{file}: not valid TOML ({exc})") from None
    known = {
        "name",
        "network",
        "error_bound_m",
        "seed",
        "replicates",
        "max_time_s",
        "dt",
        "routes",
        "fleet",
        "agent",
        "grid",
        "kind",
        "laps",
    }
    for key in raw:
        if key not in known:
            _fail(file, key, raw[key], f"is not a known key; use one of {sorted(known)}")
    kind = raw.get("kind", "fleet")
    if kind not in ("fleet", "highway-peer"):
        _fail(file, "kind", kind, "must be 'fleet' or 'highway-peer'")
    network = raw.get("network", "")
    net_path = (file.parent / network).resolve() if network else Path()
    if kind == "fleet":
        if not network:
            _fail(file, "network", network, "give the path of a SUMO .net.xml (relative to this file)")
        if not net_path.is_file():
            _fail(file, "network", network, f"no such file {net_path}")
    for key, rule in (
        ("error_bound_m", "positive"),
        ("max_time_s", "positive"),
        ("dt", "positive"),
        ("replicates", "count"),
        ("seed", "non-negative"),
    ):
        if key in raw:
            _check(file, key, raw[key], rule)
    agent = raw.get("agent", {})
    for key, value in agent.items():
        if key not in AGENT_KEYS:
            _fail(file, f"agent.{key}", value, f"is not a run parameter; use one of {sorted(AGENT_KEYS)}")
        _check(file, f"agent.{key}", value, AGENT_KEYS[key])
    grid = raw.get("grid", {})
    for key, values in grid.items():
        if key not in GRID_KEYS:
            _fail(file, f"grid.{key}", values, f"cannot be swept; use one of {sorted(GRID_KEYS)}")
        if not isinstance(values, list) or not values:
            _fail(file, f"grid.{key}", values, "must be a non-empty list of values")
        for v in values:
            if key == "design":
                if not isinstance(v, dict) or not set(v) <= {"Mp", "ts", "Kpath", "Kheading"} or not v:
                    _fail(
                        file, "grid.design", v, "each entry is a table of Mp and ts (or Kpath and Kheading)"
                    )
                for k2, v2 in v.items():
                    _check(file, f"grid.design.{k2}", v2, AGENT_KEYS[k2])
            else:
                _check(file, f"grid.{key}", v, AGENT_KEYS[key])
    routes = raw.get("routes", {"count": 20, "seed": 0})
    if "file" in routes:
        routes = {**routes, "file": str((file.parent / routes["file"]).resolve())}
    elif "count" in routes:
        _check(file, "routes.count", routes["count"], "count")
    fleet = raw.get("fleet", {})
    if "agents" in fleet:
        _check(file, "fleet.agents", fleet["agents"], "count")
    if "interactions" in fleet and not isinstance(fleet["interactions"], bool):
        _fail(file, "fleet.interactions", fleet["interactions"], "must be true or false")
    if "depart_every_s" in fleet:
        _check(file, "fleet.depart_every_s", fleet["depart_every_s"], "non-negative")
    has_gains = (
        any(k in agent for k in ("Mp", "Kpath")) or "design" in grid or "Mp" in grid or "Kpath" in grid
    )
    if not has_gains:
        _fail(file, "agent", agent, "give gains: Mp and ts, or Kpath and Kheading")
    return Experiment(
        file=file,
        name=raw.get("name", file.stem),
        network=net_path,
        error_bound_m=float(raw.get("error_bound_m", 0.5)),
        seed=int(raw.get("seed", 0)),
        replicates=int(raw.get("replicates", 1)),
        max_time_s=float(raw.get("max_time_s", 300.0)),
        dt=float(raw.get("dt", 0.1)),
        routes=routes,
        fleet=fleet,
        agent=agent,
        grid=grid,
        raw=raw,
        kind=kind,
    )
