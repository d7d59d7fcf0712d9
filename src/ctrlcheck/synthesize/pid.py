"""Diagonal PD / PID gains that satisfy the corrected tuning conditions of Pérez Méndez 2022, §3.4.

The gains maximize the smallest normalized margin of the conditions
(`ctrlcheck.verify.pid_conditions` states and checks them; the closed forms are
repeated here for diagonal gains, vectorized, and the CLI re-checks every
design with the verifier), subject to the effort limits for the spec's step:

* ``kp``: 1 − k_g / min kp_i (k_g = 0 with gravity compensation);
* ``kv``: 1 − [max ki_i/(min kp_i − k_g) · λ²max{M}/λmin{M}] / min kv_i,
  Pérez Méndez 2022, eq. (4.3) corrected (PID only);
* ``task``: max over α of 1 − V(x0)/c*(α), the step inside a certified level set
  (c* = ½ η_α² γ(α), see `pid_conditions`; PID only).

Margins are <= 1, so the smallest one is bounded and its maximum meaningful.
They leave viscous friction out (b := 0: a design should not lean on an
uncertain friction coefficient, and with b > 0 the margins would favour
Kv → 0 and with it Ki → 0); the verifier counts b, so its margins are larger.
The effort constraint uses the peak-torque estimate
``|kp_i q̃_i(0)| + kv_i |q̇_i(0)| + max_q |g_i(q)|``: exact at t = 0 for a step
from rest (the integral term starts at 0) plus the largest gravity torque the
joint can meet; for a well-damped joint the proportional torque at t = 0 is the
peak (critically damped: the later extremum is e⁻² of it). It is not a bound over
the whole trajectory; the simulated peak is the check for that. A headroom
(default 10 %) is kept below each limit.

Without a rule, the structure of Pérez Méndez 2022, Tabla 4.2 is used: ``kv = c*kp,
ki = 0.02*kv`` with one coefficient c for all joints (``kv = c*kp`` for a PD):
with every gain free the problem degenerates (the margins approach 1 as Ki → 0
and Kv → ∞). A rule such as ``'kv=c*kp, ki=0.02*kv'`` is parsed by
`ctrlcheck.spec.expr.parse_expr` (never eval): the left sides are kp, kv or ki;
the right sides may use kp, kv, ki, tau_max (the joint's effort limit), e0
(|q̃_i(0)|) and any other name, which becomes a coefficient shared by all joints
and is optimized in [1e-3, 1e2]. Gains the rule does not define are optimized
per joint. For a PID the rule must define ki in terms of the other gains, and
through kv if kv is free: otherwise the margins grow as ki → 0 (or kv → ∞) and
the optimum tunes the integral action away.

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), §3.4.4 and Tabla 4.2.
.. [2] R. Kelly, V. Santibáñez, A. Loría, "Control of Robot Manipulators in Joint
   Space", Springer, 2005, ch. 13.
"""

from __future__ import annotations

import ast
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np
import sympy as sp
from numpy.typing import NDArray
from scipy.optimize import differential_evolution, minimize

from ctrlcheck.errors import ExprError, SynthesisError
from ctrlcheck.spec.expr import CONSTANTS, FUNCTIONS, parse_expr
from ctrlcheck.synthesize.pid_formulas import (
    alpha_lower,
    alpha_upper_region,
    eta_alpha,
    kv_lower_bound,
    level_bound,
    level_gamma,
)

Array = NDArray[np.float64]

GAIN_NAMES = ("kp", "kv", "ki")
RULE_NAMES = ("kp", "kv", "ki", "tau_max", "e0")
#: The coefficient ratios kv_i / kp_i of Pérez Méndez 2022, Tabla 4.2 (base, shoulder, elbow).
TABLE_4_2_KV = (0.76, 0.4, 0.31)
TABLE_4_2_KI = 0.02
COEFF_RANGE = (1e-3, 1e2)
_ALPHA_POINTS = 64


