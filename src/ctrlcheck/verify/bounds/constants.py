"""`certified_bounds` and `gravity_sup`: the constants of Pérez Méndez 2022, §2.6, per plant.

See the module docstring of `ctrlcheck.verify.bounds`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, Literal

import numpy as np

from ctrlcheck.errors import ModelError
from ctrlcheck.model import Plant
from ctrlcheck.verify.bounds.arb import arb_upper
from ctrlcheck.verify.bounds.kc1 import bound_kc1
from ctrlcheck.verify.bounds.results import (
    CONSTANTS,
    ROUNDED_FLOATS,
    ROUNDING,
    ConstantBound,
    ModelBounds,
    ProgressFn,
    unbounded_bound,
)
from ctrlcheck.verify.bounds.search import (
    box_scales,
    branch_and_bound,
    domain_magnitudes,
    domains,
    initial_boxes,
    relative_gap,
)
from ctrlcheck.verify.bounds.taylor import (
    Prepared,
    entry_target,
    phi,
    phi_remainder,
    prepared,
    taylor_model,
    vertices,
)

Array = np.ndarray


def domain_description(plant: Plant) -> dict[str, tuple[float, float] | str]:
    """How each coordinate is searched: its interval, or why it is unbounded.

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    dict
        Per coordinate: its ``(lo, hi)`` interval or why it is unbounded.
    """
    if plant.chain is not None:
        from ctrlcheck.verify.chain_bounds import chain_domains

        return dict(zip(plant.coordinates, chain_domains(plant), strict=True))
    prep = prepared(plant)
    out: dict[str, tuple[float, float] | str] = {}
    for c, dom in zip(plant.coordinates, domains(plant, prep), strict=True):
        if dom is None:
            out[c] = "unbounded (declare limits.position)"
        else:
            out[c] = (dom[0], dom[1])
    return out


# ==== the constants ======================================================================

_PHI: dict[str, tuple[str, str, Literal["sup", "inf"]]] = {
    "lambda_min_M": ("M", "neg_lam_min", "inf"),
    "lambda_max_M": ("M", "lam_max", "sup"),
    "beta": ("M", "max_abs", "sup"),
    "k_M": ("M", "lam_max", "sup"),
    "k_g": ("dg", "spec_norm", "sup"),
    "k_g_elementwise": ("dg", "max_abs", "sup"),
    "k_prime": ("g", "norm2", "sup"),
}


def certified_bounds(
    plant: Plant,
    *,
    gap: float = 1e-3,
    names: Sequence[str] | None = None,
    progress: ProgressFn | None = None,
    max_nodes: int = 400_000,
    time_limit: float | None = None,
) -> ModelBounds:
    """Certified model constants of Pérez Méndez 2022, §2.6 (see the module docstring).

    Parameters
    ----------
    plant
        An unconstrained mechanical plant (``serial_dh``, ``lagrangian`` without
        constraints, ``matrices``). The inertia includes reflected actuator
        inertia r² Jm, as in the closed loop.
    gap
        Requested relative gap between the search value and the guaranteed bound.
    names
        Constants to compute (default: all of `CONSTANTS`).
    progress
        Called as ``progress(name, lower, upper, fraction_done)`` while a constant
        is refined.
    max_nodes, time_limit
        Budget per constant; when it runs out the achieved gap is reported with
        ``converged = False`` (the bounds are still valid). The default budget is work
        (boxes) only, so the result does not depend on the machine's load; a time limit
        in seconds can only stop the run (`ctrlcheck.errors.WallClockLimit`, no result).

    Returns
    -------
    ModelBounds

    Raises
    ------
    ModelError
        For a constrained plant (its reduced M̄ has no closed form to bound).
    """
    if plant.constrained:
        raise ModelError(f"{plant.name}: certified bounds need an unconstrained model; "
                         "this one is reduced through holonomic constraints")
    if not gap > 0:
        raise ModelError(f"the requested gap must be > 0 (got {gap})")
    wanted = list(names) if names is not None else list(CONSTANTS)
    if plant.chain is not None:  # no symbolic model: searched values, honestly unbounded
        from ctrlcheck.verify.chain_bounds import chain_domains, searched_constants

        for name in wanted:
            if name not in CONSTANTS:
                raise ModelError(f"unknown constant {name!r}; known: {list(CONSTANTS)}")
        return ModelBounds(plant.name, gap, searched_constants(plant, wanted, CONSTANTS, gap=gap),
                           dict(zip(plant.coordinates, chain_domains(plant), strict=True)))
    prep = prepared(plant)
    doms = domains(plant, prep)
    out: dict[str, ConstantBound] = {}
    cache: dict[str, ConstantBound] = {}
    for name in wanted:
        if name not in CONSTANTS:
            raise ModelError(f"unknown constant {name!r}; known: {list(CONSTANTS)}")
        if name == "k_M" and "lambda_max_M" in cache:
            out[name] = _renamed(cache["lambda_max_M"], "k_M")
            continue
        if name == "lambda_max_M" and "k_M" in cache:
            out[name] = _renamed(cache["k_M"], "lambda_max_M")
            continue
        rep = _reporter(progress, name, gap)
        if name == "k_C1":
            b = bound_kc1(plant, prep, doms, gap=gap, max_nodes=max_nodes,
                           time_limit=time_limit, report=rep)
        else:
            b = _bound_phi(plant, prep, doms, name, gap=gap, max_nodes=max_nodes,
                           time_limit=time_limit, report=rep)
        cache[name] = b
        out[name] = b
    desc: dict[str, tuple[float, float] | str] = {}
    for c, dom in zip(plant.coordinates, doms, strict=True):
        desc[c] = "unbounded" if dom is None else (dom[0], dom[1])
    return ModelBounds(plant.name, gap, out, desc)


def gravity_sup(plant: Plant, *, gap: float = 1e-3, max_nodes: int = 100_000,
                time_limit: float | None = None) -> list[ConstantBound]:
    """sup_q |g_i(q)| for each coordinate i (the largest gravity torque on joint i).

    Same certified branch and bound as `certified_bounds` (a bound on each entry
    of the vector whose norm is k' of (2.33)). Names are ``g_max_<coordinate>``.

    Parameters
    ----------
    plant
        The plant.
    gap
        Requested relative gap between the search value and the guaranteed bound.
    max_nodes
        Budget of boxes per coordinate.
    time_limit
        Optional wall-clock limit (s): reaching it raises WallClockLimit, no result.

    Returns
    -------
    list of ConstantBound
        ``g_max_<coordinate>`` per coordinate.
    """
    if plant.constrained:
        raise ModelError(f"{plant.name}: certified bounds need an unconstrained model")
    if plant.chain is not None:
        return _chain_gravity_sup(plant)
    prep = prepared(plant)
    doms = domains(plant, prep)
    out = []
    for i, c in enumerate(plant.coordinates):
        out.append(_bound_phi(plant, prep, doms, "k_prime", gap=gap, max_nodes=max_nodes,
                              time_limit=time_limit, report=None, entry=i,
                              label=f"g_max_{c}"))
    return out


def _chain_gravity_sup(plant: Plant) -> list[ConstantBound]:
    """Return the searched sup |g_i| of a chain plant (no guaranteed bound; see `chain_bounds`)."""
    from ctrlcheck.verify.chain_bounds import SAMPLES, chain_domains

    doms = chain_domains(plant)
    lo, hi = np.array([d[0] for d in doms]), np.array([d[1] for d in doms])
    Q = lo + (hi - lo) * np.random.default_rng(0).uniform(size=(SAMPLES, plant.n))
    G = np.abs(np.array([plant.g(q) for q in Q]))
    out = []
    for i, c in enumerate(plant.coordinates):
        k = int(np.argmax(G[:, i]))
        out.append(ConstantBound(
            f"g_max_{c}", float(G[k, i]), math.inf, "sup", CONSTANTS["k_prime"], math.inf,
            False, SAMPLES, dict(zip(plant.coordinates, Q[k].tolist(), strict=True)),
            "no guaranteed bound (numeric Pinocchio model): searched value only"))
    return out


def _renamed(b: ConstantBound, name: str) -> ConstantBound:
    return ConstantBound(name, b.lower, b.upper, b.kind, CONSTANTS[name], b.gap, b.converged,
                         b.nodes, b.at, b.unbounded, b.arithmetic)


def _reporter(progress: ProgressFn | None, name: str, target: float
              ) -> Callable[[float, float], None] | None:
    if progress is None:
        return None
    first: list[float] = []

    def rep(lo: float, hi: float) -> None:
        g = relative_gap(lo, hi)
        if not first:
            first.append(max(g, target * 1.0001))
        g0 = first[0]
        if g <= target or not math.isfinite(g):
            frac = 1.0 if g <= target else 0.0
        else:
            frac = max(0.0, min(1.0, math.log(g0 / g) / math.log(g0 / target)))
        progress(name, lo, hi, frac)

    return rep


def _sample_search(values: Callable[[Array], Array], d: int, rng: np.random.Generator
                   ) -> tuple[float, Array]:
    pts = rng.uniform(-1.0, 1.0, size=(512, d))
    v = values(pts)
    i = int(np.argmax(v))
    return float(v[i]), pts[i]


def _bound_phi(plant: Plant, prep: Prepared, doms: list[Any], name: str, *, gap: float,
               max_nodes: int, time_limit: float | None,
               report: Callable[[float, float], None] | None, entry: int | None = None,
               label: str | None = None) -> ConstantBound:
    tname, kind, sense = _PHI[name]
    t = prep.target(tname)
    if entry is not None:  # one entry of the target: sup |F_entry| (kind max_abs)
        t = entry_target(prep, tname, entry)
        kind = "max_abs"
    n = prep.n
    p = plant.parameter_vector
    factor = float(n) if name in ("beta", "k_g_elementwise") else 1.0
    missing = [plant.coordinates[i] for i in t.dims if doms[i] is None]
    if missing:
        b = unbounded_bound(plant, name, sense, missing)
        # still report a search value over ±1 around 0 in the missing coordinates
        rng = np.random.default_rng(0)

        def vals(pts: Array) -> Array:
            c = np.array([[pt[k] if doms[i] is None else
                           0.5 * (doms[i][0] + doms[i][1]) for k, i in enumerate(t.dims)]
                          for pt in pts])
            tay = taylor_model(t, p, c, np.zeros_like(c))
            return phi(kind, tay.F, n)

        v, _ = _sample_search(vals, len(t.dims), rng)
        v *= factor
        if sense == "inf":
            return ConstantBound(name, -math.inf, -v, "inf", b.equation, math.inf, False, 512,
                                 {}, b.unbounded)
        return ConstantBound(name, v, math.inf, "sup", b.equation, math.inf, False, 512, {},
                             b.unbounded)
    sub = [doms[i] for i in t.dims]
    d = len(sub)
    verts = vertices(d)
    slack = float(t.slack.sum())  # >= Φ(F_true) − Φ(F) for every Φ used here
    shown = report
    if report is not None:  # report the constant itself, not the maximized function

        def shown_fn(lo: float, hi: float) -> None:
            assert report is not None
            lo, hi = lo * factor, hi * factor
            report(*((-hi, -lo) if sense == "inf" else (lo, hi)))

        shown = shown_fn

    def evaluate(c: Array, r: Array, tags: Array) -> tuple[Array, Array, Array]:
        tay = taylor_model(t, p, c, r)
        lb = phi(kind, tay.F, n) - slack
        if d == 0:
            return lb.copy(), lb, c
        aff = tay.F[:, None, :] + np.einsum("bmd,vd,bd->bvm", tay.J, verts, r)
        top = phi(kind, aff, n).max(axis=1)
        if kind == "max_abs":
            ub = (np.abs(aff) + tay.R[:, None, :]).max(axis=(1, 2))
        else:
            ub = top + phi_remainder(kind, tay.R, n)
        return np.maximum(ub, lb), lb, c

    c0, r0 = initial_boxes(sub, 4)
    res = branch_and_bound(evaluate, c0, r0, np.zeros(len(c0), dtype=int), box_scales(sub),
                            gap=gap, max_nodes=max_nodes, time_limit=time_limit, report=shown)
    at = {plant.coordinates[i]: float(res.at[k]) for k, i in enumerate(t.dims)}
    rig = arb_upper(t, p, kind, n, res, slack, domain_magnitudes(sub))
    if rig is not None:
        top, arithmetic = rig
        hi = max(top, res.lower) * factor
        lo = res.lower * factor
    else:
        lo, hi = res.lower * factor, res.upper * factor
        hi = hi + ROUNDING * abs(hi)
        arithmetic = ROUNDED_FLOATS
    if sense == "inf":
        lo, hi = -hi, -lo
    eq = CONSTANTS[name] if label is None else f"sup_q |g_i(q)| ({label})"
    return ConstantBound(label or name, lo, hi, sense, eq, relative_gap(lo, hi), res.converged,
                         res.nodes, at, arithmetic=arithmetic)

