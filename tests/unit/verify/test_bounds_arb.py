"""The guaranteed ends of `ctrlcheck.verify.bounds` are proved in arb (outward rounding).

Oracle: the pendulum of Pérez Méndez 2022, §2.7.1, whose M = m lc² + I_r is constant and
whose ∂g/∂q = m g lc cos q, so λmax{M} = M and k_g = m g lc exactly; the exact values of
the float parameters are computed with `fractions.Fraction` (no rounding at all).
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec
from ctrlcheck.verify.bounds import certified_bounds

SPEC = Path(__file__).resolve().parents[3] / "specs" / "pendulum-1dof.yaml"


def test_guaranteed_ends_contain_exact_values_and_name_arb() -> None:
    plant = derive_plant(load_spec(SPEC))
    b = certified_bounds(plant, names=["lambda_max_M", "lambda_min_M", "k_g"])
    m, lc, ir, g0 = (Fraction(v) for v in (1.2, 0.2, 0.012, 9.81))
    M = m * lc * lc + ir
    kg = m * g0 * lc
    assert Fraction(b["lambda_max_M"].upper) >= M  # guaranteed upper end
    assert Fraction(b["lambda_min_M"].lower) <= M  # guaranteed lower end
    assert Fraction(b["k_g"].upper) >= kg
    assert Fraction(b["lambda_max_M"].upper) <= M * (1 + Fraction(1, 10**9))
    for k in ("lambda_max_M", "lambda_min_M", "k_g"):
        assert "arb" in b[k].details()["arithmetic"]


def test_kc1_of_the_arm_is_proved_in_rounded_intervals_and_contains_the_closed_form() -> None:
    """k_C1 of the Pelican = m2 l1 lc2 · max_θ ‖[[sin θ, −cos θ], [−cos θ, −cos θ]]‖₂.

    (The Christoffel matrices written by hand, see tests/unit/verify/test_bounds.py.)
    The maximum over θ in mpmath at 40 digits: |λ|max of [[a, c], [c, d]] is
    |a + d|/2 + √(((a − d)/2)² + c²).
    """
    import mpmath

    plant = derive_plant(load_spec(SPEC.parent / "planar-2dof-arm.yaml"))
    b = certified_bounds(plant, names=["k_C1"])["k_C1"]
    assert "outward-rounded" in b.details()["arithmetic"]
    with mpmath.workdps(40):
        def norm(t):
            a, d, c = mpmath.sin(t), -mpmath.cos(t), -mpmath.cos(t)
            return abs(a + d) / 2 + mpmath.sqrt(((a - d) / 2) ** 2 + c * c)

        grid = [mpmath.pi * k / 2000 for k in range(2001)]
        k = max(range(len(grid)), key=lambda i: norm(grid[i]))
        lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, 2000)]
        for _ in range(200):  # golden section on the bracketing cell
            m1, m2 = lo + (hi - lo) * 0.382, lo + (hi - lo) * 0.618
            lo, hi = (m1, hi) if norm(m1) < norm(m2) else (lo, m2)
        bb = Fraction("2.0458") * Fraction("0.26") * Fraction("0.0229")
        exact = mpmath.mpf(bb.numerator) / bb.denominator * norm((lo + hi) / 2)
        assert mpmath.mpf(b.upper) >= exact
        assert mpmath.mpf(b.lower) <= exact
        assert mpmath.mpf(b.upper) <= exact * (1 + mpmath.mpf("1e-3"))


def test_kc1_of_a_constant_inertia_is_exactly_zero() -> None:
    plant = derive_plant(load_spec(SPEC))  # the pendulum: M constant, no Christoffel symbols
    b = certified_bounds(plant, names=["k_C1"])["k_C1"]
    assert b.lower == b.upper == 0.0
    assert "identically zero" in b.details()["arithmetic"]
