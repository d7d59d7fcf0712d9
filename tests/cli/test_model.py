"""``ctrlcheck model SPEC --at ... --velocity ... --json``: numbers against closed forms.

Oracle: Pérez Méndez 2022, eq. (2.128) M and g (right as printed) and the velocity terms of
(2.125)-(2.126), with the Pelican numbers (Kelly, Santibáñez & Loría 2005,
Table 5.1); see tests/regression/test_perez_mendez_2022_planar_arm.py.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from typer.testing import CliRunner

from ctrlcheck.cli.app import app

ROOT = Path(__file__).parents[2]
ARM = ROOT / "specs" / "planar-2dof-arm.yaml"

l1, lc1, lc2, m1, m2, I1, I2, g0 = 0.26, 0.0983, 0.0229, 6.5225, 2.0458, 0.1213, 0.0116, 9.81


def _closed_form(q, qd):
    c2, h = np.cos(q[1]), m2 * l1 * lc2 * np.sin(q[1])
    M = np.array([
        [m1 * lc1**2 + m2 * l1**2 + m2 * lc2**2 + 2 * m2 * l1 * lc2 * c2 + I1 + I2,
         m2 * lc2**2 + m2 * l1 * lc2 * c2 + I2],
        [m2 * lc2**2 + m2 * l1 * lc2 * c2 + I2, m2 * lc2**2 + I2],
    ])
    g = g0 * np.array([(lc1 * m1 + m2 * l1) * np.sin(q[0]) + m2 * lc2 * np.sin(q[0] + q[1]),
                       lc2 * m2 * np.sin(q[0] + q[1])])
    Cqd = np.array([-2 * h * qd[0] * qd[1] - h * qd[1] ** 2, h * qd[0] ** 2])
    return M, g, Cqd


def test_model_json_matches_2_128():
    result = CliRunner().invoke(
        app, ["model", str(ARM), "--at", "q1=0.3,q2=-1.2", "--velocity", "q1=0.1,q2=0.4",
              "--json"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["coordinates"] == ["q1", "q2"]
    q, qd = np.array([0.3, -1.2]), np.array([0.1, 0.4])
    M, g, Cqd = _closed_form(q, qd)
    np.testing.assert_allclose(np.array(data["M"]), M, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(np.array(data["g"]).reshape(-1), g, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(np.array(data["C"]) @ qd, Cqd, rtol=1e-10, atol=1e-12)


def test_model_accepts_degrees_and_defaults_velocity_to_zero():
    result = CliRunner().invoke(app, ["model", str(ARM), "--at", "q1=90 deg,q2=0", "--json"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    _M, g, _ = _closed_form(np.array([np.pi / 2, 0.0]), np.zeros(2))
    np.testing.assert_allclose(np.array(data["g"]).reshape(-1), g, rtol=1e-10)
    np.testing.assert_allclose(np.array(data["C"]), 0.0, atol=1e-15)


def test_model_unknown_coordinate_is_usage_error():
    result = CliRunner().invoke(app, ["model", str(ARM), "--at", "q9=1", "--json"])
    assert result.exit_code == 2
    assert "q9" in result.stderr
    assert result.stdout == ""
