"""Properties of the Lyapunov certificates (`ctrlcheck.verify.lyapunov`), with hypothesis.

Oracles, computed here with numpy:

* a matrix shifted by −(max Re λ + δ)I is Hurwitz with abscissa exactly −δ; one
  shifted by +δ has an eigenvalue with Re λ = δ > 0;
* every PASS carries P and σ with eigvalsh(P) > 0 and eigvalsh(AᵀP + PA + 2σP) < 0,
  re-computed here, and σ never exceeds −max Re λ(A) (no quadratic certificate can);
* Aᵥ = −Sᵥ + Wᵥ with Sᵥ ≻ 0 and Wᵥ skew has AᵥᵀI + IAᵥ = −2Sᵥ ≺ 0: P = I is a common
  quadratic Lyapunov function, so the robust SDP must find one;
* if the midpoint of two matrices is unstable, no common P exists (it would make the
  midpoint Hurwitz), so the robust certificate must not pass;
* Pérez Méndez 2022, eq. (3.27): Q ≻ 0 iff λmin{Ki} > 0, λmin{Kv} > 0 and α <
λmin{M}λmin{Kv}/λMax{M}².
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ctrlcheck.verify import lyapunov as L
from ctrlcheck.verify.result import Verdict

FAST = settings(max_examples=60, deadline=None)
SDP = settings(max_examples=12, deadline=None)


@st.composite
def square(draw, max_n=8):
    n = draw(st.integers(1, max_n))
    seed = draw(st.integers(0, 2**32 - 1))
    scale = draw(st.floats(0.1, 10.0))
    return np.random.default_rng(seed).normal(size=(n, n)) * scale


def _shift(A, delta):
    """A − (max Re λ(A) + δ) I: abscissa exactly −δ."""
    return A - (np.linalg.eigvals(A).real.max() + delta) * np.eye(len(A))


@FAST
@given(square(), st.floats(1e-3, 5.0))
def test_random_hurwitz_is_certified(A, delta):
    A = _shift(A, delta)
    r = L.certify_decay(A)
    assert r.verdict is Verdict.PASS
    P, sigma = np.asarray(r.details["P"]), r.details["decay_rate"]
    assert np.linalg.eigvalsh(P).min() > 0
    assert np.linalg.eigvalsh(A.T @ P + P @ A + 2 * sigma * P).max() < 0
    assert 0 < sigma <= -np.linalg.eigvals(A).real.max() * (1 + 1e-9)
    assert r.margin > 0


@FAST
@given(square(), st.floats(1e-6, 5.0))
def test_random_with_unstable_eigenvalue_never_passes(A, delta):
    A = _shift(A, -delta)  # abscissa +δ
    r = L.certify_decay(A)
    assert r.verdict is not Verdict.PASS
    assert r.margin <= 0 or np.isnan(r.margin)
    rd = L.certify_discrete(np.eye(len(A)) + 0.01 * A, sample_time=0.01)
    # Euler step of an unstable A with small step: spectral radius >= 1 - it is never certified
    if np.abs(np.linalg.eigvals(np.eye(len(A)) + 0.01 * A)).max() >= 1:
        assert rd.verdict is not Verdict.PASS


@FAST
@given(square(max_n=6), st.floats(0.01, 2.0), st.floats(1e-3, 1.0))
def test_perturbed_P_is_caught(A, delta, shrink):
    A = _shift(A, delta)
    r = L.certify_decay(A)
    assume(r.verdict is Verdict.PASS)
    P, sigma = np.asarray(r.details["P"]), r.details["decay_rate"]
    lam, U = np.linalg.eigh(P)
    bad = P - (1 + shrink) * lam[0] * np.outer(U[:, 0], U[:, 0])  # λmin < 0 now
    assert np.linalg.eigvalsh(bad).min() < 0
    assert not L.recheck_decay(A, bad, sigma)["ok"]
    # claiming more than any P can certify is caught too
    assert not L.recheck_decay(A, P, 1.001 * r.details["best_rate"] + 1e-9)["ok"]


@pytest.mark.slow
@pytest.mark.solver
@SDP
@given(square(max_n=4), st.floats(0.05, 2.0))
def test_random_hurwitz_sdp_agrees_with_the_spectral_bound(A, delta):
    A = _shift(A, delta)
    r = L.certify_decay_sdp(A)
    if r.verdict is Verdict.PASS:
        P, sigma = np.asarray(r.details["P"]), r.details["decay_rate"]
        assert np.linalg.eigvalsh(A.T @ P + P @ A + 2 * sigma * P).max() < 0
        assert sigma <= delta * (1 + 1e-9)
    else:  # an SDP may be too ill-conditioned, but never fails a Hurwitz matrix
        assert r.verdict is Verdict.INCONCLUSIVE


@st.composite
def dissipative_family(draw):
    n = draw(st.integers(1, 4))
    k = draw(st.integers(2, 4))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(k):
        X = rng.normal(size=(n, n))
        S = X @ X.T + 0.1 * np.eye(n)
        Y = rng.normal(size=(n, n)) * 3
        out.append(-S + (Y - Y.T))
    return out


@pytest.mark.solver
@SDP
@given(dissipative_family())
def test_family_with_common_identity_certificate_passes(As):
    r = L.certify_robust(As, nominal=As[0])
    assert r.verdict is Verdict.PASS
    P, sigma = np.asarray(r.details["P"]), r.details["decay_rate"]
    for A in As:
        assert np.linalg.eigvalsh(A.T @ P + P @ A + 2 * sigma * P).max() < 0
    # σ is at least what P = I certifies, up to the bisection tolerance (5 %)
    rate_I = min(-0.5 * np.linalg.eigvalsh(A + A.T).max() for A in As)
    assert sigma >= 0.94 * rate_I


@pytest.mark.solver
@SDP
@given(st.floats(0.5, 30.0), st.floats(0.2, 3.0))
def test_family_with_unstable_midpoint_never_passes(extra, a):
    c = 2 * a + extra  # the midpoint has eigenvalues −a ± c/2
    A1 = np.array([[-a, c], [0.0, -a]])
    A2 = np.array([[-a, 0.0], [c, -a]])
    assert np.linalg.eigvals((A1 + A2) / 2).real.max() > 0  # −a + c/2 > 0
    r = L.certify_robust([A1, A2])
    assert r.verdict is not Verdict.PASS


@FAST
@given(st.lists(st.floats(0.1, 50.0), min_size=1, max_size=3), st.floats(0.1, 50.0),
       st.floats(1e-3, 5.0), st.floats(0.05, 5.0), st.floats(1.0, 10.0))
def test_pid_bound_matrix_is_the_alpha_condition(kv, ki, alpha, mmin, ratio):
    Kv, Ki = np.diag(kv), np.eye(len(kv)) * ki
    mmax = mmin * ratio
    Q = L.pid_bound_matrix(Kv, Ki, alpha, mmin, mmax)
    limit = mmin * min(kv) / mmax ** 2
    assume(abs(alpha - limit) > 1e-6 * limit)
    assert (np.linalg.eigvalsh(Q).min() > 0) == (alpha < limit)