@dataclass(frozen=True)
class PIDProblem:
    """Everything the margins need, as numbers (built by the CLI from the plant).

    Attributes
    ----------
    kind
        ``pd`` or ``pid``.
    gravity_compensation
        Whether τ adds g(q) (then k_g := 0).
    lambda_min_M, lambda_max_M, k_C1, k_g
        Model constants on their unfavourable side (guaranteed bounds).
    b
        Viscous friction per joint (adds to kv).
    g_max
        Guaranteed sup_q |g_i(q)| per joint.
    q0, qd0, q_d
        The step: start position and velocity, constant target.
    M0
        Inertia at q0 (with actuator inertia).
    g_qd
        g(q_d) (for ξ* = Ki⁻¹ g(q_d) without gravity compensation).
    u_bracket
        U(q0) − U(q_d) + q̃0ᵀ g(q_d) (V's potential part at x0), or an upper bound.
    tau_max
        Effort limit per joint (inf where none is declared).
    headroom
        Fraction of each limit kept free.
    """

    kind: Literal["pd", "pid"]
    gravity_compensation: bool
    lambda_min_M: float
    lambda_max_M: float
    k_C1: float
    k_g: float
    b: Array
    g_max: Array
    q0: Array
    qd0: Array
    q_d: Array
    M0: Array
    g_qd: Array
    u_bracket: float
    tau_max: Array
    headroom: float = 0.1

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.q0)

    @property
    def e0(self) -> Array:
        """|q̃_i(0)|."""
        return np.abs(self.q_d - self.q0)

    @property
    def kg(self) -> float:
        """k_g as the conditions use it (0 with gravity compensation)."""
        return 0.0 if self.gravity_compensation else self.k_g


@dataclass(frozen=True)
class PIDDesign:
    """Tuned (or evaluated) diagonal gains with their margins."""

    kp: Array
    kv: Array
    ki: Array | None
    margins: dict[str, float]
    torque_estimate: Array
    torque_margins: Array
    alpha: float | None
    rule: str
    coefficients: dict[str, float] = field(default_factory=dict)

    @property
    def smallest_margin(self) -> float:
        """Min of the condition margins (the objective)."""
        return min(self.margins.values()) if self.margins else math.nan

    @property
    def feasible(self) -> bool:
        """Every condition margin > 0 and every torque estimate within its limit."""
        return self.smallest_margin > 0 and bool(np.all(self.torque_margins >= 0))


# ==== rules ==============================================================================

@dataclass(frozen=True)
class GainRule:
    """Parsed ``--rule``: assignments in evaluation order and the free coefficients."""

    text: str
    assignments: tuple[tuple[str, sp.Expr], ...]
    coefficients: tuple[str, ...]
    fns: tuple[Callable[..., Any], ...] = field(repr=False, default=())

    @property
    def defined(self) -> set[str]:
        """Gains the rule defines."""
        return {k for k, _ in self.assignments}


def default_rule(kind: str) -> str:
    """Pérez Méndez 2022, Tabla 4.2's structure: kv = c*kp, ki = 0.02*kv (kv = c*kp for a PD).

    Parameters
    ----------
    kind
        ``pd`` or ``pid``.

    Returns
    -------
    str
        The rule text.
    """
    return "kv=c*kp" if kind == "pd" else f"kv=c*kp, ki={TABLE_4_2_KI}*kv"


