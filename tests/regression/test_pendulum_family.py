"""The inverted-pendulum family of Alvarado, Campa & Ollervides, sec. I, linearized about the
upright.

Specs (each names its source in ``references:``): cart-pole (Barto, Sutton &
Anderson 1983), Furuta pendulum, inertia-wheel pendulum, pendubot, acrobot
(Spong 1995). For every one, about ``upright``:

* the point is an equilibrium: f(x*, u*) = 0 for the nonlinear
  `Plant.forward_dynamics`;
* A, B equal central differences of x' = (q̇, forward_dynamics(q, q̇, u)) (an
  oracle independent of the exact Jacobians of `linearize`);
* the upright is unstable (some Re λ(A) > 0) - that is what makes these benchmarks;
* (A, B) is controllable: full Kalman rank of the scaled controllability matrix and
  rank [A − λI, B] = n at every eigenvalue (σ_min / ‖[A B]‖ > 1e-9), both with
  numpy, and `analyze` agrees;
* LQR with Q = I, R = 1 gives K = Bᵀ S, S from `scipy.linalg.solve_continuous_are`,
  and A − B K is Hurwitz.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from ctrlcheck.linearize import linearize
from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec
from ctrlcheck.synthesize import design_lqr
from ctrlcheck.verify.controllability import analyze

SPECS = Path(__file__).parents[2] / "specs"
FAMILY = ["cart-pole", "furuta-pendulum", "inertia-wheel-pendulum", "pendubot", "acrobot"]


@pytest.fixture(scope="module", params=FAMILY)
def upright(request):
    path = SPECS / f"{request.param}.yaml"
    assert path.exists(), f"{path} is missing"
    spec = load_spec(path)
    plant = derive_plant(spec)
    return plant, linearize(plant, spec, point="upright")


def _f(plant, x, u):
    n = plant.n
    return np.concatenate([x[n:], plant.forward_dynamics(x[:n], x[n:], u)])


def test_upright_is_an_equilibrium(upright):
    plant, ss = upright
    assert ss.point == "upright"
    np.testing.assert_allclose(ss.x0, 0.0, atol=1e-15)
    np.testing.assert_allclose(_f(plant, ss.x0, ss.u0), 0.0, atol=1e-10)


def test_linearization_matches_central_differences(upright):
    plant, ss = upright
    n2, m = ss.n, ss.m
    h = 1e-6
    A = np.column_stack([(_f(plant, ss.x0 + h * e, ss.u0) - _f(plant, ss.x0 - h * e, ss.u0))
                         / (2 * h) for e in np.eye(n2)])
    B = np.column_stack([(_f(plant, ss.x0, ss.u0 + h * e) - _f(plant, ss.x0, ss.u0 - h * e))
                         / (2 * h) for e in np.eye(m)])
    np.testing.assert_allclose(ss.A, A, rtol=1e-5, atol=1e-7 * np.abs(A).max())
    np.testing.assert_allclose(ss.B, B, rtol=1e-5, atol=1e-7 * np.abs(B).max())


def test_upright_is_open_loop_unstable(upright):
    _, ss = upright
    assert np.linalg.eigvals(ss.A).real.max() > 0.1


def test_upright_is_controllable(upright):
    _, ss = upright
    A, B, n = ss.A, ss.B, ss.n
    a, b = np.linalg.norm(A, 2), np.linalg.norm(B, 2)
    Wc = np.hstack([np.linalg.matrix_power(A / a, k) @ (B / b) for k in range(n)])
    assert np.linalg.matrix_rank(Wc) == n
    # PBH relative to ‖[A B]‖, against the 1e-9 tolerance of `controllability.PBH_TOL`.
    # Not tighter: the inertia-wheel pendulum's tiny wheel inertia makes ‖B‖ ≈ 1.3e5, and
    # its unstable mode scores only ≈ 5e-8 in this unscaled measure (σ_min ≈ 7e-3).
    scale = np.linalg.norm(np.hstack([A, B]), 2)
    for lam in np.linalg.eigvals(A):
        smin = np.linalg.svd(np.hstack([A - lam * np.eye(n), B]), compute_uv=False)[-1]
        assert smin / scale > 1e-9, lam
    rep = analyze(A, B, ss.states)
    assert rep.controllable
    assert rep.rank == n


def test_lqr_matches_scipy_and_is_hurwitz(upright):
    _, ss = upright
    d = design_lqr(ss)
    S = scipy.linalg.solve_continuous_are(ss.A, ss.B, np.eye(ss.n), np.eye(ss.m))
    np.testing.assert_allclose(d.K, ss.B.T @ S, rtol=1e-6, atol=1e-9 * np.abs(ss.B.T @ S).max())
    eig = np.linalg.eigvals(ss.A - ss.B @ d.K)
    assert eig.real.max() < 0
