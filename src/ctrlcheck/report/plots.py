"""Plots as SVG text (matplotlib, non-interactive Agg backend).

Every figure has the same width, units on every axis, short titles and the
Okabe–Ito colour-blind-safe palette (B. Wong, "Points of view: Color
blindness", Nature Methods 8, 441, 2011), with line styles as a second cue.
Output is deterministic: a fixed SVG hash salt and no date in the metadata.
"""

from __future__ import annotations

import io
import re
from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import cycler  # type: ignore[attr-defined]  # re-exported, not in the stubs

#: Okabe–Ito: blue, vermillion, bluish green, reddish purple, orange, sky blue, yellow, black.
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
           "#000000")
STYLES = ("-", "--", "-.", ":")
WIDTH = 6.4  # inches, every figure
PANEL = 1.75  # inches per stacked panel
TITLE_MAX = 70

plt.rcParams.update({
    "svg.fonttype": "none", "svg.hashsalt": "ctrlcheck", "font.size": 9, "figure.dpi": 96,
    "axes.prop_cycle": cycler(color=list(PALETTE)), "axes.titlesize": 10,
    "legend.fontsize": 7, "legend.framealpha": 0.85,
})


def _short(title: str) -> str:
    return title if len(title) <= TITLE_MAX else title[:TITLE_MAX - 1].rstrip() + "…"


def _svg(fig: Any) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})
    plt.close(fig)
    text = buf.getvalue()
    start = text.find("<svg")
    return text[start:] if start >= 0 else text


def scoped(svg: str, prefix: str) -> str:
    """``svg`` with every element id (and every reference to one) prefixed by ``prefix``.

    matplotlib numbers its groups per figure (``PathCollection_1``, ...), so two figures
    inlined in one HTML page would repeat ids; prefixing keeps each page's ids unique.
    """
    ids = set(re.findall(r'\bid="([^"]+)"', svg))
    if not ids:
        return svg

    def ref(m: re.Match[str]) -> str:
        name = m.group(2)
        return f"{m.group(1)}{prefix}-{name}{m.group(3)}" if name in ids else m.group(0)

    svg = re.sub(r'(\bid=")([^"]+)(")', ref, svg)
    svg = re.sub(r"(url\(#)([^)]+)(\))", ref, svg)
    return re.sub(r'((?:xlink:)?href="#)([^"]+)(")', ref, svg)


def pole_map(series: dict[str, Sequence[Sequence[float]]], *, title: str = "Closed-loop poles"
             ) -> str:
    """Eigenvalues ([re, im] pairs) per controller in the complex plane."""
    fig, ax = plt.subplots(figsize=(WIDTH, 3.2))
    markers = "oxs^vd*+"
    for i, (name, eig) in enumerate(series.items()):
        z = np.asarray(eig, dtype=float).reshape(-1, 2)
        ax.scatter(z[:, 0], z[:, 1], marker=markers[i % len(markers)], label=name, s=28,
                   color=PALETTE[i % len(PALETTE)])
    ax.axvline(0.0, color="0.4", lw=0.8)
    ax.axhline(0.0, color="0.8", lw=0.6)
    ax.set_xlabel("Re λ (1/s)")
    ax.set_ylabel("Im λ (rad/s)")
    ax.set_title(_short(title))
    if series:
        ax.legend(loc="best")
    ax.grid(True, alpha=0.3)
    return _svg(fig)


def _unit_label(quantity: str, units: Sequence[str]) -> str:
    us = sorted(set(units))
    return f"{quantity} ({', '.join(us)})" if us else quantity


