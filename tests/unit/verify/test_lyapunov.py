"""Unit tests of `ctrlcheck.verify.lyapunov` (what the certificates assert) and `_lmi`.

Oracles, all computed here independently of the code under test:

* closed forms: ẋ = a x (a < 0) has best quadratic decay rate exactly −a; for a
  diagonal A = diag(aᵢ) it is min |aᵢ| and the Lyapunov equation of A + σI has
  the diagonal solution Pᵢᵢ = 1 / (2(|aᵢ| − σ)); a Schur A_d = diag(dᵢ) has
  ε* = 1 − max dᵢ²;
* a polytope whose midpoint is unstable has no common quadratic Lyapunov
  function (a common P would make every convex combination Hurwitz);
* ẋ = x + sat(−3x), |u| ≤ 1, has region of attraction exactly |x| < 1 (the
  saturated input balances x at ±1), so no sound ellipsoid reaches 1;
* numpy's eigvals / eigvalsh on the matrices the JSON output carries;
* finite differences of a closed loop written here from `Plant.forward_dynamics`.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from ctrlcheck.simulate import ellipsoid_checks as E
from ctrlcheck.spec import load_spec
from ctrlcheck.verify import _lmi
from ctrlcheck.verify import lyapunov as L
from ctrlcheck.verify.lyapunov import certificates as LC
from ctrlcheck.verify.registry import CheckContext
from ctrlcheck.verify.result import Verdict

SPECS = Path(__file__).resolve().parents[3] / "specs"


def _with_verify(text: str, entry: str) -> str:
    """Add a ``verify:`` entry to a spec's text (creating the section if needed)."""
    if "\nverify:\n" in text:
        return text.replace("\nverify:\n", "\nverify:\n" + entry, 1)
    return text + "\nverify:\n" + entry


def _numpy_recheck(A, P, sigma):
    """What a third party does with the JSON: two eigvalsh calls."""
    A, P = np.asarray(A, float), np.asarray(P, float)
    return (float(np.linalg.eigvalsh(P).min()),
            float(np.linalg.eigvalsh(A.T @ P + P @ A + 2 * sigma * P).max()))


# ----- closed forms ---------------------------------------------------------------------------
@pytest.mark.parametrize("a", [-0.5, -3.0, -40.0])
def test_scalar_decay_rate_is_minus_a(a):
    r = L.certify_decay(np.array([[a]]))
    assert r.verdict is Verdict.PASS
    assert r.details["best_rate"] == -a  # exactly: the spectral abscissa of [[a]] is a
    sigma = r.details["decay_rate"]
    assert 0 < sigma < -a
    assert sigma == pytest.approx(-a, rel=2e-3)
    pmin, lmax = _numpy_recheck([[a]], r.details["P"], sigma)
    assert pmin > 0
    assert lmax < 0
    assert lmax == pytest.approx(2 * (a + sigma) * r.details["P"][0][0])


@pytest.mark.solver
@pytest.mark.parametrize("a", [-0.5, -3.0])
def test_scalar_sdp_decay_rate(a):
    r = L.certify_decay_sdp(np.array([[a]]))
    assert r.verdict is Verdict.PASS
    assert r.details["solver"].startswith("CLARABEL")
    assert r.measured <= -a
    assert r.measured == pytest.approx(-a, rel=1e-2)


def test_diagonal_stable_matrix():
    a = np.array([-1.0, -2.0, -5.0])
    A = np.diag(a)
    r = L.certify_decay(A)
    assert r.verdict is Verdict.PASS
    assert r.details["best_rate"] == 1.0
    sigma = r.details["search"]["fraction"] * 1.0  # σ = f σ* with σ* = min |aᵢ| = 1
    P = np.asarray(r.details["P"])
    d = 1 / (2 * (np.abs(a) - sigma))
    np.testing.assert_allclose(P, np.diag(d / d.min()), rtol=1e-9, atol=1e-12)  # λmin(P) = 1
    assert r.measured <= 1.0


def test_unstable_matrix_fails_by_the_eigenvalue():
    A = np.array([[0.0, 1.0], [2.0, -1.0]])  # eigenvalues 1 and −2
    r = L.certify_decay(A)
    assert r.verdict is Verdict.FAIL
    assert r.measured == pytest.approx(1.0)
    assert r.margin < 0
    assert "P" not in r.details


