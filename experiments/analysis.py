"""Load experiment results with pandas and find the trade-off between speed and path error.

``load(DIR)`` concatenates ``DIR/runs/*.parquet``: one row per agent run, with the
run's settings as columns. Everything else here is plain pandas on that frame.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from experiments.runner import OVERLAPS_SUFFIX, row_files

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
    "agent_share",
)
#: Error bounds [m] and the quantile of agents the frontier holds them at, by default.
DEFAULT_BOUNDS = (0.1, 0.2, 0.5, 1.0)
DEFAULT_QUANTILE = 0.95


def load(directory) -> pd.DataFrame:
    """All agent rows of an experiment directory (or a directory of parquet files)."""
    root = Path(directory)
    files = row_files(root / "runs") or row_files(root)
    if not files:
        raise FileNotFoundError(f"{root}: no run results (runs/*.parquet); run `pathfleet run` first")
    return pd.concat([pd.read_parquet(f) for f in files], ignore_index=True)


def load_overlaps(directory) -> pd.DataFrame:
    """Every overlap episode of an experiment's traffic runs (``runs/*.overlaps.parquet``),
    one row each with its ``run_id``; empty when the runs had none or had no traffic."""
    from fleet.traffic.contacts import OVERLAP_FIELDS

    files = sorted((Path(directory) / "runs").glob(f"*{OVERLAPS_SUFFIX}"))
    frames = [pd.read_parquet(f) for f in files]
    return (
        pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["run_id", *OVERLAP_FIELDS])
    )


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


#: Columns that group the frontier's rows besides the grade: a traffic run's share of
#: agents among SUMO's vehicles is a condition of the answer, not a setting to choose.
GROUP_COLUMNS = ("agent_share",)


def group_keys(df: pd.DataFrame) -> list[str]:
    """The frontier's groups: the localization grade, and the agent share in traffic."""
    return ["localization", *[c for c in GROUP_COLUMNS if c in df.columns]]


def setting_keys(df: pd.DataFrame) -> list[str]:
    """The columns that tell one setting of a grade from another; gains designed from
    ``(Mp, ts)`` are named by the design, not by the gains it gave. A run's count of
    agents is a setting only when the fleet's size is swept (``fleet_size``): in traffic
    it follows from the demand and the agent share."""
    keys = [c for c in config_columns(df) if c not in ("localization", "run_id", *GROUP_COLUMNS)]
    if "Mp" in keys or "ts" in keys:
        keys = [c for c in keys if c not in ("Kpath", "Kheading")]
    if "agents" in keys:
        keys = [c for c in keys if c != "agents"] + ([] if "agent_share" in df else [FLEET_SIZE])
    return keys


#: A run's own count of agents, as a setting (the frontier's ``agents`` counts those it rests on).
FLEET_SIZE = "fleet_size"


def _sized(df: pd.DataFrame) -> pd.DataFrame:
    return df.assign(**{FLEET_SIZE: df["agents"]}) if "agents" in df else df


def ratio_column(df: pd.DataFrame) -> str:
    """The time ratio the frontier ranks by: against SUMO alone's travel time of the same
    vehicle where a traffic baseline exists (signals and queues cost both alike), else
    against the time-optimal traversal at the vehicle's own limits."""
    has_sumo = "time_ratio_vs_sumo" in df.columns and df["time_ratio_vs_sumo"].notna().any()
    return "time_ratio_vs_sumo" if has_sumo else "time_ratio"


