"""Pérez Méndez 2022, sec. 2.7.3: the 2-DOF anthropomorphic (planar) arm, eqs. (2.100)-(2.128).

Oracles are the closed forms printed in the thesis, after checking them by hand
against the Lagrangian (2.113)-(2.114):

* M(q) of (2.128) is right as printed (it is the Hessian of (2.113) in q̇).
* g(q) of (2.128) is right as printed (it is ∂U/∂q of (2.114)); the arm hangs
  down at q = 0.
* The velocity terms of the scalar equations (2.125)-(2.126) are right:
      (2.125): −2 h q̇1 q̇2 − h q̇2²,   (2.126): + h q̇1²,   h = m2 l1 lc2 sin q2.
* The C matrix printed in (2.128) is NOT: it is [[2 h q̇2, −h q̇2], [h q̇1, 0]],
  whose product with q̇ is [+2 h q̇1 q̇2 − h q̇2², h q̇1²]: the q̇1 q̇2 term has the
  wrong sign (printed +2h, correct −2h as in (2.125)). A correct C (Christoffel
  form) is [[−h q̇2, −h (q̇1 + q̇2)], [h q̇1, 0]]. The printed C also breaks the
  skew-symmetry of Ṁ − 2C (its diagonal is −6 h q̇2, not 0).

Other misprints met while checking (not load-bearing here): (2.116) writes the
potential's last bracket with "+ [l1 cos q1 + lc2 cos(q1+q2)]" where (2.114) has
"−"; (2.102) writes l1 where the COM velocity needs lc1, and (2.106) drops the
square on q̇1 (fixed again in (2.107)); (2.103) writes l2 where (2.109) uses lc2.

Numbers: Pelican arm (Kelly, Santibáñez & Loría, *Control of Robot Manipulators
in Joint Space*, Springer 2005, Table 5.1): l1 = l2 = 0.26, lc1 = 0.0983,
lc2 = 0.0229, m1 = 6.5225, m2 = 2.0458, I1 = 0.1213, I2 = 0.0116, g = 9.81.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec
from ctrlcheck.verify.model_checks import check_model

SPECS = Path(__file__).parents[2] / "specs"
GOOD = Path(__file__).parents[1] / "data" / "specs" / "good"

PELICAN = {
    "l1": 0.26, "l2": 0.26, "lc1": 0.0983, "lc2": 0.0229,
    "m1": 6.5225, "m2": 2.0458, "I1": 0.1213, "I2": 0.0116, "g": 9.81,
}
RTOL = 1e-10
ATOL = 1e-12


# --- closed forms


def M_2_128(q, p=PELICAN) -> np.ndarray:
    """Inertia matrix as printed in Pérez Méndez 2022, eq. (2.128)."""
    l1, lc1, lc2, m1, m2, I1, I2 = (p[k] for k in ("l1", "lc1", "lc2", "m1", "m2", "I1", "I2"))
    c2 = np.cos(q[1])
    m11 = m1 * lc1**2 + m2 * l1**2 + m2 * lc2**2 + 2 * m2 * l1 * lc2 * c2 + I1 + I2
    m12 = m2 * lc2**2 + m2 * l1 * lc2 * c2 + I2
    m22 = m2 * lc2**2 + I2
    return np.array([[m11, m12], [m12, m22]])


def g_2_128(q, p=PELICAN) -> np.ndarray:
    """Gravity vector as printed in Pérez Méndez 2022, eq. (2.128)."""
    l1, lc1, lc2, m1, m2, g = (p[k] for k in ("l1", "lc1", "lc2", "m1", "m2", "g"))
    return g * np.array(
        [
            lc1 * m1 * np.sin(q[0]) + m2 * l1 * np.sin(q[0]) + m2 * lc2 * np.sin(q[0] + q[1]),
            lc2 * m2 * np.sin(q[0] + q[1]),
        ]
    )


def velocity_terms_2_125_2_126(q, qd, p=PELICAN) -> np.ndarray:
    """The q̇-quadratic terms of the scalar equations (2.125) and (2.126)."""
    h = p["m2"] * p["l1"] * p["lc2"] * np.sin(q[1])
    return np.array([-2 * h * qd[0] * qd[1] - h * qd[1] ** 2, h * qd[0] ** 2])


def C_printed_2_128(q, qd, p=PELICAN) -> np.ndarray:
    """The C(q, q̇) matrix exactly as printed in (2.128) (misprinted)."""
    h = p["m2"] * p["l1"] * p["lc2"] * np.sin(q[1])
    return np.array([[2 * h * qd[1], -h * qd[1]], [h * qd[0], 0.0]])


def C_christoffel_closed_form(q, qd, p=PELICAN) -> np.ndarray:
    """Christoffel-symbol C of M (2.128), worked by hand: c_kj = Σ_i Γ_ijk q̇_i.

    Only ∂M11/∂q2 = −2h and ∂M12/∂q2 = −h are nonzero, which gives
    C = [[−h q̇2, −h (q̇1 + q̇2)], [h q̇1, 0]].
    """
    h = p["m2"] * p["l1"] * p["lc2"] * np.sin(q[1])
    return np.array([[-h * qd[1], -h * (qd[0] + qd[1])], [h * qd[0], 0.0]])


def Mdot_closed_form(q, qd, p=PELICAN) -> np.ndarray:
    h = p["m2"] * p["l1"] * p["lc2"] * np.sin(q[1])
    return np.array([[-2 * h * qd[1], -h * qd[1]], [-h * qd[1], 0.0]])


def _points(seed: int, n: int = 20):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield rng.uniform(-np.pi, np.pi, 2), rng.uniform(-3.0, 3.0, 2)


# --- fixtures


@pytest.fixture(scope="module")
def plant():
    return derive_plant(load_spec(SPECS / "planar-2dof-arm.yaml"))


@pytest.fixture(scope="module")
def printed_plant():
    return derive_plant(load_spec(SPECS / "planar-2dof-arm-printed.yaml"))


def _params(plant) -> dict[str, float]:
    # the specs call gravity g0 (g is free for the gravity vector)
    return {k: plant.params["g0" if k == "g" else k] for k in PELICAN}


# --- the closed forms themselves


def test_printed_M_and_g_follow_from_the_lagrangian():
    """Check (2.128) M and g against (2.113)-(2.114) by finite differences of K and U."""
    p = PELICAN

    def K(q, qd):  # (2.113)
        c2 = np.cos(q[1])
        return (
            0.5 * (p["m1"] * p["lc1"] ** 2 + p["I1"] + p["I2"] + p["m2"] * p["l1"] ** 2
                   + p["m2"] * p["lc2"] ** 2 + 2 * p["m2"] * p["l1"] * p["lc2"] * c2) * qd[0] ** 2
            + 0.5 * (p["I2"] + p["m2"] * p["lc2"] ** 2) * qd[1] ** 2
            + (p["m2"] * p["l1"] * p["lc2"] * c2 + p["m2"] * p["lc2"] ** 2 + p["I2"])
            * qd[0] * qd[1]
        )

    def U(q):  # (2.114)
        return p["m1"] * p["g"] * p["lc1"] * (1 - np.cos(q[0])) + p["m2"] * p["g"] * (
            (p["l1"] + p["lc2"]) - (p["l1"] * np.cos(q[0]) + p["lc2"] * np.cos(q[0] + q[1]))
        )

    for q, _qd in _points(0, 5):
        # K is exactly quadratic in q̇, so the Hessian by polarization is exact
        E = np.eye(2)
        M = np.array([[K(q, E[i] + E[j]) - K(q, E[i] - E[j]) for j in range(2)]
                      for i in range(2)]) / 2.0
        np.testing.assert_allclose(M, M_2_128(q), rtol=1e-12)
        h = 1e-6
        grad = np.array([(U(q + h * e) - U(q - h * e)) / (2 * h) for e in E])
        np.testing.assert_allclose(grad, g_2_128(q), rtol=1e-7, atol=1e-9)


def test_christoffel_closed_form_reproduces_2_125_2_126():
    for q, qd in _points(1):
        np.testing.assert_allclose(
            C_christoffel_closed_form(q, qd) @ qd, velocity_terms_2_125_2_126(q, qd),
            rtol=1e-13, atol=1e-15,
        )


def test_printed_C_of_2_128_does_not_reproduce_2_125():
    """Misprint, Pérez Méndez 2022, eq. (2.128): printed C q̇ has +2h q̇1 q̇2 in row 1;
    (2.125) has −2h.

    The difference is exactly [4 h q̇1 q̇2, 0]; row 2 (h q̇1²) is right.
    """
    for q, qd in _points(2):
        h = PELICAN["m2"] * PELICAN["l1"] * PELICAN["lc2"] * np.sin(q[1])
        diff = C_printed_2_128(q, qd) @ qd - velocity_terms_2_125_2_126(q, qd)
        np.testing.assert_allclose(diff, [4 * h * qd[0] * qd[1], 0.0], rtol=1e-12, atol=1e-15)
    q, qd = np.array([0.3, -1.2]), np.array([0.7, -0.4])
    assert not np.allclose(C_printed_2_128(q, qd) @ qd, velocity_terms_2_125_2_126(q, qd))


def test_printed_C_of_2_128_breaks_skew_symmetry():
    """Ṁ − 2 C_printed has diagonal (−6 h q̇2, 0) and is not skew; the Christoffel C is."""
    for q, qd in _points(3):
        h = PELICAN["m2"] * PELICAN["l1"] * PELICAN["lc2"] * np.sin(q[1])
        N = Mdot_closed_form(q, qd) - 2 * C_printed_2_128(q, qd)
        assert N[0, 0] == pytest.approx(-6 * h * qd[1], rel=1e-12, abs=1e-15)
        Ng = Mdot_closed_form(q, qd) - 2 * C_christoffel_closed_form(q, qd)
        np.testing.assert_allclose(Ng + Ng.T, 0.0, atol=1e-15)


# --- the serial_dh plant


def test_parameters_are_pelican(plant):
    assert _params(plant) == pytest.approx(PELICAN, rel=1e-15)


def test_coordinates(plant):
    assert tuple(plant.coordinates) == ("q1", "q2")


def test_M_equals_2_128(plant):
    for q, _ in _points(10):
        np.testing.assert_allclose(plant.M(q), M_2_128(q), rtol=RTOL, atol=ATOL)


def test_g_equals_2_128(plant):
    for q, _ in _points(11):
        np.testing.assert_allclose(plant.g(q), g_2_128(q), rtol=RTOL, atol=ATOL)


def test_hangs_down_at_zero(plant):
    """q = 0 is the stable (down) equilibrium: g(0) = 0 and ∂g/∂q(0) is PD."""
    np.testing.assert_allclose(plant.g([0.0, 0.0]), 0.0, atol=1e-14)
    h = 1e-6
    G = np.column_stack([(plant.g(h * e) - plant.g(-h * e)) / (2 * h) for e in np.eye(2)])
    assert np.linalg.eigvalsh(0.5 * (G + G.T)).min() > 0


def test_C_qdot_equals_velocity_terms_of_2_125_2_126(plant):
    for q, qd in _points(12):
        np.testing.assert_allclose(
            plant.C(q, qd) @ qd, velocity_terms_2_125_2_126(q, qd), rtol=RTOL, atol=ATOL
        )


def test_C_is_the_christoffel_matrix(plant):
    for q, qd in _points(13):
        np.testing.assert_allclose(plant.C(q, qd), C_christoffel_closed_form(q, qd),
                                   rtol=RTOL, atol=ATOL)


def test_C_differs_from_printed_C(plant):
    q, qd = np.array([0.3, -1.2]), np.array([0.7, -0.4])
    assert not np.allclose(plant.C(q, qd), C_printed_2_128(q, qd))


def test_check_model_passes_on_derived_model(plant):
    results = {r.check_id: r for r in check_model(plant)}
    for cid in ("model.M_symmetric", "model.M_positive_definite", "model.skew_symmetry"):
        assert results[cid].verdict == "pass", results[cid]


# Pelican friction, Kelly et al. (2005) Table 5.1: viscous b_i [N m s/rad], Coulomb f_ci [N m]
B_VISCOUS = np.array([2.288, 0.175])
F_COULOMB = np.array([7.17, 1.734])


def test_friction_is_pelican(plant):
    np.testing.assert_allclose(plant.friction["viscous"], B_VISCOUS, rtol=1e-15)
    np.testing.assert_allclose(plant.friction["coulomb"], F_COULOMB, rtol=1e-15)


def test_forward_dynamics_equals_2_125_2_126(plant):
    """q̈ from (2.125)-(2.126) solved for the accelerations, with B q̇ + F_c sign(q̇).

    Velocities are kept away from 0, where the static-friction term of (2.125) applies.
    """
    rng = np.random.default_rng(14)
    for q, qd in _points(14, 10):
        qd = np.where(np.abs(qd) < 0.1, 0.5, qd)
        tau = rng.uniform(-10, 10, 2)
        np.testing.assert_allclose(plant.input_matrix(q), np.eye(2), atol=0)
        rhs = (tau - velocity_terms_2_125_2_126(q, qd) - g_2_128(q)
               - B_VISCOUS * qd - F_COULOMB * np.sign(qd))
        np.testing.assert_allclose(plant.forward_dynamics(q, qd, tau),
                                   np.linalg.solve(M_2_128(q), rhs), rtol=1e-9, atol=1e-10)


# --- the printed matrices spec


def test_printed_spec_M_and_g_equal_closed_form(printed_plant):
    for q, _ in _points(20):
        np.testing.assert_allclose(printed_plant.M(q), M_2_128(q), rtol=RTOL, atol=ATOL)
        np.testing.assert_allclose(printed_plant.g(q), g_2_128(q), rtol=RTOL, atol=ATOL)


def test_printed_spec_C_is_the_printed_matrix(printed_plant):
    for q, qd in _points(21):
        np.testing.assert_allclose(printed_plant.C(q, qd), C_printed_2_128(q, qd),
                                   rtol=RTOL, atol=ATOL)


def test_printed_spec_fails_skew_symmetry(printed_plant):
    """check_model audits the printed (2.128): M symmetric passes, skew-symmetry FAILs."""
    results = {r.check_id: r for r in check_model(printed_plant)}
    assert results["model.M_symmetric"].verdict == "pass"
    assert results["model.M_positive_definite"].verdict == "pass"
    skew = results["model.skew_symmetry"]
    assert skew.verdict == "fail"
    assert skew.measured > 0
    assert skew.margin < 0
    assert results["model.coriolis_vector"].verdict == "fail"


# --- C transposed


@pytest.fixture(scope="module")
def transposed_plant():
    return derive_plant(load_spec(GOOD / "planar-2dof-arm-C-transposed.yaml"))


def test_transposed_C_is_the_transpose_of_christoffel(transposed_plant):
    for q, qd in _points(30):
        np.testing.assert_allclose(transposed_plant.C(q, qd), C_christoffel_closed_form(q, qd).T,
                                   rtol=RTOL, atol=ATOL)


def test_transposed_C_passes_skew_but_fails_coriolis_vector(transposed_plant):
    """Ṁ − 2Cᵀ = C − Cᵀ is skew whenever Ṁ = C + Cᵀ, so skew-symmetry cannot see a
    transposed C; the C q̇ vs Σ Γ q̇ q̇ comparison must."""
    for q, qd in _points(31):
        N = Mdot_closed_form(q, qd) - 2 * C_christoffel_closed_form(q, qd).T
        np.testing.assert_allclose(N + N.T, 0.0, atol=1e-15)
    results = {r.check_id: r for r in check_model(transposed_plant)}
    assert results["model.M_symmetric"].verdict == "pass"
    assert results["model.skew_symmetry"].verdict == "pass"
    assert results["model.coriolis_vector"].verdict == "fail"
    assert results["model.coriolis_vector"].measured > 0
