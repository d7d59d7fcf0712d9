"""Model property checks: M symmetric, M positive definite, Ṁ − 2C skew, g = ∂U/∂q.

For derived models these confirm the derivation; for ``matrices`` specs they
audit what a paper printed (and two more checks compare the printed C with
the Christoffel form computed from the printed M).
"""

from __future__ import annotations

import numpy as np

from ctrlcheck.errors import ModelError
from ctrlcheck.model import Plant
from ctrlcheck.verify.result import CheckResult

#: Relative tolerance of the exact identities, evaluated in float64.
IDENTITY_TOL = 1e-9

Base = dict[str, int]


def _where(plant: Plant, q: np.ndarray, qd: np.ndarray | None = None) -> dict[str, float]:
    d = {c: float(v) for c, v in zip(plant.coordinates, q, strict=True)}
    if qd is not None:
        d.update({f"{c}_dot": float(v) for c, v in zip(plant.coordinates, qd, strict=True)})
    return d


def _points(plant: Plant, samples: int, seed: int) -> tuple[list[np.ndarray], int]:
    """Return the sampled configurations that the model can be evaluated at.

    Singular ones are skipped and counted.
    """
    ok, skipped = [], 0
    for q in plant.sample_configurations(samples, seed=seed):
        try:
            plant.solve_configuration(q)
        except ModelError:
            skipped += 1
            continue
        ok.append(q)
    return ok, skipped


def check_model(plant: Plant, *, samples: int = 64, seed: int = 0) -> list[CheckResult]:
    """Run every model property check on ``samples`` reproducible random configurations.

    Parameters
    ----------
    plant
        A mechanical plant.
    samples
        Number of random configurations (and velocities) tried.
    seed
        Seed of the random configurations, recorded in each result.

    Returns
    -------
    list of CheckResult
        ``model.M_symmetric``, ``model.M_positive_definite``,
        ``model.skew_symmetry``, ``model.gravity_gradient``, and for
        ``matrices`` specs ``model.christoffel`` and ``model.coriolis_vector``.
    """
    pts, skipped = _points(plant, samples, seed)
    base = {"samples": len(pts), "skipped_singular": skipped, "seed": seed}
    if not pts:
        reason = "no sampled configuration could be evaluated (all singular)"
        return [CheckResult.inconclusive(cid, reason=reason, equation=eq) for cid, eq in
                (("model.M_symmetric", "M = Mᵀ"),
                 ("model.M_positive_definite", "Pérez Méndez 2022 property (2.19)"))]
    rng = np.random.default_rng(seed + 1)
    return (_symmetric(plant, pts, base) + _positive_definite(plant, pts, base)
            + _skew_symmetry(plant, pts, base, rng) + _gravity_gradient(plant, pts, base)
            + _christoffel(plant, pts, base, rng))


def _symmetric(plant: Plant, pts: list[np.ndarray], base: Base) -> list[CheckResult]:
    """``model.M_symmetric``: M(q) = M(q)ᵀ on the samples."""
    out: list[CheckResult] = []
    # M symmetric
    worst, at = 0.0, pts[0]
    for q in pts:
        M = plant.M(q)
        r = float(np.abs(M - M.T).max() / max(1.0, np.abs(M).max()))
        if r > worst:
            worst, at = r, q
    out.append(CheckResult.from_bound(
        "model.M_symmetric", measured=worst, bound=IDENTITY_TOL, sense="<=",
        equation="M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)",
        details={**base, "metric": "max |M − Mᵀ| / max(1, max |M|)", "at": _where(plant, at)}))

    return out