def parse_rule(text: str, *, kind: str) -> GainRule:
    """Parse ``'kv=c*kp, ki=0.02*kv'`` (right sides through `parse_expr`, never eval).

    Parameters
    ----------
    text
        The rule, e.g. ``'kv=c*kp, ki=0.02*kv'``.
    kind
        ``pd`` or ``pid``.

    Returns
    -------
    GainRule
        The assignments in evaluation order and the free coefficients.

    Raises
    ------
    SynthesisError
        Malformed assignment, unknown left side, a gain a PD does not have, a cycle.
    """
    parts = [p.strip() for p in text.split(",") if p.strip()]
    if not parts:
        raise SynthesisError("--rule: expected assignments such as 'kv=0.4*kp, ki=0.02*kv'")
    raw: dict[str, str] = {}
    for p in parts:
        if "=" not in p:
            raise SynthesisError(f"--rule: expected NAME=EXPRESSION, found {p!r}")
        lhs, rhs = (x.strip() for x in p.split("=", 1))
        if lhs not in GAIN_NAMES:
            raise SynthesisError(f"--rule: the left side must be one of kp, kv, ki; found {lhs!r}")
        if lhs == "ki" and kind == "pd":
            raise SynthesisError("--rule: a pd controller has no ki")
        if lhs in raw:
            raise SynthesisError(f"--rule: {lhs} is assigned twice")
        raw[lhs] = rhs
    syms = {nm: sp.Symbol(nm, positive=True) for nm in RULE_NAMES}
    coeffs: list[str] = []
    exprs: dict[str, sp.Expr] = {}
    for lhs, rhs in raw.items():
        names = dict(syms)
        for ident in _identifiers(rhs):
            if ident in names or ident in FUNCTIONS or ident in CONSTANTS:
                continue
            if ident.startswith("_"):
                continue  # parse_expr rejects it with its own message
            names[ident] = sp.Symbol(ident, positive=True)
            if ident not in coeffs:
                coeffs.append(ident)
        try:
            e = parse_expr(rhs, names)
        except ExprError as exc:
            raise SynthesisError(f"--rule: cannot read {lhs}={rhs!r}: {exc}") from None
        if kind == "pd" and syms["ki"] in e.free_symbols:
            raise SynthesisError("--rule: a pd controller has no ki")
        exprs[lhs] = e
    order: list[str] = []
    pending = dict(exprs)
    while pending:
        ready = [k for k, e in pending.items()
                 if not any(syms[d] in e.free_symbols for d in pending if d != k)]
        if not ready or any(syms[k] in pending[k].free_symbols for k in ready):
            raise SynthesisError(f"--rule: the assignments {sorted(pending)} depend on each other "
                                 "in a cycle")
        for k in ready:
            order.append(k)
            del pending[k]
    args = [syms[nm] for nm in RULE_NAMES] + [sp.Symbol(c, positive=True) for c in coeffs]
    fns = tuple(sp.lambdify(args, exprs[k], modules="numpy") for k in order)
    return GainRule(text, tuple((k, exprs[k]) for k in order), tuple(coeffs), fns)


def _identifiers(text: str) -> list[str]:
    """Names used in an expression (ast parsing only; nothing is evaluated)."""
    body = text.strip()
    if body.endswith("deg"):
        body = body[:-3]
    try:
        tree = ast.parse(body, mode="eval")
    except SyntaxError as exc:
        raise SynthesisError(f"--rule: cannot parse {text!r}: {exc.msg}") from None
    return [n.id for n in ast.walk(tree) if isinstance(n, ast.Name)]


def _dependencies(rule: GainRule, gain: str) -> set[str]:
    """Gains and names that ``gain`` depends on through the rule (transitively)."""
    exprs = dict(rule.assignments)
    out: set[str] = set()
    todo = [gain]
    while todo:
        g = todo.pop()
        if g not in exprs:
            continue
        for s in exprs[g].free_symbols:
            name = str(s)
            if name not in out:
                out.add(name)
                todo.append(name)
    return out


def apply_rule(rule: GainRule, p: PIDProblem, free: Mapping[str, Array],
               coeffs: Mapping[str, float]) -> dict[str, Array]:
    """Gains per joint from the free gains and the coefficients.

    Parameters
    ----------
    rule
        The parsed rule.
    p
        The problem (model constants, step, effort limits).
    free
        The free gains per joint.
    coeffs
        The rule's coefficients.

    Returns
    -------
    dict
        ``kp``, ``kv`` (and ``ki``) per joint.
    """
    g: dict[str, Array] = {k: np.asarray(v, float) for k, v in free.items()}
    for (k, _), fn in zip(rule.assignments, rule.fns, strict=True):
        vals = [g.get("kp", np.full(p.n, np.nan)), g.get("kv", np.full(p.n, np.nan)),
                g.get("ki", np.full(p.n, np.nan)), p.tau_max, p.e0]
        vals += [np.asarray(coeffs[c], dtype=float) for c in rule.coefficients]
        g[k] = np.broadcast_to(np.asarray(fn(*vals), dtype=float), (p.n,)).copy()
    return g


# ==== margins ============================================================================

