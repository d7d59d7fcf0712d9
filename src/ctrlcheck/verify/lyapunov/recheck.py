"""The numpy re-checks of Lyapunov candidates: what a third party runs on the JSON output.

Every candidate P (from `ctrlcheck.verify._lmi`) is re-checked here with
``numpy.linalg.eigvalsh`` in states scaled exactly by powers of two
(`pow2_scaling`): PASS needs λmin(P) ≥ τ_n‖P‖_F and λmax(LMI) ≤ −τ_n·s with the
relative margin τ_n = 100·(n + 2)·ε (`recheck_tol`; s bounds the rounding error
of forming the LMI, see `RECHECK_FACTOR`).

References
----------
.. [1] N. J. Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., SIAM,
   2002, sec. 3.5.
.. [2] R. A. Horn, C. R. Johnson, Matrix Analysis, 2nd ed., Cambridge
   University Press, 2013, Thm 4.3.1 (Weyl's inequalities).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

#: Safety factor of every numpy re-check over the rounding error of forming it.
#: Forming L = AᵀP + PA + 2σP in float64 errs by at most γ_n(|Aᵀ||P| + |P||A| + 2|σ||P|)
#: entrywise, γ_n ≈ n·u, u = ε/2 (Higham 2002, sec. 3.5, [1]_), whose 2-norm is at most
#: s = 2(‖A‖_F + |σ|)‖P‖_F; eigvalsh is backward stable, and by Weyl's inequality ([2]_)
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


def sym(P: Array) -> Array:
    """Return the symmetric part (P + Pᵀ)/2.

    Parameters
    ----------
    P
        A square matrix.

    Returns
    -------
    ndarray
        (P + Pᵀ)/2.
    """
    return (P + P.T) / 2


def pow2_scaling(P: Array) -> Array:
    """Scale by sᵢ = 2^round(−½ log₂ Pᵢᵢ): S = diag(s) makes diag(SPS) ≈ 1, exactly.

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
    Ps = sym(P)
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
        lmax = float(np.linalg.eigvalsh(sym(L)).max())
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
    Ps = sym(np.asarray(P, dtype=float))
    lam = np.linalg.eigvalsh(Ps)
    sc = pow2_scaling(Ps)
    Pz = sc[:, None] * Ps * sc[None, :]
    Az = Ad * sc[None, :] / sc[:, None]
    lz = np.linalg.eigvalsh(Pz)
    tol = recheck_tol(Ps.shape[0])
    pF = float(np.linalg.norm(Pz))
    L = Az.T @ Pz @ Az - (1 - eps) * Pz
    lmax = float(np.linalg.eigvalsh(sym(L)).max())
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
    Ps = sym(np.asarray(P, dtype=float))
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
    mmax = float(np.linalg.eigvalsh(sym(M)).max())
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

