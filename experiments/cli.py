"""The ``pathfleet`` command."""

from __future__ import annotations

import argparse
import json
import math
import sys

from experiments.tables import format_table
from networks.fit import GEOMETRIES

THESIS_COLUMNS = [
    ("name", "run", ""),
    ("traversal_time_s", "time [s]", ".3f"),
    ("time_optimal_s", "bound [s]", ".3f"),
    ("time_ratio", "ratio", ".4f"),
    ("max_cross_track_m", "max |e| [m]", ".4f"),
    ("rms_cross_track_m", "rms e [m]", ".4f"),
    ("peak_speed_mps", "peak v [m/s]", ".3f"),
    ("peak_lateral_accel_mps2", "peak a_lat [m/s2]", ".3f"),
    ("limits_exceeded", "limit exceeded", ""),
]
NOISE_COLUMNS = [
    ("localizer", "localizer", ""),
    ("max_estimate_error_m", "max est err [m]", ".4f"),
    ("rms_estimate_error_m", "rms est err [m]", ".4f"),
]


def cmd_thesis(args) -> int:
    from experiments import thesis

    results = thesis.run_all()
    noisy = thesis.run_noise() if args.noise else []
    rows = [r.summary() for r in results + noisy]
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        columns = THESIS_COLUMNS + (NOISE_COLUMNS if args.noise else [])
        print(format_table(rows, columns))
    if args.out:
        from experiments.plots import thesis_figures

        files = thesis_figures(results, thesis.appendix_c_path(), args.out)
        if noisy:
            from experiments.plots import noise_figures

            files += noise_figures(noisy, thesis.appendix_c_path(), args.out)
        with open(f"{args.out}/thesis.json", "w") as fh:
            json.dump(rows, fh, indent=2)
        if not args.json:
            print("\nwrote " + ", ".join(str(f) for f in files))
    return 0


NET_COLUMNS = [
    ("routes_tried", "tried", ""),
    ("routes_fitted", "fitted", ""),
    ("routes_flagged", "flagged", ""),
    ("max_lane_deviation_m", "max lane dev [m]", ".3f"),
    ("max_junction_deviation_m", "max junction dev [m]", ".3f"),
    ("max_curvature_per_m", "max curvature [1/m]", ".4f"),
    ("segments_per_km", "segments/km", ".0f"),
    ("seconds", "seconds", ".2f"),
]


def cmd_net(args) -> int:
    from networks.inspect import inspect_network, plot_report, route_records

    report = inspect_network(
        args.net,
        routes=args.routes,
        seed=args.seed,
        vehicle=args.vehicle,
        min_radius=args.min_radius,
        geometry=args.geometry,
        turnarounds=args.turnarounds,
    )
    summary = report.summary()
    if args.action == "inspect":
        if args.json:
            print(json.dumps(summary, indent=2))
        else:
            print(
                f"{summary['network']}: {summary['lanes']} lanes, "
                f"min radius {summary['min_radius_m']:.2f} m, geometry {summary['geometry']}"
            )
            print(format_table([summary], NET_COLUMNS))
            print(f"flagged by cause (routes): {summary['flagged_by_cause'] or 'none'}")
            print(
                f"beyond the allowance by over 0.25 m: {summary['routes_beyond_0_25m']} routes, by the "
                f"junction shape there: {summary['beyond_by_junction_shape'] or 'none'}"
            )
            if summary["short_ramps"]:
                print(
                    f"short ramps: {summary['short_ramps']}, "
                    f"longest shortfall {summary['max_ramp_shortfall_m']:.2f} m"
                )
            print(f"failures by reason: {summary['failures'] or 'none'}")
    elif args.action == "plot":
        plot_report(report, args.net, args.out)
        print(f"wrote {args.out}")
    else:
        with open(args.out, "w") as fh:
            json.dump(route_records(report), fh)
        print(f"wrote {len(report.results)} routes to {args.out}")
    return 0


