"""The tuner's indices against independent oracles on a linear second-order loop.

Plant: one rigid joint, J q̈ = u − b q̇ (no gravity, viscous friction only), PD law
u = kp (q_d − q) − kv q̇ (Pérez Méndez 2022, eq. (3.43) without the integral) sampled
with a zero-order hold. Oracles, computed without ctrlcheck:

* the exact discretization of the loop (matrix exponential, scipy) and python-control's
  ``step_info`` (2 % settling, overshoot) of that discrete-time system;
* the closed-form overshoot 100 exp(−ζπ/√(1 − ζ²)) and the decay envelope of the
  continuous second-order loop kp / (J s² + (kv + b) s + kp) (the hold adds O(h));
* peak command, final error and the L2 index from the oracle's samples.
"""

from __future__ import annotations

import math
from pathlib import Path

import control
import numpy as np
import pytest
from scipy.linalg import expm

from ctrlcheck.model import derive_plant
from ctrlcheck.simulate.core import DEFAULT_MAX_STEP, DEFAULT_TOL
from ctrlcheck.spec import load_spec
from ctrlcheck.tune.objective import parse_objective
from ctrlcheck.tune.pid import _Problem

pytestmark = pytest.mark.slow  # a numba compile of the test plant on a cold cache

J, B, H, T, STEP, LIMIT = 0.05, 0.02, 0.001, 4.0, 1.0, 1000.0

SPEC = f"""
name: joint-1dof-linear
title: One rigid joint without gravity (test)
parameters:
  J: {J}
  b: {B}
plant:
  kind: lagrangian
  coordinates: [q1]
  kinetic: 0.5*J*q1_dot**2
  potential: 0
  inputs: {{q1: tau1}}
  friction: {{q1: {{viscous: b}}}}
  limits: {{q1: {{effort: {LIMIT}}}}}
operating_points:
  home:
    coordinates: {{q1: 0}}
controllers:
  pd: {{kind: pd, Kp: [10], Kv: [1], sample_time: {H}}}
task:
  initial: {{q1: 0}}
  target: {{q1: {STEP}}}
  duration: {T}
"""

# (ωn, ζ) of the continuous loop: underdamped to nearly critical
CASES = [(8.0, 0.3), (12.0, 0.5), (10.0, 0.7), (15.0, 0.9)]


def _gains(wn: float, zeta: float) -> tuple[float, float]:
    kp = J * wn**2
    kv = 2 * zeta * wn * J - B
    return kp, kv


def _oracle(kp: float, kv: float) -> tuple[control.StateSpace, np.ndarray, np.ndarray]:
    """Discrete closed loop (exact ZOH) and its sampled error and command."""
    A = np.array([[0.0, 1.0], [0.0, -B / J]])
    Bc = np.array([[0.0], [1.0 / J]])
    M = expm(np.block([[A, Bc], [np.zeros((1, 3))]]) * H)
    Ad, Bd = M[:2, :2], M[:2, 2:]
    K = np.array([[kp, kv]])
    sys = control.ss(Ad - Bd @ K, Bd * kp, np.array([[1.0, 0.0]]), 0.0, dt=H)
    n = round(T / H)
    x = np.zeros(2)
    e, u = np.empty(n + 1), np.empty(n)
    for k in range(n + 1):
        e[k] = STEP - x[0]
        if k < n:
            u[k] = kp * e[k] - kv * x[1]
            x = Ad @ x + (Bd * u[k]).ravel()
    return sys, e, u


@pytest.fixture(scope="module")
def problem(tmp_path_factory: pytest.TempPathFactory) -> _Problem:
    path = Path(tmp_path_factory.mktemp("spec")) / "joint.yaml"
    path.write_text(SPEC)
    spec = load_spec(path)
    prob = _Problem(spec, derive_plant(spec), kind="pd", controller="pd",
                    objective=parse_objective("settling"), constraints="local", robust=False,
                    threads=None)
    prob.tol, prob.max_step = DEFAULT_TOL, DEFAULT_MAX_STEP
    return prob


@pytest.mark.parametrize(("wn", "zeta"), CASES)
def test_indices_match_the_discrete_loop(problem: _Problem, wn: float, zeta: float) -> None:
    kp, kv = _gains(wn, zeta)
    ev = problem.evaluate([problem.gains_of(np.log10([kp, kv]))], track=False)[0]
    sys, e, u = _oracle(kp, kv)
    info = control.step_info(sys, T=np.arange(0, T + H / 2, H), SettlingTimeThreshold=0.02)
    # settling: ctrlcheck interpolates between the samples, step_info reports a sample
    assert ev.indices["settling"] == pytest.approx(info["SettlingTime"], abs=H)
    assert ev.indices["overshoot"] == pytest.approx(info["Overshoot"], abs=1e-3)
    assert ev.indices["sse"] == pytest.approx(abs(e[-1]), abs=1e-7)
    assert ev.indices["effort"] == pytest.approx(np.abs(u).max() / LIMIT, rel=1e-6)
    l2 = math.sqrt(np.trapezoid(e**2, dx=H) / T)
    assert ev.indices["l2"] == pytest.approx(l2, rel=1e-5)


@pytest.mark.parametrize(("wn", "zeta"), CASES)
def test_indices_match_the_continuous_closed_form(problem: _Problem, wn: float,
                                                  zeta: float) -> None:
    kp, kv = _gains(wn, zeta)
    ev = problem.evaluate([problem.gains_of(np.log10([kp, kv]))], track=False)[0]
    # peak of the standard second-order step response, percent of the step
    mp = 100 * math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2))
    assert ev.indices["overshoot"] == pytest.approx(mp, rel=0.03, abs=0.05)
    # settling: the error stays within the band once the envelope e^{-ζωn t}/√(1-ζ²)
    # is inside it, and not before the last crossing of the response (ζ < 1)
    envelope = math.log(1 / (0.02 * math.sqrt(1 - zeta**2))) / (zeta * wn)
    assert ev.indices["settling"] <= envelope + 2 * H
    assert ev.indices["settling"] >= 0.5 * envelope
