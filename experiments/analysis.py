"""Load experiment results with pandas and find the trade-off between speed and path error.

``load(DIR)`` concatenates ``DIR/runs/*.parquet``: one row per agent run, with the
run's settings as columns. Everything else here is plain pandas on that frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

#: Columns that identify a configuration (a grid point, replicates pooled).
CONFIG_COLUMNS = (
    "planner",
    "localizer",
    "Mp",
    "ts",
    "Kpath",
    "Kheading",
    "vmax",
    "amaxlat",
    "amaxlon",
    "gps_sigma",
    "gps_rate_hz",
    "encoder_sigma",
    "agents",
)


def load(directory) -> pd.DataFrame:
    """All agent rows of an experiment directory (or a directory of parquet files)."""
    root = Path(directory)
    files = sorted((root / "runs").glob("*.parquet")) or sorted(root.glob("*.parquet"))
    if not files:
        raise FileNotFoundError(f"{root}: no run results (runs/*.parquet); run `pathfleet run` first")
    return pd.concat([pd.read_parquet(f) for f in files], ignore_index=True)


def config_columns(df: pd.DataFrame) -> list[str]:
    return [c for c in CONFIG_COLUMNS if c in df.columns and df[c].nunique(dropna=False) > 1] or ["run_id"]


def summarize(df: pd.DataFrame, quantile: float = 0.95, bound: float | None = None) -> pd.DataFrame:
    """One row per configuration: completed agents, mean time ratio, error quantiles."""
    cols = config_columns(df)
    done = df[df["completed"]]
    g = done.groupby(cols, dropna=False)
    out = pd.DataFrame(
        {
            "agents_completed": g.size(),
            "time_ratio_mean": g["time_ratio"].mean(),
            "max_error_mean_m": g["max_cross_track_m"].mean(),
            f"max_error_q{int(quantile * 100)}_m": g["max_cross_track_m"].quantile(quantile),
            "rms_error_mean_m": g["rms_cross_track_m"].mean(),
        }
    )
    total = df.groupby(cols, dropna=False).size()
    out["completed_share"] = out["agents_completed"] / total.reindex(out.index)
    if bound is not None:
        out["within_bound_share"] = (
            done.assign(ok=done["max_cross_track_m"] <= bound).groupby(cols)["ok"].mean()
        )
    return out.reset_index()


def pareto(summary: pd.DataFrame, x: str = "time_ratio_mean", y: str = "max_error_q95_m") -> pd.DataFrame:
    """Configurations no other beats on both ``x`` (time ratio) and ``y`` (error): the frontier."""
    pts = summary[[x, y]].to_numpy()
    keep = []
    for a, b in pts:
        dominated = np.any((pts[:, 0] <= a) & (pts[:, 1] <= b) & ((pts[:, 0] < a) | (pts[:, 1] < b)))
        keep.append(not dominated)
    return summary[np.array(keep)].sort_values(x)


def fastest_within_bound(df: pd.DataFrame, bound: float, quantile: float = 0.95) -> pd.Series | None:
    """The fastest configuration whose ``quantile`` of max cross-track error stays within ``bound`` [m]."""
    summary = summarize(df, quantile)
    col = f"max_error_q{int(quantile * 100)}_m"
    ok = summary[summary[col] <= bound]
    if ok.empty:
        return None
    return ok.sort_values("time_ratio_mean").iloc[0]
