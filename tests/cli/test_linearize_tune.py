"""``ctrlcheck linearize`` and ``ctrlcheck tune``: JSON output, exit codes, ``--write``.

Oracles, computed in the tests: the PBH rank test with numpy on the A, B the
command prints, eig(A − B K) recomputed from the printed A, B and K, and the
closed form of the double integrator for pole placement.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app
from ctrlcheck.spec import load_spec

ROOT = Path(__file__).parents[2]
SPECS = ROOT / "specs"
UNCONTROLLABLE = ROOT / "tests" / "data" / "specs" / "good" / "uncontrollable.yaml"
SPHERICAL = SPECS / "spherical-pendulum.yaml"

# p'' = a p + b u and z' = c z, as in uncontrollable.yaml
a, b, c = 4.0, 2.0, 1.0


def _run(*args: str):
    return CliRunner().invoke(app, [str(x) for x in args])


def _json(result, codes=(0,)):
    assert result.exit_code in codes, (result.stdout, result.stderr, result.exception)
    return json.loads(result.stdout)


def _linearize_json(spec: Path, *args: str):
    """``linearize --json``; exit 1 is allowed only together with a failed check in the JSON."""
    result = _run("linearize", spec, *args, "--json")
    data = _json(result, codes=(0, 1))
    failed = [r["check_id"] for r in data["results"] if r["verdict"] == "fail"]
    if result.exit_code == 1:
        assert failed, "exit code 1 without a failed check"
    return data


def _pendulum_spec(tmp_path: Path, *, comment: str = "") -> Path:
    """m l² θ̈ = m g l sin θ + τ (θ = 0 upright): A = [[0, 1], [g/l, 0]], B = [[0], [1/(m l²)]]."""
    path = tmp_path / "pendulum.yaml"
    path.write_text(f"""\
# A point-mass pendulum{comment}
name: pendulum
parameters:
  m: 0.5      # kg
  l: 0.4      # m
  g0: 9.81    # m/s^2
plant:
  kind: lagrangian
  coordinates: [theta]
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g0*l*cos(theta)   # theta = 0 upright
  inputs: {{theta: tau}}
operating_points:
  upright: {{coordinates: {{theta: 0}}}}   # the unstable top
""")
    return path


# --------------------------------------------------------------------------- linearize


def test_linearize_json_reports_the_uncontrollable_mode():
    data = _linearize_json(UNCONTROLLABLE)
    assert data["states"] == ["p", "p_dot", "z"]
    A, B = np.array(data["A"]), np.array(data["B"])
    np.testing.assert_allclose(A, [[0, 1, 0], [a, 0, 0], [0, 0, c]], rtol=0, atol=0)
    np.testing.assert_allclose(B, [[0], [b], [0]], rtol=0, atol=0)
    assert data["controllable"] is False
    assert data["stabilizable"] is False
    assert data["controllability"]["rank"] == 2
    assert data["controllability"]["n"] == 3
    modes = data["controllability"]["modes"]
    bad = [md for md in modes if md["status"] == "uncontrollable"]
    assert len(bad) == 1
    np.testing.assert_allclose(bad[0]["eigenvalue"], [c, 0.0], atol=1e-12)
    assert bad[0]["states"] == ["z"]
    # PBH in numpy: rank [A − λI, B] drops exactly at λ = c
    for md in modes:
        lam = complex(*md["eigenvalue"])
        rank = np.linalg.matrix_rank(np.hstack([A - lam * np.eye(3), B]))
        assert (rank < 3) == (md["status"] == "uncontrollable")
    checks = {r["check_id"]: r for r in data["results"]}
    assert checks["linear.controllable"]["verdict"] == "fail"
    assert checks["linear.controllable"]["margin"] < 0
    assert checks["linear.stabilizable"]["verdict"] == "fail"
    assert {frozenset(bl["states"]) for bl in data["blocks"]} == {
        frozenset({"p", "p_dot"}), frozenset({"z"})}


def test_linearize_exit_code_is_1_when_a_check_fails():
    """STYLE.md sec. 5, CLI: exit code 1 when a check failed (linear.controllable does)."""
    result = _run("linearize", UNCONTROLLABLE, "--json")
    assert result.exit_code == 1, (result.stdout, result.stderr)
    assert json.loads(result.stdout)["controllable"] is False


@pytest.mark.slow
def test_linearize_spherical_pendulum_reports_two_blocks():
    data = _linearize_json(SPHERICAL)
    assert set(data["states"]) == {"x", "y", "delta", "eps", "x_dot", "y_dot", "delta_dot",
                                   "eps_dot"}
    assert data["controllable"] is True
    blocks = {frozenset(bl["states"]): bl["inputs"] for bl in data["blocks"]}
    assert set(blocks) == {frozenset({"x", "delta", "x_dot", "delta_dot"}),
                           frozenset({"y", "eps", "y_dot", "eps_dot"})}
    assert sorted(i for ins in blocks.values() for i in ins) == ["v1", "v2"]
    assert all(len(ins) == 1 for ins in blocks.values())


def test_linearize_unknown_point_exits_2():
    result = _run("linearize", SPHERICAL, "--point", "sideways")
    assert result.exit_code == 2
    assert "no operating point 'sideways'" in result.stderr
    assert result.stdout == ""


def test_linearize_bad_coordinates_option_exits_2():
    result = _run("linearize", SPHERICAL, "--coordinates", "polar")
    assert result.exit_code == 2
    assert "--coordinates must be auto, q or outputs; found 'polar'" in result.stderr


# --------------------------------------------------------------------------- tune


@pytest.mark.slow
def test_tune_lqr_json_closed_loop_is_hurwitz():
    lin = _linearize_json(SPHERICAL)
    data = _json(_run("tune", SPHERICAL, "--method", "lqr", "--json"))
    ctrl = data["controller"]
    assert ctrl["kind"] == "state_feedback"
    assert ctrl["states"] == lin["states"]
    A, B, K = np.array(lin["A"]), np.array(lin["B"]), np.array(ctrl["K"])
    assert K.shape == (B.shape[1], A.shape[0])
    eig = np.linalg.eigvals(A - B @ K)
    assert eig.real.max() < 0
    printed = np.array([complex(re_, im) for re_, im in data["closed_loop_eigenvalues"]])
    np.testing.assert_allclose(np.sort_complex(printed), np.sort_complex(eig), rtol=1e-6,
                               atol=1e-9)
    # designed per block: each input only feeds back its own plane
    assert len(data["blocks"]) == 2
    for bl in data["blocks"]:
        (u,) = bl["inputs"]
        others = [i for i, s in enumerate(lin["states"]) if s not in bl["states"]]
        np.testing.assert_allclose(K[lin["inputs"].index(u), others], 0.0, atol=0)


def test_tune_lqr_json_matches_scipy_care(tmp_path):
    """Q = diag(10, 1), R = 2 on the pendulum: K = R⁻¹ Bᵀ S, S from scipy's CARE."""
    import scipy.linalg

    spec = _pendulum_spec(tmp_path)
    data = _json(_run("tune", spec, "--point", "upright", "--Q", "diag(10,1)", "--R", "2",
                      "--json"))
    m, l, g0 = 0.5, 0.4, 9.81
    A = np.array([[0, 1], [g0 / l, 0]])
    B = np.array([[0], [1 / (m * l**2)]])
    S = scipy.linalg.solve_continuous_are(A, B, np.diag([10.0, 1.0]), np.array([[2.0]]))
    np.testing.assert_allclose(data["controller"]["K"], B.T @ S / 2.0, rtol=1e-8)


