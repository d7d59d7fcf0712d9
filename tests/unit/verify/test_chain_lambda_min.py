"""Certified λmin{M} of chain plants (ctrlcheck.verify.chain_lambda_min).

Oracles: Pinocchio's CRBA for the arb enclosure of M at a point; the symbolic
Taylor-model branch and bound of `ctrlcheck.verify.bounds` (an independent route
from the sympy Lagrangian) for the certified interval of the Pelican arm; and the
definition of a lower bound (no sampled λmin{M(q)} below it).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from flint import arb

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec, load_spec_text
from ctrlcheck.verify._intervals import arb_interval
from ctrlcheck.verify.bounds import certified_bounds
from ctrlcheck.verify.chain_bounds import chain_domains
from ctrlcheck.verify.chain_lambda_min import (
    _box_lower,
    inertia_enclosure,
    lambda_min_lower_bound,
)

ROOT = Path(__file__).parents[3]


def _pinocchio_plant(name: str):
    text = (ROOT / "specs" / name).read_text().replace(
        "kind: serial_dh", "kind: serial_dh\n  backend: pinocchio", 1)
    return derive_plant(load_spec_text(text), use_cache=False)


@pytest.fixture(scope="module")
def ur5():
    return derive_plant(load_spec(ROOT / "specs" / "robots" / "ur5.yaml"))


def test_point_enclosure_contains_pinocchio_inertia(ur5):
    ch = ur5.chain
    diag = np.asarray(ch.rotor_inertia, float) + ur5.actuator_inertia()
    rng = np.random.default_rng(3)
    for q in rng.uniform(-np.pi, np.pi, size=(5, ch.n)):
        M = inertia_enclosure(ch, diag, [arb(float(x)) for x in q])
        ref = ur5.M(q, with_actuators=True)  # Pinocchio CRBA
        for i in range(ch.n):
            for j in range(ch.n):
                assert abs(float(M[i][j].mid()) - ref[i, j]) <= 1e-12 * max(1.0, abs(ref[i, j]))


def test_box_bound_is_below_every_sampled_eigenvalue(ur5):
    ch = ur5.chain
    diag = np.asarray(ch.rotor_inertia, float) + ur5.actuator_inertia()
    c = np.array([0.0, -0.4, 0.9, 0.3, -0.2, 0.5])
    r = np.array([0.0, 0.005, 0.005, 0.005, 0.005, 0.005])
    lb = _box_lower(ch, diag, c, r)
    rng = np.random.default_rng(0)
    qs = c + r * rng.uniform(-1, 1, size=(200, ch.n))
    lam = min(np.linalg.eigvalsh(ur5.M(q, with_actuators=True))[0] for q in qs)
    assert 0 < lb <= lam


def test_interval_box_enclosure_contains_samples(ur5):
    ch = ur5.chain
    diag = np.asarray(ch.rotor_inertia, float) + ur5.actuator_inertia()
    c, r = np.array([0.0, 0.3, -0.5, 1.0, 0.2, -0.1]), np.full(6, 0.2)
    M = inertia_enclosure(ch, diag, [arb_interval(float(a - b), float(a + b))
                                     for a, b in zip(c, r, strict=True)])
    for q in c + r * np.random.default_rng(1).uniform(-1, 1, size=(50, 6)):
        ref = ur5.M(q, with_actuators=True)
        assert all(M[i][j].contains(arb(float(ref[i, j]))) for i in range(6) for j in range(6))


@pytest.mark.slow
def test_pelican_chain_bound_agrees_with_the_symbolic_route():
    """Planar 2-DOF arm (Kelly et al. 2005, Table 5.1) as a Pinocchio chain: only q2 is searched."""
    chain = _pinocchio_plant("planar-2dof-arm.yaml")
    assert chain.chain is not None
    res = lambda_min_lower_bound(chain, chain_domains(chain), gap=1e-3)
    assert res.converged and 0 < res.lower <= res.upper
    sym = certified_bounds(derive_plant(load_spec(ROOT / "specs" / "planar-2dof-arm.yaml")),
                           names=["lambda_min_M"])["lambda_min_M"]
    # both intervals contain the true infimum: they must overlap
    assert res.lower <= sym.upper and sym.lower <= res.upper
    b = certified_bounds(chain, names=["lambda_min_M"])["lambda_min_M"]
    assert b.unbounded is None and b.lower == res.lower
