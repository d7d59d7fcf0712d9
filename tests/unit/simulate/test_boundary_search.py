"""`ctrlcheck.simulate.boundary_search`: sample count, whitening and the pattern search.

Oracles: the closed form (1 − s)ᴺ of missing a share s with N independent samples, xᵀPx
of the whitened points, and the maximum of a linear function on the unit sphere (at c/‖c‖).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.simulate import boundary_search as S


def test_688_samples_miss_a_one_percent_share_with_probability_below_1e_3():
    n = S.sample_count()
    assert n == 688
    assert 0.99 ** n < 1e-3 <= 0.99 ** (n - 1)
    assert S.detectable_share(n) <= 0.01 < S.detectable_share(n - 1)
    assert "weaker" in S.probability_statement(8, 0)
    assert "weaker" not in S.probability_statement(688, 0)


@given(st.floats(1e-4, 0.5), st.floats(1e-9, 0.5))
@settings(max_examples=50, deadline=None)
def test_sample_count_is_the_least_n_of_the_rule(share, p):
    n = S.sample_count(share, p)
    assert (1 - share) ** n < p
    assert n == 1 or (1 - share) ** (n - 1) >= p * (1 - 1e-12)


def test_whitened_directions_lie_on_the_ellipsoid_and_are_seeded():
    a = np.random.default_rng(4).normal(size=(5, 5))
    P = a @ a.T + 5 * np.eye(5)
    W = S.sphere_directions(5, 100, seed=7)
    X = W @ S.whitening(P).T
    np.testing.assert_allclose(np.einsum("bi,ij,bj->b", X, P, X), 1.0, rtol=1e-12)
    np.testing.assert_array_equal(W, S.sphere_directions(5, 100, seed=7))


def test_pattern_search_climbs_to_the_maximum_of_a_linear_function_on_the_sphere():
    c = np.array([0.3, -2.0, 1.0, 0.5])
    calls = []

    def f(W):
        calls.append(len(W))
        return W @ c

    start = -c[None, :] / np.linalg.norm(c) + np.array([[0.1, 0, 0, 0]])
    start /= np.linalg.norm(start)
    res = S.pattern_search(f, start, f(start), rounds=30, step=0.5)
    assert float(res.direction @ c) == pytest.approx(np.linalg.norm(c), rel=2e-2)
    assert res.evaluations == sum(calls[1:]) == 30 * 8


def test_pattern_search_stops_at_a_diverging_start():
    res = S.pattern_search(lambda W: np.full(len(W), 0.0), np.eye(3)[:2],
                           np.array([0.0, S.BADNESS_DIVERGED]))
    assert res.evaluations == 0 and res.badness == S.BADNESS_DIVERGED
    np.testing.assert_array_equal(res.direction, [0.0, 1.0, 0.0])


def test_classify_and_badness():
    out = S.classify(np.array([1e-3, 0.5, 1e4, math.nan]), ("ok", "ok", "ok", "diverged"),
                     v_diverge=1e3, v_converged=5e-2)
    assert out.outcome == ("converged", "undecided", "diverged", "diverged")
    np.testing.assert_allclose(out.badness[:2], [-3.0, math.log10(0.5)])
    assert out.badness[2] == out.badness[3] == S.BADNESS_DIVERGED
