"""``pathfleet report DIR``: the frontier (``frontier.csv``), ``summary.md`` and PNG plots.

The frontier answers the project's question for each localization grade: the fastest
setting whose agents hold each error bound (:func:`experiments.analysis.frontier`).
The bounds and the quantile come from the experiment's ``[report]`` table unless given.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from experiments.analysis import (  # noqa: E402
    DEFAULT_BOUNDS,
    DEFAULT_QUANTILE,
    config_columns,
    frontier,
    frontier_grid,
    grade_of,
    held_error,
    load,
    pareto,
    summarize,
)


def write_report(directory, bounds=None, quantile: float | None = None) -> Path:
    """Write ``frontier.csv``, the plots and ``summary.md`` into ``directory``; returns the
    summary's path."""
    root = Path(directory)
    df = load(root)
    _check_some_completed(root, df)
    config = _experiment_config(root)
    report = config.get("report", {})
    bounds = list(bounds or report.get("bounds", DEFAULT_BOUNDS))
    quantile = quantile or report.get("quantile", DEFAULT_QUANTILE)
    df = df.assign(localization=grade_of(df))
    table = frontier(df, bounds, quantile)
    table.to_csv(root / "frontier.csv", index=False)
    summary = summarize(df, quantile)
    figures = [
        _frontier_plot(table, quantile, root / "frontier.png"),
        _scale_plot(df, quantile, root / "speed_scale.png"),
        _pareto_plot(summary, quantile, root / "pareto.png"),
        _error_cdf(df, root / "error_cdf.png"),
    ]
    out = root / "summary.md"
    out.write_text(_markdown(root, df, table, summary, quantile, [f for f in figures if f]))
    return out


def _check_some_completed(root: Path, df) -> None:
    if not df["completed"].any():
        reasons = df["reason"].value_counts().head(3) if "reason" in df else {}
        why = ", ".join(f"{n}x {r}" for r, n in reasons.items()) or "unknown"
        raise ValueError(
            f"{root}: none of the {len(df):,} agents completed its route (reasons: {why}); "
            "nothing to report: raise max_time_s or check the routes"
        )


def _experiment_config(root: Path) -> dict:
    manifest = root / "manifest.json"
    if not manifest.exists():
        return {}
    try:
        return json.loads(manifest.read_text()).get("config", {})
    except (OSError, json.JSONDecodeError):
        return {}


def _quantile_name(quantile: float) -> str:
    return f"p{quantile * 100:g}"


def _frontier_plot(table, quantile: float, file: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for grade, part in table.groupby("localization", sort=False):
        held = part.dropna(subset=["time_ratio"])
        ax.plot(held["bound_m"], held["time_ratio"], "o-", label=grade)
    ax.axhline(1.0, ls=":", color="k", lw=0.8)
    ax.set(
        xscale="log",
        xlabel=f"error bound held by {_quantile_name(quantile)} of agents [m]",
        ylabel="traversal time / time-optimal at the limits",
        title="The fastest setting that holds each bound",
    )
    ax.legend(fontsize=8, title="localization")
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)
    return file


def _scale_plot(df, quantile: float, file: Path) -> Path | None:
    """Error quantile and time ratio against the speed scale, per grade (and design)."""
    if "speed_scale" not in df or df["speed_scale"].nunique() < 2:
        return None
    keys = [c for c in config_columns(df) if c not in ("speed_scale", "localization", "run_id")]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    done = df.assign(error=df["max_cross_track_m"].where(df["completed"], np.inf))
    for name, part in done.groupby(["localization", *keys], sort=False):
        g = part.groupby("speed_scale")
        label = ", ".join(str(v) for v in (name if isinstance(name, tuple) else (name,)))
        top.plot(g["error"].agg(held_error, quantile), "o-", label=label)
        bottom.plot(g["time_ratio"].mean(), "o-", label=label)
    top.set(yscale="log", ylabel=f"{_quantile_name(quantile)} of max cross-track error [m]")
    bottom.set(xlabel="speed scale (share of vmax, amaxlat, amaxlon)", ylabel="time ratio (mean)")
    top.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)
    return file


def _pareto_plot(summary, quantile: float, file: Path) -> Path:
    col = f"max_error_q{int(quantile * 100)}_m"
    front = pareto(summary, y=col)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.scatter(summary["time_ratio_mean"], summary[col], color="0.6", s=12, label="settings")
    ax.plot(front["time_ratio_mean"], front[col], "o-", color="tab:red", label="Pareto frontier")
    ax.set(
        xlabel="traversal time / time-optimal (mean)",
        ylabel=f"{_quantile_name(quantile)} of max cross-track error [m]",
        yscale="log",
        title="Speed against path error, every setting",
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)
    return file


def _error_cdf(df, file: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7, 4))
    done = df[df["completed"]]
    for grade, part in done.groupby("localization", sort=False):
        x = np.sort(part["max_cross_track_m"].to_numpy())
        ax.plot(x, np.arange(1, x.size + 1) / max(x.size, 1), label=grade)
    ax.set(xlabel="max cross-track error [m]", ylabel="share of agents", xscale="log", title="Error CDF")
    ax.legend(fontsize=8, title="localization")
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)
    return file


def _markdown(root: Path, df, table, summary, quantile: float, figures: list[Path]) -> str:
    error_name = f"{_quantile_name(quantile)} error [m]"
    shown = table.drop(columns=["quantile"]).rename(columns={"quantile_error_m": error_name})
    lines = [
        f"# {root.name}",
        "",
        f"{len(df):,} agent runs in {df['run_id'].nunique()} runs.",
        "",
        f"## Frontier: the fastest setting holding each bound at {_quantile_name(quantile)} of agents",
        "",
        "Time ratio: mean traversal time over the time-optimal bound at the vehicle's own limits "
        "(speed scale 1), with the speed scale that gives it; `-`: no setting holds the bound.",
        "",
        frontier_grid(table).to_markdown(index=False),
        "",
        "![frontier](frontier.png)",
        "",
        "### Each grade and bound (`frontier.csv`)",
        "",
        shown.to_markdown(index=False, floatfmt=".4g"),
        "",
        "## Every setting",
        "",
        summary.to_markdown(index=False, floatfmt=".4g"),
        "",
    ]
    lines += [f"![{f.stem}]({f.name})\n" for f in figures if f.name != "frontier.png"]
    return "\n".join(lines)
