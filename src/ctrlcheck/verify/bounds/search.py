"""Best-first branch and bound over boxes, and the search domain of each coordinate."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from itertools import product

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.model import Plant
from ctrlcheck.spec.expr import as_expr
from ctrlcheck.verify.bounds.results import DROP_MARGIN
from ctrlcheck.verify.bounds.taylor import TWO_PI, Prepared
from ctrlcheck.verify.rounded import up
from ctrlcheck.verify.wallclock import WallClock

Array = NDArray[np.float64]


# ==== branch and bound ====================================================================

@dataclass
class SearchResult:
    """Outcome of `branch_and_bound`: best value found, guaranteed bound, final boxes."""

    lower: float  # best value found (of the maximized function)
    upper: float  # guaranteed
    nodes: int
    converged: bool
    at: Array
    at_extra: Array | None = None
    #: the boxes left at the end (centres, half-widths, tags, float upper bounds)
    final: tuple[Array, Array, Array, Array] | None = None


def relative_gap(lo: float, hi: float) -> float:
    """Return (hi − lo) / max(|lo|, |hi|) (0 when equal).

    Parameters
    ----------
    lo
        Lower end.
    hi
        Upper end.

    Returns
    -------
    float
        (hi − lo) / max(|lo|, |hi|); 0 when equal, inf when both are 0 but differ.
    """
    if hi == lo:
        return 0.0
    scale = max(abs(lo), abs(hi))
    return (hi - lo) / scale if scale > 0 else math.inf


def _split_top(C: Array, R: Array, T: Array, U: Array,
               scales: Array) -> tuple[NDArray[np.intp], Array, Array, Array]:
    """Halve the boxes of largest upper bound along their widest scaled side.

    Returns the indices of the boxes split and the centres, half-widths and tags of
    their two halves each.
    """
    k = min(len(U), max(32, len(U) // 16))
    idx = np.argpartition(-U, k - 1)[:k] if k < len(U) else np.arange(len(U))
    sc, sr, st = C[idx], R[idx], T[idx]
    dim = np.argmax(sr * scales[None, :], axis=1)
    rows = np.arange(k)
    half = sr[rows, dim] / 2
    r_new = sr.copy()
    r_new[rows, dim] = half
    c1, c2 = sc.copy(), sc.copy()
    c1[rows, dim] -= half
    c2[rows, dim] += half
    return (idx, np.concatenate([c1, c2]), np.concatenate([r_new, r_new]),
            np.concatenate([st, st]))


def branch_and_bound(
    evaluate: Callable[[Array, Array, Array], tuple[Array, Array, Array]],
    centers: Array,
    halfwidths: Array,
    tags: Array,
    scales: Array,
    *,
    gap: float,
    max_nodes: int,
    time_limit: float | None,
    report: Callable[[float, float], None] | None,
) -> SearchResult:
    """Maximize over a union of boxes; ``evaluate(c, r, tags) -> (ub, lb, lb_point)``.

    Best-first: the boxes with the largest upper bound are split in half along
    their widest (scaled) side until the gap is reached or the budget is spent.
    Boxes whose upper bound is below the best value found are dropped.

    Parameters
    ----------
    evaluate
        ``evaluate(c, r, tags) -> (upper, lower, lower_point)`` on a batch of boxes.
    centers
        Centres of the initial boxes, (B, d).
    halfwidths
        Their half-widths, (B, d).
    tags
        An integer per box passed back to ``evaluate`` (e.g. a sphere face).
    scales
        Weights making the widths of the coordinates comparable.
    gap, max_nodes
        Requested relative gap between the search value and the guaranteed bound, and
        the budget (boxes evaluated).
    time_limit
        Optional wall-clock limit (s): reaching it raises `ctrlcheck.errors.WallClockLimit`
        (no bound); it never shortens the search, which depends on ``max_nodes`` only.
    report
        Called as ``report(lower, upper)`` while refining, or None.

    Returns
    -------
    SearchResult
        The best value found, the guaranteed bound and the boxes left.
    """
    clock = WallClock(time_limit, what=f"time_limit = {time_limit} s of a model constant")
    ub, lb, pts = evaluate(centers, halfwidths, tags)
    nodes = len(ub)
    best = int(np.argmax(lb))
    best_lb, best_pt = float(lb[best]), pts[best].copy()
    C, R, T, U = centers, halfwidths, tags, ub
    converged = False
    while True:
        # a box is dropped only when its float bound is below the best value by a relative
        # DROP_MARGIN, far beyond the rounding of these float evaluations (~1e-14), so the
        # boxes left at the end carry the guaranteed end (re-proved in arb, `arb_upper`)
        keep = U >= best_lb - DROP_MARGIN * abs(best_lb) - 1e-300
        C, R, T, U = C[keep], R[keep], T[keep], U[keep]
        top = float(U.max()) if len(U) else best_lb
        top = max(top, best_lb)
        if report is not None:
            report(best_lb, top)
        if top - best_lb <= gap * max(abs(top), abs(best_lb)):
            converged = True
            break
        if nodes >= max_nodes:
            break
        clock.check(f"{nodes} boxes")
        idx, cc, rr, tt = _split_top(C, R, T, U, scales)
        nub, nlb, npts = evaluate(cc, rr, tt)
        nodes += len(nub)
        j = int(np.argmax(nlb))
        if nlb[j] > best_lb:
            best_lb, best_pt = float(nlb[j]), npts[j].copy()
        mask = np.ones(len(U), dtype=bool)
        mask[idx] = False
        C = np.concatenate([C[mask], cc])
        R = np.concatenate([R[mask], rr])
        T = np.concatenate([T[mask], tt])
        U = np.concatenate([U[mask], nub])
    return SearchResult(best_lb, top, nodes, converged, best_pt, None, (C, R, T, U))


# ==== domains =============================================================================

def _periodic_in(e: sp.Expr, s: sp.Symbol) -> bool:
    """Return True when ``e`` is 2π-periodic in ``s`` (s only in sin/cos(k s + ...))."""
    if s not in e.free_symbols:
        return True
    if isinstance(e, sp.sin | sp.cos):
        arg = e.args[0]
        k = sp.diff(arg, s)
        return bool(k.is_Integer) and s not in (arg - k * s).free_symbols
    if isinstance(e, sp.Symbol):
        return False
    return all(_periodic_in(a, s) for a in e.args)


def domains(plant: Plant, prep: Prepared) -> list[tuple[float, float, bool] | None]:
    """Per coordinate: (lo, hi, periodic) or None when it has no bounded domain.

    Parameters
    ----------
    plant
        The plant.
    prep
        The symbolic pieces of the model (`ctrlcheck.verify.bounds.taylor.prepared`).

    Returns
    -------
    list
        ``(lo, hi, periodic)`` per coordinate, or None when it has no bounded domain.
    """
    sym = plant.symbolic
    subs = dict(zip(sym.params, plant.parameter_vector, strict=True))
    mats = prep.matrices()
    every = [e for m in mats.values() for e in m]
    out: list[tuple[float, float, bool] | None] = []
    for i, s in enumerate(prep.q):
        typ = sym.joint_types[i] if i < len(sym.joint_types) else "revolute"
        lim = sym.position_limits[i] if i < len(sym.position_limits) else None
        periodic = typ == "revolute" and all(_periodic_in(e, s) for e in every)
        if periodic and lim is not None:  # a revolute joint's declared range is searched
            lo, hi = (float(as_expr(b).subs(subs)) for b in lim)
            if hi - lo < 2 * math.pi:
                out.append((lo, hi, False))
                continue
        if periodic:
            out.append((-math.pi, math.pi, True))
        elif lim is not None:
            lo, hi = (float(as_expr(b).subs(subs)) for b in lim)
            out.append((lo, hi, False))
        else:
            out.append(None)
    return out


def initial_boxes(doms: list[tuple[float, float, bool]], splits: int) -> tuple[Array, Array]:
    """Return centres and half-widths of ``splits`` boxes per coordinate (a grid).

    Parameters
    ----------
    doms
        The search domain of each coordinate (`domains`).
    splits
        Boxes per coordinate.

    Returns
    -------
    tuple of numpy.ndarray
        Centres and half-widths, one row per box.
    """
    d = len(doms)
    if d == 0:
        return np.zeros((1, 0)), np.zeros((1, 0))
    per = []
    for lo, hi, _ in doms:
        w = (hi - lo) / splits
        per.append([(lo + (k + 0.5) * w, w / 2) for k in range(splits)])
    cs, rs = [], []
    for combo in product(*per):
        cs.append([c for c, _ in combo])
        rs.append([r for _, r in combo])
    return np.array(cs, dtype=float), np.array(rs, dtype=float)


def covering_radius(r: Array, mag: Array) -> Array:
    """Half-widths widened so that the float boxes of a partition cover its domain.

    The boxes of the branch and bound are exact halvings (r/2 is exact) of boxes whose
    centres are computed in floats: each split c ± r/2 rounds once, by at most half an
    ulp of the domain's largest magnitude M (every centre lies in the domain), the first
    grid lo + (k + ½) w a few times more, and the float ends of a periodic domain (±π as
    a float) miss the period by less than an ulp. A box of half-width r has been halved
    at most log2(M / r) + 1 times, so widening it by (log2(M / r) + 12) ulp(M) makes the
    boxes overlap and cover the whole domain.

    Parameters
    ----------
    r
        Half-widths of boxes, (B, d).
    mag
        The largest magnitude of each coordinate's domain, (d,).

    Returns
    -------
    numpy.ndarray
        The widened half-widths, rounded up.
    """
    r = np.asarray(r, dtype=float)
    mag = np.broadcast_to(np.maximum(np.asarray(mag, dtype=float), 1.0), r.shape)
    with np.errstate(divide="ignore"):
        halvings = np.ceil(np.log2(mag / np.maximum(r, 1e-300))) + 12.0
    return up(r + up(np.maximum(halvings, 12.0) * np.spacing(mag)))


def domain_magnitudes(doms: list[tuple[float, float, bool]]) -> Array:
    """Return the largest magnitude of each domain (for `covering_radius`).

    Parameters
    ----------
    doms
        ``(lo, hi, periodic)`` per coordinate.

    Returns
    -------
    numpy.ndarray
        max(|lo|, |hi|) per coordinate.
    """
    return np.array([max(abs(lo), abs(hi)) for lo, hi, _ in doms], dtype=float)


def box_scales(doms: list[tuple[float, float, bool]]) -> Array:
    """Weights making widths comparable: radians for periodic, range → 2π for ranged.

    Parameters
    ----------
    doms
        The search domain of each coordinate (`domains`).

    Returns
    -------
    numpy.ndarray
        Per coordinate: 1 for a periodic one, 2π / range for a ranged one.
    """
    return np.array([1.0 if per else TWO_PI / max(hi - lo, 1e-300) for lo, hi, per in doms])

