"""Pérez Méndez 2022, chapter 4: PD vs PID vs hyperbolic PID on the 3-DOF anthropomorphic arm.

Source: Pérez Méndez 2022 (B.Eng. thesis on nonlinear PID control, BUAP), ch. 4: gains of
"Tabla 4.2" (sec. 4.1; the chapter numbers two different tables 4.2, the second
being the PD settling times, and two equations (4.2), the gain condition and the
L2 index of sec. 4.5), torque limits of Tabla 4.1, task q(0) = 0 -> q_d = [45, 45,
90] deg, T = 10 s, h = 2.5 ms. Published results: settling times Tablas 4.2, 4.4,
4.7; steady-state errors Tablas 4.3, 4.5, 4.8; hyperbolic-PID overshoot Tabla 4.6;
steady-state torques sec. 4.2-4.4; L2 = 23.1213, 19.7275, 19.6973 (sec. 4.5).

The thesis does not publish the robot's masses or inertias; the spec
(specs/anthropomorphic-3dof.yaml) assumes them, fitted only to the measured
steady-state torques. So the comparison is of orderings and magnitudes, not of
digits: what must agree is what does not depend on the unknown masses.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
#: sec. 4.5: L2[q̃] of eq. (4.2) over T = 10 s, in degrees
THESIS_L2 = {"pd": 23.1213, "pid": 19.7275, "pid_tanh": 19.6973}
#: steady-state torques of sec. 4.2-4.4 (N m)
THESIS_TAU_SS = {"pd": [0.0, 12.5301, 0.7267], "pid": [0.0, 12.5341, 0.7245],
                 "pid_tanh": [0.0, 12.5331, 0.7251]}
#: largest settling time in Tablas 4.2, 4.4, 4.7 (s)
THESIS_MAX_SETTLING = 4.0


@pytest.fixture(scope="module")
def runs():
    os.environ.setdefault("CTRLCHECK_SIM_CACHE_DIR", str(
        Path(tempfile.gettempdir()) / f"ctrlcheck-sim-test-{os.getuid()}"))
    from ctrlcheck.model import derive_plant
    from ctrlcheck.simulate import simulate
    from ctrlcheck.spec import load_spec

    spec = load_spec(ROOT / "specs" / "anthropomorphic-3dof.yaml")
    plant = derive_plant(spec)
    return {c: simulate(plant, spec, c) for c in ("pd", "pid", "pid_tanh")}


def test_task_and_sampling_are_the_thesis(runs) -> None:
    for tr in runs.values():
        assert tr.sample_time == 0.0025 and tr.metrics.duration == pytest.approx(10.0)
        np.testing.assert_allclose(np.degrees(tr.q_ref[0]), [45, 45, 90])
        assert tr.error_estimate < 1e-9


def test_l2_ordering_and_magnitude(runs) -> None:
    """PD > PID > hyperbolic PID as in sec. 4.5; each within 40 % of the thesis value."""
    l2 = {c: tr.metrics.l2_deg for c, tr in runs.items()}
    assert l2["pd"] > l2["pid"] > l2["pid_tanh"]
    for c, v in l2.items():
        assert 0.6 < v / THESIS_L2[c] < 1.2, (c, v)


def test_steady_state_torque_is_the_gravity_torque_the_thesis_measured(runs) -> None:
    """At rest τ = g(q_d) (+ Kp q̃ → 0): the measured [0, 12.53, 0.727] N m within 0.5 %."""
    for c, tr in runs.items():
        np.testing.assert_allclose(tr.u[-1], THESIS_TAU_SS[c], rtol=5e-3, atol=1e-3)


def test_all_joints_settle_within_the_thesis_worst_case(runs) -> None:
    for tr in runs.values():
        assert max(tr.metrics.settling_time) < THESIS_MAX_SETTLING


def test_only_the_hyperbolic_pid_overshoots_noticeably(runs) -> None:
    """Sec. 4.2-4.4: no overshoot with PD and PID, small overshoot with the hyperbolic PID
    (Tabla 4.6: 2.97, 2.93, 2.46 %). Here too it is the largest by far, but much larger
    (27 % shoulder, 43 % elbow): its derivative term Kv s(α q̇) saturates at Kv, so
    damping fades at the elbow's speed (640 deg/s here against 275 deg/s measured)."""
    worst = {c: max(tr.metrics.overshoot) for c, tr in runs.items()}
    assert worst["pd"] < 0.1 and worst["pid"] < 2.0
    assert worst["pid_tanh"] > 10 * worst["pid"]


def test_the_elbow_saturates_at_the_start(runs) -> None:
    """The thesis says the gains keep every motor below its limit; at t = 0 the PD and PID ask
    kp3 · 90° = 4 · π/2 = 6.28 N m of the 4 N m elbow (Tabla 4.1), so it saturates."""
    for c in ("pd", "pid"):
        tr = runs[c]
        np.testing.assert_allclose(tr.u_cmd[0, 2], 4 * np.pi / 2, rtol=1e-12)
        assert tr.u[0, 2] == 4.0
        assert 0 < tr.metrics.time_in_saturation[2] < 0.1
