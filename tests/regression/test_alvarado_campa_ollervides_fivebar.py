"""Alvarado, Campa & Ollervides, sec. III-A and IV: the five-bar mechanism, eqs. (1), (4)-(7),
(11), (14).

Alvarado, Campa & Ollervides, "Modelado y Control de un Mecanismo Tipo Péndulo
Invertido Esférico" (Instituto Tecnológico de La Laguna). Plant:
``specs/spherical-pendulum.yaml`` (five-bar + spherical pendulum, eight
coordinates ρ = [q1, q2, β1, β2, x, y, δ, ε] tied by the constraints (4),
independent q = [q1, q2, δ, ε]).

Oracles, all numeric and independent of ctrlcheck:

* D = ∂γ/∂ρ of (4) differentiated by hand (checked here against central
  differences of γ).
* configurations satisfying (4), solved with ``scipy.optimize.fsolve`` from the
  home configuration (1);
* R(ρ) as printed below eq. (6), which is right (checked: D R = 0 with the
  hand D, and equal to −D_d⁻¹ D_i);
* the inertia matrices M(ρ) of sec. III-A and M_p of sec. III-B, as printed,
  assembled as the spec documents (the platform mass M counted once: the x/y
  block is m + M + m_p);
* the reduced C̄ q̇ from the reduced kinetic energy ½ q̇ᵀ M̄(q) q̇ by central
  differences of the oracle M̄ (Euler-Lagrange on numbers).

Misprints confirmed (Alvarado, Campa & Ollervides):

* eq. (5): entries D[0, 0] and D[1, 1] (∂γ1/∂q1 and ∂γ2/∂q2) are printed
  +L sin q1 and +L sin q2; differentiating (4) gives −L sin q1 and −L sin q2.
  The other 22 entries agree. With the printed D the stated identity
  Rᵀ Dᵀ = 0 fails: D_printed R = [[2 L sin q1, 0], [0, 2 L sin q2], 0, 0].
* eq. (6): R(ρ) agrees with the derived velocity map in all 12 entries.
* eq. (11): a = r Ka / (Ra [2I + L²(M + 5/2 m)]) is r Ka / (Ra M̄11) without the
  motor inertia J = r² Jm that eq. (10) adds (J = 11.76 kg m² here against
  M̄11 = 0.0101 kg m², so the printed a = 23.2 is about 1160 times the 0.0200 of
  (10)).
* eq. (14): the matrix equals R(ρ*) exactly; the left-hand side prints β̇1, β̇2
  where β̈1, β̈2 are meant.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import fsolve

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec

SPEC = Path(__file__).parents[2] / "specs" / "spherical-pendulum.yaml"

# Table I and sec. III-C of Alvarado, Campa & Ollervides
m, L, I, Mpl, mp, lp, g0 = 0.127, 0.127, 8.74e-5, 0.300, 0.127, 0.3048, 9.81
Jm, Ka, Ra, r = 0.0027, 0.00692, 1.94, 66.0

HOME6 = np.array([0.0, np.pi / 2, np.pi / 2, np.pi, L, L])  # eq. (1)
Q_POINTS = [(0.1, 1.4), (-0.2, 1.7), (0.3, 1.25), (-0.35, 1.9), (0.15, 1.6)]
s, c = np.sin, np.cos


# --- hand oracles


def gamma(rho6) -> np.ndarray:
    """Constraints (4)."""
    q1, q2, b1, b2, x, y = rho6
    return np.array([
        L * c(q1) + L * c(b1) - x,
        2 * L + L * c(q2) + L * c(b2) - x,
        L * s(q1) + L * s(b1) - y,
        L * s(q2) + L * s(b2) - y,
    ])


def D_hand(rho6) -> np.ndarray:
    """∂γ/∂ρ of (4), by hand (4 × 6)."""
    q1, q2, b1, b2, _x, _y = rho6
    return np.array([
        [-L * s(q1), 0, -L * s(b1), 0, -1, 0],
        [0, -L * s(q2), 0, -L * s(b2), -1, 0],
        [L * c(q1), 0, L * c(b1), 0, 0, -1],
        [0, L * c(q2), 0, L * c(b2), 0, -1],
    ])


def D_printed(rho6) -> np.ndarray:
    """Eq. (5) exactly as printed: L [6 × 4]ᵀ."""
    q1, q2, b1, b2, _x, _y = rho6
    return L * np.array([
        [s(q1), 0, c(q1), 0],
        [0, s(q2), 0, c(q2)],
        [-s(b1), 0, c(b1), 0],
        [0, -s(b2), 0, c(b2)],
        [-1 / L, -1 / L, 0, 0],
        [0, 0, -1 / L, -1 / L],
    ]).T


def R_printed(rho6) -> np.ndarray:
    """R(ρ) as printed below eq. (6) (6 × 2)."""
    q1, q2, b1, b2, _x, _y = rho6
    d = s(b1 - b2)
    return np.array([
        [1, 0],
        [0, 1],
        [-s(q1 - b2) / d, s(q2 - b2) / d],
        [-s(q1 - b1) / d, s(q2 - b1) / d],
        [L * s(q1 - b1) * s(b2) / d, -L * s(q2 - b2) * s(b1) / d],
        [-L * c(b2) * s(q1 - b1) / d, L * c(b1) * s(q2 - b2) / d],
    ])


R14_PRINTED = np.array([[1, 0], [0, 1], [0, 1], [-1, 0], [0, -L], [L, 0]])  # eq. (14)


def solve_fivebar(q1: float, q2: float) -> np.ndarray:
    """ρ (6) satisfying (4) for given (q1, q2), by fsolve from home (1), then Newton-polished."""
    q = np.array([q1, q2])

    def f(z):
        return gamma(np.r_[q, z])

    def jac(z):
        return D_hand(np.r_[q, z])[:, 2:]

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a non-converged fsolve must not pass silently
        z = fsolve(f, HOME6[2:], fprime=jac)
    for _ in range(2):
        z = z - np.linalg.solve(jac(z), f(z))
    rho = np.r_[q, z]
    assert np.abs(gamma(rho)).max() < 1e-14
    return rho


def M_fivebar_printed(rho6) -> np.ndarray:
    """M(ρ) of sec. III-A as printed (6 × 6)."""
    q1, q2, b1, b2, _x, _y = rho6
    M = np.zeros((6, 6))
    M[0, 0] = M[1, 1] = I + 5 / 4 * m * L**2
    M[2, 2] = M[3, 3] = I + 1 / 4 * m * L**2
    M[0, 2] = M[2, 0] = 0.5 * m * L**2 * c(q1 - b1)
    M[1, 3] = M[3, 1] = 0.5 * m * L**2 * c(q2 - b2)
    M[4, 4] = M[5, 5] = m + Mpl
    return M


def M_p_printed(delta, eps, platform) -> np.ndarray:
    """M_p of sec. III-B as printed, with M_p11 = M_p22 = platform + m_p (4 × 4)."""
    M = np.zeros((4, 4))
    M[0, 0] = M[1, 1] = platform + mp
    M[0, 2] = M[2, 0] = mp * lp * c(delta)
    M[1, 2] = M[2, 1] = -mp * lp * s(delta) * s(eps)
    M[1, 3] = M[3, 1] = mp * lp * c(delta) * c(eps)
    M[2, 2] = mp * lp**2
    M[3, 3] = mp * lp**2 * c(delta) ** 2
    return M


def M_full_oracle(rho8) -> np.ndarray:
    """8 × 8 inertia: five-bar (III-A) + pendulum (III-B) with the platform counted once."""
    M = np.zeros((8, 8))
    M[:6, :6] = M_fivebar_printed(rho8[:6])
    idx = [4, 5, 6, 7]  # x, y, delta, eps
    M[np.ix_(idx, idx)] += M_p_printed(rho8[6], rho8[7], platform=0.0)
    return M


def rho8_of(q4) -> np.ndarray:
    rho6 = solve_fivebar(q4[0], q4[1])
    return np.r_[rho6, q4[2], q4[3]]


def R8_oracle(rho8) -> np.ndarray:
    R = np.zeros((8, 4))
    R[:6, :2] = R_printed(rho8[:6])
    R[6:, 2:] = np.eye(2)
    return R


def Mbar_oracle(q4) -> np.ndarray:
    rho8 = rho8_of(q4)
    R = R8_oracle(rho8)
    return R.T @ M_full_oracle(rho8) @ R


def Cbar_qd_oracle(q4, qd4, h=1e-5) -> np.ndarray:
    """C̄ q̇ = Ṁ̄ q̇ − ½ ∂(q̇ᵀ M̄ q̇)/∂q, with ∂M̄/∂q_k by central differences of the oracle."""
    q4 = np.asarray(q4, float)
    dM = [(Mbar_oracle(q4 + h * e) - Mbar_oracle(q4 - h * e)) / (2 * h) for e in np.eye(4)]
    Mdot = sum(dM[k] * qd4[k] for k in range(4))
    return Mdot @ qd4 - 0.5 * np.array([qd4 @ dM[k] @ qd4 for k in range(4)])


def q4_points():
    rng = np.random.default_rng(0)
    for q1, q2 in Q_POINTS:
        yield np.array([q1, q2, *rng.uniform(-0.5, 0.5, 2)]), rng.uniform(-1.5, 1.5, 4)


# --- fixtures


@pytest.fixture(scope="module")
def plant():
    return derive_plant(load_spec(SPEC))


# --- the paper's formulas


def test_hand_D_is_the_jacobian_of_4():
    for q1, q2 in Q_POINTS:
        rho = solve_fivebar(q1, q2)
        h = 1e-6
        fd = np.column_stack([(gamma(rho + h * e) - gamma(rho - h * e)) / (2 * h)
                              for e in np.eye(6)])
        np.testing.assert_allclose(D_hand(rho), fd, atol=1e-9)


def test_home_1_satisfies_4():
    np.testing.assert_allclose(gamma(HOME6), 0.0, atol=1e-15)


# Entries of eq. (5) that agree with ∂γ/∂ρ: every one except (0, 0) and (1, 1).
D5_WRONG = [(0, 0), (1, 1)]
D5_RIGHT = [(i, j) for i in range(4) for j in range(6) if (i, j) not in D5_WRONG]


def test_printed_D_5_agreeing_entries():
    for q1, q2 in Q_POINTS:
        rho = solve_fivebar(q1, q2)
        Dp, Dh = D_printed(rho), D_hand(rho)
        for i, j in D5_RIGHT:
            assert Dp[i, j] == pytest.approx(Dh[i, j], rel=1e-14, abs=1e-16), (i, j)


def test_printed_D_5_sign_misprint():
    """Misprint, eq. (5): D[0,0] and D[1,1] printed +L sin q_i; correct −L sin q_i."""
    for q1, q2 in Q_POINTS:
        rho = solve_fivebar(q1, q2)
        Dp, Dh = D_printed(rho), D_hand(rho)
        assert Dp[0, 0] == pytest.approx(L * np.sin(q1), rel=1e-14)
        assert Dh[0, 0] == pytest.approx(-L * np.sin(q1), rel=1e-14)
        assert Dp[1, 1] == pytest.approx(L * np.sin(q2), rel=1e-14)
        assert Dh[1, 1] == pytest.approx(-L * np.sin(q2), rel=1e-14)
        assert Dp[0, 0] != pytest.approx(Dh[0, 0], rel=1e-3)
        assert Dp[1, 1] != pytest.approx(Dh[1, 1], rel=1e-3)


def test_printed_R_6_is_the_velocity_map():
    """Eq. (6) is right: D R = 0 with the hand D, and R = [I; −D_d⁻¹ D_i] entry by entry."""
    for q1, q2 in Q_POINTS:
        rho = solve_fivebar(q1, q2)
        Rp, Dh = R_printed(rho), D_hand(rho)
        np.testing.assert_allclose(Dh @ Rp, 0.0, atol=1e-15)
        R_ift = np.vstack([np.eye(2), -np.linalg.solve(Dh[:, 2:], Dh[:, :2])])
        np.testing.assert_allclose(Rp, R_ift, rtol=1e-12, atol=1e-15)


def test_printed_D_5_breaks_RT_DT_zero():
    """With the printed (5), the stated Rᵀ Dᵀ = 0 fails: D_printed R = diag-ish 2 L sin q."""
    for q1, q2 in Q_POINTS:
        rho = solve_fivebar(q1, q2)
        expected = np.zeros((4, 2))
        expected[0, 0], expected[1, 1] = 2 * L * np.sin(q1), 2 * L * np.sin(q2)
        np.testing.assert_allclose(D_printed(rho) @ R_printed(rho), expected, atol=1e-15)


def test_printed_14_equals_R_at_home():
    np.testing.assert_allclose(R_printed(HOME6), R14_PRINTED, atol=1e-15)


# --- the plant


def test_coordinates(plant):
    assert tuple(plant.all_coordinates) == ("q1", "q2", "beta1", "beta2", "x", "y", "delta", "eps")
    assert tuple(plant.coordinates) == ("q1", "q2", "delta", "eps")


def test_parameters_are_table_I(plant):
    expected = {"m": m, "L": L, "I": I, "Mpl": Mpl, "mp": mp, "lp": lp, "g0": g0}
    assert {k: plant.params[k] for k in expected} == pytest.approx(expected, rel=1e-15)


def test_solve_configuration_home_is_eq_1(plant):
    rho = plant.solve_configuration([0.0, np.pi / 2, 0.0, 0.0])
    np.testing.assert_allclose(rho, np.r_[HOME6, 0.0, 0.0], atol=1e-12)


def test_solve_configuration_matches_fsolve(plant):
    for q4, _ in q4_points():
        np.testing.assert_allclose(plant.solve_configuration(q4), rho8_of(q4),
                                   rtol=1e-10, atol=1e-12)


def test_constraint_jacobian_equals_hand_D(plant):
    for q4, _ in q4_points():
        rho8 = rho8_of(q4)
        expected = np.zeros((4, 8))
        expected[:, :6] = D_hand(rho8[:6])
        np.testing.assert_allclose(plant.constraint_jacobian(rho8), expected,
                                   rtol=1e-12, atol=1e-15)


def test_velocity_map_annihilated_by_D(plant):
    """Rᵀ Dᵀ = 0 ∈ R^{4×4} (sec. III-A) for the plant's own R and D."""
    for q4, _ in q4_points():
        rho8 = plant.solve_configuration(q4)
        R, D = plant.velocity_map(rho8), plant.constraint_jacobian(rho8)
        np.testing.assert_allclose(R.T @ D.T, 0.0, atol=1e-14)


