"""Certified model constants (ctrlcheck.verify.bounds) against closed forms and samples.

Oracles:
* pendulum of Pérez Méndez 2022, §2.7.1: M = m lc² + I_r (constant), g = m g lc sin q, so
  λmin = λmax = k_M = β = m lc² + I_r, k_C1 = 0, k_g = k_g_elementwise = k' = m g lc;
* Cartesian robot of §2.7.2: M = diag(m1+m2+m3, m2+m3, m3), g constant;
* 2-DOF arm of §2.7.3: the eigenvalues of the 2×2 M(q2) in closed form
  (tr ± √(tr² − 4 det))/2 with tr = a + c + 2b cos q2, det = ac − c² − b² cos² q2,
  minimized/maximized by a dense grid plus scipy's bounded scalar minimizer;
  k_C1 from the Christoffel symbols written by hand: A_1 = −b sin q2 [[0, 1], [1, 1]],
  A_2 = b sin q2 [[1, 0], [0, 0]], so k_C1 = |b| · max_θ ‖cos θ A_1/(−b s) + ...‖;
* every guaranteed bound is >= every sampled value (hypothesis over random arms).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec, load_spec_text
from ctrlcheck.verify.bounds import (
    CONSTANTS,
    certified_bounds,
    gravity_sup,
)
from ctrlcheck.verify.bounds.taylor import _canonical, _isin

SPECS = Path(__file__).parents[3] / "specs"

# Pelican numbers (Kelly, Santibáñez & Loría 2005, Table 5.1), as in planar-2dof-arm.yaml
L1, LC1, LC2, M1, M2, I1, I2, G0 = 0.26, 0.0983, 0.0229, 6.5225, 2.0458, 0.1213, 0.0116, 9.81


@pytest.fixture(scope="module")
def arm():
    return derive_plant(load_spec(SPECS / "planar-2dof-arm.yaml"))


@pytest.fixture(scope="module")
def pendulum():
    return derive_plant(load_spec(SPECS / "pendulum-1dof.yaml"))


def _contains(b, value, rel=1e-12):
    assert b.lower - rel * abs(value) <= value <= b.upper + rel * abs(value), (b.name, b, value)


def _lam_2x2(q2, a, b, c):
    tr = a + c + 2 * b * np.cos(q2)
    det = a * c - c**2 - b**2 * np.cos(q2) ** 2
    disc = np.sqrt(tr**2 - 4 * det)
    return (tr - disc) / 2, (tr + disc) / 2


def _extremum(f, sign):
    """sign * max over q2 ∈ [−π, π] of sign * f, by a dense grid then a bounded refinement."""
    grid = np.linspace(-np.pi, np.pi, 20001)
    v = sign * f(grid)
    k = int(np.argmax(v))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    r = minimize_scalar(lambda x: -sign * f(x), bounds=(lo, hi), method="bounded",
                        options={"xatol": 1e-13})
    return sign * max(v[k], -r.fun)


def test_pendulum_closed_forms(pendulum):
    m, lc, Ir, g = 1.2, 0.2, 0.012, 9.81
    b = certified_bounds(pendulum, gap=1e-6)
    inertia = m * lc**2 + Ir
    for name in ("lambda_min_M", "lambda_max_M", "k_M", "beta"):
        _contains(b[name], inertia)
        assert b[name].upper - b[name].lower <= 1e-8 * inertia
    assert b["k_C1"].lower == b["k_C1"].upper == 0.0  # M constant: no Coriolis terms
    for name in ("k_g", "k_g_elementwise", "k_prime"):
        _contains(b[name], m * g * lc)
        assert b[name].gap <= 1e-6
        assert b[name].converged


def test_cartesian_constants_exact():
    plant = derive_plant(load_spec(SPECS / "cartesian-3dof.yaml"))
    m1, m2, m3, g = 3.0, 2.0, 1.0, 9.81
    b = certified_bounds(plant)
    _contains(b["lambda_min_M"], m3)
    _contains(b["lambda_max_M"], m1 + m2 + m3)
    _contains(b["beta"], 3 * (m1 + m2 + m3))
    _contains(b["k_prime"], (m1 + m2 + m3) * g)
    assert b["k_C1"].upper == 0.0 and b["k_g"].upper == 0.0
    assert b.domain["d1"] == (0.0, 0.5)


def test_arm_eigenvalues_of_M_closed_form(arm):
    a = M1 * LC1**2 + M2 * L1**2 + M2 * LC2**2 + I1 + I2
    bb = M2 * L1 * LC2
    c = M2 * LC2**2 + I2
    lam_min = _extremum(lambda x: _lam_2x2(x, a, bb, c)[0], -1)
    lam_max = _extremum(lambda x: _lam_2x2(x, a, bb, c)[1], +1)
    res = certified_bounds(arm, gap=1e-4, names=["lambda_min_M", "lambda_max_M", "beta"])
    _contains(res["lambda_min_M"], lam_min)
    _contains(res["lambda_max_M"], lam_max)
    # β (2.21) = n max |m_ij| = 2 (a + 2b) at q2 = 0
    _contains(res["beta"], 2 * (a + 2 * bb))
    for name in ("lambda_min_M", "lambda_max_M", "beta"):
        assert res[name].gap <= 1e-4 and res[name].converged
    assert res["lambda_min_M"].kind == "inf" and res["lambda_min_M"].guaranteed == \
        res["lambda_min_M"].lower


def test_arm_kc1_from_christoffel_symbols(arm):
    bb = M2 * L1 * LC2

    def norm(theta):  # ‖z1 A1 + z2 A2‖ / (b |sin q2|) with z = (cos θ, sin θ)
        z1, z2 = np.cos(theta), np.sin(theta)
        N = np.array([[z2, -z1], [-z1, -z1]])
        return np.abs(np.linalg.eigvalsh(N)).max()

    grid = np.linspace(0, np.pi, 20001)
    vals = [norm(t) for t in grid]
    k = int(np.argmax(vals))
    r = minimize_scalar(lambda t: -norm(t), bounds=(grid[k - 1], grid[k + 1]), method="bounded",
                        options={"xatol": 1e-13})
    expected = bb * max(vals[k], -r.fun)
    res = certified_bounds(arm, gap=1e-4, names=["k_C1"])
    _contains(res["k_C1"], expected)
    assert res["k_C1"].gap <= 1e-4


@pytest.mark.slow
def test_gravity_constants_of_the_arm(arm):
    # ∂g/∂q at q = (π, 0) (arm pointing up) and sup |g_1| = g0 (lc1 m1 + m2 l1 + m2 lc2)
    res = certified_bounds(arm, gap=1e-4, names=["k_g", "k_prime", "k_g_elementwise"])
    a, b = G0 * (LC1 * M1 + M2 * L1), G0 * M2 * LC2
    J = np.array([[a + b, b], [b, b]])  # |∂g/∂q| is largest where all cosines are ±1
    _contains(res["k_g"], np.linalg.norm(J, 2))
    _contains(res["k_g_elementwise"], 2 * (a + b))
    gs = gravity_sup(arm)
    _contains(gs[0], a + b)
    _contains(gs[1], b)


@pytest.mark.slow
@settings(max_examples=12, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(l1=st.floats(0.1, 1.0), l2=st.floats(0.1, 1.0), lc1=st.floats(0.01, 0.6),
       lc2=st.floats(0.01, 0.6), m1=st.floats(0.2, 10.0), m2=st.floats(0.2, 10.0),
       i1=st.floats(1e-3, 0.5), i2=st.floats(1e-3, 0.5), seed=st.integers(0, 2**16))
def test_guaranteed_bounds_dominate_samples(arm, l1, l2, lc1, lc2, m1, m2, i1, i2, seed):
    plant = arm.with_params(l1=l1, l2=l2, lc1=lc1, lc2=lc2, m1=m1, m2=m2, I1=i1, I2=i2)
    b = certified_bounds(plant, gap=1e-2)
    rng = np.random.default_rng(seed)
    qs = rng.uniform(-np.pi, np.pi, size=(300, 2))
    sampled = {k: [] for k in CONSTANTS}
    for q in qs:
        M = plant.M(q)
        lam = np.linalg.eigvalsh(M)
        G = plant.g_full_jacobian(q)
        x, y = rng.normal(size=2), rng.normal(size=2)
        sampled["lambda_min_M"].append(lam[0])
        sampled["lambda_max_M"].append(lam[-1])
        sampled["k_M"].append(np.linalg.norm(M, 2))
        sampled["beta"].append(2 * np.abs(M).max())
        sampled["k_C1"].append(np.linalg.norm(plant.C(q, x) @ y)
                               / (np.linalg.norm(x) * np.linalg.norm(y)))
        sampled["k_g"].append(np.linalg.norm(G, 2))
        sampled["k_g_elementwise"].append(2 * np.abs(G).max())
        sampled["k_prime"].append(np.linalg.norm(plant.g(q)))
    for name, vals in sampled.items():
        c = b[name]
        assert c.lower <= c.upper
        if c.kind == "inf":
            assert c.guaranteed <= min(vals) * (1 + 1e-12)
        else:
            assert c.guaranteed >= max(vals) * (1 - 1e-12)


POLAR = """
name: polar-rp
plant:
  kind: serial_dh
  gravity: [0, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0, alpha: pi/2, d: 0}
      mass: 1.0
      inertia: [0.1, 0.1, 0.1, 0, 0, 0]
    - name: d2
      type: prismatic
      dh: {a: 0, alpha: 0, theta: 0}
      mass: 2.0
      LIMITS
