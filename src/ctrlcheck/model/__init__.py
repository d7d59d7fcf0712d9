"""Model stage: `Spec` -> `Plant` (M, C, g compiled) or `LinearModel`."""

from __future__ import annotations

from ctrlcheck.model import cache
from ctrlcheck.model.derive import SymbolicLinear, SymbolicModel, derive_symbolic
from ctrlcheck.model.plant import LinearModel, Plant
from ctrlcheck.spec import Spec

__all__ = ["LinearModel", "Plant", "SymbolicLinear", "SymbolicModel", "derive_plant",
           "derive_symbolic"]


def derive_plant(spec: Spec, *, use_cache: bool = True) -> Plant | LinearModel:
    """Derive (or load from the cache) the model of ``spec`` and compile it.

    Parameters
    ----------
    spec
        A validated spec (`ctrlcheck.spec.load_spec`).
    use_cache
        Read and write the on-disk cache of symbolic models (keyed by the
        spec's content hash).

    Returns
    -------
    Plant or LinearModel
        `LinearModel` for ``kind: linear`` specs, `Plant` otherwise.
    """
    from ctrlcheck.model.rigid import chain_plant, uses_chain

    if uses_chain(spec):  # numeric rigid-body backend: nothing symbolic to derive or cache
        return chain_plant(spec)  # type: ignore[no-any-return]
    sym: SymbolicModel | SymbolicLinear
    if use_cache and cache.enabled():
        sym = cache.load_or_derive(cache.cache_key(spec.text), lambda: derive_symbolic(spec))
    else:
        sym = derive_symbolic(spec)
    if isinstance(sym, SymbolicLinear):
        return LinearModel.from_symbolic(spec.name, sym, spec.nominal)
    plant = Plant.from_symbolic(spec.name, sym, spec.nominal)
    if plant.constrained:
        _check_home(spec, plant)
    _check_inertia(spec, plant)
    return plant


def _check_inertia(spec: Spec, plant: Plant) -> None:
    """M(q) must be finite and positive definite at ``home`` and every operating point.

    A singular M (a zero mass, a massless link, a degenerate parametrization) has no forward
    dynamics there: linearization and simulation would divide by zero. The test is the
    smallest eigenvalue of the symmetric part against 1e-10 times the largest, the same
    condition-number bound the plant uses for singular configurations.
    """
    import numpy as np

    from ctrlcheck.errors import ModelError, SpecError

    points: list[tuple[tuple[str | int, ...], str, dict[str, object]]] = [
        (("plant",), "home", {})]
    for name, op in spec.model.operating_points.items():
        points.append((("operating_points", name), f"operating point {name!r}",
                       dict(op.coordinates)))
    issues = []
    for path, label, coords in points:
        q = (plant.home()[list(plant.independent_indices)] if plant.constrained
             else np.zeros(plant.n))
        try:
            for c, v in coords.items():
                if c in plant.coordinates:
                    q[plant.coordinates.index(c)] = spec.value(path + ("coordinates", c), v)
            with np.errstate(all="ignore"):
                M = np.asarray(plant.M(q), dtype=float)
                g = np.asarray(plant.g(q), dtype=float)
        except (ModelError, SpecError, ValueError, ArithmeticError, np.linalg.LinAlgError):
            continue  # reported where that point is used, with its own message
        if not (np.all(np.isfinite(M)) and np.all(np.isfinite(g))):
            issues.append(spec.issue(path, f"the inertia matrix M or the gravity vector g is "
                                     f"not finite at {label} in double precision",
                                     "use SI units with moderate magnitudes (a parameter "
                                     "overflows)"))
            continue
        lam = np.linalg.eigvalsh((M + M.T) / 2)
        if not lam[0] > 1e-10 * max(abs(lam[-1]), 1e-300):
            kind = "singular" if abs(lam[0]) <= 1e-10 * max(abs(lam[-1]), 1e-300) else "indefinite"
            issues.append(spec.issue(path, f"the inertia matrix M is not positive definite at "
                                     f"{label} ({kind}: the accelerations cannot be solved for "
                                     f"there; eigenvalues {', '.join(f'{v:.3g}' for v in lam)})",
                                     "check for zero or negative masses and inertias, and for a "
                                     "coordinate that moves nothing"))
    if issues:
        raise SpecError(issues)


def _check_home(spec: Spec, plant: Plant) -> None:
    """``home`` must satisfy the constraints and be a regular (non-singular) configuration."""
    import numpy as np

    from ctrlcheck.errors import ModelError

    home = plant.home()
    residual = plant.compiled.gamma(home, plant.parameter_vector) if plant.compiled.gamma else []
    res = float(np.abs(np.asarray(residual, dtype=float)).max(initial=0.0))
    scale = max(1.0, float(np.abs(home).max(initial=0.0)))
    if res > 1e-6 * scale:
        raise spec.error(("plant", "home"), f"home does not satisfy the constraints (largest "
                         f"residual {res:.3g}); give a configuration of the assembled mechanism")
    try:
        plant.solve_configuration(home[list(plant.independent_indices)])
    except ModelError as exc:
        raise spec.error(("plant", "home"), f"{exc}",
                         "choose a home away from the singularity (the dependent coordinates "
                         "must be determined by the independent ones there)") from None
