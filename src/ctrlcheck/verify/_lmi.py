"""How the Lyapunov certificates of `ctrlcheck.verify.lyapunov` are found.

`ctrlcheck.verify.lyapunov` states *what* each certificate asserts and re-checks
every candidate in numpy; this module only *finds* candidates, the way cvxpy
keeps atoms apart from their ``*_canon.py``. Nothing here decides a verdict.

Two routes:

* **Exact (no SDP).** For one nominal loop the best quadratic decay rate is the
  spectral abscissa: AᵀP + PA + 2σP ≺ 0 has a solution P ≻ 0 iff A + σI is
  Hurwitz, i.e. iff σ < −max Re λ(A) (Lyapunov's theorem applied to A + σI,
  [1]_ Thm 4.6). For any such σ, P solves the Lyapunov equation of the
  shifted loop (A + σI)ᵀP + P(A + σI) = −I (scipy
  ``solve_continuous_lyapunov``). The discrete analogue uses r > ρ(A_d):
  (A_d/r)ᵀP(A_d/r) − P = −I (``solve_discrete_lyapunov``). This costs a
  Schur decomposition, about 2 ms at 64 states, against seconds for the SDP.
* **SDP (cvxpy, solver Clarabel; SCS as a fallback that the result names).**
  Used where no closed form exists: one P for several vertex loops
  (quadratic stability, [2]_ sec. 5.1), the saturated-input ellipsoid
  ([3]_ ch. 3), and the SDP cross-check of the nominal rate. Every problem is
  built once with `cvxpy.Parameter` and re-solved (bisection on σ), so cvxpy
  canonicalizes it once (DPP).

The bisection is a generalized-eigenvalue problem ([2]_ sec. 2.2.3): maximize σ
subject to P ⪰ I and A_vᵀP + PA_v + 2σP ⪯ −I for all v. For fixed σ the
constraints are LMIs in P; the set of feasible σ is an interval (−∞, σ*),
so bisection converges. The strict form ``⪯ −I`` is equivalent to ``≺ 0``
because the constraints are homogeneous in P (scale P up). Each feasibility
problem also minimizes κ with P ⪯ κI, so the P kept is normalized
(I ⪯ P ⪯ κI with the smallest κ for that σ).

References
----------
.. [1] H. K. Khalil, Nonlinear Systems, 3rd ed., Prentice Hall, 2002.
.. [2] S. Boyd, L. El Ghaoui, E. Feron, V. Balakrishnan, Linear Matrix
   Inequalities in System and Control Theory, SIAM, 1994.
.. [3] S. Tarbouriech, G. Garcia, J. M. Gomes da Silva Jr., I. Queinnec,
   Stability and Stabilization of Linear Systems with Saturating Actuators,
   Springer, 2011.
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ctrlcheck.verify.sdp_cache import memoize_solution

Array = NDArray[np.float64]

#: The SDP solvers, in order of preference; the second is a fallback.
SOLVERS = ("CLARABEL", "SCS")
#: P from the exact route is accepted only when cond(P) stays below this.
KAPPA_MAX = 1e9
#: Per-solver options: SCS (first-order) gets an iteration cap so that a fallback on a badly
#: conditioned problem costs about a second, not minutes; its answer is re-checked anyway.
#: Per-solver options: SCS (first-order) gets an iteration cap so that a fallback on a badly
#: conditioned problem costs about a second, not minutes; its answer is re-checked anyway.
SOLVER_OPTIONS: dict[str, dict[str, Any]] = {"SCS": {"max_iters": 10000}}
#: Clarabel runs at its default tolerances (1e-8) first. When that fails or ends
#: ``optimal_inaccurate`` it is refined at 1e-10 before SCS is tried: on near-degenerate
#: problems (the acrobot's rate SDP) Clarabel failed at 1e-8 and the SCS fallback answered
#: with σ 40 % apart between OpenBLAS kernels (SkylakeX, Sandybridge); at 1e-10 Clarabel's
#: answers agree to 1e-6. The first ``optimal`` answer is taken, else the first inaccurate one.
CLARABEL_TIGHT: dict[str, Any] = {"tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10,
                                  "tol_feas": 1e-10, "max_iter": 400}
#: Clarabel's own defaults, given explicitly: cvxpy re-uses the settings of the last solve
#: of a problem (its solver cache) when none are given.
CLARABEL_DEFAULT: dict[str, Any] = {"tol_gap_abs": 1e-8, "tol_gap_rel": 1e-8,
                                    "tol_feas": 1e-8, "max_iter": 200}
#: Relative precision stated for a value from an SDP the solver stopped at
#: ``optimal_inaccurate``, or solved only at Clarabel's default tolerances or by SCS: the
#: numpy re-check certifies it, but the optimum it approaches is only known to about this
#: (measured: up to 9 % between BLAS kernels on the invariant ellipsoids, docs/ci.md).
INACCURATE_PRECISION = 0.1
#: Relative precision stated for a value from an accurate SDP solve (not a bisection).
SOLVE_PRECISION = 1e-6
#: The SDP searches keep I ⪯ P ⪯ κI with κ ≤ this (normalization; near the best rate
#: P grows without bound and interior-point solvers lose accuracy).
KAPPA_SDP = 1e6
#: Fractions f of the best rate σ* tried by the exact route, σ = f σ*, in order.
#: Close to 1 gives the largest certified rate, but P grows like 1/(σ* − σ)ᵏ
#: for a Jordan block of size k at the abscissa, so smaller f are fallbacks.
RATE_FRACTIONS = (0.999, 0.99, 0.9, 0.5)


class SolveStatus(StrEnum):
    """How a candidate was obtained (never a verdict: see `ctrlcheck.verify.lyapunov`)."""

    EXACT = "exact"  # closed form (Lyapunov equation), no SDP solver involved
    OPTIMAL = "optimal"
    OPTIMAL_INACCURATE = "optimal_inaccurate"
    INFEASIBLE = "infeasible"
    INFEASIBLE_INACCURATE = "infeasible_inaccurate"
    UNBOUNDED = "unbounded"
    SOLVER_ERROR = "solver_error"
    NO_CANDIDATE = "no_candidate"  # nothing to solve: e.g. A is not Hurwitz


@dataclass(frozen=True)
class LMISolution:
    """A candidate certificate and how it was found.

    Attributes
    ----------
    P
        The candidate (None when there is none).
    value
        The rate the candidate was computed for: σ (continuous), ε (discrete),
        γ = 1/β² (ellipsoid).
    status
        Status of the solve that produced ``P`` (or the last one when no P).
    solver
        ``CLARABEL``, ``SCS (fallback: ...)``, or the scipy routine of the exact route.
    construction_time, solve_time
        Wall time [s] to build the cvxpy problem(s) and to solve them (all solves).
    solves
        Number of solver calls (bisection steps).
    extra
        Route-specific data (bracket, κ, G and T of the sector condition, ...).
    """

    P: Array | None
    value: float
    status: SolveStatus
    solver: str
    construction_time: float = 0.0
    solve_time: float = 0.0
    solves: int = 0
    extra: dict[str, Any] = field(default_factory=dict)


# ----- numpy helpers (shared with the bisection's pruning) ------------------------------------
def rate_of(P: Array, A: Array) -> float:
    """Largest σ with AᵀP + PA + 2σP ⪯ 0 for this P: −½ λmax(L⁻¹(AᵀP + PA)L⁻ᵀ), P = LLᵀ.

    Returns −inf when P is not positive definite (Cholesky fails).
    """
    Ps = (P + P.T) / 2
    try:
        L = np.linalg.cholesky(Ps)
    except np.linalg.LinAlgError:
        return -np.inf
    S = A.T @ Ps + Ps @ A
    Li = np.linalg.inv(L)  # (scipy's solve_triangular costs 20x more at these sizes)
    H = Li @ S @ Li.T
    return float(-0.5 * np.linalg.eigvalsh((H + H.T) / 2).max())


def abscissa(A: Array) -> float:
    """Spectral abscissa max Re λ(A)."""
    return float(np.linalg.eigvals(A).real.max())


# ----- exact routes ---------------------------------------------------------------------------
def decay_exact(A: Array, *, fractions: Sequence[float] = RATE_FRACTIONS) -> LMISolution:
    """P for AᵀP + PA + 2σP ≺ 0 from the Lyapunov equation of A + σI, σ = f·(−max Re λ(A)).

    For the first fraction f whose P has cond(P) ≤ `KAPPA_MAX`, returns P scaled
    so that λmin(P) = 1 (then (A + σI)ᵀP + P(A + σI) = −I/λmin of the raw P).
    ``extra`` carries the abscissa, the fraction used and κ = cond(P).
    """
    t0 = time.perf_counter()
    n = A.shape[0]
    alpha = abscissa(A)
    best = -alpha
    if not best > 0:
        return LMISolution(None, best, SolveStatus.NO_CANDIDATE,
                           "scipy.linalg.solve_continuous_lyapunov", 0.0,
                           time.perf_counter() - t0, 0,
                           {"abscissa": alpha, "reason": "A is not Hurwitz"})
    eye = np.eye(n)
    last: dict[str, Any] = {}
    for f in fractions:
        sigma = f * best
        try:
            X = scipy.linalg.solve_continuous_lyapunov((A + sigma * eye).T, -eye)
        except (np.linalg.LinAlgError, ValueError) as exc:  # pragma: no cover - defensive
            last = {"reason": f"solve_continuous_lyapunov failed: {exc}"}
            continue
        P, kappa, why = _normalized(X, f)
        if P is None:
            last = {"reason": why}
            continue
        return LMISolution(P, sigma, SolveStatus.EXACT,
                           "scipy.linalg.solve_continuous_lyapunov", 0.0,
                           time.perf_counter() - t0, 1,
                           {"abscissa": alpha, "best_rate": best, "fraction": f,
                            "kappa": kappa})
    return LMISolution(None, best, SolveStatus.NO_CANDIDATE,
                       "scipy.linalg.solve_continuous_lyapunov", 0.0,
                       time.perf_counter() - t0, len(fractions), {"abscissa": alpha, **last})


def _normalized(X: Array, fraction: float) -> tuple[Array | None, float, str]:
    """Symmetrized candidate scaled to λmin = 1, or None with the reason (not PD, cond > max)."""
    X = (X + X.T) / 2
    lam = np.linalg.eigvalsh(X)
    if not np.all(np.isfinite(lam)) or lam[0] <= 0:
        return None, math.inf, (f"P not positive definite at fraction {fraction} "
                                f"(λmin {lam[0]:.3g})")
    kappa = float(lam[-1] / lam[0])
    if kappa > KAPPA_MAX:
        return None, kappa, f"cond(P) = {kappa:.3g} > {KAPPA_MAX:g} at fraction {fraction}"
    return X / lam[0], kappa, ""


def discrete_exact(Ad: Array, *, fractions: Sequence[float] = RATE_FRACTIONS) -> LMISolution:
    """P for A_dᵀPA_d − P ⪯ −εP (strictly) from the Stein equation of A_d / r.

    ε* = 1 − ρ(A_d)² is the supremum; for ε = f ε*, r = √(1 − ε) > ρ(A_d) and
    P solves (A_d/r)ᵀP(A_d/r) − P = −I, so A_dᵀPA_d − (1 − ε)P = −r²I.
    """
    t0 = time.perf_counter()
    n = Ad.shape[0]
    rho = float(np.abs(np.linalg.eigvals(Ad)).max())
    best = 1.0 - rho ** 2
    if not rho < 1:
        return LMISolution(None, best, SolveStatus.NO_CANDIDATE,
                           "scipy.linalg.solve_discrete_lyapunov", 0.0,
                           time.perf_counter() - t0, 0,
                           {"spectral_radius": rho, "reason": "A_d is not Schur"})
    last: dict[str, Any] = {}
    for f in fractions:
        eps = f * best
        r = np.sqrt(1.0 - eps)
        try:
            X = scipy.linalg.solve_discrete_lyapunov((Ad / r).T, np.eye(n))
        except (np.linalg.LinAlgError, ValueError) as exc:  # pragma: no cover - defensive
            last = {"reason": f"solve_discrete_lyapunov failed: {exc}"}
            continue
        P, kappa, why = _normalized(X, f)
        if P is None:
            last = {"reason": why}
            continue
        return LMISolution(P, eps, SolveStatus.EXACT,
                           "scipy.linalg.solve_discrete_lyapunov", 0.0,
                           time.perf_counter() - t0, 1,
                           {"spectral_radius": rho, "best_epsilon": best, "fraction": f,
                            "kappa": kappa})
    return LMISolution(None, best, SolveStatus.NO_CANDIDATE,
                       "scipy.linalg.solve_discrete_lyapunov", 0.0,
                       time.perf_counter() - t0, len(fractions),
                       {"spectral_radius": rho, **last})


# ----- cvxpy plumbing ------------------------------------------------------------------------
def _solve(prob: Any, solvers: Sequence[str] = SOLVERS) -> tuple[SolveStatus, str, float]:
    """Solve with the first solver that returns a usable status; name any fallback.

    Clarabel runs at `CLARABEL_DEFAULT` first, then (after ``optimal_inaccurate`` or an
    error) at `CLARABEL_TIGHT`; an ``optimal`` answer is taken as soon as one comes, else the
    first inaccurate one (its variable values are restored); SCS only when Clarabel gave
    no candidate at all. A solver status never
    decides a verdict: the callers re-check the candidate in numpy.
    """
    import cvxpy

    cp: Any = cvxpy  # (cvxpy's partial stubs lack bmat, diag, reshape and PSD operators)

    notes: list[str] = []
    elapsed = 0.0
    status = SolveStatus.SOLVER_ERROR
    kept: tuple[SolveStatus, str, list[Any]] | None = None
    for name in solvers:
        tries = [(CLARABEL_DEFAULT, "tol 1e-8"), (CLARABEL_TIGHT, "tol 1e-10")] \
            if name == "CLARABEL" else \
            [(SOLVER_OPTIONS.get(name, {}), "")]
        for opts, tag in tries:
            t0 = time.perf_counter()
            try:
                with warnings.catch_warnings():
                    # the status says it too ("optimal_inaccurate"); numpy decides anyway
                    warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                    # no warm start after the first try: a fresh solver, not the updated one
                    prob.solve(solver=name, warm_start=opts is not CLARABEL_TIGHT, **opts)
            except (cp.error.SolverError, ValueError, ArithmeticError) as exc:
                elapsed += time.perf_counter() - t0
                notes.append(f"{name} {tag}: {type(exc).__name__}: "
                             f"{str(exc).splitlines()[0][:120]}")
                continue
            elapsed += time.perf_counter() - t0
            raw = prob.status
            try:
                status = SolveStatus(raw)
            except ValueError:
                status = SolveStatus.SOLVER_ERROR
            label = name if not notes else f"{name} (fallback: {'; '.join(notes)})"
            label += f" [{tag}]" if tag else ""
            # infeasible_inaccurate is kept (not retried): it only makes a bisection
            # conservative
            if status in (SolveStatus.OPTIMAL, SolveStatus.INFEASIBLE,
                          SolveStatus.INFEASIBLE_INACCURATE, SolveStatus.UNBOUNDED):
                return status, label, elapsed
            if status is SolveStatus.OPTIMAL_INACCURATE:
                if kept is None:
                    kept = (status, label, [v.value for v in prob.variables()])
                continue
            notes.append(f"{name} {tag}: status {raw}")
        if kept is not None:  # an inaccurate candidate: refine with another solver? no:
            # SCS answers are less accurate still; the numpy re-check judges this one
            for v, val in zip(prob.variables(), kept[2], strict=True):
                v.value = val
            return kept[0], kept[1], elapsed
    return status, "none (" + "; ".join(notes) + ")", elapsed


def _rate_problem(As: Sequence[Array], *, discrete: bool = False, normalize: bool = True
                  ) -> tuple[Any, Any, Any, Any]:
    """Build (problem, P, κ, parameter) of the rate SDP for the matrices ``As``.

    min κ s.t. I ⪯ P ⪯ κI and, for every A in ``As``,
    continuous: AᵀP + PA + 2σP ⪯ −I;  discrete: AᵀPA − (1 − ε)P ⪯ −I (parameter ε).
    With ``normalize=False`` only P ⪰ I is imposed and nothing is minimized (a
    feasibility problem with one PSD cone less, about 1.7 times faster).
    """
    import cvxpy

    cp: Any = cvxpy  # (cvxpy's partial stubs lack bmat, diag, reshape and PSD operators)

    n = As[0].shape[0]
    eye = np.eye(n)
    P = cp.Variable((n, n), symmetric=True, name="P")
    kappa = cp.Variable(name="kappa")
    par = cp.Parameter(name="epsilon" if discrete else "sigma")
    cons = [P >> eye]
    if normalize:
        cons += [P << kappa * eye, kappa <= KAPPA_SDP]
    for A in As:
        if discrete:
            lhs = A.T @ P @ A - (1 - par) * P
        else:
            lhs = A.T @ P + P @ A + 2 * par * P
        cons.append(lhs << -eye)  # cvxpy constrains the symmetric part (PSD docstring)
    return cp.Problem(cp.Minimize(kappa if normalize else 0), cons), P, kappa, par


@memoize_solution
def decay_sdp(As: Sequence[Array], *, lower: float | None = None, upper: float | None = None,
              rel_tol: float = 1e-2, abs_tol: float = 1e-7, max_iter: int = 40,
              discrete: bool = False, normalize: bool = True, tight_upper: bool = False,
              balance: bool = True, solvers: Sequence[str] = SOLVERS) -> LMISolution:
    """Largest σ (or ε) with one P for every matrix, by bisection on one cvxpy problem.

    Parameters
    ----------
    As
        The closed-loop matrices (one for the nominal cross-check, the vertices
        for the robust certificate).
    lower, upper
        Bracket. ``upper`` defaults to ‖A‖₂ (continuous: σ ≤ −Re λ ≤ ‖A‖₂;
        discrete: ε ≤ 1); ``lower`` to 0, tested first (if infeasible there,
        the matrices have no common quadratic Lyapunov function and no
        further solve is made).
    rel_tol, abs_tol
        Stop when upper − lower ≤ max(abs_tol, rel_tol·upper).
    normalize
        Minimize κ with I ⪯ P ⪯ κI in every step (else feasibility only).
    tight_upper
        ``upper`` is a tight bound (e.g. the smallest of the vertices' own best
        rates): try just below it first.
    balance
        Solve in states balanced by `scipy.linalg.matrix_balance` of the first
        matrix (a diagonal similarity by powers of two); P is returned in the
        given states.

    Returns
    -------
    LMISolution
        The best candidate (see `_Bisection` for how a step keeps one), or none.
    """
    import cvxpy  # noqa: F401  (import time is not construction time)

    As = [np.asarray(A, dtype=float) for A in As]
    t0 = time.perf_counter()
    # Balance first: A_z = D⁻¹AD with D = diag(powers of two) from LAPACK's gebal on the
    # first matrix (scipy matrix_balance), so that stiff loops (|λ| from 1 to 1e5 on the
    # motor-driven plants) do not leave Clarabel with entries of 1e8. The rate of a P is
    # invariant: P_x = D⁻¹P_zD⁻¹ certifies for A what P_z certifies for A_z.
    if balance:
        _, (dvec, _) = scipy.linalg.matrix_balance(As[0], permute=False, separate=True)
        dvec = np.asarray(dvec, dtype=float)
    else:
        dvec = np.ones(As[0].shape[0])
    As = [A * dvec[None, :] / dvec[:, None] for A in As]
    bis = _Bisection(As, discrete=discrete, normalize=normalize, abs_tol=abs_tol,
                     solvers=solvers)
    t_build = time.perf_counter() - t0
    if upper is None:
        upper = 1.0 if discrete else float(min(np.linalg.norm(A, 2) for A in As))
    lo = 0.0 if lower is None else float(lower)
    hi = float(upper)
    if tight_upper and hi > 0 and bis.attempt(hi * (1 - rel_tol / 2)):
        # optimistic first step just below a tight upper end (the robust case: the vertices'
        # own best rates), often the only SDP solve needed
        lo = max(hi * (1 - rel_tol / 2), min(bis.certified_best(), hi))
    elif tight_upper and hi > 0:
        hi = hi * (1 - rel_tol / 2)
        if (lower is None or lo <= 0) and bis.attempt(hi / 2):  # halfway before testing σ = 0
            lo = max(hi / 2, min(bis.certified_best(), hi))
    if bis.best is None and (lower is None or lo <= 0):
        if not bis.attempt(max(lo, 0.0)):
            return bis.failure(0.0, t_build, [lo, hi],
                               "infeasible at σ = 0: no common quadratic Lyapunov "
                               "function was found" if not discrete else "infeasible at ε = 0")
        lo = max(lo, min(bis.certified_best(), hi))
    it = 0
    while hi - lo > max(abs_tol, rel_tol * abs(hi)) and it < max_iter:
        it += 1
        mid = 0.5 * (lo + hi)
        if bis.attempt(mid):
            lo = max(mid, min(bis.certified_best(), hi))
        else:
            hi = mid
    # lower was given and positive, but no solve there succeeded: try it once
    if bis.best is None and not bis.attempt(lo):
        return bis.failure(lo, t_build, [lo, hi], "no feasible step")
    return bis.solution(dvec, t_build, [lo, hi], it)


class _Bisection:
    """The state of `decay_sdp`'s bisection: one cvxpy problem, the best candidate so far.

    Each step keeps its candidate only if numpy agrees: P ≻ 0 and, for every
    A, the rate P certifies (`rate_of`) is at least the σ the step tested;
    a solver status alone never moves the bracket upward. After a feasible
    step the lower end jumps to the rate that P certifies (often well above
    the tested σ), which saves bisection steps.
    """

    def __init__(self, As: Sequence[Array], *, discrete: bool, normalize: bool,
                 abs_tol: float, solvers: Sequence[str]):
        self.As, self.discrete, self.abs_tol, self.solvers = As, discrete, abs_tol, solvers
        self.prob, self.P, _kappa, self.par = _rate_problem(As, discrete=discrete,
                                                            normalize=normalize)
        self.best: tuple[float, Array, float, SolveStatus, str] | None = None
        self.last_status, self.last_solver = SolveStatus.NO_CANDIDATE, ""
        self.solve_time, self.solves = 0.0, 0
        self.solvers_used: set[str] = set()
        self.history: list[tuple[float, str]] = []

    def certified(self, Pv: Array) -> float:
        """Return the rate (or ε) that Pv certifies for every matrix, in numpy."""
        if self.discrete:
            return min(_discrete_rate_of(Pv, A) for A in self.As)
        return min(rate_of(Pv, A) for A in self.As)

    def certified_best(self) -> float:
        """`certified` of the best candidate (there is one)."""
        assert self.best is not None
        return self.certified(self.best[1])

    def attempt(self, s: float) -> bool:
        """Solve at σ = s; keep the candidate only if numpy certifies at least s."""
        self.par.value = s
        status, label, dt = _solve(self.prob, self.solvers)
        self.solve_time += dt
        self.solves += 1
        self.solvers_used.add(label)
        self.last_status, self.last_solver = status, label
        self.history.append((s, status.value))
        if status not in (SolveStatus.OPTIMAL, SolveStatus.OPTIMAL_INACCURATE) or \
                self.P.value is None:
            return False
        Pv = (self.P.value + self.P.value.T) / 2
        r = self.certified(Pv)
        if not r >= s - self.abs_tol:
            return False
        if self.best is None or s > self.best[0]:
            lam = np.linalg.eigvalsh(Pv)
            self.best = (s, Pv, float(lam[-1] / lam[0]), status, label)
        return True

    def failure(self, value: float, t_build: float, bracket: list[float],
                reason: str) -> LMISolution:
        """No candidate: the last solve's status and why."""
        return LMISolution(None, value, self.last_status, self.last_solver, t_build,
                           self.solve_time, self.solves,
                           {"bracket": bracket, "history": self.history, "reason": reason})

    def solution(self, dvec: Array, t_build: float, bracket: list[float], it: int
                 ) -> LMISolution:
        """Return the best candidate, back in the given states: D⁻¹ P_z D⁻¹."""
        assert self.best is not None
        s, Pv, kap, status, label = self.best
        Pv = Pv / dvec[:, None] / dvec[None, :]
        lam = np.linalg.eigvalsh((Pv + Pv.T) / 2)
        kap = float(lam[-1] / lam[0]) if lam[0] > 0 else math.inf
        return LMISolution(Pv, s, status, label if len(self.solvers_used) == 1 else
                           " / ".join(sorted(self.solvers_used)), t_build, self.solve_time,
                           self.solves, {"bracket": bracket, "kappa": kap, "iterations": it,
                                         "balancing": dvec, "history": self.history})