def cmd_run(args) -> int:
    from experiments.config import load_experiment
    from experiments.interrupts import Interrupted
    from experiments.runner import run_experiment

    exp = load_experiment(args.experiment)
    out = args.out or f"results/{exp.name}"
    if exp.kind == "highway-peer":
        from experiments.highway_peer import run_highway_peer

        rows = run_highway_peer(exp, out)
        print(format_table(rows, HIGHWAY_COLUMNS))
        return 0
    try:
        counts = run_experiment(
            exp,
            out,
            workers=args.workers,
            scheduler=args.scheduler,
            dask_local=args.dask_local,
            progress=not args.quiet,
            force_new=args.force_new,
            retry_failed=args.retry_failed,
            watchdog_s=args.watchdog,
        )
    except Interrupted as stop:
        resume = " ".join(["pathfleet", "run", args.experiment, "--out", out, *_pool_flags(args)])
        print(f"pathfleet: interrupted ({stop}); completed runs are kept in {out}; resume with: {resume}")
        return stop.code
    failed = f"{counts['failed']} failed"
    if counts["reasons"]:
        failed += " (" + "; ".join(f"{n}x {why}" for why, n in counts["reasons"].most_common()) + ")"
    if counts["failed_before"]:
        failed += f", {counts['failed_before']} of them before (--retry-failed reruns them)"
    trips = f", {counts['trips_skipped']} vehicles skipped (manifest.json)" if counts["trips_skipped"] else ""
    warned = sum(counts["warnings"].values())
    warnings = ""
    if warned:
        warnings = f", {warned} with a warning (" + "; ".join(
            f"{n}x {why}" for why, n in counts["warnings"].most_common()) + ")"  # fmt: skip
    done = f"{counts['done']} runs done, {counts['skipped']} already complete"
    print(f"{exp.name}: {done}, {failed}{warnings}{trips} -> {out}")
    return 1 if counts["failed"] else 0


def _pool_flags(args) -> list[str]:
    if args.scheduler:
        return ["--scheduler", args.scheduler]
    if args.dask_local:
        return ["--dask-local", str(args.dask_local)]
    return ["--workers", str(args.workers)] if args.workers else []


def cmd_report(args) -> int:
    from experiments.report import NoRuns, write_report

    try:
        summary = write_report(args.dirs, args.bounds, args.quantile, args.max_overlaps, args.out)
    except NoRuns as exc:
        print(f"pathfleet: {exc}", file=sys.stderr)
        return 1
    print(f"wrote {summary}")
    return 0


TUNE_COLUMNS = [
    ("speed_scale", "speed_scale", ".2f"),
    ("time_ratio", "time_ratio", ".3f"),
    ("quantile_error_m", "quantile_error_m", ".4f"),
    ("overlaps_per_1000_km", "overlaps/1000 km", ".1f"),
    ("agents", "agents", ""),
    ("runs", "runs", ""),
]


def cmd_tune(args) -> int:
    from experiments.config import load_experiment
    from experiments.interrupts import Interrupted
    from experiments.tune import tune

    exp = load_experiment(args.experiment)
    out = args.out or f"results/{exp.name}-tune"
    try:
        tuned = tune(exp, out, args.bound, args.quantile, args.tolerance, args.workers, not args.quiet,
                     max_overlaps=args.max_overlaps)  # fmt: skip
    except Interrupted as stop:
        flags = [
            "--bound",
            str(args.bound),
            "--quantile",
            str(args.quantile),
            "--tolerance",
            str(args.tolerance),
        ]
        flags += ["--max-overlaps", str(args.max_overlaps)] if args.max_overlaps is not None else []
        flags += ["--out", out] + (["--workers", str(args.workers)] if args.workers else [])
        resume = " ".join(["pathfleet", "tune", args.experiment, *flags])
        print(f"pathfleet: interrupted ({stop}); probes done are kept in {out}; resume with: {resume}")
        return stop.code
    rows = [t.row(args.quantile) for t in tuned]
    if args.json:
        print(json.dumps(rows, indent=2, default=str))
    else:
        keys = [k for k in rows[0] if k not in {c[0] for c in TUNE_COLUMNS} | {"quantile", "reason", "note"}]
        varying = [k for k in keys if len({json.dumps(r[k], default=str) for r in rows}) > 1]
        columns = [(k, k, "") for k in varying] + TUNE_COLUMNS
        held = f"{args.bound:g} m at p{args.quantile * 100:g}"
        if args.max_overlaps is not None:
            held += f" with at most {args.max_overlaps:g} overlaps per 1,000 km"
        print(f"{exp.name}: the largest speed scale holding {held} -> {out}")
        print(format_table(rows, columns))
        for r in rows:
            label = ", ".join(f"{k}={r[k]}" for k in varying) or exp.name
            if r["reason"]:
                print(f"{label}: no scale holds the bound: {r['reason']}")
            if r["note"]:
                print(f"{label}: note: {r['note']}")
    return 0 if any(t.lo is not None for t in tuned) else 1


HIGHWAY_COLUMNS = [
    ("follower", "follower", ""),
    ("speed_mps", "speed [m/s]", ".1f"),
    ("lap_time_s", "lap time [s]", ".2f"),
    ("max_cross_track_m", "max |e| [m]", ".3f"),
    ("rms_cross_track_m", "rms e [m]", ".3f"),
]


