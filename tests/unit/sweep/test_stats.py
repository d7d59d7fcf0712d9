"""Wilson interval and Spearman ρ against scipy and the closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats

from ctrlcheck.sweep.stats import ranks, spearman, wilson_interval


@pytest.mark.parametrize(("k", "n"), [(0, 1), (1, 1), (0, 10), (3, 10), (9, 10), (10, 10),
                                      (1990, 2000), (2000, 2000), (50, 97)])
def test_wilson_matches_scipy_binomtest(k, n):
    ref = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    lo, hi = wilson_interval(k, n)
    assert lo == pytest.approx(ref.low, abs=1e-12)
    assert hi == pytest.approx(ref.high, abs=1e-12)


def test_wilson_closed_form_at_the_ends():
    # k = n: lower bound n / (n + z²); k = 0: upper bound z² / (n + z²)  (Wilson 1927)
    z = 1.959963984540054
    for n in (1, 10, 2000):
        assert wilson_interval(n, n)[0] == pytest.approx(n / (n + z * z), rel=1e-12)
        assert wilson_interval(n, n)[1] == 1.0
        assert wilson_interval(0, n)[1] == pytest.approx(z * z / (n + z * z), rel=1e-12)
        assert wilson_interval(0, n)[0] == 0.0


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 10_000), st.data())
def test_wilson_contains_the_estimate_and_shrinks(n, data):
    k = data.draw(st.integers(0, n))
    lo, hi = wilson_interval(k, n)
    assert 0.0 <= lo <= k / n <= hi <= 1.0
    lo4, hi4 = wilson_interval(4 * k, 4 * n)
    assert hi4 - lo4 <= hi - lo + 1e-15


def test_wilson_rejects_nonsense():
    with pytest.raises(ValueError, match="successes"):
        wilson_interval(3, 2)
    with pytest.raises(ValueError, match="trials"):
        wilson_interval(0, 0)


def test_ranks_average_ties_like_scipy():
    x = np.array([3.0, 1.0, 3.0, 2.0, 3.0, -np.inf, 1.0])
    np.testing.assert_array_equal(ranks(x), stats.rankdata(x))


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(st.integers(-5, 5), st.floats(-1e3, 1e3)), min_size=3, max_size=60))
def test_spearman_matches_scipy(pairs):
    x = np.array([p[0] for p in pairs], float)
    y = np.array([p[1] for p in pairs], float)
    ref = stats.spearmanr(x, y).statistic if np.ptp(x) > 0 and np.ptp(y) > 0 else 0.0
    assert spearman(x, y) == pytest.approx(0.0 if math.isnan(ref) else ref, abs=1e-9)


def test_spearman_of_a_monotone_map_is_one():
    x = np.linspace(0, 1, 50)
    assert spearman(x, np.exp(3 * x)) == pytest.approx(1.0)
    assert spearman(x, -x ** 3) == pytest.approx(-1.0)
