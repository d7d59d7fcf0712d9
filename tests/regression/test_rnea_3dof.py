"""Independent oracle for the serial_dh derivation: recursive Newton-Euler on numbers.

Fixture: ``tests/data/specs/good/anthropomorphic-3dof-test.yaml``, a 3-DOF
anthropomorphic arm in the layout of Pérez Méndez 2022, ch. 4 (base about the vertical
z0 with alpha = pi/2, shoulder, elbow, 0.45 m links) with invented inertial data:
full inertia tensors with nonzero products of inertia, off-axis centres of mass,
a joint offset and a nonzero d on the elbow.

The oracle below is the textbook recursive Newton-Euler algorithm (Luh, Walker &
Paul 1980; Siciliano et al., *Robotics: Modelling, Planning and Control*, 2009,
sec. 7.5), written in base-frame vectors on plain floats. It never forms a
Lagrangian, so it shares nothing with a symbolic Euler-Lagrange derivation except
the DH table, which it reads from the YAML with ``yaml.safe_load`` (not through
ctrlcheck). From it:

* M(q) column j = RNEA(q, 0, e_j) with gravity off,
* g(q) = RNEA(q, 0, 0) with gravity on,
* C(q, q̇) q̇ = RNEA(q, q̇, 0) with gravity off.

The oracle itself is validated in ``test_oracle_reproduces_perez_mendez_2022_2dof`` against
the closed form of Pérez Méndez 2022, eqs. (2.125)-(2.128) (M, g and the velocity terms of
(2.125)-(2.126), which are right as printed; the printed C matrix of (2.128) is not,
see test_perez_mendez_2022_planar_arm.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec

#: deriving the module's plant takes about 2 s of CPU: the module is left out of make test-fast
pytestmark = pytest.mark.slow

SPEC = Path(__file__).parents[1] / "data" / "specs" / "good" / "anthropomorphic-3dof-test.yaml"
RTOL = 1e-9
N_POINTS = 20


# --- oracle


def _dh(theta: float, d: float, a: float, alpha: float) -> np.ndarray:
    """Standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha) (Pérez Méndez 2022, eq. (2.2))."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def _tensor(v: list[float]) -> np.ndarray:
    """[Ixx, Iyy, Izz, Ixy, Iyz, Ixz] -> symmetric 3x3 tensor (entries, not negated)."""
    ixx, iyy, izz, ixy, iyz, ixz = v
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]], dtype=float)


def rnea(links: list[dict], gravity: np.ndarray, q, qd, qdd) -> np.ndarray:
    """Joint torques of a revolute serial chain by recursive Newton-Euler.

    Forward pass: angular velocity/acceleration of every link and linear
    acceleration of every frame origin and centre of mass, in base coordinates;
    gravity enters as a base acceleration of -gravity. Backward pass: force and
    moment (about the proximal joint origin o_{i-1}) transmitted to each link,
    projected on the joint axis z_{i-1}.
    """
    T = np.eye(4)
    w = np.zeros(3)
    dw = np.zeros(3)
    a_o = -np.asarray(gravity, dtype=float)
    rec = []
    for i, link in enumerate(links):
        z_prev, o_prev = T[:3, 2].copy(), T[:3, 3].copy()
        T = T @ _dh(q[i] + link["offset"], link["d"], link["a"], link["alpha"])
        R, o_i = T[:3, :3], T[:3, 3].copy()
        dw = dw + z_prev * qdd[i] + np.cross(w, z_prev * qd[i])
        w = w + z_prev * qd[i]
        p = o_i - o_prev
        a_o = a_o + np.cross(dw, p) + np.cross(w, np.cross(w, p))
        r = R @ link["com"]
        a_c = a_o + np.cross(dw, r) + np.cross(w, np.cross(w, r))
        I_w = R @ link["inertia"] @ R.T
        f = link["mass"] * a_c
        n = I_w @ dw + np.cross(w, I_w @ w)
        rec.append((z_prev, o_prev, o_i, o_i + r, f, n))
    tau = np.zeros(len(links))
    F = np.zeros(3)
    N = np.zeros(3)  # moment transmitted from link i+1, about o_i
    for i in reversed(range(len(links))):
        z_prev, o_prev, o_i, c_i, f, n = rec[i]
        N = n + np.cross(c_i - o_prev, f) + N + np.cross(o_i - o_prev, F)
        F = f + F
        tau[i] = N @ z_prev
    return tau


