"""What each Lyapunov certificate asserts, on matrices: decay, discrete, robust, saturated, PID.

How candidates are found is `ctrlcheck.verify._lmi`; how they are re-checked is
`ctrlcheck.verify.lyapunov.recheck`. Verdicts never follow a solver's status: a
candidate that does not survive the numpy re-check is INCONCLUSIVE, FAIL comes
only from a direct test (an eigenvalue with Re λ ≥ 0, |λ| ≥ 1 discrete).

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
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ctrlcheck.verify import _lmi
from ctrlcheck.verify.closed_loop import STABILITY_TOL
from ctrlcheck.verify.lyapunov.recheck import (
    recheck_decay,
    recheck_discrete,
    recheck_ellipsoid,
    sym,
)
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]

#: A certified decay rate must exceed its bound by this much [1/s] (as closed_loop).
DECAY_TOL = STABILITY_TOL
#: Claimed rates tried below the rate a P certifies, σ = (1 − b)·rate_of(P).
CLAIM_BACKOFFS = (1e-6, 1e-4, 1e-2, 1e-1)
EQ_DECAY = ("Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for "
            "A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh")
EQ_DECAY_SDP = ("max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; "
                "cvxpy bisection), re-checked with eigvalsh")
EQ_DISCRETE = ("discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample "
               "time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh")
EQ_ROBUST = ("quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the "
             "parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the "
             "vertices and the sampled interior")
EQ_SATURATED = ("invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) "
                "(the nonlinear loop: saturated_simulation): generalized sector "
                "condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with "
                "eigvalsh")
EQ_DIRECT = "max Re λ(A_cl) < 0 is necessary for every Lyapunov certificate (direct test)"
EQ_DIRECT_DISCRETE = "spectral radius ρ(A_d) < 1 is necessary (direct test)"


def _claim(As: Sequence[Array], P: Array, candidates: Sequence[float]
           ) -> tuple[float, dict[str, Any]]:
    """Pick the largest candidate σ passing `recheck_decay` (else the best one's recheck)."""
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
    P0 = sym(P0)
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
    P0 = sym(scipy.linalg.solve_discrete_lyapunov(Ad.T, np.eye(n)))  # AdᵀP₀Ad − P₀ = −I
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
                               "bounds": bounds, "abscissa": alpha,
                               "certifies": "the linearized saturated loop (the nonlinear "
                                            "one is tested by saturated_simulation)"}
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



def pid_bound_matrix(Kv: Array, Ki: Array, alpha: float, lam_min_M: float,
                     lam_max_M: float) -> Array:
    """Form the 3×3 Q of Pérez Méndez 2022, eq. (3.27): V ≥ (α/2) zᵀ Q z, z = (‖w‖, ‖q̃‖, ‖q̇‖).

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
      meant; `ctrlcheck.linearize.pid_closed_loop` uses it.
    * (3.18) prints the state as [ζ; q̃; q̃] and q̃' = −(d/dt)q̃; it is
      [ζ; q̃; q̇] with q̃' = −q̇.
    * (3.19) gives the equilibrium ζ* = Ki⁻¹g(q_d), which holds for PID
      *without* gravity compensation; with the +g(q) of (3.15) it is ζ* = 0.
      `ctrlcheck.linearize.pid_closed_loop` handles both via ``gravity_compensation``.

    The one check of (3.27) is ``pid.<c>.bound_matrix`` (`ctrlcheck.verify.pid_conditions`);
    ``lyapunov.<c>.pid_bound``, which evaluated the same matrix only when the spec gave
    ``lyapunov_alpha``, is an alias of it (`ctrlcheck.verify.aliases`). The surviving check
    takes α from the spec or, without ``lyapunov_alpha``, from the interval (3.21)
    (``choose_alpha``); Kv enters as K'v = Kv + B (viscous friction); Q is evaluated with the
    unfavourable ends of the certified bounds on λmin{M}, λMax{M} (PASS proved) and the
    favourable ends (FAIL proved), INCONCLUSIVE between; the tolerance is relative,
    `recheck_tol` (3)·max|Qᵢⱼ| (eigvalsh errs by a few ε‖Q‖), as ``pid_bound`` had it.

    Parameters
    ----------
    Kv
        K'v = Kv + B (derivative gain plus viscous friction).
    Ki
        Integral gain.
    alpha
        α of the Lyapunov function (3.20).
    lam_min_M, lam_max_M
        Bounds λmin{M} ≤ λmin(M(q)) and λMax{M} ≥ λmax(M(q)) over q.

    Returns
    -------
    ndarray
        The 3×3 matrix Q.
    """
    lmin_ki = float(np.linalg.eigvalsh(sym(Ki)).min())
    lmin_kv = float(np.linalg.eigvalsh(sym(Kv)).min())
    return np.array([[lmin_ki / alpha ** 2, 0.0, 0.0],
                     [0.0, lmin_kv, -lam_max_M],
                     [0.0, -lam_max_M, lam_min_M / alpha]])
