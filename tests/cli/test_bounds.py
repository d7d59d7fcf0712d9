"""``ctrlcheck bounds`` and ``ctrlcheck tune --method pid``: JSON, exit codes, ``--write``.

Oracles: the pendulum of Pérez Méndez 2022, §2.7.1 (M = m lc² + I_r = 0.06 kg m², k_g = k' = m
g lc),
the 2×2 M(q2) of the planar arm in closed form, and the conditions re-derived by hand:
a tuned pendulum PID must satisfy (Kv + b) > Ki/Kp · M (the corrected (4.3) with a constant
M) and kp q̃(0) + m g lc <= 0.9 τ_max.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app
from ctrlcheck.spec import load_spec

ROOT = Path(__file__).parents[2]
SPECS = ROOT / "specs"
KEYS = ["lambda_min_M", "lambda_max_M", "beta", "k_M", "k_C1", "k_g", "k_g_elementwise",
        "k_prime"]
J_P, KG_P = 1.2 * 0.2**2 + 0.012, 1.2 * 9.81 * 0.2


def _run(*args):
    # a fixed, wide terminal: the table test parses rows, which a narrow terminal wraps
    return CliRunner(env={"COLUMNS": "200"}).invoke(app, [str(a) for a in args])


def test_bounds_json_pendulum_closed_forms():
    r = _run("bounds", SPECS / "pendulum-1dof.yaml", "--json")
    assert r.exit_code == 0, r.stderr
    assert r.stderr == ""  # the progress bar is transient
    data = json.loads(r.stdout)
    assert set(KEYS) <= set(data)
    for k in KEYS:
        assert set(data[k]) == {"lower", "upper"}
        assert data[k]["lower"] <= data[k]["upper"]
    for k in ("lambda_min_M", "lambda_max_M", "k_M", "beta"):
        assert data[k]["lower"] <= J_P <= data[k]["upper"]
    for k in ("k_g", "k_g_elementwise", "k_prime"):
        assert data[k]["lower"] <= KG_P <= data[k]["upper"]
        assert data[k]["upper"] - data[k]["lower"] <= 1e-3 * KG_P
    assert data["k_C1"] == {"lower": 0.0, "upper": 0.0}


@pytest.mark.slow
def test_bounds_gap_option_on_the_arm():
    r = _run("bounds", SPECS / "planar-2dof-arm.yaml", "--gap", "1e-4", "--json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    l1, lc1, lc2, m1, m2, i1, i2 = 0.26, 0.0983, 0.0229, 6.5225, 2.0458, 0.1213, 0.0116
    a = m1 * lc1**2 + m2 * l1**2 + m2 * lc2**2 + i1 + i2
    b, c = m2 * l1 * lc2, m2 * lc2**2 + i2
    q2 = np.linspace(-np.pi, np.pi, 200001)
    tr = a + c + 2 * b * np.cos(q2)
    det = a * c - c**2 - b**2 * np.cos(q2) ** 2
    disc = np.sqrt(tr**2 - 4 * det)
    lam_min, lam_max = ((tr - disc) / 2).min(), ((tr + disc) / 2).max()  # both at q2 = 0
    assert data["lambda_min_M"]["lower"] <= lam_min <= data["lambda_min_M"]["upper"]
    assert data["lambda_max_M"]["lower"] <= lam_max <= data["lambda_max_M"]["upper"]
    for k in KEYS:
        lo, hi = data[k]["lower"], data[k]["upper"]
        assert hi - lo <= 1e-4 * max(abs(lo), abs(hi)) + 1e-15, k
        assert data["details"][k]["converged"]


def test_bounds_table_output():
    """The Cartesian robot of Pérez Méndez 2022, §2.7.2 in closed form: the joints do not
    rotate, so M = diag(m1 + m2 + m3, m2 + m3, m3) = diag(6, 3, 1) kg is constant, C = 0 and
    g = [(m1 + m2 + m3) g0, 0, 0] (eq. (2.79)); hence λmin = 1, λmax = k_M = 6, β = 3 · 6,
    k_C1 = k_g = 0 and k' = 6 g0."""
    r = _run("bounds", SPECS / "cartesian-3dof.yaml")
    assert r.exit_code == 0, r.stderr
    assert "certified model constants" in r.stdout
    rows = {c[0]: c for c in ([x.strip() for x in ln.strip("│").split("│")]
                              for ln in r.stdout.splitlines() if ln.startswith("│ "))}
    expected = {"lambda_min_M": 1.0, "lambda_max_M": 6.0, "beta": 18.0, "k_M": 6.0,
                "k_C1": 0.0, "k_g": 0.0, "k_g_elementwise": 0.0, "k_prime": 6 * 9.81}
    assert set(rows) == set(expected)
    for name, value in expected.items():
        lower, upper, gap = (float(x) for x in rows[name][1:4])
        assert lower == pytest.approx(value, rel=1e-4, abs=1e-12), name
        assert upper == pytest.approx(value, rel=1e-4, abs=1e-12), name
        assert gap <= 1e-3, name  # the requested gap
    assert "d1 ∈ [0, 0.5], d2 ∈ [0, 0.5], d3 ∈ [0, 0.5]" in r.stdout  # the spec's travel


