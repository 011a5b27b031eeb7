"""``pathfleet report DIR [DIR ...]``: the frontier (``frontier.csv``), ``summary.md`` and plots.

The frontier answers the project's question for each localization grade (and, in
traffic, each share of agents): the fastest setting whose agents hold each error bound
(:func:`experiments.analysis.frontier`), in traffic against SUMO alone's travel times
and, with ``max_overlaps``, within a safety bound. The bounds and the quantile come
from the experiment's ``[report]`` table unless given. Several folders of one scenario
are reported together. Every table and plot reads one frame per figure
(:func:`experiments.analysis.setting_table`), so a plot and a table agree; a folder
with nothing to time or plot (every agent failed, or censored) gets a summary that
says so in words, never a crash.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from experiments.analysis import (  # noqa: E402
    DEFAULT_BOUNDS,
    DEFAULT_QUANTILE,
    frontier,
    frontier_grid,
    grade_of,
    group_keys,
    load,
    ratio_column,
    scored_error,
    setting_keys,
    setting_table,
)

#: Reid et al. (2019), *Localization Requirements for Autonomous Vehicles*, SAE J. CAV 2(3):
#: the lateral bounds a passenger car must hold [m], as (road, bound, bound at 95 %).
REID_BOUNDS = (("freeway", 0.57, 0.20), ("local street", 0.29, 0.10))


class NoRuns(Exception):
    """A folder with no runs to report (``pathfleet report`` exits 1)."""


class MixedFolders(ValueError):
    """Folders of different scenarios or networks, which one report cannot combine."""


def write_report(directories, bounds=None, quantile: float | None = None, max_overlaps: float | None = None,
                 out=None) -> Path:  # fmt: skip
    """Write ``frontier.csv``, the plots and ``summary.md`` into ``out`` (default: the one
    folder given); returns the summary's path."""
    roots = [Path(d) for d in ([directories] if isinstance(directories, (str, Path)) else directories)]
    if len(roots) > 1 and out is None:
        raise ValueError(f"{len(roots)} folders: give --out DIR for their combined report")
    if max_overlaps is not None and not max_overlaps >= 0:
        raise ValueError(f"--max-overlaps {max_overlaps!r}: must be at least 0 [overlaps per 1,000 km]")
    target = Path(out) if out is not None else roots[0]
    manifests = [_manifest(root) for root in roots]
    _check_same_scenario(roots, manifests)
    df = _load_all(roots)
    report = manifests[0].get("config", {}).get("report", {})
    bounds = list(bounds or report.get("bounds", DEFAULT_BOUNDS))
    quantile = quantile or report.get("quantile", DEFAULT_QUANTILE)
    df = df.assign(localization=grade_of(df))
    table = frontier(df, bounds, quantile, max_overlaps)
    target.mkdir(parents=True, exist_ok=True)
    table.to_csv(target / "frontier.csv", index=False)
    settings = setting_table(df, setting_keys(df), quantile)
    notes: list[str] = []
    figures = [
        _frontier_plot(table, quantile, target / "frontier.png", notes),
        _scale_plot(settings, quantile, target / "speed_scale.png", notes),
        _pareto_plot(settings, ratio_column(df), quantile, target / "pareto.png", notes),
        _error_cdf(df, target / "error_cdf.png", notes),
        _safety_plot(settings, manifests[0].get("sumo_alone"), target / "safety.png", notes),
    ]
    text = _markdown(roots, target, df, table, settings, quantile, max_overlaps, manifests[0], figures, notes)
    summary = target / "summary.md"
    summary.write_text(text)
    return summary


def _manifest(root: Path) -> dict:
    path = root / "manifest.json"
    if not path.exists():
        return {}
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return {}


def _check_same_scenario(roots: list[Path], manifests: list[dict]) -> None:
    """Folders combine only when they ran the same network or scenario, with the same files."""

    def scenario_of(m):
        ident = m.get("identity", {})
        return ident.get("scenario") or {
            "network": ident.get("network"),
            "sha256": ident.get("network_sha256"),
        }

    first = scenario_of(manifests[0])
    for root, m in zip(roots[1:], manifests[1:]):
        other = scenario_of(m)
        if other != first:

            def name(s):
                return s.get("file") or s.get("network") or "unknown"

            raise MixedFolders(
                f"{root}: holds runs of {name(other)}, {roots[0]} of {name(first)} (or other files); "
                "a report combines folders of one scenario: report them apart"
            )


