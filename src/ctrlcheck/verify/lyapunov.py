"""Lyapunov certificates of closed loops, re-checked independently in float64 numpy.

What each certificate asserts (how candidates are found is `ctrlcheck.verify._lmi`):

``lyapunov.<c>.decay``
    P ≻ 0 and A_clᵀP + PA_cl + 2σP ≺ 0, so V = xᵀPx decays like e^{−2σt} and
    ‖x(t)‖ ≤ √κ e^{−σt} ‖x(0)‖ ([1]_ Thm 4.6 applied to A_cl + σI). Candidate
    from the Lyapunov equation of the shifted loop (exact route).
``lyapunov.<c>.decay_sdp``
    The same inequality with P from the SDP (cvxpy + Clarabel) maximizing σ with
    I ⪯ P ⪯ κI ([2]_ sec. 5.1.1); cross-checked against the exact supremum
    σ* = −max Re λ(A_cl) and the scipy Lyapunov equation.
``lyapunov.<c>.discrete``
    A_dᵀPA_d − P ⪯ −εP with A_d = Φ − Γ K, the zero-order hold at the
    controller's sample time ([2]_ sec. 2.2.2, discrete-time Lyapunov inequality).
``lyapunov.<c>.robust``
    One P for the closed loops at every vertex of the parameter box of the
    spec's ``range:`` parameters (quadratic stability, [2]_ sec. 5.1.2). Since
    the parameters enter nonlinearly, the box is also sampled: the same P is
    re-checked at the samples and the worst sampled spectral abscissa is
    reported.
``lyapunov.<c>.saturated``
    The largest ellipsoid {xᵀPx ≤ 1} along the chosen directions (default: the
    unactuated coordinates, i.e. the pendulum tilts) in which the linearized
    loop with saturated input u = sat(−Kx) has V̇ ≤ −2σV: the generalized
    sector condition of [3]_ Lemma 1.6 and Prop. 3.1. The certified tilt is
    reported in degrees. For PD/PID/pid_tanh loops of manipulators with effort
    limits (`_saturated_pid`): u = g(q*) + v, v = −Kx in x = (∫q̃, q̃, q̇), v
    saturated at the symmetric (smaller, hence sound) level τmaxᵢ − |gᵢ(q*)|;
    the directions are the q̃ᵢ and ``details.certified_error_deg`` gives the
    largest certified |q̃ᵢ| [deg] along each.
``lyapunov.<c>.saturated_simulation``
    Simulations of the *nonlinear* saturated closed loop from points on that
    ellipsoid's boundary: pass when all converge, fail when one diverges.
``lyapunov.<c>.pid_bound``
    For manipulators under PID: the 3×3 matrix of Pérez Méndez 2022, eq. (3.27)
    positive definite for the spec's gains and ``lyapunov_alpha``.

Verdicts never follow a solver's status. Every candidate P is re-checked with
``numpy.linalg.eigvalsh``, in states scaled exactly by powers of two
(`pow2_scaling`): PASS needs λmin(P) ≥ τ_n‖P‖_F and λmax(LMI) ≤ −τ_n·s with the
relative margin τ_n = 100·(n + 2)·ε (`recheck_tol`; s bounds the rounding error
of forming the LMI, see `RECHECK_FACTOR`). An infeasible or failed solve, or a
candidate that does not survive the re-check, is INCONCLUSIVE (an infeasible LMI does not prove
instability). FAIL comes only from a direct test: an eigenvalue with
Re λ ≥ 0 (|λ| ≥ 1 discrete), a diverging simulation, or a fixed matrix that is
not positive definite (``pid_bound``).

Every result's ``details`` carry what a third party needs to re-check the
claim with nothing but numpy: ``P``, ``A_cl``, ``decay_rate``, ``states``,
``solver``, ``status``, ``solve_time`` and ``recheck``.

References
----------
.. [1] H. K. Khalil, Nonlinear Systems, 3rd ed., Prentice Hall, 2002.
.. [2] S. Boyd, L. El Ghaoui, E. Feron, V. Balakrishnan, Linear Matrix
   Inequalities in System and Control Theory, SIAM, 1994.
.. [3] S. Tarbouriech, G. Garcia, J. M. Gomes da Silva Jr., I. Queinnec,
   Stability and Stabilization of Linear Systems with Saturating Actuators,
   Springer, 2011.
.. [4] R. Kelly, V. Santibáñez, A. Loría, Control of Robot Manipulators in
   Joint Space, Springer, 2005 (PID: ch. 9).
.. [5] R. A. Horn, C. R. Johnson, Matrix Analysis, 2nd ed., Cambridge
   University Press, 2013, Thm 4.3.1 (Weyl's inequalities).
"""

from __future__ import annotations

import fnmatch
import itertools
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ctrlcheck.verify import _lmi
from ctrlcheck.verify.closed_loop import STABILITY_TOL
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]

#: Safety factor of every numpy re-check over the rounding error of forming it.
#: Forming L = AᵀP + PA + 2σP in float64 errs by at most γ_n(|Aᵀ||P| + |P||A| + 2|σ||P|)
#: entrywise, γ_n ≈ n·u, u = ε/2 (Higham 2002, sec. 3.5), whose 2-norm is at most
#: s = 2(‖A‖_F + |σ|)‖P‖_F; eigvalsh is backward stable, and by Weyl's inequality ([5]_)
#: an eigenvalue moves by at most the 2-norm of the perturbation. A re-check therefore
#: demands λmax(L) ≤ −τ_n·s with τ_n = RECHECK_FACTOR·(n + 2)·ε (the +2 covers eigvalsh and
#: the scaling), 100 times the rounding error bound: 2.2e-13 at 8 states, 1.5e-12 at 64.
RECHECK_FACTOR = 100.0
EPS = float(np.finfo(float).eps)


def recheck_tol(n: int) -> float:
    """τ_n = `RECHECK_FACTOR`·(n + 2)·ε, the relative margin of a re-check of n states."""
    return RECHECK_FACTOR * (n + 2) * EPS


#: τ_n at 64 states, quoted in messages (the re-checks use `recheck_tol` of their size).
RECHECK_TOL = recheck_tol(64)
#: A certified decay rate must exceed its bound by this much [1/s] (as closed_loop).
DECAY_TOL = STABILITY_TOL
#: The SDP cross-check of the nominal rate runs for loops with at most this many states.
SDP_MAX_STATES = 16
#: Claimed rates tried below the rate a P certifies, σ = (1 − b)·rate_of(P).
CLAIM_BACKOFFS = (1e-6, 1e-4, 1e-2, 1e-1)
#: At most 2**MAX_RANGED vertices for the robust certificate.
MAX_RANGED = 6
#: V = xᵀPx above this along a simulated trajectory counts as divergence.
V_DIVERGE = 1e3
#: RK4 substeps per controller period in the boundary simulations (fixed: the simulator's
#: automatic step halving repeats diverging runs up to its cap, minutes per run).
SIM_SUBSTEPS = 4
#: Longest default horizon [s] of the PD/PID boundary simulations (10/σ* otherwise).
PID_MAX_HORIZON = 120.0
#: V(T) below this (the start is V = 1) counts as convergence.
V_CONVERGED = 5e-2

EQ_DECAY = ("Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for "
            "A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh")
EQ_DECAY_SDP = ("max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; "
                "cvxpy bisection), re-checked with eigvalsh")
EQ_DISCRETE = ("discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample "
               "time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh")
EQ_ROBUST = ("quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the "
             "parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the "
             "vertices and the sampled interior")
EQ_SATURATED = ("invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector "
                "condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with "
                "eigvalsh")
EQ_SIMULATION = ("simulations of the nonlinear saturated closed loop from the boundary of the "
                 "certified ellipsoid (direct test: a diverging run fails)")
EQ_PID_BOUND = ("Pérez Méndez 2022, eq. (3.27): λmin of the 3×3 lower-bound matrix of V (3.20) > 0 "
                "(Kelly et al. 2005, ch. 9)")
EQ_DIRECT = "max Re λ(A_cl) < 0 is necessary for every Lyapunov certificate (direct test)"
EQ_DIRECT_DISCRETE = "spectral radius ρ(A_d) < 1 is necessary (direct test)"
#: largest closed loop (states) for which the PD/PID saturated-ellipsoid SDP is attempted
SATURATED_MAX_STATES = 14


# ===== re-checks (numpy only) =================================================================
def _sym(P: Array) -> Array:
    return (P + P.T) / 2


def pow2_scaling(P: Array) -> Array:
    """s with sᵢ = 2^round(−½ log₂ Pᵢᵢ): S = diag(s) makes diag(SPS) ≈ 1, exactly.

    Multiplying by powers of two is exact in binary floating point, so the
    congruence P ↦ SPS, A ↦ S⁻¹AS changes no rounding error: a re-check in the
    scaled states proves the same inequality for the given P and A, with the
    conditioning of a balanced P (the idea of LAPACK's diagonal balancing).
    """
    d = np.diag(np.asarray(P, dtype=float)).copy()
    d[~(d > 0) | ~np.isfinite(d)] = 1.0
    return np.asarray(2.0 ** np.round(-0.5 * np.log2(d)), dtype=float)


HOW_SCALING = ("s = 2**round(-0.5*log2(diag(P))) (exact powers of two); Pz = s[:,None]*P*s; "
               "Az = A*s[None,:]/s[:,None]; then")


def recheck_decay(As: Sequence[Array] | Array, P: Array, sigma: float) -> dict[str, Any]:
    """Re-check P ≻ 0 and AᵀP + PA + 2σP ≺ 0 for each A, with eigvalsh and a margin.

    In the states scaled by `pow2_scaling` (exact): ``ok`` is True when
    λmin(P_z) ≥ τ_n‖P_z‖_F and, for every A, λmax(A_zᵀP_z + P_zA_z + 2σP_z)
    ≤ −τ_n·2(‖A_z‖_F + |σ|)‖P_z‖_F, τ_n = `recheck_tol` (n). The LMI of the
    scaled states is S(AᵀP + PA + 2σP)S, congruent to the original one.
    Uses only numpy: a third party can run the same lines on the JSON output.
    """
    mats = [np.asarray(As, float)] if np.ndim(As) == 2 else [np.asarray(A, float) for A in As]
    P = np.asarray(P, dtype=float)
    Ps = _sym(P)
    lam = np.linalg.eigvalsh(Ps)
    sc = pow2_scaling(Ps)
    Pz = sc[:, None] * Ps * sc[None, :]
    lz = np.linalg.eigvalsh(Pz)
    tol = recheck_tol(Ps.shape[0])
    pF = float(np.linalg.norm(Pz))
    lmis, rel = [], []
    for A in mats:
        Az = A * sc[None, :] / sc[:, None]
        L = Az.T @ Pz + Pz @ Az + 2 * sigma * Pz
        lmax = float(np.linalg.eigvalsh(_sym(L)).max())
        scale = 2 * (float(np.linalg.norm(Az)) + abs(sigma)) * max(pF, 1e-300)
        lmis.append(lmax)
        rel.append(lmax / scale)
    ok = bool(lz[-1] > 0 and lz[0] >= tol * pF and all(r <= -tol for r in rel))
    worst = int(np.argmax(rel)) if rel else 0
    return {"min_eig_P": float(lam[0]), "max_eig_P": float(lam[-1]),
            "kappa": float(lam[-1] / lam[0]) if lam[0] > 0 else math.inf,
            "min_eig_P_scaled": float(lz[0]), "kappa_scaled": float(lz[-1] / lz[0])
            if lz[0] > 0 else math.inf,
            "lmi_max_eig_scaled": max(lmis), "lmi_max_eig_relative": max(rel),
            "lmi_max_eig_each": lmis if len(lmis) > 1 else None, "binding_index": worst,
            "scaling": sc, "asymmetry": float(np.abs(P - P.T).max()), "sigma": sigma,
            "tolerance": tol, "ok": ok,
            "how": HOW_SCALING + " tol = 100*(n+2)*eps; eigvalsh(Pz).min() >= tol*norm(Pz); "
                   "for each A_cl: eigvalsh(Az.T@Pz + Pz@Az + 2*sigma*Pz).max() <= "
                   "-tol*2*(norm(Az)+|sigma|)*norm(Pz)  (Frobenius norms)"}


