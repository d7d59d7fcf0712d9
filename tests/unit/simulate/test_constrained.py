"""The five-bar spherical pendulum (Alvarado, Campa & Ollervides): constrained dynamics in
independent coordinates.

The compiled kernel solves the dependent coordinates by Newton at every evaluation;
the oracle is `Plant.forward_dynamics` (the numpy reduction of Alvarado, Campa & Ollervides,
eqs. (6)-(7))
integrated by scipy's DOP853 at a tight tolerance.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ctrlcheck.simulate import simulate

ROOT = Path(__file__).resolve().parents[3]
TILT = {"delta": math.radians(5.0), "eps": math.radians(3.0)}


@pytest.fixture(scope="module")
def pendulum():
    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec import load_spec

    spec = load_spec(ROOT / "specs" / "spherical-pendulum.yaml")
    return spec, derive_plant(spec)


@pytest.fixture(scope="module")
def free_fall(pendulum):
    spec, plant = pendulum
    return simulate(plant, spec, None, initial=TILT, duration=0.3, sample_time=1e-3)


def test_matches_the_numpy_reduction_integrated_by_scipy(pendulum, free_fall) -> None:
    _spec, plant = pendulum
    tr = free_fall
    n = plant.n

    def f(_t: float, x: np.ndarray) -> np.ndarray:
        return np.concatenate([x[n:], plant.forward_dynamics(x[:n], x[n:], np.zeros(plant.m))])

    x0 = np.concatenate([tr.q[0], tr.qd[0]])
    ref = solve_ivp(f, (0.0, 0.3), x0, method="DOP853", rtol=1e-11, atol=1e-12,
                    t_eval=tr.t[::50])
    assert ref.success
    np.testing.assert_allclose(tr.q[::50], ref.y[:n].T, atol=1e-8)
    np.testing.assert_allclose(tr.qd[::50], ref.y[n:].T, atol=1e-7)
    assert tr.q[-1, 2] > TILT["delta"] + 0.01  # it is falling: the test is not trivial


def test_constraint_residual_and_energy(pendulum, free_fall) -> None:
    """|γ(ρ)| stays at Newton's tolerance; ½ q̇ᵀ (M̄ + r²Jm) q̇ + U is conserved."""
    _, plant = pendulum
    tr = free_fall
    assert tr.constraint_residual < 1e-12
    E = [0.5 * v @ plant.M(x, with_actuators=True) @ v + plant.potential(x)
         for x, v in zip(tr.q[::30], tr.qd[::30], strict=True)]
    kinetic_end = 0.5 * tr.qd[-1] @ plant.M(tr.q[-1], with_actuators=True) @ tr.qd[-1]
    assert kinetic_end > 1e-4  # J
    assert np.ptp(E) < 1e-9 * kinetic_end


def test_output_coordinate_feedback_uses_the_nonlinear_output_map(pendulum) -> None:
    """The paper's PD is written over (x, y, δ, ε): the first command is −K (h(q0) − h(q*))
    with the platform position from the five-bar's kinematics (Alvarado, Campa & Ollervides,
    sec. V)."""
    spec, plant = pendulum
    tr = simulate(plant, spec, "paper_pd", initial={"q1": 0.05, "q2": math.pi / 2 - 0.03,
                                                    "delta": 0.02, "eps": -0.01},
                  duration=0.01, substeps=1, estimate_error=False)
    c = spec.model.controllers["paper_pd"]
    K = np.array([[float(v) for v in row] for row in c.K])
    names = list(c.states)
    q0 = tr.q[0]
    q_star = np.array([0.0, math.pi / 2, 0.0, 0.0])
    z = dict(zip(["x", "y", "delta", "eps"], plant.outputs(q0) - plant.outputs(q_star),
                 strict=True))
    s = np.array([z.get(nm, 0.0) for nm in names])  # velocities are 0 at t = 0
    np.testing.assert_allclose(tr.u_cmd[0], -K @ s, rtol=1e-10)
