"""Unit tests of `ctrlcheck.simulate.ellipsoid_checks` (boundary points, output order)."""

from __future__ import annotations

import numpy as np

from ctrlcheck.pipeline import place_outcome
from ctrlcheck.simulate import ellipsoid_checks as E
from ctrlcheck.verify.outcome import Outcome, Status
from ctrlcheck.verify.result import CheckResult


def _rng_spd(n: int, seed: int) -> np.ndarray:
    a = np.random.default_rng(seed).normal(size=(n, n))
    return a @ a.T + n * np.eye(n)


def test_boundary_points_lie_on_the_ellipsoid():
    P = _rng_spd(4, 1)
    d = np.array([[0.0, 1.0, 0.0, 0.0]])
    beta = 1 / np.sqrt(P[1, 1])
    pts = E.boundary_points(P, d, beta, 6, seed=3)
    assert len(pts) == 6
    np.testing.assert_allclose(pts[0], beta * d[0])
    np.testing.assert_allclose(pts[1], -beta * d[0])
    np.testing.assert_allclose([x @ P @ x for x in pts], 1.0, rtol=1e-12)


def test_pid_boundary_points_keep_the_integral_and_lie_on_the_ellipsoid():
    P = _rng_spd(6, 2)  # (ζ̃, q̃, q̇) of a 2-joint arm
    z0 = np.array([0.05, -0.02])
    pts = E.pid_boundary_points(P, z0, 2, 8, seed=0)
    assert len(pts) == 8
    for x in pts:
        np.testing.assert_array_equal(x[:2], z0)
        assert abs(x @ P @ x - 1.0) < 1e-12
    # the first four move along +q̃1, −q̃1, +q̃2, −q̃2 only
    for k, (i, sgn) in enumerate([(2, 1), (2, -1), (3, 1), (3, -1)]):
        y = pts[k][2:]
        assert np.count_nonzero(y) == 1 and np.sign(pts[k][i]) == sgn


def _o(cid: str) -> Outcome:
    r = CheckResult.from_bound(cid, measured=0.0, bound=1.0, sense="<=", equation="-")
    return Outcome(r, "pass", Status.OK)


def test_simulations_are_listed_right_after_their_certificate():
    out = [_o(c) for c in ("lyapunov.a.decay", "lyapunov.a.saturated", "lyapunov.b.decay",
                           "lyapunov.b.saturated", "pid.a.x")]
    for cid in ("lyapunov.a.saturated_simulation", "lyapunov.b.saturated_simulation",
                "lyapunov.c.saturated_simulation"):
        place_outcome(out, _o(cid), E._after)
    assert [o.result.check_id for o in out] == [
        "lyapunov.a.decay", "lyapunov.a.saturated", "lyapunov.a.saturated_simulation",
        "lyapunov.b.decay", "lyapunov.b.saturated", "lyapunov.b.saturated_simulation",
        "pid.a.x", "lyapunov.c.saturated_simulation"]