def rnea_M(links, q) -> np.ndarray:
    n = len(links)
    zero = np.zeros(n)
    return np.column_stack(
        [rnea(links, np.zeros(3), q, zero, e) for e in np.eye(n)]
    )


def rnea_g(links, gravity, q) -> np.ndarray:
    zero = np.zeros(len(links))
    return rnea(links, gravity, q, zero, zero)


def rnea_Cqd(links, q, qd) -> np.ndarray:
    return rnea(links, np.zeros(3), q, qd, np.zeros(len(links)))


def _number(v) -> float:
    if isinstance(v, int | float):
        return float(v)
    if v == "pi/2":
        return np.pi / 2
    raise AssertionError(f"fixture values must be plain numbers or 'pi/2', found {v!r}")


def _links_from_yaml(path: Path) -> tuple[list[dict], np.ndarray]:
    doc = yaml.safe_load(path.read_text())
    links = []
    for j in doc["plant"]["joints"]:
        assert j["type"] == "revolute"
        links.append(
            {
                "a": _number(j["dh"].get("a", 0)),
                "alpha": _number(j["dh"].get("alpha", 0)),
                "d": _number(j["dh"].get("d", 0)),
                "offset": _number(j["dh"].get("offset", 0)),
                "mass": _number(j["mass"]),
                "com": np.array([_number(c) for c in j["com"]]),
                "inertia": _tensor([_number(c) for c in j["inertia"]]),
            }
        )
    gravity = np.array([_number(c) for c in doc["plant"]["gravity"]])
    return links, gravity


# --- fixtures


@pytest.fixture(scope="module")
def oracle() -> tuple[list[dict], np.ndarray]:
    return _links_from_yaml(SPEC)


@pytest.fixture(scope="module")
def plant():
    return derive_plant(load_spec(SPEC))


def _points(seed: int, n: int = N_POINTS):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield rng.uniform(-np.pi, np.pi, 3), rng.uniform(-2.0, 2.0, 3)


# --- oracle self-check