def recheck_discrete(Ad: Array, P: Array, eps: float) -> dict[str, Any]:
    """Re-check P ≻ 0 and A_dᵀPA_d − (1 − ε)P ≺ 0 with eigvalsh and a relative margin.

    Same scaled states and margin as `recheck_decay`; the error bound of the two
    products A_dᵀ(PA_d) is twice that of one, hence the factor 2 in the scale.
    """
    Ad = np.asarray(Ad, dtype=float)
    Ps = _sym(np.asarray(P, dtype=float))
    lam = np.linalg.eigvalsh(Ps)
    sc = pow2_scaling(Ps)
    Pz = sc[:, None] * Ps * sc[None, :]
    Az = Ad * sc[None, :] / sc[:, None]
    lz = np.linalg.eigvalsh(Pz)
    tol = recheck_tol(Ps.shape[0])
    pF = float(np.linalg.norm(Pz))
    L = Az.T @ Pz @ Az - (1 - eps) * Pz
    lmax = float(np.linalg.eigvalsh(_sym(L)).max())
    scale = 2 * (float(np.linalg.norm(Az)) ** 2 + abs(1 - eps)) * max(pF, 1e-300)
    ok = bool(lz[-1] > 0 and lz[0] >= tol * pF and lmax / scale <= -tol)
    return {"min_eig_P": float(lam[0]), "max_eig_P": float(lam[-1]),
            "kappa": float(lam[-1] / lam[0]) if lam[0] > 0 else math.inf,
            "min_eig_P_scaled": float(lz[0]),
            "lmi_max_eig_scaled": lmax, "lmi_max_eig_relative": lmax / scale, "epsilon": eps,
            "scaling": sc, "tolerance": tol, "ok": ok,
            "how": HOW_SCALING + " tol = 100*(n+2)*eps; eigvalsh(Pz).min() >= tol*norm(Pz); "
                   "eigvalsh(Az.T@Pz@Az - (1-eps)*Pz).max() <= "
                   "-tol*2*(norm(Az)**2 + |1-eps|)*norm(Pz)  (Frobenius norms)"}


def recheck_ellipsoid(A: Array, B: Array, K: Array, u0: Array, P: Array, G: Array, T: Array,
                      sigma: float, directions: Array, beta: float,
                      bounds: Array | None = None) -> dict[str, Any]:
    """Re-check the saturated-input certificate of `_lmi.saturated_ellipsoid` in (P, G, T).

    With F = −K, A_cl = A + BF and ψ the dead-zone of u = Fx:

    1. P ≻ 0, T = diag(t) ≻ 0;
    2. [[A_clᵀP + PA_cl + 2σP, −PB + GᵀT], [−BᵀP + TG, −2T]] ≺ 0 (so that
       V̇ + 2σV ≤ 2ψᵀT(ψ − Gx) ≤ 0 wherever the sector condition holds);
    3. (fᵢ − gᵢ)P⁻¹(fᵢ − gᵢ)ᵀ < u0ᵢ² for each input (the ellipsoid lies where
       |(F − G)ᵢx| ≤ u0ᵢ, so the sector condition holds in it);
    4. β² dⱼᵀPdⱼ ≤ 1 for each direction (β dⱼ lies in the ellipsoid);
    5. with ``bounds``: (P⁻¹)ₖₖ ≤ bₖ² (the ellipsoid lies in |xₖ| ≤ bₖ).

    2 is evaluated in the states scaled by `pow2_scaling` (x = S z, exact):
    blkdiag(S, I)·M·blkdiag(S, I) with P_z = SPS, A_z = S⁻¹AS, B_z = S⁻¹B, G_z = GS.
    """
    A, B, K = (np.asarray(v, dtype=float) for v in (A, B, K))
    Ps = _sym(np.asarray(P, dtype=float))
    G = np.asarray(G, dtype=float)
    t = np.asarray(T, dtype=float).reshape(-1)
    F = -K
    Acl = A + B @ F
    Td = np.diag(t)
    lam = np.linalg.eigvalsh(Ps)
    sc = pow2_scaling(Ps)
    Pz = sc[:, None] * Ps * sc[None, :]
    Az = Acl * sc[None, :] / sc[:, None]
    Bz = B / sc[:, None]
    Gz = G * sc[None, :]
    lz = np.linalg.eigvalsh(Pz)
    M = np.block([[Az.T @ Pz + Pz @ Az + 2 * sigma * Pz, -Pz @ Bz + Gz.T @ Td],
                  [-Bz.T @ Pz + Td @ Gz, -2 * Td]])
    mmax = float(np.linalg.eigvalsh(_sym(M)).max())
    tol = recheck_tol(M.shape[0])
    pF, tF = float(np.linalg.norm(Pz)), float(np.linalg.norm(Td))
    scale = max(2 * (float(np.linalg.norm(Az)) + abs(sigma)) * pF
                + 2 * float(np.linalg.norm(Bz)) * pF + 2 * float(np.linalg.norm(Gz)) * tF
                + 2 * tF, 1e-300)
    W = np.linalg.inv(Ps)
    incl = [float((F[i] - G[i]) @ W @ (F[i] - G[i]) / u0[i] ** 2) for i in range(len(u0))]
    reach = [float(beta ** 2 * d @ Ps @ d) for d in np.atleast_2d(directions)]
    box = []
    if bounds is not None:
        box = [float(W[k, k] / b ** 2) for k, b in enumerate(np.asarray(bounds, float))
               if np.isfinite(b)]
    ok = bool(lz[0] >= tol * pF and t.min() > 0 and mmax <= -tol * scale
              and max(incl) <= 1 - tol and max(reach) <= 1 + 1e-12
              and all(r <= 1 for r in box))
    return {"min_eig_P": float(lam[0]), "max_eig_P": float(lam[-1]),
            "min_eig_P_scaled": float(lz[0]), "min_T": float(t.min()),
            "sector_lmi_max_eig_scaled": mmax, "sector_lmi_max_eig_relative": mmax / scale,
            "inclusion_ratio": incl, "direction_level": reach, "box_ratio": box or None,
            "scaling": sc, "sigma": sigma, "tolerance": tol, "ok": ok,
            "how": HOW_SCALING + " F=-K; Bz = B/s[:,None]; Gz = G*s; "
                   "M=[[ (Az+Bz Fz)^T Pz + Pz (Az+Bz Fz) + 2 sigma Pz, -Pz Bz + Gz^T T ],"
                   "[ -Bz^T Pz + T Gz, -2T ]] with Az+Bz Fz the scaled A+BF; "
                   "eigvalsh(M).max() <= -tol*scale; "
                   "(F_i-G_i) inv(P) (F_i-G_i)^T <= (1-tol) u0_i^2; beta^2 d^T P d <= 1"}


def _claim(As: Sequence[Array], P: Array, candidates: Sequence[float]
           ) -> tuple[float, dict[str, Any]]:
    """The largest candidate σ that passes `recheck_decay` (else the best candidate's recheck)."""
    rate = min(_lmi.rate_of(P, A) for A in As)
    cands = set(float(c) for c in candidates if math.isfinite(c))
    if math.isfinite(rate) and rate > 0:
        cands |= {(1 - b) * rate for b in CLAIM_BACKOFFS}
    first: tuple[float, dict[str, Any]] | None = None
    for s in sorted(cands, reverse=True):
        rc = recheck_decay(As, P, s)
        rc["rate_of_P"] = rate
        if rc["ok"]:
            return s, rc
        first = first or (s, rc)
    if first is None:
        rc = recheck_decay(As, P, 0.0)
        rc["rate_of_P"] = rate
        return 0.0, rc
    return first


def _direct(check_id: str, abscissa: float, details: dict[str, Any], *,
            discrete: bool = False) -> CheckResult | None:
    """FAIL (or too close to call) when the direct eigenvalue test rules out a certificate."""
    bound = 1.0 if discrete else 0.0
    if abscissa < bound - STABILITY_TOL:
        return None
    return CheckResult.from_bound(
        check_id, measured=abscissa, bound=bound, sense="<=", tolerance=STABILITY_TOL,
        equation=EQ_DIRECT_DISCRETE if discrete else EQ_DIRECT,
        details={**details, "reason": "the closed loop has an eigenvalue with "
                 + ("|λ| >= 1" if discrete else "Re λ >= 0")
                 + ": no Lyapunov certificate exists"})


def _solution_details(sol: _lmi.LMISolution) -> dict[str, Any]:
    extra = {k: v for k, v in sol.extra.items() if k not in ("history", "W")}
    out = {"solver": sol.solver, "status": sol.status.value,
           "construction_time": sol.construction_time, "solve_time": sol.solve_time,
           "solves": sol.solves, **({"search": extra} if extra else {})}
    if sol.status is not _lmi.SolveStatus.EXACT and sol.P is not None:
        # the relative precision of the reported value: the bisection's final bracket, or
        # the solver's accuracy (values agree to this across BLAS kernels, docs/ci.md)
        bisection = "bracket" in sol.extra
        lo, hi = sol.extra.get("bracket", (1.0, 1.0))
        prec = max(_lmi.SOLVE_PRECISION, (hi - lo) / abs(hi) if hi else 0.0)
        if sol.status is _lmi.SolveStatus.OPTIMAL_INACCURATE or "SCS" in sol.solver or \
                (not bisection and "tol 1e-8" in sol.solver):  # see `_lmi._solve`
            prec = max(prec, _lmi.INACCURATE_PRECISION)
        out["precision_rel"] = prec
    return out


def _decide(check_id: str, *, ok: bool, value: float, equation: str,
            details: dict[str, Any], reason: str, bound: float = 0.0) -> CheckResult:
    """PASS/FAIL from the bound when the re-check holds, INCONCLUSIVE otherwise."""
    if ok:
        return CheckResult.from_bound(check_id, measured=value, bound=bound, sense=">=",
                                      tolerance=DECAY_TOL, equation=equation, details=details)
    return CheckResult.inconclusive(check_id, reason=reason, equation=equation,
                                    measured=value, bound=bound, sense=">=", details=details)