def test_discrete_closed_form():
    Ad = np.diag([0.5, -0.2])
    r = L.certify_discrete(Ad, sample_time=0.1)
    assert r.verdict is Verdict.PASS
    assert r.details["best_epsilon"] == pytest.approx(0.75)  # 1 − 0.5²
    eps = r.details["epsilon"]
    assert 0 < eps < 0.75
    P = np.asarray(r.details["P"])
    assert np.linalg.eigvalsh(Ad.T @ P @ Ad - (1 - eps) * P).max() < 0
    assert r.details["equivalent_rate"] == pytest.approx(-math.log(1 - eps) / 0.2)


def test_discrete_unstable_fails():
    r = L.certify_discrete(np.array([[1.1]]), sample_time=0.01)
    assert r.verdict is Verdict.FAIL
    assert r.measured == pytest.approx(1.1)


# ----- the re-check decides, not the solver ------------------------------------------------------
def test_recheck_catches_a_perturbed_P():
    A = np.array([[-1.0, 4.0], [0.0, -2.0]])
    r = L.certify_decay(A)
    assert r.verdict is Verdict.PASS
    P = np.asarray(r.details["P"])
    sigma = r.details["decay_rate"]
    assert L.recheck_decay(A, P, sigma)["ok"]
    lam, U = np.linalg.eigh(P)
    bad = P - 2 * lam[0] * np.outer(U[:, 0], U[:, 0])  # λmin(bad) = −λmin(P) < 0
    assert np.linalg.eigvalsh(bad).min() < 0
    assert not L.recheck_decay(A, bad, sigma)["ok"]
    # a P whose LMI is violated: the off-diagonal coupling flipped
    flipped = P * np.array([[1.0, -1.0], [-1.0, 1.0]])
    pmin, lmax = _numpy_recheck(A, flipped, sigma)
    assert pmin > 0 and lmax > 0
    assert not L.recheck_decay(A, flipped, sigma)["ok"]
    # no P can certify more than the spectral bound
    assert not L.recheck_decay(A, P, 1.01 * r.details["best_rate"])["ok"]


def test_claim_never_exceeds_what_P_certifies():
    A = np.array([[-2.0, 1.0], [0.0, -3.0]])
    P = np.eye(2)
    sigma, rc = LC._claim([A], P, [10.0])  # a solver claiming 10 is ignored
    assert rc["ok"]
    # for P = I the rate is −½ λmax(A + Aᵀ)
    assert sigma <= -0.5 * np.linalg.eigvalsh(A + A.T).max() + 1e-12


# ----- robust (polytopic) -----------------------------------------------------------------------
@pytest.mark.solver
def test_polytope_without_common_quadratic_lyapunov_function_is_inconclusive():
    A1 = np.array([[-1.0, 10.0], [0.0, -1.0]])
    A2 = np.array([[-1.0, 0.0], [10.0, -1.0]])
    assert np.linalg.eigvals(A1).real.max() < 0 and np.linalg.eigvals(A2).real.max() < 0
    assert np.linalg.eigvals((A1 + A2) / 2).real.max() > 0  # eigenvalues −1 ± 5
    r = L.certify_robust([A1, A2])
    assert r.verdict is Verdict.INCONCLUSIVE
    assert "P" not in r.details


@pytest.mark.solver
def test_polytope_with_common_identity_certificate():
    A1, A2 = np.diag([-1.0, -2.0]), np.diag([-2.0, -1.0])  # P = I gives σ = 1 for both
    r = L.certify_robust([A1, A2], vertex_points=[{"p": 0.0}, {"p": 1.0}])
    assert r.verdict is Verdict.PASS
    assert 0.98 <= r.measured <= 1.0
    P = np.asarray(r.details["P"])
    for A in (A1, A2):
        pmin, lmax = _numpy_recheck(A, P, r.measured)
        assert pmin > 0 and lmax < 0


def test_robust_fails_when_a_sample_is_unstable():
    r = L.certify_robust([np.diag([-1.0, -1.0])], samples=[np.diag([0.5, -1.0])],
                         sample_points=[{"k": 3.0}])
    assert r.verdict is Verdict.FAIL
    assert r.measured == pytest.approx(0.5)
    assert r.details["unstable_point"] == {"k": 3.0}