def test_velocity_map_equals_printed_R_6(plant):
    """All 12 entries of the printed R (6) agree; δ, ε map to themselves."""
    for q4, _ in q4_points():
        rho8 = rho8_of(q4)
        np.testing.assert_allclose(plant.velocity_map(rho8), R8_oracle(rho8),
                                   rtol=1e-10, atol=1e-14)


def test_velocity_map_at_home_equals_printed_14(plant):
    R = plant.velocity_map(np.r_[HOME6, 0.0, 0.0])
    np.testing.assert_allclose(R[:6, :2], R14_PRINTED, atol=1e-14)
    np.testing.assert_allclose(R[:6, 2:], 0.0, atol=0)
    np.testing.assert_allclose(R[6:, 2:], np.eye(2), atol=0)


def test_M_full_equals_printed_blocks(plant):
    for q4, _ in q4_points():
        rho8 = rho8_of(q4)
        np.testing.assert_allclose(plant.M_full(rho8), M_full_oracle(rho8),
                                   rtol=1e-12, atol=1e-15)


def test_reduced_M_equals_oracle(plant):
    for q4, _ in q4_points():
        np.testing.assert_allclose(plant.M(q4), Mbar_oracle(q4), rtol=1e-10, atol=1e-14)


def test_reduced_M_symmetric_positive_definite(plant):
    for q4, _ in q4_points():
        M = plant.M(q4)
        np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-15)
        assert np.linalg.eigvalsh(M).min() > 0