def test_tune_place_places_the_poles(tmp_path):
    """Pendulum θ̈ = (g/l) θ + τ/(m l²): s² + k2/(m l²) s + (k1/(m l²) − g/l) = (s + 2)(s + 3),
    so k1 = m l² (6 + g/l), k2 = 5 m l²."""
    spec = _pendulum_spec(tmp_path)
    data = _json(_run("tune", spec, "--point", "upright", "--method", "place",
                      "--poles=-2,-3", "--json"))
    m, l, g0 = 0.5, 0.4, 9.81
    np.testing.assert_allclose(data["controller"]["K"], [[m * l**2 * (6 + g0 / l),
                                                          5 * m * l**2]], rtol=1e-9)
    poles = sorted(re_ for re_, _ in data["closed_loop_eigenvalues"])
    np.testing.assert_allclose(poles, [-3.0, -2.0], rtol=1e-9)


@pytest.mark.slow
def test_tune_place_complex_poles_on_spherical_pendulum():
    lin = _linearize_json(SPHERICAL)
    want = [-2, -3, -4, -5, -6 + 1j, -6 - 1j, -7 + 2j, -7 - 2j]
    data = _json(_run("tune", SPHERICAL, "--method", "place",
                      "--poles=" + ",".join(str(p).strip("()") for p in want), "--json"))
    A, B, K = np.array(lin["A"]), np.array(lin["B"]), np.array(data["controller"]["K"])
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(A - B @ K)),
                               np.sort_complex(np.array(want, dtype=complex)), rtol=1e-6,
                               atol=1e-6)


@pytest.mark.parametrize("q", ["diag(1,x)", "[[1, 2]", "lots"])
def test_tune_bad_Q_exits_2(tmp_path, q):
    spec = _pendulum_spec(tmp_path)
    result = _run("tune", spec, "--point", "upright", "--Q", q)
    assert result.exit_code == 2, (result.stdout, result.stderr, result.exception)
    assert result.stderr.startswith("error: --Q: expected a number, 'diag(a,b,...)' or a JSON "
                                    "matrix; found ")
    assert repr(q) in result.stderr
    assert result.stdout == ""


def test_tune_Q_of_the_wrong_size_exits_2(tmp_path):
    spec = _pendulum_spec(tmp_path)
    result = _run("tune", spec, "--point", "upright", "--Q", "diag(1,2,3)")
    assert result.exit_code == 2, (result.stdout, result.stderr, result.exception)
    assert "Q must be 2x2" in result.stderr


