"""`ctrlcheck verify`: exit codes, failing checks named, JSON round trip, expectations."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import numpy as np
import pytest

from ctrlcheck.cli.app import app
from ctrlcheck.verify.result import CheckResult

STABLE = """
name: integrator-pair
parameters:
  a: {a}
plant:
  kind: linear
  states: [x1, x2]
  inputs: [u]
  A: [[0, 1], [0, a]]
  B: [[0], [1]]
controllers:
  k:
    kind: state_feedback
    K: [[{k1}, {k2}]]
{verify}
"""


def _write(tmp_path: Path, *, k1: float, k2: float, a: float = 0.0, verify: str = "") -> Path:
    p = tmp_path / "integrator-pair.yaml"
    p.write_text(textwrap.dedent(STABLE.format(k1=k1, k2=k2, a=a, verify=verify)))
    return p


def test_passing_spec_exits_0(runner, tmp_path):
    # x'' = u with u = -x - 2x': characteristic s^2 + 2s + 1, double pole at -1
    spec = _write(tmp_path, k1=1.0, k2=2.0)
    res = runner.invoke(app, ["verify", str(spec), "--json", "-"])
    assert res.exit_code == 0, res.stdout + res.stderr
    doc = json.loads(res.stdout)
    r = {x["check_id"]: x for x in doc["specs"][0]["results"]}
    assert r["closed_loop.k.stable"]["verdict"] == "pass"
    assert r["closed_loop.k.stable"]["measured"] == pytest.approx(-1.0, abs=1e-6)


def test_failing_spec_exits_1_and_names_the_check(runner, tmp_path):
    # u = +x - x': s^2 + s - 1 has a root at (-1 + sqrt 5)/2 = 0.618
    spec = _write(tmp_path, k1=-1.0, k2=1.0)
    res = runner.invoke(app, ["verify", str(spec)])
    assert res.exit_code == 1
    assert "FAILED closed_loop.k.stable" in res.stderr
    assert "0.618034" in res.stderr


def test_expected_failure_is_ok_and_xpass_is_reported(runner, tmp_path):
    xf = '\nverify:\n  "*.k.*": {expect: fail, note: "known bad gains"}\n'
    bad = _write(tmp_path, k1=-1.0, k2=1.0, verify=xf)
    res = runner.invoke(app, ["verify", str(bad)])
    assert res.exit_code == 0, res.stdout + res.stderr
    good = _write(tmp_path, k1=1.0, k2=2.0, verify=xf)
    res = runner.invoke(app, ["verify", str(good)])
    assert res.exit_code == 1
    assert "was expected to fail and now passes" in res.stderr


def test_threshold_from_spec_replaces_the_bound(runner, tmp_path):
    # poles at -1 (double): max Re = -1; demand <= -2 -> fails with margin -1
    th = '\nverify:\n  "closed_loop.k.stable": {max: -2}\n'
    spec = _write(tmp_path, k1=1.0, k2=2.0, verify=th)
    res = runner.invoke(app, ["verify", str(spec), "--json", "-"])
    assert res.exit_code == 1
    r = json.loads(res.stdout)["specs"][0]["results"]
    st = next(x for x in r if x["check_id"] == "closed_loop.k.stable")
    assert st["bound"] == -2.0
    assert st["margin"] == pytest.approx(-1.0, abs=1e-6)


def test_bad_spec_exits_2_with_location(runner, tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("name: bad\nplant:\n  kind: linear\n  states: [x]\n  inputs: [u]\n"
                 "  A: [[0]]\n  B: [[1]]\n  colour: red\n")
    res = runner.invoke(app, ["verify", str(p)])
    assert res.exit_code == 2
    assert f"{p}:8:3: plant.colour: unknown key" in res.stderr


def test_json_round_trips_results(runner, tmp_path):
    spec = _write(tmp_path, k1=1.0, k2=2.0)
    out = tmp_path / "out.json"
    res = runner.invoke(app, ["verify", str(spec), "--json", str(out)])
    assert res.exit_code == 0
    doc = json.loads(out.read_text())
    assert doc["specs"][0]["sha256"] == __import__("hashlib").sha256(
        spec.read_bytes()).hexdigest()
    assert {"numpy", "cvxpy", "ctrlcheck"} <= set(doc["versions"])
    for d in doc["specs"][0]["results"]:
        r = CheckResult.from_dict(d)
        back = r.to_dict()
        for key in ("check_id", "verdict", "measured", "bound", "sense", "margin", "equation"):
            assert back[key] == d[key]


def test_only_filters_checks(runner, tmp_path):
    """Only the linear.* checks run, with the numbers of the double integrator: the PBH test
    at its one eigenvalue λ = 0 is σmin([A − λI, B]) = σmin([[0, 1, 0], [0, 0, 1]]) = 1."""
    spec = _write(tmp_path, k1=1.0, k2=2.0)
    res = runner.invoke(app, ["verify", str(spec), "--only", "linear.*", "--json", "-"])
    assert res.exit_code == 0, res.stdout + res.stderr
    results = json.loads(res.stdout)["specs"][0]["results"]
    ids = [r["check_id"] for r in results]
    assert ids == ["linear.controllable", "linear.stabilizable"]
    sigma = np.linalg.svd(np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]), compute_uv=False).min()
    for r in results:
        assert r["verdict"] == "pass"
        assert r["measured"] == pytest.approx(sigma, rel=1e-12)
    full = runner.invoke(app, ["verify", str(spec), "--json", "-"])
    every = [r["check_id"] for r in json.loads(full.stdout)["specs"][0]["results"]]
    assert [i for i in every if i.startswith("linear.")] == ids and len(every) > len(ids)


def test_inconclusive_exits_3(runner, tmp_path):
    # a = 0, K = [0, 0]: A − B K = [[0, 1], [0, 0]] has the double eigenvalue 0 exactly, so
    # the margin 0 is within tolerance: not a proof of stability, not of instability
    spec = _write(tmp_path, k1=0.0, k2=0.0)
    res = runner.invoke(app, ["verify", str(spec), "--only", "closed_loop.*", "--json", "-"])
    assert res.exit_code == 3
    doc = json.loads(res.stdout)
    assert doc["exit_code"] == 3
    (r,) = doc["specs"][0]["results"]
    assert r["check_id"] == "closed_loop.k.stable" and r["verdict"] == "inconclusive"
    assert r["measured"] == 0.0 and r["margin"] == 0.0
    assert r["details"]["eigenvalues"] == [[0.0, 0.0], [0.0, 0.0]]
    assert doc["specs"][0]["counts"]["inconclusive"] == 1
    assert "INCONCLUSIVE closed_loop.k.stable: undecided: " in res.stderr
    assert "(0 against <= 0 (limit))" in res.stderr