def trajectory(t: Any, *, coordinates: Sequence[str], units: Sequence[str], q: Any, qd: Any,
               q_ref: Any, inputs: Sequence[str], input_units: Sequence[str], u: Any,
               limits: Sequence[float], title: str) -> str:
    """Positions with their targets, velocities and inputs with their limits, stacked.

    Parameters
    ----------
    t
        Sample times (s).
    coordinates, units
        Coordinate names and their units (``rad`` or ``m``).
    q, qd, q_ref
        Positions, velocities and targets, one column per coordinate.
    inputs, input_units
        Input names and units (``N m``, ``N``, ``V``).
    u
        Applied inputs, one column per input.
    limits
        Actuator limit per input (NaN: none); drawn as ±limit lines.
    title
        Short figure title (cut at `TITLE_MAX` characters).

    Returns
    -------
    str
        The SVG text.
    """
    tt = np.asarray(t, dtype=float)
    Q, QD, QR = (np.atleast_2d(np.asarray(a, dtype=float)) for a in (q, qd, q_ref))
    U = np.asarray(u, dtype=float).reshape(len(tt), -1)
    vel_units = [f"{x}/s" for x in units]
    panels = 3 if len(inputs) else 2
    fig, axes = plt.subplots(panels, 1, figsize=(WIDTH, PANEL * panels + 0.5), sharex=True,
                             squeeze=False)
    ax = axes[0, 0]
    for j, c in enumerate(coordinates):
        col, ls = PALETTE[j % len(PALETTE)], STYLES[(j // len(PALETTE)) % len(STYLES)]
        ax.plot(tt, Q[:, j], lw=1.1, color=col, ls=ls, label=f"{c} ({units[j]})")
        if np.any(QR[:, j] != QR[0, j]) or np.any(QR[:, j] != Q[0, j]):
            ax.plot(tt, QR[:, j], lw=0.9, color=col, ls=":", label=f"{c} target")
    ax.set_ylabel(_unit_label("position", units))
    ax = axes[1, 0]
    for j, c in enumerate(coordinates):
        ax.plot(tt, QD[:, j], lw=1.1, color=PALETTE[j % len(PALETTE)],
                ls=STYLES[(j // len(PALETTE)) % len(STYLES)], label=f"{c}_dot ({vel_units[j]})")
    ax.set_ylabel(_unit_label("velocity", vel_units))
    if len(inputs):
        ax = axes[2, 0]
        for j, name in enumerate(inputs):
            col = PALETTE[j % len(PALETTE)]
            ax.plot(tt, U[:, j], lw=1.1, color=col, label=f"{name} ({input_units[j]})")
            lim = float(limits[j]) if j < len(limits) else float("nan")
            if np.isfinite(lim):
                ax.axhline(lim, color=col, lw=0.8, ls="--",
                           label=f"{name} limit ±{lim:.4g} {input_units[j]}")
                ax.axhline(-lim, color=col, lw=0.8, ls="--")
        ax.set_ylabel(_unit_label("input", input_units))
    for ax in axes[:, 0]:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", ncol=min(3, max(1, len(ax.get_lines()) // 2 or 1)))
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].set_title(_short(title))
    return _svg(fig)


def time_series(t: Sequence[float], signals: Mapping[str, Any], labels: Sequence[str], *,
                title: str) -> str:
    """Stacked panels: one per signal group (its name carries the unit), one line per label."""
    groups = list(signals.items())
    fig, axes = plt.subplots(len(groups), 1, figsize=(WIDTH, PANEL * len(groups) + 0.5),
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
        ax.legend(loc="upper right", ncol=min(4, arr.shape[1]))
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].set_title(_short(title))
    return _svg(fig)


def ellipse(P: Sequence[Sequence[float]], *, labels: tuple[str, str], title: str,
            scale: tuple[float, float] = (1.0, 1.0), points: Any = None) -> str:
    """Boundary of {x : xᵀ P x ≤ 1} for a 2×2 P (e.g. a slice of an invariant ellipsoid).

    ``labels`` are the axis labels, units included (e.g. ``theta (rad)``).
    """
    Pm = np.asarray(P, dtype=float)
    w, V = np.linalg.eigh(Pm)
    th = np.linspace(0, 2 * np.pi, 200)
    circle = np.stack([np.cos(th), np.sin(th)])
    pts = V @ (circle / np.sqrt(np.maximum(w, 1e-300))[:, None])
    fig, ax = plt.subplots(figsize=(WIDTH, 3.2))
    ax.plot(pts[0] * scale[0], pts[1] * scale[1], lw=1.2, color=PALETTE[0], label="xᵀPx = 1")
    if points is not None:
        p = np.asarray(points, dtype=float)
        ax.scatter(p[:, 0] * scale[0], p[:, 1] * scale[1], s=10, color=PALETTE[1],
                   marker="x", label="simulated starts")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(_short(title))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right")
    return _svg(fig)


def roa_slice(sim: dict[str, Any], *, title: str) -> str:
    """Return a 2-D slice of a certified region of attraction with the simulated starts.

    ``sim`` is the artifact of ``roa.<c>.simulated``: the slice's state names,
    ``P_slice`` (the slice of P/ρ, so the certified set is {xᵀP_slice x ≤ 1}),
    the equilibrium on the slice, and the runs (start, converged, where).
    """
    Pm = np.asarray(sim["P_slice"], dtype=float)
    i_names = sim["slice"]
    x0 = np.asarray(sim["x_star_slice"], dtype=float)
    w, V = np.linalg.eigh(Pm)
    th = np.linspace(0, 2 * np.pi, 200)
    pts = V @ (np.stack([np.cos(th), np.sin(th)]) / np.sqrt(np.maximum(w, 1e-300))[:, None])
    fig, ax = plt.subplots(figsize=(4.4, 3.8))
    ax.plot(pts[0] + x0[0], pts[1] + x0[1], lw=1.4, color="C0", label="certified (slice)")
    idx = [sim["states"].index(s) for s in i_names] if "states" in sim else None
    for conv, color, label in ((True, "C2", "converges"), (False, "C3", "diverges")):
        sel = [r for r in sim["runs"] if r["converged"] is conv
               and (r["where"] != "boundary")]
        if not sel:
            continue
        if idx is None:
            continue
        p = np.array([[r["start"][idx[0]], r["start"][idx[1]]] for r in sel])
        ax.scatter(p[:, 0], p[:, 1], s=12, color=color, marker="o" if conv else "x",
                   label=label)
    ax.set_xlabel(i_names[0])
    ax.set_ylabel(i_names[1])
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return _svg(fig)