"""


def test_unranged_prismatic_coordinate_is_unbounded():
    plant = derive_plant(load_spec_text(POLAR.replace("LIMITS", ""), path="polar.yaml"))
    b = certified_bounds(plant, names=["lambda_max_M", "lambda_min_M", "k_prime"])
    assert math.isinf(b["lambda_max_M"].upper)
    assert "d2" in b["lambda_max_M"].unbounded
    assert b["lambda_max_M"].to_dict()["upper"] is None
    assert b["k_prime"].upper == 0.0  # g = 0 does not depend on d2: still bounded


def test_ranged_prismatic_coordinate_is_bounded():
    text = POLAR.replace("LIMITS", "limits: {position: [0.1, 0.8]}")
    plant = derive_plant(load_spec_text(text, path="polar.yaml"))
    b = certified_bounds(plant, gap=1e-6, names=["lambda_max_M"])
    # M11 = Izz-like term of link 1 + m2 d2² (the slider moves along the arm): largest at 0.8
    samples = [np.linalg.eigvalsh(plant.M([0.3, d]))[-1] for d in np.linspace(0.1, 0.8, 71)]
    assert b["lambda_max_M"].upper >= max(samples)
    assert b["lambda_max_M"].upper <= max(samples) * (1 + 2e-6)


@settings(max_examples=200, deadline=None)
@given(lo=st.floats(-50, 50), w=st.floats(0, 8), t=st.floats(0, 1))
def test_interval_sine_encloses(lo, w, t):
    slo, shi = _isin(np.array([lo]), np.array([lo + w]))
    v = math.sin(lo + t * w)
    assert slo[0] - 1e-12 <= v <= shi[0] + 1e-12
    assert -1.0 <= slo[0] <= shi[0] <= 1.0


def test_canonical_form_removes_cancelling_coordinate():
    q1, q2 = sp.symbols("q1 q2", real=True)
    e = (sp.sin(q1) ** 2 + sp.cos(q1) ** 2) * sp.cos(q2) ** 2 + sp.sin(q1 + q2) - \
        sp.sin(q1) * sp.cos(q2)
    c = _canonical(e, [q1, q2])
    assert q1 in c.free_symbols  # cos(q1) sin(q2) remains
    assert sp.simplify(c - e) == 0
    c2 = _canonical((sp.sin(q1) ** 2 + sp.cos(q1) ** 2) * sp.cos(q2), [q1, q2])
    assert c2.free_symbols == {q2}


def test_progress_callback_reports_the_constants(arm):
    seen = []
    b = certified_bounds(arm, names=["lambda_min_M", "beta"],
                         progress=lambda name, lo, hi, frac: seen.append((name, lo, hi, frac)))
    assert all(lo <= hi and 0 <= f <= 1 for _, lo, hi, f in seen)
    for name in ("lambda_min_M", "beta"):  # the interval shown is the constant's, not −λmin or β/n
        last = [x for x in seen if x[0] == name][-1]
        assert last[3] == 1.0
        assert last[1] == pytest.approx(b[name].lower, rel=1e-6)
        assert last[2] == pytest.approx(b[name].upper, rel=1e-6)