# ----- saturated input ----------------------------------------------------------------------------
@pytest.mark.solver
def test_saturated_scalar_ellipsoid_is_inside_the_region_of_attraction():
    # ẋ = x + sat(−3x), |u| ≤ 1: linear region |x| ≤ 1/3, region of attraction |x| < 1
    res, cert = L.certify_saturated(np.array([[1.0]]), np.array([[1.0]]), np.array([[3.0]]),
                                    np.array([1.0]), np.array([[1.0]]))
    assert res.verdict is Verdict.PASS
    beta = res.details["beta"]
    assert 1 / 3 < beta < 1.0
    assert res.measured == pytest.approx(math.degrees(beta))
    assert cert is not None and cert["beta"] == beta


# ----- Pérez Méndez 2022, eq. (3.27)
def test_pid_bound_matrix_closed_form():
    Q = L.pid_bound_matrix(np.diag([2.0, 3.0]), np.diag([4.0, 1.0]), 0.5, 1.0, 2.0)
    np.testing.assert_allclose(Q, [[1.0 / 0.25, 0, 0], [0, 2.0, -2.0], [0, -2.0, 2.0]])
    # (3.21) left side: Q ≻ 0 iff α < λmin{M} λmin{Kv} / λMax{M}² = 1·2/4 = 0.5
    assert np.linalg.eigvalsh(Q).min() == pytest.approx(0.0, abs=1e-12)
    Q2 = L.pid_bound_matrix(np.diag([2.0, 3.0]), np.diag([4.0, 1.0]), 0.4, 1.0, 2.0)
    assert np.linalg.eigvalsh(Q2).min() > 0


# ----- manipulator linearization against finite differences ---------------------------------
def _frictionless_arm(tmp_path: Path, controllers: str) -> Path:
    text = (SPECS / "planar-2dof-arm.yaml").read_text()
    text = text.replace("friction: {viscous: 2.288, coulomb: 7.17, static: 8.0}",
                        "friction: {viscous: 2.288}")
    text = text.replace("friction: {viscous: 0.175, coulomb: 1.734, static: 2.0}",
                        "friction: {viscous: 0.175}")
    text = text.split("\ncontrollers:")[0]  # the bundled controllers and verify: go
    p = tmp_path / "arm.yaml"
    p.write_text(text + "\ncontrollers:\n" + controllers)
    return p


def _fd_jacobian(f, x, h=1e-6):
    n = len(x)
    J = np.zeros((n, n))
    for i in range(n):
        e = np.zeros(n)
        e[i] = h
        J[:, i] = (f(x + e) - f(x - e)) / (2 * h)
    return J


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["pid", "pid_nogc", "pid_tanh"])
def test_pid_linearization_matches_finite_differences(tmp_path, kind):
    ctrl = {"pid": "  c:\n    kind: pid\n    Kp: [30, 30]\n    Kv: [7, 3]\n    Ki: [70, 100]\n",
            "pid_nogc": "  c:\n    kind: pid\n    Kp: [30, 30]\n    Kv: [7, 3]\n"
                        "    Ki: [70, 100]\n    gravity_compensation: false\n",
            "pid_tanh": "  c:\n    kind: pid_tanh\n    Kp: [30, 30]\n    Kv: [7, 3]\n"
                        "    Ki: [70, 100]\n    alpha: 3\n"}[kind]
    spec = load_spec(_frictionless_arm(tmp_path, ctrl))
    ctx = CheckContext(spec)
    plant = ctx.model
    cl = L.closed_loop(ctx, "c")
    q_d = np.radians([45.0, 90.0])  # the spec's task target
    np.testing.assert_allclose(cl.info["q_d"], q_d)
    Kp, Kv, Ki = np.diag([30.0, 30.0]), np.diag([7.0, 3.0]), np.diag([70.0, 100.0])
    gc = kind != "pid_nogc"
    xi_star = np.zeros(2) if gc else np.linalg.solve(Ki, plant.g(q_d))

    def s(x):  # Pérez Méndez 2022, eq. (3.57): sinh x / (1 + cosh x)
        return np.sinh(x) / (1 + np.cosh(x))

    def f(z):  # z = (ξ − ξ*, q̃, q̇), written from the control laws directly
        xi, e, qd = z[:2] + xi_star, z[2:4], z[4:]
        q = q_d - e
        if kind == "pid_tanh":
            tau = Kp @ s(3 * e) + Ki @ xi - Kv @ s(3 * qd) + plant.g(q)
            dxi = s(3 * e)
        else:
            tau = Kp @ e + Ki @ xi - Kv @ qd + (plant.g(q) if gc else 0)
            dxi = e
        return np.concatenate([dxi, -qd, plant.forward_dynamics(q, qd, tau)])

    J = _fd_jacobian(f, np.zeros(6))
    if kind == "pid_tanh":  # the code's state is ∫q̃, the law's ∫s(3q̃) ≈ (3/2)∫q̃
        D = np.diag([1.5, 1.5, 1, 1, 1, 1])
        J = np.linalg.inv(D) @ J @ D
    np.testing.assert_allclose(cl.A_cl, J, atol=1e-5 * np.abs(J).max())


