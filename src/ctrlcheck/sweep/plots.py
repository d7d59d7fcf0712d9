"""Figures of a sweep as deterministic SVG text (fixed ``svg.hashsalt``, no date)."""

from __future__ import annotations

import io
import math
from typing import Any

import numpy as np

from ctrlcheck.sweep.result import SweepResult

_RC: Any = {"svg.hashsalt": "ctrlcheck-sweep", "svg.fonttype": "none", "font.size": 8,
       "figure.dpi": 96}


#: passing samples drawn in the scatter (all failing ones are drawn)
MAX_POINTS = 3000


def _svg(fig: Any) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})
    text = buf.getvalue()
    start = text.find("<svg")
    return text[start:] if start >= 0 else text


def _figure(**kw: Any) -> Any:
    from matplotlib.backends.backend_svg import FigureCanvasSVG
    from matplotlib.figure import Figure

    fig = Figure(**kw)
    FigureCanvasSVG(fig)
    return fig


def histograms(res: SweepResult) -> str:
    """One histogram per requirement of the measured values, its bound dashed."""
    import matplotlib

    reqs = res.plan.requirements
    cols = min(3, len(reqs))
    rows = math.ceil(len(reqs) / cols)
    with matplotlib.rc_context(_RC):
        fig = _figure(figsize=(3.0 * cols, 2.2 * rows))
        for c, r in enumerate(reqs):
            ax = fig.add_subplot(rows, cols, c + 1)
            x = res.measured[:, c]
            x = x[np.isfinite(x)]
            if x.size:
                ax.hist(x, bins=40, color="C0" if res.passed[:, c].all() else "C3")
            b = res.bounds[:, c]
            b = b[np.isfinite(b)]
            if b.size and np.all(b == b[0]):
                ax.axvline(b[0], color="k", ls="--", lw=0.9)
            k = int(res.passed[:, c].sum())
            ax.set_title(f"{r.check_id}\n{k}/{res.count} {r.sense} "
                         + (f"{b[0]:.4g}" if b.size and np.all(b == b[0]) else "per-sample"),
                         fontsize=7)
            ax.tick_params(labelsize=6)
        fig.suptitle(f"{res.plan.controller}: {res.count} samples, seed {res.plan.seed}")
        fig.tight_layout()
        return _svg(fig)


def scatter(res: SweepResult) -> str:
    """Plot (SVG) the two most influential sampled quantities (Spearman ρ, worst margin)."""
    import matplotlib

    names = res.most_influential(2)
    inf = res.influence()
    with matplotlib.rc_context(_RC):
        fig = _figure(figsize=(4.6, 3.6))
        ax = fig.add_subplot(1, 1, 1)
        j = [res.names.index(n) for n in names]
        x = res.values[:, j[0]]
        y = res.values[:, j[1]] if len(j) > 1 else res.worst_margin
        ok = res.all_passed
        # every failing sample, and the passing ones up to MAX_POINTS (by sample index),
        # so that a 10⁶-sample sweep still gives a figure of a few hundred kB
        keep = ~ok | (np.cumsum(ok) <= MAX_POINTS)
        x, y, ok = x[keep], y[keep], ok[keep]
        ax.scatter(x[ok], y[ok], s=3, color="C0", label=f"meets all ({int(res.all_passed.sum())}; "
                   f"first {int(ok.sum())} drawn)",
                   linewidths=0)
        ax.scatter(x[~ok], y[~ok], s=6, color="C3", label=f"misses one ({int((~ok).sum())})",
                   linewidths=0)
        ax.set_xlabel(f"{names[0]} (ρ = {inf[names[0]]:+.2f})")
        ax.set_ylabel(f"{names[1]} (ρ = {inf[names[1]]:+.2f})" if len(names) > 1
                      else "worst relative margin")
        ax.set_title("most influential sampled quantities (Spearman ρ with the margin)",
                     fontsize=7)
        ax.legend(fontsize=6, loc="best")
        ax.grid(True, alpha=0.3)
        return _svg(fig)


__all__ = ["histograms", "scatter"]