def cmd_drive(args) -> int:
    import logging

    from fleet.hardware.drive import drive_hardware, example_config, load_config

    logging.basicConfig(level=logging.WARNING, format="%(asctime)s %(name)s %(message)s", stream=sys.stderr)
    if args.config is None and not args.hil:
        raise ValueError("give a drive CONFIG.toml, or --hil for the built-in simulated example")
    config = example_config() if args.config is None else load_config(args.config)
    if args.log:
        from dataclasses import replace

        config = replace(config, log_file=args.log)
    if args.hil:
        from fleet.hardware.hil import run_hil

        summary, _ = run_hil(config, time_scale=args.time_scale, max_time=args.max_time)
    else:
        summary = drive_hardware(config, args.max_time)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(", ".join(f"{k}: {v}" for k, v in summary.items()))
    return 0 if summary["completed"] else 1


def count(lo: int, hi: int):
    """An argparse type: a whole number in ``[lo, hi]``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value} is out of range; give {lo} to {hi:,}")
        return value

    return parse


def positive(hi: float):
    """An argparse type: a finite number in ``(0, hi]``."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (math.isfinite(value) and 0 < value <= hi):
            raise argparse.ArgumentTypeError(f"{value!r} is out of range; give a number in (0, {hi:g}]")
        return value

    return parse


def at_least_zero(text: str) -> float:
    """An argparse type: a finite number of at least 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError(f"{value!r} is out of range; give a number of at least 0")
    return value


def share(text: str) -> float:
    """An argparse type: a number strictly between 0 and 1."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not 0 < value < 1:
        raise argparse.ArgumentTypeError(f"{value!r} is out of range; give a share strictly between 0 and 1")
    return value


