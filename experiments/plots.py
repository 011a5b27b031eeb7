"""Figures in the manner of the thesis's Figures 17-19 (path, path error, speed)."""

from __future__ import annotations

from pathlib import Path as FsPath

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fleet.path import Path  # noqa: E402


def _path_xy(path: Path, step: float = 0.02):
    s = np.linspace(0.0, path.length, max(2, int(path.length / step)))
    return path.position(s)


def thesis_figures(results, path: Path, out_dir) -> list[FsPath]:
    """Write Figures 17, 18 and 19 for ``results`` (``RunResult``) into ``out_dir``."""
    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    px, py = _path_xy(path)

    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(px, py, "k-", lw=1, label="path")
    for r in results:
        ax.plot(r.trace.x[:, 0], r.trace.y[:, 0], "s", ms=3, label=r.name, alpha=0.7)
    ax.set(
        xlabel="X-position (m)",
        ylabel="Y-position (m)",
        title="Fig. 17: vehicle position at each control step",
    )
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    written.append(_save(fig, out / "fig17_path.png"))

    fig, ax = plt.subplots(figsize=(7, 4))
    for r in results:
        ax.plot(r.trace.s[:, 0], np.abs(r.trace.e[:, 0]), label=r.name)
    ax.set(
        xlabel="Distance traveled (m)",
        ylabel="Path error (m)",
        title="Fig. 18: error between vehicle and path",
    )
    ax.legend(fontsize=8)
    written.append(_save(fig, out / "fig18_error.png"))

    fig, ax = plt.subplots(figsize=(7, 4))
    for r in results:
        ax.plot(r.trace.t, r.trace.v[:, 0], label=r.name)
    ax.set(xlabel="Time (s)", ylabel="Speed (m/s)", title="Fig. 19: vehicle speed")
    ax.legend(fontsize=8)
    written.append(_save(fig, out / "fig19_speed.png"))
    return written


def noise_figures(results, path: Path, out_dir) -> list[FsPath]:
    """Figures 20 and 21: vehicle positions with noisy sensors, one panel per localizer."""
    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    px, py = _path_xy(path)
    written = []
    cases = sorted({r.name.rsplit("-", 1)[0] for r in results})
    for case in cases:
        runs = [r for r in results if r.name.rsplit("-", 1)[0] == case]
        fig, axes = plt.subplots(1, len(runs), figsize=(5 * len(runs), 5), squeeze=False)
        for ax, r in zip(axes[0], runs):
            ax.plot(px, py, "k-", lw=1)
            ax.plot(r.trace.x[:, 0], r.trace.y[:, 0], "s", ms=3, mfc="none")
            ax.set(
                xlabel="X-position (m)",
                ylabel="Y-position (m)",
                title=f"{r.name}: max |e| {r.max_cross_track_m:.2f} m",
            )
            ax.set_aspect("equal")
        label = {"fig20": "Fig. 20", "fig21": "Fig. 21"}.get(case, case)
        fig.suptitle(f"{label}: vehicle position with noisy sensors")
        written.append(_save(fig, out / f"{case}_noise.png"))
    return written


def _save(fig, file: FsPath) -> FsPath:
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)
    return file