# ===== the certificates on matrices ===========================================================
def certify_decay(A: Array, *, check_id: str = "lyapunov.decay",
                  states: Sequence[str] | None = None) -> CheckResult:
    """Certify a decay rate of ẋ = A x by P from the Lyapunov equation ([1]_ Thm 4.6).

    measured = σ, the decay rate certified by P (V = xᵀPx, V̇ ≤ −2σV), bound 0.
    The supremum over all P is −max Re λ(A) (``details.best_rate``); the
    result also solves the unshifted Lyapunov equation AᵀP₀ + P₀A = −I with
    scipy as a cross-check (P₀ ≻ 0 iff A is Hurwitz).
    """
    A = np.asarray(A, dtype=float)
    t0 = time.perf_counter()
    sol = _lmi.decay_exact(A)
    alpha = float(sol.extra["abscissa"])
    tried = []
    details: dict[str, Any] = {"A_cl": A, "states": list(states) if states else None,
                               "abscissa": alpha, "best_rate": -alpha,
                               **_solution_details(sol)}
    direct = _direct(check_id, alpha, details)
    if direct is not None:
        return direct
    if sol.P is None:
        return CheckResult.inconclusive(check_id, reason=str(sol.extra.get("reason")),
                                        equation=EQ_DECAY, details=details)
    sigma, rc = _claim([A], sol.P, [sol.value])
    # close to the abscissa P may be too ill-conditioned for the margin: step back
    for f in _lmi.RATE_FRACTIONS:
        if rc["ok"] or f >= float(sol.extra.get("fraction", 1.0)):
            continue
        tried.append(float(sol.extra.get("fraction", math.nan)))
        alt = _lmi.decay_exact(A, fractions=(f,))
        if alt.P is not None:
            s2, rc2 = _claim([A], alt.P, [alt.value])
            sol, sigma, rc = alt, s2, rc2
    details.update(_solution_details(sol))
    details.update({"P": sol.P, "decay_rate": sigma, "recheck": rc,
                    "fractions_rejected": tried or None,
                    "cross_check": _lyapunov_cross_check(A)})
    details["total_time"] = time.perf_counter() - t0
    return _decide(check_id, ok=rc["ok"], value=sigma, equation=EQ_DECAY, details=details,
                   reason="the candidate P did not pass the numpy re-check")


def _lyapunov_cross_check(A: Array) -> dict[str, Any]:
    """AᵀP₀ + P₀A = −I by scipy: λmin(P₀) > 0 iff A is Hurwitz (nominal cross-check)."""
    n = A.shape[0]
    P0 = scipy.linalg.solve_continuous_lyapunov(A.T, -np.eye(n))
    P0 = _sym(P0)
    res = A.T @ P0 + P0 @ A + np.eye(n)
    return {"method": "scipy.linalg.solve_continuous_lyapunov(A_cl.T, -I)",
            "min_eig_P0": float(np.linalg.eigvalsh(P0).min()),
            "residual": float(np.abs(res).max()),
            "agrees": bool(np.linalg.eigvalsh(P0).min() > 0)}


def certify_decay_sdp(A: Array, *, check_id: str = "lyapunov.decay_sdp",
                      states: Sequence[str] | None = None, rel_tol: float = 1e-2
                      ) -> CheckResult:
    """Certify a decay rate by the SDP of [2]_ sec. 5.1.1 (cvxpy, Clarabel), re-checked.

    The bisection bracket is [0, ‖D⁻¹AD‖₂] with D the diagonal balancing of A
    (independent of the exact route); the found σ is compared with the supremum
    −max Re λ(A) in ``details.cross_check``. P is normalized, I ⪯ P_z ⪯ κI with
    κ ≤ `_lmi.KAPPA_SDP` in the balanced states, so σ may stay below the supremum
    when reaching it needs an ill-conditioned P.
    """
    A = np.asarray(A, dtype=float)
    alpha = _lmi.abscissa(A)
    details: dict[str, Any] = {"A_cl": A, "states": list(states) if states else None,
                               "abscissa": alpha, "best_rate": -alpha}
    direct = _direct(check_id, alpha, details)
    if direct is not None:
        return direct
    sol = _lmi.decay_sdp([A], rel_tol=rel_tol)
    details.update(_solution_details(sol))
    if sol.P is None:
        return CheckResult.inconclusive(check_id, reason=str(sol.extra.get("reason", "no P")),
                                        equation=EQ_DECAY_SDP, details=details)
    sigma, rc = _claim([A], sol.P, [sol.value])
    details.update({"P": sol.P, "decay_rate": sigma, "recheck": rc,
                    "cross_check": {**_lyapunov_cross_check(A), "best_rate": -alpha,
                                    "sdp_rate": sigma,
                                    "relative_gap": (-alpha - sigma) / max(-alpha, 1e-300),
                                    "consistent": bool(sigma <= -alpha * (1 + 1e-9) + 1e-12)}})
    return _decide(check_id, ok=rc["ok"] and details["cross_check"]["consistent"], value=sigma,
                   equation=EQ_DECAY_SDP, details=details,
                   reason="the SDP's P did not pass the numpy re-check (or exceeds the "
                   "spectral bound)")


def certify_discrete(Ad: Array, *, sample_time: float, check_id: str = "lyapunov.discrete",
                     states: Sequence[str] | None = None) -> CheckResult:
    """Certify A_dᵀPA_d − P ⪯ −εP at the sample time; measured = ε, bound 0.

    The supremum of ε is 1 − ρ(A_d)²; ``details.equivalent_rate`` is
    −ln(1 − ε)/(2h), the continuous-time rate of V between samples.
    """
    Ad = np.asarray(Ad, dtype=float)
    sol = _lmi.discrete_exact(Ad)
    rho = float(sol.extra["spectral_radius"])
    details: dict[str, Any] = {"A_cl": Ad, "A_d": Ad, "sample_time": sample_time,
                               "states": list(states) if states else None,
                               "spectral_radius": rho, "best_epsilon": 1 - rho ** 2,
                               **_solution_details(sol)}
    direct = _direct(check_id, rho, details, discrete=True)
    if direct is not None:
        return direct
    if sol.P is None:
        return CheckResult.inconclusive(check_id, reason=str(sol.extra.get("reason")),
                                        equation=EQ_DISCRETE, details=details)
    def claim(s: _lmi.LMISolution) -> tuple[float, dict[str, Any]]:
        assert s.P is not None
        rate = _lmi.discrete_rate_of(s.P, Ad)
        best = (s.value, recheck_discrete(Ad, s.P, s.value))
        for cand in sorted({s.value, *((1 - b) * rate for b in CLAIM_BACKOFFS)}, reverse=True):
            r = recheck_discrete(Ad, s.P, cand)
            if r["ok"]:
                best = (cand, r)
                break
        best[1]["epsilon_of_P"] = rate
        return best

    eps, rc = claim(sol)
    for f in _lmi.RATE_FRACTIONS:  # step back from the supremum if P is too ill-conditioned
        if rc["ok"] or f >= float(sol.extra.get("fraction", 1.0)):
            continue
        alt = _lmi.discrete_exact(Ad, fractions=(f,))
        if alt.P is not None:
            sol = alt
            eps, rc = claim(alt)
    details.update(_solution_details(sol))
    n = Ad.shape[0]
    P0 = _sym(scipy.linalg.solve_discrete_lyapunov(Ad.T, np.eye(n)))  # AdᵀP₀Ad − P₀ = −I
    details["cross_check"] = {
        "method": "scipy.linalg.solve_discrete_lyapunov(A_d.T, I)",
        "min_eig_P0": float(np.linalg.eigvalsh(P0).min()),
        "residual": float(np.abs(Ad.T @ P0 @ Ad - P0 + np.eye(n)).max()),
        "agrees": bool(np.linalg.eigvalsh(P0).min() > 0)}
    details.update({"P": sol.P, "decay_rate": eps, "epsilon": eps, "recheck": rc,
                    "equivalent_rate": -math.log(max(1 - eps, 1e-300)) / (2 * sample_time)})
    return _decide(check_id, ok=rc["ok"], value=eps, equation=EQ_DISCRETE, details=details,
                   reason="the candidate P did not pass the numpy re-check")


def certify_robust(vertices: Sequence[Array], *, check_id: str = "lyapunov.robust",
                   samples: Sequence[Array] = (), vertex_points: Sequence[Mapping[str, float]]
                   | None = None, sample_points: Sequence[Mapping[str, float]] | None = None,
                   nominal: Array | None = None, states: Sequence[str] | None = None,
                   rel_tol: float = 5e-2) -> CheckResult:
    """One P for every vertex loop (quadratic stability, [2]_ sec. 5.1.2), re-checked.

    measured = σ that P certifies at every vertex *and* every sample, within
    ``rel_tol`` of the best common-P rate the SDP can reach. The bisection
    starts from the numpy-verified rate of the nominal loop's Lyapunov-equation
    P at the vertices (lower end) and min over vertices of
    −max Re λ (upper end: no common P can beat any single vertex).

    A vertex or sample with max Re λ ≥ 0 is a direct FAIL: a parameter value
    in the box gives an unstable loop. No P found (e.g. a family without a
    common quadratic Lyapunov function) is INCONCLUSIVE.
    """
    Vs = [np.asarray(A, dtype=float) for A in vertices]
    Ss = [np.asarray(A, dtype=float) for A in samples]
    vpts = list(vertex_points or [{} for _ in Vs])
    spts = list(sample_points or [{} for _ in Ss])
    t0 = time.perf_counter()
    v_alpha = [_lmi.abscissa(A) for A in Vs]
    s_alpha = [_lmi.abscissa(A) for A in Ss]
    all_alpha = v_alpha + s_alpha
    worst_i = int(np.argmax(all_alpha))
    worst_pt = (vpts + spts)[worst_i]
    details: dict[str, Any] = {
        "A_cl": nominal, "states": list(states) if states else None,
        "vertices": len(Vs), "samples": len(Ss),
        "vertex_points": vpts, "vertex_A_cl": Vs,
        "worst_sampled_decay_rate": -max(s_alpha) if s_alpha else None,
        "worst_sampled_point": spts[int(np.argmax(s_alpha))] if s_alpha else None,
        "worst_vertex_decay_rate": -max(v_alpha), "best_rate_bound": -max(all_alpha),
        "coverage": "the LMI covers the convex hull of the vertex matrices; parameters enter "
                    "nonlinearly, so interior parameter values are covered only where sampled "
                    "(re-checked below)"}
    direct = _direct(check_id, all_alpha[worst_i], {**details, "unstable_point": worst_pt})
    if direct is not None:
        return direct
    lower = None
    if nominal is not None:
        # Lyapunov-equation P's of the nominal loop at a few shifts: the best of them,
        # re-checked at the vertices in numpy, is a lower end for the bisection
        r0 = -math.inf
        for f in (0.2, 0.5, 0.8):
            e = _lmi.decay_exact(np.asarray(nominal, dtype=float), fractions=(f,))
            if e.P is not None:
                r0 = max(r0, min(_lmi.rate_of(e.P, A) for A in Vs))
        details["nominal_P_rate_at_vertices"] = r0
        if r0 > 0:
            lower = r0
    upper = -max(v_alpha)
    sol = _lmi.decay_sdp(Vs, lower=lower, upper=upper, rel_tol=rel_tol, normalize=False,
                         tight_upper=True)
    details.update(_solution_details(sol))
    if sol.P is None:
        details["total_time"] = time.perf_counter() - t0
        return CheckResult.inconclusive(
            check_id, reason=str(sol.extra.get("reason", "no common P found")),
            equation=EQ_ROBUST, details=details)
    sigma, rc = _claim(Vs + Ss, sol.P, [sol.value])
    each = rc.get("lmi_max_eig_each") or [rc["lmi_max_eig"]]
    rel_each = [recheck_decay([A], sol.P, sigma)["lmi_max_eig_relative"] for A in Vs]
    b = int(np.argmax(rel_each))
    details.update({"P": sol.P, "decay_rate": sigma, "recheck": {**rc, "lmi_max_eig_each": each},
                    "binding_vertex": vpts[b], "binding_vertex_index": b,
                    "binding_vertex_rate_of_P": _lmi.rate_of(sol.P, Vs[b]),
                    "total_time": time.perf_counter() - t0})
    if Ss:
        details["samples_rate_of_P"] = min(_lmi.rate_of(sol.P, A) for A in Ss)
    return _decide(check_id, ok=rc["ok"], value=sigma, equation=EQ_ROBUST, details=details,
                   reason="the common P did not pass the numpy re-check at every vertex and "
                   "sample")


