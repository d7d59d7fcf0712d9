"""Statistics of a sweep: Wilson score interval and Spearman rank correlation."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy.special import ndtri

Array = NDArray[np.float64]


def wilson_interval(successes: int, trials: int, *, confidence: float = 0.95
                    ) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion, Wilson (1927), eq. for p̂ ± z.

    With p̂ = k / n and z the (1 + confidence) / 2 quantile of the standard normal,

        (p̂ + z²/2n ± z √(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n).

    Unlike the normal (Wald) interval it stays inside [0, 1] and does not collapse to a
    point when k = 0 or k = n, so "2000 of 2000 passed" still gives a lower bound < 1.

    Parameters
    ----------
    successes
        k, the number of samples that met every requirement.
    trials
        n ≥ 1, the number of samples.
    confidence
        Two-sided coverage (default 0.95, z = 1.959964).

    Returns
    -------
    tuple of float
        (lower, upper).

    References
    ----------
    .. [1] E. B. Wilson, "Probable inference, the law of succession, and statistical
       inference", Journal of the American Statistical Association, vol. 22, no. 158,
       pp. 209-212, 1927.
    """
    if trials < 1 or not 0 <= successes <= trials:
        raise ValueError(f"need 0 <= successes <= trials and trials >= 1; found "
                         f"{successes}/{trials}")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1); found {confidence}")
    z = float(ndtri(0.5 + confidence / 2))
    n = float(trials)
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    # the exact ends at k = 0 and k = n (round-off would leave 1e-17 off)
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == trials else min(1.0, centre + half)
    return lo, hi


def ranks(x: Array) -> Array:
    """Ranks 1..n with ties given their average rank (as Spearman's coefficient needs)."""
    _, inverse, counts = np.unique(np.asarray(x, float), return_inverse=True,
                                   return_counts=True)
    last = np.cumsum(counts)  # rank of the last member of each group of equal values
    return (last - (counts - 1) / 2.0)[inverse].astype(float)


def spearman(x: Array, y: Array) -> float:
    """Spearman's rank correlation ρ = Pearson correlation of the ranks (Spearman 1904).

    NaN and ±inf in ``y`` rank as they sort (−inf lowest; NaN is mapped below every
    finite value, as a failed run is the worst). Returns 0 when either variable is constant.

    References
    ----------
    .. [1] C. Spearman, "The proof and measurement of association between two things",
       The American Journal of Psychology, vol. 15, no. 1, pp. 72-101, 1904.
    """
    x = np.asarray(x, float)
    y = np.where(np.isnan(np.asarray(y, float)), -np.inf, np.asarray(y, float))
    if len(x) < 2:
        return 0.0
    rx, ry = ranks(x), ranks(y)
    rx -= rx.mean()
    ry -= ry.mean()
    den = math.sqrt(float((rx * rx).sum()) * float((ry * ry).sum()))
    return 0.0 if den == 0.0 else float((rx * ry).sum() / den)


__all__ = ["ranks", "spearman", "wilson_interval"]
