"""``pathfleet tune EXP --bound B``: the largest speed scale whose agents hold an error bound.

For each setting of the experiment (its grid without ``speed_scale``), bisection on
``speed_scale`` in (0, 1] finds the largest scale at which the ``quantile`` of agents'
max cross-track error is at most ``bound`` (an agent that does not complete counts as
exceeding it). The probes run in lockstep, all settings' probes of one round as one
batch of ordinary runs in the output folder, so that a tune resumes like a sweep and a
probe is reused by a later tune of another bound.

The bisection assumes that error falls as the scale falls, as it does when the
follower's errors come from speed (THESIS.md §7.3): it probes 1 first, then halves the
gap between the largest scale that held (0 until one has) and the smallest that did not,
on multiples of the tolerance, until the gap is at most the tolerance. A setting that
never holds ends with the reason: its agents do not finish in ``max_time_s`` at the
slowest scale tried, or even that scale misses the bound.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import pandas as pd

from experiments.analysis import held_error, scored_error
from experiments.config import Experiment
from experiments.runner import RUNS, Sweep

#: Scales are probed on this grid's multiples by default [share of the limits].
DEFAULT_TOLERANCE = 0.01


@dataclass
class Probe:
    speed_scale: float
    holds: bool
    quantile_error_m: float
    time_ratio: float
    agents: int
    completed: int


@dataclass
class Tuned:
    """One setting's answer: the largest scale that holds the bound (``None`` if none does)."""

    setting: dict
    tolerance: float
    probes: list[Probe] = field(default_factory=list)
    lo: Probe | None = None  # the largest scale that held
    hi: Probe | None = None  # the smallest scale that did not
    reason: str = ""

    @property
    def finished(self) -> bool:
        if self.reason:
            return True
        if self.lo is None:
            return False
        return self.hi is None or self.hi.speed_scale - self.lo.speed_scale <= self.tolerance + 1e-9

    def row(self, quantile: float) -> dict:
        best = self.lo
        return {
            **self.setting,
            "speed_scale": best.speed_scale if best else None,
            "time_ratio": best.time_ratio if best else None,
            "quantile_error_m": best.quantile_error_m if best else None,
            "quantile": quantile,
            "agents": best.agents if best else 0,
            "runs": len(self.probes),
            "reason": self.reason,
        }


def base_settings(exp: Experiment) -> list[dict]:
    """The experiment's settings with ``speed_scale`` left to the tune, replicates pooled."""
    seen, out = set(), []
    for point in exp.points():
        setting = {k: v for k, v in point.items() if k not in ("speed_scale", "replicate")}
        key = json.dumps(setting, sort_keys=True, default=float)
        if key not in seen:
            seen.add(key)
            out.append(setting)
    return out


def tune(
    exp: Experiment,
    out,
    bound: float,
    quantile: float = 0.95,
    tolerance: float = DEFAULT_TOLERANCE,
    workers: int = 1,
    progress: bool = False,
    force_new: bool = False,
    say=print,
) -> list[Tuned]:
    """Bisect every setting's speed scale; returns one :class:`Tuned` per setting."""
    settings = base_settings(exp)
    sweep = Sweep.open(exp, out, settings, force_new, say)
    tuned = [Tuned(s, tolerance) for s in settings]
    next_scale = {id(t): 1.0 for t in tuned}
    while next_scale:
        batch = [t for t in tuned if id(t) in next_scale]
        points = [_point(t.setting, next_scale[id(t)], rep) for t in batch for rep in range(exp.replicates)]
        counts = sweep.run(points, workers, progress=progress)
        for t in batch:
            scale = next_scale.pop(id(t))
            probe = _probe(sweep, t.setting, scale, exp.replicates, bound, quantile)
            if isinstance(probe, str):
                t.reason = probe
                continue
            t.probes.append(probe)
            _narrow(t, probe, quantile)
            if not t.finished:
                next_scale[id(t)] = _next(t, tolerance)
        if counts["failed"] and not any(t.probes for t in tuned):
            break
    return tuned


def _point(setting: dict, scale: float, replicate: int) -> dict:
    return {**setting, "speed_scale": scale, "replicate": replicate}


def _probe(sweep: Sweep, setting, scale, replicates, bound, quantile) -> Probe | str:
    """A probe's verdict from its runs' rows, or the reason it has none."""
    frames = []
    for rep in range(replicates):
        rid = sweep.run_id(_point(setting, scale, rep))
        file = sweep.out / RUNS / f"{rid}.parquet"
        if not file.exists():
            error = sweep.out / RUNS / f"{rid}.error.json"
            why = json.loads(error.read_text())["reason"] if error.exists() else "no result"
            return f"the run at speed_scale {scale:g} failed: {why}"
        frames.append(pd.read_parquet(file))
    df = pd.concat(frames, ignore_index=True)
    completed = int(df["completed"].sum())
    q = held_error(scored_error(df), quantile)
    ratio = float(df.loc[df["completed"], "time_ratio"].mean()) if completed else math.nan
    return Probe(scale, q <= bound, q, ratio, len(df), completed)


def _narrow(t: Tuned, probe: Probe, quantile: float) -> None:
    """Move the bracket to the probe. Nothing held yet and a probe whose agents do not
    finish in time (slower ones finish fewer), or a bracket below the tolerance, end the
    setting with the reason."""
    if probe.holds and (t.lo is None or probe.speed_scale > t.lo.speed_scale):
        t.lo = probe
    if not probe.holds and (t.hi is None or probe.speed_scale < t.hi.speed_scale):
        t.hi = probe
    if t.lo is not None:
        return
    finished = [p for p in t.probes if p.completed >= quantile * p.agents]
    if probe.completed < quantile * probe.agents:
        if not finished:
            t.reason = (
                f"no scale tried lets {quantile:.0%} of agents finish; raise max_time_s or check the routes"
            )
            return
        slowest = min(finished, key=lambda p: p.speed_scale)
        t.reason = (
            f"at speed_scale {probe.speed_scale:g} under {quantile:.0%} of agents finish within max_time_s; "
            f"at {slowest.speed_scale:g} the {quantile:.0%} error is {slowest.quantile_error_m:.3g} m"
        )
    elif t.hi.speed_scale <= t.tolerance + 1e-9:
        t.reason = (
            f"even at speed_scale {probe.speed_scale:g} the {quantile:.0%} error is "
            f"{probe.quantile_error_m:.3g} m; the bound needs better localization or gains"
        )


def _next(t: Tuned, tolerance: float) -> float:
    """The middle of the bracket (from 0 while nothing has held), on the tolerance's grid."""
    lo = t.lo.speed_scale if t.lo is not None else 0.0
    mid = 0.5 * (lo + t.hi.speed_scale)
    snapped = round(round(mid / tolerance) * tolerance, 10)
    if not lo < snapped < t.hi.speed_scale:
        snapped = round(mid, 10)
    return snapped