def _positive_definite(plant: Plant, pts: list[np.ndarray], base: Base) -> list[CheckResult]:
    """``model.M_positive_definite``: λmin{M(q)} > 0 on the samples.

    A coordinate whose diagonal entry M_ii(q) = e_iᵀ M(q) e_i is zero (it moves no mass and
    no rotor inertia: a zero-mass leaf link) is a direct proof that M is singular, since
    λmin ≤ e_iᵀ M e_i for the unit vector e_i (Rayleigh quotient): the check then fails
    and names that joint, instead of comparing a λmin of the order of rounding with 0.
    """
    out: list[CheckResult] = []
    # M positive definite (sampled: the certified bound is `ctrlcheck bounds`)
    lam_min, lam_max, at = np.inf, 0.0, pts[0]
    diag_min, diag_at, diag_i = np.inf, pts[0], 0
    for q in pts:
        M = plant.M(q)
        eig = np.linalg.eigvalsh((M + M.T) / 2)
        lam_max = max(lam_max, float(eig[-1]))
        if float(eig[0]) < lam_min:
            lam_min, at = float(eig[0]), q
        d = np.diag(M)
        if float(d.min()) < diag_min:
            diag_min, diag_at, diag_i = float(d.min()), q, int(np.argmin(d))
    # strict: λmin must exceed float64 accuracy of M (a singular M is never a pass)
    tol = IDENTITY_TOL * max(1.0, lam_max)
    equation = "λmin{M(q)} > 0 (Pérez Méndez 2022, eq. (2.19))"
    if diag_min <= 0.0:
        names = list(plant.coordinates)
        joint = names[diag_i] if diag_i < len(names) else f"coordinate {diag_i + 1}"
        out.append(CheckResult.from_bound(
            "model.M_positive_definite", measured=diag_min, bound=tol, sense=">=",
            equation=f"λmin{{M(q)}} ≤ M_ii = 0 for joint {joint!r}, which moves no inertia "
                     "(Rayleigh quotient; Pérez Méndez 2022, eq. (2.19))",
            details={**base, "metric": f"M_ii = e_iᵀ M e_i ≥ λmin{{M}} of coordinate {joint!r} "
                     "(Rayleigh quotient), against float64 accuracy of M",
                     "at": _where(plant, diag_at), "joint": joint,
                     "reason": f"joint {joint!r} moves no inertia (M_ii = {diag_min:g}: a "
                     "zero-mass link with nothing massive beyond it and no rotor inertia), "
                     "so M is singular and the accelerations cannot be solved for",
                     "hint": "give the link moved by that joint its mass and inertia, a rotor "
                     "inertia (`motor:`), or remove the joint from the coordinates"}))
        return out
    out.append(CheckResult.from_bound(
        "model.M_positive_definite", measured=lam_min, bound=0.0, sense=">=",
        equation=equation, tolerance=tol,
        details={**base, "metric": "smallest eigenvalue of M over the samples",
                 "at": _where(plant, at),
                 "note": "sampled, not certified over the whole space"}))

    return out


def _skew_symmetry(plant: Plant, pts: list[np.ndarray], base: Base,
                   rng: np.random.Generator) -> list[CheckResult]:
    """``model.skew_symmetry``: Ṁ − 2C skew-symmetric on the samples."""
    out: list[CheckResult] = []
    # Ṁ − 2C skew-symmetric
    worst, at, atd = 0.0, pts[0], np.zeros(plant.n)
    for q in pts:
        qd = rng.normal(size=plant.n)
        N = plant.M_dot(q, qd) - 2 * plant.C(q, qd)
        scale = max(1.0, float(np.abs(plant.M_dot(q, qd)).max()))
        r = float(np.abs(N + N.T).max() / scale)
        if r > worst:
            worst, at, atd = r, q, qd
    out.append(CheckResult.from_bound(
        "model.skew_symmetry", measured=worst, bound=IDENTITY_TOL, sense="<=",
        equation="Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)",
        details={**base, "metric": "max |N + Nᵀ| / max(1, max |Ṁ|), N = Ṁ − 2C",
                 "at": _where(plant, at, atd)}))

    return out


