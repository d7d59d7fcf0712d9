"""The Python API (`import ctrlcheck`) and its hand-over to python-control."""

from __future__ import annotations

import json
import subprocess
import sys

import control
import numpy as np
import pytest
import scipy.linalg

import ctrlcheck
from ctrlcheck.cli.app import app
from tests.conftest import ROOT, SPECS


def test_import_is_cheap_and_api_is_listed():
    # a fresh interpreter: importing ctrlcheck must not pull in the numerical stack
    code = ("import sys, ctrlcheck; heavy = [m for m in ('numpy', 'sympy', 'control', 'cvxpy', "
            "'matplotlib') if m in sys.modules]; print(heavy, sorted(dir(ctrlcheck)))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=ROOT).stdout
    assert out.startswith("[]")
    for name in ("load", "derive", "linearize", "verify", "simulate"):
        assert name in out
    with pytest.raises(AttributeError):
        _ = ctrlcheck.no_such_function  # type: ignore[attr-defined]


def test_api_names_that_are_also_modules_stay_modules():
    import types
    from unittest import mock

    import ctrlcheck.simulate as sim
    import ctrlcheck.verify.result as result

    assert isinstance(ctrlcheck.linearize, types.ModuleType) and callable(ctrlcheck.linearize)
    assert sim is ctrlcheck.simulate and result.CheckResult is ctrlcheck.verify.result.CheckResult
    with mock.patch("ctrlcheck.linearize.EQUILIBRIUM_TOL", 0.5):
        assert ctrlcheck.linearize.EQUILIBRIUM_TOL == 0.5


def test_derive_gives_the_cart_pole_equations_of_motion():
    # closed form of the cart-pole (Florian 2007, eqs. (23)-(24) with mp l² + Jp = 4/3 mp l²)
    spec = ctrlcheck.load(SPECS / "cart-pole.yaml")
    model = ctrlcheck.derive(spec)
    mc, mp, l, g0 = 1.0, 0.1, 0.5, 9.8
    th, thd = 0.3, -0.7
    M = np.array([[mc + mp, mp * l * np.cos(th)], [mp * l * np.cos(th), 4 / 3 * mp * l**2]])
    np.testing.assert_allclose(model.M([0.0, th]), M, rtol=1e-12)
    np.testing.assert_allclose(model.g([0.0, th]), [0.0, -mp * g0 * l * np.sin(th)], atol=1e-12)
    # C q̇ is the centripetal term −mp l sin θ θ̇² on the cart
    np.testing.assert_allclose(model.C([0.0, th], [0.0, thd]) @ [0.0, thd],
                               [-mp * l * np.sin(th) * thd**2, 0.0], atol=1e-12)
    F = 2.0
    qdd = model.forward_dynamics([0.0, th], [0.0, thd], [F])
    rhs = np.array([F + mp * l * np.sin(th) * thd**2, mp * g0 * l * np.sin(th)])
    np.testing.assert_allclose(qdd, np.linalg.solve(M, rhs), rtol=1e-10)


def test_to_control_names_signals_and_uses_identity_output():
    ss = ctrlcheck.linearize(SPECS / "cart-pole.yaml")
    sys_ = ss.to_control()
    assert isinstance(sys_, control.StateSpace)
    assert sys_.state_labels == ["x", "theta", "x_dot", "theta_dot"]
    assert sys_.input_labels == ["F"]
    assert sys_.output_labels == sys_.state_labels  # no outputs: in the spec: y = x
    np.testing.assert_array_equal(sys_.C, np.eye(4))
    np.testing.assert_array_equal(sys_.D, np.zeros((4, 1)))


def test_to_control_keeps_the_spec_outputs():
    ss = ctrlcheck.linearize(SPECS / "spherical-pendulum.yaml")
    sys_ = ss.to_control()
    assert sys_.output_labels == list(ss.outputs) and len(ss.outputs) > 0
    np.testing.assert_array_equal(sys_.C, ss.C)


# slow: `tune` simulates the cart-pole, whose compiled simulator (numba) is rebuilt in every
# session's fresh cache: 35 s cold, ~5 s warm on the loaded 2-core machine; python-control
# stays in the fast subset through tests/unit/synthesize/test_requirements.py
@pytest.mark.slow
def test_control_lqr_reproduces_tune(runner):
    Q = np.diag([1.0, 10.0, 1.0, 1.0])
    R = np.array([[0.1]])
    res = runner.invoke(app, ["tune", str(SPECS / "cart-pole.yaml"), "--method", "lqr",
                              "--no-blocks", "--Q", "diag(1,10,1,1)", "--R", "0.1", "--json"])
    assert res.exit_code in (0, 1, 3), res.stdout + res.stderr
    K_tune = np.array(json.loads(res.stdout)["controller"]["K"])
    sys_ = ctrlcheck.linearize(SPECS / "cart-pole.yaml").to_control()
    K, S, _E = control.lqr(sys_, Q, R)
    np.testing.assert_allclose(K_tune, K, rtol=1e-8, atol=1e-10)
    # independently: S solves the Riccati equation AᵀS + SA − SBR⁻¹BᵀS + Q = 0, K = R⁻¹BᵀS
    A, B = sys_.A, sys_.B
    res_are = A.T @ S + S @ A - S @ B @ np.linalg.solve(R, B.T @ S) + Q
    assert np.abs(res_are).max() <= 1e-8 * np.abs(S).max()
    np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ S), rtol=1e-10)
    np.testing.assert_allclose(S, scipy.linalg.solve_continuous_are(A, B, Q, R), rtol=1e-8)
    assert np.all(np.linalg.eigvals(A - B @ K).real < 0)


def test_verify_returns_a_run_record():
    rec = ctrlcheck.verify(SPECS / "cart-pole.yaml", only="closed_loop.*")
    assert rec.outcomes and all(o.result.check_id.startswith("closed_loop.")
                                for o in rec.outcomes)
    # the spec's LQR gain stabilizes the linearization: check it directly
    ss = ctrlcheck.linearize(SPECS / "cart-pole.yaml")
    K = np.array(ctrlcheck.load(SPECS / "cart-pole.yaml").model.controllers["lqr"].K)
    stable = np.all(np.linalg.eigvals(ss.A - ss.B @ K).real < 0)
    verdict = next(o.result.verdict.value for o in rec.outcomes
                   if o.result.check_id == "closed_loop.lqr.stable")
    assert verdict == ("pass" if stable else "fail")


@pytest.mark.slow
def test_simulate_returns_a_trajectory_and_a_frame():
    tr = ctrlcheck.simulate(SPECS / "cart-pole.yaml", "lqr", duration=0.2,
                            initial={"theta": 0.05})
    assert tr.q.shape == (len(tr.t), 2) and tr.inputs == ("F",)
    pd = pytest.importorskip("pandas")
    df = tr.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns)[:2] == ["x", "theta"]
