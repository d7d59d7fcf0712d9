"""tune = verify: ``tune --write`` refuses gains that ``verify`` of the written spec fails.

Fixture: tests/data/specs/good/flex-joint-limit.yaml (a flexible joint, 1 N m torque limit),
LQR with Q = diag(100, 100, 1, 1), R = 1, whose command at t = 0 exceeds the limit.
Independent oracle: python-control's ``initial_response`` of the linear closed loop
ẋ = (A − BK)x from the task's start gives the command u = −Kx(t); its peak |u| (at t = 0,
before any saturation) is the peak command the sampled, saturated nonlinear simulation
measures, because the plant is linear and the first sample is taken at x(0).
"""

from __future__ import annotations

import json
import math
import re
import shutil
from pathlib import Path

import control
import numpy as np
import pytest

from ctrlcheck.cli.app import app

FIXTURE = Path(__file__).parents[1] / "data" / "specs" / "good" / "flex-joint-limit.yaml"
ARGS = ["--method", "lqr", "--Q", "diag(100,100,1,1)", "--R", "1"]
Jm, Jl, k, b = 0.01, 0.02, 5.0, 0.02  # the fixture's parameters


def _oracle_peak(K: np.ndarray) -> float:
    """Peak |K x(t)| of the linear closed loop from (30°, 30°, 0, 0) (python-control)."""
    A = np.array([[0, 0, 1, 0], [0, 0, 0, 1],
                  [-k / Jm, k / Jm, -b / Jm, 0], [k / Jl, -k / Jl, 0, -b / Jl]])
    B = np.array([[0], [0], [1 / Jm], [0]])
    sys = control.ss(A - B @ K, B, -K, 0)
    x0 = [math.radians(30), math.radians(30), 0, 0]
    resp = control.initial_response(sys, T=np.linspace(0, 4, 4001), X0=x0)
    return float(np.abs(resp.outputs).max())


@pytest.mark.slow  # derives and compiles the model, then verify's 688+ boundary simulations
def test_write_refuses_force_writes_and_verify_measures_the_printed_peak(runner, tmp_path):
    spec = tmp_path / "flex.yaml"
    shutil.copy(FIXTURE, spec)
    before = spec.read_text()
    res = runner.invoke(app, ["tune", str(spec), *ARGS, "--write"])
    assert res.exit_code == 1, res.stdout + res.stderr
    assert spec.read_text() == before  # nothing written
    m = re.search(r"verify will fail simulate\.lqr\.peak_command\.tau: fails: ([\d.]+) > 1 "
                  r"\(limit\)", res.stdout)
    assert m, res.stdout
    printed = float(re.search(r"peak input \(command before saturation\): tau ([\d.]+)",
                              res.stdout).group(1))
    assert float(m.group(1)) == pytest.approx(printed, rel=1e-3)
    assert "--force" in res.stderr

    res = runner.invoke(app, ["tune", str(spec), *ARGS, "--write", "--force"])
    assert res.exit_code == 0, res.stdout + res.stderr
    assert "controllers:" in spec.read_text()

    res = runner.invoke(app, ["verify", str(spec), "--json", "-"])
    assert res.exit_code == 1, res.stderr
    rs = {r["check_id"]: r for r in json.loads(res.stdout)["specs"][0]["results"]}
    peak = rs["simulate.lqr.peak_command.tau"]
    assert peak["verdict"] == "fail"
    assert peak["measured"] == pytest.approx(printed, rel=1e-3)  # tune printed 4 digits
    K = np.array(rs["closed_loop.lqr.stable"]["details"].get("K") or _written_K(spec))
    assert peak["measured"] == pytest.approx(_oracle_peak(K), rel=1e-5)


def _written_K(spec: Path) -> list[list[float]]:
    from ctrlcheck.spec import load_spec

    c = load_spec(spec).model.controllers["lqr"]
    return [[float(v) for v in row] for row in c.K]  # type: ignore[union-attr]
