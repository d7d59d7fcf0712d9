"""The guaranteed ends of the branch and bound re-proved in arb ball arithmetic (python-flint).

Outward rounding throughout (`ctrlcheck.verify._intervals`); see the module
docstring of `ctrlcheck.verify.bounds`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.verify.bounds.results import ARB_MAX_BOXES, DROP_MARGIN
from ctrlcheck.verify.bounds.search import SearchResult, covering_radius
from ctrlcheck.verify.bounds.taylor import Target, interval_programs, phi, vertices

Array = NDArray[np.float64]


def _arb_lam_max(A: list[list[Any]], guess: float) -> float | None:
    """Return a float μ >= λmax of every symmetric matrix in the ball matrix A.

    Proved by an arb LDLᵀ of μI − A.
    """
    from flint import arb

    from ctrlcheck.verify._intervals import arb_negative_definite

    n = len(A)
    if all(A[i][j].is_exact() and A[i][j].is_zero() for i in range(n) for j in range(n)):
        return 0.0  # the zero matrix (e.g. a constant gravity vector's Jacobian)
    scale = max(1e-300, max(abs(float(A[i][j].mid())) for i in range(n) for j in range(n)))
    mu = guess
    for k in range(8):
        mu_k = mu + scale * 1e-15 * 4**k
        M = [[A[i][j] - (arb(mu_k) if i == j else 0) for j in range(n)] for i in range(n)]
        if arb_negative_definite(M):
            return math.nextafter(mu_k, math.inf)
    return None


def _arb_phi(kind: str, vals: list[Any], n: int, guess: float) -> float | None:
    """Return a float upper bound of Φ over the ball vector ``vals`` (flattened F)."""
    from ctrlcheck.verify._intervals import upper

    if kind in ("lam_max", "neg_lam_min"):
        sgn = 1 if kind == "lam_max" else -1
        A = [[(vals[i * n + j] + vals[j * n + i]) * (0.5 * sgn) for j in range(n)]
             for i in range(n)]
        return _arb_lam_max(A, guess)
    if kind == "spec_norm":
        A = [[vals[i * n + j] for j in range(n)] for i in range(n)]
        AtA = [[sum((A[k][i] * A[k][j] for k in range(n)), 0 * A[0][0]) for j in range(n)]
               for i in range(n)]
        lam = _arb_lam_max(AtA, guess * guess)
        if lam == 0.0:
            return 0.0
        return None if lam is None else math.nextafter(math.sqrt(max(lam, 0.0)), math.inf) \
            * (1 + 4e-16)
    if kind == "norm2":
        return upper(sum((v * v for v in vals), 0 * vals[0]).sqrt())
    raise ValueError(kind)


def arb_upper(t: Target, p: Array, kind: str, n: int, res: SearchResult, slack: float,
              mags: Array) -> tuple[float, str] | None:
    """Return the guaranteed end re-proved in arb on the boxes left by the branch and bound.

    On each box c ± r: F(c), ∂F(c) and the Hessian enclosure over the box in ball
    arithmetic; the remainder R = ½ Σ |H_ab| r_a r_b (+ the split-off slack); Φ at the
    2^d vertices of the affine part bounded by arb LDLᵀ (λmax) or ball sums, plus
    ‖R‖₂ (= λmax of the non-negative symmetric R, or √λmax(RᵀR)). Boxes dropped during
    the search had a float bound below the best value by the relative `DROP_MARGIN`.

    Parameters
    ----------
    t
        The target (M, g, ∂g/∂q or one entry).
    p
        The plant's parameter vector.
    kind
        The convex function Φ (``lam_max``, ``neg_lam_min``, ``spec_norm``, ``norm2``,
        ``max_abs``).
    n
        Number of coordinates (the matrices are n × n).
    res
        The branch and bound's result (its final boxes).
    slack
        Unused (the entrywise slack is already in the remainder); kept for the call site.
    mags
        The largest magnitude of each coordinate's domain (`covering_radius`).

    Returns
    -------
    tuple of (float, str) or None
        The bound and a description of the arithmetic; None when there are too many
        boxes or a ball is not finite (the caller then inflates the float bound).
    """
    if res.final is None:
        return None
    from flint import arb

    from ctrlcheck.verify._intervals import arb_description

    C, R, _, _ = res.final
    if len(C) > ARB_MAX_BOXES:
        return None
    progs = interval_programs(t)
    pv = {s: arb(float(v)) for s, v in zip(t.psyms, p, strict=True)}
    best = -math.inf
    for c, r in zip(C, R, strict=True):
        top = _arb_box_upper(t, progs, pv, kind, n, c, r, mags)
        if top is None:
            return None
        best = max(best, top)
    # the slack of lb (float) was subtracted from the search value; Φ(F_true) <= bound + slack
    # is already in R (entrywise slack), so nothing more is added here
    return best, (arb_description() + "; search boxes in floats, the boxes left at the end "
                  f"({len(C)}) re-proved in arb, dropped boxes below the best value by a "
                  f"relative {DROP_MARGIN:g}")


def _arb_box_upper(t: Target, progs: tuple[Any, Any, Any], pv: dict[Any, Any], kind: str,
                   n: int, c: Array, r: Array, mags: Array) -> float | None:
    """Return a float upper bound of Φ(F) over the box c ± r, proved in arb (None if not finite)."""
    from flint import arb

    from ctrlcheck.verify._intervals import arb_interval, upper

    fprog, gprog, hprog = progs
    d = len(t.dims)
    m = len(t.exprs)
    r = covering_radius(r, mags)  # the boxes the proof covers overlap (no float gaps)
    env_c = dict(pv)
    env_c.update({s: arb(float(c[a])) for a, s in enumerate(t.qsyms)})
    F = fprog.arb(env_c)
    G = gprog.arb(env_c)
    env_b = dict(pv)
    env_b.update({s: arb(float(c[a])) + arb_interval(-float(r[a]), float(r[a]))
                  for a, s in enumerate(t.qsyms)})
    H = hprog.arb(env_b)
    # entrywise remainder magnitudes (floats, rounded up)
    Rm = []
    for i in range(m):
        acc = arb(0)
        for k, (a, b) in enumerate(t.pairs):
            w = arb(float(r[a])) * arb(float(r[b])) * (0.5 if a == b else 1.0)
            acc = acc + H[i * len(t.pairs) + k].abs_upper() * w
        Rm.append(upper(acc) + float(t.slack[i]) * (1 + 1e-12))
    if any(not math.isfinite(x) for x in Rm):
        return None
    top = -math.inf
    for v in vertices(d):
        aff = [F[i] + sum((G[i * d + a] * float(v[a] * r[a]) for a in range(d)), arb(0))
               for i in range(m)]
        if kind == "max_abs":
            val = max(upper(abs(aff[i])) + Rm[i] for i in range(m))
        else:
            mids = np.array([float(x.mid()) for x in aff])
            guess = float(phi(kind, mids[None, :], n)[0])
            ph = _arb_phi(kind, aff, n, guess)
            if ph is None:
                return None
            val = ph
        top = max(top, val)
    if kind != "max_abs":
        rn = _arb_remainder_norm(kind, Rm, n)
        if rn is None:
            return None
        if rn != 0.0:
            top = math.nextafter(top + rn, math.inf)
    return top


def _arb_remainder_norm(kind: str, Rm: list[float], n: int) -> float | None:
    """‖R‖ in the norm matching Φ, for the entrywise remainder magnitudes ``Rm``, in arb."""
    from flint import arb

    from ctrlcheck.verify._intervals import upper

    Rb = [arb(x) for x in Rm]
    if kind in ("lam_max", "neg_lam_min"):
        Rs = [[Rb[i * n + j] for j in range(n)] for i in range(n)]
        return _arb_lam_max(Rs, float(np.linalg.norm(np.reshape(Rm, (n, n)), 2)))
    if kind == "spec_norm":
        Rs = [[Rb[i * n + j] for j in range(n)] for i in range(n)]
        RtR = [[sum((Rs[k][i] * Rs[k][j] for k in range(n)), arb(0)) for j in range(n)]
               for i in range(n)]
        lam = _arb_lam_max(RtR, float(np.linalg.norm(np.reshape(Rm, (n, n)), 2)) ** 2)
        return None if lam is None else 0.0 if lam == 0.0 else \
            math.nextafter(math.sqrt(max(lam, 0.0)), math.inf) * (1 + 4e-16)
    # norm2
    return upper(sum((x * x for x in Rb), arb(0)).sqrt())
