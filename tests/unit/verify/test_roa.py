"""Certified regions of attraction (`ctrlcheck.verify.roa`) and the interval walker.

Oracles: numpy eigenvalues (an unstable linearization, a candidate whose V̇ is
not negative definite), the plant's own numeric forward dynamics
(`Plant.forward_dynamics`, lambdify, independent of the interval walker) for the
counterexample and for V̇ sampled inside the certified set, lambdify for the
enclosures, mpmath at 60 digits / exact fractions for the outward rounding, the
closed form ρ = minᵢ hᵢ²/(P⁻¹)ᵢᵢ of a loop that is exactly linear, and arb
re-proving the leaves of the numpy search.
"""

from __future__ import annotations

from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.spec import load_spec
from ctrlcheck.verify import roa
from ctrlcheck.verify import roa_enclosures as E
from ctrlcheck.verify import roa_meanvalue as MV
from ctrlcheck.verify import roa_search as S
from ctrlcheck.verify._intervals import (
    FloatBoxes,
    Program,
    arb_interval,
    arb_negative_definite,
    lower,
    upper,
)
from ctrlcheck.verify.registry import CheckContext
from ctrlcheck.verify.result import Verdict
from ctrlcheck.verify.roa_arith import ArbOps, VectorOps
from ctrlcheck.verify.rounded import RoundedBoxes

SPECS = Path(__file__).resolve().parents[3] / "specs"


def _ctx(text: str | None = None, tmp_path: Path | None = None) -> CheckContext:
    path = SPECS / "pendulum-1dof.yaml"
    if text is not None:
        assert tmp_path is not None
        path = tmp_path / "p.yaml"
        path.write_text(text)
    return CheckContext(load_spec(path))


def test_unstable_controller_is_never_certified(tmp_path: Path) -> None:
    text = (SPECS / "pendulum-1dof.yaml").read_text().replace(
        "pd: {kind: pd, Kp: [9], Kv: [1.5]", "pd: {kind: pd, Kp: [-9], Kv: [1.5]")
    ctx = _ctx(text, tmp_path)
    rl = roa.loop_of(ctx, "pd")
    assert np.max(np.linalg.eigvals(rl.A_cl).real) > 0  # numpy: the linearization is unstable
    P = np.eye(2)
    cert = roa.certify(rl, P, max_boxes=200_000)
    assert cert.verdict is Verdict.FAIL
    assert cert.level == 0.0
    r = roa.result_of(cert, "roa.pd.certified")
    assert r.verdict is Verdict.FAIL and r.margin < 0


def test_perturbed_candidate_is_refuted_with_a_counterexample() -> None:
    ctx = _ctx()
    rl = roa.loop_of(ctx, "pd")
    # V = e_q² + 1e-4 q̇²: along q̇ alone, V̇ = 2e-4 q̇ q̈ + 2 e_q ė_q has the sign of
    # −q̇² (1e-4 (Kv + b)/M + ...) but the cross term −2 e_q q̇ dominates: not a Lyapunov P
    P = np.diag([1.0, 1e-4])
    Q = P @ rl.A_cl + rl.A_cl.T @ P
    assert np.linalg.eigvalsh(Q).max() > 0  # numpy: V̇ is indefinite near x*
    cert = roa.certify(rl, P, max_boxes=200_000)
    assert cert.verdict is Verdict.FAIL
    assert cert.counterexample is not None
    # re-evaluate V̇ at the counterexample with the plant's numeric model (lambdify path)
    plant = ctx.model
    e = cert.counterexample
    q_d = np.pi / 2  # the task's target, 90 degrees
    q = np.array([q_d - e[0]])
    qd = np.array([e[1]])
    tau = 9 * (q_d - q) - 1.5 * qd + plant.g(q)
    tau = np.clip(tau, -15, 15)
    qdd = plant.forward_dynamics(q, qd, tau)
    f = np.array([-qd[0], qdd[0]])
    assert 2 * e @ P @ f >= 0


def test_pendulum_pd_region_is_certified_rigorously() -> None:
    ctx = _ctx()
    cert = roa.certificate_for(ctx, "pd", {"max_boxes": 1_000_000})
    assert cert.verdict is Verdict.PASS
    assert "arb" in cert.arithmetic
    # the extent along q̃ exceeds the unsaturated band |Kp q̃| <= 15 − m g lc (closed form)
    m, g0, lc = 1.2, 9.81, 0.2
    assert cert.extent["e_q1"] > 0.5 * (15 - m * g0 * lc) / 9