def frontier(
    df: pd.DataFrame,
    bounds=DEFAULT_BOUNDS,
    quantile: float = DEFAULT_QUANTILE,
    max_overlaps: float | None = None,
) -> pd.DataFrame:
    """For each localization grade (and agent share) and error bound, the fastest
    setting that holds it.

    A setting (one configuration, replicates pooled) holds bound ``B`` at quantile ``Q``
    when the ``Q`` quantile of its agents' max cross-track error is at most ``B``; an
    agent that failed counts as exceeding every bound, one still driving when a traffic
    window closed (censored) with its error so far (:func:`scored_error`); ``agents`` is
    how many the quantile rests on, ``censored`` how many of them were. In traffic, with
    ``max_overlaps``, it must also have at most that many overlap episodes per 1,000 km
    its agents drove. Of the settings that hold it, the frontier takes the one with the
    smallest mean time ratio over completed agents (:func:`ratio_column`: against SUMO
    alone in traffic with a baseline, else against the time-optimal bound at speed scale
    1); ``time_ratio`` and ``time_ratio_vs_sumo`` are both given. A bound no setting
    holds gets an empty ratio and a ``reason``. Looser bounds admit every setting a
    tighter one does, so the ratio never rises along a group's rows. Grades come best
    first (by the smallest error any of their settings holds).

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
    if max_overlaps is not None and not max_overlaps >= 0:
        raise ValueError(f"max_overlaps = {max_overlaps!r}: must be at least 0 [overlaps per 1,000 km]")
    df = _sized(df.assign(localization=grade_of(df)))
    keys, groups = setting_keys(df), group_keys(df)
    settings = setting_table(df, keys, quantile)
    ranked = ratio_column(df)
    rows = []
    best_first = settings.groupby("localization")["quantile_error_m"].min().sort_values().index
    for grade in best_first:
        for group, part in settings[settings["localization"] == grade].groupby(
            groups, sort=True, dropna=False
        ):
            named = dict(zip(groups, group if isinstance(group, tuple) else (group,)))
            for bound in sorted(bounds):
                rows.append({**named, **_fastest(part, float(bound), quantile, keys, ranked, max_overlaps)})
    columns = [*groups, "bound_m", "quantile", "time_ratio", "time_ratio_vs_sumo", "quantile_error_m",
               "overlaps_per_1000_km", "agents", "censored"]  # fmt: skip
    return pd.DataFrame(rows, columns=[*columns, *keys, "reason"])


def setting_table(df: pd.DataFrame, keys: list[str], quantile: float) -> pd.DataFrame:
    """One row per group and setting: agents, completed share, error quantile, the mean
    time ratios over completed agents and the overlap rate (pooled over its runs by km)."""
    df = _sized(df)
    done = df["completed"]
    error = scored_error(df)
    extra = {"ratio": df["time_ratio"].where(done), "error": error, "scored": error.notna(),
             "censored": _reasons(df).eq(CENSORED)}  # fmt: skip
    extra["ratio_sumo"] = df["time_ratio_vs_sumo"].where(done) if "time_ratio_vs_sumo" in df else np.nan
    g = df.assign(**extra).groupby([*group_keys(df), *keys], dropna=False, sort=False)
    table = pd.DataFrame(
        {
            "agents": g["scored"].sum(),  # those that drove: the ones the quantile rests on
            "censored": g["censored"].sum(),
            # the share the quantile counts as within some bound: completed, or censored
            "completed": g["error"].agg(lambda e: float(np.isfinite(e).sum() / max(e.notna().sum(), 1))),
            "quantile_error_m": g["error"].agg(held_error, quantile),
            "time_ratio": g["ratio"].mean(),
            "time_ratio_vs_sumo": g["ratio_sumo"].mean(),
        }
    )
    table["overlaps_per_1000_km"] = _overlap_rates(df, [*group_keys(df), *keys]).reindex(table.index)
    return table.reset_index().sort_values([*group_keys(df), *keys], ignore_index=True)


def _overlap_rates(df: pd.DataFrame, by: list[str]) -> pd.Series:
    """Overlap episodes per 1,000 agent-km of each group's runs, pooled by the km each drove."""
    if "overlaps_per_1000_km" not in df or "distance_m" not in df:
        return pd.Series(np.nan, index=df.groupby(by, dropna=False).size().index)
    runs = df.groupby([*by, "run_id"], dropna=False).agg(
        rate=("overlaps_per_1000_km", "first"), km=("distance_m", lambda d: d.sum() / 1000.0)
    )
    runs["events"] = runs["rate"].fillna(0.0) * runs["km"] / 1000.0
    pooled = runs.groupby(by, dropna=False)[["events", "km"]].sum()
    return (1000.0 * pooled["events"] / pooled["km"]).where(pooled["km"] > 0)


