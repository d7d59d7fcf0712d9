"""`tune --write` changes only the lines of the controller it writes."""

from __future__ import annotations

import shutil

import numpy as np
import scipy.linalg

from ctrlcheck.cli.app import app
from ctrlcheck.spec import load_spec
from tests.conftest import SPECS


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
