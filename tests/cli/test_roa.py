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
             "--max-boxes", "100000")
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
    # details are written at 1e-9 relative precision: a grid step of at most 2e-8 of the value
    assert d["certified_extent"]["e_q1"] == pytest.approx(extent, rel=2e-8)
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


class _SlowClock:
    """Stand-in for the `time` module of `ctrlcheck.verify.wallclock`: an hour per reading."""

    def __init__(self) -> None:
        self.now = 0.0

    def monotonic(self) -> float:
        self.now += 3600.0
        return self.now


def test_time_budget_reached_is_an_error_naming_it(monkeypatch: pytest.MonkeyPatch) -> None:
    """``--time-budget`` on a machine slower than it: exit 3 and the limit named, no verdict."""
    from ctrlcheck.verify import wallclock

    monkeypatch.setattr(wallclock, "time", _SlowClock())
    r = _run("roa", SPECS / "pendulum-1dof.yaml", "--controller", "pd", "--json",
             "--time-budget", "60")
    assert r.exit_code == 3, r.stdout + r.stderr
    assert r.stdout == ""  # no certificate, no verdict
    assert "wall-clock limit --time-budget 60 s reached" in r.stderr
    assert "no verdict" in r.stderr


def test_spec_time_budget_reached_in_verify_ends_the_spec_with_the_error(
        monkeypatch: pytest.MonkeyPatch) -> None:
    from ctrlcheck.verify import wallclock

    monkeypatch.setattr(wallclock, "time", _SlowClock())
    r = _run("verify", GOOD / "roa-pendulum.yaml", "--only", "roa.*", "--json", "-")
    assert r.exit_code == 3, r.stdout + r.stderr
    out = json.loads(r.stdout)
    assert out["specs"] == [] and out["exit_code"] == 3  # no verdict, no results
    (spec,) = out["errors"]
    assert spec["exit_code"] == 3
    assert spec["error"].startswith("wall-clock limit time_budget = 600 s (")
    assert "roa-pendulum.yaml:62: verify.roa.pd.certified.options.time_budget)" in spec["error"]


@pytest.mark.parametrize(("args", "expect"), [
    (("--max-boxes", "0"), "--max-boxes: expected a whole number of boxes from 1 to"),
    (("--max-boxes", "many"), "Invalid value for '--max-boxes'"),
    (("--time-budget", "0"), "--time-budget: expected a number of seconds > 0 (got 0)"),
    (("--time-budget", "-3"), "--time-budget: expected a number of seconds > 0 (got -3)"),
])
def test_bad_budgets_are_usage_errors(args: tuple[str, ...], expect: str) -> None:
    r = _run("roa", SPECS / "pendulum-1dof.yaml", "--controller", "pd", *args)
    assert r.exit_code == 2
    assert expect in r.stderr
    assert r.stdout == ""


def test_max_boxes_is_the_budget_and_no_timing_drops_wall_times() -> None:
    r = _run("roa", SPECS / "pendulum-1dof.yaml", "--controller", "pd", "--json",
             "--no-timing", "--max-boxes", "40")
    assert r.exit_code == 3, r.stdout + r.stderr  # the budget ran out: inconclusive
    d = json.loads(r.stdout)
    assert d["verdict"] == "inconclusive" and "budget of 40 boxes" in d["reason"]
    assert d["proof"]["max_boxes"] == 40 and d["proof"]["stopped"] == "budget"
    assert d["boxes"] >= 40 and d["level"] > 0
    assert "time_s" not in d and "search_s" not in d["proof"]
    assert all("s" not in t for t in d["proof"]["levels_tried"])
    # the proved level: V̇ < 0 on Ω_ρ for the numpy model above (Pérez Méndez 2022, §2.7.1)
    P, rho = np.array(d["P"]), d["level"]
    rng = np.random.default_rng(11)
    for _ in range(300):
        y = rng.normal(size=2)
        y *= np.sqrt(rho / (y @ P @ y)) * np.sqrt(rng.uniform(1e-4, 1.0))
        assert 2 * y @ P @ _pendulum_pd_loop(y, np.pi / 2) < 0, y