_x, _y = sp.symbols("x y", real=True)
_EXPRS = [sp.sin(_x) * sp.cos(_y) ** 2 + _x * _y / (2 + sp.cos(_x)),
          (3 * _x**2 - _y) / (5 + sp.sin(_y) ** 2), sp.Rational(1, 3) * _x**3 - 0.1 * _y]


@pytest.mark.slow
@settings(max_examples=60, deadline=None)
@given(cx=st.floats(-3, 3), cy=st.floats(-3, 3), rx=st.floats(0, 1), ry=st.floats(0, 1),
       tx=st.floats(0, 1), ty=st.floats(0, 1))
def test_enclosures_contain_point_values(cx: float, cy: float, rx: float, ry: float,
                                         tx: float, ty: float) -> None:
    prog = Program(_EXPRS)
    f = sp.lambdify([_x, _y], _EXPRS, modules="numpy")
    px, py = cx - rx + 2 * rx * tx, cy - ry + 2 * ry * ty
    vals = f(px, py)
    fl = prog.floats({_x: FloatBoxes(np.array([cx - rx]), np.array([cx + rx])),
                      _y: FloatBoxes(np.array([cy - ry]), np.array([cy + ry]))})
    ab = prog.arb({_x: arb_interval(cx - rx, cx + rx), _y: arb_interval(cy - ry, cy + ry)})
    rd = prog.rounded({_x: RoundedBoxes(np.array([cx - rx]), np.array([cx + rx])),
                       _y: RoundedBoxes(np.array([cy - ry]), np.array([cy + ry]))})
    for v, a, b, c in zip(vals, fl, ab, rd, strict=True):
        tol = 1e-12 * max(1.0, abs(v))
        assert float(a.lo[0]) - tol <= v <= float(a.hi[0]) + tol
        assert lower(b) - tol <= v <= upper(b) + tol
        assert float(np.min(c.lo)) - tol <= v <= float(np.max(c.hi)) + tol


def test_arb_is_outward_rounded() -> None:
    # sin(0.1)·3 − 0.3 cos(0.1)... at 60 digits (mpmath) lies inside the 53-bit arb ball,
    # whose float ends straddle it; plain float evaluation is off the exact value
    prog = Program([sp.sin(_x) * 3 - sp.Rational(3, 10) * sp.cos(_x) + _x**7 / 7])
    (b,) = prog.arb({_x: arb_interval(0.1, 0.1)})
    mpmath.mp.dps = 60
    x = mpmath.mpf(0.1)  # the double nearest 0.1, exactly
    exact = mpmath.sin(x) * 3 - mpmath.mpf(3) / 10 * mpmath.cos(x) + x**7 / 7
    assert mpmath.mpf(lower(b)) <= exact <= mpmath.mpf(upper(b))
    assert lower(b) < upper(b)
    assert b.rad() > 0  # rounding is carried in the radius, not dropped


def test_negative_definite_check_agrees_with_numpy() -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        A = rng.normal(size=(3, 3))
        S_ = A + A.T - rng.uniform(0, 6) * np.eye(3)
        ball = [[arb_interval(float(v), float(v)) for v in row] for row in S_]
        lam = np.linalg.eigvalsh(S_).max()
        if abs(lam) > 1e-9:
            assert arb_negative_definite(ball) == (lam < 0)
            iv = [[RoundedBoxes(np.array([v])) for v in row] for row in S_]
            assert bool(VectorOps(1).neg_definite(iv)[0]) == (lam < 0)


def test_json_contract_fields() -> None:
    cert = roa.certificate_for(_ctx(), "pd", {"max_boxes": 1_000_000})
    d = cert.to_dict()
    for k in ("states", "candidate", "P", "level", "certified_extent", "verdict", "arithmetic",
              "boxes", "time_s"):
        assert k in d
    assert d["states"] == ["e_q1", "q1_dot"]
    assert d["candidate"] == "quadratic"
    np.testing.assert_allclose(np.array(d["P"]), np.array(d["P"]).T)


@pytest.mark.slow
@settings(max_examples=40, deadline=None)
@given(u=st.lists(st.floats(-1, 1), min_size=4, max_size=4),
       t=st.lists(st.floats(0, 1), min_size=4, max_size=4), r=st.floats(0.0, 0.3))