def _load_all(roots: list[Path]) -> pd.DataFrame:
    frames = []
    for root in roots:
        try:
            frames.append(load(root))
        except FileNotFoundError:
            continue
    if not frames:
        where = ", ".join(str(r) for r in roots)
        failed = sum(len(list((r / "runs").glob("*.error.json"))) for r in roots if (r / "runs").is_dir())
        if failed:
            raise NoRuns(f"{where}: no run results, {failed} runs failed (their reasons: runs/*.error.json); "
                         "fix the cause and rerun with --retry-failed")  # fmt: skip
        raise NoRuns(f"{where}: no run results (runs/*.parquet); run `pathfleet run` first")
    df = pd.concat(frames, ignore_index=True)
    return df.drop_duplicates(subset=["run_id", "agent"]) if "agent" in df else df


def _quantile_name(quantile: float) -> str:
    return f"p{quantile * 100:g}"


def _group_label(name, keys: list[str]) -> str:
    """A line's label: the grade, then each other key and its value (``agent_share 0.5``,
    ``planner thesis``)."""
    values = name if isinstance(name, tuple) else (name,)

    def shown(value):
        return f"{value:g}" if isinstance(value, (int, float)) else str(value)

    return ", ".join(shown(v) if k == "localization" else f"{k} {shown(v)}" for k, v in zip(keys, values))


def _finish(fig, ax, file: Path) -> Path:
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)
    return file


def _log_if_positive(ax, axis: str, values) -> None:
    """A log axis when every value to plot is positive and finite (else linear: a log
    axis of zeros is what crashed the report)."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size and (v > 0).all():
        (ax.set_xscale if axis == "x" else ax.set_yscale)("log")


def _frontier_plot(table, quantile: float, file: Path, notes: list) -> Path | None:
    ranked = ratio_column(table)
    held = table.dropna(subset=[ranked])
    if held.empty:
        notes.append("No frontier plot: no setting holds any bound with a completed agent to time.")
        return None
    groups = group_keys(table)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, part in held.groupby(groups, sort=False, dropna=False):
        ax.plot(part["bound_m"], part[ranked], "o-", label=_group_label(name, groups))
        if "speed_scale" in part:
            for _, row in part.iterrows():
                ax.annotate(f"{row['speed_scale']:g}", (row["bound_m"], row[ranked]), fontsize=6,
                            textcoords="offset points", xytext=(3, 3))  # fmt: skip
    ax.axhline(1.0, ls=":", color="k", lw=0.8)
    _log_if_positive(ax, "x", held["bound_m"])
    against = "SUMO alone's travel time" if ranked == "time_ratio_vs_sumo" else "time-optimal at the limits"
    ax.set(xlabel=f"error bound held by {_quantile_name(quantile)} of agents [m]",
           ylabel=f"traversal time / {against}",
           title="The fastest setting that holds each bound (labels: speed scale)")  # fmt: skip
    return _finish(fig, ax, file)


def _series(settings: pd.DataFrame) -> tuple[list[str], list]:
    """The setting table split into lines along the speed scale: one per group and per
    other setting (a gain design), with its label."""
    keys = [*group_keys(settings), *[k for k in setting_keys(settings) if k != "speed_scale"]]
    keys = list(dict.fromkeys(k for k in keys if k in settings.columns))
    return keys, list(settings.groupby(keys, sort=False, dropna=False))


def _scale_plot(settings, quantile: float, file: Path, notes: list) -> Path | None:
    """Error quantile and time ratio against the speed scale, per grade (and design):
    the same numbers as the summary's table of settings."""
    if "speed_scale" not in settings or settings["speed_scale"].nunique() < 2:
        return None
    keys, lines = _series(settings)
    ranked = ratio_column(settings)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for name, part in lines:
        part = part.sort_values("speed_scale")
        label = _group_label(name, keys)
        error = part["quantile_error_m"].where(np.isfinite(part["quantile_error_m"]))
        top.plot(part["speed_scale"], error, "o-", label=label)
        bottom.plot(part["speed_scale"], part[ranked], "o-", label=label)
    if not np.isfinite(settings["quantile_error_m"]).any():
        notes.append(f"speed_scale.png: no setting has a finite {_quantile_name(quantile)} error to plot.")
    _log_if_positive(top, "y", settings["quantile_error_m"])
    top.set(ylabel=f"{_quantile_name(quantile)} of max cross-track error [m]")
    against = "SUMO alone" if ranked == "time_ratio_vs_sumo" else "time-optimal"
    bottom.set(
        xlabel="speed scale (share of vmax, amaxlat, amaxlon)", ylabel=f"time ratio vs {against} (mean)"
    )
    top.legend(fontsize=7)
    return _finish(fig, bottom, file)


