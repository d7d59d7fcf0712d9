"""The numpy re-checks refuse a margin of the wrong sign (`ctrlcheck.verify.lyapunov.recheck`).

A re-check certifies only when the largest eigenvalue of the LMI is *below* −τ_n·s
(module docstring). Each case here has an LMI whose largest eigenvalue is known in
closed form and lies in the band [0, τ_n·s]: zero or slightly positive, so no P can
certify it, yet within the tolerance. A re-check that accepted ``λmax <= +tol`` (the
sign flipped) would certify them.

Oracles, all closed forms computed here:

* A = [[−a, 1], [−1, −a]] has eigenvalues −a ± i, so its best quadratic decay rate is
  exactly a (for any P); with P = I, AᵀP + PA + 2σP = 2(σ − a)·I entrywise exactly
  (every number below is a power of two or a sum of two of them);
* A_d = r·[[0, 1], [−1, 0]] has spectral radius r; with P = I,
  A_dᵀPA_d − (1 − ε)P = (r² − 1 + ε)·I;
* ẋ = 0.5x + u, u = −x (|u| = |x| <= 1 < u₀ = 3 on the ellipsoid x² <= 1, so no
  saturation): ẋ = −0.5x, V = x², V̇ = −2·0.5·V, the decay rate is exactly 0.5; with
  G = T = P = 1 the sector LMI is diag(2σ − 1, −2).

numpy's eigvalsh recomputes each largest eigenvalue to confirm the closed form.
"""

from __future__ import annotations

import numpy as np
import pytest

from ctrlcheck.verify import lyapunov as L

TINY = 2.0**-46  # far below τ_2 = 100·4·ε ≈ 8.9e-14 (relative), far above ε·|entries|


def _tol_band(n: int, scale: float) -> float:
    """τ_n·s of the module docstring: 100·(n + 2)·ε times the rounding scale s."""
    return 100 * (n + 2) * float(np.finfo(float).eps) * scale


def _rotation_decay(a: float) -> np.ndarray:
    return np.array([[-a, 1.0], [-1.0, -a]])


@pytest.mark.parametrize(("a", "sigma"), [(0.5, 0.5 + TINY), (0.5, 0.5), (0.0, 0.0),
                                          (-TINY, 0.0)],
                         ids=["rate-above-the-true-one", "rate-equal", "marginal",
                              "slightly-unstable"])
def test_decay_recheck_refuses_a_rate_it_cannot_have(a: float, sigma: float) -> None:
    A, P = _rotation_decay(a), np.eye(2)
    lmi = A.T @ P + P @ A + 2 * sigma * P
    np.testing.assert_array_equal(lmi, 2 * (sigma - a) * np.eye(2))  # exact in floats
    lam = float(np.linalg.eigvalsh(lmi).max())
    assert lam == 2 * (sigma - a) >= 0  # so no P certifies: the true rate is a <= σ
    scale = 2 * (np.linalg.norm(A) + abs(sigma)) * np.linalg.norm(P)
    assert lam <= _tol_band(2, scale)  # inside the tolerance band: the sign decides
    r = L.recheck_decay(A, P, sigma)
    assert r["ok"] is False
    assert r["lmi_max_eig_relative"] >= 0


def test_decay_recheck_accepts_a_rate_below_the_true_one() -> None:
    """The positive control: σ = 0.4 < a = 0.5 gives AᵀP + PA + 2σP = −0.2·I."""
    A, P = _rotation_decay(0.5), np.eye(2)
    assert float(np.linalg.eigvalsh(A.T @ P + P @ A + 0.8 * P).max()) == pytest.approx(-0.2)
    assert L.recheck_decay(A, P, 0.4)["ok"] is True
    # and the same P for a family of two loops: the worse one decides
    assert L.recheck_decay([A, _rotation_decay(0.5 - TINY)], P, 0.5 - TINY)["ok"] is False


@pytest.mark.parametrize(("r", "eps"), [(1.0, 2.0**-44), (1.0, 0.0), (1.0 + 2.0**-50, 0.0)],
                         ids=["claimed-contraction", "marginal", "slightly-unstable"])
def test_discrete_recheck_refuses_a_rotation(r: float, eps: float) -> None:
    Ad, P = r * np.array([[0.0, 1.0], [-1.0, 0.0]]), np.eye(2)
    assert float(np.abs(np.linalg.eigvals(Ad)).max()) == pytest.approx(r, rel=1e-15)
    lmi = Ad.T @ P @ Ad - (1 - eps) * P
    lam = float(np.linalg.eigvalsh(lmi).max())
    assert lam == pytest.approx(r**2 - 1 + eps, abs=1e-30)
    assert lam >= 0
    scale = 2 * (np.linalg.norm(Ad) ** 2 + abs(1 - eps)) * np.linalg.norm(P)
    assert lam <= _tol_band(2, scale)
    out = L.recheck_discrete(Ad, P, eps)
    assert out["ok"] is False
    assert out["lmi_max_eig_relative"] >= 0


def test_discrete_recheck_accepts_a_contraction() -> None:
    Ad = 0.9 * np.array([[0.0, 1.0], [-1.0, 0.0]])
    assert L.recheck_discrete(Ad, np.eye(2), 0.01)["ok"] is True  # 0.81 − 0.99 < 0


def _scalar_sector(sigma: float) -> dict[str, object]:
    one = np.array([[1.0]])
    return L.recheck_ellipsoid(np.array([[0.5]]), one, one, np.array([3.0]), one, one,
                               np.array([1.0]), sigma, one, 1.0)


@pytest.mark.parametrize("sigma", [0.5 + TINY, 0.5], ids=["rate-above", "rate-equal"])
def test_saturated_recheck_refuses_a_rate_above_the_true_one(sigma: float) -> None:
    # M = [[2(A − BK)P + 2σP, −PB + GᵀT], [−BᵀP + TG, −2T]] with A − BK = −0.5, P = G = T = 1
    M = np.array([[2 * (0.5 - 1.0) + 2 * sigma, -1.0 + 1.0], [-1.0 + 1.0, -2.0]])
    lam = float(np.linalg.eigvalsh(M).max())
    assert lam == 2 * sigma - 1 >= 0
    # the scale of the module: 2(‖A_cl‖ + |σ|)‖P‖ + 2‖B‖‖P‖ + 2‖G‖‖T‖ + 2‖T‖
    assert lam <= _tol_band(2, 2 * (0.5 + sigma) + 6)
    out = _scalar_sector(sigma)
    assert out["ok"] is False
    assert out["sector_lmi_max_eig_scaled"] == lam


def test_saturated_recheck_accepts_a_rate_below_the_true_one() -> None:
    out = _scalar_sector(0.4)
    assert out["ok"] is True
    assert out["inclusion_ratio"] == [pytest.approx(4 / 9)]  # (F − G)² P⁻¹ / u₀², F = −K
