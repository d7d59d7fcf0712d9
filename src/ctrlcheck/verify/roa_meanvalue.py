"""Mean-value (certified linearization) forms of V̇ over boxes for `ctrlcheck.verify.roa`.

With H the hull of a box B and {0}, componentwise mean values give
F(e, u) = [F_e(ξ) + F_u(ξ) diag(σ) w_e(ξ')] e for some ξ, ξ' ∈ H and σ ∈ [σ_lo, 1]
(the difference quotient of the saturation between w* and w), so V̇ = eᵀ S e with
S in the interval matrix P 𝒜 + 𝒜ᵀ P (see `ctrlcheck.verify.roa_enclosures`):

* `remainder_form`: −zᵀQz z + 2|Pe|·|𝒜 − A0|·|e| < 0;
* `linear_form`: every member of P 𝒜 + 𝒜ᵀ P negative definite, or, at every
  vertex σ ∈ {σ_lo, 1}^m, every member of Tᵀ(P 𝒜 + 𝒜ᵀ P)T (`sector_vertices_form`).

Both run in `VectorOps` (numpy, outward rounded) and `ArbOps` (arb balls).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.verify.roa_arith import IMatrix, Ops, matvec
from ctrlcheck.verify.roa_enclosures import (
    Enclosures,
    Frame,
    ZBox,
    closed_jacobian,
    inputs,
    jacobians,
    quadform_lower,
)

Array = NDArray[np.float64]

#: the vertex test enumerates 2^k vertices for k saturating inputs; above this k it is skipped
MAX_SECTOR_INPUTS = 4


#: Hull boxes are rounded outward to a geometric grid (ratio 2^(1/8)) so that an arb
#: pass evaluates the Jacobian once per distinct hull (leaves share them).
_HULL_STEPS = 8.0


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


def hull(zb: ZBox) -> tuple[Array, Array]:
    """hull(e-box ∪ {0}), rounded outward to the grid.

    Parameters
    ----------
    zb
        The boxes.

    Returns
    -------
    tuple
        Lower and upper ends in e.
    """
    lo = np.where(np.isnan(zb.elo), -math.inf, zb.elo)  # a NaN end: the whole line
    hi = np.where(np.isnan(zb.ehi), math.inf, zb.ehi)
    return -_round_out(-np.minimum(lo, 0.0)), _round_out(np.maximum(hi, 0.0))


def hull_parts(enc: Enclosures, ops: Ops, hlo: Array, hhi: Array, wstar: Array
               ) -> tuple[IMatrix, IMatrix, IMatrix, list[Any]]:
    """F_e, F_u, W_e over the hull box and the saturations' quotients σ ∈ [σ_lo, 1].

    Parameters
    ----------
    enc, ops
        Programs and arithmetic.
    hlo, hhi
        The hull in e.
    wstar
        w(0).

    Returns
    -------
    tuple
        (F_e, F_u, W_e, σ): 𝒜 = F_e + F_u diag(σ) W_e (`closed_jacobian`).
    """
    ev = ops.box(hlo, hhi)
    W, U = inputs(enc, ops, ev)
    Fe, Fu, We = jacobians(enc, ops, ev, U)
    sig = [ops.sigma(W[k], float(wstar[k]), float(enc.limits[k])) for k in range(enc.m)]
    return Fe, Fu, We, sig


def hull_jacobian(enc: Enclosures, ops: Ops, hlo: Array, hhi: Array, wstar: Array) -> IMatrix:
    """𝒜 = F_e + F_u diag(σ) W_e over the hull box (σ the saturation quotient).

    Parameters
    ----------
    enc, ops
        Programs and arithmetic.
    hlo, hhi
        The hull in e.
    wstar
        w(0).

    Returns
    -------
    list
        The interval matrix 𝒜.
    """
    return closed_jacobian(*hull_parts(enc, ops, hlo, hhi, wstar))


def remainder_form(enc: Enclosures, frame: Frame, zb: ZBox, wstar: Array) -> Any:
    """Upper end of V̇ = −zᵀQz z + 2(Pe)ᵀ(A − A0)e, A ∈ 𝒜 over hull(e-box ∪ {0}).

    Exact split of V̇ = 2eᵀP A e (mean values as in `linear_form`) at the
    linearization A0; the quadratic part is bounded below box-wise, the
    remainder by magnitudes.

    Parameters
    ----------
    enc, frame
        Programs and coordinates.
    zb
        The boxes.
    wstar
        w(0).

    Returns
    -------
    float or numpy.ndarray
        Upper ends.
    """
    ops = zb.ops
    nx = enc.nx
    hlo, hhi = hull(zb)
    quad = quadform_lower(frame.matrices(ops)["Qz"], zb)
    key = ("rem", tuple(hlo.tolist()), tuple(hhi.tolist())) if ops.arb else None
    dmag = enc.cache.get(key) if key is not None else None
    if dmag is None:
        A = hull_jacobian(enc, ops, hlo, hhi, wstar)
        dmag = [[ops.mag(A[i][j] - float(frame.A0[i, j])) for j in range(nx)]
                for i in range(nx)]
        if key is not None:
            enc.cache[key] = dmag
    emax = np.maximum(np.abs(zb.elo), np.abs(zb.ehi))
    rem = ops.point(0.0)
    for i in range(nx):
        pm = ops.point(ops.mag(zb.PTz[i]))
        for j in range(nx):
            rem = rem + pm * ops.point(dmag[i][j]) * ops.point(emax[..., j])
    return ops.hi(rem * 2.0 - ops.point(quad))


def linear_form(enc: Enclosures, frame: Frame, zb: ZBox, wstar: Array) -> Any:
    """Return True where V̇ < 0 on the box (except at 0) is proved by the mean-value matrix.

    For e in the box, ė = 𝒜e with 𝒜 = F_e + F_u diag(σ) W_e a member of the
    interval Jacobian over hull(e-box ∪ {0}) (componentwise mean values; σ the
    saturation's difference quotient, one number per input for a given e), so
    V̇ = eᵀ(P𝒜 + 𝒜ᵀP)e. Two tests, either proves the box:

    * every member of P𝒜 + 𝒜ᵀP (σ as its interval [σ_lo, 1]) is negative definite;
    * `sector_vertices_form`: the same matrix in the frame z (Tᵀ(·)T, where the
      quadratic part is diagonal) at each vertex σ ∈ {σ_lo, 1}^m: for fixed F_e, F_u,
      W_e the form eᵀ(P𝒜 + 𝒜ᵀP)e is affine in σ, so its maximum over the sector is
      at a vertex (this removes the rank-one width that a wide σ adds to every
      entry, which no box splitting shrinks while the box saturates).

    Parameters
    ----------
    enc, frame
        Programs and coordinates.
    zb
        The boxes.
    wstar
        w(0).

    Returns
    -------
    bool or numpy.ndarray
        Where V̇ < 0 on the box except at 0 is proved.
    """
    ops = zb.ops
    nx = enc.nx
    P = frame.P
    hlo, hhi = hull(zb)
    key = ("lin", tuple(hlo.tolist()), tuple(hhi.tolist())) if ops.arb else None
    if key is not None and key in enc.cache:
        return enc.cache[key]
    Fe, Fu, We, sig = hull_parts(enc, ops, hlo, hhi, wstar)
    A = closed_jacobian(Fe, Fu, We, sig)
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
    if ops.arb:
        out = bool(out) or bool(sector_vertices_form(frame, ops, Fe, Fu, We, sig))
    elif not np.all(out):
        out = np.asarray(out, bool) | np.asarray(sector_vertices_form(frame, ops, Fe, Fu, We,
                                                                      sig), bool)
    if key is not None:
        enc.cache[key] = out
    return out


def sector_vertices_form(frame: Frame, ops: Ops, Fe: IMatrix, Fu: IMatrix, We: IMatrix,
                         sig: list[Any]) -> Any:
    """Negative definiteness of Tᵀ(P𝒜 + 𝒜ᵀP)T at every vertex σ ∈ {σ_lo, 1}^m.

    Every member of each interval matrix must be negative definite (`linear_form`
    gives the argument). Tᵀ S T ≺ 0 implies S ≺ 0 (T is then invertible), and in z the
    quadratic part −Tᵀ Q T is nearly diagonal, so the interval elimination does not
    lose the stiff loops' widely spread eigenvalues.

    Parameters
    ----------
    frame, ops
        Coordinates and arithmetic.
    Fe, Fu, We
        The Jacobians over the hull.
    sig
        The saturations' difference quotients (intervals [σ_lo, 1]).

    Returns
    -------
    bool or numpy.ndarray
        Where every vertex is proved (nowhere when more than `MAX_SECTOR_INPUTS`
        inputs saturate in the batch: 2^k vertices).
    """
    from itertools import product

    T = frame.T
    TtP = frame.matrices(ops)["TtP"]
    nx = len(T)
    # an input that saturates nowhere in the batch (σ = [1, 1]) has one vertex
    ends = [(ops.point(1.0),) if bool(np.all(np.asarray(ops.lo(s)) >= 1.0)) else
            (ops.point(ops.lo(s)), ops.point(1.0)) for s in sig]
    if sum(len(e) > 1 for e in ends) > MAX_SECTOR_INPUTS:
        return False if ops.arb else np.zeros(ops.B, dtype=bool)
    ok: Any = True
    for combo in product(*ends):
        A = closed_jacobian(Fe, Fu, We, list(combo))
        # column j of Tᵀ P 𝒜 T = (Tᵀ P)(𝒜 T[:, j])
        cols = [matvec(TtP, matvec(A, [float(x) for x in T[:, j]], ops), ops)
                for j in range(nx)]
        Sz = [[cols[j][i] + cols[i][j] for j in range(nx)] for i in range(nx)]
        r = ops.neg_definite(Sz)
        ok = (ok and bool(r)) if ops.arb else (np.asarray(ok) & np.asarray(r, bool))
    return ok