def _pareto_plot(settings, ranked: str, quantile: float, file: Path, notes: list) -> Path | None:
    shown = settings[np.isfinite(settings["quantile_error_m"]) & settings[ranked].notna()]
    if shown.empty:
        notes.append("No Pareto plot: no setting has both a finite error quantile and a completed agent.")
        return None
    keys = [*group_keys(shown), *setting_keys(shown)]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, part in shown.groupby(group_keys(shown), sort=False, dropna=False):
        ax.scatter(part[ranked], part["quantile_error_m"], s=14, label=_group_label(name, group_keys(shown)))
        for _, row in part.iterrows():
            text = ", ".join(f"{k}={row[k]}" for k in keys if k not in group_keys(shown))
            if text:
                ax.annotate(text, (row[ranked], row["quantile_error_m"]), fontsize=5,
                            textcoords="offset points", xytext=(3, 2))  # fmt: skip
    _log_if_positive(ax, "y", shown["quantile_error_m"])
    ax.set(xlabel=f"{ranked.replace('_', ' ')} (mean)",
           ylabel=f"{_quantile_name(quantile)} of max cross-track error [m]",
           title="Speed against path error, every setting")  # fmt: skip
    return _finish(fig, ax, file)


def _error_cdf(df, file: Path, notes: list) -> Path | None:
    error = scored_error(df)
    scored = df.assign(error=error)[np.isfinite(error)]
    if scored.empty:
        notes.append("No error CDF: no agent completed its route or drove to the window's end.")
        return None
    groups = group_keys(scored)
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, part in scored.groupby(groups, sort=False, dropna=False):
        x = np.sort(part["error"].to_numpy())
        ax.plot(x, np.arange(1, x.size + 1) / x.size, label=_group_label(name, groups))
    _log_if_positive(ax, "x", scored["error"])
    ax.set(xlabel="max cross-track error [m] (completed, or so far at the window's end)",
           ylabel="share of agents", title="Error CDF")  # fmt: skip
    return _finish(fig, ax, file)


def _safety_plot(settings, alone: dict | None, file: Path, notes: list) -> Path | None:
    """In traffic: overlap episodes per 1,000 agent-km per setting, SUMO alone's beside."""
    rates = settings["overlaps_per_1000_km"]
    if rates.isna().all():
        return None
    keys, lines = _series(settings)
    x = "speed_scale" if "speed_scale" in settings and settings["speed_scale"].nunique() > 1 else None
    fig, ax = plt.subplots(figsize=(7, 4))
    for i, (name, part) in enumerate(lines):
        label = _group_label(name, keys)
        if x:
            part = part.sort_values(x)
            ax.plot(part[x], part["overlaps_per_1000_km"], "o-", label=label)
        else:
            ax.bar([i], part["overlaps_per_1000_km"].to_numpy()[:1], label=label)
    if alone and np.isfinite(alone.get("overlaps_per_1000_km", np.nan)):
        ax.axhline(alone["overlaps_per_1000_km"], ls="--", color="k", lw=1, label="SUMO alone")
    if not (rates.fillna(0) > 0).any():
        notes.append("safety.png: no overlap in any run (every rate is 0).")
    ax.set(xlabel=x or "setting", ylabel="overlap episodes per 1,000 agent-km", title="Safety in traffic")
    return _finish(fig, ax, file)


def price_of_slowing(settings: pd.DataFrame, ranked: str) -> list[str]:
    """Per group and design: what the slowest scale costs against the fastest, in time,
    error and (in traffic) overlaps: the contrast between the empty road and a city."""
    if "speed_scale" not in settings or settings["speed_scale"].nunique() < 2:
        return []
    keys, lines = _series(settings)
    out = []
    for name, part in lines:
        part = part.sort_values("speed_scale")
        slow, fast = part.iloc[0], part.iloc[-1]
        if not (pd.notna(slow[ranked]) and pd.notna(fast[ranked]) and fast[ranked] > 0):
            continue
        label = _group_label(name, keys)
        cost = slow[ranked] / fast[ranked] - 1.0
        change = f"{_error_words(fast['quantile_error_m'])} to {_error_words(slow['quantile_error_m'])}"
        text = (f"- {label}: speed scale {fast['speed_scale']:g} -> {slow['speed_scale']:g} costs "
                f"{cost:+.0%} time and moves the error from {change}")  # fmt: skip
        if pd.notna(fast["overlaps_per_1000_km"]):
            text += (f"; overlaps {fast['overlaps_per_1000_km']:.0f} -> "
                     f"{slow['overlaps_per_1000_km']:.0f} per 1,000 km")  # fmt: skip
        out.append(text)
    return out


def _error_words(error: float) -> str:
    return f"{error:.3g} m" if np.isfinite(error) else "none (too many agents fail)"