def _torque(p: PIDProblem, kp: Array, kv: Array) -> tuple[Array, Array]:
    est = kp * p.e0 + kv * np.abs(p.qd0) + p.g_max
    cap = (1.0 - p.headroom) * p.tau_max
    with np.errstate(divide="ignore", invalid="ignore"):
        m = np.where(np.isfinite(p.tau_max), 1.0 - est / cap, 1.0)
    return est, m


def margins(p: PIDProblem, kp: Array, kv: Array, ki: Array | None
            ) -> tuple[dict[str, float], float | None]:
    """Return the normalized margins and the α of the task margin.

    Each margin is <= 1, and > 0 when its condition holds.

    Parameters
    ----------
    p
        The problem (model constants, step, effort limits).
    kp
        Proportional gains per joint.
    kv
        Derivative gains per joint.
    ki
        Integral gains per joint (None for a PD).

    Returns
    -------
    tuple
        The margins by name, and the α of the task margin (None for a PD).
    """
    kg = p.kg
    lkp = float(kp.min())
    out = {"kp": 1.0 - kg / lkp if lkp > 0 else -math.inf}
    if p.kind == "pd" or ki is None:
        return out, None
    kvp = kv + p.b
    lkv = float(kvp.min())
    lki = float(ki.max())
    den = lkp - kg
    if den <= 0 or lkv <= 0:
        out["kv"] = -math.inf
        out["task"] = -math.inf
        return out, None
    out["kv"] = 1.0 - kv_lower_bound(lkp, lki, kg, p.lambda_min_M, p.lambda_max_M) / lkv
    lo, hi = alpha_lower(lkp, lki, kg), alpha_upper_region(lkv, p.lambda_max_M)
    if not hi > lo:
        out["task"] = -(lo / hi - 1.0)
        return out, None
    a = np.exp(np.linspace(math.log(lo), math.log(hi), _ALPHA_POINTS + 2)[1:-1])
    v0 = _v0_affine(p, kp, kvp, ki, a)
    eta = eta_alpha(lkv, a, p.lambda_max_M, p.k_C1)
    gam = level_gamma(a, lkv, p.lambda_max_M,
                      (kp[None, :] - ki[None, :] / a[:, None]).min(axis=1), kg)
    cstar = level_bound(eta, gam)
    with np.errstate(invalid="ignore", over="ignore"):
        score = np.where(np.isinf(cstar), 1.0, 1.0 - v0 / np.where(cstar > 0, cstar, np.nan))
    score = np.where(np.isnan(score), -math.inf, score)
    j = int(np.argmax(score))
    out["task"] = float(score[j])
    return out, float(a[j])


def _v0_affine(p: PIDProblem, kp: Array, kvp: Array, ki: Array, a: Array) -> Array:
    """V(x0) of Pérez Méndez 2022, eq. (3.20) (corrected) for diagonal gains, per α in ``a``.

    V(x0) is affine in α (the Ki/α terms cancel): V0 = a1 α + a0, with ξ(0) = 0 and
    z0 = −ξ* = −Ki⁻¹ g(q_d) without gravity compensation (`pid_conditions`).
    """
    e = p.q_d - p.q0
    z0 = np.zeros(p.n) if p.gravity_compensation else -p.g_qd / ki
    a1 = 0.5 * np.sum(ki * z0**2) + 0.5 * np.sum(kvp * e**2) - e @ p.M0 @ p.qd0
    a0 = np.sum(z0 * ki * e) + 0.5 * p.qd0 @ p.M0 @ p.qd0 + 0.5 * np.sum(kp * e**2)
    if not p.gravity_compensation:
        a0 += p.u_bracket
    v0: Array = a1 * a + a0
    return v0


def evaluate_gains(p: PIDProblem, kp: Array, kv: Array, ki: Array | None, *,
                   rule: str = "", coefficients: Mapping[str, float] | None = None
                   ) -> PIDDesign:
    """Margins and torque estimate of given diagonal gains.

    Parameters
    ----------
    p
        The problem (model constants, step, effort limits).
    kp
        Proportional gains per joint.
    kv
        Derivative gains per joint.
    ki
        Integral gains per joint (None for a PD).
    rule
        The rule text (recorded).
    coefficients
        The rule's coefficients (recorded).

    Returns
    -------
    PIDDesign
        The gains with their margins and torque estimate.
    """
    kp, kv = np.asarray(kp, float), np.asarray(kv, float)
    ki = np.asarray(ki, float) if ki is not None else None
    m, alpha = margins(p, kp, kv, ki)
    est, tm = _torque(p, kp, kv)
    return PIDDesign(kp, kv, ki, m, est, tm, alpha, rule, dict(coefficients or {}))