@pytest.mark.slow
def test_pd_without_gravity_compensation_has_an_offset(tmp_path):
    spec = load_spec(_frictionless_arm(
        tmp_path, "  c:\n    kind: pd\n    Kp: [30, 30]\n    Kv: [7, 3]\n"
                  "    gravity_compensation: false\n"))
    ctx = CheckContext(spec)
    plant = ctx.model
    cl = L.closed_loop(ctx, "c")
    q_d, q_star = cl.info["q_d"], cl.info["q_star"]
    Kp = np.diag([30.0, 30.0])
    np.testing.assert_allclose(Kp @ (q_d - q_star), plant.g(q_star), atol=1e-9)
    assert np.abs(q_d - q_star).max() > 1e-3

    def f(z):
        e, qd = z[:2], z[2:]
        q = q_star - e  # e = q̃ − q̃*
        tau = Kp @ (q_d - q) - np.diag([7.0, 3.0]) @ qd
        return np.concatenate([-qd, plant.forward_dynamics(q, qd, tau)])

    J = _fd_jacobian(f, np.zeros(4))
    np.testing.assert_allclose(cl.A_cl, J, atol=1e-5 * np.abs(J).max())


# ----- spec-level results --------------------------------------------------------------------
def test_paper_gains_fail_by_the_direct_test():
    spec = load_spec(SPECS / "spherical-pendulum-paper-linear.yaml")
    ctx = CheckContext(spec)
    m = ctx.model
    rs = {r.check_id: r for r in L.check_lyapunov(ctx, "paper_pd")}
    K = np.array([[-3, 40, -1, 1, 0, 0, 0, 0], [0, 0, 0, 0, -1, 40, -1, 1.5]], float)
    expected = np.linalg.eigvals(m.A - m.B @ K).real.max()  # the spec's printed model
    r = rs["lyapunov.paper_pd.decay"]
    assert r.verdict is Verdict.FAIL
    assert r.measured == pytest.approx(expected, rel=1e-9)
    assert rs["lyapunov.paper_pd.discrete"].verdict is Verdict.FAIL


@pytest.mark.solver
def test_cli_json_certificate_rechecks_with_numpy(tmp_path, runner):
    from ctrlcheck.cli.app import app

    text = (SPECS / "cart-pole.yaml").read_text()
    spec_path = tmp_path / "cart-pole.yaml"
    spec_path.write_text(_with_verify(text, "  lyapunov.*:\n    options: {simulations: 0}\n"))
    res = runner.invoke(app, ["lyapunov", str(spec_path), "--controller", "lqr", "--json"])
    assert res.exit_code == 0, res.stdout + res.stderr
    doc = json.loads(res.stdout)
    by_id = {r["check_id"]: r for r in doc["results"]}
    assert set(by_id) == {"lyapunov.lqr.decay", "lyapunov.lqr.decay_sdp",
                          "lyapunov.lqr.robust", "lyapunov.lqr.saturated"}
    for cid in ("lyapunov.lqr.decay", "lyapunov.lqr.decay_sdp"):
        d = by_id[cid]["details"]
        assert by_id[cid]["verdict"] == "pass"
        assert {"P", "A_cl", "decay_rate", "solver", "status", "recheck"} <= set(d)
        pmin, lmax = _numpy_recheck(d["A_cl"], d["P"], d["decay_rate"])
        assert pmin > 0 and lmax < 0
        # and the A_cl really is the cart-pole under the spec's gain: same spectrum
        assert max(np.linalg.eigvals(np.asarray(d["A_cl"])).real) == pytest.approx(
            -d["best_rate"])
    rob = by_id["lyapunov.lqr.robust"]["details"]
    assert len(rob["vertex_A_cl"]) == 8  # mc, mp, l have ranges
    for Av in rob["vertex_A_cl"]:
        pmin, lmax = _numpy_recheck(Av, rob["P"], rob["decay_rate"])
        assert pmin > 0 and lmax < 0
    assert rob["binding_vertex"] in rob["vertex_points"]
    sat = by_id["lyapunov.lqr.saturated"]
    assert sat["verdict"] == "pass"
    P = np.asarray(sat["details"]["P"])
    theta = sat["details"]["states"].index("theta")
    assert math.degrees(1 / math.sqrt(P[theta, theta])) >= sat["measured"] - 1e-9