def _reid_lines(df, quantile: float, max_overlaps) -> list[str]:
    """Which grades hold the standard lateral bounds of Reid et al. (2019), and how fast."""
    bounds = sorted({b for _, loose, tight in REID_BOUNDS for b in (loose, tight)})
    table = frontier(df, bounds, quantile, max_overlaps)
    derived = " and ".join(
        f"{loose:g} m on {road}s ({tight:.2f} m at 95 %)" for road, loose, tight in REID_BOUNDS
    )
    lines = [
        "Reid et al. (2019, *Localization Requirements for Autonomous Vehicles*, SAE J. CAV 2(3)) "
        f"derive for passenger cars a lateral bound of {derived}. Held here at {_quantile_name(quantile)} "
        "of agents:",
        "",
        frontier_grid(table).to_markdown(index=False),
    ]
    return lines


def _baseline_lines(manifest: dict, df) -> list[str]:
    alone = manifest.get("sumo_alone")
    if not alone:
        if df.get("overlaps_per_1000_km") is not None:
            return ["No SUMO-alone baseline (random routes are pathfleet's own demand): time ratios are "
                    "against the time-optimal traversal.", ""]  # fmt: skip
        return []
    runs = df.groupby("run_id").first()
    for column in ("overlaps_per_1000_km", "sumo_collisions", "teleports"):
        if column not in runs:
            runs[column] = np.nan
    lines = [
        "## Against SUMO alone",
        "",
        f"SUMO alone on the same scenario, window, step and options ({alone['departed']} vehicles departed, "
        f"{alone['arrived']} arrived; cached as `{alone.get('key', '?')}`): "
        f"{alone['overlaps_per_1000_km']:.1f} overlap episodes per 1,000 vehicle-km, "
        f"{alone['sumo_collisions']} SUMO collisions, {alone['teleports']} teleports.",
        "",
    ]
    cols = [c for c in ("localization", "agent_share", "speed_scale") if c in runs.columns]
    safety = (
        runs.groupby(cols, dropna=False)
        .agg(
            runs=("overlaps_per_1000_km", "size"),
            overlaps_per_1000_km=("overlaps_per_1000_km", "mean"),
            sumo_collisions=("sumo_collisions", "mean"),
            teleports=("teleports", "mean"),
        )
        .reset_index()
    )
    lines += ["Per setting (means over runs):", "", safety.to_markdown(index=False, floatfmt=".4g"), ""]
    return lines


def _markdown(roots, target, df, table, settings, quantile, max_overlaps, manifest, figures, notes) -> str:
    error_name = f"{_quantile_name(quantile)} error [m]"
    ranked = ratio_column(df)
    shown = table.drop(columns=["quantile"]).rename(columns={"quantile_error_m": error_name})
    runs = df["run_id"].nunique()
    against = (
        "mean travel time over SUMO alone's for the same vehicle (completed agents)"
        if ranked == "time_ratio_vs_sumo"
        else "mean traversal time over the time-optimal bound at the vehicle's own limits (speed scale 1)"
    )
    safety = f", and at most {max_overlaps:g} overlaps per 1,000 agent-km" if max_overlaps is not None else ""
    lines = [
        f"# {target.name}",
        "",
        f"{len(df):,} agent runs in {runs} runs from {', '.join(str(r) for r in roots)}.",
        "",
    ]
    if not df["completed"].any():
        reasons = df["reason"].value_counts().head(3) if "reason" in df else {}
        why = ", ".join(f"{n}x {r}" for r, n in reasons.items()) or "unknown"
        lines += [f"**None of the {len(df):,} agents completed its route** (reasons: {why}): there is no "
                  "time to compare; raise max_time_s or check the routes.", ""]  # fmt: skip
    lines += [
        f"## Frontier: the fastest setting holding each bound at {_quantile_name(quantile)} of agents"
        + safety,
        "",
        f"Time ratio: {against}, with the speed scale that gives it; `-`: no setting holds the bound.",
        "",
        frontier_grid(table).to_markdown(index=False),
        "",
    ]
    if "frontier.png" in [f.name for f in figures if f]:
        lines += ["![frontier](frontier.png)", ""]
    slowing = price_of_slowing(settings, ranked)
    if slowing:
        lines += ["## The price of slowing down", "", *slowing, ""]
    lines += [*_reid_lines(df, quantile, max_overlaps), ""]
    lines += _baseline_lines(manifest, df)
    lines += [
        "### Each grade and bound (`frontier.csv`)",
        "",
        shown.to_markdown(index=False, floatfmt=".4g"),
        "",
        "## Every setting",
        "",
        settings.rename(columns={"quantile_error_m": error_name}).to_markdown(index=False, floatfmt=".4g"),
        "",
    ]
    lines += [f"- {note}" for note in notes] + ([""] if notes else [])
    lines += [f"![{f.stem}]({f.name})\n" for f in figures if f and f.name != "frontier.png"]
    return "\n".join(lines)
