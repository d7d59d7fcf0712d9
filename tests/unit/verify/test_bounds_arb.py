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
