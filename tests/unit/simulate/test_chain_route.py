"""The simulator's chain route (a plant with a ``chain``) against its symbolic route.

Oracle: the symbolic model of specs/planar-2dof-arm.yaml (sympy Lagrangian of the DH
table, its own generated code) simulates the same closed loops; a `ChainData` built from the
same DH rows (standard DH, Rz(θ) Tz(d) Tx(a) Rx(α)) must give the same trajectories to 1e-9,
friction, saturation and gravity compensation included. Until the model stage gives plants a
``chain`` (URDF/DH plants backed by Pinocchio), a small stand-in carries it.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from ctrlcheck.model.chain import REVOLUTE, ChainData
from ctrlcheck.simulate import simulate, simulate_batch


def _rz(t: float) -> np.ndarray:
    T = np.eye(4)
    T[:2, :2] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
    return T


def _dh_link(a: float, alpha: float, d: float) -> np.ndarray:
    """Tz(d) Tx(a) Rx(α): DH frame i in the frame of joint i after its rotation."""
    T = np.eye(4)
    T[:3, :3] = [[1, 0, 0], [0, math.cos(alpha), -math.sin(alpha)],
                 [0, math.sin(alpha), math.cos(alpha)]]
    T[:3, 3] = [a, 0, d]
    return T


def chain_from_dh(rows: list[dict[str, Any]], gravity: list[float]) -> ChainData:
    """Revolute standard-DH rows -> ChainData (joint frame i = DH frame i−1 · Rz(offset + q_i))."""
    n = len(rows)
    placements, coms, inertias = [], [], []
    prev = np.eye(4)
    for r in rows:
        placements.append(prev @ _rz(r.get("offset", 0.0)))
        X = _dh_link(r["a"], r["alpha"], r["d"])
        R = X[:3, :3]
        coms.append((X @ np.append(np.asarray(r["com"], float), 1.0))[:3])
        inertias.append(R @ np.asarray(r["inertia"], float) @ R.T)
        prev = X
    return ChainData(
        names=tuple(r["name"] for r in rows), kinds=(REVOLUTE,) * n,
        parents=tuple(range(-1, n - 1)), axes=np.tile([0.0, 0.0, 1.0], (n, 1)),
        placements=np.array(placements), masses=np.array([r["mass"] for r in rows], float),
        coms=np.array(coms), inertias=np.array(inertias), rotor_inertia=np.zeros(n),
        gravity=np.asarray(gravity, float))


class ChainStandIn:
    """A symbolic plant with a ``chain`` attached (what the model stage will provide)."""

    def __init__(self, plant: Any, chain: ChainData) -> None:
        self._plant = plant
        self.chain = chain

    def __getattr__(self, name: str) -> Any:
        return getattr(self._plant, name)

    def with_params(self, **values: float) -> ChainStandIn:
        return ChainStandIn(self._plant.with_params(**values), self.chain)


def pelican_chain(params: dict[str, float]) -> ChainData:
    """The Pelican arm of specs/planar-2dof-arm.yaml (Kelly, Santibáñez & Loría 2005,
    Table 5.1) as a chain."""
    p = params
    rows = [{"name": "q1", "a": p["l1"], "alpha": 0.0, "d": 0.0, "mass": p["m1"],
             "com": [p["lc1"] - p["l1"], 0, 0], "inertia": np.eye(3) * p["I1"]},
            {"name": "q2", "a": p["l2"], "alpha": 0.0, "d": 0.0, "mass": p["m2"],
             "com": [p["lc2"] - p["l2"], 0, 0], "inertia": np.eye(3) * p["I2"]}]
    return chain_from_dh(rows, [p["g0"], 0.0, 0.0])


@pytest.fixture(scope="module")
def chain_arm(arm):
    spec, plant = arm
    return spec, plant, ChainStandIn(plant, pelican_chain(plant.params))


def test_chain_matches_the_symbolic_model_pointwise(chain_arm) -> None:
    from ctrlcheck.simulate import rigidbody

    _, plant, standin = chain_arm
    rng = np.random.default_rng(0)
    for _ in range(5):
        q, qd = rng.uniform(-3, 3, 2), rng.normal(size=2)
        M = rigidbody.mass_matrix(standin.chain, q)
        np.testing.assert_allclose(M, plant.M(q), rtol=1e-12, atol=1e-14)
        h = rigidbody.inverse_dynamics(standin.chain, q, qd, np.zeros(2))
        np.testing.assert_allclose(h, plant.C(q, qd) @ qd + plant.g(q), rtol=1e-12,
                                   atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("controller", ["pd", "pid", "pid_tanh"])
def test_chain_route_reproduces_the_symbolic_route(chain_arm, controller: str) -> None:
    spec, plant, standin = chain_arm
    ref = simulate(plant, spec, controller, duration=3.0)
    got = simulate(standin, spec, controller, duration=3.0)
    assert "CRBA" in got.method and "CRBA" not in ref.method
    assert got.substeps == ref.substeps
    np.testing.assert_allclose(got.q, ref.q, rtol=0, atol=1e-9)
    np.testing.assert_allclose(got.qd, ref.qd, rtol=0, atol=1e-8)
    np.testing.assert_allclose(got.u, ref.u, rtol=0, atol=1e-7)
    assert got.status == ref.status


@pytest.mark.slow
def test_chain_route_batch_matches_single_runs(chain_arm) -> None:
    spec, plant, standin = chain_arm
    res = simulate_batch(standin, spec, "pd", samples={"m2": [plant.params["m2"]]},
                         duration=1.0, substeps=3)
    single = simulate(standin, spec, "pd", duration=1.0, substeps=3, estimate_error=False)
    np.testing.assert_allclose(res.final_state[0], single.final_state, rtol=0, atol=1e-12)
