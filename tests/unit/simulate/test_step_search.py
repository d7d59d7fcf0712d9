"""The step-halving search on stiff plants: a numerical failure is never an instability.

Plant: the 1-DOF pendulum of specs/pendulum-1dof.yaml with g0 = 0 and m = 0, so it is
the linear J q̈ = τ − b q̇ with one fast mode λ = −b/J; the spec's PD law (Kp = 9,
Kv = 1.5, h = 2.5 ms, ZOH; its gravity compensation on the same parameters is 0) runs
on it. RK4 is stable on that mode only for |λ| dt < 2.785 (the real stability boundary
of the classical RK4), so the coarsest step the search starts with (3 substeps,
dt = 0.833 ms) diverges for b/J = 4500 1/s while 6 substeps (0.417 ms) do not.
Oracle: the exact zero-order-hold discretization of the linear plant
(scipy.linalg.expm of [[A, B], [0, 0]] h) with the same sampled law.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

from ctrlcheck.simulate import Status, simulate
from ctrlcheck.simulate.checks import results_for
from ctrlcheck.verify.result import Verdict

ROOT_SPEC = "pendulum-1dof.yaml"


@pytest.fixture(scope="module")
def pendulum():
    from tests.conftest import SPECS

    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec import load_spec

    spec = load_spec(SPECS / ROOT_SPEC)
    return spec, derive_plant(spec)


def _zoh_pd(J: float, b: float, *, h: float, n: int, q_d: float) -> np.ndarray:
    """Positions at the samples of u_k = Kp (q_d − q_k) − Kv q̇_k on J q̈ = u − b q̇, exactly."""
    Kp, Kv = 9.0, 1.5
    A = np.array([[0.0, 1.0], [0.0, -b / J]])
    blk = np.zeros((3, 3))
    blk[:2, :2], blk[1, 2] = A, 1.0 / J
    E = scipy.linalg.expm(blk * h)
    x, out = np.zeros(2), [0.0]
    for _ in range(n):
        u = Kp * (q_d - x[0]) - Kv * x[1]
        x = E[:2, :2] @ x + E[:2, 2] * u
        out.append(x[0])
    return np.array(out)


def test_coarsest_step_diverges_but_the_search_goes_on(pendulum):
    spec, plant = pendulum
    J, b = 1e-3, 4.5
    assert (b / J) * (2.5e-3 / 3) > 2.785 > (b / J) * (2.5e-3 / 6)  # the premise
    params = {"m": 0.0, "Ir": J, "b": b, "g0": 0.0}
    coarse = simulate(plant, spec, "pd", duration=0.2, params=params, substeps=3,
                      controller_params=params,
                      estimate_error=False)
    assert coarse.status is Status.DIVERGED  # what the old search stopped on
    traj = simulate(plant, spec, "pd", duration=0.2, params=params, controller_params=params)
    assert traj.status is Status.OK
    assert traj.substeps >= 6 and traj.error_estimate <= traj.tolerance
    exact = _zoh_pd(J, b, h=traj.sample_time, n=len(traj.t) - 1, q_d=math.pi / 2)
    np.testing.assert_allclose(traj.q[:, 0], exact, atol=10 * traj.tolerance)


def test_unresolvable_stiffness_is_inaccurate_and_decides_nothing(pendulum):
    """b/J = 1e6 1/s: RK4 is unstable even at 256 substeps of 2.5 ms; the sampled loop is not."""
    spec, plant = pendulum
    J, b = 3e-6, 3.0
    assert (b / J) * (2.5e-3 / 256) > 2.785
    # the sampled loop is stable: the fast mode is gone within a period (e^(−2500)), so
    # q̇ₖ₊₁ = uₖ / b and the velocity loop's factor is Kv / b = 0.5 < 1; the oracle agrees
    exact = _zoh_pd(J, b, h=2.5e-3, n=400, q_d=math.pi / 2)
    assert np.all(np.isfinite(exact)) and abs(exact[-1]) < 10
    params = {"m": 0.0, "Ir": J, "b": b, "g0": 0.0}
    traj = simulate(plant, spec, "pd", duration=1.0, params=params, controller_params=params)
    assert traj.status is Status.INACCURATE
    assert any("numerical failure" in n for n in traj.notes)
    res = results_for(traj, "pd")
    assert res and all(r.verdict is Verdict.INCONCLUSIVE for r in res)


def test_a_physical_divergence_is_still_diverged(pendulum):
    """Negative damping b = −5 (J = 1): the loop really escapes; both step sizes agree on when.

    Oracle: the exact ZOH recursion (with the spec's ±15 N m saturation) leaves ±1e6 at the
    same sample as the simulator's run stops.
    """
    spec, plant = pendulum
    params = {"m": 0.0, "Ir": 1.0, "b": -5.0, "g0": 0.0}
    traj = simulate(plant, spec, "pd", duration=10.0, params=params, controller_params=params)
    assert traj.status is Status.DIVERGED
    assert traj.error_estimate <= traj.tolerance  # the halving reproduced the escape
    h = traj.sample_time
    blk = np.zeros((3, 3))
    blk[:2, :2], blk[1, 2] = [[0.0, 1.0], [0.0, 5.0]], 1.0
    E = scipy.linalg.expm(blk * h)
    x, stop = np.zeros(2), None
    for k in range(1, 4001):
        u = float(np.clip(9.0 * (math.pi / 2 - x[0]) - 1.5 * x[1], -15.0, 15.0))
        x = E[:2, :2] @ x + E[:2, 2] * u
        if not (abs(x[0]) < 1e6 and abs(x[1]) < 1e6):
            stop = k - 1  # the last sample recorded before the escape
            break
    assert stop is not None
    assert abs(round(traj.t[-1] / h) - stop) <= 1
    assert not any("numerical failure" in n for n in traj.notes)
    # a run that stopped early did not complete the task: the fraction is of the task's 10 s
    done = next(r for r in results_for(traj, "pd") if r.check_id == "simulate.pd.completed")
    assert done.verdict is Verdict.FAIL
    assert done.measured == pytest.approx(traj.t[-1] / 10.0, rel=1e-12)
    assert done.measured < 1.0
