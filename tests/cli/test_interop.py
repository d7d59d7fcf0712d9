"""Interop: linearize --json / --mat, the JSON Schema of specs and the editor line in specs."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
import scipy.io

from ctrlcheck.cli.app import app
from ctrlcheck.cli.commands.schema import schema_text
from ctrlcheck.cli.spec_edit import update_controller
from ctrlcheck.spec import load_spec
from tests.conftest import ROOT, SPECS

SCHEMA_LINE = "# yaml-language-server: $schema=../ctrlcheck.schema.json\n"


def test_linearize_json_has_c_and_d(runner):
    res = runner.invoke(app, ["linearize", str(SPECS / "cart-pole.yaml"), "--json"])
    assert res.exit_code in (0, 1, 3), res.stderr
    doc = json.loads(res.stdout)
    A, B, C, D = (np.array(doc[k]) for k in "ABCD")
    assert C.shape == (4, 4) and D.shape == (4, 1)
    np.testing.assert_array_equal(C, np.eye(4))  # no outputs: y = x
    assert doc["outputs"] == doc["states"]
    # the cart-pole's pole row: θ̈ = g0 (mc+mp) / (l (4/3 mc + mp/3)) θ − F / (l (4/3 mc + mp/3))
    mc, mp, l, g0 = 1.0, 0.1, 0.5, 9.8
    den = l * (4 / 3 * mc + mp / 3)
    np.testing.assert_allclose(A[3, 1], g0 * (mc + mp) / den, rtol=1e-12)
    np.testing.assert_allclose(B[3, 0], -1 / den, rtol=1e-12)


def test_linearize_mat_loads_back(runner, tmp_path):
    out = tmp_path / "cp.mat"
    res = runner.invoke(app, ["linearize", str(SPECS / "cart-pole.yaml"), "--json",
                              "--mat", str(out)])
    assert res.exit_code in (0, 1, 3), res.stderr
    doc = json.loads(res.stdout)
    m = scipy.io.loadmat(out)
    for k in "ABCD":
        np.testing.assert_array_equal(m[k], np.array(doc[k]))
    assert [str(c[0][0]) for c in m["StateName"]] == doc["states"]
    assert [str(c[0][0]) for c in m["InputName"]] == doc["inputs"]
    first = out.read_bytes()
    runner.invoke(app, ["linearize", str(SPECS / "cart-pole.yaml"), "--mat", str(out)])
    assert out.read_bytes() == first  # no date in the header


def test_committed_schema_is_current_and_valid():
    committed = (ROOT / "ctrlcheck.schema.json").read_text()
    assert committed == schema_text(), "regenerate: ctrlcheck schema > ctrlcheck.schema.json"
    schema = json.loads(committed)
    assert schema["additionalProperties"] is False  # misspelled keys are errors
    assert {"name", "plant"} <= set(schema["properties"]) and "plant" in schema["required"]


def test_schema_command_prints_the_schema(runner):
    res = runner.invoke(app, ["schema"])
    assert res.exit_code == 0
    assert res.stdout == schema_text()


@pytest.mark.slow
def test_bundled_specs_point_editors_at_the_schema():
    for f in sorted(SPECS.glob("*.yaml")):
        assert f.read_text().startswith(SCHEMA_LINE), f.name
        load_spec(f)  # the comment line does not disturb the loader


def test_tune_write_keeps_the_schema_line_byte_identical(tmp_path):
    # writing a controller back with its own values changes no byte of the file
    for name in ("cart-pole.yaml", "spherical-pendulum.yaml"):
        dst = tmp_path / name
        shutil.copy(SPECS / name, dst)
        spec = load_spec(dst)
        cname, c = next((k, v) for k, v in spec.model.controllers.items()
                        if getattr(v, "K", None) is not None)
        fields = {"kind": "state_feedback", "K": [list(r) for r in c.K],
                  "states": list(c.states)}
        assert update_controller(spec, cname, fields) == spec.text, name
