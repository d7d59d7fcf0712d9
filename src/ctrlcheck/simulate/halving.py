"""Error estimates of the step-halving search (`ctrlcheck.simulate.core.integrate`).

The run with k RK4 substeps per controller period is compared with the one with 2k:
`position_difference` is the largest position difference over the samples (infinite
when either run stopped); `same_stop` tells whether two runs that both stopped did so
the same way (the plant's escape, not the integrator's), and `error_estimate` combines
the two.
"""

from __future__ import annotations

import math

import numpy as np

from ctrlcheck.simulate.codes import OutputRecord, Stat


def position_difference(a: OutputRecord, b: OutputRecord) -> float:
    """Return the largest position difference of two runs (inf if either stopped)."""
    sa, sb = a.stats, b.stats
    if (sa[Stat.STATUS] != 0 or sb[Stat.STATUS] != 0
            or sa[Stat.SAMPLES] != sb[Stat.SAMPLES]):
        return math.inf
    k = int(sa[Stat.SAMPLES]) + 1
    return float(np.abs(a.q[:k] - b.q[:k]).max())


def same_stop(a: OutputRecord, b: OutputRecord) -> float:
    """Return the relative difference of two stopped runs (inf unless it confirms the stop).

    Both must stop with the same status at the same sample, at least one sample after the
    start (a run that leaves ±1e6 within its first period says nothing about the step),
    and their positions up to that sample are compared relative to their size,
    max |Δq| / max(1, |q|): an escape both step sizes reproduce is the plant's, not the
    integrator's.
    """
    sa, sb = a.stats, b.stats
    if (sa[Stat.STATUS] == 0 or sa[Stat.STATUS] != sb[Stat.STATUS]
            or sa[Stat.SAMPLES] != sb[Stat.SAMPLES] or sa[Stat.SAMPLES] < 1):
        return math.inf
    k = int(sa[Stat.SAMPLES]) + 1
    qa, qb = a.q[:k], b.q[:k]
    rel = np.abs(qa - qb) / np.maximum(1.0, np.maximum(np.abs(qa), np.abs(qb)))
    return float(rel.max()) if np.all(np.isfinite(rel)) else math.inf


def error_estimate(a: OutputRecord, b: OutputRecord) -> float:
    """Estimate the error of run ``a`` from ``b`` (twice as fine).

    `position_difference`, else (a run stopped) `same_stop`.
    """
    err = position_difference(a, b)
    return err if math.isfinite(err) else same_stop(a, b)


__all__ = ["error_estimate", "position_difference", "same_stop"]
