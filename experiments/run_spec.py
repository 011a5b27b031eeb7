"""An experiment as its runs need it: one frozen, typed value from the validated experiment
to the built fleet (issue 24 item 2).

:func:`run_spec` makes a :class:`RunSpec` from a loaded
:class:`~experiments.config.Experiment` once, in the sweep. The value goes as it is to
every run, in a process of its own or on Dask (it pickles), and
:func:`experiments.point_fleet.build` builds a run point's fleet from it. It holds no
dicts and takes no JSON round trip: the scenario's ``.sumocfg`` is the
:class:`~networks.scenario.SumoConfig` read when the experiment was loaded, and the
vehicle is its :class:`~fleet.vehicle.VehiclePreset`. A run point's own settings (the
grid's, which become the run's columns) stay a mapping of names to values.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, replace
from pathlib import Path

from fleet.vehicle import VehiclePreset, preset
from networks.scenario import SumoConfig


@dataclass(frozen=True)
class RouteSource:
    """What fixes an experiment's vehicles and their fitted routes: the network (a
    scenario's own, ``scenario.net_file``), the demand (a scenario, route files, or
    ``count`` random routes), which vehicles are agents (``agent_share``, drawn with
    ``agent_seed``), the run's window (a demand ends with it) and step (SUMO's routes at
    insertion come from a run with the runs' step). Equal sources give equal routes: the
    key of :func:`experiments.point_fleet.route_set`."""

    network: Path
    scenario: SumoConfig | None = None
    files: tuple[Path, ...] = ()
    count: int | None = None
    seed: int = 0
    on_error: str = "skip"
    allow_turnarounds: bool = False
    agent_share: float = 1.0
    agent_seed: int = 0
    max_time_s: float = math.inf
    dt: float = 0.1


@dataclass(frozen=True)
class AloneFigures:
    """SUMO alone's baseline on the same demand (:func:`experiments.baseline.sumo_alone`):
    each vehicle's travel time [s], the lane it left each edge of more than one lane from,
    and the totals a run is set beside."""

    durations: tuple[tuple[str, float], ...]
    arrived: int
    teleports: int
    sumo_collisions: int
    overlaps_per_1000_km: float
    lanes: tuple[tuple[str, tuple[tuple[str, int], ...]], ...] = ()

    @classmethod
    def of(cls, alone: dict) -> AloneFigures:
        lanes = tuple((vid, tuple(edges.items())) for vid, edges in alone["lanes"].items())
        return cls(tuple(alone["durations"].items()), int(alone["arrived"]), int(alone["teleports"]),
                   int(alone["sumo_collisions"]), float(alone["overlaps_per_1000_km"]), lanes)  # fmt: skip


@dataclass(frozen=True)
class RunSpec:
    """Everything besides a point's own settings that its run needs.

    ``agents`` is the fleet's count (random routes), or a cap on a demand's agents when
    ``agents_given``; ``identity`` is the experiment's identity as JSON text (run ids hash
    it, :func:`experiments.runner.run_id`); ``out`` the results folder; ``sumo_alone`` the
    baseline every run is compared with, once measured."""

    name: str
    routes: RouteSource
    vehicle: VehiclePreset
    agents: int = 100
    depart_every_s: float = 1.0
    interactions: bool = True
    agents_given: bool = False
    seed: int = 0
    dt: float = 0.1
    max_time_s: float = 300.0
    error_bound_m: float = math.inf
    geometry: str = "g2"
    fcd: bool = False
    tripinfo: bool = False
    identity: str = "{}"
    out: Path | None = None
    sumo_alone: AloneFigures | None = None

    def route_source(self, point) -> RouteSource:
        """The routes of run ``point``: its own ``agent_share``, if it sweeps one."""
        share = float(point.get("agent_share", self.routes.agent_share)) if point else self.routes.agent_share
        return replace(self.routes, agent_share=share)


def run_spec(exp, identity: str, out) -> RunSpec:
    """The :class:`RunSpec` of a loaded experiment (:class:`experiments.config.Experiment`)."""
    routes, fleet = exp.routes, exp.fleet
    source = RouteSource(
        network=Path(exp.network), scenario=exp.sumo_config,
        files=tuple(Path(f) for f in routes.get("file", ())),
        count=routes.get("count"), seed=int(routes.get("seed", 0)), on_error=routes.get("on_error", "skip"),
        allow_turnarounds=bool(routes.get("allow_turnarounds", False)),
        agent_share=float(fleet["agent_share"]), agent_seed=int(exp.seed), max_time_s=float(exp.max_time_s),
        dt=float(exp.dt),
    )  # fmt: skip
    raw_fleet = exp.raw.get("fleet", {}) if isinstance(exp.raw.get("fleet"), dict) else {}
    return RunSpec(
        name=exp.name, routes=source, vehicle=preset(fleet["vehicle"]), agents=int(fleet["agents"]),
        depart_every_s=float(fleet["depart_every_s"]), interactions=bool(fleet["interactions"]),
        agents_given="agents" in raw_fleet or "agents" in exp.agent or "agents" in exp.grid,
        seed=int(exp.seed), dt=float(exp.dt), max_time_s=float(exp.max_time_s),
        error_bound_m=float(exp.error_bound_m), geometry=exp.geometry, fcd=bool(exp.output.get("fcd")),
        tripinfo=bool(exp.output.get("tripinfo")), identity=identity, out=Path(out),
    )  # fmt: skip


@dataclass(frozen=True)
class CoupledOutputs:
    """The files a coupled run writes beside its parquet (FCD, SUMO's tripinfo): hidden
    names (``.<id>.*``) while it runs, :meth:`publish`-ed under their own when it has
    ended well, :meth:`discard`-ed when it has not, so no partial file stays."""

    fcd: Path | None = None
    tripinfo: Path | None = None

    @classmethod
    def of_run(cls, spec: RunSpec, runs: Path, rid: str) -> CoupledOutputs:
        return cls(runs / f".{rid}.fcd.xml.gz" if spec.fcd else None,
                   runs / f".{rid}.tripinfo.xml" if spec.tripinfo else None)  # fmt: skip

    def files(self) -> list[Path]:
        return [f for f in (self.fcd, self.tripinfo) if f is not None]

    def publish(self) -> None:
        for tmp in self.files():
            os.replace(tmp, tmp.with_name(tmp.name[1:]))

    def discard(self) -> None:
        for tmp in self.files():
            tmp.unlink(missing_ok=True)
