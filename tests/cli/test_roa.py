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


def _pendulum_pd_loop(x: np.ndarray, q_d: float) -> np.ndarray:
    """(ė, q̈) of the PD + g pendulum of Pérez Méndez 2022, §2.7.1 with the 15 N m limit:
    M q̈ + m g lc sin q + b q̇ = sat(Kp e − Kv q̇ + m g lc sin q), e = q_d − q."""
    m, lc, ir, b, g0 = 1.2, 0.2, 0.012, 0.05, 9.81
    e, v = x
    g = m * g0 * lc * np.sin(q_d - e)
    tau = np.clip(9.0 * e - 1.5 * v + g, -15.0, 15.0)
    return np.array([-v, (tau - g - b * v) / (m * lc**2 + ir)])


@pytest.mark.slow
def test_verify_runs_roa_when_asked() -> None:
    """The certified level set {V ≤ ρ} around the 90° target: V̇ < 0 at random points of it
    (numpy dynamics above), V̇ ≥ 0 at the counterexample that refutes the next level, the
    extent along the e axis is √(ρ / P₁₁), and no simulated start inside diverges."""
    r = _run("verify", GOOD / "roa-pendulum.yaml", "--only", "roa.*", "--json", "-")
    assert r.exit_code == 0, r.stdout + r.stderr
    res = {x["check_id"]: x for x in json.loads(r.stdout)["specs"][0]["results"]}
    assert set(res) == {"roa.pd.certified", "roa.pd.simulated"}
    cert = res["roa.pd.certified"]
    d = cert["details"]
    assert cert["verdict"] == "pass" and d["states"] == ["e_q1", "q1_dot"]
    P, rho = np.array(d["P"]), d["level"]
    extent = np.sqrt(rho / P[0, 0])  # along the e axis (q̇ = 0) of the ellipse
    assert d["certified_extent"]["e_q1"] == pytest.approx(extent, rel=1e-12)
    assert extent >= d["min_extent"]["e_q1"] == pytest.approx(np.pi / 2, rel=1e-7)
    q_d = np.pi / 2  # the task's target
    rng = np.random.default_rng(3)
    for _ in range(2000):
        y = rng.normal(size=2)
        y *= np.sqrt(rho / (y @ P @ y)) * np.sqrt(rng.uniform(1e-4, 1.0))
        assert 2 * y @ P @ _pendulum_pd_loop(y, q_d) < 0, y
    cex = np.array([d["counterexample"]["e_q1"], d["counterexample"]["q1_dot"]])
    assert cex @ P @ cex == pytest.approx(d["level_refuted"], rel=1e-9)
    assert d["level_refuted"] > rho
    assert 2 * cex @ P @ _pendulum_pd_loop(cex, q_d) >= 0
    sim = res["roa.pd.simulated"]
    assert sim["verdict"] == "pass" and sim["measured"] == 0.0
    assert sim["details"]["inside_diverged"] == 0 and sim["details"]["inside"] > 0