def build_parser() -> argparse.ArgumentParser:
    """The command line: one sub-parser per command, each declared by its own function."""
    parser = _Parser(
        prog="pathfleet",
        description="Midha's path-following controller (MIT 2001), batched from one truck to a fleet.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for declare in (_thesis_parser, _run_parser, _drive_parser, _report_parser, _tune_parser, _net_parser):
        declare(sub)
    return parser


def _thesis_parser(sub) -> None:
    p = sub.add_parser("thesis", help="reproduce the thesis's §5 runs on the Appendix C path")
    p.add_argument("--json", action="store_true", help="print the runs as a JSON list")
    p.add_argument(
        "--noise", action="store_true", help="add the noisy runs of Figs. 20-21 and §7 (both localizers)"
    )
    p.add_argument(
        "--out", metavar="DIR", help="write Figures 17-19 (20-21 with --noise) as PNG and thesis.json"
    )
    p.set_defaults(func=cmd_thesis)


def _run_parser(sub) -> None:
    run = sub.add_parser("run", help="run an experiment file: a sweep of fleet runs to parquet")
    run.add_argument("experiment", metavar="EXP.toml", help="the experiment file (TOML; see the README)")
    run.add_argument("--out", metavar="DIR", help="results directory (default results/<name>)")
    run.add_argument(
        "--workers", type=count(1, 256), default=None,
        help="runs at once, each in a process of its own (default: the usable cores, at most one "
        "per run, as many as free memory holds)",
    )  # fmt: skip
    where = run.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on this Dask scheduler")
    where.add_argument(
        "--dask-local", type=count(1, 256), metavar="N", help="run on a Dask LocalCluster of N workers"
    )
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument(
        "--force-new", action="store_true", help="move another experiment's runs in --out aside first"
    )
    run.add_argument(
        "--retry-failed", action="store_true",
        help="run again the runs that failed before (a resume otherwise reports them as failed)",
    )  # fmt: skip
    run.add_argument(
        "--watchdog", type=positive(7 * 86400.0), metavar="S",
        help="kill a run that makes no progress for S seconds (default 900) and record it as failed",
    )  # fmt: skip
    run.set_defaults(func=cmd_run)


def _drive_parser(sub) -> None:
    drive = sub.add_parser("drive", help="drive the RC truck (or a simulated one with --hil)")
    drive.add_argument(
        "config", nargs="?", metavar="CONFIG.toml", help="the drive config; with --hil, default the example"
    )
    drive.add_argument("--hil", action="store_true", help="a simulated truck behind pseudo-terminals")
    drive.add_argument("--json", action="store_true", help="print the summary as JSON")
    drive.add_argument(
        "--time-scale", type=positive(1000.0), default=1.0, help="HIL clock speed-up (1: real time)"
    )
    drive.add_argument(
        "--max-time", type=positive(86400.0), default=120.0, help="stop after this many seconds"
    )
    drive.add_argument("--log", metavar="FILE.parquet", help="write every cycle here")
    drive.set_defaults(func=cmd_drive)


def _report_parser(sub) -> None:
    report = sub.add_parser(
        "report", help="write frontier.csv, summary.md and plots for an experiment directory"
    )
    report.add_argument(
        "dirs",
        nargs="+",
        metavar="DIR",
        help="results directories that pathfleet run wrote "
        "(several: of one scenario, reported together into --out)",
    )
    report.add_argument("--out", metavar="DIR", help="where to write (default: the one DIR)")
    report.add_argument(
        "--max-overlaps",
        type=at_least_zero,
        metavar="X",
        help="in traffic, a setting holds a bound only with at most X overlaps per 1,000 agent-km",
    )
    report.add_argument(
        "--bounds", type=positive(1e3), nargs="+", metavar="B", help="error bounds [m] (default: [report])"
    )
    report.add_argument(
        "--quantile", type=share, help="share of agents that must hold a bound (default: [report], 0.95)"
    )
    report.set_defaults(func=cmd_report)


def _tune_parser(sub) -> None:
    tune = sub.add_parser("tune", help="the largest speed scale whose agents hold an error bound")
    tune.add_argument("experiment", metavar="EXP.toml", help="the experiment file (TOML; see the README)")
    tune.add_argument("--bound", type=positive(1e3), required=True, metavar="B", help="error bound [m]")
    tune.add_argument("--quantile", type=share, default=0.95, help="share of agents within B (default 0.95)")
    tune.add_argument(
        "--tolerance", type=positive(0.5), default=0.01, help="bisection stops within this scale (0.01)"
    )
    tune.add_argument(
        "--max-overlaps",
        type=at_least_zero,
        metavar="X",
        help="in traffic, also at most X overlap episodes per 1,000 agent-km",
    )
    tune.add_argument("--out", metavar="DIR", help="results directory (default results/<name>-tune)")
    tune.add_argument(
        "--workers", type=count(1, 256), default=None,
        help="probes at once (default: the usable cores, at most one per probe, as memory allows)",
    )  # fmt: skip
    tune.add_argument("--json", action="store_true", help="print the answers as JSON")
    tune.add_argument("--quiet", action="store_true", help="no progress bar")
    tune.set_defaults(func=cmd_tune)


def _net_parser(sub) -> None:
    net = sub.add_parser(
        "net", help="SUMO networks as drivable routes: G2 (clothoids) by default, or the thesis's line/arc"
    )
    net_sub = net.add_subparsers(dest="action", required=True)
    for action, helptext in (
        ("inspect", "fit random routes and report how well they fit"),
        ("plot", "draw the network and the fitted routes"),
        ("routes", "write every route tried, with its polyline and segments, as JSON"),
    ):
        a = net_sub.add_parser(action, help=helptext)
        a.add_argument("net", metavar="NET.xml", help="a SUMO .net.xml")
        a.add_argument(
            "--routes", type=count(1, 100_000), default=100, help="random routes to try (default 100)"
        )
        a.add_argument(
            "--seed", type=count(0, 2**63 - 1), default=0, help="seed of the random routes (default 0)"
        )
        radius = a.add_mutually_exclusive_group()
        radius.add_argument(
            "--vehicle",
            default="passenger",
            help="preset giving the min radius and the steering rate (default passenger)",
        )
        radius.add_argument(
            "--min-radius", type=positive(1e4), help="min turning radius [m] instead of a preset"
        )
        a.add_argument(
            "--geometry",
            choices=GEOMETRIES,
            default="g2",
            help="g2: clothoid transitions (default); g1: the thesis's lines and arcs",
        )
        a.add_argument(
            "--turnarounds",
            action="store_true",
            help="let the random routes use the network's turnarounds (U-turn connections)",
        )
        if action == "inspect":
            a.add_argument("--json", action="store_true", help="print the summary as JSON")
        else:
            what = "the PNG to write" if action == "plot" else "the JSON file to write"
            a.add_argument("--out", required=True, metavar="FILE", help=what)
        a.set_defaults(func=cmd_net)


class _Parser(argparse.ArgumentParser):
    """argparse, with its usage errors as one line and exit 2."""

    def error(self, message):
        command = self.prog.split(" ", 1)[-1]
        print(f"pathfleet: error: {message}; see pathfleet {command} --help", file=sys.stderr)
        raise SystemExit(2)


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, OSError) as exc:  # NetworkError, PathError and ConfigError are ValueErrors
        text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"pathfleet: error: {text}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("pathfleet: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
