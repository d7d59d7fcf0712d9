"""Benchmark of the certified region of attraction on the cart-pole LQR (bundled gains, ±10 N).

Four numbers for the largest initial tilt θ₀ at rest (other states zero) and their times:

* **certified** (`ctrlcheck.verify.roa.certify`, default candidate and work budget (`max_boxes`)):
  V̇ < 0 on {V ≤ ρ} of the real nonlinear saturated loop, proved in outward-rounded
  float intervals (numpy, `ctrlcheck.verify.rounded`; constant matrices and the
  cover in arb); once with the whole budget, once stopping at 10° (the spec's
  ``min_extent``), with wall and CPU seconds (the machine is shared: wall ≥ CPU);
* **SOS of Taylor**: the same quadratic V, the largest ρ for which
  (xᵀx)(V − ρ) + λ(x) V̇₃(x) is a sum of squares (λ a free quadratic), with V̇₃ the
  gradient of V along the degree-3 Taylor polynomial of the *unsaturated* loop
  (u = −Kx), i.e. the level-set formulation of Drake's ``RegionOfAttraction``
  (Parrilo's S-procedure), solved with cvxpy + Clarabel. It is **not rigorous for
  the real plant**: truncated dynamics, no saturation, and a floating-point SDP
  whose answer is not re-checked;
* **simulated basin**: the largest θ₀ on a 0.25° grid such that every grid tilt up to
  it converges in the nonlinear simulator (continuous-time law sampled at 1 ms, 20 s);
* the **linear saturated certificate** (`lyapunov.lqr.saturated`, the linearized loop
  with a sector bound) for reference.

Run ``python benchmarks/bench_roa.py``.
"""

from __future__ import annotations

import itertools
import math
import time
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]


def _monomials(n: int, deg: int) -> list[tuple[int, ...]]:
    out = []
    for d in range(deg + 1):
        for c in itertools.combinations_with_replacement(range(n), d):
            a = [0] * n
            for i in c:
                a[i] += 1
            out.append(tuple(a))
    return out


def _poly_dict(expr: sp.Expr, xs: list[sp.Symbol]) -> dict[tuple[int, ...], float]:
    p = sp.Poly(sp.expand(expr), *xs)
    return {m: float(c) for m, c in p.terms()}


