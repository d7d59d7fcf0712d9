"""Alvarado, Campa & Ollervides, sec. III-B and IV-B: the spherical pendulum on a moving platform.

Alvarado, Campa & Ollervides, model taken from Olfati-Saber (2001).
Plant: ``tests/data/specs/good/olfati-saber-pendulum.yaml``, the pendulum alone,
ρ_p = [x, y, δ, ε], inputs the platform forces F_x, F_y.

Oracles:

* M_p, C_p and g_p exactly as printed in sec. III-B, coded here;
* an independent kinematic derivation of M_p: the bob at
  p = (x + l_p sin δ, y + l_p cos δ sin ε, l_p cos δ cos ε) with its Jacobian
  written by hand, M_p = diag(M, M, 0, 0) + m_p Jᵀ J;
* the Christoffel matrix of the printed M_p, c_kj = Σ_i ½(∂M_kj/∂ρ_i +
  ∂M_ki/∂ρ_j − ∂M_ij/∂ρ_k) ρ̇_i, with ∂M/∂ρ by central differences;
* ∂U/∂ρ of U = m_p g l_p cos δ cos ε by central differences;
* the linear model (12) with b = −g m_p/M, c = g (M + m_p)/(M l_p), d = 1/M,
  e = −1/(M l_p).

Findings (checked by hand and by the oracles below):

* M_p and g_p are right as printed.
* C_p is right as printed, entry by entry: all sixteen entries equal the
  Christoffel matrix of M_p (so C_p ρ̇ is right too, and Ṁ_p − 2 C_p is skew).
* (12) is right as a whole, and so is the x-subsystem; the printed
  y-subsystem puts b and c in the ε̇ column (A[2,3], A[3,3]) instead of the ε
  column (A[2,1], A[3,1]). Misprint: printed rows [0 0 0 b], [0 0 0 c];
  correct [0 b 0 0], [0 c 0 0].
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec

SPEC = Path(__file__).parents[1] / "data" / "specs" / "good" / "olfati-saber-pendulum.yaml"

# Table I of Alvarado, Campa & Ollervides (M is the platform mass) and sec. III-B (g)
Mpl, mp, lp, g0 = 0.300, 0.127, 0.3048, 9.81
s, c = np.sin, np.cos
RTOL = 1e-10


# --- printed formulas


def M_p(rho) -> np.ndarray:
    _x, _y, d, e = rho
    return np.array([
        [Mpl + mp, 0, mp * lp * c(d), 0],
        [0, Mpl + mp, -mp * lp * s(d) * s(e), mp * lp * c(d) * c(e)],
        [mp * lp * c(d), -mp * lp * s(d) * s(e), mp * lp**2, 0],
        [0, mp * lp * c(d) * c(e), 0, mp * lp**2 * c(d) ** 2],
    ])


def C_p(rho, rhod) -> np.ndarray:
    _x, _y, d, e = rho
    _xd, _yd, dd, ed = rhod
    C = np.zeros((4, 4))
    C[0, 2] = -mp * lp * s(d) * dd
    C[1, 2] = -mp * lp * (s(d) * c(e) * ed + c(d) * s(e) * dd)
    C[1, 3] = -mp * lp * (s(d) * c(e) * dd + c(d) * s(e) * ed)
    C[2, 3] = mp * lp**2 * s(d) * c(d) * ed
    C[3, 2] = -mp * lp**2 * s(d) * c(d) * ed
    C[3, 3] = -mp * lp**2 * s(d) * c(d) * dd
    return C


def g_p(rho) -> np.ndarray:
    _x, _y, d, e = rho
    return -mp * g0 * lp * np.array([0.0, 0.0, s(d) * c(e), c(d) * s(e)])


# --- independent oracles


def M_kinematic(rho) -> np.ndarray:
    """diag(M, M, 0, 0) + m_p Jᵀ J, J = ∂p/∂ρ of the bob, by hand."""
    _x, _y, d, e = rho
    J = np.array([
        [1, 0, lp * c(d), 0],
        [0, 1, -lp * s(d) * s(e), lp * c(d) * c(e)],
        [0, 0, -lp * s(d) * c(e), -lp * c(d) * s(e)],
    ])
    return np.diag([Mpl, Mpl, 0, 0]) + mp * J.T @ J


def christoffel_fd(Mf, rho, rhod, h=1e-6) -> np.ndarray:
    rho = np.asarray(rho, float)
    dM = [(Mf(rho + h * k) - Mf(rho - h * k)) / (2 * h) for k in np.eye(4)]
    C = np.zeros((4, 4))
    for k in range(4):
        for j in range(4):
            C[k, j] = sum(0.5 * (dM[i][k, j] + dM[j][k, i] - dM[k][i, j]) * rhod[i]
                          for i in range(4))
    return C


def grad_U_fd(rho, h=1e-6) -> np.ndarray:
    def U(r):
        return mp * g0 * lp * c(r[2]) * c(r[3])

    rho = np.asarray(rho, float)
    return np.array([(U(rho + h * k) - U(rho - h * k)) / (2 * h) for k in np.eye(4)])


def points(seed: int, n: int = 20):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        rho = np.r_[rng.uniform(-0.5, 0.5, 2), rng.uniform(-1.2, 1.2, 2)]
        yield rho, rng.uniform(-2.0, 2.0, 4)


# --- the printed formulas themselves


def test_printed_M_p_matches_kinematics():
    for rho, _ in points(0):
        np.testing.assert_allclose(M_p(rho), M_kinematic(rho), rtol=1e-14, atol=1e-16)


def test_printed_g_p_is_gradient_of_potential():
    for rho, _ in points(1):
        np.testing.assert_allclose(g_p(rho), grad_U_fd(rho), rtol=1e-7, atol=1e-10)


def test_printed_C_p_is_christoffel_entrywise():
    """All 16 entries of the printed C_p equal the Christoffel matrix of M_p."""
    for rho, rhod in points(2):
        np.testing.assert_allclose(C_p(rho, rhod), christoffel_fd(M_p, rho, rhod),
                                   rtol=1e-7, atol=1e-9)


def test_printed_C_p_times_rhod_is_christoffel():
    for rho, rhod in points(3):
        np.testing.assert_allclose(C_p(rho, rhod) @ rhod,
                                   christoffel_fd(M_p, rho, rhod) @ rhod, rtol=1e-7, atol=1e-9)


def test_printed_C_p_skew_property():
    """Ṁ_p − 2 C_p is skew (Ṁ_p by central differences along ρ̇)."""
    h = 1e-6
    for rho, rhod in points(4):
        Mdot = (M_p(rho + h * rhod) - M_p(rho - h * rhod)) / (2 * h)
        N = Mdot - 2 * C_p(rho, rhod)
        np.testing.assert_allclose(N + N.T, 0.0, atol=1e-9)


# --- the plant


@pytest.fixture(scope="module")
def plant():
    return derive_plant(load_spec(SPEC))


def test_coordinates(plant):
    assert tuple(plant.coordinates) == ("x", "y", "delta", "eps")


def test_parameters_are_table_I(plant):
    expected = {"M": Mpl, "mp": mp, "lp": lp, "g0": g0}  # the spec's M is the platform mass
    assert {k: plant.params[k] for k in expected} == pytest.approx(expected, rel=1e-15)


def test_M_equals_printed_M_p(plant):
    for rho, _ in points(10):
        np.testing.assert_allclose(plant.M(rho), M_p(rho), rtol=RTOL, atol=1e-15)


def test_g_equals_printed_g_p(plant):
    for rho, _ in points(11):
        np.testing.assert_allclose(plant.g(rho), g_p(rho), rtol=RTOL, atol=1e-15)


def test_C_equals_printed_C_p_entrywise(plant):
    for rho, rhod in points(12):
        np.testing.assert_allclose(plant.C(rho, rhod), C_p(rho, rhod), rtol=RTOL, atol=1e-15)


def test_C_rhod_equals_printed_C_p_rhod(plant):
    for rho, rhod in points(13):
        np.testing.assert_allclose(plant.C(rho, rhod) @ rhod, C_p(rho, rhod) @ rhod,
                                   rtol=RTOL, atol=1e-15)


def test_input_matrix_is_platform_force(plant):
    """τ_p = [F_x, F_y, 0, 0] (sec. III-B)."""
    for rho, _ in points(14, 3):
        np.testing.assert_allclose(plant.input_matrix(rho),
                                   [[1, 0], [0, 1], [0, 0], [0, 0]], atol=0)


# --- eq. (12)

b = -g0 * mp / Mpl
cc = g0 * (Mpl + mp) / (Mpl * lp)
d_ = 1 / Mpl
e_ = -1 / (Mpl * lp)

# state r = [x, y, δ, ε, ẋ, ẏ, δ̇, ε̇], eq. (12)
A12 = np.block([
    [np.zeros((4, 4)), np.eye(4)],
    [np.block([[np.zeros((2, 2)), b * np.eye(2)], [np.zeros((2, 2)), cc * np.eye(2)]]),
     np.zeros((4, 4))],
])
B12 = np.vstack([np.zeros((4, 2)), d_ * np.eye(2), e_ * np.eye(2)])

# decoupled subsystems as printed below (12), states [x, δ, ẋ, δ̇] and [y, ε, ẏ, ε̇]
A_X_PRINTED = np.array([[0, 0, 1, 0], [0, 0, 0, 1], [0, b, 0, 0], [0, cc, 0, 0]])
A_Y_PRINTED = np.array([[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, b], [0, 0, 0, cc]])
B_SUB = np.array([0, 0, d_, e_])


def _numeric_linearization(plant, h=1e-6):
    x0 = np.zeros(8)
    u0 = np.zeros(2)

    def f(x, u):
        return np.r_[x[4:], plant.forward_dynamics(x[:4], x[4:], u)]

    A = np.column_stack([(f(x0 + h * k, u0) - f(x0 - h * k, u0)) / (2 * h) for k in np.eye(8)])
    B = np.column_stack([(f(x0, u0 + h * k) - f(x0, u0 - h * k)) / (2 * h) for k in np.eye(2)])
    return A, B


def test_linearization_equals_12(plant):
    A, B = _numeric_linearization(plant)
    np.testing.assert_allclose(A, A12, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(B, B12, rtol=1e-6, atol=1e-6)


def test_printed_x_subsystem_is_right(plant):
    A, B = _numeric_linearization(plant)
    ix = [0, 2, 4, 6]
    np.testing.assert_allclose(A[np.ix_(ix, ix)], A_X_PRINTED, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(B[ix, 0], B_SUB, rtol=1e-6, atol=1e-6)


def test_printed_y_subsystem_misprint(plant):
    """Misprint below (12): y-subsystem A has b, c in the ε̇ column; they belong in the ε column."""
    A, B = _numeric_linearization(plant)
    iy = [1, 3, 5, 7]
    Ay = A[np.ix_(iy, iy)]
    # agreeing entries: the first two rows and the ẏ column
    np.testing.assert_allclose(Ay[:2], A_Y_PRINTED[:2], atol=1e-6)
    np.testing.assert_allclose(Ay[:, 2], A_Y_PRINTED[:, 2], atol=1e-6)
    np.testing.assert_allclose(B[iy, 1], B_SUB, rtol=1e-6, atol=1e-6)
    # disagreeing entries
    assert Ay[2, 1] == pytest.approx(b, rel=1e-6) and A_Y_PRINTED[2, 1] == 0
    assert Ay[3, 1] == pytest.approx(cc, rel=1e-6) and A_Y_PRINTED[3, 1] == 0
    assert abs(Ay[2, 3]) < 1e-6 and A_Y_PRINTED[2, 3] == b
    assert abs(Ay[3, 3]) < 1e-6 and A_Y_PRINTED[3, 3] == cc