def table_4_2_gains(p: PIDProblem) -> tuple[Array, Array, Array | None]:
    """Pérez Méndez 2022, Tabla 4.2's rule: kp_i = τ_max,i, kv_i = c_i kp_i, ki_i = 0.02 kv_i.

    c = (0.76, 0.4, 0.31) for three joints (base, shoulder, elbow); for other
    robots every joint gets the shoulder's 0.4. Needs every effort limit.

    Parameters
    ----------
    p
        The problem (model constants, step, effort limits).

    Returns
    -------
    tuple
        (kp, kv, ki); ki is None for a PD.
    """
    if not np.all(np.isfinite(p.tau_max)):
        raise SynthesisError("the Tabla 4.2 rule sets kp = the effort limit; some joint has "
                             "no effort limit")
    c = np.array(TABLE_4_2_KV) if p.n == 3 else np.full(p.n, 0.4)
    kp = p.tau_max.copy()
    kv = c * kp
    return kp, kv, (TABLE_4_2_KI * kv if p.kind == "pid" else None)


# ==== optimization =======================================================================

def tune_pid(p: PIDProblem, *, rule: str | None = None, seed: int = 0,
             maxiter: int = 80) -> PIDDesign:
    """Maximize the smallest normalized margin subject to the effort limits.

    Differential evolution over log-gains (deterministic for a given seed),
    then a Nelder-Mead polish. Infeasible designs (a torque estimate above
    its limit less the headroom) rank below every feasible one.

    Parameters
    ----------
    p
        The problem (model constants, step, effort limits).
    rule
        A gain rule such as ``'kv=c*kp, ki=0.02*kv'`` (default: `default_rule`).
    seed
        Seed of the differential evolution.
    maxiter
        Generations of the differential evolution.

    Returns
    -------
    PIDDesign
        The gains found, with their margins (viscous friction left out).

    Raises
    ------
    SynthesisError
        When no gains satisfy the effort limits (e.g. a limit below the gravity
        torque the joint must hold), or when the rule leaves the problem degenerate (see
        the module docstring).
    """
    text = rule or default_rule(p.kind)
    r = parse_rule(text, kind=p.kind)
    need = ["kp", "kv"] + (["ki"] if p.kind == "pid" else [])
    free = [g for g in need if g not in r.defined]
    _check_problem(p, r, free)
    lb, ub = _log_bounds(p, r, free)
    design_p = replace(p, b=np.zeros(p.n))  # design margins without viscous friction
    objective = _objective(p, design_p, r, free, need, lb, ub)
    bounds = list(zip(lb, ub, strict=True))
    res = differential_evolution(objective, bounds, seed=seed, maxiter=maxiter, popsize=15,
                                 tol=1e-10, polish=False, init="sobol")
    best = res.x
    loc = minimize(objective, best, method="Nelder-Mead",
                   options={"maxiter": 2000, "xatol": 1e-6, "fatol": 1e-10})
    if loc.fun < res.fun:
        best = np.clip(loc.x, lb, ub)
    fr, co = _unpack(p, r, free, best)
    g = apply_rule(r, p, fr, co)
    design = evaluate_gains(design_p, g["kp"], g["kv"], g.get("ki"), rule=text,
                            coefficients=co)
    if np.any(design.torque_margins < 0):
        raise SynthesisError("no gains found that keep the torque estimate within the effort "
                             "limits for this step")
    return design


