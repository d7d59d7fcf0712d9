"""Tuning conditions of Pérez Méndez 2022, §3.4 (ctrlcheck.verify.pid_conditions).

Oracles:
* the corrected V̇ (3.28) against the numerical derivative of V (3.20) along the
  closed loop, dV/dt = (V(x + h f) − V(x − h f)) / 2h (and the printed (3.28) is not it);
* the completed square V >= ½ γ(α) ‖q̃‖² at random states, for an α outside (3.21);
* the pendulum of §2.7.1, whose constants are closed forms (M = m lc² + I_r = 0.06,
  k_C1 = 0, k_g = m g lc), so every threshold below is a number computed by hand;
* s(x) = tanh(x/2) against sinh(x)/(1 + cosh(x)) where the latter is finite;
* the Tabla 4.2 gains on the chapter 4 arm, against eigenvalues of M(q) sampled
  independently on a grid (a sampled λmax is below the true one, a sampled λmin
  above it, so the Kv threshold they give is below the true threshold).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec, load_spec_text
from ctrlcheck.verify.pid_conditions import (
    Constants,
    Gains,
    StepTask,
    check_pid,
    check_spec_controllers,
    closed_loop,
    controller_gains,
    hyperbolic_potential,
    hyperbolic_s,
    lyapunov_derivative,
    lyapunov_function,
    model_constants,
    step_task,
)
from ctrlcheck.verify.result import Verdict

SPECS = Path(__file__).parents[3] / "specs"
M_P, LC_P, IR_P, B_P, G0 = 1.2, 0.2, 0.012, 0.05, 9.81
J_P = M_P * LC_P**2 + IR_P  # 0.06
KG_P = M_P * G0 * LC_P  # 2.35448


@pytest.fixture(scope="module")
def pend():
    return derive_plant(load_spec(SPECS / "pendulum-1dof.yaml"))


@pytest.fixture(scope="module")
def arm():
    return derive_plant(load_spec(SPECS / "planar-2dof-arm.yaml"))


@pytest.fixture(scope="module")
def arm_viscous():
    """The planar arm without Coulomb/static friction (the model of Pérez Méndez 2022, §3.4)."""
    text = (SPECS / "planar-2dof-arm.yaml").read_text()
    text = text.replace("coulomb: 7.17, static: 8.0", "coulomb: 0").replace(
        "coulomb: 1.734, static: 2.0", "coulomb: 0")
    return derive_plant(load_spec_text(text, path="arm-viscous.yaml"))


@pytest.fixture(scope="module")
def arm_constants(arm):
    return model_constants(arm, gap=1e-4)


PEND_EXACT = Constants((J_P, J_P), (J_P, J_P), (0.0, 0.0), (KG_P, KG_P))
PEND_STEP = StepTask(np.zeros(1), np.zeros(1), np.array([math.pi / 2]))
ARM_STEP = StepTask(np.zeros(2), np.zeros(2), np.array([math.pi / 4, math.pi / 2]))


def by_id(results):
    return {r.check_id.split(".")[-1]: r for r in results}


def pid(kp, kv, ki, *, kind="pid", gc=True, alpha=None, la=None, name="c"):
    d = np.atleast_2d
    K = [np.diag(np.atleast_1d(np.asarray(k, float))) if np.ndim(k) <= 1 else d(k)
         for k in (kp, kv)]
    Ki = None if ki is None else (np.diag(np.atleast_1d(np.asarray(ki, float)))
                                  if np.ndim(ki) <= 1 else d(ki))
    return Gains(name, kind, K[0], K[1], Ki, alpha, la, gc)


# ---- s(x) and its potential ---------------------------------------------------------------

def test_s_is_tanh_half_without_overflow():
    x = np.concatenate([np.linspace(-1e4, 1e4, 40001), [-1e4, 1e4, 0.0, 709.0, 711.0]])
    s = hyperbolic_s(x)
    assert np.all(np.isfinite(s))
    assert np.all(np.abs(s) <= 1.0)
    np.testing.assert_array_equal(hyperbolic_s(-x), -s)
    with np.errstate(over="ignore", invalid="ignore"):
        ref = np.sinh(x) / (1.0 + np.cosh(x))
    finite = np.isfinite(ref)
    assert finite.sum() > 1000 and not finite.all()  # the printed form overflows past ~710
    np.testing.assert_allclose(s[finite], ref[finite], rtol=1e-13, atol=1e-15)
    h = 1e-6
    assert (hyperbolic_s(h) - hyperbolic_s(-h)) / (2 * h) == pytest.approx(0.5, rel=1e-9)


def test_potential_of_s_is_its_integral():
    alpha = 1.05 * math.pi
    x = np.linspace(-3, 3, 61)
    h = 1e-6
    d = (hyperbolic_potential(x + h, alpha) - hyperbolic_potential(x - h, alpha)) / (2 * h)
    np.testing.assert_allclose(d, hyperbolic_s(alpha * x), rtol=1e-7, atol=1e-9)
    # (1/α)(ln(1 + cosh αx) − ln 2): the form (3.61) needs, with the 1/α it lacks
    np.testing.assert_allclose(hyperbolic_potential(x, alpha),
                               (np.log1p(np.cosh(alpha * x)) - math.log(2)) / alpha, rtol=1e-12,
                               atol=1e-14)
    assert np.isfinite(hyperbolic_potential(1e4, alpha))


# ---- the Lyapunov function and its derivative -----------------------------------------------

@pytest.mark.parametrize("gc", [True, False])
def test_vdot_3_28_corrected_matches_the_closed_loop(arm_viscous, gc):
    g = pid([30, 8], [7, 1.5], [1.0, 1.5], gc=gc)
    q_d = np.array([0.7, 1.5])
    rng = np.random.default_rng(7)
    for _ in range(5):
        x = rng.normal(size=6)
        alpha = float(rng.uniform(0.05, 1.0))
        f = closed_loop(arm_viscous, g, x, q_d)
        h = 1e-6
        numerical = (lyapunov_function(arm_viscous, g, x + h * f, q_d, alpha)
                     - lyapunov_function(arm_viscous, g, x - h * f, q_d, alpha)) / (2 * h)
        formula = lyapunov_derivative(arm_viscous, g, x, q_d, alpha)
        assert formula == pytest.approx(numerical, rel=1e-6, abs=1e-8)
        # the printed (3.28): −q̇ᵀ[Kv − αM] q̃ − q̇ᵀ[αKp − Ki] q̃ − α q̃ᵀCᵀq̇ − α q̃ᵀ[g(q_d) − g(q)]
        q, qd = x[2:4], x[4:]
        e = q_d - q
        M = arm_viscous.M(q)
        printed = (-qd @ (g.Kv - alpha * M) @ e - qd @ (alpha * g.Kp - g.Ki) @ e
                   - alpha * e @ arm_viscous.C(q, qd).T @ qd)
        if not gc:
            printed -= alpha * e @ (arm_viscous.g(q_d) - arm_viscous.g(q))
        assert abs(printed - numerical) > 1e-3 * (1 + abs(numerical))


def test_completed_square_lower_bound_outside_3_21(arm_viscous):
    # λmin{M} = 0.0109, λmax{M} = 0.3615 (test_bounds); Ki/Kp = 0.0625 < α = 1 < Kv/λmax{M},
    # while (3.21) ends at λmin{M} λmin{Kv + B}/λ²max{M} ≈ 0.098 < α
    lmax = 0.36145
    g = pid([8, 8], [1, 1], [0.5, 0.5])
    alpha = 1.0
    b = np.diag(arm_viscous.viscous_matrix([0, 0]))
    gamma = alpha * (min(1 + b) - alpha * lmax) + (8 - 0.5 / alpha)
    q_d = np.array([0.3, -0.4])
    rng = np.random.default_rng(3)
    for _ in range(200):
        x = rng.normal(size=6) * rng.uniform(0.1, 3)
        if rng.uniform() < 0.5:  # the worst q̇ for given q̃: q̇ = α q̃, w = 0
            e = q_d - x[2:4]
            x[4:] = alpha * e
            x[:2] = -e / alpha
        e = q_d - x[2:4]
        assert lyapunov_function(arm_viscous, g, x, q_d, alpha) >= 0.5 * gamma * e @ e - 1e-12


def test_vdot_bound_inside_the_region(arm_viscous, arm_constants):
    c = arm_constants
    g = pid([30, 8], [7, 1.5], [0.8, 0.4])
    b = np.diag(arm_viscous.viscous_matrix([0, 0]))
    alpha = 0.15
    lkv, lkp, lki = min(np.diag(g.Kv) + b), 8.0, 0.8
    eta = (lkv / alpha - c.lambda_max_M[1]) / c.k_C1[1]
    q_d = np.array([0.2, 1.0])
    rng = np.random.default_rng(11)
    for _ in range(200):
        x = rng.normal(size=6) * 3
        e = q_d - x[2:4]
        qd = x[4:]
        c1 = lkv - alpha * (c.lambda_max_M[1] + c.k_C1[1] * np.linalg.norm(e))
        c2 = alpha * lkp - lki
        assert np.linalg.norm(e) < eta
        bound = -c1 * qd @ qd - c2 * e @ e
        assert lyapunov_derivative(arm_viscous, g, x, q_d, alpha) <= bound + 1e-9


# ---- each condition: a passing and a failing fixture ------------------------------------

def test_gains_symmetric(pend, arm, arm_constants):
    assert by_id(check_pid(arm, pid([30, 8], [7, 1.5], [1, 1]), arm_constants,
                           task=ARM_STEP))["gains_symmetric"].verdict is Verdict.PASS
    bad = pid([[30, 1], [0, 8]], [7, 1.5], [1, 1])
    r = by_id(check_pid(arm, bad, arm_constants, task=ARM_STEP))["gains_symmetric"]
    assert r.verdict is Verdict.FAIL and r.measured == pytest.approx(1 / 30)


def test_gains_positive_definite(pend):
    ok = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))
    assert ok["gains_positive_definite"].verdict is Verdict.PASS
    r = by_id(check_pid(pend, pid(9, 1.5, -2), PEND_EXACT, task=PEND_STEP))
    assert r["gains_positive_definite"].verdict is Verdict.FAIL
    assert r["gains_positive_definite"].measured == -2


def test_kp_condition_without_gravity_compensation(pend):
    r = by_id(check_pid(pend, pid(9, 1.5, 2, gc=False), PEND_EXACT, task=PEND_STEP))
    assert r["kp_condition"].verdict is Verdict.PASS
    assert r["kp_condition"].bound == pytest.approx(KG_P)
    assert "gravity_compensation: false" in r["kp_condition"].details["variant"]
    r = by_id(check_pid(pend, pid(2, 1.5, 2, gc=False), PEND_EXACT, task=PEND_STEP))
    assert r["kp_condition"].verdict is Verdict.FAIL
    # with gravity compensation the k_g term vanishes: the same Kp passes
    r = by_id(check_pid(pend, pid(2, 1.5, 0.1), PEND_EXACT, task=PEND_STEP))
    assert r["kp_condition"].verdict is Verdict.PASS and r["kp_condition"].bound == 0.0


def test_kv_condition_and_alpha_interval(pend):
    r = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))
    kv = r["kv_condition"]
    assert kv.verdict is Verdict.PASS
    assert kv.measured == pytest.approx(1.5 + B_P)  # viscous friction adds to Kv
    assert kv.bound == pytest.approx(2 / 9 * J_P**2 / J_P)
    ai = r["alpha_interval"]
    assert ai.verdict is Verdict.PASS
    assert ai.measured == pytest.approx(J_P * 1.55 / J_P**2)
    assert ai.bound == pytest.approx(2 / 9)
    r = by_id(check_pid(pend, pid(9, 1.5, 300), PEND_EXACT, task=PEND_STEP))
    assert r["kv_condition"].verdict is Verdict.FAIL
    assert r["kv_condition"].bound == pytest.approx(300 / 9 * J_P)  # = 2.0 > 1.55
    assert r["alpha_interval"].verdict is Verdict.FAIL


def test_kv_condition_inconclusive_when_bounds_straddle(pend):
    wide = Constants((0.03, J_P), (J_P, 0.12), (0.0, 0.0), (KG_P, KG_P))
    # optimistic: 20/9 · 0.06 = 0.133 < 1.55; pessimistic: 20/9 · 0.12²/0.03 = 1.07 ... take Ki = 40
    r = by_id(check_pid(pend, pid(9, 1.5, 40), wide, task=PEND_STEP))["kv_condition"]
    assert r.verdict is Verdict.INCONCLUSIVE
    assert r.bound == pytest.approx(40 / 9 * 0.12**2 / 0.03)
    assert r.details["bound_optimistic"] == pytest.approx(40 / 9 * J_P)


def test_alpha_choice_and_bound_matrix(pend):
    r = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))
    a = r["alpha_choice"].details["alpha"]
    assert a == pytest.approx(math.sqrt(2 / 9 * 1.55 / J_P))  # geometric mean of (3.21)'s ends
    assert r["alpha_choice"].verdict is Verdict.PASS
    assert r["bound_matrix"].verdict is Verdict.PASS
    r = by_id(check_pid(pend, pid(9, 1.5, 2, la=100.0), PEND_EXACT, task=PEND_STEP))
    assert r["alpha_choice"].verdict is Verdict.FAIL
    assert r["alpha_choice"].measured == pytest.approx(math.log(1.55 / J_P / 100))
    P = np.array([[2 / 100**2, 0, 0], [0, 1.55, -J_P], [0, -J_P, J_P / 100]])
    assert r["bound_matrix"].verdict is Verdict.FAIL
    assert r["bound_matrix"].measured == pytest.approx(np.linalg.eigvalsh(P)[0])


def test_region_radius(pend, arm, arm_constants):
    r = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))
    assert r["region_radius"].verdict is Verdict.PASS and math.isinf(r["region_radius"].measured)
    c = arm_constants
    b2 = 0.175  # viscous friction of joint 2 (Kelly et al. Table 5.1)
    r = by_id(check_pid(arm, pid([8, 8], [7, 1.5], [40, 40]), c, task=ARM_STEP))
    rr = r["region_radius"]
    assert rr.verdict is Verdict.FAIL  # (1.675 · 8/40 − λmax{M}) / k_C1 < 0
    assert rr.measured == pytest.approx(((1.5 + b2) * 8 / 40 - c.lambda_max_M[1]) / c.k_C1[1])


def test_task_in_region_passes_or_is_inconclusive_never_fails(pend, arm, arm_constants):
    r = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))
    assert r["task_in_region"].verdict is Verdict.PASS
    # V(x0) at ξ = 0, q̇ = 0 with gravity compensation is ½ q̃ᵀ(αK'v + Kp)q̃ (the Ki terms cancel)
    a = r["task_in_region"].details["alpha"]
    assert r["task_in_region"].measured == pytest.approx(0.5 * (a * 1.55 + 9) * (math.pi / 2)**2)
    # a small region (η ≈ 0.5 rad) and a 1.76 rad step: the proof says nothing
    r = by_id(check_pid(arm, pid([8, 8], [7, 1.5], [36, 36]), arm_constants, task=ARM_STEP))
    assert r["region_radius"].verdict is Verdict.PASS and r["region_radius"].measured < 1.0
    assert r["task_in_region"].verdict is Verdict.INCONCLUSIVE
    assert "says nothing" in r["task_in_region"].details["reason"]
    r = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=None))
    assert r["task_in_region"].verdict is Verdict.INCONCLUSIVE


def test_initial_torque(pend):
    r = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))["initial_torque"]
    assert r.verdict is Verdict.PASS  # q = 0 hangs: g(0) = 0
    assert r.measured == pytest.approx(9 * math.pi / 2 / 15)
    r = by_id(check_pid(pend, pid(10, 1.5, 2), PEND_EXACT, task=PEND_STEP))["initial_torque"]
    assert r.verdict is Verdict.FAIL and r.measured == pytest.approx(10 * math.pi / 2 / 15)


def test_friction_model(pend, arm, arm_constants):
    assert by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))[
        "friction_model"].verdict is Verdict.PASS
    r = by_id(check_pid(arm, pid([30, 8], [7, 1.5], [1, 1]), arm_constants, task=ARM_STEP))
    assert r["friction_model"].verdict is Verdict.INCONCLUSIVE
    assert r["friction_model"].measured == 8.0  # the static friction of joint 1


def test_local_linearization(pend):
    r = by_id(check_pid(pend, pid(9, 1.5, 2), PEND_EXACT, task=PEND_STEP))["local_linearization"]
    assert r.verdict is Verdict.PASS
    # J ë = −Kp e − (Kv + b) ė + Ki ξ, ξ̇ = −e: characteristic J s³ + (Kv + b) s² + Kp s + Ki
    roots = np.roots([J_P, 1.55, 9, 2])
    assert r.measured == pytest.approx(roots.real.max(), rel=1e-9)
    r = by_id(check_pid(pend, pid(9, -1.0, 2), PEND_EXACT, task=PEND_STEP))["local_linearization"]
    assert r.verdict is Verdict.FAIL
    assert r.measured == pytest.approx(np.roots([J_P, -0.95, 9, 2]).real.max(), rel=1e-9)


def test_hyperbolic_pid(pend):
    g = pid(9, 1.5, 2, kind="pid_tanh", alpha=1.05 * math.pi)
    r = by_id(check_pid(pend, g, PEND_EXACT, task=PEND_STEP))
    assert r["hyperbolic_alpha"].verdict is Verdict.PASS
    for cid in ("kp_condition", "kv_condition", "lyapunov_decrease", "task_in_region"):
        assert r[cid].verdict is Verdict.INCONCLUSIVE
        assert "§3.5.2" in r[cid].details["reason"]
    assert r["initial_torque"].measured == pytest.approx(
        9 * math.tanh(1.05 * math.pi * math.pi / 4) / 15)
    # linearization: s'(0) = 1/2, ρ̇ = k q̃, so J e‴ = −k Kp ė − (k Kv + b) ë − k Ki e
    k = 1.05 * math.pi / 2
    roots = np.roots([J_P, k * 1.5 + B_P, k * 9, k * 2])
    assert r["local_linearization"].measured == pytest.approx(roots.real.max(), rel=1e-9)
    bad = by_id(check_pid(pend, pid(9, 1.5, 2, kind="pid_tanh", alpha=-1.0), PEND_EXACT,
                          task=PEND_STEP))
    assert bad["hyperbolic_alpha"].verdict is Verdict.FAIL


def test_pd_with_and_without_gravity_compensation(pend):
    r = by_id(check_pid(pend, pid(9, 1.5, None, kind="pd"), PEND_EXACT, task=PEND_STEP))
    assert {k: v.verdict for k, v in r.items() if k in ("kp_condition", "kv_condition",
                                                         "task_in_region")} == \
        dict.fromkeys(("kp_condition", "kv_condition", "task_in_region"), Verdict.PASS)
    assert "alpha_interval" not in r
    r = by_id(check_pid(pend, pid(9, -2.0, None, kind="pd"), PEND_EXACT, task=PEND_STEP))
    assert r["kv_condition"].verdict is Verdict.FAIL  # λmin{Kv + B} = −1.95
    nog = pid(9, 1.5, None, kind="pd", gc=False)
    r = by_id(check_pid(pend, nog, PEND_EXACT, task=PEND_STEP))
    assert r["steady_state"].verdict is Verdict.FAIL  # g(q_d) = m g lc at 90 deg
    assert r["steady_state"].measured == pytest.approx(KG_P)
    down = StepTask(np.array([1.0]), np.zeros(1), np.zeros(1))
    assert by_id(check_pid(pend, nog, PEND_EXACT, task=down))["steady_state"].verdict is \
        Verdict.PASS


UNDERACTUATED = """
name: under
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  joints:
    - {name: q1, type: revolute, dh: {a: 0.3}, mass: 1.0, com: [-0.15, 0, 0]}
    - {name: q2, type: revolute, dh: {a: 0.3}, mass: 1.0, com: [-0.15, 0, 0]}
