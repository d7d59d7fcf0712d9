"""Runs outside their error tolerance are not ok; joint stops and velocity limits.

Oracles: the step-halving estimate cannot fall below double rounding, so a tolerance of
1e-16 rad can never be met (the run must not be called ok, and nothing may pass on it); a
rigid stop is a bound the position can never cross, and a joint that falls onto it under
gravity ends at rest on it; a velocity limit far below the speed of a 45° step must fail.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ctrlcheck.simulate import Status, simulate
from ctrlcheck.simulate.checks import results_for
from ctrlcheck.verify.result import Verdict


class Limited:
    """The arm with numeric joint limits (as the model stage's rigid-body plants give)."""

    def __init__(self, plant: Any, position: Any = None, velocity: Any = None) -> None:
        self._plant = plant
        self.joint_position_limits = position
        self.joint_velocity_limits = velocity

    def __getattr__(self, name: str) -> Any:
        return getattr(self._plant, name)

    def with_params(self, **values: float) -> Limited:
        return Limited(self._plant.with_params(**values), self.joint_position_limits,
                       self.joint_velocity_limits)


def test_a_run_outside_its_tolerance_is_not_ok_and_decides_nothing(arm) -> None:
    spec, plant = arm
    traj = simulate(plant, spec, "pd", duration=0.2, tol=1e-16)
    assert traj.error_estimate > traj.tolerance
    assert traj.status is Status.INACCURATE
    res = {r.check_id: r for r in results_for(traj, "pd")}
    assert res["simulate.pd.integration_error"].verdict is Verdict.FAIL
    others = [r for k, r in res.items() if k != "simulate.pd.integration_error"]
    assert others and all(r.verdict is Verdict.INCONCLUSIVE for r in others)


def test_a_run_within_its_tolerance_is_ok(arm) -> None:
    spec, plant = arm
    traj = simulate(plant, spec, "pd", duration=0.2)
    assert traj.error_estimate <= traj.tolerance and traj.status is Status.OK


def test_the_arm_falls_onto_its_stop_and_rests_there(arm) -> None:
    spec, plant = arm
    lo = 0.4
    limited = Limited(plant, position=[[lo, 3.0], [-3.0, 3.0]])
    traj = simulate(limited, spec, None, duration=2.0, initial={"q1": 1.2, "q2": 0.0},
                    friction="viscous")
    assert traj.q[:, 0].min() >= lo  # never past the stop
    assert traj.stop_contacts > 0
    assert traj.q[-1, 0] - lo < 1e-3
    assert abs(traj.qd[-1, 0]) < 1e-3  # at rest on it (joint 2 still swings)
    free = simulate(plant, spec, None, duration=2.0, initial={"q1": 1.2, "q2": 0.0},
                    friction="viscous")
    assert free.q[:, 0].min() < lo  # without the stop it swings through


def test_velocity_limit_fails_when_exceeded_and_passes_when_not(arm) -> None:
    spec, plant = arm
    slow = simulate(Limited(plant, velocity=[0.05, 0.05]), spec, "pd", duration=1.0)
    res = {r.check_id: r for r in results_for(slow, "pd")}
    r = res["simulate.pd.peak_velocity.q2"]
    assert r.verdict is Verdict.FAIL and r.margin < 0
    assert r.measured == float(np.abs(slow.qd[:, 1]).max())
    fast = simulate(Limited(plant, velocity=[100.0, 100.0]), spec, "pd", duration=1.0)
    res = {r.check_id: r for r in results_for(fast, "pd")}
    assert res["simulate.pd.peak_velocity.q1"].verdict is Verdict.PASS
