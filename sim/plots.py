"""Figures a control engineer expects from a simulated build (matplotlib, Agg).

- ``axes_<group>.png``: position and speed over time per axis (like the paper's figs. 7/8:
  position left, speed right; measured speed from the encoder positions beside the reference);
- ``axes_arm_start.png``: for a long job whose series was thinned to a coarse rate, the same
  for the arm over its first ``full_rate_rows`` samples (homing, the first station and bricks)
  at the full rate, where single moves can be read;
- ``following_error.png``: following error per arm axis over time;
- ``placement_error.png``: histogram of the placed bricks' errors [mm] (site frame).

Input: the ``series`` of :func:`sim.execute.run_simulation` (the control core's recorded trace:
``t`` [s], ``q``, ``qd``, ``q_ref``, ``qd_ref``, ``e`` (k, 12) in axis order, ``axes`` names,
``full_rate_rows``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

GROUPS = {"arm": slice(0, 5), "vehicle": slice(5, 8), "leveling": slice(8, 12)}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _unit(name: str) -> tuple[str, float]:
    if name.startswith(("d2", "d3", "lev_")):
        return "mm", 1e3
    return "deg", 180.0 / np.pi


def _axes_figure(plt, t, q, v, qd_ref, names, idx, title: str, path: Path) -> Path:
    """Position (left) and measured against reference speed (right) of the axes ``idx``."""
    fig, axs = plt.subplots(len(idx), 2, figsize=(12, 2.0 * len(idx) + 1), sharex=True, squeeze=False)
    for row, i in enumerate(idx):
        unit, f = _unit(names[i])
        axs[row, 0].plot(t, q[:, i] * f, lw=0.8)
        axs[row, 0].set_ylabel(f"{names[i]} [{unit}]")
        axs[row, 1].plot(t, v[:, i] * f, lw=0.6, label="measured")
        axs[row, 1].plot(t, qd_ref[:, i] * f, lw=0.6, ls="--", label="reference")
        axs[row, 1].set_ylabel(f"speed [{unit}/s]")
    axs[0, 0].set_title("position")
    axs[0, 1].set_title("speed")
    axs[0, 1].legend(loc="upper right", fontsize=7)
    axs[-1, 0].set_xlabel("time [s]")
    axs[-1, 1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_plots(series: dict, out_dir: Path, title: str = "") -> list[Path]:
    """Write the figures into ``out_dir``; returns their paths."""
    plt = _plt()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    t = np.asarray(series["t"])
    q = np.asarray(series["q"])
    qd_ref = np.asarray(series["qd_ref"])
    e = np.asarray(series["e"])
    names = list(series["axes"])
    full = int(series.get("full_rate_rows", len(t)))
    thinned = full < len(t)
    # measured speed: the encoder positions' slope between samples; in a thinned series the
    # samples are too far apart for that, so the encoder speed at each sampled tick instead
    if len(t) >= 3:
        v = np.asarray(series["qd"]) if thinned and "qd" in series else np.gradient(q, t, axis=0)
    written = []
    for group, sl in GROUPS.items():
        idx = list(range(q.shape[1]))[sl]
        if not idx or len(t) < 3:
            continue
        written.append(_axes_figure(plt, t, q, v, qd_ref, names, idx, f"{title} {group} axes".strip(),
                                    out_dir / f"axes_{group}.png"))
    if thinned and full >= 3:
        h = slice(0, full)
        idx = list(range(q.shape[1]))[GROUPS["arm"]]
        written.append(_axes_figure(plt, t[h], q[h], np.gradient(q[h], t[h], axis=0), qd_ref[h], names, idx,
                                    f"{title} arm axes, the first {t[full - 1] - t[0]:.0f} s at the full rate".strip(),
                                    out_dir / "axes_arm_start.png"))
    fig, ax = plt.subplots(figsize=(11, 4))
    for i in range(min(5, e.shape[1])):
        unit, f = _unit(names[i])
        ax.plot(t, e[:, i] * (1e3 if unit == "mm" else 1e3), lw=0.6,
                label=f"{names[i]} [{'mm' if unit == 'mm' else 'mrad'}]")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("following error [mm | mrad]")
    ax.set_title(f"{title} following error, arm axes".strip())
    ax.legend(fontsize=7, ncol=5)
    fig.tight_layout()
    p = out_dir / "following_error.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)
    err = np.asarray(series.get("placement_error_mm", []), dtype=float)
    fig, ax = plt.subplots(figsize=(6, 4))
    if len(err):
        ax.hist(err, bins=max(5, min(40, len(err) // 2)), color="tab:red", alpha=0.8)
        ax.axvline(np.percentile(err, 95), color="k", ls="--", lw=1, label=f"p95 {np.percentile(err, 95):.2f} mm")
        ax.legend()
    ax.set_xlabel("placement error [mm] (site frame)")
    ax.set_ylabel("bricks")
    ax.set_title(f"{title} placement error".strip())
    fig.tight_layout()
    p = out_dir / "placement_error.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)
    return written


def drive_comparison(curves: dict, path: Path, axis_label: str = "theta1") -> Path:
    """The figs. 7/8 comparison: ``curves`` {preset: (t, q, v)} -> position and speed plots."""
    plt = _plt()
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4))
    for name, (t, q, v) in curves.items():
        a.plot(t, np.degrees(q), label=name, lw=1)
        b.plot(t, np.degrees(v), label=name, lw=0.8)
    a.set_xlabel("time [s]")
    a.set_ylabel(f"{axis_label} [deg]")
    b.set_xlabel("time [s]")
    b.set_ylabel(f"{axis_label} speed [deg/s]")
    a.legend()
    b.legend()
    fig.suptitle("converter presets: KEB (vector) holds speed, LS-600 (V/f) deviates (paper figs. 7, 8)")
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)