def certify_saturated(A: Array, B: Array, K: Array, u0: Array, directions: Array, *,
                      check_id: str = "lyapunov.saturated", states: Sequence[str] | None = None,
                      direction_names: Sequence[str] | None = None,
                      rate_fraction: float = 1e-2, bounds: Array | None = None
                      ) -> tuple[CheckResult, dict[str, Any] | None]:
    """Largest invariant ellipsoid of ẋ = Ax + B sat(−Kx) along ``directions``, re-checked.

    The LMI of `_lmi.saturated_ellipsoid` is solved with σ_s = ``rate_fraction``
    × (−max Re λ(A − BK)); the claim is re-checked at σ = σ_s/2 (strict
    margin), after shrinking the ellipsoid by (1 + δ) so the inclusion
    |(F − G)ᵢx| ≤ u0ᵢ holds strictly. measured = β·180/π, the certified initial
    tilt [deg] along the directions (β in the state's units, rad for angles).
    Returns the result and the certificate (P, β, points) for the simulation check.
    """
    A, B, K = (np.asarray(v, dtype=float) for v in (A, B, K))
    u0 = np.asarray(u0, dtype=float).reshape(-1)
    D = np.atleast_2d(np.asarray(directions, dtype=float))
    Acl = A - B @ K
    alpha = _lmi.abscissa(Acl)
    details: dict[str, Any] = {"A": A, "B": B, "K": K, "A_cl": Acl, "u0": u0,
                               "states": list(states) if states else None,
                               "directions": D, "direction_names": list(direction_names or []),
                               "bounds": bounds, "abscissa": alpha}
    direct = _direct(check_id, alpha, details)
    if direct is not None:
        return direct, None
    if np.any(u0 <= 0):
        return CheckResult.inconclusive(
            check_id, reason="the equilibrium input is at (or beyond) the input limit",
            equation=EQ_SATURATED, details=details), None
    sigma_s = rate_fraction * (-alpha)
    sol = _lmi.saturated_ellipsoid(A, B, K, u0, D, sigma=sigma_s, bounds=bounds)
    details.update(_solution_details(sol))
    if sol.P is None:
        return CheckResult.inconclusive(check_id, reason=str(sol.extra.get("reason")),
                                        equation=EQ_SATURATED, details=details), None
    G, T = sol.extra["G"], sol.extra["T"]
    rc: dict[str, Any] = {}
    P = sol.P
    beta = 0.0
    for shrink in (1e-6, 1e-4, 1e-2):
        P = sol.P * (1 + shrink)
        Tc = T * (1 + shrink)  # the sector LMI is homogeneous in (P, T)
        beta = float(1 / math.sqrt(max(float(d @ P @ d) for d in D)))
        rc = recheck_ellipsoid(A, B, K, u0, P, G, Tc, sigma_s / 2, D, beta, bounds)
        rc["shrink"] = shrink
        if rc["ok"]:
            T = Tc
            break
    extent = {name: float(1 / math.sqrt(P[i, i]))
              for name, i in zip(states or [], range(len(P)), strict=False)}
    tilt_deg = math.degrees(beta)
    details.update({"P": P, "G": G, "T": T, "beta": beta, "tilt_deg": tilt_deg,
                    "decay_rate": sigma_s / 2, "recheck": rc,
                    "extent_along_states": extent, "gamma": sol.value})
    res = _decide(check_id, ok=rc["ok"] and beta > 0, value=tilt_deg, equation=EQ_SATURATED,
                  details=details, reason="the ellipsoid did not pass the numpy re-check")
    cert = {"P": P, "beta": beta, "directions": D} if rc.get("ok") else None
    return res, cert


# ===== Pérez Méndez 2022: PID on manipulators ==========================================================
def pid_bound_matrix(Kv: Array, Ki: Array, alpha: float, lam_min_M: float,
                     lam_max_M: float) -> Array:
    """The 3×3 matrix Q of Pérez Méndez 2022, eq. (3.27): V ≥ (α/2) zᵀ Q z, z = (‖w‖, ‖q̃‖, ‖q̇‖).

        Q = [[λmin{Ki}/α², 0, 0], [0, λmin{Kv}, −λMax{M}], [0, −λMax{M}, λmin{M}/α]].

    Derived here from (3.25) with the bounds (3.26): ½[(1/α)wᵀKᵢw + αq̃ᵀKᵥq̃
    − 2αq̃ᵀMq̇ + q̇ᵀMq̇] ≥ ½[(1/α)λmin{Kᵢ}‖w‖² + αλmin{Kᵥ}‖q̃‖²
    − 2αλMax{M}‖q̃‖‖q̇‖ + λmin{M}‖q̇‖²], and α/2 factored out: the printed
    (3.27) agrees. Q ≻ 0 iff λmin{Kᵢ} > 0, λmin{Kᵥ} > 0 and
    α < λmin{M}λmin{Kᵥ}/λMax{M}², the left inequality of (3.21).

    Misprints of Pérez Méndez 2022 around it (none changes (3.27)):

    * (3.15) prints τ = Kp q̃ − Kv (d/dt)q̃ + ...; with q̃ = q_d − q and q_d
      constant, (d/dt)q̃ = −q̇, so that would be +Kv q̇ (destabilizing). The
      law used in (3.17) and (3.43), τ = Kp q̃ − Kv q̇ + Ki∫q̃ + g(q), is
      meant; `pid_closed_loop` uses it.
    * (3.18) prints the state as [ζ; q̃; q̃] and q̃' = −(d/dt)q̃; it is
      [ζ; q̃; q̇] with q̃' = −q̇.
    * (3.19) gives the equilibrium ζ* = Ki⁻¹g(q_d), which holds for PID
      *without* gravity compensation; with the +g(q) of (3.15) it is ζ* = 0.
      `pid_closed_loop` handles both via ``gravity_compensation``.
    """
    lmin_ki = float(np.linalg.eigvalsh(_sym(Ki)).min())
    lmin_kv = float(np.linalg.eigvalsh(_sym(Kv)).min())
    return np.array([[lmin_ki / alpha ** 2, 0.0, 0.0],
                     [0.0, lmin_kv, -lam_max_M],
                     [0.0, -lam_max_M, lam_min_M / alpha]])


def pid_closed_loop(plant: Any, q_d: Array, *, Kp: Array, Kv: Array, Ki: Array | None,
                    gravity_compensation: bool, tanh_alpha: float | None = None
                    ) -> tuple[Array, tuple[str, ...], dict[str, Any]]:
    """Linearized PD/PID closed loop of a manipulator, states (∫q̃, q̃, q̇) (PD: (q̃, q̇)).

    Control law (Pérez Méndez 2022, eqs. (3.17), (3.43); PD: sec. 4.1; hyperbolic (3.57)):
    u = Kp q̃ − Kv q̇ + Ki ζ + [gc] ḡ(q), ζ' = q̃, q̃ = q_d − q. The plant is
    M̄ q̈ + C̄ q̇ + B̄v q̇ + ḡ = Rᵀ(E u) (Coulomb friction is not differentiable at
    q̇ = 0 and is left out). About the equilibrium q* (q_d for PID; for PD
    without gravity compensation the root of Bq Kp (q_d − q) = ḡ(q)) and
    u* with Bq u* = ḡ(q*):

        ζ̃' = q̃,   q̃' = −q̇,
        M̄ q̈ = Bq Ki ζ̃ + (Bq Kp − J₀ − [gc] Bq Ḡ) q̃ − (Bq Kv + B̄v) q̇,

    with Bq = Rᵀ E, J₀ = ∂/∂q [Rᵀ(E u* − g)] (the exact Jacobian of
    `Plant.generalized_force_jacobian`) and Ḡ = ∂ḡ/∂q. For a serial arm
    (Bq = I, J₀ = −Ḡ) this is M q̈ = Ki ζ̃ + (Kp + [not gc] Ḡ) q̃ − (Kv + B) q̇.

    For ``pid_tanh`` (3.57), s(x) = sinh x/(1 + cosh x) = tanh(x/2) has
    s'(0) = 1/2, so near the origin the law is the PID with gains scaled by
    α/2 (and ζ = ∫ s(α q̃) ≈ (α/2) ∫ q̃).
    """
    n = plant.n
    q_d = np.asarray(q_d, dtype=float)
    c = 0.5 * tanh_alpha if tanh_alpha is not None else 1.0
    Kp, Kv = c * np.asarray(Kp, float), c * np.asarray(Kv, float)
    Kic = c * np.asarray(Ki, float) if Ki is not None else None
    Bq = plant.input_matrix(q_d)
    if Bq.shape != (n, n) or np.linalg.matrix_rank(Bq) < n:
        raise ValueError(f"PID needs a fully actuated plant: the input matrix is {Bq.shape} "
                         f"with rank {np.linalg.matrix_rank(Bq)}")
    gc = bool(gravity_compensation)

    def gbar(q: Array) -> Array:
        return np.asarray(plant.g(q), dtype=float)

    def gbar_jac(q: Array) -> Array:
        return -np.asarray(plant.generalized_force_jacobian(q, np.zeros(plant.m)), dtype=float)

    q_star = q_d.copy()
    if Ki is None and not gc:
        # PD without gravity compensation: Bq Kp (q_d − q) − ḡ(q) = 0, Newton from q_d
        for _ in range(50):
            F = Bq @ Kp @ (q_d - q_star) - gbar(q_star)
            if np.abs(F).max() < 1e-12 * max(1.0, float(np.abs(Bq @ Kp).max())):
                break
            J = -Bq @ Kp - gbar_jac(q_star)
            q_star = q_star - np.linalg.solve(J, F)
    u_star = np.linalg.solve(Bq, gbar(q_star))
    Mt = plant.M(q_star, with_actuators=True)
    Minv = np.linalg.inv(Mt)
    J0 = np.asarray(plant.generalized_force_jacobian(q_star, u_star), dtype=float)
    Gbar = gbar_jac(q_star)
    Bv = plant.viscous_matrix(q_star)
    stiff = Bq @ Kp - J0 - (Bq @ Gbar if gc else 0.0)
    damp = Bq @ Kv + Bv
    Z, I_ = np.zeros((n, n)), np.eye(n)
    names = tuple(plant.coordinates)
    if Kic is not None:
        A = np.block([[Z, I_, Z], [Z, Z, -I_], [Minv @ Bq @ Kic, Minv @ stiff, -Minv @ damp]])
        states = (tuple(f"int_e_{s}" for s in names) + tuple(f"e_{s}" for s in names)
                  + tuple(f"{s}_dot" for s in names))
    else:
        A = np.block([[Z, -I_], [Minv @ stiff, -Minv @ damp]])
        states = tuple(f"e_{s}" for s in names) + tuple(f"{s}_dot" for s in names)
    info = {"q_d": q_d, "q_star": q_star, "u_star": u_star, "M": Mt, "gravity_jacobian": Gbar,
            "gain_scale": c, "gravity_compensation": gc,
            "integrator_equilibrium": (np.linalg.solve(Kic, np.linalg.solve(Bq, gbar(q_star))
                                                       - (gbar(q_star) if gc else 0.0))
                                       if Kic is not None else None)}
    return A, states, info


