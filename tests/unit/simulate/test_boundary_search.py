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


def _batch(T, z0):
    from types import SimpleNamespace

    ctx = SimpleNamespace(model=SimpleNamespace(n=1))
    return S.BoundaryBatch(ctx, None, np.eye(2), T, lambda x0: {}, z0)  # type: ignore[arg-type]


def test_stages_double_from_t_over_8_and_an_integral_loop_runs_one_horizon():
    assert _batch(12.0, None).stages == [2.0, 4.0, 8.0, 12.0]
    assert _batch(40.0, np.zeros(0)).stages == [5.0, 10.0, 20.0, 40.0]  # PD: no integral
    assert _batch(1.5, None).stages == [1.5]
    assert _batch(120.0, np.zeros(2)).stages == [120.0]


def test_one_by_one_stops_at_the_first_diverging_start():
    b = _batch(5.0, None)
    seen = []

    def single(x0):
        seen.append(float(x0[0]))
        return {"outcome": "diverged" if x0[0] == 2 else "converged", "final_V": 1e-3}

    b.single = single
    out = b.one_by_one(np.arange(5.0)[:, None] * np.ones((1, 2)))
    assert seen == [0.0, 1.0, 2.0]
    assert out.outcome == ("converged", "converged", "diverged", "skipped", "skipped")


def test_an_integral_loop_samples_its_simulated_time_budget_and_says_the_weaker_share():
    b = _batch(120.0, np.zeros(2))
    b.run = lambda X: S.classify(np.full(len(X), 1e-3), ("ok",) * len(X),  # type: ignore
                                 v_diverge=1e3, v_converged=5e-2)
    found = S.sample_and_search(b, lambda W: W, 2, None, seed=0)
    assert found["samples"] == math.floor(688 * 30.0 / 120.0) == 172
    assert found["search"].evaluations == 3 * 2 * 2  # 3 rounds, 1 start, ± 2 directions
    assert S.SEARCH_BUDGET // (3 * 2 * 12) == 2  # a 12-state loop: 2 rounds of 72
    s = S.detectable_share(172)
    assert 0.99 ** 688 < 1e-3 and (1 - s) ** 172 == pytest.approx(1e-3)