def test_tune_bad_poles_exits_2(tmp_path):
    spec = _pendulum_spec(tmp_path)
    result = _run("tune", spec, "--point", "upright", "--method", "place", "--poles", "a,b")
    assert result.exit_code == 2
    assert "--poles: expected comma-separated numbers" in result.stderr


def test_tune_unstabilizable_exits_2():
    result = _run("tune", UNCONTROLLABLE)
    assert result.exit_code == 2, (result.stdout, result.stderr, result.exception)
    assert "LQR" in result.stderr
    assert "stabilizable" in result.stderr


@pytest.mark.slow
def test_tune_write_keeps_comments_and_reloads_the_same_gain(tmp_path):
    src = SPECS / "cart-pole.yaml"
    path = tmp_path / "cart-pole.yaml"
    shutil.copy(src, path)
    before = path.read_text()
    result = _run("tune", path, "--point", "upright", "--Q", "diag(10,100,1,1)", "--R", "0.1",
                  "--write")
    assert result.exit_code == 0, (result.stdout, result.stderr, result.exception)
    after = path.read_text()
    assert (SPECS / "cart-pole.yaml").read_text() == before  # the original is untouched
    # every comment survives the round trip
    comments = [ln.split("#", 1)[1].strip() for ln in before.splitlines() if "#" in ln]
    for text in comments:
        assert text in after, text
    spec = load_spec(path)
    ctrl = spec.model.controllers["lqr"]
    assert ctrl.kind == "state_feedback"
    K = np.array(ctrl.K, dtype=float)
    # the same design, recomputed: scipy CARE on the linearization printed by the CLI
    import scipy.linalg

    lin = _json(_run("linearize", path, "--point", "upright", "--json"))  # all checks pass
    assert ctrl.states == lin["states"]
    A, B = np.array(lin["A"]), np.array(lin["B"])
    S = scipy.linalg.solve_continuous_are(A, B, np.diag([10.0, 100.0, 1.0, 1.0]),
                                          np.array([[0.1]]))
    np.testing.assert_allclose(K, B.T @ S / 0.1, rtol=1e-5)  # written with 6 digits
    # linearize now checks the stored gain: closed loop stable
    checks = {r["check_id"]: r for r in lin["results"]}
    assert checks["closed_loop.lqr.stable"]["verdict"] == "pass"
    # writing again is idempotent: same text
    result = _run("tune", path, "--point", "upright", "--Q", "diag(10,100,1,1)", "--R", "0.1",
                  "--write")
    assert result.exit_code == 0, (result.stdout, result.stderr, result.exception)
    assert path.read_text() == after


def test_tune_explicit_method_overrides_the_spec_design(tmp_path):
    """``--method lqr`` given on the command line wins over ``design: {method: place}``.

    Oracle: the LQR gain with Q = I, R = 1 is Bᵀ S (scipy CARE), while the placed gain
    for poles (−2, −3) is [m l² (6 + g/l), 5 m l²]; the two differ.
    """
    import scipy.linalg

    spec = _pendulum_spec(tmp_path)
    spec.write_text(spec.read_text() + """\
controllers:
  lqr:
    kind: state_feedback
    design: {method: place, poles: [-2, -3]}
""")
    m, l, g0 = 0.5, 0.4, 9.81
    A = np.array([[0, 1], [g0 / l, 0]])
    B = np.array([[0], [1 / (m * l**2)]])
    K_lqr = B.T @ scipy.linalg.solve_continuous_are(A, B, np.eye(2), np.eye(1))
    K_place = [[m * l**2 * (6 + g0 / l), 5 * m * l**2]]
    for args in (["--method", "lqr"], ["--method=lqr"]):
        result = _run("tune", spec, "--point", "upright", *args, "--write")
        assert result.exit_code == 0, (result.stdout, result.stderr, result.exception)
        K = np.array(load_spec(spec).model.controllers["lqr"].K, dtype=float)
        np.testing.assert_allclose(K, K_lqr, rtol=1e-5, err_msg=str(args))
    # without --method the spec's design is used
    result = _run("tune", spec, "--point", "upright", "--write")
    assert result.exit_code == 0, (result.stdout, result.stderr, result.exception)
    K = np.array(load_spec(spec).model.controllers["lqr"].K, dtype=float)
    np.testing.assert_allclose(K, K_place, rtol=1e-5)


def test_tune_write_named_controller(tmp_path):
    spec = _pendulum_spec(tmp_path, comment=" (keep this comment)")
    result = _run("tune", spec, "--point", "upright", "--controller", "balance", "--write")
    assert result.exit_code == 0, (result.stdout, result.stderr, result.exception)
    text = spec.read_text()
    assert "# A point-mass pendulum (keep this comment)" in text
    assert "# the unstable top" in text
    assert re.search(r"^controllers:\n  balance:\n", text, re.MULTILINE)
    assert load_spec(spec).model.controllers["balance"].K is not None