def pid_open_loop(plant: Any, A_cl: Array, info: Mapping[str, Any]
                  ) -> tuple[Array, Array, Array]:
    """Open loop (A, B) and gain K of a linearized PD/PID loop, A_cl = A − BK.

    The input is u = u* + v with u* = Bq⁻¹ḡ(q*) (the equilibrium torque; with
    gravity compensation the integral's equilibrium offset is zero) and v = −Kx
    linear in x = (ζ̃, q̃, q̇) (PD: (q̃, q̇)); from the law of `pid_closed_loop`
    with q = q* − q̃, ḡ(q) ≈ ḡ(q*) − Ḡq̃:

        v = Kᵢζ̃ + (Kp − [gc] Ḡ) q̃ − Kv q̇   (gains × s'(0) = α/2 for pid_tanh),

    so K = −[Kᵢ, Kp − [gc]Ḡ, −Kv] and B = [0; 0; M̄⁻¹Bq]; A = A_cl + BK is the
    plant linearized at constant u = u* (ζ̃' = q̃, q̃' = −q̇,
    M̄q̈ = −J₀q̃ − B̄v q̇; checked against finite differences in the tests).
    """
    n = plant.n
    c = float(info["gain_scale"])
    q_star = np.asarray(info["q_star"], dtype=float)
    Kp, Kv = c * np.asarray(info["Kp"], float), c * np.asarray(info["Kv"], float)
    Gbar = np.asarray(info["gravity_jacobian"], float) if info["gravity_compensation"] else 0.0
    Bq = plant.input_matrix(q_star)
    Minv = np.linalg.inv(np.asarray(info["M"], dtype=float))
    blocks = [Kp - Gbar, -Kv]
    if info.get("Ki") is not None:
        blocks.insert(0, c * np.asarray(info["Ki"], float))
    K = -np.hstack(blocks)
    B = np.vstack([np.zeros((K.shape[1] - n, Bq.shape[1])), Minv @ Bq])
    return np.asarray(A_cl + B @ K, dtype=float), B, K


def pid_discrete(A: Array, B: Array, K: Array, h: float, n_int: int) -> Array:
    """A_d of the sampled PD/PID loop as the controller runs it (Pérez Méndez 2022, sec. 4.1: h = 2.5 ms).

    The plant part z = (q̃, q̇) is held by a zero-order hold over each period,
    z[k+1] = Φ z[k] + Γ v[k] with (Φ, Γ) = zoh(A_zz, B_z, h); the integral is the
    controller's forward-Euler sum ζ̃[k+1] = ζ̃[k] + h q̃[k], and v[k] = −K_ζ ζ̃[k] − K_z z[k]
    uses the integral *before* its update (as `ctrlcheck.simulate` does). So

        A_d = [[I, h [I 0]], [−Γ K_ζ, Φ − Γ K_z]].

    For a PD (``n_int = 0``, no integral states) this is Φ − Γ K, as for state feedback.
    """
    from ctrlcheck.synthesize.state_feedback import zoh

    N = A.shape[0]
    n_q = (N - n_int) // 2
    Azz, Bz = A[n_int:, n_int:], B[n_int:]
    Phi, Gam = zoh(Azz, Bz, h)
    if n_int == 0:
        return np.asarray(Phi - Gam @ K, dtype=float)
    Kz, Kzeta = K[:, n_int:], K[:, :n_int]
    Ad = np.zeros((N, N))
    Ad[:n_int, :n_int] = np.eye(n_int)
    Ad[:n_int, n_int:n_int + n_q] = h * np.eye(n_q)
    Ad[n_int:, :n_int] = -Gam @ Kzeta
    Ad[n_int:, n_int:] = Phi - Gam @ Kz
    return Ad


# ===== closed loops of a spec =================================================================
@dataclass
class ClosedLoop:
    """One closed loop of a spec, as the certificates need it."""

    name: str
    kind: str
    states: tuple[str, ...]
    A_cl: Array
    build: Callable[[Any], Array]  # plant (other parameters) -> A_cl
    A: Array | None = None  # open loop and gain (state feedback only)
    B: Array | None = None
    K: Array | None = None
    x0: Array | None = None
    u0: Array | None = None
    limits: Array | None = None
    sample_time: float | None = None
    info: dict[str, Any] = field(default_factory=dict)


def _gain(spec: Any, path: tuple[Any, ...], value: Any, n: int) -> Array:
    """Kp/Kv/Ki of a spec: a list is a diagonal, a list of lists a matrix (n × n)."""
    if value and isinstance(value[0], list):
        G = spec.matrix(path, value)
    else:
        G = np.diag([spec.value(path + (i,), v) for i, v in enumerate(value)])
    if G.shape != (n, n):
        raise spec.error(path, f"expected {n} gains (or an {n}×{n} matrix) for the {n} "
                         f"coordinates; found shape {G.shape}")
    return G


def _target(spec: Any, plant: Any, point: str | None) -> Array:
    """q_d: the operating point ``point``, else the task's target, else home."""
    from ctrlcheck.linearize import operating_point

    if point:
        q, _, _ = operating_point(spec, plant, point)
        return q
    task = spec.model.task
    q, _, _ = operating_point(spec, plant, "home")
    if task is not None:
        for c, v in task.target.items():
            if c not in plant.coordinates:
                raise spec.error(("task", "target", c), f"{c!r} is not a coordinate; the "
                                 f"plant's coordinates are {list(plant.coordinates)}")
            q[plant.coordinates.index(c)] = spec.value(("task", "target", c), v)
    return q


def closed_loop(ctx: Any, name: str, *, point: str | None = None) -> ClosedLoop:
    """The closed loop of controller ``name`` (state feedback or PD/PID on a plant).

    State feedback u = u* − K(x − x*) is linearized about its point in the
    independent coordinates (q, q̇), with K mapped as in
    `ctrlcheck.verify.closed_loop.closed_loop_family` (``gain_in_states``).
    """
    from ctrlcheck.linearize import linearize
    from ctrlcheck.model import Plant
    from ctrlcheck.spec.schema import PD, PID, PIDTanh, StateFeedback

    spec = ctx.spec
    c = spec.model.controllers[name]
    base = ("controllers", name)
    if isinstance(c, StateFeedback):
        if c.K is None:
            raise spec.error(base, "the controller has no gain K (run `ctrlcheck tune` first)")
        from ctrlcheck.linearize import controller_gain

        K = spec.matrix(base + ("K",), c.K)
        pt = point or c.point or "home"
        ss = ctx.linearization(pt, "q")
        Kx, h = controller_gain(spec, ss, name)

        def build(model: Any) -> Array:
            s = linearize(model, spec, point=pt)
            return np.asarray(s.A - s.B @ s.gain_in_states(K, c.states), dtype=float)

        return ClosedLoop(name, "state_feedback", ss.states, ss.A - ss.B @ Kx, build,
                          A=ss.A, B=ss.B, K=Kx, x0=ss.x0, u0=ss.u0, limits=ss.input_limits,
                          sample_time=h, info={"point": pt})
    if isinstance(c, PD | PID | PIDTanh):
        model = ctx.model
        if not isinstance(model, Plant):
            raise spec.error(base, f"a {c.kind} controller needs a mechanical plant, "
                             f"not a {model.kind} model")
        n = model.n
        Kp = _gain(spec, base + ("Kp",), c.Kp, n)
        Kv = _gain(spec, base + ("Kv",), c.Kv, n)
        Ki = _gain(spec, base + ("Ki",), c.Ki, n) if isinstance(c, PID) else None
        ta = (spec.value(base + ("alpha",), c.alpha) if isinstance(c, PIDTanh) else None)
        q_d = _target(spec, model, point)

        def build(plant: Any) -> Array:
            A, _, _ = pid_closed_loop(plant, q_d, Kp=Kp, Kv=Kv, Ki=Ki,
                                      gravity_compensation=c.gravity_compensation,
                                      tanh_alpha=ta)
            return A

        try:
            A, states, info = pid_closed_loop(model, q_d, Kp=Kp, Kv=Kv, Ki=Ki,
                                              gravity_compensation=c.gravity_compensation,
                                              tanh_alpha=ta)
        except (ValueError, np.linalg.LinAlgError) as exc:
            raise spec.error(base, f"cannot linearize the closed loop: {exc}") from None
        info.update({"Kp": Kp, "Kv": Kv, "Ki": Ki})
        A_ol, B_ol, K_ol = pid_open_loop(model, A, info)
        if isinstance(c, PID) and c.lyapunov_alpha is not None:
            info["lyapunov_alpha"] = spec.value(base + ("lyapunov_alpha",), c.lyapunov_alpha)
        return ClosedLoop(name, c.kind, states, A, build, A=A_ol, B=B_ol, K=K_ol,
                          u0=np.asarray(info["u_star"], dtype=float),
                          limits=np.asarray(model.input_limits, dtype=float), info=info,
                          sample_time=(spec.value(base + ("sample_time",), c.sample_time)
                                       if c.sample_time else None))
    raise spec.error(base, f"controller kind {c.kind!r} has no closed loop")  # pragma: no cover


def _vertices(spec: Any) -> tuple[list[dict[str, float]], list[str]]:
    names = sorted(spec.ranges)
    pts = [dict(zip(names, combo, strict=True))
           for combo in itertools.product(*(spec.ranges[k] for k in names))]
    return pts, names