def test_bounds_of_a_linear_spec_is_a_usage_error():
    r = _run("bounds", SPECS / "spherical-pendulum-paper-linear.yaml", "--json")
    assert r.exit_code == 2
    assert "linear model" in r.stderr
    assert r.stdout == ""


def test_bounds_rejects_a_nonpositive_gap():
    r = _run("bounds", SPECS / "pendulum-1dof.yaml", "--gap", "0")
    assert r.exit_code == 2 and "--gap must be > 0" in r.stderr


@pytest.mark.slow
def test_tune_pid_pendulum_satisfies_the_conditions():
    r = _run("tune", SPECS / "pendulum-1dof.yaml", "--method", "pid", "--objective", "margins",
             "--json")
    assert r.exit_code == 0, (r.stdout, r.stderr)
    data = json.loads(r.stdout)
    assert data["controller"] == {"name": "pid", "kind": "pid", "gravity_compensation": True}
    kp, kv, ki = data["Kp"][0], data["Kv"][0], data["Ki"][0]
    assert ki == pytest.approx(0.02 * kv, rel=1e-5)  # the default rule: Tabla 4.2's structure
    assert kv + 0.05 > ki / kp * J_P  # corrected (4.3), M constant
    assert kp * math.pi / 2 + KG_P <= 0.9 * 15 * (1 + 1e-5)
    assert all(x["verdict"] == "pass" for x in data["results"])
    t = data["table_4_2"]
    assert t["Kp"] == [15.0]  # kp = τ_max
    init = next(x for x in t["results"] if x["check_id"].endswith("initial_torque"))
    assert init["verdict"] == "fail" and init["measured"] == pytest.approx(math.pi / 2)


@pytest.mark.slow
def test_tune_pid_rule_option_and_write(tmp_path):
    spec = tmp_path / "pendulum.yaml"
    shutil.copy(SPECS / "pendulum-1dof.yaml", spec)
    before = spec.read_text().splitlines()
    r = _run("tune", spec, "--method", "pid", "--controller", "pid", "--rule",
             "kv=c*kp, ki=0.1*kv", "--write", "--json")
    assert r.exit_code == 0, (r.stdout, r.stderr)
    data = json.loads(r.stdout)
    assert data["rule"] == "kv=c*kp, ki=0.1*kv"
    assert set(data["coefficients"]) == {"c"}
    after = spec.read_text().splitlines()
    changed = [i for i, (x, y) in enumerate(zip(before, after, strict=True)) if x != y]
    assert len(changed) == 1 and after[changed[0]].lstrip().startswith("pid:")
    ctrl = load_spec(spec).model.controllers["pid"]
    assert ctrl.Kp == [data["Kp"][0]] and ctrl.Ki == [data["Ki"][0]]
    assert ctrl.Ki[0] == pytest.approx(0.1 * ctrl.Kv[0], rel=1e-5)


@pytest.mark.parametrize(("rule", "message"), [
    ('kv=__import__("os")', "call of '__import__' is not allowed"),
    ("kv=c*kp, kv=2*kp", "assigned twice"),
    ("kx=kp", "left side must be one of kp, kv, ki"),
    ("kv=c*kp", "must define ki"),
    ("kv=ki, ki=0.02*kv", "cycle"),
])
def test_tune_pid_bad_rules_are_usage_errors(rule, message):
    r = _run("tune", SPECS / "pendulum-1dof.yaml", "--method", "pid", "--rule", rule)
    assert r.exit_code == 2, (r.stdout, r.stderr)
    assert message in r.stderr


def test_tune_pid_refuses_the_hyperbolic_pid():
    r = _run("tune", SPECS / "planar-2dof-arm.yaml", "--method", "pid", "--controller",
             "pid_tanh", "--objective", "margins")
    assert r.exit_code == 2
    assert "§3.5.2" in r.stderr


def test_tune_pid_unknown_controller_without_write():
    r = _run("tune", SPECS / "pendulum-1dof.yaml", "--method", "pid", "--controller", "nope")
    assert r.exit_code == 2 and "has no controller 'nope'" in r.stderr
