"""``pathfleet tune EXP --bound B [--max-overlaps X]``: the largest speed scale that holds a bound.

For each setting of the experiment (its grid without ``speed_scale``), the tune finds the
largest ``speed_scale`` in (0, 1] at which the ``quantile`` of agents' max cross-track
error is at most ``bound`` (an agent that fails counts as exceeding it; in traffic one
censored at the window's end counts with its error so far) and, in traffic with
``max_overlaps``, whose agents have at most that many overlap episodes per 1,000 km.
The probes run in lockstep, all settings' probes of one round as one batch of ordinary
runs in the output folder, so that a tune resumes like a sweep and a probe is reused
by a later tune of another bound.

Bisection assumes that the criteria hold below a scale once they hold at it. That is
true where the follower's errors come from speed (THESIS.md §7.3), not always in
traffic or with noisy localization: on real city routes with RTK the p95 error was
0.074 m at full speed and 0.086 m at a quarter of it. So the tune first scans a
coarse grid (:data:`SCAN`), says where the error is not monotone in speed, and
bisects only inside the fastest bracket that holds: between the fastest scanned scale
that holds and the next scanned scale above it, on multiples of the tolerance, until
the gap is at most the tolerance. A setting that holds nowhere on the scan is bisected
below its slowest scale, and ends with the reason: its agents do not finish in
``max_time_s``, or even the slowest scale tried misses the bound.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from experiments.analysis import ratio_column, scored_error, setting_table
from experiments.config import Experiment
from experiments.runner import RUNS, Sweep

#: Scales are probed on this grid's multiples by default [share of the limits].
DEFAULT_TOLERANCE = 0.01
#: The coarse scan before the bisection [share of the limits].
SCAN = (0.25, 0.5, 0.75, 1.0)
#: An error larger at a slower scale by more than this share is reported as not monotone.
MONOTONE_SLACK = 0.05


@dataclass
class Probe:
    speed_scale: float
    holds: bool
    quantile_error_m: float
    time_ratio: float  # against SUMO alone's times in traffic with a baseline, else the time-optimal
    agents: int
    completed: int
    overlaps_per_1000_km: float = math.nan
    failures: str = ""  # why the agents that count as exceeding every bound failed: "3x collision"


@dataclass
class Tuned:
    """One setting's answer: the largest scale that holds the bound (``None`` if none does)."""

    setting: dict
    tolerance: float
    probes: list[Probe] = field(default_factory=list)
    lo: Probe | None = None  # the largest scale that held
    hi: Probe | None = None  # the smallest scale above it that did not
    reason: str = ""
    note: str = ""  # where the error is not monotone in speed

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
            "overlaps_per_1000_km": best.overlaps_per_1000_km if best else None,
            "agents": best.agents if best else 0,
            "runs": len(self.probes),
            "reason": self.reason,
            "note": self.note,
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
    workers: int | None = None,
    progress: bool = False,
    force_new: bool = False,
    say=print,
    max_overlaps: float | None = None,
    scan=SCAN,
) -> list[Tuned]:
    """Scan, then bisect, every setting's speed scale; one :class:`Tuned` per setting."""
    if max_overlaps is not None and not max_overlaps >= 0:
        raise ValueError(f"--max-overlaps {max_overlaps!r}: must be at least 0 [overlaps per 1,000 km]")
    settings = base_settings(exp)
    sweep = Sweep.open(exp, out, settings, force_new, say)
    tuned = [Tuned(s, tolerance) for s in settings]
    criteria = (bound, quantile, max_overlaps)
    scan = sorted(set(float(x) for x in scan))
    first = [_point(t.setting, x, rep) for t in tuned for x in scan for rep in range(exp.replicates)]
    counts = sweep.run(first, workers, progress=progress)
    next_scale = {}
    for t in tuned:
        for x in scan:
            probe = _probe(sweep, t.setting, x, exp.replicates, *criteria)
            if isinstance(probe, str):
                t.reason = probe
                break
            t.probes.append(probe)
        if t.reason:
            continue
        _bracket(t, quantile)
        t.note = monotonicity(t.probes, quantile)
        if not t.finished:
            next_scale[id(t)] = _next(t, tolerance)
    while next_scale:
        batch = [t for t in tuned if id(t) in next_scale]
        points = [_point(t.setting, next_scale[id(t)], rep) for t in batch for rep in range(exp.replicates)]
        counts = sweep.run(points, workers, progress=progress)
        for t in batch:
            scale = next_scale.pop(id(t))
            probe = _probe(sweep, t.setting, scale, exp.replicates, *criteria)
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