def sos_level(V: sp.Expr, Vdot: sp.Expr, xs: list[sp.Symbol]) -> tuple[float, float]:
    """Largest ρ with (xᵀx)(V − ρ) + λ V̇ SOS (λ quadratic, free); returns (ρ, seconds)."""
    import cvxpy as cp

    n = len(xs)
    t0 = time.perf_counter()
    lam_mons = _monomials(n, 2)
    lam = cp.Variable(len(lam_mons))
    rho = cp.Variable()
    r2 = sum(x**2 for x in xs)
    base = _poly_dict(r2 * V, xs)
    rterm = _poly_dict(r2, xs)
    vd = _poly_dict(Vdot, xs)
    coeffs: dict[tuple[int, ...], Any] = {}

    def add(m: tuple[int, ...], v: Any) -> None:
        coeffs[m] = coeffs.get(m, 0) + v

    for m, c in base.items():
        add(m, c)
    for m, c in rterm.items():
        add(m, -c * rho)
    for k, lm in enumerate(lam_mons):
        for m, c in vd.items():
            add(tuple(a + b for a, b in zip(lm, m, strict=True)), c * lam[k])
    deg = max(sum(m) for m in coeffs)
    basis = _monomials(n, (deg + 1) // 2)
    Q = cp.Variable((len(basis), len(basis)), PSD=True)
    gram: dict[tuple[int, ...], Any] = {}
    for i, bi in enumerate(basis):
        for j, bj in enumerate(basis):
            m = tuple(a + b for a, b in zip(bi, bj, strict=True))
            gram[m] = gram.get(m, 0) + Q[i, j]
    cons = []
    for m in set(coeffs) | set(gram):
        cons.append(gram.get(m, 0) == coeffs.get(m, 0))
    prob = cp.Problem(cp.Maximize(rho), cons)
    prob.solve(solver="CLARABEL")
    return float(rho.value) if rho.value is not None else math.nan, time.perf_counter() - t0


def main() -> list[dict[str, Any]]:
    """Print the table; returns its rows."""
    from ctrlcheck.simulate import Status, simulate
    from ctrlcheck.spec import load_spec
    from ctrlcheck.verify import roa
    from ctrlcheck.verify.lyapunov import check_lyapunov
    from ctrlcheck.verify.registry import CheckContext

    spec = load_spec(ROOT / "specs" / "cart-pole.yaml")
    ctx = CheckContext(spec)
    rows = []
    for label, opts in (("default work budget", {}),
                        ("stop at 10°", {"min_extent": {"theta": math.radians(10)}})):
        t0, c0 = time.perf_counter(), time.process_time()
        cert = roa.certificate_for(ctx, "lqr", opts)
        t_cert, c_cert = time.perf_counter() - t0, time.process_time() - c0
        rows.append({"method": f"certified, nonlinear saturated loop ({label}; "
                     f"CPU {c_cert:.1f} s, {cert.boxes} boxes)",
                     "tilt_deg": math.degrees(cert.extent["theta"]), "time_s": t_cert,
                     "verdict": cert.verdict.value})
    P = cert.P
    # SOS of the Taylor polynomial (unsaturated)
    rl = roa.loop_of(ctx, "lqr")
    e = list(rl.loop.e)
    u = list(rl.loop.u)
    subs = dict(zip(rl.loop.params, rl.loop.param_values, strict=True))
    t1 = time.perf_counter()
    zero = dict.fromkeys(e, 0)
    F = []
    for f in rl.loop.F:
        g = f.xreplace(dict(zip(u, rl.loop.w, strict=True))).xreplace(subs)
        # Taylor polynomial of degree 3 at 0 from the derivatives (sympy's series of the
        # rational trigonometric expression fails)
        poly = sp.Integer(0)
        derivs: dict[tuple[int, ...], sp.Expr] = {(0,) * len(e): g}
        for m in _monomials(len(e), 3):
            if m not in derivs:
                j = next(i for i in range(len(e)) if m[i] > 0)
                prev = tuple(a - (1 if i == j else 0) for i, a in enumerate(m))
                derivs[m] = sp.diff(derivs[prev], e[j])
            c = float(derivs[m].xreplace(zero))
            if c != 0.0:
                fac = math.prod(math.factorial(a) for a in m)
                poly += c / fac * sp.Mul(*[x**a for x, a in zip(e, m, strict=True)])
        F.append(poly)
    # in the coordinates z with e = T z, TᵀPT = I (V = |z|²): a well-scaled SDP
    L = np.linalg.cholesky(P)
    T = np.linalg.inv(L).T
    zs = list(sp.symbols("z0:4", real=True))
    ez = {e[i]: sum(float(T[i, k]) * zs[k] for k in range(4)) for i in range(4)}
    Vdot = sp.expand(2 * sum(float(P[i, j]) * e[i] * F[j] for i in range(4)
                             for j in range(4)).xreplace(ez))
    V = sum(z**2 for z in zs)
    xs = zs
    t_taylor = time.perf_counter() - t1
    rho_sos, t_sos = sos_level(sp.expand(V), sp.expand(Vdot), xs)
    tilt_sos = math.degrees(math.sqrt(rho_sos / P[1, 1])) if rho_sos > 0 else math.nan
    rows.append({"method": "SOS of degree-3 Taylor, no saturation (cvxpy+Clarabel; not rigorous)",
                 "tilt_deg": tilt_sos, "time_s": t_taylor + t_sos, "verdict": "—"})
    # simulated basin along theta at rest
    plant = ctx.model
    t2 = time.perf_counter()
    basin = 0.0
    for deg in np.arange(0.25, 90.0, 0.25):
        ok = True
        for sgn in (1.0, -1.0):
            tr = simulate(plant, spec, "lqr", duration=20.0,
                          initial={"x": 0.0, "theta": sgn * math.radians(deg)},
                          initial_velocity={"x": 0.0, "theta": 0.0},
                          target={"x": 0.0, "theta": 0.0}, sample_time=1e-3, substeps=4,
                          estimate_error=False, friction="viscous")
            fin = np.concatenate([tr.q[-1], tr.qd[-1]])
            ok &= tr.status == Status.OK and float(np.abs(fin).max()) < 1e-3
        if not ok:
            break
        basin = float(deg)
    rows.append({"method": "simulated basin (0.25° grid, 20 s, 1 ms)", "tilt_deg": basin,
                 "time_s": time.perf_counter() - t2, "verdict": "—"})
    res = [r for r in check_lyapunov(ctx, "lqr") if r.check_id.endswith(".saturated")]
    if res:
        rows.append({"method": "linear saturated certificate (lyapunov.lqr.saturated)",
                     "tilt_deg": float(res[0].measured), "time_s": math.nan,
                     "verdict": res[0].verdict.value})
    print(f"{'method':90s} {'tilt (deg)':>10s} {'time (s)':>9s}  verdict")
    for r in rows:
        print(f"{r['method']:90s} {r['tilt_deg']:10.2f} {r['time_s']:9.2f}  {r['verdict']}")
    return rows


if __name__ == "__main__":
    main()
