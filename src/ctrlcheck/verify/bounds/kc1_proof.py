"""The guaranteed end of k_C1 (Pérez Méndez 2022, eq. (2.24)) re-proved in rounded intervals.

The branch and bound of `ctrlcheck.verify.bounds.kc1` searches in floats; its
boxes left at the end (a q-box times a z-cell of the unit sphere) are re-proved
here in outward-rounded float64 interval arithmetic vectorized over the boxes
(`ctrlcheck.verify.rounded`; the constants that are not floats enter as arb
enclosures):

* on a z-cell of cube face a (u_a = 1, the other coordinates in the square
  tc ± tr, corners u_i, centre u_c), every unit z = u/‖u‖ of the cell satisfies
  ‖A(q, z)‖₂ <= max_i ‖A(q, u_i)‖₂ · ‖u_c‖ / (u_i · u_c): the central projection
  of the square onto the plane {p · u_c = ‖u_c‖} is the quadrilateral of the u_i
  scaled to that plane, ‖A(q, ·)‖₂ is convex and homogeneous, and
  z · u_c <= ‖u_c‖;
* on the q-box c ± r, A(q, u) = Σ_k u_k (F_k(c) + ∂F_k(c) δ) + Σ_k u_k R_k with
  |R_k| <= Rm_k = ½ Σ_ab |∂²F_k/∂q_a∂q_b|(box) r_a r_b (+ the split-off slack)
  entrywise, so ‖A(q, u)‖₂ <= max over the q-vertices of ‖affine part‖₂ +
  ‖Σ_k |u_k| Rm_k‖₂ (Weyl; the spectral norm of a non-negative matrix is monotone
  in its entries, Perron-Frobenius);
* every spectral norm is bounded by `ctrlcheck.verify.rounded.spectral_norm_upper`
  (μ proved >= λmax(AᵀA) by an interval LDLᵀ of AᵀA − μI).

Interval (end-point) arithmetic rather than arb's midpoint-radius balls: on
boxes a fifth of a radian wide, a ball's sin and products overestimate the
Hessian enclosure enough to loosen k_C1 by 0.6 % (anthropomorphic 3-DOF), and
the vectorized evaluation is ~14× faster than the per-box arb one (0.6 s against 8.5 s
for the 4,182 boxes of the anthropomorphic 3-DOF).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.verify.bounds.results import ARB_MAX_BOXES, DROP_MARGIN
from ctrlcheck.verify.bounds.search import SearchResult, covering_radius
from ctrlcheck.verify.bounds.taylor import Target, interval_programs, vertices
from ctrlcheck.verify.rounded import RoundedBoxes, down, spectral_norm_upper, up

Array = NDArray[np.float64]

#: the arithmetic of the guaranteed end, as ``details.arithmetic`` states it
ROUNDED_INTERVALS = ("outward-rounded float64 interval arithmetic (numpy nextafter after every "
                     "operation, ctrlcheck.verify.rounded; non-float constants from arb)")


def _taylor(t: Target, p: Array, cq: Array, rq: Array
            ) -> tuple[list[RoundedBoxes], list[RoundedBoxes], Array]:
    """F(c), ∂F(c) as intervals and the entrywise remainder magnitudes (m, B) over c ± r."""
    B = len(cq)
    fprog, gprog, hprog = interval_programs(t)
    env: dict[sp.Symbol, Any] = {s: RoundedBoxes(float(v)) for s, v in zip(t.psyms, p,
                                                                             strict=True)}
    env_c = dict(env)
    env_c.update({s: RoundedBoxes(cq[:, a]) for a, s in enumerate(t.qsyms)})
    F = [v.broadcast(B) for v in fprog.rounded(env_c)]
    G = [v.broadcast(B) for v in gprog.rounded(env_c)] if t.qsyms else []
    m = len(t.exprs)
    Rm = np.zeros((m, B))
    if t.qsyms:
        env_b = dict(env)
        env_b.update({s: RoundedBoxes(down(cq[:, a] - rq[:, a]), up(cq[:, a] + rq[:, a]))
                      for a, s in enumerate(t.qsyms)})
        H = [v.broadcast(B).mag for v in hprog.rounded(env_b)]
        for i in range(m):
            acc = np.zeros(B)
            for k, (a, b) in enumerate(t.pairs):
                w = up(rq[:, a] * rq[:, b]) * (0.5 if a == b else 1.0)  # × 0.5 is exact
                acc = up(acc + up(H[i * len(t.pairs) + k] * w))
            Rm[i] = acc
    Rm = up(Rm + up(t.slack[:, None] * (1 + 1e-12)))
    return F, G, Rm


def _cells(n: int, faces: list[tuple[int, list[int]]], tags: Array, tc: Array, tr: Array
           ) -> tuple[list[list[RoundedBoxes]], list[RoundedBoxes]]:
    """Return the corners u_i (K lists of n intervals over the boxes) and the centres u_c."""
    B = len(tags)
    K = 2 ** (n - 1)
    centre = np.zeros((B, n))
    corner = np.zeros((K, B, n, 2))  # lo, hi
    for f, (a, others) in enumerate(faces):
        sel = tags == f
        centre[sel, a] = 1.0
        corner[:, sel, a, :] = 1.0
        for k, b in enumerate(others):
            centre[sel, b] = tc[sel, k]
            for i, s in enumerate(vertices(len(others))):
                x = RoundedBoxes(tc[sel, k]) + RoundedBoxes(s[k] * tr[sel, k])
                corner[i, sel, b, 0], corner[i, sel, b, 1] = x.lo, x.hi
    corners = [[RoundedBoxes(corner[i, :, j, 0], corner[i, :, j, 1]) for j in range(n)]
               for i in range(K)]
    return corners, [RoundedBoxes(centre[:, j]) for j in range(n)]


def rounded_kc1_upper(t: Target, p: Array, n: int, dq: int, faces: list[tuple[int, list[int]]],
                      res: SearchResult, mags: Array) -> tuple[float, str] | None:
    """Return k_C1's guaranteed end re-proved on the boxes left at the end (module docstring).

    Parameters
    ----------
    t
        The target ``Gamma`` (Christoffel symbols c_ijk, flattened [i, j, k]).
    p
        The plant's parameter vector.
    n
        Number of coordinates.
    dq
        Number of coordinates the symbols depend on (the first ``dq`` box coordinates).
    faces
        The cube faces: (a, the other coordinates in the order of the box's t).
    res
        The branch and bound's result (its final boxes; the tags are face indices).
    mags
        The largest magnitude of each q coordinate's domain
        (`ctrlcheck.verify.bounds.search.domain_magnitudes`).

    Returns
    -------
    tuple of (float, str) or None
        The bound and a description of the arithmetic; None when there are too many
        boxes or a bound is not finite (the caller then inflates the float bound).
    """
    if all(e == 0 for e in t.exprs) and not np.any(t.slack):
        return 0.0, "exact: every Christoffel symbol is identically zero"
    if res.final is None:
        return None
    C, R, T, _ = res.final
    B = len(C)
    if B == 0 or B > ARB_MAX_BOXES:
        return None
    cq = C[:, :dq]
    rq = covering_radius(R[:, :dq], mags)
    F, G, Rm = _taylor(t, p, cq, rq)
    # the z-cells are not widened: they are dyadic squares of [-1, 1]^(n-1), split exactly
    corners, centre = _cells(n, faces, T.astype(int), C[:, dq:], R[:, dq:])
    uc_norm = sum((x * x for x in centre[1:]), centre[0] * centre[0]).sqrt()
    affs = []
    for v in vertices(dq):
        aff = []
        for e in range(len(F)):
            x = F[e]
            for a in range(dq):
                x = x + G[e * dq + a] * (v[a] * rq[:, a])  # ±r exactly
            aff.append(x)
        affs.append(aff)
    best = np.full(B, -math.inf)
    for u in corners:
        top = np.zeros(B)
        for aff in affs:
            A = [[sum((u[k] * aff[(i * n + j) * n + k] for k in range(1, n)),
                      u[0] * aff[(i * n + j) * n]) for j in range(n)] for i in range(n)]
            top = np.maximum(top, spectral_norm_upper(A, B))
        umag = [x.mag for x in u]
        Rz = [[RoundedBoxes(_dot_up(umag, [Rm[(i * n + j) * n + k] for k in range(n)]))
               for j in range(n)] for i in range(n)]
        rn = spectral_norm_upper(Rz, B)
        dot = sum((u[k] * centre[k] for k in range(1, n)), u[0] * centre[0])
        val = (RoundedBoxes(up(top + rn)) * uc_norm / dot).hi
        val = np.where(dot.lo > 0, val, math.inf)
        best = np.maximum(best, val)
    if not np.all(np.isfinite(best)):
        return None
    return float(best.max()), (f"{ROUNDED_INTERVALS}; search boxes in floats, the (q, z-cell) "
                               f"boxes left at the end ({B}) re-proved, dropped boxes below "
                               f"the best value by a relative {DROP_MARGIN:g}")


def _dot_up(a: list[Array], b: list[Array]) -> Array:
    """Upper bound of Σ a_k b_k for non-negative a, b."""
    acc = np.zeros_like(a[0])
    for x, y in zip(a, b, strict=True):
        acc = up(acc + up(x * y))
    return acc
