"""Unit tests of `ctrlcheck.spec.gains` (`Spec.gain_matrix`): one parser for Kp, Kv, Ki."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ctrlcheck.errors import SpecError
from ctrlcheck.spec import load_spec, load_spec_text

SPECS = Path(__file__).resolve().parents[3] / "specs"
PATH = ("controllers", "pid", "Kp")


@pytest.fixture(scope="module")
def spec():
    return load_spec(SPECS / "pendulum-1dof.yaml")


def test_a_list_is_the_diagonal(spec):
    np.testing.assert_array_equal(spec.gain_matrix(PATH, [2, 3.5], 2), np.diag([2.0, 3.5]))
    assert spec.gain_matrix(PATH, [9], 1).dtype == np.float64


def test_rows_are_the_matrix(spec):
    np.testing.assert_array_equal(spec.gain_matrix(PATH, [[1, 2], [3, 4]], 2),
                                  np.array([[1.0, 2.0], [3.0, 4.0]]))


def test_parameter_expressions_are_evaluated(spec):
    # pendulum-1dof defines m, l, lc, ... as parameters: a gain may be written with them
    name, value = next(iter(spec.nominal.items()))
    np.testing.assert_allclose(spec.gain_matrix(PATH, [f"2*{name}"], 1), [[2 * value]])


@pytest.mark.parametrize(("value", "found"), [
    ([1, 2, 3], "found 3 entries"),
    ([[1, 2], [3]], "found a 2×1/2 matrix"),
    ([[1, 2, 3], [4, 5, 6], [7, 8, 9]], "found a 3×3 matrix"),
    ([], "found 0 entries"),
    (5, "found int 5"),
])
def test_bad_shapes_are_spec_errors_naming_the_field(spec, value, found):
    with pytest.raises(SpecError) as err:
        spec.gain_matrix(PATH, value, 2)
    (issue,) = err.value.issues
    assert issue.path == PATH
    assert "expected 2 gains" in issue.message and found in issue.message
    assert "controllers.pid.Kp" in str(err.value)


def test_a_wrong_size_in_a_spec_file_is_located_at_its_line():
    text = (SPECS / "pendulum-1dof.yaml").read_text()
    bad = text.replace("pid: {kind: pid, Kp: [9], Kv: [1.5]",
                       "pid: {kind: pid, Kp: [9, 4], Kv: [1.5]")
    assert bad != text
    spec = load_spec_text(bad, path="p.yaml")
    from ctrlcheck.verify.pid_conditions import controller_gains

    with pytest.raises(SpecError) as err:
        controller_gains(spec, "pid", 1)
    (issue,) = err.value.issues
    assert issue.path == PATH and "found 2 entries" in issue.message
    line = next(i for i, t in enumerate(bad.splitlines(), 1) if "Kp: [9, 4]" in t)
    assert issue.line == line
