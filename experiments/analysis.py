"""Load experiment results with pandas and find the trade-off between speed and path error.

``load(DIR)`` concatenates ``DIR/runs/*.parquet``: one row per agent run, with the
run's settings as columns. Everything else here is plain pandas on that frame.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

#: Columns that identify a configuration (a grid point, replicates pooled).
CONFIG_COLUMNS = (
    "localization",
    "speed_scale",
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
    "lateral_margin",
    "steer_rate_margin",
    "geometry",
    "agents",
)
#: Error bounds [m] and the quantile of agents the frontier holds them at, by default.
DEFAULT_BOUNDS = (0.1, 0.2, 0.5, 1.0)
DEFAULT_QUANTILE = 0.95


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
            f"max_error_q{int(quantile * 100)}_m": g["max_cross_track_m"].agg(held_error, quantile),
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


def grade_of(df: pd.DataFrame) -> pd.Series:
    """Each row's localization grade: the ``localization`` column, or a name made of the
    separate sensor keys (``truth``, ``gps_sigma=0.5``) for experiments without grades."""
    if "localization" in df.columns:
        return df["localization"].astype(str)
    if "gps_sigma" in df.columns:
        named = "gps_sigma=" + df["gps_sigma"].map("{:g}".format)
        return named.where(df.get("localizer", "default") != "truth", "truth")
    return pd.Series("truth", index=df.index) if df.get("localizer") is None else df["localizer"].astype(str)


def held_error(errors, quantile: float) -> float:
    """The smallest error that at least ``quantile`` of the agents are within: the
    ``ceil(quantile*n)``-th smallest (an agent that did not complete has error inf; one
    that never drove, NaN, is not counted)."""
    e = np.sort(np.asarray(errors, dtype=float))
    e = e[~np.isnan(e)]
    if e.size == 0:
        return math.inf
    return float(e[max(math.ceil(quantile * e.size - 1e-9), 1) - 1])


#: The reason of an agent still driving when a traffic run's window closed.
CENSORED = "window_end"


def scored_error(df: pd.DataFrame) -> pd.Series:
    """Each agent's max cross-track error as the bounds judge it: infinite for an agent
    that failed (it exceeds every bound: a collision, lost, diverged, or out of time
    alone); an agent still driving when a traffic window closed (``window_end``) counts
    with its error so far, and one that never departed is not counted (NaN)."""
    reason = _reasons(df)
    scored = df["max_cross_track_m"].where(df["completed"] | reason.eq(CENSORED), np.inf)
    return scored.where(~reason.eq("never departed"), np.nan)


def _reasons(df: pd.DataFrame) -> pd.Series:
    return df["reason"] if "reason" in df else pd.Series("", index=df.index)


def setting_keys(df: pd.DataFrame) -> list[str]:
    """The columns that tell one setting of a grade from another; gains designed from
    ``(Mp, ts)`` are named by the design, not by the gains it gave."""
    keys = [c for c in config_columns(df) if c not in ("localization", "run_id")]
    if "Mp" in keys or "ts" in keys:
        keys = [c for c in keys if c not in ("Kpath", "Kheading")]
    return keys


def frontier(df: pd.DataFrame, bounds=DEFAULT_BOUNDS, quantile: float = DEFAULT_QUANTILE) -> pd.DataFrame:
    """For each localization grade and error bound, the fastest setting that holds it.

    A setting (one configuration, replicates pooled) holds bound ``B`` at quantile ``Q``
    when the ``Q`` quantile of its agents' max cross-track error is at most ``B``; an
    agent that failed counts as exceeding every bound, one still driving when a traffic
    window closed (censored) with its error so far (:func:`scored_error`); ``agents`` is
    how many the quantile rests on, ``censored`` how many of them were. Of the settings that
    hold it, the frontier takes the one with the smallest ``time_ratio``: the mean over
    completed agents of traversal time over the time-optimal bound at speed scale 1
    (the vehicle's own limits). A bound no setting holds gets an empty ``time_ratio``
    and a ``reason``. Looser bounds admit every setting a tighter one does, so the time
    ratio never rises along a grade's rows. Grades come best first (by the smallest
    error any of their settings holds).

    >>> from experiments.analysis import frontier, load
    >>> df = load("results/tradeoff")                   # one row per agent run
    >>> table = frontier(df, bounds=[0.1, 0.2, 0.5], quantile=0.95)
    >>> rtk = table[table.localization == "rtk"]
    >>> rtk[["bound_m", "time_ratio", "speed_scale", "quantile_error_m"]]
    """
    if not 0 < quantile < 1:
        raise ValueError(f"quantile = {quantile!r}: must lie strictly between 0 and 1")
    if any(not b > 0 for b in bounds):
        raise ValueError(f"bounds = {list(bounds)!r}: every bound must be positive [m]")
    df = df.assign(localization=grade_of(df))
    keys = setting_keys(df)
    settings = _settings(df, keys, quantile)
    rows = []
    best_first = settings.groupby("localization")["quantile_error_m"].min().sort_values().index
    for grade in best_first:
        part = settings[settings["localization"] == grade]
        for bound in sorted(bounds):
            rows.append(_fastest(grade, part, float(bound), quantile, keys))
    columns = ["localization", "bound_m", "quantile", "time_ratio", "quantile_error_m", "agents", "censored"]
    return pd.DataFrame(rows, columns=[*columns, *keys, "reason"])


def _settings(df: pd.DataFrame, keys: list[str], quantile: float) -> pd.DataFrame:
    """One row per grade and setting: agents, completed share, error quantile, time ratio."""
    ratio = df["time_ratio"].where(df["completed"])  # the mean skips agents that did not complete
    error = scored_error(df)
    g = df.assign(error=error, ratio=ratio, scored=error.notna(), censored=_reasons(df).eq(CENSORED)).groupby(
        ["localization", *keys], dropna=False, sort=False
    )
    return pd.DataFrame(
        {
            "agents": g["scored"].sum(),  # those that drove: the ones the quantile rests on
            "censored": g["censored"].sum(),
            # the share the quantile counts as within some bound: completed, or censored
            "completed": g["error"].agg(lambda e: float(np.isfinite(e).sum() / max(e.notna().sum(), 1))),
            "quantile_error_m": g["error"].agg(held_error, quantile),
            "time_ratio": g["ratio"].mean(),
        }
    ).reset_index()


def _fastest(grade: str, part: pd.DataFrame, bound: float, quantile: float, keys: list[str]) -> dict:
    row = {"localization": grade, "bound_m": bound, "quantile": quantile}
    held = part[part["quantile_error_m"] <= bound]
    if held.empty:
        best = part.loc[part["quantile_error_m"].idxmin()]
        setting = ", ".join(f"{k}={best[k]}" for k in keys)
        if np.isfinite(best["quantile_error_m"]):
            why = f"the tightest setting ({setting}) holds {best['quantile_error_m']:.3g} m"
        else:  # no setting has the quantile finite: name the one closest to it
            best = part.loc[part["completed"].idxmax()]
            why = f"under {quantile:.0%} of agents complete in any setting (best {best['completed']:.0%})"
            if best["censored"]:
                why += ", counting those still driving when the window closed"
        return {**row, "time_ratio": np.nan, "quantile_error_m": np.nan, "agents": 0, "censored": 0,
                **dict.fromkeys(keys), "reason": why}  # fmt: skip
    best = held.loc[held["time_ratio"].idxmin()]
    return {
        **row,
        "time_ratio": float(best["time_ratio"]),
        "quantile_error_m": float(best["quantile_error_m"]),
        "agents": int(best["agents"]),
        "censored": int(best["censored"]),
        **{k: best[k] for k in keys},
        "reason": "",
    }


def frontier_grid(table: pd.DataFrame) -> pd.DataFrame:
    """The frontier as one row per grade and one column per bound: ``time ratio (speed
    scale)``, or ``-`` where no setting holds the bound."""

    def cell(row):
        if pd.isna(row["time_ratio"]):
            return "-"
        scale = row.get("speed_scale")
        return f"{row['time_ratio']:.3f}" + ("" if scale is None or pd.isna(scale) else f" ({scale:g})")

    grid = table.assign(cell=table.apply(cell, axis=1)).pivot(
        index="localization", columns="bound_m", values="cell"
    )
    grid = grid.reindex(table["localization"].drop_duplicates())
    grid.columns = [f"{b:g} m" for b in grid.columns]
    return grid.reset_index()
