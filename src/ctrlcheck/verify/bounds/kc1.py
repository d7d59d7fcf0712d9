"""k_C1 of Pérez Méndez 2022, eq. (2.24) by branch and bound over q and the unit sphere of z.

See the module docstring of `ctrlcheck.verify.bounds` (cube-face cells of the sphere).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from itertools import product
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.model import Plant
from ctrlcheck.verify.bounds.kc1_proof import rounded_kc1_upper
from ctrlcheck.verify.bounds.results import (
    CONSTANTS,
    ROUNDED_FLOATS,
    ROUNDING,
    ConstantBound,
    unbounded_bound,
)
from ctrlcheck.verify.bounds.search import (
    SearchResult,
    box_scales,
    branch_and_bound,
    domain_magnitudes,
    initial_boxes,
    relative_gap,
)
from ctrlcheck.verify.bounds.taylor import INF, Prepared, taylor_model, vertices

Array = NDArray[np.float64]


def _face_frames(n: int) -> list[tuple[int, list[int]]]:
    return [(a, [b for b in range(n) if b != a]) for a in range(n)]


def _cell_directions(tc: Array, tr: Array, face: Array, faces: list[tuple[int, list[int]]],
                     tcorners: Array, n: int) -> tuple[Array, Array]:
    """Return the unit corner directions (B, K, n) and 1/(ĉ·d) factors (B, K) of z-cells."""
    B = len(tc)
    K = len(tcorners)
    U = np.zeros((B, K, n))
    Uc = np.zeros((B, n))
    for f, (a, others) in enumerate(faces):
        sel = face == f
        if not np.any(sel):
            continue
        U[sel, :, a] = 1.0
        Uc[sel, a] = 1.0
        for k, b in enumerate(others):
            U[sel, :, b] = tc[sel, None, k] + tcorners[None, :, k] * tr[sel, None, k]
            Uc[sel, b] = tc[sel, k]
    Z = U / np.linalg.norm(U, axis=-1, keepdims=True)
    dvec = Uc / np.linalg.norm(Uc, axis=-1, keepdims=True)
    cosang = np.einsum("bkn,bn->bk", Z, dvec)
    return Z, 1.0 / cosang


def _initial_cells(cq0: Array, rq0: Array, nfaces: int, dt: int
                   ) -> tuple[list[list[float]], list[list[float]], list[int]]:
    """Return the first boxes of (q, z-cell): every q box times 2^dt cells on every cube face."""
    tsplit = 2
    tb = [(-1 + (k + 0.5) * (2 / tsplit), 1 / tsplit) for k in range(tsplit)]
    cells = list(product(tb, repeat=dt))
    C: list[list[float]] = []
    R: list[list[float]] = []
    T: list[int] = []
    for f in range(nfaces):
        for cell in cells:
            for i in range(len(cq0)):
                C.append(list(cq0[i]) + [x for x, _ in cell])
                R.append(list(rq0[i]) + [w for _, w in cell])
                T.append(f)
    return C, R, T


def _remainder_norm(Rt: Array, Z: Array) -> Array:
    """‖Σ_k |z_k| R_k‖₂ per box and direction cell (+inf where the remainder is not finite)."""
    Rz = np.einsum("bijk,bck->bcij", Rt, np.abs(Z))
    ok = np.all(np.isfinite(Rz), axis=(-2, -1))
    rem = np.full(Rz.shape[:2], INF)
    if np.any(ok):
        rem[ok] = np.linalg.norm(Rz[ok], ord=2, axis=(-2, -1))
    return rem


def bound_kc1(plant: Plant, prep: Prepared, doms: list[Any], *, gap: float, max_nodes: int,
               time_limit: float | None, report: Callable[[float, float], None] | None
               ) -> ConstantBound:
    """k_C1 (2.24) = sup over q and unit z of ‖Σ_k z_k A_k(q)‖₂, A_k(q)_ij = c_ijk(q).

    Parameters
    ----------
    plant
        The plant.
    prep
        The symbolic pieces of the model (`prepared`).
    doms
        The search domain of each coordinate (`domains`).
    gap
        Requested relative gap between the search value and the guaranteed bound.
    max_nodes
        Budget of boxes.
    time_limit
        Optional wall-clock limit (s): reaching it raises WallClockLimit, no result.
    report
        Called as ``report(lower, upper)`` while refining, or None.

    Returns
    -------
    ConstantBound
        ``k_C1`` with its search value, guaranteed bound and where it was found.
    """
    t = prep.target("Gamma")
    n = prep.n
    p = plant.parameter_vector
    missing = [plant.coordinates[i] for i in t.dims if doms[i] is None]
    if missing:
        return unbounded_bound(plant, "k_C1", "sup", missing)
    sub = [doms[i] for i in t.dims]
    dq = len(sub)
    dt = n - 1
    faces = _face_frames(n)
    qverts = vertices(dq)
    slack = float(t.slack.sum())
    tcorners = vertices(dt)  # (K, dt)

    def evaluate(c: Array, r: Array, tags: Array) -> tuple[Array, Array, Array]:
        cq, rq = c[:, :dq], r[:, :dq]
        tc, tr = c[:, dq:], r[:, dq:]
        B = len(c)
        tay = taylor_model(t, p, cq, rq)
        G = tay.F.reshape(B, n, n, n)  # [i, j, k]
        Z, sec = _cell_directions(tc, tr, tags, faces, tcorners, n)
        A = np.einsum("bijk,bck->bcij", G, Z)  # (B, K, n, n)
        lbv = np.abs(np.linalg.eigvalsh(A)).max(axis=-1) - slack  # (B, K)
        best = np.argmax(lbv, axis=1)
        lb = lbv[np.arange(B), best]
        if dq:
            Jt = tay.J.reshape(B, n, n, n, dq)
            AJ = np.einsum("bijkd,bck->bcijd", Jt, Z)
            aff = A[:, :, None] + np.einsum("bcijd,vd,bd->bcvij", AJ, qverts, rq)
            top = np.abs(np.linalg.eigvalsh(aff)).max(axis=-1).max(axis=-1)  # (B, K)
        else:
            top = lbv
        rem = _remainder_norm(tay.R.reshape(B, n, n, n), Z)
        ub = ((top + rem) * sec).max(axis=1)
        pts = np.concatenate([cq, Z[np.arange(B), best]], axis=1)
        return np.maximum(ub, lb), lb, pts

    cq0, rq0 = initial_boxes(sub, 4)
    C, R, T = _initial_cells(cq0, rq0, len(faces), dt)
    scales = np.concatenate([box_scales(sub), np.full(dt, math.pi / 4)])
    res = branch_and_bound(evaluate, np.array(C, dtype=float).reshape(len(C), dq + dt),
                            np.array(R, dtype=float).reshape(len(R), dq + dt),
                            np.array(T, dtype=int), scales, gap=gap, max_nodes=max_nodes,
                            time_limit=time_limit, report=report)
    at = {plant.coordinates[i]: float(res.at[k]) for k, i in enumerate(t.dims)}
    at.update({f"z{k + 1}": float(res.at[dq + k]) for k in range(n)})
    return _proved(res, rounded_kc1_upper(t, p, n, dq, faces, res, domain_magnitudes(sub)), at)


def _proved(res: SearchResult, rig: tuple[float, str] | None, at: dict[str, float]
            ) -> ConstantBound:
    """k_C1 with the re-proved guaranteed end, or the float one inflated (said so)."""
    if rig is not None:
        hi, arithmetic = max(rig[0], res.lower), rig[1]
    else:
        hi, arithmetic = res.upper + ROUNDING * abs(res.upper), ROUNDED_FLOATS
    return ConstantBound("k_C1", res.lower, hi, "sup", CONSTANTS["k_C1"],
                         relative_gap(res.lower, hi), res.converged, res.nodes, at,
                         arithmetic=arithmetic)

