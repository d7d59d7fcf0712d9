"""The Pinocchio rigid-body backend against independent oracles.

* URDF plants against a Pinocchio model built separately from the same file
  (`pin.buildModelFromUrdf`): M by CRBA, g, the Coriolis vector from
  `nonLinearEffects` − g, Ṁ = C_pin + C_pinᵀ (Pinocchio's own Coriolis matrix),
  and the Christoffel C by polarization of the Coriolis vector
  (C(q, x) y = ½[c(x + y) − c(x) − c(y)], exact for a quadratic form).
* The Puma 560 (standard DH, motors) against roboticstoolbox-python's Puma560 model.
* Modified DH against the closed form of a planar 2R arm (Spong, Hutchinson &
  Vidyasagar 2006, sec. 7.3.1) plus G² Jm on the diagonal.
* Standard DH through Pinocchio against the sympy Euler-Lagrange derivation of the
  same spec.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec, load_spec_text

pin = pytest.importorskip("pinocchio")

ROOT = Path(__file__).parents[3]
ROBOTS = ROOT / "specs" / "robots"
GOOD = ROOT / "tests" / "data" / "specs" / "good"
RTOL = 1e-10


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / max(1e-300, np.abs(b).max()))


def _points(n: int, count: int = 8, seed: int = 3) -> list[tuple[np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    return [(rng.uniform(-np.pi, np.pi, n), rng.normal(size=n)) for _ in range(count)]


@pytest.mark.parametrize("name,urdf", [("ur5", "ur5_robot.urdf")])
def test_urdf_plant_matches_independent_pinocchio(name, urdf):
    plant = derive_plant(load_spec(ROBOTS / f"{name}.yaml"))
    model = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / urdf))
    data = model.createData()
    assert plant.coordinates == tuple(model.names[i] for i in range(1, model.njoints))
    for q, qd in _points(plant.n):
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        g = pin.computeGeneralizedGravity(model, data, q)

        def cor(v, q=q, g=g):
            return pin.nonLinearEffects(model, data, q, v) - g

        Cp = pin.computeCoriolisMatrix(model, data, q, qd).copy()
        assert _rel(plant.M(q), M) < RTOL
        assert _rel(plant.g(q), g) < RTOL
        assert _rel(plant.C(q, qd) @ qd, cor(qd)) < RTOL
        assert _rel(plant.M_dot(q, qd), Cp + Cp.T) < 1e-9
        y = np.random.default_rng(7).normal(size=plant.n)
        christoffel_xy = 0.5 * (cor(qd + y) - cor(qd) - cor(y))
        assert _rel(plant.C_christoffel(q, qd) @ y, christoffel_xy) < 1e-9
        N = plant.M_dot(q, qd) - 2 * plant.C(q, qd)
        assert np.abs(N + N.T).max() <= 1e-9 * max(1.0, np.abs(plant.M_dot(q, qd)).max())


def test_panda_locked_fingers_is_the_arm_block_of_the_full_model():
    plant = derive_plant(load_spec(ROBOTS / "panda.yaml"))
    model = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / "panda.urdf"))
    data = model.createData()
    assert plant.n == 7 and model.nq == 9
    for q, _ in _points(7):
        qf = np.concatenate([q, [0.0, 0.0]])
        M = pin.crba(model, data, qf)
        M = np.triu(M) + np.triu(M, 1).T
        assert _rel(plant.M(q), M[:7, :7]) < RTOL
        assert _rel(plant.g(q), pin.computeGeneralizedGravity(model, data, qf)[:7]) < RTOL
    # effort limits and damping read from the URDF (<limit effort>, <dynamics damping>)
    np.testing.assert_allclose(plant.input_limits, [87, 87, 87, 87, 12, 12, 12])
    np.testing.assert_allclose(plant.friction["viscous"], 0.003)


def test_puma560_matches_roboticstoolbox():
    rtb = pytest.importorskip("roboticstoolbox")
    plant = derive_plant(load_spec(ROBOTS / "puma560.yaml"))
    robot = rtb.models.DH.Puma560()
    for q, qd in _points(6):
        assert _rel(plant.M(q), robot.inertia(q)) < RTOL  # includes G² Jm (negative G1)
        assert _rel(plant.g(q), robot.gravload(q)) < RTOL
        assert _rel(plant.C(q, qd) @ qd, robot.coriolis(q, qd) @ qd) < RTOL


def test_modified_dh_against_planar_closed_form():
    spec = load_spec(GOOD / "planar-2link-mdh.yaml")
    plant = derive_plant(spec)
    assert plant.chain is not None
    p = spec.nominal
    m1, m2, l1, lc1, lc2 = p["m1"], p["m2"], p["l1"], p["lc1"], p["lc2"]
    I1, I2, g0 = p["I1"], p["I2"], 9.81
    rotor = np.array([40.0**2 * 1.5e-4, 25.0**2 * 1.0e-4])  # G² Jm, G1 = −40
    for q, qd in _points(2):
        c2, s2 = np.cos(q[1]), np.sin(q[1])
        M = np.array([
            [m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2) + I1 + I2,
             m2 * (lc2**2 + l1 * lc2 * c2) + I2],
            [m2 * (lc2**2 + l1 * lc2 * c2) + I2, m2 * lc2**2 + I2]]) + np.diag(rotor)
        h = -m2 * l1 * lc2 * s2
        Cqd = np.array([h * (2 * qd[0] * qd[1] + qd[1] ** 2), -h * qd[0] ** 2])
        g = np.array([(m1 * lc1 + m2 * l1) * g0 * np.cos(q[0])
                      + m2 * lc2 * g0 * np.cos(q[0] + q[1]),
                      m2 * lc2 * g0 * np.cos(q[0] + q[1])])
        assert _rel(plant.M(q), M) < RTOL
        assert _rel(plant.C(q, qd) @ qd, Cqd) < RTOL
        assert _rel(plant.g(q), g) < RTOL


def test_motor_inertia_on_the_diagonal_only():
    text = (GOOD / "planar-2link-mdh.yaml").read_text()
    with_m = derive_plant(load_spec_text(text))
    without = derive_plant(load_spec_text(
        text.replace("      motor: {inertia: 1.5e-4, ratio: -40}\n", "")
            .replace("      motor: {inertia: 1.0e-4, ratio: 25}\n", "")))
    q = np.array([0.4, -1.1])
    np.testing.assert_allclose(with_m.M(q) - without.M(q),
                               np.diag([1600 * 1.5e-4, 625 * 1.0e-4]), rtol=0, atol=1e-14)


@pytest.mark.slow
@pytest.mark.parametrize("path", [GOOD / "anthropomorphic-3dof-test.yaml",
                                  ROOT / "specs" / "cartesian-3dof.yaml"],
                         ids=["revolute", "prismatic"])
def test_standard_dh_pinocchio_matches_sympy_derivation(path):
    text = path.read_text()
    assert "backend" not in text
    sym = derive_plant(load_spec_text(text), use_cache=False)
    num = derive_plant(load_spec_text(text.replace("kind: serial_dh",
                                                   "kind: serial_dh\n  backend: pinocchio")))
    assert sym.chain is None and num.chain is not None
    for q, qd in _points(3):
        q = q / 6 + 0.25 if "cartesian" in path.name else q  # inside the 0..0.5 m travel
        assert _rel(num.M(q), sym.M(q)) < RTOL
        assert _rel(num.g(q), sym.g(q)) < RTOL
        assert _rel(num.C(q, qd), sym.C(q, qd)) < RTOL
        assert _rel(num.g_full_jacobian(q), sym.g_full_jacobian(q)) < RTOL


def _ur5_text(extra: str) -> str:
    return ("name: ur5-variant\nplant:\n  kind: urdf\n"
            f"  file: {ROBOTS / 'urdf' / 'ur5_robot.urdf'}\n" + extra)


def test_base_rotation_rotates_gravity_and_leaves_M():
    """A base rotation R is the same as gravity Rᵀ g0 in the unrotated base."""
    r, p, y = 0.3, -0.5, 1.1
    based = derive_plant(load_spec_text(_ur5_text(f"  base: {{xyz: [0.1, 0.2, 0.3], "
                                                  f"rpy: [{r}, {p}, {y}]}}\n")))
    model = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / "ur5_robot.urdf"))
    R = pin.rpy.rpyToMatrix(r, p, y)  # Pinocchio's own roll-pitch-yaw
    model.gravity.linear = R.T @ np.array([0, 0, -9.81])
    data = model.createData()
    for q, _ in _points(6):
        M = pin.crba(model, data, q)
        assert _rel(based.M(q), np.triu(M) + np.triu(M, 1).T) < RTOL
        assert _rel(based.g(q), pin.computeGeneralizedGravity(model, data, q)) < RTOL


def test_tool_payload_on_the_last_link():
    tool = "  tool: {mass: 1.5, com: [0.01, 0.02, 0.1], inertia: [0.003, 0.004, 0.002, 0, 0, 0]}\n"
    plant = derive_plant(load_spec_text(_ur5_text(tool)))
    model = pin.buildModelFromUrdf(str(ROBOTS / "urdf" / "ur5_robot.urdf"))
    model.appendBodyToJoint(model.njoints - 1, pin.Inertia(
        1.5, np.array([0.01, 0.02, 0.1]), np.diag([0.003, 0.004, 0.002])), pin.SE3.Identity())
    data = model.createData()
    for q, _ in _points(6):
        M = pin.crba(model, data, q)
        assert _rel(plant.M(q), np.triu(M) + np.triu(M, 1).T) < RTOL
        assert _rel(plant.g(q), pin.computeGeneralizedGravity(model, data, q)) < RTOL


def test_puma_motor_friction_reflected_like_roboticstoolbox():
    """Joint-side viscous G²·B and Coulomb |G|·Tc (roboticstoolbox `Link.friction`)."""
    rtb = pytest.importorskip("roboticstoolbox")
    plant = derive_plant(load_spec(ROBOTS / "puma560.yaml"))
    links = rtb.models.DH.Puma560().links
    np.testing.assert_allclose(plant.friction["viscous"], [lk.B * lk.G**2 for lk in links],
                               rtol=1e-12)
    # the spec uses the mean of Corke's asymmetric |Tc+|, |Tc-|
    np.testing.assert_allclose(plant.friction["coulomb"],
                               [abs(lk.G) * np.mean(np.abs(lk.Tc)) for lk in links], rtol=1e-3)


def test_with_params_rebuilds_the_chain_like_an_edited_spec():
    text = (GOOD / "planar-2link-mdh.yaml").read_text()
    plant = derive_plant(load_spec_text(text)).with_params(m2=1.7, l1=0.5)
    edited = derive_plant(load_spec_text(text.replace("  m2: 0.8", "  m2: 1.7")
                                         .replace("  l1: 0.45", "  l1: 0.5")))
    for q, qd in _points(2):
        assert _rel(plant.M(q), edited.M(q)) < 1e-14
        assert _rel(plant.C(q, qd), edited.C(q, qd)) < 1e-14
        assert _rel(plant.g(q), edited.g(q)) < 1e-14


def test_spatial_modified_dh_matches_roboticstoolbox():
    """A 4-joint spatial chain in Craig's convention against roboticstoolbox's RevoluteMDH."""
    rtb = pytest.importorskip("roboticstoolbox")
    rng = np.random.default_rng(11)
    rows, links = [], []
    for i in range(4):
        a, d = (float(x) for x in rng.uniform(0.05, 0.4, 2))
        alpha = float(rng.choice([0.0, np.pi / 2, -np.pi / 2, 0.3]))
        off = float(rng.uniform(-0.5, 0.5))
        m = float(rng.uniform(0.5, 3))
        r = [float(x) for x in rng.uniform(-0.1, 0.1, 3)]
        inertia = [float(x) for x in rng.uniform(0.01, 0.05, 3)] + [0.001, -0.002, 0.0015]
        Jm, G = 1e-4 * (i + 1), float(rng.choice([-50.0, 80.0]))
        rows.append(f"    - {{name: q{i + 1}, type: revolute, dh: {{a: {a!r}, alpha: {alpha!r}, "
                    f"d: {d!r}, offset: {off!r}}}, mass: {m!r}, com: {r!r}, "
                    f"inertia: {inertia!r}, motor: {{inertia: {Jm!r}, ratio: {G!r}}}}}")
        links.append(rtb.RevoluteMDH(a=a, alpha=alpha, d=d, offset=off, m=m, r=r,
                                     I=inertia, Jm=Jm, G=G))
    text = ("name: mdh-4\nplant:\n  kind: serial_dh\n  dh_convention: modified\n"
            "  gravity: [0, 0, -9.81]\n  joints:\n" + "\n".join(rows) + "\n")
    plant = derive_plant(load_spec_text(text))
    robot = rtb.DHRobot(links)
    for q, qd in _points(4):
        assert _rel(plant.M(q), robot.inertia(q)) < RTOL
        assert _rel(plant.g(q), robot.gravload(q)) < RTOL
        assert _rel(plant.C(q, qd) @ qd, robot.coriolis(q, qd) @ qd) < RTOL


def test_dh_tool_payload_matches_roboticstoolbox():
    """A point payload on the Puma's last link frame (roboticstoolbox `DHRobot.payload`)."""
    rtb = pytest.importorskip("roboticstoolbox")
    text = (ROBOTS / "puma560.yaml").read_text().replace(
        "  gravity: [0, 0, -9.81]\n",
        "  gravity: [0, 0, -9.81]\n  tool: {mass: 2.5, com: [0.02, -0.01, 0.1]}\n", 1)
    plant = derive_plant(load_spec_text(text))
    robot = rtb.models.DH.Puma560()
    robot.payload(2.5, [0.02, -0.01, 0.1])
    for q, qd in _points(6):
        assert _rel(plant.M(q), robot.inertia(q)) < RTOL
        assert _rel(plant.g(q), robot.gravload(q)) < RTOL
        assert _rel(plant.C(q, qd) @ qd, robot.coriolis(q, qd) @ qd) < RTOL


def test_continuous_joint_is_a_limit_free_revolute():
    """Pinocchio's own continuous joint (q as cos, sin) is the oracle."""
    urdf = ROOT / "tests" / "data" / "urdf" / "two-link-continuous.urdf"
    plant = derive_plant(load_spec_text(
        f"name: two-link\nplant:\n  kind: urdf\n  file: {urdf}\n"))
    assert plant.coordinates == ("spin", "elbow")
    assert plant.symbolic.position_limits[0] is None
    model = pin.buildModelFromUrdf(str(urdf))
    assert model.nq == 3 and model.nv == 2  # spin: (cos q, sin q)
    data = model.createData()
    for q, qd in _points(2):
        qp = np.array([np.cos(q[0]), np.sin(q[0]), q[1]])
        M = pin.crba(model, data, qp)
        M = np.triu(M) + np.triu(M, 1).T
        g = pin.computeGeneralizedGravity(model, data, qp)
        assert _rel(plant.M(q), M) < RTOL
        assert _rel(plant.g(q), g) < RTOL
        assert _rel(plant.C(q, qd) @ qd, pin.nonLinearEffects(model, data, qp, qd) - g) < RTOL
    np.testing.assert_allclose(plant.input_limits, [np.nan, 30.0])