actuators:
  q2: {kind: torque}
controllers:
  c: {kind: pid, Kp: [1, 1], Kv: [1, 1], Ki: [1, 1]}
"""


def test_underactuated_plant_is_inconclusive():
    spec = load_spec_text(UNDERACTUATED, path="under.yaml")
    res = check_spec_controllers(spec, derive_plant(spec))
    assert [r.check_id for r in res] == ["pid.c.actuation"]
    assert res[0].verdict is Verdict.INCONCLUSIVE


# ---- the thesis's own gains on the chapter 4 arm ---------------------------------------

@pytest.fixture(scope="module")
def ch4():
    spec = load_spec(SPECS / "anthropomorphic-3dof.yaml")
    plant = derive_plant(spec)
    return spec, plant, {r.check_id: r for r in check_spec_controllers(spec, plant)}


@pytest.mark.slow
def test_table_4_2_gains_violate_the_corrected_kv_condition(ch4):
    _spec, plant, res = ch4
    grid = np.linspace(-np.pi, np.pi, 61)
    lam = np.array([np.linalg.eigvalsh(plant.M([0.0, a, b])) for a in grid for b in grid])
    lmin_s, lmax_s = lam[:, 0].min(), lam[:, -1].max()  # >= true λmin, <= true λmax
    threshold_below_true = 0.02 * 0.4 * 50 / 4 * lmax_s**2 / lmin_s
    r = res["pid.pid.kv_condition"]
    assert r.measured == pytest.approx(0.31 * 4)
    assert r.verdict is Verdict.FAIL
    assert r.measured < threshold_below_true <= r.bound * (1 + 1e-9)
    assert res["pid.pid.kp_condition"].verdict is Verdict.PASS


@pytest.mark.slow
def test_table_4_2_elbow_torque_at_t0_exceeds_its_limit(ch4):
    _spec, _plant, res = ch4
    r = res["pid.pd.initial_torque"]
    assert r.verdict is Verdict.FAIL
    np.testing.assert_allclose(r.details["tau_0"], [15 * math.pi / 4, 50 * math.pi / 4,
                                                   4 * math.pi / 2], rtol=1e-12)
    assert r.measured == pytest.approx(2 * math.pi / 4)
    # the hyperbolic PID saturates the proportional torque below kp = 4 N m
    assert res["pid.pid_tanh.initial_torque"].verdict is Verdict.PASS


@pytest.mark.slow
def test_assumed_masses_reproduce_the_measured_steady_state_torques(ch4):
    _spec, plant, _ = ch4
    # Pérez Méndez 2022, sec. 4.2: τ_ss = [0, 12.5301, 0.7267] N m with the PD at q_d =
    # [45, 45, 90] deg
    np.testing.assert_allclose(plant.g(np.deg2rad([45, 45, 90])), [0, 12.5301, 0.7267],
                               rtol=1e-3, atol=1e-12)


@pytest.mark.slow
def test_table_4_2_pid_step_certified_and_v_decreases(ch4):
    spec, plant, res = ch4
    r = res["pid.pid.task_in_region"]
    assert r.verdict is Verdict.PASS and not r.details["alpha_in_3_21"]
    g = controller_gains(spec, "pid", 3)
    task = step_task(spec, plant.coordinates)
    a = r.details["alpha"]
    x0 = np.concatenate([np.zeros(3), task.q0, task.qd0])
    sol = solve_ivp(lambda t, x: closed_loop(plant, g, x, task.q_d), (0, 2.0), x0,
                    rtol=1e-8, atol=1e-10, max_step=0.02)
    V = [lyapunov_function(plant, g, x, task.q_d, a) for x in sol.y.T]
    assert V[0] == pytest.approx(r.measured)
    assert np.all(np.diff(V) <= 1e-9 * V[0])
    assert np.abs(task.q_d[:, None] - sol.y[3:6]).max() < r.details["eta_alpha"]
