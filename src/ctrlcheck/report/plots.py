"""Plots as SVG text (matplotlib, non-interactive Agg backend)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# fixed hash salt (element ids) and no date: the same data gives byte-identical SVG
plt.rcParams.update({"svg.fonttype": "none", "font.size": 9, "figure.dpi": 96,
                     "svg.hashsalt": "ctrlcheck"})


def _svg(fig: Any) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})
    plt.close(fig)
    text = buf.getvalue()
    start = text.find("<svg")
    return text[start:] if start >= 0 else text


def pole_map(series: dict[str, Sequence[Sequence[float]]], *, title: str = "Closed-loop poles"
             ) -> str:
    """Eigenvalues ([re, im] pairs) per controller in the complex plane."""
    fig, ax = plt.subplots(figsize=(5.2, 3.6))
    markers = "oxs^vd*+"
    for i, (name, eig) in enumerate(series.items()):
        z = np.asarray(eig, dtype=float).reshape(-1, 2)
        ax.scatter(z[:, 0], z[:, 1], marker=markers[i % len(markers)], label=name, s=28)
    ax.axvline(0.0, color="0.4", lw=0.8)
    ax.axhline(0.0, color="0.8", lw=0.6)
    ax.set_xlabel("Re λ (1/s)")
    ax.set_ylabel("Im λ (rad/s)")
    ax.set_title(title)
    if series:
        ax.legend(fontsize=7, loc="best")
    ax.grid(True, alpha=0.3)
    return _svg(fig)


def time_series(t: Sequence[float], signals: dict[str, Sequence[Sequence[float]] | Any],
                labels: Sequence[str], *, title: str) -> str:
    """Stacked panels: one per signal group, one line per coordinate."""
    groups = list(signals.items())
    fig, axes = plt.subplots(len(groups), 1, figsize=(6.4, 1.9 * len(groups) + 0.4),
                             sharex=True, squeeze=False)
    tt = np.asarray(t, dtype=float)
    for ax, (name, data) in zip(axes[:, 0], groups, strict=True):
        arr = np.asarray(data, dtype=float)
        if arr.ndim == 1:
            arr = arr[:, None]
        for j in range(arr.shape[1]):
            ax.plot(tt, arr[:, j], lw=1.0, label=labels[j] if j < len(labels) else str(j))
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right", ncol=min(4, arr.shape[1]))
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].set_title(title)
    return _svg(fig)


def ellipse(P: Sequence[Sequence[float]], *, labels: tuple[str, str], title: str,
            scale: tuple[float, float] = (1.0, 1.0), points: Any = None) -> str:
    """Boundary of {x : xᵀ P x ≤ 1} for a 2×2 P (e.g. a slice of an invariant ellipsoid)."""
    Pm = np.asarray(P, dtype=float)
    w, V = np.linalg.eigh(Pm)
    th = np.linspace(0, 2 * np.pi, 200)
    circle = np.stack([np.cos(th), np.sin(th)])
    pts = V @ (circle / np.sqrt(np.maximum(w, 1e-300))[:, None])
    fig, ax = plt.subplots(figsize=(4.2, 3.6))
    ax.plot(pts[0] * scale[0], pts[1] * scale[1], lw=1.2, label="xᵀPx = 1")
    if points is not None:
        p = np.asarray(points, dtype=float)
        ax.scatter(p[:, 0] * scale[0], p[:, 1] * scale[1], s=10, color="C3",
                   label="simulated starts")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return _svg(fig)