def test_reduced_M_at_home_closed_form(plant):
    """M̄(ρ*) in closed form from R(ρ*) = (14) and the printed M, M_p.

    Five-bar block: 2I + L²(M + 5/2 m) as implied by (11), plus m_p L² because the
    pendulum rides on the platform (ẏ = L q̇1, ẋ = −L q̇2 at home). Couplings with
    the rod: M̄(q1, ε) = L m_p l_p, M̄(q2, δ) = −L m_p l_p; M̄(δ, δ) = M̄(ε, ε) = m_p l_p².
    """
    Mbar = plant.M([0.0, np.pi / 2, 0.0, 0.0])
    a11 = 2 * I + L**2 * (Mpl + 5 / 2 * m)
    expected = np.array([
        [a11 + mp * L**2, 0, 0, L * mp * lp],
        [0, a11 + mp * L**2, -L * mp * lp, 0],
        [0, -L * mp * lp, mp * lp**2, 0],
        [L * mp * lp, 0, 0, mp * lp**2],
    ])
    np.testing.assert_allclose(Mbar, expected, rtol=1e-12, atol=1e-15)


def test_eq_11_value_from_reduced_M(plant):
    """(11): the five-bar's own M̄11 at home is 2I + L²(M + 5/2 m) = 0.0101 kg m²."""
    Mbar11 = plant.M([0.0, np.pi / 2, 0.0, 0.0])[0, 0] - mp * L**2
    assert Mbar11 == pytest.approx(2 * I + L**2 * (Mpl + 5 / 2 * m), rel=1e-12)
    assert Mbar11 == pytest.approx(0.0101, abs=5e-5)