def _gravity_gradient(plant: Plant, pts: list[np.ndarray], base: Base) -> list[CheckResult]:
    """``model.gravity_gradient``: g = ∂U/∂q (or ∂g/∂q symmetric)."""
    out: list[CheckResult] = []
    # g = ∂U/∂q
    if plant.gravity_from_potential(pts[0]) is not None:
        worst, at = 0.0, pts[0]
        for q in pts:
            g, gu = plant.g(q), plant.gravity_from_potential(q)
            assert gu is not None
            r = float(np.abs(g - gu).max() / max(1.0, np.abs(gu).max()))
            if r > worst:
                worst, at = r, q
        out.append(CheckResult.from_bound(
            "model.gravity_gradient", measured=worst, bound=IDENTITY_TOL, sense="<=",
            equation="g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))",
            details={**base, "metric": "max |g − ∂U/∂q| / max(1, |∂U/∂q|)",
                     "at": _where(plant, at)}))
    elif not plant.constrained:
        # no potential: g is a gradient iff its Jacobian is symmetric (integrability)
        worst, at = 0.0, pts[0]
        for q in pts:
            Jg = plant.g_full_jacobian(q)
            r = float(np.abs(Jg - Jg.T).max() / max(1.0, np.abs(Jg).max()))
            if r > worst:
                worst, at = r, q
        out.append(CheckResult.from_bound(
            "model.gravity_gradient", measured=worst, bound=IDENTITY_TOL, sense="<=",
            equation="g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))",
            details={**base, "metric": "max |∂g/∂q − (∂g/∂q)ᵀ| (no potential given: "
                     "integrability test)", "at": _where(plant, at)}))

    return out


def _christoffel(plant: Plant, pts: list[np.ndarray], base: Base,
                   rng: np.random.Generator) -> list[CheckResult]:
    """``model.christoffel``, ``model.coriolis_vector`` of ``matrices`` specs."""
    out: list[CheckResult] = []
    if plant.kind == "matrices" and not plant.symbolic.C_is_christoffel:
        worst_m, worst_v, at, atd = 0.0, 0.0, pts[0], np.zeros(plant.n)
        for q in pts:
            qd = rng.normal(size=plant.n)
            C, Cc = plant.C(q, qd), plant.C_christoffel(q, qd)
            scale = max(1.0, float(np.abs(Cc).max()))
            rm = float(np.abs(C - Cc).max() / scale)
            rv = float(np.abs((C - Cc) @ qd).max() / max(1.0, float(np.abs(Cc @ qd).max())))
            if rv > worst_v:
                at, atd = q, qd
            worst_m, worst_v = max(worst_m, rm), max(worst_v, rv)
        out.append(CheckResult.from_bound(
            "model.christoffel", measured=worst_m, bound=IDENTITY_TOL, sense="<=",
            equation="C from Christoffel symbols of the printed M (Pérez Méndez 2022, eq. (2.17))",
            details={**base, "metric": "max |C − C_christoffel| / max(1, |C_christoffel|)"}))
        out.append(CheckResult.from_bound(
            "model.coriolis_vector", measured=worst_v, bound=IDENTITY_TOL, sense="<=",
            equation="C(q, q̇) q̇ equals the Christoffel C q̇ (Pérez Méndez 2022, eq. (2.16))",
            details={**base, "metric": "max |(C − C_christoffel) q̇| / max(1, |C_christoffel q̇|)",
                     "at": _where(plant, at, atd)}))
    return out


def _mechanical(spec: object) -> bool:
    from ctrlcheck.spec import Spec

    assert isinstance(spec, Spec)
    return spec.model.plant.kind != "linear"


from ctrlcheck.verify.registry import CheckContext, register  # noqa: E402


@register("model", applies=_mechanical, order=10)
def model_family(ctx: CheckContext) -> list[CheckResult]:
    """Model properties: M symmetric PD, Ṁ − 2C skew-symmetric, g = ∂U/∂q.

    Parameters
    ----------
    ctx
        The check context (spec, model, options).

    Returns
    -------
    list of CheckResult
        The ``model.*`` results (`check_model`).
    """
    plant = ctx.model
    assert isinstance(plant, Plant)
    return check_model(plant)