def _check_problem(p: PIDProblem, r: GainRule, free: list[str]) -> None:
    """Raise when no gains can respect a limit, or when the rule makes the problem degenerate."""
    cap = (1.0 - p.headroom) * p.tau_max
    hopeless = np.isfinite(cap) & (cap <= p.g_max)
    if np.any(hopeless):
        j = int(np.argmax(hopeless))
        raise SynthesisError(f"joint {j + 1}: the effort limit less {p.headroom:.0%} headroom "
                             f"({cap[j]:g}) does not exceed the largest gravity torque "
                             f"({p.g_max[j]:g}); no gains can respect it")
    if p.kind == "pid":
        ki_deps = _dependencies(r, "ki")
        if "ki" in free:
            raise SynthesisError("--rule must define ki for a pid (e.g. 'ki=0.02*kv'): with ki "
                                 "free the margins grow as ki → 0 and the integral action is "
                                 "tuned away")
        if "kv" in free and "kv" not in ki_deps:
            raise SynthesisError("--rule: with kv free, ki must depend on kv (e.g. 'ki=0.02*kv'); "
                                 "otherwise the margins grow without bound as kv → ∞")


def _log_bounds(p: PIDProblem, r: GainRule, free: list[str]) -> tuple[list[float], list[float]]:
    """Search box in log10 of the free gains (per joint) and of the rule's coefficients."""
    cap = (1.0 - p.headroom) * p.tau_max
    lb: list[float] = []
    ub: list[float] = []
    for g in free:
        for i in range(p.n):
            if g == "kp":
                hi = 1e4
                if math.isfinite(cap[i]) and p.e0[i] > 0:
                    hi = max((cap[i] - p.g_max[i]) / p.e0[i], 2e-3)
                lb.append(math.log10(1e-3))
                ub.append(math.log10(hi))
            elif g == "kv":
                lb.append(-4.0)
                ub.append(4.0)
            else:
                lb.append(-6.0)
                ub.append(4.0)
    for _ in r.coefficients:
        lb.append(math.log10(COEFF_RANGE[0]))
        ub.append(math.log10(COEFF_RANGE[1]))
    if not lb:
        raise SynthesisError("--rule defines every gain; nothing is left to tune")
    return lb, ub


def _unpack(p: PIDProblem, r: GainRule, free: list[str], x: Array
            ) -> tuple[dict[str, Array], dict[str, float]]:
    """Free gains per joint and the rule's coefficients from a point of the log search box."""
    fr: dict[str, Array] = {}
    k = 0
    for g in free:
        fr[g] = 10.0 ** x[k:k + p.n]
        k += p.n
    co = {c: float(10.0 ** x[k + j]) for j, c in enumerate(r.coefficients)}
    return fr, co


def _objective(p: PIDProblem, design_p: PIDProblem, r: GainRule, free: list[str],
               need: list[str], lb: list[float], ub: list[float]) -> Callable[[Array], float]:
    """Return the minimized function of the log-gains.

    It is −(smallest margin + tie-breaks), or a penalty when infeasible.
    """

    def objective(x: Array) -> float:
        fr, co = _unpack(p, r, free, np.clip(x, lb, ub))
        g = apply_rule(r, p, fr, co)
        if any(not np.all(np.isfinite(g[k]) & (g[k] > 0)) for k in need):
            return 1e3
        m, _ = margins(design_p, g["kp"], g["kv"], g.get("ki"))
        _, tm = _torque(p, g["kp"], g["kv"])
        smallest = min(m.values())
        if not math.isfinite(smallest):
            smallest = -1e2
        worst_t = float(tm.min())
        if worst_t < 0:
            return 10.0 - worst_t
        # tie-breaks among equally good designs: use the effort available, and stay near
        # critical damping per joint (decoupled: ζ = (kv + b) / (2 sqrt(kp M_ii))), where the
        # torque estimate is the peak
        usage = float(np.mean(np.clip(1.0 - tm, 0.0, 1.0)))
        zeta = (g["kv"] + p.b) / (2.0 * np.sqrt(g["kp"] * np.diag(p.M0)))
        damping = float(np.mean(np.log(zeta) ** 2))
        return -(smallest + 1e-3 * usage - 1e-3 * min(damping, 10.0))

    return objective


__all__ = ["GainRule", "PIDDesign", "PIDProblem", "apply_rule", "default_rule",
           "evaluate_gains", "margins", "parse_rule", "table_4_2_gains", "tune_pid"]
