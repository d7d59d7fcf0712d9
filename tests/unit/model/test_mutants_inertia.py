"""Link inertia tensors are rotated into the joint frame as R I Rᵀ (both serial_dh backends).

A DH row's inertia is given in its link frame i; the joint turns frame i − 1, so the
tensor enters M(q) as R I Rᵀ with R the rotation from frame i to the joint's frame
(or the base). The mistake Rᵀ I R is invisible with diagonal tensors and α = ±π/2
(Rx(±π/2) swap y and z the same way), the layout of most published arms; here the
twist is 0.4 rad, the offsets are nonzero and every tensor has products of inertia.

Oracles, computed here independently of ctrlcheck's derivations:

* one link about a fixed axis z (no other joint): M = zᵀ(R I Rᵀ + m(|c|²·1 − c cᵀ))z
  with c = p + R·com, the rotated tensor plus Steiner's parallel-axis term (a closed
  form, numpy only);
* two links: a Pinocchio model built here joint by joint, each body appended with its
  *local* tensor and the DH transform as body placement (Pinocchio rotates it itself),
  and a payload on the last DH frame (the ``tool:`` of the Pinocchio backend).
"""

from __future__ import annotations

import numpy as np
import pytest

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec_text

pin = pytest.importorskip("pinocchio")

#: (a, alpha, d, offset, mass, com, [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]) per link, link frame i
LINKS = [(0.3, 0.4, 0.1, 0.3, 2.0, [0.05, -0.12, 0.04], [0.05, 0.04, 0.03, 0.006, -0.008, 0.005]),
         (0.25, -0.7, 0.05, -0.5, 1.2, [-0.1, 0.03, 0.02],
          [0.02, 0.035, 0.03, -0.004, 0.003, 0.006])]
TOOL = (0.6, [0.01, -0.02, 0.05], [0.004, 0.003, 0.005, 0.001, -0.0008, 0.0005])


def _tensor(i6: list[float]) -> np.ndarray:
    ixx, iyy, izz, ixy, iyz, ixz = i6
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def _rz(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rx(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def _tr(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def _dh_fixed(a: float, alpha: float, d: float, off: float) -> np.ndarray:
    """Standard DH at q = 0: Rz(offset) Tz(d) Tx(a) Rx(α) (Pérez Méndez 2022, eq. (2.2))."""
    return _rz(off) @ _tr(0, 0, d) @ _tr(a, 0, 0) @ _rx(alpha)


def _spec(links: list[tuple], backend: str, tool: bool = False) -> str:
    rows = []
    for k, (a, alpha, d, off, m, com, i6) in enumerate(links):
        rows.append(f"    - {{name: q{k + 1}, type: revolute, dh: {{a: {a}, alpha: {alpha}, "
                    f"d: {d}, offset: {off}}}, mass: {m}, com: {com}, inertia: {i6}}}")
    extra = (f"  tool: {{mass: {TOOL[0]}, com: {TOOL[1]}, inertia: {TOOL[2]}}}\n"
             if tool else "")
    return (f"name: tilted-links\nplant:\n  kind: serial_dh\n  backend: {backend}\n"
            "  gravity: [0, 0, -9.81]\n" + extra + "  joints:\n" + "\n".join(rows) + "\n")


def test_fixture_tensors_are_rigid_bodies() -> None:
    for i6 in [lk[6] for lk in LINKS] + [TOOL[2]]:
        lam = np.linalg.eigvalsh(_tensor(i6))
        assert lam.min() > 0 and 2 * lam.max() <= lam.sum()  # triangle inequality
        assert abs(i6[3]) + abs(i6[4]) + abs(i6[5]) > 0


@pytest.mark.parametrize("backend", ["sympy", "pinocchio"])
def test_one_tilted_link_matches_the_parallel_axis_closed_form(backend: str) -> None:
    a, alpha, d, off, m, com, i6 = LINKS[0]
    plant = derive_plant(load_spec_text(_spec(LINKS[:1], backend)), use_cache=False)
    assert (plant.chain is not None) == (backend == "pinocchio")
    T = _dh_fixed(a, alpha, d, off)
    R = T[:3, :3]
    c = T[:3, 3] + R @ np.array(com)
    I_joint = R @ _tensor(i6) @ R.T + m * (c @ c * np.eye(3) - np.outer(c, c))
    z = np.array([0.0, 0.0, 1.0])
    expected = z @ I_joint @ z
    wrong = z @ (R.T @ _tensor(i6) @ R + m * (c @ c * np.eye(3) - np.outer(c, c))) @ z
    assert abs(expected - wrong) > 1e-3 * expected  # the case tells R I Rᵀ from Rᵀ I R
    for q in (0.0, 0.7, -2.1):  # one joint about a fixed axis: M does not depend on q
        np.testing.assert_allclose(plant.M(np.array([q])), [[expected]], rtol=1e-12)


def _pinocchio_oracle(links: list[tuple], tool: bool):
    model = pin.Model()
    parent, placement = 0, pin.SE3.Identity()
    for k, (a, alpha, d, off, m, com, i6) in enumerate(links):
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"q{k + 1}")
        T = _dh_fixed(a, alpha, d, off)
        body = pin.SE3(T[:3, :3].copy(), T[:3, 3].copy())
        model.appendBodyToJoint(jid, pin.Inertia(m, np.array(com, float), _tensor(i6)), body)
        parent, placement = jid, body
    if tool:
        model.appendBodyToJoint(parent, pin.Inertia(TOOL[0], np.array(TOOL[1], float),
                                                    _tensor(TOOL[2])), placement)
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    return model, model.createData()


@pytest.mark.parametrize("tool", [False, True], ids=["links", "links-and-tool"])
def test_two_tilted_links_match_a_pinocchio_model_built_here(tool: bool) -> None:
    # the Pinocchio backend only: the sympy derivation of two such links takes ~7 s (the
    # one-link case above covers its rotation)
    plant = derive_plant(load_spec_text(_spec(LINKS, "pinocchio", tool)))
    assert plant.chain is not None
    model, data = _pinocchio_oracle(LINKS, tool)
    rng = np.random.default_rng(5)
    for q in rng.uniform(-np.pi, np.pi, (6, 2)):
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        np.testing.assert_allclose(plant.M(q), M, rtol=1e-11, atol=1e-13)
        np.testing.assert_allclose(plant.g(q), pin.computeGeneralizedGravity(model, data, q),
                                   rtol=1e-11, atol=1e-12)
