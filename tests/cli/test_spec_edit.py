"""`tune --write` changes only the lines of the controller it writes."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import scipy.linalg

from ctrlcheck.cli.app import app
from ctrlcheck.spec import load_spec
from tests.conftest import SPECS


@pytest.mark.slow
def test_write_changes_only_the_controller_block(runner, tmp_path):
    src = SPECS / "spherical-pendulum.yaml"
    dst = tmp_path / "spherical-pendulum.yaml"
    shutil.copy(src, dst)
    before = dst.read_text().splitlines()
    res = runner.invoke(app, ["tune", str(dst), "--controller", "lqr", "--Q",
                              "diag(1,1,100,100,1,1,1,1)", "--write"])
    assert res.exit_code == 0, res.stdout + res.stderr
    after = dst.read_text().splitlines()
    assert len(after) == len(before)
    changed = [i for i, (a, b) in enumerate(zip(before, after, strict=True)) if a != b]
    rows = [i for i in changed if after[i].lstrip().startswith("- [")]
    assert len(rows) == 2  # the two rows of K
    # and the design line, which now records the weights the gain was made with
    (design,) = [i for i in changed if i not in rows]
    assert after[design].strip() == ("design: {method: lqr, Q: [1, 1, 100, 100, 1, 1, 1, 1], "
                                     "R: 1, ctrlcheck: 0.1.0}")
    d = load_spec(dst).model.controllers["lqr"].design
    assert d is not None and d.Q == [1, 1, 100, 100, 1, 1, 1, 1]


def test_write_new_controller_appends_and_reloads(runner, tmp_path):
    spec = tmp_path / "double-integrator.yaml"
    spec.write_text("# my plant\nname: double-integrator\nplant:\n  kind: linear   # x'' = u\n"
                    "  states: [x, v]\n  inputs: [u]\n  A: [[0,  1], [0,  0]]\n  B: [[0], [1]]\n")
    before = spec.read_text()
    res = runner.invoke(app, ["tune", str(spec), "--Q", "diag(4, 1)", "--R", "1", "--write"])
    assert res.exit_code == 0, res.stdout + res.stderr
    text = spec.read_text()
    assert text.startswith(before)  # everything the user wrote is kept as written
    K = np.array(load_spec(spec).model.controllers["lqr"].K, dtype=float)
    A, B = np.array([[0.0, 1], [0, 0]]), np.array([[0.0], [1]])
    S = scipy.linalg.solve_continuous_are(A, B, np.diag([4.0, 1.0]), np.eye(1))
    np.testing.assert_allclose(K, B.T @ S, rtol=1e-5)  # written with 6 significant digits


# ----- safe writes (issue 11) -------------------------------------------------------------

def _double_integrator(path):
    path.write_text("name: double-integrator\nplant:\n  kind: linear\n  states: [x, v]\n"
                    "  inputs: [u]\n  A: [[0, 1], [0, 0]]\n  B: [[0], [1]]\n")
    return path


def test_dry_run_prints_a_diff_and_writes_nothing(runner, tmp_path):
    spec = _double_integrator(tmp_path / "di.yaml")
    before = spec.read_bytes()
    res = runner.invoke(app, ["tune", str(spec), "--Q", "diag(4, 1)", "--dry-run"])
    assert res.exit_code == 0, res.stdout + res.stderr
    assert spec.read_bytes() == before
    name = str(spec).lstrip("/")
    assert f"--- a/{name}" in res.stdout and f"+++ b/{name}" in res.stdout
    added = [ln for ln in res.stdout.splitlines() if ln.startswith("+") and
             not ln.startswith("+++")]
    assert "+controllers:" in added and any(ln.startswith("+    K:") for ln in added)
    # K = B^T S of the Riccati solution, closed form for the double integrator with
    # Q = diag(4, 1), R = 1: k1 = sqrt(q1) = 2, k2 = sqrt(q2 + 2 k1) = sqrt(5)
    assert "[2.0, 2.23607]" in res.stdout


def test_write_keeps_mode_and_symlink(runner, tmp_path):
    real = _double_integrator(tmp_path / "real.yaml")
    real.chmod(0o640)
    link = tmp_path / "link.yaml"
    link.symlink_to(real)
    res = runner.invoke(app, ["tune", str(link), "--Q", "diag(4, 1)", "--write"])
    assert res.exit_code == 0, res.stdout + res.stderr
    assert link.is_symlink()
    assert "controllers:" in real.read_text()
    assert oct(real.stat().st_mode & 0o777) == "0o640"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.yaml", "real.yaml"]


def test_write_refuses_a_read_only_spec(runner, tmp_path):
    spec = _double_integrator(tmp_path / "di.yaml")
    spec.chmod(0o444)
    before = spec.read_bytes()
    res = runner.invoke(app, ["tune", str(spec), "--Q", "diag(4, 1)", "--write"])
    assert res.exit_code == 2
    assert "read-only" in res.stderr and "Traceback" not in res.stderr
    assert spec.read_bytes() == before


def test_new_controller_in_an_existing_section_keeps_every_line_once(runner, tmp_path):
    """A comment between `controllers:` and the next section stays where it was, once."""
    spec = tmp_path / "pendulum-1dof.yaml"
    shutil.copy(SPECS / "pendulum-1dof.yaml", spec)
    before = spec.read_text().splitlines()
    # --force: the LQR about 'home' leaves the 90° task's steady-state error (verify would
    # fail it, so tune refuses without it); this test is about the lines kept
    res = runner.invoke(app, ["tune", str(spec), "--write", "--force"])
    assert res.exit_code == 0, res.stdout + res.stderr
    after = spec.read_text().splitlines()
    # every original line is still there in order, and nothing else is duplicated
    it = iter(after)
    assert all(line in it for line in before)
    added = len(after) - len(before)
    assert added == 6  # "  lqr:", kind, "K:", one row, states, design (provenance)
    load_spec(spec)


# ----- YAML anchors and aliases (issue 29) -------------------------------------------------

_DI = ("name: double-integrator\nplant:\n  kind: linear\n  states: [x, v]\n  inputs: [u]\n"
       "  A: [[0, 1], [0, 0]]\n  B: [[0], [1]]\ncontrollers:\n")
_LAYOUTS = {
    # an anchor inside the tuned entry, used elsewhere
    "anchor-in-K": "  lqr:\n    kind: state_feedback\n    K: &kk [[1.0, 2.0]]\n"
                   "  backup:\n    kind: state_feedback\n    K: *kk\n",
    # the tuned entry itself anchored, aliased and merged elsewhere
    "entry-anchored": "  lqr: &base\n    kind: state_feedback\n    K: [[1.0, 2.0]]\n"
                      "  backup: *base\n  slow: {<<: *base, sample_time: 0.01}\n",
    # a row of K anchored and used in another gain
    "row-alias": "  lqr:\n    kind: state_feedback\n    K: [&r [1.0, 2.0]]\n"
                 "  backup:\n    kind: state_feedback\n    K: [*r]\n",
    # the tuned entry is an alias of another one
    "entry-is-alias": "  backup: &t {kind: state_feedback, K: [[1.0, 2.0]]}\n  lqr: *t\n",
    # a mapping the edit merges into (design:) shared with another entry
    "shared-design": "  backup:\n    kind: state_feedback\n    K: [[1.0, 2.0]]\n"
                     "    design: &d {method: lqr, Q: [1, 1]}\n"
                     "  lqr:\n    kind: state_feedback\n    K: [[3.0, 4.0]]\n    design: *d\n",
}


@pytest.mark.parametrize("layout", sorted(_LAYOUTS))
def test_write_with_anchors_changes_only_the_tuned_entry(runner, tmp_path, layout):
    """Oracle: PyYAML's safe_load of the file before and after, and the LQR closed form.

    Every node but controllers.lqr loads to its old value (an alias keeps what it stood
    for); lqr has the gain of Q = diag(4, 1), R = 1: k1 = √q1 = 2, k2 = √(q2 + 2 k1) = √5.
    """
    import yaml

    spec = tmp_path / "di.yaml"
    spec.write_text(_DI + _LAYOUTS[layout])
    before = yaml.safe_load(spec.read_text())
    res = runner.invoke(app, ["tune", str(spec), "--controller", "lqr", "--Q", "diag(4, 1)",
                              "--write"])
    assert res.exit_code == 0, res.stdout + res.stderr
    after = yaml.safe_load(spec.read_text())
    new = after["controllers"].pop("lqr")
    before["controllers"].pop("lqr")
    assert after == before
    np.testing.assert_allclose(np.array(new["K"], dtype=float), [[2.0, np.sqrt(5.0)]],
                               rtol=1e-5)
    assert new["design"]["Q"] == [4, 1]
    load_spec(spec)


def test_an_edit_that_would_not_load_does_not_blame_the_file(tmp_path):
    """The loader's problems with the edited text name the edit, not the file's lines."""
    from ctrlcheck.cli.spec_edit import write_spec_text
    from ctrlcheck.errors import UsageError

    spec_path = _double_integrator(tmp_path / "di.yaml")
    before = spec_path.read_bytes()
    spec = load_spec(spec_path)
    with pytest.raises(UsageError) as exc:
        write_spec_text(spec, spec.text + "controllers:\n  lqr: *nowhere\n")
    msg = str(exc.value)
    assert msg.startswith(f"{spec_path} was not changed: the edited spec would not load")
    assert "edited text, line 9" in msg and "undefined alias" in msg
    assert f"{spec_path}:" not in msg
    assert spec_path.read_bytes() == before


def test_merge_key_in_the_tuned_entry_is_refused_without_blaming_the_file(runner, tmp_path):
    """`<<: *b` then the new K: a key given twice, which the loader refuses; nothing written."""
    spec = tmp_path / "di.yaml"
    spec.write_text(_DI + "  base: &b {kind: state_feedback, K: [[1.0, 2.0]]}\n"
                          "  lqr:\n    <<: *b\n    sample_time: 0.01\n")
    before = spec.read_bytes()
    res = runner.invoke(app, ["tune", str(spec), "--controller", "lqr", "--Q", "diag(4, 1)",
                              "--write"])
    assert res.exit_code == 2, res.stdout + res.stderr
    assert f"{spec} was not changed: the edited spec would not load" in res.stderr
    assert "edited text, line" in res.stderr and "duplicate key" in res.stderr
    assert f"{spec}:" not in res.stderr and "Traceback" not in res.stderr
    assert spec.read_bytes() == before