@pytest.mark.slow
def test_simulation_fallback_on_the_nonlinear_plant(monkeypatch):
    """With the simulator unavailable the check integrates the plant itself, and says so."""
    import ctrlcheck.simulate as sim

    def refuse(*args, **kwargs):
        raise RuntimeError("simulator disabled in this test")

    monkeypatch.setattr(sim, "simulate", refuse)
    spec = load_spec(SPECS / "cart-pole.yaml")
    ctx = CheckContext(spec)
    cl = L.closed_loop(ctx, "lqr")
    # a tiny ellipsoid around upright: every boundary run must converge
    P = np.eye(4) * 1e4
    cert = {"P": P, "beta": 1e-2, "directions": np.array([[0, 1.0, 0, 0]])}
    r = E.simulate_ellipsoid(ctx, cl, cert, check_id="x", count=2, horizon=8.0, rate=0.8)
    assert r.verdict is Verdict.PASS
    assert all("solve_ivp" in run["simulator"] for run in r.details["runs"])
    # and a huge one (tilts of 3 rad): the nonlinear plant does not come back
    cert = {"P": np.diag([1e-2, 1 / 9, 1e-2, 1e-2]), "beta": 3.0,
            "directions": np.array([[0, 1.0, 0, 0]])}
    r = E.simulate_ellipsoid(ctx, cl, cert, check_id="x", count=2, horizon=8.0, rate=0.8)
    assert r.verdict is not Verdict.PASS


def test_unknown_option_is_a_spec_error(tmp_path):
    from ctrlcheck.errors import SpecError

    text = (SPECS / "cart-pole.yaml").read_text()
    p = tmp_path / "cp.yaml"
    p.write_text(_with_verify(text, "  lyapunov.*:\n    options: {simulation: 3}\n"))
    spec = load_spec(p)
    ctx = CheckContext(spec, entries=[{"key": "lyapunov.*", "options": {"simulation": 3}}])
    with pytest.raises(SpecError, match="unknown option 'simulation'"):
        L.check_lyapunov(ctx, "lqr")


def test_exact_route_is_fast_at_64_states():
    import time

    rng = np.random.default_rng(0)
    A = rng.normal(size=(64, 64)) / 8
    A -= (np.linalg.eigvals(A).real.max() + 0.5) * np.eye(64)
    L.certify_decay(A)  # warm up (imports)
    t0 = time.perf_counter()
    r = L.certify_decay(A)
    dt = time.perf_counter() - t0
    assert r.verdict is Verdict.PASS
    assert dt < 0.5  # target 50 ms (benchmarks/bench_lyapunov.py); loose on a shared machine
    assert r.details["best_rate"] == pytest.approx(0.5)


def test_lmi_rate_of_closed_form():
    # for P = I: −½ λmax(A + Aᵀ)
    A = np.array([[-1.0, 3.0], [0.0, -2.0]])
    assert _lmi.rate_of(np.eye(2), A) == pytest.approx(-0.5 * np.linalg.eigvalsh(A + A.T).max())
    assert _lmi.rate_of(-np.eye(2), A) == -math.inf


