"""The compiled closed loop against independent oracles (numpy model, closed forms, expm).

One plant module (the 2-DOF Pelican arm) and one linear test plant are compiled
once for the session (see conftest.py); every test below reuses them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import expm

from ctrlcheck.simulate import Measurement, simulate, simulate_batch
from ctrlcheck.simulate.core import _butterworth
from ctrlcheck.spec import load_spec_text
from ctrlcheck.spec.schema import PD, PID, PIDTanh

LINEAR_SPEC = """
name: linear-two-mass
title: two coupled masses on springs (linear mechanical test plant)
parameters: {m1: 2.0, m2: 1.0, mc: 0.5, k1: 40.0, k2: 25.0, b1: 0.8, b2: 0.3}
plant:
  kind: matrices
  coordinates: [q1, q2]
  M: [[m1, mc], [mc, m2]]
  potential: "k1*q1**2/2 + k2*(q2 - q1)**2/2"
  inputs: {q1: u1, q2: u2}
  friction: {q1: {viscous: b1}, q2: {viscous: b2}}
  limits: {q1: {effort: 50}, q2: {effort: 50}}
"""


@pytest.fixture(scope="module")
def linear():
    from ctrlcheck.model import derive_plant

    spec = load_spec_text(LINEAR_SPEC, path="linear-two-mass.yaml")
    plant = derive_plant(spec, use_cache=False)
    M = np.array([[2.0, 0.5], [0.5, 1.0]])
    K = np.array([[40.0 + 25.0, -25.0], [-25.0, 25.0]])
    B = np.diag([0.8, 0.3])
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ K, -Mi @ B]])
    Bu = np.vstack([np.zeros((2, 2)), Mi])
    return spec, plant, A, Bu


def _energy(plant, q, qd):
    """½ q̇ᵀ M(q) q̇ + U(q) from the numpy model (not the compiled code)."""
    return np.array([0.5 * v @ plant.M(x) @ v + plant.potential(x) for x, v in zip(q, qd,
                                                                                  strict=True)])


def test_energy_is_conserved_without_friction_or_input(arm) -> None:
    spec, plant = arm
    tr = simulate(plant, spec, None, initial={"q1": 1.0, "q2": -0.5}, duration=3.0,
                  friction="none", substeps=2)
    E = _energy(plant, tr.q[::50], tr.qd[::50])
    swing = np.ptp([plant.potential(x) for x in tr.q[::50]])
    assert swing > 5.0  # the arm really swings (J)
    assert np.abs(E - E[0]).max() < 1e-8 * swing
    assert tr.error_estimate < 1e-8


def test_linear_plant_matches_the_matrix_exponential(linear) -> None:
    spec, plant, A, _Bu = linear
    x0 = np.array([0.3, -0.2, 0.0, 0.0])
    tr = simulate(plant, spec, None, initial={"q1": 0.3, "q2": -0.2}, duration=2.0,
                  sample_time=1e-3, substeps=1)
    exact = np.array([expm(A * t) @ x0 for t in tr.t[::100]])
    got = np.column_stack([tr.q, tr.qd])[::100]
    np.testing.assert_allclose(got, exact, atol=1e-9)


def test_sampled_pd_matches_the_zero_order_hold_discretization(linear) -> None:
    """x_{k+1} = Ad x_k + Bd u_k with u_k = Kp (q_d − q_k) − Kv q̇_k held over each period."""
    spec, plant, A, Bu = linear
    h = 0.01
    Kp, Kv = np.diag([30.0, 20.0]), np.diag([4.0, 2.0])
    qd = np.array([0.5, 1.0])
    ctrl = PD(kind="pd", Kp=[30, 20], Kv=[4, 2], gravity_compensation=False, sample_time=h)
    tr = simulate(plant, spec, ctrl, initial={"q1": 0.0, "q2": 0.0},
                  target={"q1": 0.5, "q2": 1.0}, duration=3.0, substeps=8)
    big = expm(np.block([[A, Bu], [np.zeros((2, 6))]]) * h)
    Ad, Bd = big[:4, :4], big[:4, 4:]
    x = np.zeros(4)
    ref = []
    for _ in range(len(tr.t)):
        ref.append(x)
        u = Kp @ (qd - x[:2]) - Kv @ x[2:]
        x = Ad @ x + Bd @ u
    np.testing.assert_allclose(np.column_stack([tr.q, tr.qd]), np.array(ref), atol=1e-9)


def test_pd_with_gravity_compensation_converges(arm) -> None:
    """Takegaki & Arimoto (1981): τ = Kp q̃ − Kv q̇ + g(q) makes q_d globally asymptotically
    stable; V = ½ q̇ᵀ M q̇ + ½ q̃ᵀ Kp q̃ does not increase (viscous friction only adds
    dissipation). Small step, so no input saturates."""
    spec, plant = arm
    Kp = np.diag([30.0, 30.0])
    ctrl = PD(kind="pd", Kp=[30, 30], Kv=[7, 3], gravity_compensation=True,
              sample_time=0.001)
    tr = simulate(plant, spec, ctrl, initial={"q1": 0.0, "q2": 0.0},
                  target={"q1": 0.3, "q2": 0.4}, duration=8.0, friction="viscous")
    assert np.all(tr.metrics.time_in_saturation == np.zeros(2))
    e = tr.q_ref - tr.q
    V = np.array([0.5 * v @ plant.M(x) @ v + 0.5 * ee @ Kp @ ee
                  for x, v, ee in zip(tr.q[::20], tr.qd[::20], e[::20], strict=True)])
    assert V[-1] < 1e-12 * V[0]
    assert np.diff(V).max() < 1e-4 * V[0]  # only the sampling (1 ms) lets V creep up
    np.testing.assert_allclose(tr.q[-1], [0.3, 0.4], atol=1e-6)


def test_stiction_holds_the_arm_against_gravity_below_the_static_limit(arm) -> None:
    """At rest with |g_i(q)| < fe_i the joints stay exactly where they are."""
    spec, plant = arm
    q0 = np.array([0.5, 0.0])
    g = plant.g(q0)
    fe = plant.friction["static"]
    assert abs(g[0]) < fe[0] and abs(g[1]) < fe[1]  # 5.6 < 8 and 0.21 < 2 N m
    tr = simulate(plant, spec, None, initial={"q1": 0.5, "q2": 0.0}, duration=2.0)
    assert np.all(tr.q == q0) and np.all(tr.qd == 0.0)
    assert tr.breakaways == 0


def test_stiction_releases_above_the_static_limit(arm) -> None:
    spec, plant = arm
    q0 = np.array([1.0, 0.0])
    assert abs(plant.g(q0)[0]) > plant.friction["static"][0]  # 9.9 > 8 N m
    tr = simulate(plant, spec, None, initial={"q1": 1.0, "q2": 0.0}, duration=2.0)
    assert tr.breakaways >= 1
    assert tr.q[-1, 0] < 0.9  # it fell towards the hanging position


def test_static_limit_not_coulomb_level_decides_breakaway(arm) -> None:
    """Hanging (g = 0) with τ1 between the Coulomb level 7.17 and the static limit 8 N m the
    joint stays; slightly above 8 N m it slides."""
    spec, plant = arm
    fc, fe = plant.friction["coulomb"][0], plant.friction["static"][0]
    held = simulate(plant, spec, None, open_loop_input=[0.5 * (fc + fe), 0.0], duration=1.0)
    assert np.all(held.q == 0.0)
    moved = simulate(plant, spec, None, open_loop_input=[fe + 0.5, 0.0], duration=1.0)
    assert moved.q[-1, 0] > 0.01 and moved.breakaways >= 1


def test_pd_with_stiction_stops_inside_the_friction_band(arm) -> None:
    """With PD + g(q) and stiction the arm stops where the spring force Kp q̃ no longer
    exceeds the static limit: |Kp_i q̃_i| <= fe_i at rest."""
    spec, plant = arm
    ctrl = PD(kind="pd", Kp=[30, 30], Kv=[7, 3], gravity_compensation=True,
              sample_time=0.001)
    tr = simulate(plant, spec, ctrl, initial={"q1": 0.0, "q2": 0.0},
                  target={"q1": 0.3, "q2": 0.4}, duration=5.0)
    assert np.all(tr.qd[-1] == 0.0)  # held, not creeping
    e = tr.q_ref[-1] - tr.q[-1]
    assert np.all(np.abs(30 * e) <= plant.friction["static"] + 1e-9)
    assert np.abs(e).max() > 1e-3  # and the error is really there


def test_saturation_and_one_sample_delay(arm) -> None:
    spec, plant = arm
    ctrl = PID(kind="pid", Kp=[30, 30], Kv=[7, 3], Ki=[70, 100], sample_time=0.001)
    tr = simulate(plant, spec, ctrl, duration=2.0, friction="viscous",
                  measurement=Measurement(delay=True))
    lim = np.array([150.0, 15.0])
    assert tr.metrics.time_in_saturation[1] > 0
    np.testing.assert_array_equal(tr.u[1:], np.clip(tr.u_cmd[:-1], -lim, lim))
    assert np.all(np.abs(tr.u) <= lim)


def test_encoder_quantization_and_difference_velocity(arm) -> None:
    """The law sees q rounded to 2π/counts and q̇ = (q_k − q_{k−1}) / h of those."""
    spec, plant = arm
    counts = 4096
    d = 2 * np.pi / counts
    ctrl = PD(kind="pd", Kp=[30, 30], Kv=[7, 3], gravity_compensation=False, sample_time=0.002)
    tr = simulate(plant, spec, ctrl, initial={"q1": 0.10003, "q2": -0.2001},
                  target={"q1": 0.5, "q2": 0.3}, duration=0.2, friction="none",
                  measurement=Measurement(encoder_counts=(counts,), velocity="difference"))
    qm = np.round(tr.q / d) * d
    v = np.diff(qm, axis=0) / 0.002
    Kp, Kv = np.diag([30.0, 30.0]), np.diag([7.0, 3.0])
    expected = (Kp @ (tr.q_ref[1:] - qm[1:]).T - Kv @ v.T).T
    np.testing.assert_allclose(tr.u_cmd[1:], expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(tr.u_cmd[0], Kp @ (tr.q_ref[0] - qm[0]), rtol=1e-12)


def test_velocity_filter_is_a_butterworth_low_pass() -> None:
    """|H(e^{jωh})| = 1 at DC and 1/√2 at the cutoff (bilinear transform, pre-warped)."""
    h, fc = 1e-3, 40.0
    b0, b1, b2, a1, a2 = _butterworth(fc, h)
    for f, gain in ((0.0, 1.0), (fc, 1 / math.sqrt(2))):
        z = np.exp(1j * 2 * np.pi * f * h)
        H = (b0 + b1 / z + b2 / z**2) / (1 + a1 / z + a2 / z**2)
        np.testing.assert_allclose(abs(H), gain, rtol=1e-12)


def test_hyperbolic_saturation_is_tanh_of_half_the_argument(linear) -> None:
    """Pérez Méndez 2022, eq. (3.57): τ = Kp s(α q̃) + Ki ∫s(α q̃) − Kv s(α q̇) with
    s(x) = sinh x / (1 + cosh x). The compiled law (which evaluates tanh(α x / 2)) is
    compared sample by sample with that closed form, the integral summed by forward
    Euler at the sample rate; α q̃ reaches 2.4, far outside the linear range of s."""
    spec, plant, _, _ = linear
    h, alpha = 0.002, 2.0
    Kp, Kv, Ki = np.diag([20.0, 15.0]), np.diag([3.0, 2.0]), np.diag([10.0, 8.0])
    ctrl = PIDTanh(kind="pid_tanh", Kp=[20, 15], Kv=[3, 2], Ki=[10, 8], alpha=alpha,
                   gravity_compensation=False, sample_time=h)
    tr = simulate(plant, spec, ctrl, initial={"q1": 0.0, "q2": -0.2},
                  target={"q1": 1.2, "q2": 0.6}, duration=1.0)

    def s(x: np.ndarray) -> np.ndarray:
        return np.sinh(x) / (1.0 + np.cosh(x))

    se, sv = s(alpha * (tr.q_ref - tr.q)), s(alpha * tr.qd)
    z = h * np.vstack([np.zeros(2), np.cumsum(se, axis=0)[:-1]])
    expected = se @ Kp.T - sv @ Kv.T + z @ Ki.T
    assert np.abs(tr.u_cmd).max() < 50.0  # no input saturates, so no anti-windup acts
    assert np.abs(alpha * (tr.q_ref - tr.q)).max() > 2.0
    np.testing.assert_allclose(tr.u_cmd, expected, rtol=1e-12, atol=1e-12)


def test_anti_windup_reduces_the_overshoot_of_a_saturated_pid(linear) -> None:
    """A step that saturates both inputs (limit 50 N) for a while: the integral winds up
    without anti-windup and the response overshoots more than with either scheme."""
    spec, plant, _, _ = linear
    over, sat = {}, {}
    for aw in ("none", "clamp", "back_calculation"):
        ctrl = PID(kind="pid", Kp=[100, 100], Kv=[20, 10], Ki=[300, 300], anti_windup=aw,
                   gravity_compensation=False, sample_time=0.001)
        tr = simulate(plant, spec, ctrl, initial={"q1": 0.0, "q2": 0.0},
                      target={"q1": 1.0, "q2": 1.0}, duration=5.0)
        over[aw], sat[aw] = max(tr.metrics.overshoot), tr.metrics.time_in_saturation
    assert min(sat["none"]) > 0.05
    assert over["clamp"] < over["none"] and over["back_calculation"] < over["none"]


def test_batch_reproduces_single_runs(arm) -> None:
    spec, plant = arm
    ctrl = PID(kind="pid", Kp=[30, 30], Kv=[7, 3], Ki=[70, 100], sample_time=0.001)
    masses = [1.8, 2.0458, 2.4]
    res = simulate_batch(plant, spec, ctrl, samples={"m2": masses}, duration=3.0, substeps=2)
    assert res.count == 3 and res.parameters == ("m2",)
    for i, m2 in enumerate(masses):
        tr = simulate(plant, spec, ctrl, duration=3.0, substeps=2, estimate_error=False,
                      params={"m2": m2})
        np.testing.assert_allclose(res.l2_rad[i], tr.metrics.l2_rad, rtol=1e-12)
        np.testing.assert_allclose(res.settling_time[i], tr.metrics.settling_time,
                                   rtol=1e-12)
        np.testing.assert_allclose(res.peak_effort[i], tr.metrics.peak_effort, rtol=1e-12)
        np.testing.assert_allclose(res.final_state[i], tr.final_state, rtol=1e-12,
                                   atol=1e-15)