def test_oracle_reproduces_perez_mendez_2022_2dof():
    """RNEA on a planar 2-link DH table equals Pérez Méndez 2022, eqs. (2.125)-(2.128).

    Pelican numbers (l1 = l2 = 0.26, lc1 = 0.0983, lc2 = 0.0229, m1 = 6.5225,
    m2 = 2.0458, I1 = 0.1213, I2 = 0.0116); frames at the distal joints, so the
    COM of link i sits at (lc_i - l_i, 0, 0) in frame i; gravity along +x0 makes
    the arm hang down at q = 0 as in (2.114).
    """
    l1 = l2 = 0.26
    lc1, lc2, m1, m2, I1, I2, g = 0.0983, 0.0229, 6.5225, 2.0458, 0.1213, 0.0116, 9.81
    links = [
        {"a": l1, "alpha": 0.0, "d": 0.0, "offset": 0.0, "mass": m1,
         "com": np.array([lc1 - l1, 0, 0]), "inertia": np.diag([0.3, 0.2, I1])},
        {"a": l2, "alpha": 0.0, "d": 0.0, "offset": 0.0, "mass": m2,
         "com": np.array([lc2 - l2, 0, 0]), "inertia": np.diag([0.05, 0.7, I2])},
    ]
    gravity = np.array([g, 0.0, 0.0])
    rng = np.random.default_rng(3)
    for _ in range(10):
        q, qd, qdd = rng.uniform(-3, 3, (3, 2))
        c2, h = np.cos(q[1]), m2 * l1 * lc2 * np.sin(q[1])
        M = np.array(
            [
                [m1 * lc1**2 + m2 * l1**2 + m2 * lc2**2 + 2 * m2 * l1 * lc2 * c2 + I1 + I2,
                 m2 * lc2**2 + m2 * l1 * lc2 * c2 + I2],
                [m2 * lc2**2 + m2 * l1 * lc2 * c2 + I2, m2 * lc2**2 + I2],
            ]
        )
        gv = g * np.array(
            [(lc1 * m1 + m2 * l1) * np.sin(q[0]) + m2 * lc2 * np.sin(q[0] + q[1]),
             lc2 * m2 * np.sin(q[0] + q[1])]
        )
        vel = np.array([-2 * h * qd[0] * qd[1] - h * qd[1] ** 2, h * qd[0] ** 2])
        np.testing.assert_allclose(rnea(links, gravity, q, qd, qdd), M @ qdd + vel + gv,
                                   rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(rnea_M(links, q), M, rtol=1e-12, atol=1e-14)


def test_fixture_inertia_tensors_are_physical(oracle):
    """Every tensor is PD and its principal moments satisfy the triangle inequality."""
    links, _ = oracle
    for link in links:
        I = link["inertia"]
        offdiag = I[np.triu_indices(3, 1)]
        assert np.all(offdiag != 0.0), "fixture must exercise every product of inertia"
        e = np.linalg.eigvalsh(I)
        assert e[0] > 0
        assert e[0] + e[1] >= e[2]


# --- plant vs oracle


def test_coordinates(plant):
    assert tuple(plant.coordinates) == ("q1", "q2", "q3")


def test_M_equals_rnea(plant, oracle):
    links, _ = oracle
    for q, _qd in _points(10):
        np.testing.assert_allclose(plant.M(q), rnea_M(links, q), rtol=RTOL, atol=1e-12)


def test_g_equals_rnea(plant, oracle):
    links, gravity = oracle
    for q, _qd in _points(11):
        np.testing.assert_allclose(plant.g(q), rnea_g(links, gravity, q), rtol=RTOL, atol=1e-10)


def test_C_qdot_equals_rnea(plant, oracle):
    links, _ = oracle
    for q, qd in _points(12):
        np.testing.assert_allclose(
            plant.C(q, qd) @ qd, rnea_Cqd(links, q, qd), rtol=RTOL, atol=1e-10
        )


def test_gravity_vanishes_for_the_base_joint(plant):
    """The base axis is vertical, so gravity does no work on q1: g1(q) = 0 (closed form)."""
    for q, _qd in _points(13):
        assert abs(plant.g(q)[0]) < 1e-12


def test_forward_dynamics_equals_rnea(plant, oracle):
    """q̈ = M⁻¹ (τ - C q̇ - g) with torque inputs (identity input map), from the oracle."""
    links, gravity = oracle
    rng = np.random.default_rng(14)
    for q, qd in _points(14, 10):
        u = rng.uniform(-5, 5, 3)
        np.testing.assert_allclose(plant.input_matrix(q), np.eye(3), atol=0)
        expected = np.linalg.solve(rnea_M(links, q), u - rnea(links, gravity, q, qd, np.zeros(3)))
        np.testing.assert_allclose(plant.forward_dynamics(q, qd, u), expected,
                                   rtol=1e-8, atol=1e-9)


def test_M_symmetric_positive_definite(plant):
    for q, _qd in _points(15):
        M = plant.M(q)
        np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-14)
        assert np.linalg.eigvalsh(M).min() > 0


def test_Mdot_minus_2C_skew_symmetric(plant):
    """Ṁ - 2C is skew for the Christoffel C (e.g. Kelly et al. 2005, Property 4.2).

    Ṁ(q, q̇) = d/dt M(q + t q̇) at t = 0, by central differences of plant.M,
    hence the loose tolerance.
    """
    h = 1e-6
    for q, qd in _points(16):
        Mdot = (plant.M(q + h * qd) - plant.M(q - h * qd)) / (2 * h)
        N = Mdot - 2 * plant.C(q, qd)
        np.testing.assert_allclose(N + N.T, np.zeros((3, 3)), atol=1e-6)


def test_Mdot_equals_C_plus_C_transpose(plant):
    """Ṁ = C + Cᵀ (Christoffel form), again with Ṁ by central differences."""
    h = 1e-6
    for q, qd in _points(17):
        Mdot = (plant.M(q + h * qd) - plant.M(q - h * qd)) / (2 * h)
        C = plant.C(q, qd)
        np.testing.assert_allclose(C + C.T, Mdot, atol=1e-6)
