"""``pathfleet report DIR``: summary.md with tables and PNG plots of an experiment."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from experiments.analysis import config_columns, fastest_within_bound, load, pareto, summarize  # noqa: E402


def _label(row, cols):
    # Gains designed from (Mp, ts) are named by the design, not by the numbers it gave.
    shown = [c for c in cols if not (c in ("Kpath", "Kheading") and "Mp" in cols)]
    return ", ".join(f"{c}={row[c]:g}" if isinstance(row[c], float) else f"{c}={row[c]}" for c in shown)


def write_report(directory, bound: float | None = None) -> Path:
    root = Path(directory)
    df = load(root)
    if bound is None:
        manifest = root / "manifest.json"
        bound = (
            json.loads(manifest.read_text())["config"].get("error_bound_m", 0.5) if manifest.exists() else 0.5
        )
    cols = config_columns(df)
    summary = summarize(df, 0.95, bound)
    front = pareto(summary)
    best = fastest_within_bound(df, bound, 0.95)

    fig, ax = plt.subplots(figsize=(10, 6))
    ax.scatter(summary["time_ratio_mean"], summary["max_error_q95_m"], color="0.6", label="configurations")
    ax.plot(
        front["time_ratio_mean"], front["max_error_q95_m"], "o-", color="tab:red", label="Pareto frontier"
    )
    for _, row in summary.iterrows():
        ax.annotate(_label(row, cols), (row["time_ratio_mean"], row["max_error_q95_m"]), fontsize=6)
    ax.axhline(bound, ls="--", color="k", lw=0.8, label=f"error bound {bound:g} m")
    ax.set(
        xlabel="traversal time / time-optimal bound (mean)",
        ylabel="p95 of max cross-track error [m]",
        title="Speed against path error",
        yscale="log",
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(root / "pareto.png", dpi=110)
    plt.close(fig)

    noise = "gps_sigma" if "gps_sigma" in df.columns else None
    fig, ax = plt.subplots(figsize=(7, 4))
    done = df[df["completed"]]
    for key, part in done.groupby(noise) if noise else [("all", done)]:
        x = np.sort(part["max_cross_track_m"].to_numpy())
        ax.plot(x, np.arange(1, x.size + 1) / max(x.size, 1), label=f"{noise} = {key}" if noise else key)
    ax.set(
        xlabel="max cross-track error [m]",
        ylabel="share of agents",
        xscale="log",
        title="Error CDF by GPS noise",
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(root / "error_cdf.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    for key, part in done.groupby("planner") if "planner" in done else [("all", done)]:
        g = part.groupby("Kpath")["time_ratio"].mean()
        ax.plot(g.index, g.values, "o-", label=str(key))
    ax.set(xlabel="Kpath [N/m]", ylabel="time ratio (mean)", xscale="log", title="Time ratio against gains")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(root / "time_vs_gains.png", dpi=110)
    plt.close(fig)

    lines = [
        f"# {root.name}",
        "",
        f"{len(df):,} agent runs in {df['run_id'].nunique()} runs; error bound {bound:g} m.",
        "",
        "## Configurations",
        "",
        summary.to_markdown(index=False, floatfmt=".4g"),
        "",
        "## Pareto frontier (time ratio against p95 of max error)",
        "",
        front.to_markdown(index=False, floatfmt=".4g"),
        "",
    ]
    if best is not None:
        lines += [
            f"Fastest configuration whose p95 error stays within {bound:g} m: "
            f"{_label(best, cols)} (time ratio {best['time_ratio_mean']:.3f}).",
            "",
        ]
    else:
        lines += [f"No configuration keeps its p95 error within {bound:g} m.", ""]
    lines += [
        "![Pareto frontier](pareto.png)",
        "",
        "![Error CDF](error_cdf.png)",
        "",
        "![Time ratio against gains](time_vs_gains.png)",
        "",
    ]
    out = root / "summary.md"
    out.write_text("\n".join(lines))
    return out
