"""Figures of a `Trajectory`: q̃(t), q̇(t) and u(t) as SVG text (matplotlib, Agg backend)."""

from __future__ import annotations

import io
import math

import numpy as np

from ctrlcheck.simulate.trajectory import Trajectory


def plot_svg(traj: Trajectory, *, title: str | None = None) -> str:
    """Three stacked panels: position error, velocity, input; returns the SVG document.

    Revolute coordinates are drawn in degrees (and deg/s), prismatic ones in m (m/s);
    saturation limits are dashed.
    """
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    t = traj.t
    revolute = traj.metrics.l2_deg is not None
    scale = 180.0 / math.pi if revolute else 1.0
    unit = "deg" if revolute else "SI"
    err = (traj.q_ref - traj.q) * scale
    for i, c in enumerate(traj.coordinates):
        axes[0].plot(t, err[:, i], label=f"{c}")
        axes[1].plot(t, traj.qd[:, i] * scale, label=f"{c}")
    for j, u in enumerate(traj.inputs):
        line, = axes[2].step(t, traj.u[:, j], where="post", label=u)
        if j < len(traj.limits) and np.isfinite(traj.limits[j]):
            for s in (1, -1):
                axes[2].axhline(s * traj.limits[j], color=line.get_color(), ls="--", lw=0.8)
    axes[0].set_ylabel(f"q̃ = q_d − q [{unit}]")
    axes[1].set_ylabel(f"q̇ [{unit}/s]")
    axes[2].set_ylabel("u (applied)")
    axes[2].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(True, lw=0.4)
        ax.legend(loc="upper right", fontsize="small")
    m = traj.metrics
    l2 = f"L2 = {m.l2_deg:.4g}°" if m.l2_deg is not None else f"L2 = {m.l2_rad:.4g}"
    fig.suptitle(title or f"{traj.spec_name}: {traj.controller} ({l2}, h = "
                 f"{traj.sample_time * 1e3:g} ms, {traj.status.value})")
    fig.tight_layout()
    buf = io.StringIO()
    fig.savefig(buf, format="svg")
    plt.close(fig)
    return buf.getvalue()