# ----- saturated certificate of PD/PID loops (manipulator effort limits) ---------------------
PENDULUM = """name: pendulum-test
title: 1-DOF pendulum for the saturated PD certificate
source: "test fixture: M = m lc^2 = 0.25 kg m^2, g(q) = m g0 lc sin q"
parameters:
  m: 1.0
  lc: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [q1]
  kinetic: 0.5*m*lc**2*q1_dot**2
  potential: m*g0*lc*(1 - cos(q1))
  inputs: {{q1: tau1}}
  friction: {{q1: {{viscous: 0.1}}}}
  limits: {{q1: {{effort: {effort}}}}}
operating_points:
  home:
    coordinates: {{q1: 0}}
controllers:
  pd: {{kind: pd, Kp: [20], Kv: [3], sample_time: 0.0025}}
task:
  initial: {{q1: 0}}
  target: {{q1: 60 deg}}
  duration: 5
"""
#: g(q_d) = m g0 lc sin 60° = 4.905·√3/2 = 4.2479 N m; ∂g/∂q = m g0 lc cos 60° = 2.4525
G_QD = 1.0 * 9.81 * 0.5 * math.sin(math.radians(60))
DG_QD = 1.0 * 9.81 * 0.5 * math.cos(math.radians(60))


def _pendulum(tmp_path: Path, effort: float):
    p = tmp_path / "pendulum.yaml"
    p.write_text(PENDULUM.format(effort=effort))
    return CheckContext(load_spec(p))


def test_pd_open_loop_and_gain_of_the_pendulum_in_closed_form(tmp_path):
    ctx = _pendulum(tmp_path, 30.0)
    cl = L.closed_loop(ctx, "pd")
    # x = (q̃, q̇), q = q_d − q̃; with u = g(q_d) held:
    # 0.25 q̈ = g(q_d) − g(q_d − q̃) − 0.1 q̇ ≈ g'(q_d) q̃ − 0.1 q̇, and q̃' = −q̇
    A = np.array([[0.0, -1.0], [DG_QD / 0.25, -0.1 / 0.25]])
    B = np.array([[0.0], [1 / 0.25]])
    # v = Kp q̃ − Kv q̇ + (g(q) − g(q_d)) ≈ (20 − g') q̃ − 3 q̇ = −K x
    K = -np.array([[20.0 - DG_QD, -3.0]])
    np.testing.assert_allclose(cl.A, A, atol=1e-9)
    np.testing.assert_allclose(cl.B, B, atol=1e-12)
    np.testing.assert_allclose(cl.K, K, atol=1e-9)
    np.testing.assert_allclose(cl.u0, [G_QD], rtol=1e-12)
    np.testing.assert_allclose(cl.A - cl.B @ cl.K, cl.A_cl, atol=1e-9)


@pytest.mark.parametrize("kind", ["pid", "pid_nogc", "pid_tanh"])
def test_pid_open_loop_matches_finite_differences(tmp_path, kind):
    """A of `pid_open_loop` is the plant at constant u = u*; A − BK is the closed loop."""
    ctrl = {"pid": "  c:\n    kind: pid\n    Kp: [30, 30]\n    Kv: [7, 3]\n    Ki: [70, 100]\n",
            "pid_nogc": "  c:\n    kind: pid\n    Kp: [30, 30]\n    Kv: [7, 3]\n"
                        "    Ki: [70, 100]\n    gravity_compensation: false\n",
            "pid_tanh": "  c:\n    kind: pid_tanh\n    Kp: [30, 30]\n    Kv: [7, 3]\n"
                        "    Ki: [70, 100]\n    alpha: 3\n"}[kind]
    ctx = CheckContext(load_spec(_frictionless_arm(tmp_path, ctrl)))
    plant = ctx.model
    cl = L.closed_loop(ctx, "c")
    q_d = np.radians([45.0, 90.0])
    u_star = plant.g(q_d)
    np.testing.assert_allclose(cl.u0, u_star, atol=1e-12)

    def f(z):  # z = (ζ̃, q̃, q̇) with the input frozen at u*
        e, qd = z[2:4], z[4:]
        return np.concatenate([e, -qd, plant.forward_dynamics(q_d - e, qd, u_star)])

    J = _fd_jacobian(f, np.zeros(6))
    np.testing.assert_allclose(cl.A, J, atol=1e-5 * np.abs(J).max())
    np.testing.assert_allclose(cl.A - cl.B @ cl.K, cl.A_cl, atol=1e-9 * np.abs(J).max())
    np.testing.assert_allclose(cl.limits, [150.0, 15.0])