def _discrete_rate_of(P: Array, Ad: Array) -> float:
    """Largest ε with A_dᵀPA_d ⪯ (1 − ε)P: 1 − λmax(L⁻¹A_dᵀPA_dL⁻ᵀ), P = LLᵀ."""
    Ps = (P + P.T) / 2
    try:
        L = np.linalg.cholesky(Ps)
    except np.linalg.LinAlgError:
        return -np.inf
    Li = np.linalg.inv(L)  # (scipy's solve_triangular costs 20x more at these sizes)
    H = Li @ (Ad.T @ Ps @ Ad) @ Li.T
    return float(1.0 - np.linalg.eigvalsh((H + H.T) / 2).max())


def discrete_rate_of(P: Array, Ad: Array) -> float:
    """Public alias of the discrete rate a given P certifies (see `decay_sdp`)."""
    return _discrete_rate_of(P, Ad)


# ----- saturated input: invariant ellipsoid ---------------------------------------------------
@memoize_solution
def saturated_ellipsoid(A: Array, B: Array, K: Array, u0: Array, directions: Array, *,
                        sigma: float, bounds: Array | None = None,
                        solvers: Sequence[str] = SOLVERS) -> LMISolution:
    """Largest ellipsoid {xᵀPx ≤ 1} along ``directions`` for ẋ = Ax + B sat(−Kx).

    Generalized sector condition ([3]_ Lemma 1.6) with W = P⁻¹, Y = GW, S = T⁻¹
    (T diagonal ≻ 0), F = −K, ψ = dead-zone:

        [[W(A+BF)ᵀ + (A+BF)W + 2σW,  −BS + Yᵀ],
         [−SBᵀ + Y,                  −2S     ]] ⪯ 0,
        [[W, Wfᵢᵀ − Yᵢᵀ], [fᵢW − Yᵢ, u0ᵢ²]] ⪰ 0   (each input i),
        [[γ, dⱼᵀ], [dⱼ, W]] ⪰ 0                   (each direction j),

    minimizing γ, so that β dⱼ lies in the ellipsoid for β = 1/√γ. With
    ``bounds`` (one per state, inf for none), also Wₖₖ ≤ bₖ², i.e. the ellipsoid
    lies in the box |xₖ| ≤ bₖ. ``extra`` holds G = Y W⁻¹ and the diagonal of T = S⁻¹.
    """
    import cvxpy

    cp: Any = cvxpy  # (cvxpy's partial stubs lack bmat, diag, reshape and PSD operators)

    n, m = B.shape
    t0 = time.perf_counter()
    A0, B0, K0 = (np.asarray(v, dtype=float) for v in (A, B, K))
    # Diagonal state scaling x = S z with S = diag(P₀)^(-1/2), P₀ a Lyapunov matrix of the
    # nominal loop, so that W is of order one in every state (the raw problem mixes
    # rad and V/rad gains of order 1e4 on some plants and Clarabel stalls).
    e = decay_exact(A0 - B0 @ K0, fractions=(0.5,))
    scale = (1 / np.sqrt(np.diag(e.P))) if e.P is not None else np.ones(n)
    Sd = np.diag(scale)
    Sinv = np.diag(1 / scale)
    A, B, K = Sinv @ A0 @ Sd, Sinv @ B0, K0 @ Sd
    directions = (Sinv @ np.atleast_2d(np.asarray(directions, dtype=float)).T).T
    F = -np.asarray(K, dtype=float)
    Acl = A + B @ F
    W = cp.Variable((n, n), symmetric=True, name="W")
    Y = cp.Variable((m, n), name="Y")
    s = cp.Variable(m, name="s")
    gamma = cp.Variable(name="gamma")
    S = cp.diag(s)
    top = W @ Acl.T + Acl @ W + 2 * sigma * W
    M1 = cp.bmat([[top, -B @ S + Y.T], [-S @ B.T + Y, -2 * S]])
    cons = [M1 << 0, s >= 0]  # W ⪰ 0 follows from the inclusion LMIs; T = S⁻¹ needs s > 0,
    # which the numpy re-check tests
    for i in range(m):
        fi = F[i:i + 1, :]
        row = fi @ W - Y[i:i + 1, :]
        Mi = cp.bmat([[W, row.T], [row, np.array([[u0[i] ** 2]])]])
        cons.append(Mi >> 0)
    if bounds is not None:
        for k, b in enumerate(np.asarray(bounds, dtype=float).reshape(-1)):
            if np.isfinite(b):
                cons.append(W[k, k] * scale[k] ** 2 <= b ** 2)  # (S W S)ₖₖ ≤ bₖ²
    for d in np.atleast_2d(directions):
        d = d.reshape(-1, 1)
        Md = cp.bmat([[cp.reshape(gamma, (1, 1), order="C"), d.T], [d, W]])
        cons.append(Md >> 0)
    prob = cp.Problem(cp.Minimize(gamma), cons)
    t_build = time.perf_counter() - t0
    status, label, dt = _solve(prob, solvers)
    if status not in (SolveStatus.OPTIMAL, SolveStatus.OPTIMAL_INACCURATE) or W.value is None:
        return LMISolution(None, np.nan, status, label, t_build, dt, 1,
                           {"reason": f"solver status {status.value}"})
    return _ellipsoid_solution(W.value, Y.value, s.value, float(gamma.value), scale,
                               status, label, t_build, dt)


