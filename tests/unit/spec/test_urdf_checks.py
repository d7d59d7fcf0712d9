"""URDF physics and structure validated before Pinocchio (issue 29 item 2, issue 27 item 4).

Every refusal exits 2 and names the URDF file, the line of the offending element (found
here by searching the generated text, not from ctrlcheck) and the link or joint. The
fidelity oracle is Pinocchio's own model of the same URDF (`pin.buildModelFromUrdf`).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from ctrlcheck.cli.app import app

pin = pytest.importorskip("pinocchio")

ARM = """<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.05 0.01 0.2" rpy="0.1 0 0.3"/>
      <mass value="2.0"/>
      <inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.0015" izz="0.02"/>
    </inertial>
  </link>
  <link name="fore">
    <inertial>
      <origin xyz="0.2 0 0.01" rpy="0 0.3 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="3"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.1 0 0.5" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="30" velocity="3"/>
  </joint>
</robot>
"""
FORE_MASS = '<mass value="1.2"/>'
UPPER_INERTIA = ('<inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.0015" '
                 'izz="0.02"/>')
END = "</robot>"


def _run(tmp_path: Path, urdf: str, extra: str = "", command: str = "check-spec",
         args: tuple[str, ...] = ()):
    (tmp_path / "arm.urdf").write_text(urdf)
    spec = tmp_path / "arm.yaml"
    spec.write_text(f"name: arm\nplant:\n  kind: urdf\n  file: arm.urdf\n{extra}")
    r = CliRunner().invoke(app, [command, str(spec), *args])
    return r


def _line(text: str, snippet: str) -> int:
    """1-based line of the first line containing ``snippet`` (the test's own oracle)."""
    return next(i for i, ln in enumerate(text.splitlines(), 1) if snippet in ln)


def _refused(tmp_path, urdf, snippet, *words, extra=""):
    r = _run(tmp_path, urdf, extra)
    assert r.exit_code == 2, (r.exit_code, r.stdout, r.stderr)
    assert "Traceback" not in r.stderr
    assert f"arm.urdf:{_line(urdf, snippet)}:" in r.stderr, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    return r.stderr


CASES = {
    "negative mass": (FORE_MASS, '<mass value="-1.2"/>', ("<link name='fore'>", "-1.2")),
    "mass 1e308": (FORE_MASS, '<mass value="1e308"/>', ("<link name='fore'>", "MAX_LINK_MASS")),
    "mass nan": (FORE_MASS, '<mass value="nan"/>', ("<link name='fore'>", "not a finite")),
    "negative principal moment": (UPPER_INERTIA, UPPER_INERTIA.replace('"0.03"', '"-0.03"'),
                                  ("<link name='upper'>", "positive semidefinite")),
    "zero axis": ('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>',
                  ("<joint name='elbow'", "<axis>", "length 0")),
    "nan in origin": ('<origin xyz="0.1 0 0.5" rpy="0.2 0 0"/>',
                      '<origin xyz="0.1 nan 0.5" rpy="0.2 0 0"/>',
                      ("<joint name='elbow'", "not a finite number")),
    "origin too far": ('<origin xyz="0.1 0 0.5" rpy="0.2 0 0"/>',
                       '<origin xyz="0.1 0 5e3" rpy="0.2 0 0"/>', ("MAX_URDF_LENGTH",)),
    "limits reversed": ('<limit lower="-2" upper="2" effort="30"',
                        '<limit lower="2" upper="-2" effort="30"',
                        ("<joint name='elbow'", "lower=2 is above upper=-2")),
    "negative damping": ('<axis xyz="0 1 0"/>',
                         '<axis xyz="0 1 0"/><dynamics damping="-1"/>',
                         ("<dynamics>", "damping=-1")),
    "mimic": ('<axis xyz="0 1 0"/>', '<axis xyz="0 1 0"/><mimic joint="shoulder"/>',
              ("<joint name='elbow'", "<mimic>", "mimic constraints")),
    "duplicate link": (END, '<link name="fore"/>\n' + END, ("second link named 'fore'",)),
    "duplicate joint": (END, '<joint name="elbow" type="fixed"><parent link="fore"/>'
                        '<child link="fore"/></joint>\n' + END, ("second joint named 'elbow'",)),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_urdf_is_exit_2_with_the_urdf_line(tmp_path, case):
    old, new, words = CASES[case]
    assert old in ARM
    _refused(tmp_path, ARM.replace(old, new, 1), new.splitlines()[0], *words)


def test_indefinite_inertia_is_refused(tmp_path):
    bad = UPPER_INERTIA.replace('ixy="0.001"', 'ixy="0.5"')
    tensor = np.array([[0.03, 0.5, -0.002], [0.5, 0.04, 0.0015], [-0.002, 0.0015, 0.02]])
    assert np.linalg.eigvalsh(tensor).min() < 0  # the oracle: indefinite
    _refused(tmp_path, ARM.replace(UPPER_INERTIA, bad), bad, "<link name='upper'>",
             "positive semidefinite")


TRIANGLE = '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/>'
FORE_INERTIA = '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/>'


def test_triangle_inequality_violation_is_refused_unless_lumped(tmp_path):
    urdf = ARM.replace(FORE_INERTIA, TRIANGLE)
    assert 0.01 + 0.01 < 0.05  # principal moments (diagonal tensor) violate I1 + I2 >= I3
    _refused(tmp_path, urdf, TRIANGLE, "triangle inequality", "lumped_inertia")
    r = _run(tmp_path, urdf, "  lumped_inertia: true\n")
    assert r.exit_code == 0, r.stderr


def test_detached_loop_of_links_is_refused(tmp_path):
    loop = ('<link name="la"/>\n<link name="lb"/>\n'
            '<joint name="ja" type="revolute"><parent link="la"/><child link="lb"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>\n'
            '<joint name="jb" type="revolute"><parent link="lb"/><child link="la"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>\n')
    urdf = ARM.replace(END, loop + END)
    _refused(tmp_path, urdf, '<link name="la"/>', "not connected to the root link 'base'",
             "'la'", "'lb'")


def test_second_root_is_refused(tmp_path):
    urdf = ARM.replace(END, '<link name="stray"/>\n' + END)
    _refused(tmp_path, urdf, '<link name="stray"/>', "'stray'", "one root")


def test_moving_link_without_inertial_is_refused_a_fixed_massless_one_is_not(tmp_path):
    fore = ARM[ARM.index('  <link name="fore">'):ARM.index("  <joint")]
    urdf = ARM.replace(fore, '  <link name="fore"/>\n')
    _refused(tmp_path, urdf, '<link name="fore"/>', "no <inertial>", "'elbow'")
    tip = ('<link name="tip"/>\n<joint name="tool" type="fixed"><parent link="fore"/>'
           '<child link="tip"/></joint>\n')
    r = _run(tmp_path, ARM.replace(END, tip + END))
    assert r.exit_code == 0, r.stderr
    # locked (not a coordinate), the massless link moves nothing: accepted
    r = _run(tmp_path, urdf, "  joints: [shoulder]\n")
    assert r.exit_code == 0, r.stderr


def test_locked_value_outside_the_limits_is_refused_at_the_spec_line(tmp_path):
    extra = "  joints: [shoulder]\n  locked:\n    elbow: 2.5\n"
    r = _run(tmp_path, ARM, extra)
    assert r.exit_code == 2, r.stderr
    assert "arm.yaml:7:" in r.stderr and "plant.locked.elbow" in r.stderr
    assert "outside its limits [-2, 2]" in r.stderr
    elbow = _line(ARM, '<joint name="elbow"')
    assert f"arm.urdf:{elbow}" in r.stderr
    assert _run(tmp_path, ARM, "  joints: [shoulder]\n  locked:\n    elbow: 1.5\n").exit_code == 0


def test_mimic_joints_both_locked_must_agree(tmp_path):
    urdf = ARM.replace('<axis xyz="0 1 0"/>',
                       '<axis xyz="0 1 0"/><mimic joint="shoulder" multiplier="2"/>')
    tail = ('<link name="l3"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" '
            'iyy="0.01" iyz="0" izz="0.01"/></inertial></link>\n<joint name="wrist" '
            'type="revolute"><parent link="fore"/><child link="l3"/><limit lower="-1" '
            'upper="1" effort="1" velocity="1"/></joint>\n')
    urdf = urdf.replace(END, tail + END)
    ok = _run(tmp_path, urdf, "  joints: [wrist]\n  locked: {shoulder: 0.5, elbow: 1.0}\n")
    assert ok.exit_code == 0, ok.stderr
    r = _run(tmp_path, urdf, "  joints: [wrist]\n  locked: {shoulder: 0.5, elbow: 0.7}\n")
    assert r.exit_code == 2 and "mimics 'shoulder'" in r.stderr and "= 1" in r.stderr


def test_zero_mass_leaf_fails_M_positive_definite_naming_the_joint(tmp_path):
    urdf = ARM.replace(FORE_MASS, '<mass value="0"/>').replace(
        FORE_INERTIA, '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>')
    (tmp_path / "oracle.urdf").write_text(urdf)
    model = pin.buildModelFromUrdf(str(tmp_path / "oracle.urdf"))
    M = pin.crba(model, model.createData(), np.array([0.3, -0.4]))
    assert M[1, 1] == 0.0  # Pinocchio: the elbow moves no inertia, M is singular
    r = _run(tmp_path, urdf, args=("--json", "--samples", "8"))
    assert r.exit_code == 1, r.stderr
    res = {x["check_id"]: x for x in json.loads(r.stdout)["specs"][0]["results"]}
    pd = res["model.M_positive_definite"]
    assert pd["verdict"] == "fail"
    assert pd["details"]["joint"] == "elbow" and "elbow" in pd["details"]["reason"]


def test_transmission_reduction_goes_into_the_motor_model(tmp_path, caplog):
    """M = Pinocchio's M + diag(G² Jm) with G from <mechanicalReduction>, at random q."""
    tr = ('<transmission name="t"><type>transmission_interface/SimpleTransmission</type>'
          '<joint name="elbow"/><actuator name="m"><mechanicalReduction>50'
          '</mechanicalReduction></actuator></transmission>\n')
    urdf = ARM.replace(END, tr + END)
    (tmp_path / "oracle.urdf").write_text(urdf)
    model = pin.buildModelFromUrdf(str(tmp_path / "oracle.urdf"))
    data = model.createData()
    rng = np.random.default_rng(3)
    for q in rng.uniform(-2, 2, size=(3, 2)):
        at = f"shoulder={float(q[0])!r},elbow={float(q[1])!r}"
        r = _run(tmp_path, urdf, "  motors: {elbow: {inertia: 2.0e-4}}\n", "model",
                 ("--json", "--at", at))
        assert r.exit_code == 0, r.stderr
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T + np.diag([0.0, 50.0**2 * 2.0e-4])
        np.testing.assert_allclose(json.loads(r.stdout)["M"], M, rtol=1e-10, atol=1e-12)
    with caplog.at_level("WARNING", logger="ctrlcheck.spec"):
        r = _run(tmp_path, urdf, command="model", args=("--json",))
    assert r.exit_code == 0
    assert any("mechanicalReduction 50 is not used" in m and "arm.urdf:" in m
               for m in caplog.messages), caplog.messages


def test_valid_urdf_matches_pinocchio_at_random_configurations(tmp_path):
    """Fixed joints, a non-unit axis, a prismatic joint: M from ctrlcheck = Pinocchio's M."""
    extra = ('<link name="flange"><inertial><origin xyz="0 0.02 0.03"/><mass value="0.4"/>'
             '<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0015"/>'
             '</inertial></link>\n<joint name="mount" type="fixed"><parent link="fore"/>'
             '<child link="flange"/><origin xyz="0.3 0 0" rpy="0 0.5 0"/></joint>\n'
             '<link name="slide"><inertial><mass value="0.5"/><inertia ixx="0.002" ixy="0" '
             'ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial></link>\n'
             '<joint name="ext" type="prismatic"><parent link="flange"/><child link="slide"/>'
             '<axis xyz="0 2 2"/><limit lower="0" upper="0.2" effort="10" velocity="1"/>'
             '</joint>\n')
    urdf = ARM.replace(END, extra + END)
    (tmp_path / "oracle.urdf").write_text(urdf)
    model = pin.buildModelFromUrdf(str(tmp_path / "oracle.urdf"))
    data = model.createData()
    names = [model.names[i] for i in range(1, model.njoints)]
    q = np.random.default_rng(7).uniform([-2, -2, 0], [2, 2, 0.2])
    at = ",".join(f"{n}={float(v)!r}" for n, v in zip(names, q, strict=True))
    r = _run(tmp_path, urdf, command="model", args=("--json", "--at", at))
    assert r.exit_code == 0, r.stderr
    M = pin.crba(model, data, q)
    np.testing.assert_allclose(json.loads(r.stdout)["M"], np.triu(M) + np.triu(M, 1).T,
                               rtol=1e-10, atol=1e-12)


def _chain(n: int) -> str:
    body = ['<robot name="chain">', '<link name="l0"/>']
    for i in range(1, n + 1):
        body += [f'<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" '
                 'ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>',
                 f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/>'
                 f'<child link="l{i}"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>'
                 '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>']
    return "\n".join([*body, "</robot>"])


def test_coordinates_of_a_urdf_are_limited_before_pinocchio(tmp_path):
    from ctrlcheck.spec import limits

    n = limits.MAX_CHAIN_JOINTS + 1
    r = _run(tmp_path, _chain(n))
    assert r.exit_code == 2 and f"{n} movable joints" in r.stderr
    assert "MAX_CHAIN_JOINTS" in r.stderr and "arm.urdf" in r.stderr
    r = _run(tmp_path, _chain(n), "  joints: [j1, j2]\n", "model", ("--json",))
    assert r.exit_code == 0, r.stderr
    assert json.loads(r.stdout)["coordinates"] == ["j1", "j2"]


def _one_link(ixx, ixy, ixz, iyy, iyz, izz) -> bytes:
    return (f'<robot name="r"><link name="b"/><link name="l"><inertial><mass value="1"/>'
            f'<inertia ixx="{ixx!r}" ixy="{ixy!r}" ixz="{ixz!r}" iyy="{iyy!r}" iyz="{iyz!r}" '
            f'izz="{izz!r}"/></inertial></link><joint name="j" type="revolute"><parent '
            'link="b"/><child link="l"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'
            '</joint></robot>').encode()


def _check(data: bytes) -> None:
    from ctrlcheck.spec.urdf_physics import validate_tree
    from ctrlcheck.spec.urdf_scan import scan_urdf

    validate_tree(scan_urdf(Path("r.urdf"), data), Path("r.urdf"), keep=None,
                  lumped_inertia=False)


points = st.lists(st.tuples(st.floats(0.01, 10), *[st.floats(-1, 1)] * 3), min_size=1,
                  max_size=6)


@settings(max_examples=60, deadline=None)
@given(points)
def test_inertia_of_any_mass_distribution_is_accepted(pts):
    """Point masses m_k at r_k: I = Σ m_k (|d_k|² 1 − d_k d_kᵀ) about the COM is realizable."""
    m = np.array([p[0] for p in pts])
    r = np.array([p[1:] for p in pts])
    d = r - (m[:, None] * r).sum(0) / m.sum()
    inertia = sum(mk * (dk @ dk * np.eye(3) - np.outer(dk, dk)) for mk, dk in zip(m, d,
                                                                                strict=True))
    if np.abs(inertia).max() < 1e-6:  # a single point (or collinear, tiny): skip degenerate
        return
    _check(_one_link(*(float(inertia[i, j]) for i, j in
                       ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))))


@settings(max_examples=60, deadline=None)
@given(st.floats(0.01, 1), st.floats(0.01, 1), st.floats(-1, -0.01),
       st.lists(st.floats(-3, 3), min_size=3, max_size=3))
def test_tensor_with_a_negative_principal_moment_is_refused(a, b, c, angles):
    from ctrlcheck.spec.urdf_scan import UrdfProblem

    rot = np.eye(3)
    for k, t in enumerate(angles):  # a rotation R: R diag(a, b, c) Rᵀ has eigenvalues a, b, c
        i, j = [(1, 2), (0, 2), (0, 1)][k]
        g = np.eye(3)
        g[i, i] = g[j, j] = np.cos(t)
        g[i, j], g[j, i] = -np.sin(t), np.sin(t)
        rot = rot @ g
    inertia = rot @ np.diag([a, b, c]) @ rot.T
    with pytest.raises(UrdfProblem, match=r"r\.urdf:1: <link name='l'> <inertia>"):
        _check(_one_link(*(float(inertia[i, j]) for i, j in
                           ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))))