def _fastest(part: pd.DataFrame, bound: float, quantile: float, keys: list[str], ranked: str,
             max_overlaps: float | None) -> dict:  # fmt: skip
    row = {"bound_m": bound, "quantile": quantile}
    held = part[part["quantile_error_m"] <= bound]
    safe = held if max_overlaps is None else held[held["overlaps_per_1000_km"].fillna(0.0) <= max_overlaps]
    safe = safe.dropna(subset=[ranked])
    empty = {**row, "time_ratio": np.nan, "time_ratio_vs_sumo": np.nan, "quantile_error_m": np.nan,
             "overlaps_per_1000_km": np.nan, "agents": 0, "censored": 0, **dict.fromkeys(keys)}  # fmt: skip
    if safe.empty:
        return {**empty, "reason": _why_none(part, held, bound, quantile, keys, max_overlaps)}
    best = safe.loc[safe[ranked].idxmin()]
    return {
        **row,
        **{c: float(best[c]) for c in ("time_ratio", "time_ratio_vs_sumo", "quantile_error_m")},
        "overlaps_per_1000_km": float(best["overlaps_per_1000_km"]),
        "agents": int(best["agents"]),
        "censored": int(best["censored"]),
        **{k: best[k] for k in keys},
        "reason": "",
    }


def _why_none(part, held, bound: float, quantile: float, keys: list[str], max_overlaps) -> str:
    """Why no setting of a group holds a bound, in words."""

    def named(best):
        return ", ".join(f"{k}={best[k]}" for k in keys) or "the only setting"

    if not held.empty and max_overlaps is not None:
        best = held.loc[held["overlaps_per_1000_km"].idxmin()]
        return (f"every setting that holds {bound:g} m has over {max_overlaps:g} overlaps per 1,000 km "
                f"(fewest: {best['overlaps_per_1000_km']:.3g}, {named(best)})")  # fmt: skip
    if not held.empty:
        best = held.loc[held["quantile_error_m"].idxmin()]
        return (f"{named(best)} holds it ({best['quantile_error_m']:.3g} m over {best['agents']} agents, "
                f"{best['censored']} still driving when the window closed), but none completed: "
                "nothing to time")  # fmt: skip
    best = part.loc[part["quantile_error_m"].idxmin()]
    if np.isfinite(best["quantile_error_m"]):
        return f"the tightest setting ({named(best)}) holds {best['quantile_error_m']:.3g} m"
    best = part.loc[part["completed"].idxmax()]  # no setting has the quantile finite
    why = f"under {quantile:.0%} of agents complete in any setting (best {best['completed']:.0%})"
    return why + (", counting those still driving when the window closed" if best["censored"] else "")


def frontier_grid(table: pd.DataFrame) -> pd.DataFrame:
    """The frontier as one row per grade (and agent share) and one column per bound:
    ``time ratio (speed scale)``, in traffic with the overlap rate and the agents the cell
    rests on, or ``-`` where no setting holds the bound. The ratio is the one the frontier
    ranked by."""
    ranked = ratio_column(table)
    traffic = table.get("overlaps_per_1000_km", pd.Series()).notna().any()

    def cell(row):
        if pd.isna(row[ranked]):
            return "-"
        scale = row.get("speed_scale")
        text = f"{row[ranked]:.3f}" + ("" if scale is None or pd.isna(scale) else f" ({scale:g})")
        return text + (
            f", {row['overlaps_per_1000_km']:.0f}/1000 km, {row['agents']:.0f} agents" if traffic else ""
        )

    groups = [c for c in ("localization", *GROUP_COLUMNS) if c in table.columns]
    grid = table.assign(cell=table.apply(cell, axis=1)).pivot_table(
        index=groups, columns="bound_m", values="cell", aggfunc="first", sort=False
    )
    grid.columns = [f"{b:g} m" for b in grid.columns]
    return grid.reset_index()
