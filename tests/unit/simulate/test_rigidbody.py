"""The compiled rigid-body kernel (CRBA, RNEA, ABA over a packed `ChainData`) against Pinocchio.

Oracle: Pinocchio 3/4 (`pin.crba`, `pin.rnea`, `pin.aba`, `pin.computeGeneralizedGravity`) on
the same tree built by `ChainData.to_pinocchio`, on Pinocchio's sample manipulator and on
random trees (hypothesis) with revolute and prismatic joints, unaligned axes, branches,
zero-mass bodies and rotor inertias. Tolerance 1e-10 relative to the largest entry.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ctrlcheck.model.chain import PRISMATIC, REVOLUTE, ChainData
from ctrlcheck.simulate import rigidbody

pin = pytest.importorskip("pinocchio")

RTOL = 1e-10


def _close(a: np.ndarray, b: np.ndarray) -> None:
    scale = max(1.0, float(np.abs(b).max()))
    assert float(np.abs(np.asarray(a) - np.asarray(b)).max()) <= RTOL * scale, (a, b)


def _pin_mass(model, data, q):
    M = pin.crba(model, data, q).copy()
    return np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle


def _rotation(rng: np.random.Generator) -> np.ndarray:
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q @ np.diag(np.sign(np.diag(R)))
    if np.linalg.det(Q) < 0:
        Q[:, 0] *= -1
    return Q


def random_chain(seed: int, n: int, *, tree: bool = True) -> ChainData:
    """A random tree of n joints in depth-first order (physically valid inertias, some zero
    masses)."""
    rng = np.random.default_rng(seed)
    kinds, parents, axes, placements, masses, coms, inertias = [], [], [], [], [], [], []
    for i in range(n):
        kinds.append(PRISMATIC if rng.random() < 0.3 else REVOLUTE)
        # depth-first order (Pinocchio's): the parent is joint i − 1 or one of its ancestors
        path = [i - 1]
        while path[-1] >= 0:
            path.append(parents[path[-1]])
        parents.append(int(rng.choice(path)) if tree else i - 1)
        a = rng.normal(size=3)
        axes.append(a / np.linalg.norm(a))
        T = np.eye(4)
        T[:3, :3] = _rotation(rng)
        T[:3, 3] = rng.normal(scale=0.3, size=3)
        placements.append(T)
        masses.append(0.0 if rng.random() < 0.15 else float(rng.uniform(0.1, 5.0)))
        coms.append(rng.normal(scale=0.2, size=3))
        # principal moments of a body with second moments a, b, c > 0 (so the triangle
        # inequalities hold), then rotated
        a_, b_, c_ = rng.uniform(0.005, 0.3, size=3)
        Rr = _rotation(rng)
        inertias.append(Rr @ np.diag([b_ + c_, a_ + c_, a_ + b_]) @ Rr.T * (masses[-1] > 0))
    return ChainData(
        names=tuple(f"j{i}" for i in range(n)), kinds=tuple(kinds), parents=tuple(parents),
        axes=np.array(axes), placements=np.array(placements), masses=np.array(masses),
        coms=np.array(coms), inertias=np.array(inertias),
        rotor_inertia=rng.uniform(0.0, 0.3, size=n) * (rng.random(n) < 0.5),
        gravity=rng.normal(scale=5.0, size=3))


def _compare(chain: ChainData, rng: np.random.Generator, trials: int = 3) -> None:
    model = chain.to_pinocchio()
    data = model.createData()
    p = rigidbody.pack(chain)
    for _ in range(trials):
        q = rng.uniform(-np.pi, np.pi, chain.n)
        qd = rng.normal(size=chain.n)
        qdd = rng.normal(size=chain.n)
        tau = rng.normal(size=chain.n)
        M_ref = _pin_mass(model, data, q)
        _close(rigidbody.mass_matrix(chain, q, packed=p), M_ref)
        # rnea with q̈ = 0: C q̇ + g (the armature term vanishes with q̈)
        _close(rigidbody.inverse_dynamics(chain, q, qd, np.zeros(chain.n), packed=p),
               pin.rnea(model, data, q, qd, np.zeros(chain.n)))
        _close(rigidbody.inverse_dynamics(chain, q, np.zeros(chain.n), np.zeros(chain.n),
                                          packed=p),
               pin.computeGeneralizedGravity(model, data, q))
        # full inverse dynamics, armature included: M q̈ + C q̇ + g
        ref_tau = M_ref @ qdd + pin.rnea(model, data, q, qd, np.zeros(chain.n))
        _close(rigidbody.inverse_dynamics(chain, q, qd, qdd, packed=p), ref_tau)
        if np.linalg.cond(M_ref) > 1e8:
            continue  # a massless leaf without rotor inertia: M is singular, q̈ undefined
        # forward dynamics (ABA) against Pinocchio's ABA and against M⁻¹(τ − h)
        qdd_ref = np.linalg.solve(M_ref, tau - pin.rnea(model, data, q, qd, np.zeros(chain.n)))
        qdd_aba = rigidbody.forward_dynamics(chain, q, qd, tau, packed=p)
        _close(qdd_aba, qdd_ref)
        if not chain.rotor_inertia.any():
            _close(qdd_aba, pin.aba(model, data, q, qd, tau))


def test_sample_manipulator_matches_pinocchio() -> None:
    model = pin.buildSampleModelManipulator()
    chain = ChainData.from_pinocchio(model)
    _compare(chain, np.random.default_rng(1), trials=5)


def test_sample_manipulator_with_armature_matches_crba() -> None:
    model = pin.buildSampleModelManipulator()
    model.armature = np.linspace(0.1, 0.6, model.nv)
    chain = ChainData.from_pinocchio(model)
    data = model.createData()
    q = np.random.default_rng(2).uniform(-1, 1, model.nq)
    _close(rigidbody.mass_matrix(chain, q), _pin_mass(model, data, q))


@pytest.mark.slow
@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**31 - 1), n=st.sampled_from([1, 3, 6]), tree=st.booleans())
def test_random_trees_match_pinocchio(seed: int, n: int, tree: bool) -> None:
    _compare(random_chain(seed, n, tree=tree), np.random.default_rng(seed + 1), trials=2)


def test_mass_matrix_is_zero_between_branches() -> None:
    # two joints both on the base: no inertial coupling (a property of trees)
    chain = random_chain(7, 2, tree=True)
    chain = ChainData(**{**chain.__dict__, "parents": (-1, -1)})
    M = rigidbody.mass_matrix(chain, np.array([0.3, -0.7]))
    assert M[0, 1] == 0.0 and M[1, 0] == 0.0
