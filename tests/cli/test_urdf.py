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


def _oracle_mass_matrix(name: str):
    """M(q) of a bundled robot from a library independent of ctrlcheck's model stage."""
    if name == "puma560":  # standard DH with drive trains: roboticstoolbox adds G² Jm
        rtb = pytest.importorskip("roboticstoolbox")
        robot = rtb.models.DH.Puma560()
        return [f"q{i}" for i in range(1, 7)], robot.inertia
    urdf = {"ur5": "ur5_robot.urdf", "panda": "panda.urdf"}[name]
    model = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / urdf))
    if name == "panda":  # the spec locks both fingers at 0
        fingers = [model.getJointId(f"panda_finger_joint{i}") for i in (1, 2)]
        model = pin.buildReducedModel(model, fingers, pin.neutral(model))
    data = model.createData()

    def mass(q):
        M = pin.crba(model, data, np.asarray(q, dtype=float))
        return np.triu(M) + np.triu(M, 1).T

    return [model.names[i] for i in range(1, model.njoints)], mass


@pytest.mark.parametrize("name", ["ur5", "panda", "puma560"])
def test_bundled_robot_specs_pass_check_spec(name):
    """Every model property check passes, and the smallest eigenvalue of M the sampler
    reports is the one Pinocchio (URDF) or roboticstoolbox (Puma 560) computes at the
    configuration the check names."""
    r = CliRunner().invoke(app, ["check-spec", str(ROBOTS / f"{name}.yaml"), "--samples", "16",
                                 "--json"])
    assert r.exit_code == 0, (r.stdout, r.stderr)
    spec = json.loads(r.stdout)["specs"][0]
    res = {x["check_id"]: x for x in spec["results"]}
    assert {"model.M_symmetric", "model.M_positive_definite", "model.skew_symmetry",
            "model.gravity_gradient"} <= set(res)
    assert all(x["verdict"] == "pass" and x["status"] == "ok" for x in res.values())
    pd = res["model.M_positive_definite"]
    assert pd["details"]["samples"] == 16
    names, mass = _oracle_mass_matrix(name)
    at = pd["details"]["at"]
    assert list(at) == names
    lam = np.linalg.eigvalsh(mass([at[n] for n in names])).min()
    assert pd["measured"] == pytest.approx(lam, rel=1e-8)
    assert pd["measured"] > 0 and pd["margin"] == pd["measured"] - pd["bound"]


def test_linearize_panda_ready_is_controllable():
    """A and B at Franka's "ready" pose against Pinocchio's forward dynamics built here.

    At rest with u* = g(q*) the linearization is A = [[0, I], [−M⁻¹ ∂g/∂q, −M⁻¹ D]],
    B = [[0], [M⁻¹]] (the Coriolis terms and ∂M⁻¹/∂q (u* − g) vanish there); ∂g/∂q is taken
    by central differences of `pin.computeGeneralizedGravity` on the model with the fingers
    locked (`pin.buildReducedModel`), D is the URDF's joint damping. B's lower block is
    invertible, so the pair is controllable (rank 14).
    """
    r = CliRunner().invoke(app, ["linearize", str(ROBOTS / "panda.yaml"), "--point", "ready",
                                 "--json"])
    assert r.exit_code == 0, r.stderr
    out = json.loads(r.stdout)
    full = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / "panda.urdf"))
    fingers = [full.getJointId(f"panda_finger_joint{i}") for i in (1, 2)]
    model = pin.buildReducedModel(full, fingers, pin.neutral(full))
    data = model.createData()
    names = [model.names[i] for i in range(1, model.njoints)]
    n = len(names)
    assert out["states"] == names + [f"{c}_dot" for c in names]
    q = np.array(out["x0"][:n])
    np.testing.assert_allclose(q, [0, -0.785, 0, -2.356, 0, 1.571, 0.785])  # the spec's pose
    np.testing.assert_allclose(out["u0"], pin.computeGeneralizedGravity(model, data, q),
                               rtol=1e-9, atol=1e-9)
    M = pin.crba(model, data, q)
    Minv = np.linalg.inv(np.triu(M) + np.triu(M, 1).T)
    eps = 1e-6
    dg = np.column_stack([
        (pin.computeGeneralizedGravity(model, data, q + eps * e)
         - pin.computeGeneralizedGravity(model, data, q - eps * e)) / (2 * eps)
        for e in np.eye(n)])
    D = np.diag(np.asarray(model.damping, dtype=float))
    assert np.all(np.diag(D) == 0.003)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ dg, -Minv @ D]])
    B = np.vstack([np.zeros((n, n)), Minv])
    np.testing.assert_allclose(out["A"], A, rtol=1e-6, atol=1e-6 * np.abs(A).max())
    np.testing.assert_allclose(out["B"], B, rtol=1e-9, atol=1e-9 * np.abs(B).max())
    assert out["controllable"] is True and out["controllability"]["rank"] == 2 * n
    ctrb = np.hstack([np.linalg.matrix_power(A, k) @ B for k in range(2)])
    assert np.linalg.matrix_rank(ctrb) == 2 * n
    assert {x["check_id"]: x["verdict"] for x in out["results"]}["linear.controllable"] == "pass"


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


@pytest.mark.slow
def test_bounds_on_a_7_joint_urdf_reports_searched_values_only():
    """Searched values are Pinocchio's numbers at the configurations reported; the geometric
    upper bounds dominate M(q) at random configurations of the URDF's joint ranges."""
    r = CliRunner().invoke(app, ["bounds", str(ROBOTS / "panda.yaml"), "--json"])
    assert r.exit_code in (0, 3), r.stderr
    data = json.loads(r.stdout)
    text = json.dumps(data)
    assert "no guaranteed bound" in text
    names, mass = _oracle_mass_matrix("panda")
    full = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / "panda.urdf"))
    lo = {n: full.lowerPositionLimit[full.idx_qs[full.getJointId(n)]] for n in names}
    hi = {n: full.upperPositionLimit[full.idx_qs[full.getJointId(n)]] for n in names}
    assert data["domain"] == {n: [pytest.approx(lo[n]), pytest.approx(hi[n])] for n in names}
    det = data["details"]

    def M_at(key):
        at = det[key]["at"]
        assert all(lo[n] <= at[n] <= hi[n] for n in names), key
        return mass([at[n] for n in names])

    assert data["lambda_min_M"]["lower"] is None  # searched: no guaranteed lower bound
    lam_min = np.linalg.eigvalsh(M_at("lambda_min_M")).min()
    assert data["lambda_min_M"]["upper"] == pytest.approx(lam_min, rel=1e-8)
    lam_max = np.linalg.eigvalsh(M_at("lambda_max_M")).max()
    assert data["lambda_max_M"]["lower"] == pytest.approx(lam_max, rel=1e-8)
    assert data["k_M"] == data["lambda_max_M"]  # ‖M‖₂ = λmax{M} for M = Mᵀ > 0
    beta = len(names) * np.abs(M_at("beta")).max()  # eq. (2.21)
    assert data["beta"]["lower"] == pytest.approx(beta, rel=1e-8)
    rng = np.random.default_rng(5)
    for _ in range(50):
        Mq = mass([rng.uniform(lo[n], hi[n]) for n in names])
        assert np.linalg.eigvalsh(Mq).max() <= data["lambda_max_M"]["upper"]
        assert len(names) * np.abs(Mq).max() <= data["beta"]["upper"]