def _samples(spec: Any, count: int, seed: int) -> list[dict[str, float]]:
    rng = np.random.default_rng(seed)
    names = sorted(spec.ranges)
    pts = [{k: float(spec.nominal[k]) for k in names}]
    for _ in range(max(count - 1, 0)):
        pts.append({k: float(rng.uniform(*spec.ranges[k])) for k in names})
    return pts


#: Options accepted under ``verify: {lyapunov...: {options: {...}}}``.
OPTIONS = {"sdp": bool, "samples": int, "seed": int, "directions": list, "simulations": int,
           "horizon": float, "rate_fraction": float, "bounds": dict}


def _options(ctx: Any, name: str) -> dict[str, Any]:
    out: dict[str, Any] = {}
    ids = [f"lyapunov.{name}.{s}" for s in ("decay", "decay_sdp", "discrete", "robust",
                                             "saturated", "saturated_simulation", "pid_bound")]
    for e in ctx.entries:
        key = e.get("key", "")
        if e.get("controller") not in (None, name):
            continue
        if not any(fnmatch.fnmatchcase(i, key) or i.startswith(key.rstrip("*").rstrip(".")
                                                                 + ".") for i in ids):
            continue
        for k, v in (e.get("options") or {}).items():
            if k not in OPTIONS:
                raise ctx.spec.error(("verify", key, "options", k),
                                     f"unknown option {k!r} for the lyapunov checks; known: "
                                     f"{sorted(OPTIONS)}")
            typ = OPTIONS[k]
            ok = isinstance(v, typ) or (typ is float and isinstance(v, int | float)
                                        and not isinstance(v, bool))
            if not ok:
                raise ctx.spec.error(("verify", key, "options", k),
                                     f"expected {typ.__name__}, found {v!r}")
            out[k] = v
        if e.get("point"):
            out["point"] = e["point"]
    return out


def check_lyapunov(ctx: Any, name: str) -> list[CheckResult]:
    """Every Lyapunov certificate of controller ``name`` in ``ctx.spec``.

    Parameters
    ----------
    ctx
        A `ctrlcheck.verify.registry.CheckContext`.
    name
        A controller of the spec (``state_feedback`` with K, or ``pd``/``pid``/
        ``pid_tanh`` on a mechanical plant).

    Returns
    -------
    list of CheckResult
        ``lyapunov.<name>.decay`` always; ``decay_sdp`` (≤ `SDP_MAX_STATES`
        states unless ``options: {sdp: ...}``), ``discrete`` (with a sample time,
        state feedback), ``robust`` (with ``range:`` parameters), ``saturated``
        and ``saturated_simulation`` (state feedback or PD/PID with input limits
        on every input),
        ``pid_bound`` (``pid`` with ``lyapunov_alpha``).
    """
    from ctrlcheck.synthesize.state_feedback import zoh

    opts = _options(ctx, name)
    cl = closed_loop(ctx, name, point=opts.get("point"))
    pre = f"lyapunov.{name}"
    common = {"controller": name, "kind": cl.kind, **{k: v for k, v in cl.info.items()
                                                      if k in ("point", "q_d", "q_star")}}
    out = [_with(certify_decay(cl.A_cl, check_id=f"{pre}.decay", states=cl.states), common)]
    if opts.get("sdp", cl.A_cl.shape[0] <= SDP_MAX_STATES):
        out.append(_with(certify_decay_sdp(cl.A_cl, check_id=f"{pre}.decay_sdp",
                                           states=cl.states), common))
    if cl.sample_time and cl.kind == "state_feedback":
        assert cl.A is not None and cl.B is not None and cl.K is not None
        Phi, Gam = zoh(cl.A, cl.B, cl.sample_time)
        out.append(_with(certify_discrete(Phi - Gam @ cl.K, sample_time=cl.sample_time,
                                          check_id=f"{pre}.discrete", states=cl.states),
                         common))
    elif cl.sample_time and cl.A is not None and cl.B is not None and cl.K is not None:
        # PD / PID: plant held by ZOH, integral summed by the controller (`pid_discrete`)
        n_int = np.asarray(cl.info["Ki"]).shape[0] if cl.info.get("Ki") is not None else 0
        out.append(_with(certify_discrete(pid_discrete(cl.A, cl.B, cl.K, cl.sample_time, n_int),
                                          sample_time=cl.sample_time,
                                          check_id=f"{pre}.discrete", states=cl.states),
                         common))
    if ctx.spec.ranges:
        out.append(_with(_robust(ctx, cl, opts, f"{pre}.robust"), common))
    if cl.kind == "state_feedback" and cl.limits is not None and cl.limits.size and \
            np.all(np.isfinite(cl.limits)):
        out += [_with(r, common) for r in _saturated(ctx, cl, opts, pre)]
    if cl.kind != "state_feedback" and cl.limits is not None and cl.limits.size and \
            np.all(np.isfinite(cl.limits)):
        out += [_with(r, common) for r in _saturated_pid(ctx, cl, opts, pre)]
    if cl.kind == "pid" and cl.info.get("lyapunov_alpha") is not None:
        # (3.20)/(3.27) are the Lyapunov function of the plain PID; pid_tanh has its own
        out.append(_with(_pid_bound(ctx, cl, f"{pre}.pid_bound"), common))
    return out


def _with(r: CheckResult, extra: Mapping[str, Any]) -> CheckResult:
    d = dict(r.details)
    for k, v in extra.items():
        d.setdefault(k, v)
    return CheckResult(r.check_id, r.verdict, r.measured, r.bound, r.sense, r.margin,
                       r.equation, d)


def _robust(ctx: Any, cl: ClosedLoop, opts: Mapping[str, Any], check_id: str) -> CheckResult:
    spec = ctx.spec
    if len(spec.ranges) > MAX_RANGED:
        return CheckResult.inconclusive(
            check_id, reason=f"{len(spec.ranges)} parameters have ranges; the vertex "
            f"certificate is limited to {MAX_RANGED} (2**{MAX_RANGED} vertices)",
            equation=EQ_ROBUST)
    model = ctx.model
    t0 = time.perf_counter()
    vpts, _ = _vertices(spec)
    spts = _samples(spec, int(opts.get("samples", 16)), int(opts.get("seed", 0)))
    Vs, Ss = [], []
    try:
        for p in vpts:
            Vs.append(cl.build(model.with_params(**p)))
        for p in spts:
            Ss.append(cl.build(model.with_params(**p)))
    except Exception as exc:  # linearization / model errors at a box point
        return CheckResult.inconclusive(
            check_id, reason=f"cannot build the closed loop at a point of the parameter box: "
            f"{type(exc).__name__}: {exc}", equation=EQ_ROBUST)
    t_lin = time.perf_counter() - t0
    r = certify_robust(Vs, check_id=check_id, samples=Ss, vertex_points=vpts,
                       sample_points=spts, nominal=cl.A_cl, states=cl.states)
    return _with(r, {"ranges": {k: list(v) for k, v in spec.ranges.items()},
                     "linearization_time": t_lin})


def _saturated(ctx: Any, cl: ClosedLoop, opts: Mapping[str, Any], pre: str
               ) -> list[CheckResult]:
    assert cl.A is not None and cl.B is not None and cl.K is not None
    assert cl.u0 is not None and cl.limits is not None and cl.x0 is not None
    plant = ctx.model
    n2 = len(cl.states)
    nq = n2 // 2
    names = opts.get("directions")
    default_dirs = names is None
    if names is None:
        from ctrlcheck.model import Plant

        if isinstance(plant, Plant):
            Bq = plant.input_matrix(cl.x0[:nq])
            names = [plant.coordinates[i] for i in range(nq) if not np.any(Bq[i] != 0)]
        names = names or list(cl.states[:nq])
    D = []
    for s in names:
        if s not in cl.states:
            raise ctx.spec.error(("verify",), f"direction {s!r} is not a state; the states "
                                 f"are {list(cl.states)}")
        d = np.zeros(n2)
        d[cl.states.index(s)] = 1.0
        D.append(d)
    bounds = None
    box = opts.get("bounds")
    if box is None and default_dirs:
        # the default directions are the unactuated coordinates (pendulum tilts): keep the
        # ellipsoid where they stay within ±90°, above the horizontal, where the upright
        # linearization is meant to hold (``options: {bounds: {}}`` removes it)
        box = {s: math.pi / 2 for s in names}
    if box:
        bounds = np.full(n2, np.inf)
        for s, b in box.items():
            if s not in cl.states:
                raise ctx.spec.error(("verify",), f"bound on {s!r}: not a state; the states "
                                     f"are {list(cl.states)}")
            bounds[cl.states.index(s)] = float(b)
    u0 = cl.limits - np.abs(cl.u0)
    res, cert = certify_saturated(cl.A, cl.B, cl.K, u0, np.array(D),
                                  check_id=f"{pre}.saturated", states=cl.states,
                                  direction_names=names, bounds=bounds,
                                  rate_fraction=float(opts.get("rate_fraction", 1e-2)))
    out = [res]
    if cert is not None and int(opts.get("simulations", 8)) > 0:
        out.append(simulate_ellipsoid(ctx, cl, cert, check_id=f"{pre}.saturated_simulation",
                                      count=int(opts.get("simulations", 8)),
                                      horizon=opts.get("horizon"),
                                      seed=int(opts.get("seed", 0)),
                                      rate=-_lmi.abscissa(cl.A_cl)))
    return out