def test_loop_enclosures_contain_the_plants_own_dynamics(u: list[float], t: list[float],
                                                         r: float) -> None:
    """Float-box and arb enclosures of ė on a box contain Plant.forward_dynamics (lambdify)."""
    ctx = _cartpole()
    rl = roa.loop_of(ctx, "lqr")
    plant = ctx.model
    scale = np.array([0.5, 0.6, 1.0, 2.0])
    c = np.array(u) * scale
    lo, hi = c - r * scale, c + r * scale
    pt = lo + np.array(t) * (hi - lo)
    K = np.asarray(rl.linear.K, float)
    force = np.clip(-K @ pt, -10, 10)
    qdd = plant.forward_dynamics(pt[:2], pt[2:], force)
    f = np.concatenate([pt[2:], qdd])
    enc = E.Enclosures(rl.loop)
    F, _, _ = E.f_values(enc, ArbOps(), ArbOps().box(lo, hi))
    Ff, _, _ = E.f_values(enc, VectorOps(1), VectorOps(1).box(lo[None, :], hi[None, :]))
    for i in range(4):
        tol = 1e-12 * max(1.0, abs(f[i]))  # the oracle's own float rounding
        assert lower(F[i]) - tol <= f[i] <= upper(F[i]) + tol
        assert float(Ff[i].lo[0]) - tol <= f[i] <= float(Ff[i].hi[0]) + tol


_CTX: dict[str, CheckContext] = {}


def _cartpole() -> CheckContext:
    if "cp" not in _CTX:
        _CTX["cp"] = CheckContext(load_spec(SPECS / "cart-pole.yaml"))
    return _CTX["cp"]


def _pendulum_vdot(ctx: CheckContext, P: np.ndarray, E_: np.ndarray, limit: float = 15.0
                   ) -> np.ndarray:
    """V̇ = 2 eᵀP ė of the PD + g pendulum at error states E_ (N, 2), by lambdify."""
    plant = ctx.model
    q_d = np.pi / 2
    out = np.empty(len(E_))
    for k, e in enumerate(E_):
        q = np.array([q_d - e[0]])
        qd = np.array([e[1]])
        tau = np.clip(9 * (q_d - q) - 1.5 * qd + plant.g(q), -limit, limit)
        f = np.array([-qd[0], plant.forward_dynamics(q, qd, tau)[0]])
        out[k] = 2 * e @ P @ f
    return out


@pytest.mark.slow
def test_vdot_is_negative_on_a_fine_sample_of_the_certified_set() -> None:
    ctx = _ctx()
    cert = roa.certificate_for(ctx, "pd", {"max_boxes": 1_000_000})
    assert cert.verdict is Verdict.PASS
    P = cert.P
    # a polar grid of Ω_ρ = {eᵀPe <= ρ}: 60 radii x 180 directions, e = √(rρ) L⁻ᵀ u
    Lc = np.linalg.cholesky(P)
    ang = np.linspace(0, 2 * np.pi, 180, endpoint=False)
    U = np.column_stack([np.cos(ang), np.sin(ang)])
    pts = np.concatenate([np.sqrt(r * cert.level) * np.linalg.solve(Lc.T, U.T).T
                          for r in np.linspace(0.02, 1.0, 60)])
    assert np.all(np.einsum("bi,ij,bj->b", pts, P, pts) <= cert.level * (1 + 1e-9))
    assert np.all(_pendulum_vdot(ctx, P, pts) < 0)


def test_exactly_linear_loop_certifies_the_closed_form_level(tmp_path: Path) -> None:
    # PD + g on a 1-DOF pendulum without saturation is exactly linear (g cancels, M is
    # constant): V̇ = −eᵀQe < 0 everywhere, so the largest sublevel set in the search
    # box, ρ = minᵢ hᵢ²/(P⁻¹)ᵢᵢ, must be certified
    text = (SPECS / "pendulum-1dof.yaml").read_text().replace(
        "limits: {q1: {effort: 15}}", "limits: {q1: {effort: 1.0e9}}")
    ctx = _ctx(text, tmp_path)
    cert = roa.certificate_for(ctx, "pd", {"max_boxes": 1_000_000})
    M = 1.2 * 0.2**2 + 0.012
    A = np.array([[0.0, -1.0], [9.0 / M, -(1.5 + 0.05) / M]])
    np.testing.assert_allclose(cert.P @ A + A.T @ cert.P,
                               (cert.P @ A + A.T @ cert.P)[0, 0] * np.eye(2), atol=1e-9)
    h = np.array([np.pi, 20.0])  # the default search box: angle π, velocity 20
    rho = float(np.min(h**2 / np.diag(np.linalg.inv(cert.P))))
    assert cert.verdict is Verdict.PASS
    np.testing.assert_allclose(cert.level, rho, rtol=1e-5)