def test_with_actuators_adds_r2_Jm(plant):
    """Eq. (10): J + M̄ with J = diag(r² Jm) on the actuated q1, q2 only."""
    for q4, _ in q4_points():
        diff = plant.M(q4, with_actuators=True) - plant.M(q4)
        np.testing.assert_allclose(diff, np.diag([r**2 * Jm, r**2 * Jm, 0, 0]),
                                   rtol=1e-12, atol=1e-12)


def test_eq_11_omits_motor_inertia(plant):
    """Misprint/omission, eq. (11): a is r Ka / (Ra M̄11) without J = r² Jm of eq. (10).

    Printed a = 23.2 (no J); with J = 11.76 kg m², a = 0.0200: a ratio of about 1160.
    """
    k = r * Ka / Ra
    Mbar11 = plant.M([0.0, np.pi / 2, 0.0, 0.0], with_actuators=True)[0, 0] - mp * L**2
    a_printed = r * Ka / (Ra * (2 * I + L**2 * (Mpl + 5 / 2 * m)))
    a_eq10 = k / Mbar11
    assert a_printed == pytest.approx(23.2, rel=5e-3)
    assert a_eq10 == pytest.approx(0.0200, rel=5e-3)
    assert a_printed / a_eq10 == pytest.approx(1 + r**2 * Jm / (2 * I + L**2 * (Mpl + 2.5 * m)),
                                               rel=1e-10)
    assert 1150 < a_printed / a_eq10 < 1170