def test_inertia_of_a_link_fixed_to_the_world_enters_nothing_and_is_not_judged(tmp_path):
    """An indefinite tensor on a link no coordinate moves (a mobile base's antenna, as in
    TIAGo's URDF) does not change M, C or g: accepted; the same tensor on a moved link is not."""
    antenna = ('<link name="antenna"><inertial><mass value="0.01"/><inertia ixx="1e-7" '
               'ixy="1e-7" ixz="0" iyy="1e-8" iyz="0" izz="1e-7"/></inertial></link>\n'
               '<joint name="mount" type="fixed"><parent link="{p}"/><child link="antenna"/>'
               '</joint>\n')
    assert np.linalg.eigvalsh([[1e-7, 1e-7, 0], [1e-7, 1e-8, 0], [0, 0, 1e-7]]).min() < 0
    r = _run(tmp_path, ARM.replace(END, antenna.format(p="base") + END), command="model",
             args=("--json",))
    assert r.exit_code == 0, r.stderr
    _refused(tmp_path, ARM.replace(END, antenna.format(p="fore") + END), 'ixy="1e-7"',
             "<link name='antenna'>", "positive semidefinite")


def test_robot_without_links_or_name_is_refused(tmp_path):
    _refused(tmp_path, '<robot name="empty">\n</robot>\n', "<robot", "no <link>")
    _refused(tmp_path, ARM.replace('<robot name="arm">', "<robot>"), "<robot>", "`name`")
