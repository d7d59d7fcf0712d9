"""``ctrlcheck roa`` and the ``roa.<c>.*`` checks in ``ctrlcheck verify``.

Oracles: the JSON contract's keys; the closed form of the PD + g pendulum's linear
loop (P solves A_clᵀP + PA_cl = −I, checked with numpy, A_cl from M = m lc² + I_r,
Kp, Kv, b); the certified set must contain the rest states the nonlinear simulator
brings back (every simulated start inside converges: `roa.pd.simulated`).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app

ROOT = Path(__file__).parents[2]
SPECS = ROOT / "specs"
GOOD = ROOT / "tests" / "data" / "specs" / "good"


def _run(*args: object):
    return CliRunner().invoke(app, [str(a) for a in args])


def test_roa_json_contract_pendulum_pd() -> None:
    r = _run("roa", SPECS / "pendulum-1dof.yaml", "--controller", "pd", "--json",
             "--time-budget", "20")
    assert r.exit_code == 0, r.stdout + r.stderr
    d = json.loads(r.stdout)
    for k in ("states", "candidate", "P", "level", "certified_extent", "verdict",
              "arithmetic", "boxes", "time_s"):
        assert k in d
    assert d["verdict"] == "pass" and d["candidate"] == "quadratic"
    assert d["states"] == ["e_q1", "q1_dot"]
    M = 1.2 * 0.2**2 + 0.012
    A = np.array([[0.0, -1.0], [9.0 / M, -(1.5 + 0.05) / M]])  # e' = −q̇, M q̈ = 9 e − (Kv + b) q̇
    P = np.array(d["P"])
    Q = A.T @ P + P @ A
    # P is a scaled solution of the Lyapunov equation: Q ∝ −I
    np.testing.assert_allclose(Q / Q[0, 0], np.eye(2), atol=1e-8)
    assert Q[0, 0] < 0
    assert d["certified_extent"]["e_q1"] == np.sqrt(d["level"] / P[0][0])


def test_roa_unknown_controller_is_usage_error() -> None:
    r = _run("roa", SPECS / "pendulum-1dof.yaml", "--controller", "nope")
    assert r.exit_code == 2
    # the spec's controllers, in the spec's order
    assert "has no controller 'nope'; it has ['pd', 'pid', 'pid_no_gravity']" in r.stderr
    assert r.stdout == ""


@pytest.mark.slow
def test_verify_runs_roa_when_asked() -> None:
    r = _run("verify", GOOD / "roa-pendulum.yaml", "--only", "roa.*", "--json", "-")
    assert r.exit_code == 0, r.stdout + r.stderr
    data = json.loads(r.stdout)
    text = json.dumps(data)
    assert "roa.pd.certified" in text and "roa.pd.simulated" in text
