"""How the region-of-attraction certificate of `ctrlcheck.verify.roa` is searched and proved.

`ctrlcheck.verify.roa` states *what* is asserted (V̇ < 0 on {0 < V ≤ ρ}); this
module encloses V and V̇ over boxes and runs the branch and bound. Nothing here
decides a verdict.

Closed loop in error coordinates e = x − x*: ė = F(e, u), u = sat(w(e)) (each
input clipped to ±L_k), F(0, sat(w(0))) = 0. Candidate V(e) = eᵀPe, V̇ = 2eᵀP F.
Three enclosures of V̇ on a box B = c ± r, the smallest upper end is used:

* **natural**: 2 Σᵢ (Pe)ᵢ(B) Fᵢ(B, sat(w(B)));
* **centred (mean-value) form**: V̇(c) + Σⱼ Gⱼ(B) [−rⱼ, rⱼ] with G ⊇ ∇V̇(B) =
  2 P F(B) + 2 Df(B)ᵀ P e(B), Df = F_e + F_u diag(s) w_e and s ⊇ sat'(w(B)) ∈ [0, 1]
  (Clarke's generalized gradient of the Lipschitz saturation; Lebourg's mean
  value theorem, Clarke, *Optimization and Nonsmooth Analysis*, Wiley 1983,
  Thm 2.3.7);
* **linearization form** near x* (where V̇ → 0): with H the hull of B and {0},
  componentwise mean values give F(e, u) = [F_e(ξ) + F_u(ξ) diag(σ) w_e(ξ')] e
  for some ξ, ξ' ∈ H and σ ∈ [σ_lo, 1] (the difference quotient of the
  saturation between w* and w), so V̇ = eᵀ S e with S in the interval matrix
  P 𝒜 + 𝒜ᵀ P; if every member of it is negative definite, V̇ < 0 on B ∖ {0}.
  This is the certified remainder of the linearization of Khalil, *Nonlinear
  Systems*, 3rd ed., 2002, Thm 4.7, proved on a ball-sized box instead of
  estimated.

A box is discarded when V > ρ on it (V enclosed by its natural and centred
forms). The search (`search`) runs in float intervals, vectorized; the boxes
it closes are then re-proved one by one in ``arb`` ball arithmetic (`prove`),
splitting any box the rigorous enclosure does not close.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.verify._intervals import (
    FloatBoxes,
    Program,
    arb_interval,
    arb_negative_definite,
    lower,
    upper,
)

Array = NDArray[np.float64]

#: proof tags: how a box was closed
OUTSIDE, NATURAL, CENTRED, LINEAR, REMAINDER = 1, 2, 3, 4, 5
TAG_NAMES = {OUTSIDE: "outside", NATURAL: "natural", CENTRED: "centred", LINEAR: "linearization",
             REMAINDER: "quadratic+remainder"}


@dataclass(frozen=True)
class LoopExpressions:
    """The closed loop ė = F(e, sat(w(e))) as sympy expressions in e, u and parameters."""

    e: tuple[sp.Symbol, ...]
    u: tuple[sp.Symbol, ...]
    params: tuple[sp.Symbol, ...]
    param_values: tuple[float, ...]
    F: tuple[sp.Expr, ...]
    w: tuple[sp.Expr, ...]
    limits: tuple[float, ...]  # inf where an input has no limit


class Enclosures:
    """Compiled programs for F, w and their Jacobians, evaluated on boxes."""

    def __init__(self, loop: LoopExpressions):
        self.loop = loop
        e, u = list(loop.e), list(loop.u)
        nx, m = len(e), len(u)
        self.nx, self.m = nx, m
        Fm = sp.Matrix(loop.F)
        wm = sp.Matrix(loop.w) if m else sp.zeros(0, 1)
        self.f_prog = Program(list(loop.F))
        self.w_prog = Program(list(loop.w))
        self.jac_prog = Program(list(Fm.jacobian(e)) + (list(Fm.jacobian(u)) if m else [])
                                + (list(wm.jacobian(e)) if m else []))
        self.limits = np.asarray(loop.limits, dtype=float)
        self.pvals = list(loop.param_values)
        #: arb results per (rounded) hull box, shared by the leaves of the proof
        self.cache: dict[Any, Any] = {}

    # environments -----------------------------------------------------------------------
    def _env(self, evals: Sequence[Any], uvals: Sequence[Any] | None, pvals: Sequence[Any]
             ) -> dict[sp.Symbol, Any]:
        env: dict[sp.Symbol, Any] = dict(zip(self.loop.params, pvals, strict=True))
        env.update(zip(self.loop.e, evals, strict=True))
        if uvals is not None:
            env.update(zip(self.loop.u, uvals, strict=True))
        return env

    # point evaluation (floats, vectorized over points) ----------------------------------
    def f_points(self, E: Array) -> Array:
        """ė at points E (N, nx), floats."""
        cols = [E[:, j] for j in range(self.nx)]
        W = self.w_prog.floats(self._env(cols, None, self.pvals))
        U = [np.clip(np.broadcast_to(np.asarray(W[k], float), (len(E),)), -self.limits[k],
                     self.limits[k]) for k in range(self.m)]
        F = self.f_prog.floats(self._env(cols, U, self.pvals))
        return np.column_stack([np.broadcast_to(np.asarray(v, float), (len(E),)) for v in F])

    def jacobian_at_zero(self) -> Array:
        """d ė / d e at e = 0 (floats), saturation inactive."""
        z = [np.zeros(1) for _ in range(self.nx)]
        W = self.w_prog.floats(self._env(z, None, self.pvals))
        U = [np.clip(np.asarray(W[k], float), -self.limits[k], self.limits[k])
             for k in range(self.m)]
        J = [float(np.asarray(v, float).reshape(-1)[0])
             for v in self.jac_prog.floats(self._env(z, U, self.pvals))]
        nx, m = self.nx, self.m
        Fe = np.array(J[:nx * nx]).reshape(nx, nx)
        if not m:
            return Fe
        Fu = np.array(J[nx * nx:nx * nx + nx * m]).reshape(nx, m)
        We = np.array(J[nx * nx + nx * m:]).reshape(m, nx)
        return Fe + Fu @ We  # type: ignore[no-any-return]

    def w_at_zero(self) -> Array:
        """The commanded input at the equilibrium."""
        z = [np.zeros(1) for _ in range(self.nx)]
        return np.array([float(np.asarray(v, float).reshape(-1)[0])
                         for v in self.w_prog.floats(self._env(z, None, self.pvals))])


# ==== one arithmetic: float boxes (vectorized) or arb (one box) ===========================

class _FloatOps:
    """Float-interval operations on a batch of B boxes."""

    rigorous = False

    def __init__(self, B: int):
        self.B = B

    def box(self, lo: Array, hi: Array) -> FloatBoxes:
        return FloatBoxes(lo, hi)

    def point(self, x: Any) -> FloatBoxes:
        return FloatBoxes(np.broadcast_to(np.asarray(x, float), (self.B,)))

    def lift(self, v: Any) -> FloatBoxes:
        if isinstance(v, FloatBoxes):
            return FloatBoxes(np.broadcast_to(v.lo, (self.B,)), np.broadcast_to(v.hi, (self.B,)))
        return self.point(v)

    def sym(self, v: Any) -> FloatBoxes:
        """[−v, v] for v >= 0."""
        return FloatBoxes(-np.asarray(v, float), np.asarray(v, float))

    def sat(self, x: FloatBoxes, L: float) -> FloatBoxes:
        return FloatBoxes(np.clip(x.lo, -L, L), np.clip(x.hi, -L, L))

    def dsat(self, x: FloatBoxes, L: float) -> FloatBoxes:
        inside = (x.lo > -L) & (x.hi < L)
        outside = (x.lo > L) | (x.hi < -L)
        lo = np.where(inside, 1.0, 0.0)
        hi = np.where(outside, 0.0, 1.0)
        return FloatBoxes(lo, hi)

    def sigma(self, x: FloatBoxes, wstar: float, L: float) -> FloatBoxes:
        with np.errstate(divide="ignore", invalid="ignore"):
            qh = np.where(x.hi > L, (L - wstar) / (x.hi - wstar), 1.0)
            ql = np.where(x.lo < -L, (-L - wstar) / (x.lo - wstar), 1.0)
        return FloatBoxes(np.minimum(qh, ql), np.ones(self.B))

    def up(self, v: FloatBoxes) -> Array:
        return np.broadcast_to(v.hi, (self.B,)).copy()

    def lo(self, v: FloatBoxes) -> Array:
        return np.broadcast_to(v.lo, (self.B,)).copy()

    def neg_definite(self, S: list[list[FloatBoxes]]) -> Array:
        n = len(S)
        lo = np.stack([np.stack([S[i][j].lo for j in range(n)], -1) for i in range(n)], -2)
        hi = np.stack([np.stack([S[i][j].hi for j in range(n)], -1) for i in range(n)], -2)
        mid, rad = 0.5 * (lo + hi), 0.5 * (hi - lo)
        mid = 0.5 * (mid + np.swapaxes(mid, -1, -2))
        ok = np.all(np.isfinite(rad), axis=(-2, -1)) & np.all(np.isfinite(mid), axis=(-2, -1))
        out = np.zeros(self.B, dtype=bool)
        if np.any(ok):
            lam = np.linalg.eigvalsh(mid[ok])[:, -1]
            out[ok] = lam + np.linalg.norm(rad[ok], ord=2, axis=(-2, -1)) < 0
        return out


class _ArbOps:
    """The same operations on one box, in arb (rigorous)."""

    rigorous = True
    B = 1

    def box(self, lo: Array, hi: Array) -> list[Any]:
        return [arb_interval(float(a), float(b)) for a, b in zip(lo, hi, strict=True)]

    def point(self, x: Any) -> Any:
        from flint import arb

        return arb(float(x))

    def lift(self, v: Any) -> Any:
        from flint import arb

        return v if isinstance(v, arb) else arb(float(v))

    def sym(self, v: Any) -> Any:
        from flint import arb

        return arb(0, float(v))  # the ball [−v, v] (radius rounded up)

    def sat(self, x: Any, L: float) -> Any:
        from flint import arb

        if not math.isfinite(L):
            return x
        lo, hi, Lb = x.lower(), x.upper(), arb(L)
        lo = -Lb if lo < -Lb else (Lb if lo > Lb else lo)
        hi = Lb if hi > Lb else (-Lb if hi < -Lb else hi)
        return lo.union(hi)

    def dsat(self, x: Any, L: float) -> Any:
        from flint import arb

        if not math.isfinite(L) or (x > -L and x < L):
            return arb(1)
        if x > L or x < -L:
            return arb(0)
        return arb_interval(0.0, 1.0)

    def sigma(self, x: Any, wstar: float, L: float) -> Any:
        from flint import arb

        if not math.isfinite(L):
            return arb(1)
        q = arb(1)
        hi, lo = x.upper(), x.lower()
        if hi > L:
            q = _arb_min(q, (arb(L) - wstar) / (hi - wstar))
        if lo < -L:
            q = _arb_min(q, (arb(-L) - wstar) / (lo - wstar))
        return arb_interval(lower(q), 1.0)

    def up(self, v: Any) -> float:
        return upper(self.lift(v))

    def lo(self, v: Any) -> float:
        return lower(self.lift(v))

    def neg_definite(self, S: list[list[Any]]) -> bool:
        return arb_negative_definite(S)


def _arb_min(a: Any, b: Any) -> Any:
    """A ball containing min(x, y) for x ∈ a, y ∈ b (by the ends)."""
    lo = a.lower() if a.lower() < b.lower() else b.lower()
    hi = a.upper() if a.upper() < b.upper() else b.upper()
    return lo.union(hi)


# ==== enclosures on boxes ================================================================
# Boxes live in z coordinates, e = T z with T = L⁻ᵀ (P = L Lᵀ), where V = zᵀ(TᵀPT)z ≈ |z|²:
# the sublevel sets are (almost) balls, so few boxes cover them. T is just a float matrix:
# every rigorous quantity is computed from P and T exactly as they are (Mz = TᵀPT in arb).

@dataclass
class Frame:
    """The change of coordinates e = T z and the matrices derived from it."""

    P: Array
    T: Array
    PT: Array  # P T
    Mz: Array  # Tᵀ P T (≈ I)
    A0: Array  # the linearization e' = A0 e the remainder is taken from
    Qz: Array  # −Tᵀ(P A0 + A0ᵀP)T (≈ diagonal)
    arb_PT: Any = None
    arb_Mz: Any = None
    arb_Qz: Any = None

    @classmethod
    def of(cls, P: Array, A0: Array) -> Frame:
        """T from the generalized eigenvectors of (Q, P): TᵀPT ≈ I and TᵀQT ≈ diagonal."""
        import scipy.linalg

        Q = -(P @ A0 + A0.T @ P)
        try:
            _, T = scipy.linalg.eigh(0.5 * (Q + Q.T), P)
        except (np.linalg.LinAlgError, ValueError):
            T = np.linalg.inv(np.linalg.cholesky(P)).T
        return cls(P, T, P @ T, T.T @ P @ T, A0, T.T @ Q @ T)

    def arb_matrices(self) -> tuple[Any, Any]:
        if self.arb_PT is None:
            from flint import arb

            n = len(self.P)
            Pa = [[arb(float(x)) for x in row] for row in self.P]
            Ta = [[arb(float(x)) for x in row] for row in self.T]
            PT = [[sum((Pa[i][k] * Ta[k][j] for k in range(n)), arb(0)) for j in range(n)]
                  for i in range(n)]
            Mz = [[sum((Ta[k][i] * PT[k][j] for k in range(n)), arb(0)) for j in range(n)]
                  for i in range(n)]
            A0 = [[arb(float(x)) for x in row] for row in self.A0]
            PA = [[sum((Pa[i][k] * A0[k][j] for k in range(n)), arb(0)) for j in range(n)]
                  for i in range(n)]
            Q = [[-(PA[i][j] + PA[j][i]) for j in range(n)] for i in range(n)]
            QT = [[sum((Q[i][k] * Ta[k][j] for k in range(n)), arb(0)) for j in range(n)]
                  for i in range(n)]
            self.arb_Qz = [[sum((Ta[k][i] * QT[k][j] for k in range(n)), arb(0))
                            for j in range(n)] for i in range(n)]
            self.arb_PT, self.arb_Mz = PT, Mz
        return self.arb_PT, self.arb_Mz


def _to_list(vals: Sequence[Any], ops: Any) -> list[Any]:
    return [ops.lift(v) for v in vals]


def _run(prog: Program, ops: Any, env: dict[sp.Symbol, Any]) -> list[Any]:
    return _to_list(prog.arb(env) if ops.rigorous else prog.floats(env), ops)


def _pv(enc: Enclosures, ops: Any) -> list[Any]:
    return [ops.point(p) for p in enc.pvals] if ops.rigorous else enc.pvals


def _inputs(enc: Enclosures, ops: Any, ev: list[Any]) -> tuple[list[Any], list[Any]]:
    W = _run(enc.w_prog, ops, enc._env(ev, None, _pv(enc, ops)))
    return W, [ops.sat(W[k], float(enc.limits[k])) for k in range(enc.m)]


def _jac(enc: Enclosures, ops: Any, ev: list[Any], U: list[Any]
         ) -> tuple[list[list[Any]], list[list[Any]], list[list[Any]]]:
    J = _run(enc.jac_prog, ops, enc._env(ev, U, _pv(enc, ops)))
    nx, m = enc.nx, enc.m
    Fe = [[J[i * nx + j] for j in range(nx)] for i in range(nx)]
    o = nx * nx
    Fu = [[J[o + i * m + k] for k in range(m)] for i in range(nx)]
    o += nx * m
    We = [[J[o + k * nx + j] for j in range(nx)] for k in range(m)]
    return Fe, Fu, We


def _closed_jacobian(enc: Enclosures, Fe: list[list[Any]], Fu: list[list[Any]],
                     We: list[list[Any]], s: list[Any]) -> list[list[Any]]:
    """Df = F_e + F_u diag(s) W_e (interval matrices)."""
    nx, m = enc.nx, enc.m
    D = [[Fe[i][j] for j in range(nx)] for i in range(nx)]
    for i in range(nx):
        for k in range(m):
            a = Fu[i][k] * s[k]
            for j in range(nx):
                D[i][j] = D[i][j] + a * We[k][j]
    return D


def _matvec(M: Any, v: list[Any], ops: Any) -> list[Any]:
    n = len(v)
    out = []
    for i in range(n):
        acc = ops.point(0.0)
        for j in range(n):
            mij = M[i][j]
            if ops.rigorous or mij != 0.0:
                acc = acc + v[j] * (mij if ops.rigorous else float(mij))
        out.append(acc)
    return out


class _ZBox:
    """A batch of z-boxes (floats) or one z-box (arb) with its e enclosure."""

    def __init__(self, frame: Frame, zlo: Any, zhi: Any, ops: Any):
        self.zc, self.zr = 0.5 * (zlo + zhi), 0.5 * (zhi - zlo)
        self.zlo, self.zhi = zlo, zhi
        self.ops = ops
        T = frame.T
        if ops.rigorous:
            from flint import arb

            self.z = ops.box(zlo, zhi)
            Ta = [[arb(float(x)) for x in row] for row in T]
            self.e = _matvec(Ta, self.z, ops)
            self.elo = np.array([lower(x) for x in self.e])
            self.ehi = np.array([upper(x) for x in self.e])
            self.PTz = _matvec(frame.arb_matrices()[0], self.z, ops)
        else:
            self.z = [ops.box(zlo[:, j], zhi[:, j]) for j in range(zlo.shape[1])]
            ec, er = self.zc @ T.T, self.zr @ np.abs(T).T
            self.elo, self.ehi = ec - er, ec + er
            self.e = [ops.box(self.elo[:, j], self.ehi[:, j]) for j in range(zlo.shape[1])]
            self.PTz = _matvec(frame.PT, self.z, ops)


def _V_lower(frame: Frame, zb: _ZBox) -> Any:
    """Lower end of V = zᵀ Mz z on the z-box: natural form and V(c) − 2|Mz c|·r."""
    ops = zb.ops
    nx = len(zb.z)
    if ops.rigorous:
        from flint import arb

        Mz = frame.arb_matrices()[1]
        # ends-based squares (a ball product would lose 2 rad² at the lower end)
        nat = arb(0)
        for i in range(nx):
            lo_i, hi_i = float(zb.zlo[i]), float(zb.zhi[i])
            sq = arb(0) if lo_i <= 0 <= hi_i else arb(min(abs(lo_i), abs(hi_i))) ** 2
            nat = nat + sq * Mz[i][i].lower()
            for j in range(nx):
                if j != i:
                    mi = max(abs(lo_i), abs(hi_i))
                    mj = max(abs(float(zb.zlo[j])), abs(float(zb.zhi[j])))
                    nat = nat - abs(Mz[i][j]).upper() * arb(mi) * arb(mj)
        cv = [arb(float(x)) for x in zb.zc]
        Mc = _matvec(Mz, cv, ops)
        Vc = sum((cv[i] * Mc[i] for i in range(nx)), arb(0))
        cen = Vc - 2 * sum((abs(Mc[i]) * float(zb.zr[i]) for i in range(nx)), arb(0))
        return max(ops.lo(nat), ops.lo(cen))
    Mz = frame.Mz
    nat = ops.point(0.0)
    for i in range(nx):
        nat = nat + zb.z[i].pow_int(2) * float(Mz[i, i])
        for j in range(i + 1, nx):
            nat = nat + zb.z[i] * zb.z[j] * float(Mz[i, j] + Mz[j, i])
    Mc = zb.zc @ Mz.T
    Vc = np.einsum("bi,bi->b", zb.zc, Mc)
    cen = Vc - 2 * np.einsum("bi,bi->b", np.abs(Mc), zb.zr)
    return np.maximum(ops.lo(nat), cen)


def _vdot_upper(enc: Enclosures, frame: Frame, zb: _ZBox) -> tuple[Any, Any]:
    """Upper ends of V̇ on the z-box: (natural, centred)."""
    ops = zb.ops
    nx, m = enc.nx, enc.m
    ev = zb.e
    W, U = _inputs(enc, ops, ev)
    pv = _pv(enc, ops)
    F = _run(enc.f_prog, ops, enc._env(ev, U, pv))
    Pe = zb.PTz
    nat = ops.point(0.0)
    for i in range(nx):
        nat = nat + Pe[i] * F[i]
    nat = nat * 2.0
    # centred form: ∇_e V̇ = 2(P F + Dfᵀ P e), ∇_z = Tᵀ ∇_e
    Fe, Fu, We = _jac(enc, ops, ev, U)
    s = [ops.dsat(W[k], float(enc.limits[k])) for k in range(m)]
    D = _closed_jacobian(enc, Fe, Fu, We, s)
    P = frame.P
    Ge = []
    for j in range(nx):
        acc = ops.point(0.0)
        for i in range(nx):
            if P[j, i] != 0.0:
                acc = acc + F[i] * float(P[j, i])
            acc = acc + D[i][j] * Pe[i]
        Ge.append(acc * 2.0)
    # gradient of the remainder R = V̇ + eᵀQe: ∇_e R = 2(P g + (Df − A0)ᵀ P e), g = F − A0 e
    A0 = frame.A0
    Gr = []
    for j in range(nx):
        acc = ops.point(0.0)
        for i in range(nx):
            gi = F[i]
            for k in range(nx):
                if A0[i, k] != 0.0:
                    gi = gi - ev[k] * float(A0[i, k])
            if P[j, i] != 0.0:
                acc = acc + gi * float(P[j, i])
            acc = acc + (D[i][j] - float(A0[i, j])) * Pe[i]
        Gr.append(acc * 2.0)
    quad = _quad_lower(frame, zb)
    T = frame.T
    if ops.rigorous:
        from flint import arb

        cz = [arb(float(x)) for x in zb.zc]
        Ta = [[arb(float(x)) for x in row] for row in T]
        ce = _matvec(Ta, cz, ops)
        _, Uc = _inputs(enc, ops, ce)
        Fc = _run(enc.f_prog, ops, enc._env(ce, Uc, pv))
        Pc = _matvec(frame.arb_matrices()[0], cz, ops)
        cen = ops.point(0.0)
        for i in range(nx):
            cen = cen + Pc[i] * Fc[i]
        cen = cen * 2.0
        # R(c) = V̇(c) + cᵀQc, Qc = −(P A0 + A0ᵀP) in e coordinates
        A0a = [[arb(float(x)) for x in row] for row in A0]
        Pa = [[arb(float(x)) for x in row] for row in P]
        A0c = _matvec(A0a, ce, ops)
        Pce = _matvec(Pa, ce, ops)
        cQc = arb(0)
        for i in range(nx):
            cQc = cQc - 2 * Pce[i] * A0c[i]
        qc = cen + cQc - quad
        for k in range(nx):
            gk = ops.point(0.0)
            gr = ops.point(0.0)
            for j in range(nx):
                gk = gk + Ge[j] * Ta[j][k]
                gr = gr + Gr[j] * Ta[j][k]
            cen = cen + gk * ops.sym(float(zb.zr[k]))
            qc = qc + gr * ops.sym(float(zb.zr[k]))
    else:
        ce = zb.zc @ T.T
        fc = enc.f_points(ce)
        cen = FloatBoxes(2 * np.einsum("bi,bi->b", ce @ P, fc))
        cQc = -2 * np.einsum("bi,bi->b", ce @ P, ce @ A0.T)
        qc = FloatBoxes(cen.lo + cQc - quad, cen.hi + cQc - quad)
        zb.width = np.zeros_like(zb.zr)  # |∂V̇/∂z_k| r_k: where splitting helps most
        for k in range(nx):
            gk = ops.point(0.0)
            gr = ops.point(0.0)
            for j in range(nx):
                if T[j, k] != 0.0:
                    gk = gk + Ge[j] * float(T[j, k])
                    gr = gr + Gr[j] * float(T[j, k])
            cen = cen + gk * ops.sym(zb.zr[:, k])
            qc = qc + gr * ops.sym(zb.zr[:, k])
            zb.width[:, k] = gk.mag * zb.zr[:, k]
    # the quadratic+centred-remainder bound counts as "centred"
    return ops.up(nat), min(ops.up(cen), ops.up(qc)) if ops.rigorous else \
        np.minimum(ops.up(cen), ops.up(qc))


def _quad_lower(frame: Frame, zb: _ZBox) -> Any:
    """Lower end of zᵀQz z on the z-box: Σ Qz_ii min zᵢ² − Σ_{i≠j} |Qz_ij| |zᵢ| |zⱼ|."""
    ops = zb.ops
    nx = len(zb.zc) if not ops.rigorous else len(zb.z)
    if ops.rigorous:
        from flint import arb

        frame.arb_matrices()
        Qz = frame.arb_Qz
        zmin = [arb(0) if (zb.zlo[i] <= 0 <= zb.zhi[i]) else
                arb(min(abs(float(zb.zlo[i])), abs(float(zb.zhi[i])))) for i in range(nx)]
        zmax = [arb(max(abs(float(zb.zlo[i])), abs(float(zb.zhi[i])))) for i in range(nx)]
        quad = arb(0)
        for i in range(nx):
            quad = quad + Qz[i][i].lower() * zmin[i] ** 2
            for j in range(nx):
                if j != i:
                    quad = quad - abs(Qz[i][j]).upper() * zmax[i] * zmax[j]
        return quad
    Qz = frame.Qz
    lo_z, hi_z = zb.zlo, zb.zhi
    zmin = np.where((lo_z <= 0) & (hi_z >= 0), 0.0, np.minimum(np.abs(lo_z), np.abs(hi_z)))
    zmax = np.maximum(np.abs(lo_z), np.abs(hi_z))
    off = np.abs(Qz - np.diag(np.diag(Qz)))
    return zmin**2 @ np.diag(Qz) - np.einsum("bi,ij,bj->b", zmax, off, zmax)


def _remainder_form(enc: Enclosures, frame: Frame, zb: _ZBox, wstar: Array) -> Any:
    """Upper end of V̇ = −zᵀQz z + 2(Pe)ᵀ(A − A0)e, A ∈ 𝒜 over hull(e-box ∪ {0}).

    Exact split of V̇ = 2eᵀP A e (mean values as in `_linear_form`) at the
    linearization A0; the quadratic part is bounded below box-wise
    (Σ Qz_ii min zᵢ² − Σ_{i≠j} |Qz_ij| |zᵢ| |zⱼ|), the remainder by magnitudes.
    """
    ops = zb.ops
    nx = enc.nx
    hlo, hhi = _hull(zb)
    quad = _quad_lower(frame, zb)
    if ops.rigorous:
        from flint import arb

        key = ("rem", tuple(hlo.tolist()), tuple(hhi.tolist()))
        dmag = enc.cache.get(key)
        if dmag is None:
            A = _hull_jacobian(enc, ops, hlo, hhi, wstar)
            dmag = [[upper((A[i][j] - float(frame.A0[i, j])).abs_upper()) for j in range(nx)]
                    for i in range(nx)]
            enc.cache[key] = dmag
        rem = arb(0)
        for i in range(nx):
            pm = zb.PTz[i].abs_upper()
            for j in range(nx):
                rem = rem + pm * dmag[i][j] * zb.e[j].abs_upper()
        return upper(-quad + 2 * rem)
    A = _hull_jacobian(enc, ops, hlo, hhi, wstar)
    emax = np.maximum(np.abs(zb.elo), np.abs(zb.ehi))
    rem = np.zeros(len(zb.zc))
    for i in range(nx):
        pm = zb.PTz[i].mag
        for j in range(nx):
            d = (A[i][j] - float(frame.A0[i, j])).mag
            rem = rem + pm * d * emax[:, j]
    return -quad + 2 * rem


#: Hull boxes are rounded outward to a geometric grid (ratio 2^(1/8)) so that the arb
#: pass evaluates the Jacobian once per distinct hull (leaves share them) instead of once
#: per leaf; the float search uses the same rounded hulls, so both see the same box.
_HULL_STEPS = 8.0
#: A box side this many times wider than the side chosen for the split is split instead.
SLIVER = 4.0


def _round_out(a: Array) -> Array:
    """Round |a| up to the grid 2^(k/8) (0 stays 0)."""
    a = np.asarray(a, dtype=float)
    out = np.zeros_like(a)
    pos = a > 0
    k = np.ceil(np.log2(a[pos]) * _HULL_STEPS)
    out[pos] = np.exp2(k / _HULL_STEPS)
    bump = out[pos] < a[pos]  # guard the rounding of exp2 / log2
    out[pos] = np.where(bump, np.exp2((k + 1) / _HULL_STEPS), out[pos])
    return out


def _hull(zb: _ZBox) -> tuple[Array, Array]:
    """hull(e-box ∪ {0}), rounded outward to the grid."""
    return -_round_out(-np.minimum(zb.elo, 0.0)), _round_out(np.maximum(zb.ehi, 0.0))


def _hull_jacobian(enc: Enclosures, ops: Any, hlo: Array, hhi: Array, wstar: Array
                   ) -> list[list[Any]]:
    """𝒜 = F_e + F_u diag(σ) W_e over the hull box (σ the saturation quotient)."""
    nx, m = enc.nx, enc.m
    ev = ops.box(hlo, hhi) if ops.rigorous else [ops.box(hlo[:, j], hhi[:, j])
                                                  for j in range(nx)]
    W, U = _inputs(enc, ops, ev)
    Fe, Fu, We = _jac(enc, ops, ev, U)
    sig = [ops.sigma(W[k], float(wstar[k]), float(enc.limits[k])) for k in range(m)]
    return _closed_jacobian(enc, Fe, Fu, We, sig)


def _linear_form(enc: Enclosures, frame: Frame, zb: _ZBox, wstar: Array) -> Any:
    """True where every member of P𝒜 + 𝒜ᵀP over hull(e-box ∪ {0}) is negative definite."""
    ops = zb.ops
    nx = enc.nx
    P = frame.P
    hlo, hhi = _hull(zb)
    key = ("lin", tuple(np.asarray(hlo).tolist()), tuple(np.asarray(hhi).tolist()))
    if ops.rigorous and key in enc.cache:
        return enc.cache[key]
    A = _hull_jacobian(enc, ops, hlo, hhi, wstar)
    S = [[ops.point(0.0) for _ in range(nx)] for _ in range(nx)]
    for i in range(nx):
        for j in range(nx):
            acc = ops.point(0.0)
            for k in range(nx):
                if P[i, k] != 0.0:
                    acc = acc + A[k][j] * float(P[i, k])
                if P[k, j] != 0.0:
                    acc = acc + A[k][i] * float(P[k, j])
            S[i][j] = acc
    out = ops.neg_definite(S)
    if ops.rigorous:
        enc.cache[key] = out
    return out


# ==== the search ==========================================================================

@dataclass
class SearchResult:
    """Outcome of the float search (nothing proved yet)."""

    level_lower: float  # largest level the search closed (to be proved)
    level_upper: float  # lowest V of a point found with V̇ >= 0 (inf if none)
    counterexample: Array | None  # in e coordinates
    closed: bool  # the gap was reached (else the budget ran out)
    leaves: list[tuple[Array, Array, int]] = field(default_factory=list)  # z-boxes + tag
    boxes: int = 0
    time_s: float = 0.0
    restarts: int = 0
    cube: float = 0.0  # half-width of the z-cube the leaves cover
    #: every closed level with its leaves and cube, highest first (the proof falls back)
    closed_levels: list[tuple[float, list[tuple[Array, Array, int]], float]] = \
        field(default_factory=list)


def cube_half(frame: Frame, rho: float) -> float:
    """Half-width of the z-cube containing {zᵀMz z <= ρ} (λmin(Mz) ≈ 1, with margin)."""
    lam = float(np.linalg.eigvalsh(0.5 * (frame.Mz + frame.Mz.T))[0])
    return math.sqrt(rho / (lam * (1 - 1e-6)))


def _attempt(enc: Enclosures, frame: Frame, rho: float, *, max_boxes: int, deadline: float,
             wstar: Array, batch: int) -> tuple[str, list[tuple[Array, Array, int]], float,
                                                 Array | None, int, float]:
    """Try to close level ρ: ("closed" | "refuted" | "budget", leaves, V(cex), cex, boxes, h)."""
    nx = enc.nx
    h = cube_half(frame, rho)
    LO, HI = np.full((1, nx), -h), np.full((1, nx), h)
    leaves: list[tuple[Array, Array, int]] = []
    boxes = 0
    while len(LO):
        if boxes >= max_boxes or time.monotonic() > deadline:
            return "budget", leaves, math.inf, None, boxes, h
        k = min(len(LO), batch)
        lo, hi = LO[:k], HI[:k]
        LO, HI = LO[k:], HI[k:]
        ops = _FloatOps(k)
        with np.errstate(all="ignore"):
            zb = _ZBox(frame, lo, hi, ops)
            vlo = _V_lower(frame, zb)
            outside = vlo > rho
            nat = np.full(k, np.inf)
            cen = np.full(k, np.inf)
            idx_in = np.nonzero(~outside)[0]
            width = np.zeros((k, nx))
            if len(idx_in):
                zs = _ZBox(frame, lo[idx_in], hi[idx_in], _FloatOps(len(idx_in)))
                nat[idx_in], cen[idx_in] = _vdot_upper(enc, frame, zs)
                width[idx_in] = np.where(np.isfinite(zs.width), zs.width, np.inf)
        boxes += k
        up = np.minimum(nat, cen)
        proved = ~outside & (up < 0)
        rest = ~outside & ~proved
        remd = np.zeros(k, dtype=bool)
        if np.any(rest):
            idx = np.nonzero(rest)[0]
            with np.errstate(all="ignore"):
                remd[idx] = _remainder_form(enc, frame, _ZBox(frame, lo[idx], hi[idx],
                                                              _FloatOps(len(idx))), wstar) < 0
        rest &= ~remd
        lin = np.zeros(k, dtype=bool)
        if np.any(rest):
            idx = np.nonzero(rest)[0]
            with np.errstate(all="ignore"):
                lin[idx] = _linear_form(enc, frame, _ZBox(frame, lo[idx], hi[idx],
                                                          _FloatOps(len(idx))), wstar)
        rest &= ~lin
        for mask, tag in ((outside, OUTSIDE), (proved & (nat <= cen), NATURAL),
                          (proved & (nat > cen), CENTRED), (lin, LINEAR), (remd, REMAINDER)):
            for i in np.nonzero(mask)[0]:
                leaves.append((lo[i], hi[i], tag))
        if not np.any(rest):
            continue
        idx = np.nonzero(rest)[0]
        cz = 0.5 * (lo[idx] + hi[idx])
        ce = cz @ frame.T.T
        fc = enc.f_points(ce)
        vd = 2 * np.einsum("bi,bi->b", ce @ frame.P, fc)
        V = np.einsum("bi,bi->b", ce @ frame.P, ce)
        bad = (vd >= 0) & (V > 0) & (V <= rho)
        if np.any(bad):
            j = int(np.argmin(np.where(bad, V, np.inf)))
            return "refuted", leaves, float(V[j]), ce[j].copy(), boxes, h
        sl, sh = lo[idx], hi[idx]
        # split where the centred form loses most (|∂V̇/∂z_k| r_k), unless a side is much
        # wider than the others (keeps boxes from degenerating into slivers)
        ext = sh - sl
        dim = np.argmax(width[idx], axis=1)
        rows = np.arange(len(idx))
        wide = ext.max(axis=1) > SLIVER * ext[rows, dim]
        dim = np.where(wide | ~np.isfinite(width[idx]).all(axis=1), np.argmax(ext, axis=1), dim)
        mid = 0.5 * (sl[rows, dim] + sh[rows, dim])
        h1, l2 = sh.copy(), sl.copy()
        h1[rows, dim] = mid
        l2[rows, dim] = mid
        LO = np.concatenate([LO, sl, l2])
        HI = np.concatenate([HI, h1, sh])
    return "closed", leaves, math.inf, None, boxes, h


def search(enc: Enclosures, frame: Frame, rho_max: float, *, gap: float, max_boxes: int,
           time_budget: float, wstar: Array, batch: int = 2048,
           max_leaves: int | None = None) -> SearchResult:
    """Bisection on ρ, each level tried by a branch and bound (float intervals).

    Boxes (in z) cover the cube around {V <= ρ}; a box is closed when V > ρ on it
    or V̇ < 0 on it; others are split along their widest side. A level is
    *refuted* by a box centre with V <= ρ and V̇ >= 0 (the next upper end of the
    bracket is its V), *closed* when no box is left, and *undecided* when its
    share of the budget runs out (then the bisection goes down, but the level is
    not refuted). A level closed with more than ``max_leaves`` leaves counts as
    undecided (its arb proof would not fit the budget) but is kept in
    ``closed_levels``. Stops when the bracket [closed, refuted or undecided] is
    within the relative ``gap``, or the budget is spent.
    """
    t0 = time.monotonic()
    deadline = t0 + time_budget
    lo_level, hi_level = 0.0, rho_max
    hi_refuted = math.inf
    best: tuple[list[tuple[Array, Array, int]], float] | None = None
    cex: Array | None = None
    boxes = 0
    tries = 0
    rho = rho_max * 1e-4
    closed_any = False
    closed_levels: list[tuple[float, list[tuple[Array, Array, int]], float]] = []
    while True:
        tries += 1
        per = max(20_000, (max_boxes - boxes) // 4)
        now = time.monotonic()
        # one level may use a quarter of the remaining time (at least a second)
        dl = min(deadline, now + max(1.0, 0.25 * (deadline - now)))
        status, leaves, vbad, c, nb, h = _attempt(enc, frame, rho, max_boxes=per,
                                                  deadline=dl, wstar=wstar, batch=batch)
        boxes += nb
        if status == "closed" and max_leaves is not None and len(leaves) > max_leaves:
            # closed, but its proof would not fit the budget: an upper end for the bisection
            closed_levels.append((rho, leaves, h))
            status = "budget"
        if status == "closed":
            lo_level, best, closed_any = rho, (leaves, h), True
            closed_levels.append((rho, leaves, h))
        elif status == "refuted":
            hi_level = min(hi_level, vbad)
            if vbad < hi_refuted:
                hi_refuted, cex = vbad, c
        else:
            hi_level = min(hi_level, rho)
        if lo_level >= hi_level * (1 - gap) or lo_level >= rho_max:
            break
        if time.monotonic() > deadline or boxes >= max_boxes:
            break
        if status == "refuted" and not closed_any:
            rho = vbad * (1 - gap / 2)
        elif closed_any and hi_level >= rho_max and status == "closed":
            rho = min(rho_max, 4 * rho)  # grow geometrically until a level fails
        elif closed_any:
            rho = math.sqrt(lo_level * hi_level) if hi_level > 1.2 * lo_level else \
                0.5 * (lo_level + hi_level)
        else:
            rho = rho / 8
    done = closed_any and (lo_level >= hi_level * (1 - gap) or lo_level >= rho_max)
    leaves_out, h_out = best if best is not None else ([], 0.0)
    closed_levels.sort(key=lambda t: -t[0])
    return SearchResult(lo_level, hi_refuted, cex, done, leaves_out, boxes,
                        time.monotonic() - t0, tries, h_out, closed_levels)


# ==== the proof (arb) =====================================================================

@dataclass
class ProofResult:
    """Outcome of the rigorous pass at one level."""

    proved: bool
    boxes: int
    by_tag: dict[str, int]
    failed_at: Array | None
    time_s: float


def prove(enc: Enclosures, frame: Frame, leaves: list[tuple[Array, Array, int]], level: float,
          *, wstar: Array, time_budget: float, max_splits: int = 6) -> ProofResult:
    """Re-prove every leaf in arb: V > level on it, or V̇ < 0 on it (natural, centred or
    linearization form); a leaf that does not close is split (up to ``max_splits`` times).

    The leaves must cover the z-cube of `cube_half` at ``level``; `certify_cover` checks
    that {V <= level} lies in it.
    """
    t0 = time.monotonic()
    ops = _ArbOps()
    by = {v: 0 for v in TAG_NAMES.values()}
    stack = [(np.asarray(lo, float), np.asarray(hi, float), tag, 0) for lo, hi, tag in leaves]
    boxes = 0
    while stack:
        if time.monotonic() - t0 > time_budget:
            return ProofResult(False, boxes, by, None, time.monotonic() - t0)
        lo, hi, tag, depth = stack.pop()
        boxes += 1
        zb = _ZBox(frame, lo, hi, ops)
        if _V_lower(frame, zb) > level:
            by["outside"] += 1
            continue
        if tag in (LINEAR, REMAINDER):
            order = [tag, REMAINDER if tag == LINEAR else LINEAR, NATURAL]
        else:
            order = [NATURAL, REMAINDER, LINEAR]
        done = False
        for t in order:
            if t == LINEAR and bool(_linear_form(enc, frame, zb, wstar)):
                by["linearization"] += 1
                done = True
            elif t == REMAINDER and _remainder_form(enc, frame, zb, wstar) < 0:
                by["quadratic+remainder"] += 1
                done = True
            elif t == NATURAL:
                nat, cen = _vdot_upper(enc, frame, zb)
                if nat < 0 or cen < 0:
                    by["natural" if nat <= cen else "centred"] += 1
                    done = True
            if done:
                break
        if done:
            continue
        if depth >= max_splits:
            by["failed_tag"] = tag
            return ProofResult(False, boxes, by, zb.zc @ frame.T.T, time.monotonic() - t0)
        d = int(np.argmax(hi - lo))
        mid = 0.5 * (lo[d] + hi[d])
        h1, l2 = hi.copy(), lo.copy()
        h1[d] = mid
        l2[d] = mid
        stack.append((lo, h1, tag, depth + 1))
        stack.append((l2, hi, tag, depth + 1))
    return ProofResult(True, boxes, by, None, time.monotonic() - t0)


def covered_cube_ok(frame: Frame, level: float, h: float) -> bool:
    """Proof (arb) that {z: zᵀMz z <= level} lies in the cube |z_k| <= h.

    Mz − (level / h²) I positive definite (arb LDLᵀ) gives zᵀMz z >= (level/h²)|z|²,
    so zᵀMz z <= level implies |z_k|² <= |z|² <= h².
    """
    from flint import arb

    _, Mz = frame.arb_matrices()
    n = len(Mz)
    c = arb(level) / (arb(h) ** 2)
    neg = [[-(Mz[i][j] - (c if i == j else 0)) for j in range(n)] for i in range(n)]
    return arb_negative_definite(neg)


def confirm_counterexample(enc: Enclosures, P: Array, e: Array) -> tuple[bool, float, float]:
    """(V̇(e) >= 0 proved in arb, V(e) upper end, V̇(e) lower end) at the point e."""
    ops = _ArbOps()
    ev = [ops.point(x) for x in e]
    pv = _pv(enc, ops)
    _, U = _inputs(enc, ops, ev)
    F = _run(enc.f_prog, ops, enc._env(ev, U, pv))
    Pa = [[ops.point(x) for x in row] for row in P]
    Pe = _matvec(Pa, ev, ops)
    vd = ops.point(0.0)
    V = ops.point(0.0)
    for i in range(enc.nx):
        vd = vd + Pe[i] * F[i]
        V = V + Pe[i] * ev[i]
    vd = vd * 2.0
    return bool(vd >= 0), ops.up(V), ops.lo(vd)