def _ellipsoid_solution(Wval: Array, Yval: Array, sval: Array, gamma: float, scale: Array,
                        status: SolveStatus, label: str, t_build: float, dt: float
                        ) -> LMISolution:
    """Map the solver's (W_z, Y, s, γ) back to the given states: P, G and T = S⁻¹."""
    Sd = np.diag(scale)
    Sinv = np.diag(1 / scale)
    Wz = (Wval + Wval.T) / 2
    Wv = Sd @ Wz @ Sd  # back to the original states: W = S W_z S, P = W⁻¹
    try:
        Pz = np.linalg.inv(Wz)
    except np.linalg.LinAlgError:
        return LMISolution(None, np.nan, SolveStatus.SOLVER_ERROR, label, t_build, dt, 1,
                           {"reason": "W is singular"})
    Pv = Sinv @ ((Pz + Pz.T) / 2) @ Sinv
    G = np.asarray(Yval) @ Pz @ Sinv  # G_z z = G_z S⁻¹ x
    sv = np.asarray(sval, dtype=float).reshape(-1)
    if not (np.all(np.isfinite(sv)) and sv.min() > 1e-9 * max(1.0, float(np.abs(sv).max()))):
        # T = S⁻¹ does not exist (a solver answer with s ≈ 0, e.g. SCS after Clarabel
        # failed): there is no sector multiplier to re-check, so no candidate
        return LMISolution(None, np.nan, status, label, t_build, dt, 1,
                           {"reason": f"the sector multiplier S = diag(s) is singular "
                            f"(min s = {sv.min():.3g}; solver status {status.value})"})
    T = 1.0 / sv
    return LMISolution(Pv, gamma, status, label, t_build, dt, 1,
                       {"G": G, "T": T, "W": Wv, "state_scaling": scale})