def _saturated_pid(ctx: Any, cl: ClosedLoop, opts: Mapping[str, Any], pre: str
                   ) -> list[CheckResult]:
    """The saturated-input certificate of a PD/PID loop (manipulator effort limits).

    u = u* + v, u* = Bq⁻¹ḡ(q*) and v = −Kx (`pid_open_loop`); the actuator clips u at
    ±u_max, i.e. v at [−u_max − u*, u_max − u*]. The symmetric level
    v̄ = u_max − |u*| lies inside that interval, so sat_v̄(v) = sat(u* + v) − u*
    wherever |v| ≤ v̄ and the sector condition for the level v̄ is sound
    (the state-feedback case does the same, `_saturated`). v̄ᵢ ≤ 0 (the limit cannot
    even hold the arm against gravity at q*) is INCONCLUSIVE. Default directions: the
    position errors q̃ᵢ; ``details.certified_error_deg`` is the largest |q̃ᵢ| [deg]
    along each coordinate direction, 1/√Pᵢᵢ (tq̃ᵢ eᵢ ∈ {xᵀPx ≤ 1} iff t ≤ 1/√Pᵢᵢ).
    """
    assert cl.A is not None and cl.B is not None and cl.K is not None
    assert cl.u0 is not None and cl.limits is not None
    plant = ctx.model
    nq = plant.n
    ofs = len(cl.states) - 2 * nq  # the integral states come first
    names = opts.get("directions") or [cl.states[ofs + i] for i in range(nq)]
    D = []
    for s in names:
        if s not in cl.states:
            raise ctx.spec.error(("verify",), f"direction {s!r} is not a state; the states "
                                 f"are {list(cl.states)}")
        d = np.zeros(len(cl.states))
        d[cl.states.index(s)] = 1.0
        D.append(d)
    bounds = None
    if opts.get("bounds"):
        bounds = np.full(len(cl.states), np.inf)
        for s, b in opts["bounds"].items():
            if s not in cl.states:
                raise ctx.spec.error(("verify",), f"bound on {s!r}: not a state; the states "
                                     f"are {list(cl.states)}")
            bounds[cl.states.index(s)] = float(b)
    vbar = cl.limits - np.abs(cl.u0)
    extra: dict[str, Any] = {
        "u_star": cl.u0, "input_limits": cl.limits, "v_limit": vbar,
        "inputs": list(plant.inputs),
        "note": "u = u* + v, u* = g(q*) the equilibrium torque, v = -K x; the limits of v are "
                "[-u_max - u*, u_max - u*], certified with the symmetric v_limit = "
                "u_max - |u*| (sound: smaller); Coulomb friction is left out of the "
                "linearization (pid_closed_loop). The ellipsoid is certified for the "
                "linearized saturated loop; the nonlinear arm is tested by the boundary "
                "simulations (saturated_simulation). certified_error_deg = 180/pi/sqrt(P_ii) "
                "along each q~_i; restrict with options: {bounds: {e_<q>: rad}}"
                + ("; pid_tanh: linearized law (gains × α/2)"
                                                      if cl.kind == "pid_tanh" else "")}
    check_id = f"{pre}.saturated"
    if np.any(vbar <= 0):
        bad = [f"{plant.inputs[i]}: u_max = {cl.limits[i]:.6g}, |g(q*)| = "
               f"{abs(cl.u0[i]):.6g}" for i in np.flatnonzero(vbar <= 0)]
        return [CheckResult.inconclusive(
            check_id, reason="the effort limit does not exceed the torque that holds the arm "
            "at the target against gravity (" + "; ".join(bad) + "): no margin is left for "
            "the feedback", equation=EQ_SATURATED, details={**extra, "states":
                                                             list(cl.states)})]
    max_states = int(opts.get("saturated_max_states", SATURATED_MAX_STATES))
    if len(cl.states) > max_states:
        # the SDP's cost grows like n^6 (18-21-state arm PID loops took 50-100 s per solve,
        # re-solved at a tighter tolerance when inaccurate): a budget by size, not by seconds
        return [CheckResult.inconclusive(
            check_id, reason=f"not attempted: the loop has {len(cl.states)} states, more than "
            f"the {max_states} the saturated-ellipsoid SDP is run for (raise it with the "
            "verify option saturated_max_states)", equation=EQ_SATURATED,
            details={**extra, "states": list(cl.states)})]
    res, cert = certify_saturated(cl.A, cl.B, cl.K, vbar, np.array(D), check_id=check_id,
                                  states=cl.states, direction_names=names, bounds=bounds,
                                  rate_fraction=float(opts.get("rate_fraction", 1e-2)))
    if "P" in res.details:
        P = np.asarray(res.details["P"], dtype=float)
        extra["certified_error_deg"] = {
            plant.coordinates[i]: math.degrees(1 / math.sqrt(P[ofs + i, ofs + i]))
            for i in range(nq)}
    out = [_with(res, extra)]
    if cert is not None and int(opts.get("simulations", 8)) > 0:
        out.append(simulate_pid_ellipsoid(ctx, cl, cert, check_id=f"{pre}.saturated_simulation",
                                          count=int(opts.get("simulations", 8)),
                                          horizon=opts.get("horizon"),
                                          seed=int(opts.get("seed", 0)),
                                          rate=-_lmi.abscissa(cl.A_cl)))
    return out


def pid_boundary_points(P: Array, z0: Array, nq: int, count: int, seed: int) -> list[Array]:
    """Points x = (z0, y) with xᵀPx = 1: y = t·(±q̃ᵢ direction) and random, t > 0 solved.

    The simulator starts the integral at ζ = 0, i.e. ζ̃ = z0 = −ζ* (zero with gravity
    compensation; PD: no integral, z0 empty). Along y, V(z0 + ty) = at² + 2bt + c with
    a = yᵀP₂₂y, b = yᵀP₂₁z0, c = z0ᵀP₁₁z0 < 1, so t = (−b + √(b² + a(1 − c)))/a.
    """
    rng = np.random.default_rng(seed)
    k = len(z0)
    P11, P21, P22 = P[:k, :k], P[k:, :k], P[k:, k:]
    c = float(z0 @ P11 @ z0) if k else 0.0
    dirs = []
    for i in range(nq):
        e = np.zeros(2 * nq)
        e[i] = 1.0
        dirs += [e, -e]
    while len(dirs) < count:
        dirs.append(rng.normal(size=2 * nq))
    pts = []
    for y in dirs[:max(count, 2 * nq)]:
        a = float(y @ P22 @ y)
        b = float(y @ P21 @ z0) if k else 0.0
        t = (-b + math.sqrt(b * b + a * (1 - c))) / a
        pts.append(np.concatenate([z0, t * y]))
    return pts


def simulate_pid_ellipsoid(ctx: Any, cl: ClosedLoop, cert: Mapping[str, Any], *,
                           check_id: str, count: int = 8, horizon: float | None = None,
                           seed: int = 0, rate: float = 1.0) -> CheckResult:
    """Simulate the nonlinear saturated PD/PID loop from the ellipsoid's boundary (direct test).

    `ctrlcheck.simulate.simulate` runs the spec's controller (sampled, saturated at the
    effort limits, integral from ζ = 0) from q = q* − q̃, q̇ for the points of
    `pid_boundary_points` (ζ̃ = −ζ*, zero with gravity compensation), with viscous
    friction only, as in the certified model. V = xᵀPx along the run uses the integral
    rebuilt from the sampled errors by the simulator's forward Euler, ζ_{k+1} = ζ_k +
    h s(q̃_k) (s = identity; pid_tanh: tanh(αq̃/2), divided by α/2 into the model's ζ;
    exact for ``anti_windup: none``). Diverged (V > `V_DIVERGE`, or the simulator says
    so): FAIL; all with V(T) < `V_CONVERGED`: PASS; else INCONCLUSIVE.
    """
    from ctrlcheck.simulate import simulate as run_simulation

    plant = ctx.model
    P = np.asarray(cert["P"], dtype=float)
    nq = plant.n
    k = len(cl.states) - 2 * nq
    info = cl.info
    q_star, q_d = np.asarray(info["q_star"], float), np.asarray(info["q_d"], float)
    z_eq = info.get("integrator_equilibrium")
    z0 = -np.asarray(z_eq, float) if (k and z_eq is not None) else np.zeros(k)
    # the compiled simulator runs a 100 s arm run in well under a second: allow slow
    # integral modes (small Ki) a longer default horizon than the state-feedback case
    T = float(horizon) if horizon else float(np.clip(10.0 / max(rate, 1e-9), 5.0,
                                                     PID_MAX_HORIZON))
    if k and float(z0 @ P[:k, :k] @ z0) >= 1:
        return CheckResult.inconclusive(
            check_id, reason="the simulator starts the integral at 0, which lies outside the "
            "certified ellipsoid (ζ* = Ki⁻¹g(q*) without gravity compensation)",
            equation=EQ_SIMULATION, details={"P": P, "integrator_equilibrium": z_eq})
    c = float(info["gain_scale"])
    ta = 2 * c if cl.kind == "pid_tanh" else None
    t_start = time.perf_counter()
    runs = []
    for x0 in pid_boundary_points(P, z0, nq, count, seed):
        run: dict[str, Any] = {"x0": x0, "V0": float(x0 @ P @ x0)}
        e0, qd0 = x0[k:k + nq], x0[k + nq:]
        q0 = q_star - e0
        try:
            tr = run_simulation(plant, ctx.spec, cl.name, duration=T,
                                initial=dict(zip(plant.coordinates, q0.tolist(), strict=True)),
                                initial_velocity=dict(zip(plant.coordinates, qd0.tolist(),
                                                          strict=True)),
                                target=dict(zip(plant.coordinates, q_d.tolist(), strict=True)),
                                substeps=SIM_SUBSTEPS, estimate_error=False,
                                friction="viscous")
            e = np.asarray(tr.q_ref, float) - np.asarray(tr.q, float)
            Vt = []
            z = z0.copy()
            for j in range(len(tr.t)):
                x = np.concatenate([z, (q_star - np.asarray(tr.q[j], float)), tr.qd[j]])
                Vt.append(float(x @ P @ x))
                if k:
                    s = np.tanh(ta * e[j] / 2) / c if ta is not None else e[j]
                    z = z + tr.sample_time * s
            status = str(tr.status.value)
            run.update({"max_V": max(Vt), "final_V": Vt[-1], "t_end": float(tr.t[-1]),
                        "status": status, "simulator": "ctrlcheck.simulate (friction=viscous)",
                        "max_abs_u_over_limit": float(np.max(np.abs(tr.u) / cl.limits))
                        if cl.limits is not None else None})
            if status == "diverged" or max(Vt) >= V_DIVERGE:
                run["outcome"] = "diverged"
            elif status == "singular":
                run["outcome"] = "integration_failed"
            elif Vt[-1] < V_CONVERGED:
                run["outcome"] = "converged"
            else:
                run["outcome"] = "undecided"
        except Exception as exc:  # the simulator refused: not a divergence by itself
            run.update({"outcome": "integration_failed",
                        "error": f"{type(exc).__name__}: {exc}"})
        runs.append(run)
    outcomes = [r["outcome"] for r in runs]
    diverged = outcomes.count("diverged")
    details = {"runs": runs, "horizon": T, "diverged": diverged,
               "converged": outcomes.count("converged"), "undecided": outcomes.count("undecided"),
               "integration_failed": outcomes.count("integration_failed"), "P": P,
               "initial_integral": z0,
               "note": "starts at integral state 0 (the simulator cannot set it): ζ̃(0) = −ζ*",
               "elapsed": time.perf_counter() - t_start}
    if diverged or all(o == "converged" for o in outcomes):
        return CheckResult.from_bound(check_id, measured=float(diverged), bound=0.5, sense="<=",
                                      equation=EQ_SIMULATION, details=details)
    return CheckResult.inconclusive(check_id, reason="no run diverged, but not every run "
                                    "converged within the horizon", equation=EQ_SIMULATION,
                                    measured=float(diverged), bound=0.5, details=details)


def boundary_points(P: Array, directions: Array, beta: float, count: int, seed: int
                    ) -> list[Array]:
    """±β dⱼ (on the boundary along the directions) and random points with xᵀPx = 1."""
    rng = np.random.default_rng(seed)
    pts = []
    for d in np.atleast_2d(directions):
        pts += [beta * d, -beta * d]
    n = P.shape[0]
    while len(pts) < count:
        z = rng.normal(size=n)
        pts.append(z / math.sqrt(float(z @ P @ z)))
    return pts[:max(count, 2 * len(np.atleast_2d(directions)))]


