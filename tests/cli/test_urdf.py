"""`ctrlcheck model`, `check-spec`, `linearize`, `tune`, `bounds` on URDF plants (URDF joint names).

The oracle is a Pinocchio model built here from the same URDF file with
`pin.buildModelFromUrdf`, independently of ctrlcheck's spec and model stages.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app

pin = pytest.importorskip("pinocchio")
ROBOTS = Path(__file__).parents[2] / "specs" / "robots"


def test_model_at_urdf_joint_names_matches_pinocchio():
    at = {"shoulder_pan_joint": 0.1, "shoulder_lift_joint": -1.2, "elbow_joint": 1.0,
          "wrist_1_joint": 0.3, "wrist_2_joint": -0.4, "wrist_3_joint": 0.5}
    r = CliRunner().invoke(app, ["model", str(ROBOTS / "ur5.yaml"), "--json", "--at",
                                 ",".join(f"{k}={v}" for k, v in at.items())])
    assert r.exit_code == 0, r.stderr
    out = json.loads(r.stdout)
    model = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / "ur5_robot.urdf"))
    data = model.createData()
    names = [model.names[i] for i in range(1, model.njoints)]
    assert out["coordinates"] == names
    q = np.array([at[n] for n in names])
    M = pin.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    np.testing.assert_allclose(out["M"], M, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(out["g"], pin.computeGeneralizedGravity(model, data, q),
                               rtol=1e-10, atol=1e-12)


def test_unknown_coordinate_in_at_is_usage_error():
    r = CliRunner().invoke(app, ["model", str(ROBOTS / "ur5.yaml"), "--at", "q1=0.1"])
    assert r.exit_code == 2 and "q1" in r.stderr


@pytest.mark.parametrize("name", ["ur5", "panda", "puma560"])
def test_bundled_robot_specs_pass_check_spec(name):
    r = CliRunner().invoke(app, ["check-spec", str(ROBOTS / f"{name}.yaml"), "--samples", "16"])
    assert r.exit_code == 0, (r.stdout, r.stderr)


def test_linearize_panda_ready_is_controllable():
    r = CliRunner().invoke(app, ["linearize", str(ROBOTS / "panda.yaml"), "--point", "ready"])
    assert r.exit_code == 0, r.stderr
    assert "linear.controllable" in r.stdout


@pytest.mark.slow
def test_tune_pid_on_a_numeric_plant_never_claims_certified_conditions():
    """Searched constants design the gains; conditions needing certified ones stay inconclusive."""
    # --objective margins: the conditions tuner (the default tuner optimizes performance)
    r = CliRunner().invoke(app, ["tune", str(ROBOTS / "ur5.yaml"), "--method", "pid",
                                 "--controller", "pid", "--objective", "margins", "--json"])
    assert r.exit_code == 0, r.stderr
    assert "searched, not certified" in r.stderr
    res = {x["check_id"]: x["verdict"] for x in json.loads(r.stdout)["results"]}
    for cid in ("kp_condition", "kv_condition", "task_in_region"):
        assert res[f"pid.pid.{cid}"] == "inconclusive"


def test_bounds_on_a_7_joint_urdf_reports_searched_values_only():
    r = CliRunner().invoke(app, ["bounds", str(ROBOTS / "panda.yaml"), "--json"])
    assert r.exit_code in (0, 3), r.stderr
    data = json.loads(r.stdout)
    text = json.dumps(data)
    assert "no guaranteed bound" in text
