"""The cart-pole's saturated ellipsoid (certified for the linearized loop) fails nonlinear.

Barto, Sutton & Anderson (1983) cart-pole (mc = 1 kg, mp = 0.1 kg, l = 0.5 m, |F| ≤ 10 N),
the spec's LQR K. `lyapunov.lqr.saturated_simulation` must FAIL and name a diverging
boundary start. Independent oracle: the cart-pole's Euler-Lagrange equations derived by hand
(frictionless, uniform pole with J = m l²/3 about its centre; cf. Florian 2007) integrated by
scipy's ``solve_ivp`` under continuous u = clip(−K x, ±10 N) from that start: V = xᵀPx
leaves 10³ (the cart runs away).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ctrlcheck.pipeline import RunOptions, run
from ctrlcheck.verify.result import Verdict

SPEC = Path(__file__).parents[2] / "specs" / "cart-pole.yaml"
mc, mp, l, g = 1.0, 0.1, 0.5, 9.8
J = mp * l ** 2 / 3
K = np.array([-1.0, -31.8681, -2.30297, -8.17507])


def _rhs(_t: float, s: np.ndarray) -> np.ndarray:
    _x, th, xd, thd = s
    F = float(np.clip(-K @ s, -10.0, 10.0))
    # M [ẍ, θ̈] = [F + mp l sinθ θ̇², mp g l sinθ] from the Lagrangian of the spec
    M = np.array([[mc + mp, mp * l * math.cos(th)], [mp * l * math.cos(th), mp * l ** 2 + J]])
    rhs = np.array([F + mp * l * math.sin(th) * thd ** 2, mp * g * l * math.sin(th)])
    xdd, thdd = np.linalg.solve(M, rhs)
    return np.array([xd, thd, xdd, thdd])


@pytest.mark.slow  # 688 batched boundary runs of the nonlinear loop and the search (~10 s)
def test_saturated_simulation_fails_naming_a_diverging_start_an_independent_model_confirms():
    rec = run(SPEC, RunOptions(only=("lyapunov.lqr.saturated_simulation",)))
    (o,) = [o for o in rec.outcomes if o.result.check_id == "lyapunov.lqr.saturated_simulation"]
    r = o.result
    assert r.verdict is Verdict.FAIL and o.status.value == "xfail"  # documented in the spec
    d = r.details
    assert d["samples"] >= 688 and 0.99 ** d["samples"] < 1e-3
    x0 = np.asarray(d["diverging_start"], float)
    P = np.asarray(d["P"], float)
    assert float(x0 @ P @ x0) == pytest.approx(1.0, rel=1e-9)  # on the boundary
    sol = solve_ivp(_rhs, (0.0, float(d["horizon"])), x0, rtol=1e-8, atol=1e-10)
    V = np.einsum("it,ij,jt->t", sol.y, P, sol.y)
    assert V.max() > 1e3