@pytest.mark.solver
def test_saturated_pd_pendulum_certificate_rechecks_and_simulations_converge(tmp_path):
    ctx = _pendulum(tmp_path, 30.0)
    rs = {r.check_id: r for r in L.check_lyapunov(ctx, "pd") + E.ellipsoid_simulations(ctx, "pd")}
    sat, sim = rs["lyapunov.pd.saturated"], rs["lyapunov.pd.saturated_simulation"]
    assert sat.verdict is Verdict.PASS
    d = sat.details
    P, G, t = (np.asarray(d[k], float) for k in ("P", "G", "T"))
    A, B, K = (np.asarray(d[k], float) for k in ("A", "B", "K"))
    vbar = 30.0 - G_QD  # the symmetric limit of v = u − g(q_d)
    np.testing.assert_allclose(d["v_limit"], [vbar], rtol=1e-12)
    # what a third party re-checks with numpy: P ≻ 0, the sector LMI, the inclusion
    sigma = d["decay_rate"]
    Acl, F, T = A - B @ K, -K, np.diag(t)
    M = np.block([[Acl.T @ P + P @ Acl + 2 * sigma * P, -P @ B + G.T @ T],
                  [-B.T @ P + T @ G, -2 * T]])
    assert np.linalg.eigvalsh(P).min() > 0
    assert t.min() > 0
    assert np.linalg.eigvalsh(M).max() < 0
    assert float((F - G)[0] @ np.linalg.inv(P) @ (F - G)[0]) < vbar ** 2
    # the certified error along q̃ is where the ray t·e₁ leaves xᵀPx ≤ 1
    deg = math.degrees(1 / math.sqrt(P[0, 0]))
    assert d["certified_error_deg"]["q1"] == pytest.approx(deg, rel=1e-12)
    assert sat.measured == pytest.approx(deg, rel=1e-9)
    assert sim.verdict is Verdict.PASS
    runs = sim.details["runs"]
    # ±q̃ single runs and the search's worst start; 688 batched samples (0.99^688 < 1e-3)
    assert len(runs) == 3 and all(r["outcome"] == "converged" for r in runs)
    assert sim.details["samples"] == 688 and sim.details["sampled_converged"] == 688
    for r in runs:  # every start is on the boundary
        x0 = np.asarray(r["x0"], float)
        assert float(x0 @ P @ x0) == pytest.approx(1.0, rel=1e-9)


def test_saturated_pd_inconclusive_when_the_limit_cannot_hold_gravity(tmp_path):
    ctx = _pendulum(tmp_path, 4.0)  # τmax = 4 N m < g(q_d) = 4.248 N m
    rs = {r.check_id: r for r in L.check_lyapunov(ctx, "pd") + E.ellipsoid_simulations(ctx, "pd")}
    sat = rs["lyapunov.pd.saturated"]
    assert sat.verdict is Verdict.INCONCLUSIVE
    assert "lyapunov.pd.saturated_simulation" not in rs
    assert "gravity" in sat.details["reason"]
    np.testing.assert_allclose(sat.details["v_limit"], [4.0 - G_QD], rtol=1e-12)


def test_pid_discrete_matches_a_stepwise_sampled_data_simulation():
    """A_d of `pid_discrete` equals one period of the sampled loop computed independently.

    Oracle: a 1-DOF plant q̈ = −a q̇ + b u written in (q̃, q̇) with the input held over the
    period (scipy expm of the augmented matrix), and the controller's integral summed by
    forward Euler after computing u, exactly as the sampled controller does.
    """
    import scipy.linalg

    from ctrlcheck.verify.lyapunov import pid_discrete

    a, b, h = 0.7, 2.0, 0.01
    kp, kv, ki = 5.0, 1.5, 0.8
    # states (ζ̃, q̃, q̇): ζ̃' = q̃, q̃' = −q̇, q̇'' = −a q̇ + b v; v = ki ζ̃ + kp q̃ − kv q̇ = −K x
    A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0, -a]])
    B = np.array([[0.0], [0.0], [b]])
    K = -np.array([[ki, kp, -kv]])
    Ad = pid_discrete(A, B, K, h, 1)
    x = np.array([0.3, -0.2, 0.5])
    for _ in range(5):
        zeta, z = x[0], x[1:]
        v = ki * zeta + kp * z[0] - kv * z[1]
        E = scipy.linalg.expm(np.block([[A[1:, 1:] * h, B[1:] * h], [np.zeros((1, 3))]]))
        z_next = E[:2, :2] @ z + E[:2, 2] * v
        x_next = np.concatenate([[zeta + h * z[0]], z_next])
        np.testing.assert_allclose(Ad @ x, x_next, rtol=1e-12, atol=1e-14)
        x = x_next