def _bracket(t: Tuned, quantile: float) -> None:
    """The scan's bracket: the fastest scale that held, and the slowest above it that did
    not (or, with none held, the slowest scale scanned, to bisect below)."""
    held = [p for p in t.probes if p.holds]
    t.lo = max(held, key=lambda p: p.speed_scale) if held else None
    above = [p for p in t.probes if not p.holds and (t.lo is None or p.speed_scale > t.lo.speed_scale)]
    t.hi = min(above, key=lambda p: p.speed_scale) if above else None
    if t.lo is None:
        _why_none_held(t, t.hi, quantile)


def monotonicity(probes: list[Probe], quantile: float) -> str:
    """A line when a slower scale has a clearly larger error than a faster one (beyond
    :data:`MONOTONE_SLACK`), naming both; ``""`` when the error falls with speed."""
    ordered = sorted((p for p in probes if math.isfinite(p.quantile_error_m)), key=lambda p: p.speed_scale)
    worst = None
    for i, slow in enumerate(ordered):
        for fast in ordered[i + 1 :]:
            excess = slow.quantile_error_m / fast.quantile_error_m - 1.0 if fast.quantile_error_m > 0 else 0.0
            if excess > MONOTONE_SLACK and (worst is None or excess > worst[0]):
                worst = (excess, slow, fast)
    if worst is None:
        return ""
    _, slow, fast = worst
    return (f"the {quantile:.0%} error is not monotone in speed: {fast.quantile_error_m:.3g} m at "
            f"speed_scale {fast.speed_scale:g}, {slow.quantile_error_m:.3g} m at {slow.speed_scale:g}; "
            "the bisection searched only the fastest bracket that holds")  # fmt: skip


def _point(setting: dict, scale: float, replicate: int) -> dict:
    return {**setting, "speed_scale": scale, "replicate": replicate}


def _probe(sweep: Sweep, setting, scale, replicates, bound, quantile, max_overlaps=None) -> Probe | str:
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
    pooled = setting_table(df.assign(localization="all"), [], quantile).iloc[0]  # the report's numbers
    q, ratio = float(pooled["quantile_error_m"]), float(pooled[ratio_column(df)])
    overlaps = float(pooled["overlaps_per_1000_km"])
    safe = max_overlaps is None or not overlaps > max_overlaps
    agents = int(pooled["agents"])  # those the quantile rests on; "completed": within some bound
    within = round(pooled["completed"] * agents)
    failed = df.loc[np.isinf(scored_error(df)), "reason"].value_counts() if "reason" in df else {}
    failures = ", ".join(f"{n}x {why}" for why, n in list(failed.items())[:3])
    return Probe(scale, bool(q <= bound and safe), q, ratio, agents, within, overlaps, failures)


def _narrow(t: Tuned, probe: Probe, quantile: float) -> None:
    """Move the bracket to the probe (:func:`_why_none_held` while nothing has held)."""
    if probe.holds and (t.lo is None or probe.speed_scale > t.lo.speed_scale):
        t.lo = probe
    if not probe.holds and (t.hi is None or probe.speed_scale < t.hi.speed_scale):
        t.hi = probe
    if t.lo is None:
        _why_none_held(t, probe, quantile)


def _why_none_held(t: Tuned, probe: Probe, quantile: float) -> None:
    """With nothing held yet: a probe whose agents do not finish in time (slower ones
    finish fewer), or a bracket below the tolerance, ends the setting with the reason."""
    finished = [p for p in t.probes if p.completed >= quantile * p.agents]
    if probe.completed < quantile * probe.agents:
        failed = f" ({probe.failures})" if probe.failures else ""
        if not finished:
            t.reason = f"no scale tried lets {quantile:.0%} of agents finish{failed}; " \
                "raise max_time_s or check the routes"  # fmt: skip
            return
        slowest = min(finished, key=lambda p: p.speed_scale)
        t.reason = (
            f"at speed_scale {probe.speed_scale:g} under {quantile:.0%} of agents finish{failed}; "
            f"at {slowest.speed_scale:g} the {quantile:.0%} error is {slowest.quantile_error_m:.3g} m"
        )
    elif t.hi.speed_scale <= t.tolerance + 1e-9:
        unsafe = f", {probe.overlaps_per_1000_km:.3g} overlaps per 1,000 km" \
            if math.isfinite(probe.overlaps_per_1000_km) else ""  # fmt: skip
        t.reason = (
            f"even at speed_scale {probe.speed_scale:g} the {quantile:.0%} error is "
            f"{probe.quantile_error_m:.3g} m{unsafe}; the bound needs better localization or gains"
        )


def _next(t: Tuned, tolerance: float) -> float:
    """The middle of the bracket (from 0 while nothing has held), on the tolerance's grid."""
    lo = t.lo.speed_scale if t.lo is not None else 0.0
    mid = 0.5 * (lo + t.hi.speed_scale)
    snapped = round(round(mid / tolerance) * tolerance, 10)
    if not lo < snapped < t.hi.speed_scale:
        snapped = round(mid, 10)
    return snapped
