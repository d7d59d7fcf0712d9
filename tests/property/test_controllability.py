"""Properties of `ctrlcheck.verify.controllability`, LQR and `CheckResult.from_bound`.

Oracles, computed in the tests with numpy:

* Kalman: (A, B) is controllable iff rank [B, AB, …, Aⁿ⁻¹B] = n;
* PBH: λ is an uncontrollable mode iff rank [A − λI, B] < n;
* by construction, Ã = T⁻¹ [[A11, A12], [0, A22]] T, B̃ = T⁻¹ [B1; 0] has exactly the
  eigenvalues of A22 as uncontrollable modes (the Kalman controllability
  decomposition, Kailath 1980, sec. 2.4), and they stay in the spectrum of
  Ã − B̃ K for every K;
* the verdict of `CheckResult.from_bound` is a function of the signed margin.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ctrlcheck.linearize import StateSpace
from ctrlcheck.synthesize import design_lqr, place_poles
from ctrlcheck.verify.closed_loop import check_closed_loop
from ctrlcheck.verify.controllability import analyze
from ctrlcheck.verify.result import CheckResult, Verdict

SETTINGS = settings(max_examples=50, deadline=None)


def _names(n):
    return tuple(f"x{i}" for i in range(n))


def _ss(A, B):
    n, m = B.shape
    return StateSpace(_names(n), tuple(f"u{j}" for j in range(m)), A, B, np.zeros((0, n)),
                      np.zeros((0, m)))


def _pbh(A, B):
    """σ_min([(A − λI)/‖A‖₂, B/‖B‖₂]) for every eigenvalue λ of A (numpy only).

    Each block is scaled by its own norm so that the measure does not depend on the
    units of the inputs (README: controllability).
    """
    n = A.shape[0]
    a, b = np.linalg.norm(A, 2) or 1.0, np.linalg.norm(B, 2) or 1.0
    lam = np.linalg.eigvals(A)
    return lam, np.array([np.linalg.svd(np.hstack([(A - z * np.eye(n)) / a, B / b]),
                                        compute_uv=False)[-1] for z in lam])


def _kalman_rank(A, B):
    n = A.shape[0]
    a, b = np.linalg.norm(A, 2) or 1.0, np.linalg.norm(B, 2) or 1.0
    return np.linalg.matrix_rank(np.hstack([np.linalg.matrix_power(A / a, k) @ (B / b)
                                            for k in range(n)]))


@st.composite
def controllable_pairs(draw):
    n = draw(st.integers(1, 5))
    m = draw(st.integers(1, n))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    A = rng.normal(scale=draw(st.sampled_from([0.1, 1.0, 10.0])), size=(n, n))
    B = rng.normal(size=(n, m))
    assume(_kalman_rank(A, B) == n)
    _, pbh = _pbh(A, B)
    assume(pbh.min() > 1e-5)  # well inside the controllable set, not near the tolerance
    return A, B


def _orthogonal_times_scale(rng, n):
    Qo, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return Qo @ np.diag(rng.uniform(0.5, 2.0, size=n))


@st.composite
def decomposed_pairs(draw, *, stable_uncontrollable: bool = False):
    """(Ã, B̃, eig(A22), eig(A11)) with (A11, B1) controllable and A22 uncontrollable."""
    k = draw(st.integers(1, 4))       # controllable part
    r = draw(st.integers(1, 3))       # uncontrollable part
    m = draw(st.integers(1, k))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    A11 = rng.normal(size=(k, k))
    A12 = rng.normal(size=(k, r))
    B1 = rng.normal(size=(k, m))
    if stable_uncontrollable:
        # Hurwitz: eigenvalues drawn in [-3, -0.2] with a random rotation of basis
        V = _orthogonal_times_scale(rng, r)
        A22 = V @ np.diag(-rng.uniform(0.2, 3.0, size=r)) @ np.linalg.inv(V)
    else:
        A22 = rng.normal(size=(r, r)) + 0.5 * np.eye(r)
    assume(_kalman_rank(A11, B1) == k)
    _, pbh1 = _pbh(A11, B1)
    assume(pbh1.min() > 1e-4)
    e11, e22 = np.linalg.eigvals(A11), np.linalg.eigvals(A22)
    # distinct, well-separated eigenvalues, so that each mode is identified unambiguously
    e_all = np.concatenate([e11, e22])
    gaps = np.abs(e_all[:, None] - e_all[None, :]) + np.eye(e_all.size) * 1e9
    assume(gaps.min() > 1e-2)
    n = k + r
    T = _orthogonal_times_scale(rng, n)
    Ti = np.linalg.inv(T)
    A = Ti @ np.block([[A11, A12], [np.zeros((r, k)), A22]]) @ T
    B = Ti @ np.vstack([B1, np.zeros((r, m))])
    return A, B, e22, e11


# --------------------------------------------------------------------------- controllability


@SETTINGS
@given(controllable_pairs())
def test_random_controllable_pairs_are_reported_controllable(pair):
    A, B = pair
    rep = analyze(A, B, _names(A.shape[0]))
    assert rep.rank == A.shape[0]
    assert rep.controllable
    assert rep.stabilizable
    assert all(mode.status != "uncontrollable" for mode in rep.modes)
    # the PBH values are the ones numpy gives (same definition, computed here)
    lam, pbh = _pbh(A, B)
    got = sorted((mode.eigenvalue.real, mode.eigenvalue.imag, mode.pbh) for mode in rep.modes)
    want = sorted(zip(lam.real, lam.imag, pbh, strict=True))
    np.testing.assert_allclose(np.array(got), np.array(want), rtol=1e-6, atol=1e-9)


@SETTINGS
@given(decomposed_pairs())
def test_uncontrollable_by_construction_is_reported_with_its_mode(case):
    A, B, e22, e11 = case
    n = A.shape[0]
    rep = analyze(A, B, _names(n))
    assert not rep.controllable
    assert rep.rank == n - e22.size
    for mu in e22:
        mode = min(rep.modes, key=lambda md: abs(md.eigenvalue - mu))
        assert abs(mode.eigenvalue - mu) < 1e-6 * max(1.0, abs(mu))
        assert mode.status == "uncontrollable", (mu, mode)
    for mu in e11:
        mode = min(rep.modes, key=lambda md: abs(md.eigenvalue - mu))
        assert mode.status != "uncontrollable", (mu, mode)
    # stabilizable iff every uncontrollable eigenvalue is in the open left half plane
    assert rep.stabilizable == bool(np.all(e22.real < -1e-12))


# --------------------------------------------------------------------------- LQR


@pytest.mark.slow
@SETTINGS
@given(decomposed_pairs(stable_uncontrollable=True))
def test_lqr_on_stabilizable_pairs_is_hurwitz(case):
    A, B, e22, _ = case
    rep = analyze(A, B, _names(A.shape[0]))
    assert rep.stabilizable
    assert not rep.controllable
    d = design_lqr(_ss(A, B), per_block=False)
    eig = np.linalg.eigvals(A - B @ d.K)
    assert eig.real.max() < 0
    # the uncontrollable modes cannot be moved by any feedback
    for mu in e22:
        assert np.abs(eig - mu).min() < 1e-6 * max(1.0, abs(mu))


@pytest.mark.slow
@SETTINGS
@given(controllable_pairs())
def test_lqr_on_controllable_pairs_is_hurwitz(pair):
    A, B = pair
    d = design_lqr(_ss(A, B), per_block=False)
    assert np.linalg.eigvals(A - B @ d.K).real.max() < 0


@SETTINGS
@given(controllable_pairs(), st.integers(0, 2**32 - 1))
def test_place_eigenvalues_match_the_request(pair, seed):
    """Well-conditioned requests are placed accurately.

    Single-input placement far from the open-loop spectrum can be intrinsically
    ill-conditioned (K is unique, and the eigenvalues of A − B K are sensitive to
    its last digits), and `place_poles` then refuses. The request counts as
    well-conditioned here when the eigenvector matrix V of A − B K, with K from
    `scipy.signal.place_poles` (the robust Tits-Yang choice for several inputs),
    has cond(V) < 1e4: Bauer-Fike bounds the eigenvalue error by cond(V) ‖ΔA‖.
    """
    import scipy.signal

    A, B = pair
    n = A.shape[0]
    rng = np.random.default_rng(seed)
    # distinct real poles at least 0.5 apart in [-6, -0.5]
    poles = -0.5 - np.cumsum(rng.uniform(0.5, 1.5, size=n))
    K0 = scipy.signal.place_poles(A, B, poles).gain_matrix
    _, V = np.linalg.eig(A - B @ K0)
    assume(np.linalg.cond(V) < 1e4)
    d = place_poles(_ss(A, B), poles.tolist())
    got = np.sort(np.linalg.eigvals(A - B @ d.K).real)
    np.testing.assert_allclose(got, np.sort(poles), rtol=1e-5, atol=1e-6)


# --------------------------------------------------------------------------- CheckResult


finite = st.floats(min_value=-1e9, max_value=1e9, allow_nan=False)


@SETTINGS
@given(finite, finite, st.sampled_from(["<=", ">="]),
       st.one_of(st.just(0.0), st.floats(min_value=0.0, max_value=10.0)))
def test_from_bound_verdict_agrees_with_sign_of_margin(measured, bound, sense, tol):
    r = CheckResult.from_bound("t.check", measured=measured, bound=bound, sense=sense,
                               equation="test", tolerance=tol)
    margin = (bound - measured) if sense == "<=" else (measured - bound)
    assert r.margin == margin
    if r.verdict is Verdict.PASS:
        assert r.margin >= 0
        assert r.margin > tol or (tol == 0 and r.margin == 0)
    elif r.verdict is Verdict.FAIL:
        assert r.margin < 0
        assert -r.margin > tol
    else:
        assert abs(r.margin) <= tol
        assert not (tol == 0 and r.margin == 0)
    assert r.passed == (r.verdict is Verdict.PASS)
    # strictly inside / outside the tolerance band the verdict is decided by the sign
    if margin > tol:
        assert r.verdict is Verdict.PASS
    if margin < -tol:
        assert r.verdict is Verdict.FAIL


@SETTINGS
@given(st.sampled_from(["<=", ">="]), finite)
def test_from_bound_nan_is_inconclusive(sense, bound):
    r = CheckResult.from_bound("t.check", measured=math.nan, bound=bound, sense=sense,
                               equation="test")
    assert r.verdict is Verdict.INCONCLUSIVE
    assert math.isnan(r.margin)


@SETTINGS
@given(st.integers(1, 4), st.integers(0, 2**32 - 1))
def test_closed_loop_verdict_agrees_with_eigenvalues(n, seed):
    """FAIL with a negative margin exactly when some Re λ(A − B K) > 0 (beyond the tolerance)."""
    rng = np.random.default_rng(seed)
    A, B, K = rng.normal(size=(n, n)), rng.normal(size=(n, 1)), rng.normal(size=(1, n))
    (r,) = check_closed_loop(_ss(A, B), K, name="k")
    top = np.linalg.eigvals(A - B @ K).real.max()
    np.testing.assert_allclose(r.margin, -top, rtol=1e-12, atol=1e-14)
    if top > 1e-6:
        assert r.verdict is Verdict.FAIL
        assert r.margin < 0
    elif top < -1e-6:
        assert r.verdict is Verdict.PASS
        assert r.margin > 0
