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
    sym: SymbolicModel | SymbolicLinear | None = None
    key = cache.cache_key(spec.text)
    if use_cache and cache.enabled():
        sym = cache.load(key)
    if not isinstance(sym, SymbolicModel | SymbolicLinear):
        sym = derive_symbolic(spec)
        if use_cache and cache.enabled():
            cache.store(key, sym)
    if isinstance(sym, SymbolicLinear):
        return LinearModel.from_symbolic(spec.name, sym, spec.nominal)
    plant = Plant.from_symbolic(spec.name, sym, spec.nominal)
    if plant.constrained:
        _check_home(spec, plant)
    _check_regular(spec, plant)
    return plant


def _check_regular(spec: Spec, plant: Plant) -> None:
    """M(q) at home must be finite and positive definite (else nothing downstream can run)."""
    import numpy as np

    from ctrlcheck.errors import ModelError

    try:
        home = plant.home()
        q = home[list(plant._indep_idx)] if plant.constrained else home
        with np.errstate(all="ignore"):
            M = np.asarray(plant.M(q), dtype=float)
            g = np.asarray(plant.g(q), dtype=float)
    except (ModelError, ArithmeticError, ValueError, np.linalg.LinAlgError):
        return  # reported by the checks (e.g. a constrained home, already checked)
    if not (np.isfinite(M).all() and np.isfinite(g).all()):
        raise spec.error(("parameters",), "M(q) or g(q) at home is not finite in double "
                         f"precision (largest |M| entry {np.nanmax(np.abs(M)):.3g})",
                         "use SI units with moderate magnitudes (a parameter overflows)")
    with np.errstate(all="ignore"):
        eig = np.linalg.eigvalsh((M + M.T) / 2)
    if not eig.min() > 1e-12 * max(1.0, float(np.abs(eig).max())):
        raise spec.error(("plant",), f"the inertia matrix M(q) is singular at home (smallest "
                         f"eigenvalue {eig.min():.3g}): the accelerations cannot be solved "
                         "for there", "check the kinetic energy, or choose another home")


def _check_home(spec: Spec, plant: Plant) -> None:
    """``home`` must satisfy the constraints and be a regular (non-singular) configuration."""
    import numpy as np

    from ctrlcheck.errors import ModelError

    home = plant.home()
    residual = plant._fn.gamma(home, plant.parameter_vector) if plant._fn.gamma else []
    res = float(np.abs(np.asarray(residual, dtype=float)).max(initial=0.0))
    scale = max(1.0, float(np.abs(home).max(initial=0.0)))
    if res > 1e-6 * scale:
        raise spec.error(("plant", "home"), f"home does not satisfy the constraints (largest "
                         f"residual {res:.3g}); give a configuration of the assembled mechanism")
    try:
        plant.solve_configuration(home[list(plant._indep_idx)])
    except ModelError as exc:
        raise spec.error(("plant", "home"), f"{exc}",
                         "choose a home away from the singularity (the dependent coordinates "
                         "must be determined by the independent ones there)") from None
