"""Rigorous enclosures of V and V̇ over boxes for `ctrlcheck.verify.roa`.

`ctrlcheck.verify.roa` states *what* is asserted (V̇ < 0 on {0 < V ≤ ρ});
`ctrlcheck.verify.roa_search` runs the branch and bound; this module encloses.
Nothing here decides a verdict.

Closed loop in error coordinates e = x − x*: ė = F(e, u), u = sat(w(e)) (each
input clipped to ±L_k), F(0, sat(w(0))) = 0. Candidate V(e) = eᵀPe, V̇ = 2eᵀP F.
Boxes live in z, e = T z. Enclosures of V̇ on a box B = c ± r:

* **natural**: 2 Σᵢ (Pe)ᵢ(B) Fᵢ(B, sat(w(B)));
* **centred (mean-value) form**: V̇(c) + Σⱼ Gⱼ(B) [−rⱼ, rⱼ] with G ⊇ ∇V̇(B) =
  2 P F(B) + 2 Df(B)ᵀ P e(B), Df = F_e + F_u diag(s) w_e and s ⊇ sat'(w(B)) ∈ [0, 1]
  (Clarke's generalized gradient of the Lipschitz saturation; Lebourg's mean
  value theorem, Clarke, *Optimization and Nonsmooth Analysis*, Wiley 1983,
  Thm 2.3.7), and the same form for the remainder R = V̇ + eᵀQe added to the
  lower bound of −eᵀQe;
* **quadratic + remainder** and **linearization form** near x* (where V̇ → 0):
  with H the hull of B and {0}, componentwise mean values give
  F(e, u) = [F_e(ξ) + F_u(ξ) diag(σ) w_e(ξ')] e for some ξ, ξ' ∈ H and
  σ ∈ [σ_lo, 1] (the difference quotient of the saturation between w* and w),
  so V̇ = eᵀ S e with S in the interval matrix P 𝒜 + 𝒜ᵀ P; V̇ < 0 on B ∖ {0}
  when every member is negative definite (or when −zᵀQz z + 2|Pe|·|𝒜 − A0|·|e|
  < 0). This is the certified remainder of the linearization of Khalil,
  *Nonlinear Systems*, 3rd ed., 2002, Thm 4.7, proved on boxes instead of
  estimated (`ctrlcheck.verify.roa_meanvalue`; where the input saturates, the
  matrix test is also run at the vertices σ ∈ {σ_lo, 1}^m in the frame z).

The same code runs in two rigorous arithmetics: `VectorOps` evaluates a batch
of boxes at once in `ctrlcheck.verify.rounded.RoundedBoxes` (numpy, every end
rounded outward), `ArbOps` one box in python-flint ``arb`` balls. Matrices that
are not exact floats (P T, Tᵀ P T, Tᵀ Q T) are computed once in arb and enter
as enclosures; P, T and the linearization A0 are exact floats by definition.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.verify._intervals import Program
from ctrlcheck.verify.roa_arith import IMatrix, IntervalMatrix, Ops, matvec
from ctrlcheck.verify.rounded import RoundedBoxes
from ctrlcheck.verify.rounded import up as round_up

Array = NDArray[np.float64]


@dataclass(frozen=True)
class LoopExpressions:
    """The closed loop ė = F(e, sat(w(e))) as sympy expressions in e, u and parameters.

    Parameters
    ----------
    e, u, params
        Symbols of the error state, the inputs and the model parameters.
    param_values
        Values of the parameters (floats, taken exactly).
    F, w
        ė = F(e, u) and the commanded input w(e) before saturation.
    limits
        |u_k| <= limits[k] (inf where an input has no limit).
    """

    e: tuple[sp.Symbol, ...]
    u: tuple[sp.Symbol, ...]
    params: tuple[sp.Symbol, ...]
    param_values: tuple[float, ...]
    F: tuple[sp.Expr, ...]
    w: tuple[sp.Expr, ...]
    limits: tuple[float, ...]


class Enclosures:
    """Compiled programs for F, w and their Jacobians, evaluated on boxes.

    Parameters
    ----------
    loop
        The closed loop.
    """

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
        #: arb results per (rounded) hull box, shared by the leaves of an arb proof
        self.cache: dict[Any, Any] = {}

    def env(self, evals: Sequence[Any], uvals: Sequence[Any] | None,
            pvals: Sequence[Any]) -> dict[sp.Symbol, Any]:
        """Values of the symbols: e, u (optional) and the parameters.

        Parameters
        ----------
        evals, uvals, pvals
            Values (any arithmetic) of e, u and the parameters.

        Returns
        -------
        dict
            Symbol to value.
        """
        env: dict[sp.Symbol, Any] = dict(zip(self.loop.params, pvals, strict=True))
        env.update(zip(self.loop.e, evals, strict=True))
        if uvals is not None:
            env.update(zip(self.loop.u, uvals, strict=True))
        return env

    def f_points(self, E: Array) -> Array:
        """ė at points (floats, not rigorous: for the search's refutations).

        Parameters
        ----------
        E
            Points (N, nx) in e coordinates.

        Returns
        -------
        numpy.ndarray
            ė at each point, (N, nx).
        """
        cols = [E[:, j] for j in range(self.nx)]
        W = self.w_prog.floats(self.env(cols, None, self.pvals))
        U = [np.clip(np.broadcast_to(np.asarray(W[k], float), (len(E),)), -self.limits[k],
                     self.limits[k]) for k in range(self.m)]
        F = self.f_prog.floats(self.env(cols, U, self.pvals))
        return np.column_stack([np.broadcast_to(np.asarray(v, float), (len(E),)) for v in F])

    def _zero_values(self) -> tuple[list[float], list[float]]:
        z = [np.zeros(1) for _ in range(self.nx)]
        W = [float(np.asarray(v, float).reshape(-1)[0])
             for v in self.w_prog.floats(self.env(z, None, self.pvals))]
        J = [float(np.asarray(v, float).reshape(-1)[0]) for v in self.jac_prog.floats(
            self.env(z, [np.clip(W[k], -self.limits[k], self.limits[k])
                         for k in range(self.m)], self.pvals))]
        return W, J

    def jacobian_at_zero(self) -> Array:
        """Return d ė / d e at e = 0 (floats), saturation inactive.

        Returns
        -------
        numpy.ndarray
            The (nx, nx) Jacobian.
        """
        _, J = self._zero_values()
        nx, m = self.nx, self.m
        Fe = np.array(J[:nx * nx]).reshape(nx, nx)
        if not m:
            return Fe
        Fu = np.array(J[nx * nx:nx * nx + nx * m]).reshape(nx, m)
        We = np.array(J[nx * nx + nx * m:]).reshape(m, nx)
        return Fe + Fu @ We  # type: ignore[no-any-return]

    def w_at_zero(self) -> Array:
        """Return the commanded input at the equilibrium.

        Returns
        -------
        numpy.ndarray
            w(0), one value per input.
        """
        return np.array(self._zero_values()[0])

# ==== coordinates =========================================================================

@dataclass
class Frame:
    """The change of coordinates e = T z and the matrices derived from it.

    Parameters
    ----------
    P
        The candidate's matrix.
    T
        e = T z (generalized eigenvectors: TᵀPT ≈ I, TᵀQT ≈ diagonal).
    A0
        The linearization the remainder is taken from.
    """

    P: Array
    T: Array
    A0: Array
    _arb: dict[str, IMatrix] | None = None
    _iv: dict[str, Any] | None = None

    @classmethod
    def of(cls, P: Array, A0: Array) -> Frame:
        """T from the generalized eigenvectors of (Q, P), Q = −(P A0 + A0ᵀP).

        Parameters
        ----------
        P, A0
            Candidate and linearization.

        Returns
        -------
        Frame
            The frame.
        """
        import scipy.linalg

        Q = -(P @ A0 + A0.T @ P)
        try:
            _, T = scipy.linalg.eigh(0.5 * (Q + Q.T), P)
        except (np.linalg.LinAlgError, ValueError):
            T = np.linalg.inv(np.linalg.cholesky(P)).T
        return cls(P, np.asarray(T, float), A0)

    @property
    def Mz(self) -> Array:
        """Tᵀ P T in floats (≈ I; for sizing only)."""
        return np.asarray(self.T.T @ self.P @ self.T, dtype=float)

    def arb_matrices(self) -> dict[str, IMatrix]:
        """P T, Tᵀ P, Tᵀ P T and Tᵀ Q T in arb (keys ``PT``, ``TtP``, ``Mz``, ``Qz``).

        Returns
        -------
        dict
            Ball matrices.
        """
        if self._arb is None:
            from flint import arb

            def mm(A: IMatrix, B: IMatrix) -> IMatrix:
                return [[sum((A[i][k] * B[k][j] for k in range(len(B))), arb(0))
                         for j in range(len(B[0]))] for i in range(len(A))]

            def conv(M: Array) -> IMatrix:
                return [[arb(float(x)) for x in row] for row in M]

            n = len(self.P)
            Pa, Ta, A0 = conv(self.P), conv(self.T), conv(self.A0)
            Tt = [[Ta[j][i] for j in range(n)] for i in range(n)]
            PT = mm(Pa, Ta)
            PA = mm(Pa, A0)
            Q = [[-(PA[i][j] + PA[j][i]) for j in range(n)] for i in range(n)]
            TtP = [[PT[j][i] for j in range(n)] for i in range(n)]  # (P T)ᵀ = Tᵀ P
            self._arb = {"PT": PT, "TtP": TtP, "Mz": mm(Tt, PT), "Qz": mm(Tt, mm(Q, Ta))}
        return self._arb

    def matrices(self, ops: Ops) -> dict[str, Any]:
        """Return the same matrices in the arithmetic of ``ops``.

        Parameters
        ----------
        ops
            `VectorOps` or `ArbOps`.

        Returns
        -------
        dict
            Interval (or ball) matrices ``PT``, ``TtP``, ``Mz``, ``Qz``.
        """
        a = self.arb_matrices()
        if ops.arb:
            return a
        if self._iv is None:
            self._iv = {k: IntervalMatrix([[RoundedBoxes.of_arb(x) for x in row] for row in M])
                        for k, M in a.items()}
        return self._iv

class ZBox:
    """A batch of z-boxes (`VectorOps`) or one z-box (`ArbOps`) with its e enclosure.

    Parameters
    ----------
    frame
        The coordinates.
    zlo, zhi
        Ends of the boxes, (B, n) or (n,).
    ops
        The arithmetic.
    """

    def __init__(self, frame: Frame, zlo: Array, zhi: Array, ops: Ops):
        self.zlo, self.zhi, self.ops = zlo, zhi, ops
        self.zc = 0.5 * (zlo + zhi)
        # a radius such that zc ± zr contains [zlo, zhi] (the halving is rounded)
        self.zr = np.maximum(round_up(zhi - self.zc), round_up(self.zc - zlo))
        self.z = ops.box(zlo, zhi)
        self.e = matvec(frame.T, self.z, ops)
        self.elo = np.stack([np.asarray(ops.lo(x)) for x in self.e], axis=-1)
        self.ehi = np.stack([np.asarray(ops.hi(x)) for x in self.e], axis=-1)
        self.PTz = matvec(frame.matrices(ops)["PT"], self.z, ops)
        self.width: Array | None = None


def quadform_lower(M: IMatrix, zb: ZBox) -> Any:
    """Lower end of zᵀ M z on the box: squares from the ends, products as intervals.

    Parameters
    ----------
    M
        Interval matrix (symmetric members).
    zb
        The boxes.

    Returns
    -------
    float or numpy.ndarray
        Lower ends.
    """
    ops = zb.ops
    n = len(M)
    lo, hi = zb.zlo, zb.zhi
    zmin = np.where((lo <= 0) & (hi >= 0), 0.0, np.minimum(np.abs(lo), np.abs(hi)))
    zmax = np.maximum(np.abs(lo), np.abs(hi))
    acc = ops.point(0.0)
    for i in range(n):
        acc = acc + ops.square(zmin[..., i], zmax[..., i]) * M[i][i]
        for j in range(i + 1, n):
            acc = acc + zb.z[i] * zb.z[j] * (M[i][j] + M[j][i])
    return ops.lo(acc)


def v_lower(frame: Frame, zb: ZBox) -> Any:
    """Lower end of V = zᵀ Mz z on the box: natural form and V(c) − 2|Mz c|·r.

    Parameters
    ----------
    frame
        The coordinates.
    zb
        The boxes.

    Returns
    -------
    float or numpy.ndarray
        Lower ends.
    """
    ops = zb.ops
    Mz = frame.matrices(ops)["Mz"]
    nat = quadform_lower(Mz, zb)
    cv = ops.points(zb.zc)
    Mc = matvec(Mz, cv, ops)
    acc = ops.point(0.0)
    for i in range(len(cv)):
        acc = acc + cv[i] * Mc[i] - 2.0 * ops.point(ops.mag(Mc[i])) * ops.point(zb.zr[..., i])
    return np.maximum(nat, ops.lo(acc))


def inputs(enc: Enclosures, ops: Ops, ev: list[Any]) -> tuple[list[Any], list[Any]]:
    """(w, sat(w)) over e-intervals.

    Parameters
    ----------
    enc, ops
        Programs and arithmetic.
    ev
        e, one interval per coordinate.

    Returns
    -------
    tuple
        Commanded and saturated inputs.
    """
    W = ops.run(enc.w_prog, enc.env(ev, None, ops.params(enc.pvals)))
    return W, [ops.sat(W[k], float(enc.limits[k])) for k in range(enc.m)]


def f_values(enc: Enclosures, ops: Ops, ev: list[Any]) -> tuple[list[Any], list[Any], list[Any]]:
    """(F, w, sat(w)) over e-intervals.

    Parameters
    ----------
    enc, ops
        Programs and arithmetic.
    ev
        e, one interval per coordinate.

    Returns
    -------
    tuple
        ė, commanded and saturated inputs.
    """
    W, U = inputs(enc, ops, ev)
    return ops.run(enc.f_prog, enc.env(ev, U, ops.params(enc.pvals))), W, U


def jacobians(enc: Enclosures, ops: Ops, ev: list[Any], U: list[Any]
              ) -> tuple[IMatrix, IMatrix, IMatrix]:
    """(F_e, F_u, w_e) over e-intervals and saturated inputs.

    Parameters
    ----------
    enc, ops
        Programs and arithmetic.
    ev, U
        e and u intervals.

    Returns
    -------
    tuple
        The three Jacobians as interval matrices.
    """
    J = ops.run(enc.jac_prog, enc.env(ev, U, ops.params(enc.pvals)))
    nx, m = enc.nx, enc.m
    Fe = [[J[i * nx + j] for j in range(nx)] for i in range(nx)]
    o = nx * nx
    Fu = [[J[o + i * m + k] for k in range(m)] for i in range(nx)]
    o += nx * m
    We = [[J[o + k * nx + j] for j in range(nx)] for k in range(m)]
    return Fe, Fu, We


def closed_jacobian(Fe: IMatrix, Fu: IMatrix, We: IMatrix, s: list[Any]) -> IMatrix:
    """Df = F_e + F_u diag(s) W_e (interval matrices).

    Parameters
    ----------
    Fe, Fu, We
        The Jacobians.
    s
        Derivative (or difference quotient) of each saturation.

    Returns
    -------
    list
        The interval matrix.
    """
    nx, m = len(Fe), len(s)
    D = [[Fe[i][j] for j in range(nx)] for i in range(nx)]
    for i in range(nx):
        for k in range(m):
            a = Fu[i][k] * s[k]
            for j in range(nx):
                D[i][j] = D[i][j] + a * We[k][j]
    return D


def _gradients(frame: Frame, F: list[Any], D: IMatrix, zb: ZBox) -> tuple[list[Any], list[Any]]:
    """∇_e V̇ = 2(P F + Dᵀ P e) and ∇_e R = 2(P(F − A0 e) + (D − A0)ᵀ P e)."""
    ops = zb.ops
    nx = len(F)
    P, A0, ev, Pe = frame.P, frame.A0, zb.e, zb.PTz
    G = matvec(A0, ev, ops)
    Ge, Gr = [], []
    for j in range(nx):
        acc = ops.point(0.0)
        accr = ops.point(0.0)
        for i in range(nx):
            if P[j, i] != 0.0:
                acc = acc + F[i] * float(P[j, i])
                accr = accr + (F[i] - G[i]) * float(P[j, i])
            acc = acc + D[i][j] * Pe[i]
            accr = accr + (D[i][j] - float(A0[i, j])) * Pe[i]
        Ge.append(acc * 2.0)
        Gr.append(accr * 2.0)
    return Ge, Gr


def _at_centre(enc: Enclosures, frame: Frame, zb: ZBox) -> tuple[Any, Any]:
    """(V̇(c), V̇(c) + e_cᵀ Q e_c) at the box centres, enclosed."""
    ops = zb.ops
    nx = enc.nx
    cz = ops.points(zb.zc)
    ce = matvec(frame.T, cz, ops)
    Fc, _, _ = f_values(enc, ops, ce)
    Pc = matvec(frame.matrices(ops)["PT"], cz, ops)
    A0c = matvec(frame.A0, ce, ops)
    Pce = matvec(frame.P, ce, ops)
    vd = ops.point(0.0)
    cqc = ops.point(0.0)
    for i in range(nx):
        vd = vd + Pc[i] * Fc[i]
        cqc = cqc - Pce[i] * A0c[i]
    return vd * 2.0, (vd + cqc) * 2.0


def vdot_upper(enc: Enclosures, frame: Frame, zb: ZBox) -> tuple[Any, Any]:
    """Upper ends of V̇ on the boxes: (natural, centred).

    The centred end is the smaller of the mean-value form of V̇ and of
    −min zᵀQz z + R(c) + ∇R·[−r, r] (the remainder R = V̇ + eᵀQe); sets
    ``zb.width`` to |∂V̇/∂z_k| r_k (where a split helps most).

    Parameters
    ----------
    enc, frame
        Programs and coordinates.
    zb
        The boxes.

    Returns
    -------
    tuple
        Natural and centred upper ends.
    """
    ops = zb.ops
    nx, m = enc.nx, enc.m
    F, W, U = f_values(enc, ops, zb.e)
    nat = ops.point(0.0)
    for i in range(nx):
        nat = nat + zb.PTz[i] * F[i]
    nat = nat * 2.0
    Fe, Fu, We = jacobians(enc, ops, zb.e, U)
    D = closed_jacobian(Fe, Fu, We, [ops.dsat(W[k], float(enc.limits[k])) for k in range(m)])
    Ge, Gr = _gradients(frame, F, D, zb)
    quad = quadform_lower(frame.matrices(ops)["Qz"], zb)
    cen, rc = _at_centre(enc, frame, zb)
    qc = rc - ops.point(quad)
    T = frame.T
    width = []
    for k in range(nx):
        gk = ops.point(0.0)
        gr = ops.point(0.0)
        for j in range(nx):
            if T[j, k] != 0.0:
                gk = gk + Ge[j] * float(T[j, k])
                gr = gr + Gr[j] * float(T[j, k])
        rk = zb.zr[..., k]
        cen = cen + gk * ops.sym(rk)
        qc = qc + gr * ops.sym(rk)
        width.append(ops.mag(gk) * rk)
    zb.width = np.stack([np.asarray(w, float) for w in width], axis=-1)
    return ops.hi(nat), np.minimum(ops.hi(cen), ops.hi(qc))