def test_input_matrix_is_motor_gain(plant):
    """τ_q = Rᵀ τ_ρ with τ_ρ = [K v, 0, ...], K = diag(r Ka / Ra) (eqs. (7), (9))."""
    k = r * Ka / Ra
    for q4, _ in q4_points():
        np.testing.assert_allclose(plant.input_matrix(q4),
                                   np.array([[k, 0], [0, k], [0, 0], [0, 0]]), rtol=1e-12)


def test_reduced_g_is_pendulum_gravity(plant):
    """ḡ = Rᵀ g; the five-bar is horizontal, so only g_p (sec. III-B) survives."""
    for q4, _ in q4_points():
        d, e = q4[2], q4[3]
        expected = -mp * g0 * lp * np.array([0, 0, s(d) * c(e), c(d) * s(e)])
        np.testing.assert_allclose(plant.g(q4), expected, rtol=1e-12, atol=1e-15)


def test_reduced_C_qdot_equals_euler_lagrange_oracle(plant):
    """C̄ q̇ of (7) equals the velocity terms of the reduced Euler-Lagrange equations."""
    for q4, qd4 in q4_points():
        np.testing.assert_allclose(plant.C(q4, qd4) @ qd4, Cbar_qd_oracle(q4, qd4),
                                   rtol=1e-6, atol=1e-8)


def test_reduced_Mdot_minus_2C_skew(plant):
    h = 1e-5
    for q4, qd4 in q4_points():
        Mdot = (Mbar_oracle(q4 + h * qd4) - Mbar_oracle(q4 - h * qd4)) / (2 * h)
        N = Mdot - 2 * plant.C(q4, qd4)
        np.testing.assert_allclose(N + N.T, 0.0, atol=1e-7)