def simulate_ellipsoid(ctx: Any, cl: ClosedLoop, cert: Mapping[str, Any], *, check_id: str,
                       count: int = 8, horizon: float | None = None, seed: int = 0,
                       rate: float = 1.0) -> CheckResult:
    """Simulate the nonlinear saturated loop from the ellipsoid's boundary (direct test).

    Each run starts at x* + x₀ with x₀ᵀPx₀ = 1 (`boundary_points`) and lasts
    ``horizon`` seconds (default 10/σ*, within [5, 30] s). It uses
    `ctrlcheck.simulate.simulate` (the derived nonlinear model with the
    controller sampled, zero-order held and saturated as the hardware runs it);
    if that is unavailable or raises, scipy ``solve_ivp`` on
    `Plant.forward_dynamics` with u = clip(u* − K(x − x*), ±u_max) instead, and
    the run says so. A run diverges when V = (x − x*)ᵀP(x − x*) exceeds
    `V_DIVERGE` (FAIL); it converges when V(T) < `V_CONVERGED`; anything else
    (or an integration failure) leaves the check INCONCLUSIVE. The linearized
    saturated loop, which is what the certificate is about, is simulated from
    the same points and its largest V is reported (it must stay ≤ 1).
    """
    from scipy.integrate import solve_ivp

    from ctrlcheck.model import Plant

    plant = ctx.model
    P = np.asarray(cert["P"], dtype=float)
    if not isinstance(plant, Plant):
        return CheckResult.inconclusive(check_id, reason="a linear spec has no nonlinear "
                                        "model to simulate", equation=EQ_SIMULATION)
    assert cl.K is not None and cl.x0 is not None and cl.u0 is not None and cl.A is not None
    assert cl.B is not None and cl.limits is not None
    T = float(horizon) if horizon else float(np.clip(10.0 / max(rate, 1e-9), 5.0, 30.0))
    nq = plant.n
    K, x_eq, u_eq, umax = cl.K, cl.x0, cl.u0, cl.limits
    t_start = time.perf_counter()
    try:
        from ctrlcheck.simulate import simulate as run_simulation
    except ImportError:  # pragma: no cover - the simulation stage is part of the package
        run_simulation = None

    def V(x: Array) -> float:
        e = x - x_eq
        return float(e @ P @ e)

    def rhs(_t: float, x: Array) -> Array:
        u = np.clip(u_eq - K @ (x - x_eq), -umax, umax)
        qdd = plant.forward_dynamics(x[:nq], x[nq:], u)
        return np.concatenate([x[nq:], qdd])

    def rhs_lin(_t: float, e: Array) -> Array:
        u = np.clip(u_eq - K @ e, -umax, umax) - u_eq
        return np.asarray(cl.A @ e + cl.B @ u, dtype=float)

    def escape(_t: float, x: Array) -> float:
        return V(x) - V_DIVERGE

    escape.terminal = True  # type: ignore[attr-defined]

    def with_simulate(x0: Array) -> dict[str, Any]:
        assert run_simulation is not None
        xs = x_eq + x0
        tr = run_simulation(plant, ctx.spec, cl.name, duration=T,
                            initial=dict(zip(plant.coordinates, xs[:nq].tolist(), strict=True)),
                            initial_velocity=dict(zip(plant.coordinates, xs[nq:].tolist(),
                                                      strict=True)),
                            substeps=SIM_SUBSTEPS, estimate_error=False)
        Vt = [V(np.concatenate([q, qd])) for q, qd in zip(tr.q, tr.qd, strict=True)]
        status = str(tr.status.value)
        return {"max_V": max(Vt), "final_V": Vt[-1], "t_end": float(tr.t[-1]),
                "status": status, "simulator": "ctrlcheck.simulate",
                "escaped": status == "diverged" or max(Vt) >= V_DIVERGE,
                "failed": status == "singular"}

    def with_solve_ivp(x0: Array, note: str) -> dict[str, Any]:
        sol = solve_ivp(rhs, (0.0, T), x_eq + x0, rtol=1e-7, atol=1e-9, events=escape)
        Vt = [V(sol.y[:, k]) for k in range(sol.y.shape[1])]
        return {"max_V": max(Vt), "final_V": Vt[-1], "t_end": float(sol.t[-1]),
                "status": int(sol.status), "simulator": "scipy solve_ivp (RK45), " + note,
                "escaped": sol.status == 1 or max(Vt) >= V_DIVERGE,  # 1: the event fired
                "failed": not sol.success}

    runs = []
    pts = boundary_points(P, cert["directions"], cert["beta"], count, seed)
    for x0 in pts:
        run: dict[str, Any] = {"x0": x0, "V0": float(x0 @ P @ x0)}
        try:
            if run_simulation is not None:
                try:
                    run.update(with_simulate(x0))
                except Exception as exc:  # the simulator refused: fall back, and say so
                    run.update(with_solve_ivp(x0, f"ctrlcheck.simulate raised "
                                              f"{type(exc).__name__}: {exc}"))
            else:  # pragma: no cover
                run.update(with_solve_ivp(x0, "ctrlcheck.simulate not available"))
            if run.pop("escaped"):
                run["outcome"] = "diverged"
            elif run.pop("failed"):
                run["outcome"] = "integration_failed"
            elif run["final_V"] < V_CONVERGED:
                run["outcome"] = "converged"
            else:
                run["outcome"] = "undecided"
        except Exception as exc:  # singular configuration, NaN: not a divergence by itself
            run.update({"outcome": "integration_failed",
                        "error": f"{type(exc).__name__}: {exc}"})
        run.pop("escaped", None)
        run.pop("failed", None)
        lin = solve_ivp(rhs_lin, (0.0, T), x0, rtol=1e-8, atol=1e-10)
        run["linear_max_V"] = max(float(lin.y[:, k] @ P @ lin.y[:, k])
                                  for k in range(lin.y.shape[1]))
        runs.append(run)
    outcomes = [r["outcome"] for r in runs]
    diverged = outcomes.count("diverged")
    details = {"runs": runs, "horizon": T,
               "simulators": sorted({str(r.get("simulator")) for r in runs}),
               "diverged": diverged, "converged": outcomes.count("converged"),
               "undecided": outcomes.count("undecided"),
               "integration_failed": outcomes.count("integration_failed"),
               "linear_max_V": max(r["linear_max_V"] for r in runs), "P": P,
               "elapsed": time.perf_counter() - t_start}
    if diverged or all(o == "converged" for o in outcomes):
        # measured = number of diverging runs; the bound 0.5 means "none"
        return CheckResult.from_bound(check_id, measured=float(diverged), bound=0.5, sense="<=",
                                      equation=EQ_SIMULATION, details=details)
    return CheckResult.inconclusive(check_id, reason="no run diverged, but not every run "
                                    "converged within the horizon", equation=EQ_SIMULATION,
                                    measured=float(diverged), bound=0.5, details=details)


def _inertia_bounds(ctx: Any) -> dict[str, Any]:
    """Certified [lower, upper] of λmin{M} = min_q λmin(M(q)) and λMax{M} = max_q λmax(M(q)).

    From `ctrlcheck.verify.pid_conditions.model_constants` (branch and bound of
    `ctrlcheck.verify.bounds`, computed once per context); the constants are
    not re-derived here.
    """
    from ctrlcheck.verify import pid_conditions

    c = ctx.memo(("pid_conditions.model_constants",),
                 lambda: pid_conditions.model_constants(ctx.model))
    return {"lambda_min_M": c.lambda_min_M, "lambda_max_M": c.lambda_max_M,
            "available": c.available, "reason": c.reason,
            "method": "ctrlcheck.verify.pid_conditions.model_constants (certified bounds)"}


def _pid_bound(ctx: Any, cl: ClosedLoop, check_id: str) -> CheckResult:
    """Pérez Méndez 2022, eq. (3.27) positive definite, with certified bounds on M(q) (`pid_bound_matrix`).

    Kv enters as K'v = Kv + B (viscous friction sits next to Kv in V, as
    `ctrlcheck.verify.pid_conditions` derives). λmin(Q) is increasing in λmin{M}
    and decreasing in λMax{M}, so Q is evaluated with the unfavourable ends of
    the certified intervals (PASS is then proved) and with the favourable ends
    (FAIL then holds for the true constants); in between it is INCONCLUSIVE.
    """
    alpha = float(cl.info["lyapunov_alpha"])
    b = _inertia_bounds(ctx)
    details: dict[str, Any] = {"alpha": alpha, **b}
    if not b["available"]:
        return CheckResult.inconclusive(check_id, reason=f"no certified bounds on M(q): "
                                        f"{b['reason']}", equation=EQ_PID_BOUND,
                                        details=details)
    Kv = np.asarray(cl.info["Kv"], float) + ctx.model.viscous_matrix(cl.info["q_d"])
    Ki = np.asarray(cl.info["Ki"], float)
    (mlo, mhi), (Mlo, Mhi) = b["lambda_min_M"], b["lambda_max_M"]
    Qp = pid_bound_matrix(Kv, Ki, alpha, mlo, Mhi)  # pessimistic
    Qo = pid_bound_matrix(Kv, Ki, alpha, mhi, Mlo)  # optimistic
    lp, lo = float(np.linalg.eigvalsh(Qp).min()), float(np.linalg.eigvalsh(Qo).min())
    tol = recheck_tol(3) * float(np.abs(Qp).max())
    lmin_kv = float(np.linalg.eigvalsh(_sym(Kv)).min())
    details.update({"Q": Qp, "Q_optimistic": Qo, "min_eig_Q_optimistic": lo,
                    "Kv_plus_B": Kv,
                    "alpha_max_from_3_21": mlo * lmin_kv / Mhi ** 2,
                    "note": "Q ≻ 0 iff λmin{Ki} > 0, λmin{K'v} > 0 and "
                            "α < λmin{M}λmin{K'v}/λMax{M}², the left side of (3.21)"})
    if lp > tol or lo < -tol:
        return CheckResult.from_bound(check_id, measured=lp if lp > tol else lo, bound=0.0,
                                      sense=">=", tolerance=tol, equation=EQ_PID_BOUND,
                                      details=details)
    return CheckResult.inconclusive(check_id, reason="the certified bounds on M(q) straddle "
                                    "the condition", equation=EQ_PID_BOUND, measured=lp,
                                    bound=0.0, sense=">=", details=details)


# ===== registration ===========================================================================
from ctrlcheck.verify.registry import CheckContext, register  # noqa: E402


def _has_closed_loop(spec: Any) -> bool:
    from ctrlcheck.spec.schema import PD, PID, LinearPlant, PIDTanh, StateFeedback

    for c in spec.model.controllers.values():
        if isinstance(c, StateFeedback) and c.K is not None:
            return True
        if isinstance(c, PD | PID | PIDTanh) and not isinstance(spec.model.plant, LinearPlant):
            return True
    return False


@register("lyapunov", applies=_has_closed_loop, order=60)
def lyapunov_family(ctx: CheckContext) -> list[CheckResult]:
    """Lyapunov certificates (decay, discrete, robust, saturated, PID) of every closed loop."""
    from ctrlcheck.spec.schema import StateFeedback

    out: list[CheckResult] = []
    for name, c in ctx.spec.model.controllers.items():
        if isinstance(c, StateFeedback) and c.K is None:
            continue
        if not isinstance(c, StateFeedback) and ctx.spec.model.plant.kind == "linear":
            continue
        out += check_lyapunov(ctx, name)
    return out