def test_arb_reproves_the_leaves_of_the_numpy_search() -> None:
    ctx = _ctx()
    rl = roa.loop_of(ctx, "pd")
    P = roa.candidate_P(rl)
    enc = E.Enclosures(rl.loop)
    frame = E.Frame.of(P, enc.jacobian_at_zero())
    rho_max = float(np.min(np.array([np.pi, 20.0]) ** 2 / np.diag(np.linalg.inv(P))))
    res = S.search(enc, frame, rho_max, gap=0.02, max_boxes=100_000,
                   wstar=enc.w_at_zero())
    assert res.level_lower > 0 and res.leaves
    pr = S.prove(enc, frame, res.leaves, res.level_lower, wstar=enc.w_at_zero())
    assert pr.proved
    assert S.covered_cube_ok(frame, res.level_lower, res.cube)
    # and the cover is a partition of the cube: volumes add up (exact in floats here)
    vol = sum(float(np.prod(hi - lo)) for lo, hi, _ in res.leaves)
    np.testing.assert_allclose(vol, (2 * res.cube) ** 2, rtol=1e-12)


@pytest.mark.slow
def test_simulation_from_the_boundary_converges() -> None:
    from ctrlcheck.simulate.roa_checks import simulate_certificate

    ctx = _ctx()
    cert = roa.certificate_for(ctx, "pd", {"max_boxes": 1_000_000})
    out = simulate_certificate(ctx, "pd", cert, seed=1)
    inside = [r for r in out["runs"] if r["where"] != "beyond"]
    assert inside and all(r["converged"] for r in inside)


def _furuta_f(rl, plant, E_: np.ndarray) -> np.ndarray:
    """ė of the saturated LQR loop at error states E_, by the plant's own forward dynamics."""
    cl = rl.linear
    n = plant.n
    out = np.empty_like(E_)
    for k, e in enumerate(E_):
        x = rl.x_star + e
        u = np.clip(cl.u0 - cl.K @ e, -cl.limits, cl.limits)
        out[k, :n] = x[n:]
        out[k, n:] = plant.forward_dynamics(x[:n], x[n:], u)
    return out


def test_sector_vertex_form_closes_saturated_boxes_soundly() -> None:
    """The mean-value matrix form at the saturation's vertices (Furuta LQR, ±0.05 N m).

    Oracle: V̇ = 2eᵀPė with ė from `Plant.forward_dynamics` (not the interval
    programs) on 400 points of every proved box must be < 0; arb re-proves the boxes.
    Boxes around x* whose input saturates are proved only by the vertex test (the
    interval σ ∈ [σ_lo, 1] adds a width to every entry that splitting cannot shrink).
    """
    ctx = CheckContext(load_spec(SPECS / "furuta-pendulum.yaml"))
    rl = roa.loop_of(ctx, "lqr")
    enc = E.Enclosures(rl.loop)
    P = roa.candidate_P(rl)
    frame = E.Frame.of(P, enc.jacobian_at_zero())
    wstar = enc.w_at_zero()
    rng = np.random.default_rng(7)
    half = np.sqrt(np.diag(np.linalg.inv(P)))
    proved_saturated = 0
    for scale in (2e-5, 5e-5, 1e-4, 2e-4, 4e-4):
        for _ in range(6):
            c = rng.uniform(-1, 1, size=4) * half * scale
            r = half * scale * rng.uniform(0.2, 1.0)
            z0 = np.linalg.solve(frame.T, c)
            zr = np.abs(np.linalg.solve(frame.T, np.diag(r))).sum(axis=1)
            zb = E.ZBox(frame, (z0 - zr)[None], (z0 + zr)[None], VectorOps(1))
            ok = bool(np.asarray(MV.linear_form(enc, frame, zb, wstar))[0])
            if not ok:
                continue
            pts = rng.uniform(zb.elo[0], zb.ehi[0], size=(400, 4))
            vd = 2 * np.einsum("bi,ij,bj->b", pts, P, _furuta_f(rl, ctx.model, pts))
            assert np.all(vd < 0), (scale, c, r)
            W, _ = E.inputs(enc, VectorOps(1), VectorOps(1).box(*MV.hull(zb)))
            if float(np.asarray(W[0].hi)[0]) > enc.limits[0]:
                proved_saturated += 1
                zb_arb = E.ZBox(frame, (z0 - zr), (z0 + zr), ArbOps())
                assert MV.linear_form(enc, frame, zb_arb, wstar)
    assert proved_saturated >= 1
