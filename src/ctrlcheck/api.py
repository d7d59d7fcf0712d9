"""The Python API: what ``import ctrlcheck`` offers a notebook or a script.

The top library layer (below `ctrlcheck.cli` only): each function is a thin,
typed wrapper over one stage, so a script can do what the CLI does and hand
the results to other tools::

    import control, ctrlcheck
    spec = ctrlcheck.load("specs/cart-pole.yaml")
    sys = ctrlcheck.linearize(spec).to_control()      # python-control StateSpace
    K, S, E = control.lqr(sys, Q, R)
    record = ctrlcheck.verify("specs/cart-pole.yaml", only=["closed_loop.*"])

`ctrlcheck/__init__.py` imports this module lazily (on first attribute
access), so ``import ctrlcheck`` stays cheap.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

from ctrlcheck.linearize import StateSpace
from ctrlcheck.model import LinearModel, Plant
from ctrlcheck.spec import Spec
from ctrlcheck.verify.outcome import RunRecord

__all__ = ["Model", "RunRecord", "Spec", "StateSpace", "derive", "linearize", "load",
           "simulate", "verify"]

#: A derived model: `Plant` (mechanical: ``M(q)``, ``C(q, qd)``, ``g(q)``,
#: ``forward_dynamics(q, qd, u)``) or `LinearModel` (``kind: linear`` specs).
Model = Plant | LinearModel


def _spec(spec: Spec | str | Path) -> Spec:
    return spec if isinstance(spec, Spec) else load(spec)


def load(path: str | Path) -> Spec:
    """Read and validate a plant spec.

    Parameters
    ----------
    path
        A YAML spec file.

    Returns
    -------
    Spec
        The validated spec (``.model`` is the pydantic model, ``.nominal`` the
        parameter values, ``.sha256`` the content hash).

    Raises
    ------
    ctrlcheck.errors.SpecError
        Every problem of the file at once, each with ``file:line:column``.
    """
    from ctrlcheck.spec import load_spec

    return load_spec(path)


def derive(spec: Spec | str | Path, *, use_cache: bool = True) -> Model:
    """Derive the equations of motion of a spec and compile them.

    Parameters
    ----------
    spec
        A spec (or the path of one).
    use_cache
        Reuse the on-disk cache of symbolic models (keyed by the spec's hash).

    Returns
    -------
    Model
        A `Plant` with ``M(q)``, ``C(q, qd)``, ``g(q)`` and
        ``forward_dynamics(q, qd, u)`` (SI units, radians), or a `LinearModel`
        (``A``, ``B``, ``C``, ``D``) for ``kind: linear`` specs.
    """
    from ctrlcheck.model import derive_plant

    return derive_plant(_spec(spec), use_cache=use_cache)


def linearize(spec: Spec | str | Path, point: str = "home", *,
              coordinates: str = "auto") -> StateSpace:
    """Linearize a spec about a named operating point (exact Jacobians).

    Parameters
    ----------
    spec
        A spec (or the path of one).
    point
        Operating point name (``home`` is always defined).
    coordinates
        ``q`` (states q, q̇ of the spec's coordinates), ``outputs`` (the spec's
        outputs, when they form a change of coordinates; Alvarado, Campa &
        Ollervides, eq. (14)) or ``auto`` (outputs when they do, else q: what
        ``ctrlcheck linearize`` and ``ctrlcheck tune`` use).

    Returns
    -------
    StateSpace
        ``A``, ``B``, ``C``, ``D`` with state and input names;
        ``.to_control()`` gives a python-control ``StateSpace``.

    Raises
    ------
    ctrlcheck.errors.LinearizationError
        ``coordinates`` is not one of the three, or ``point`` is not an equilibrium.
    """
    from ctrlcheck.errors import LinearizationError
    from ctrlcheck.linearize import linearize as _linearize

    if coordinates not in ("auto", "q", "outputs"):
        raise LinearizationError(f"coordinates must be 'auto', 'q' or 'outputs'; found "
                                 f"{coordinates!r}")
    s = _spec(spec)
    ss = _linearize(derive(s), s, point=point)
    if coordinates == "outputs" or (coordinates == "auto" and ss.T is not None):
        return ss.in_output_coordinates()
    return ss


def verify(path: str | Path, *, only: Iterable[str] | str = ()) -> RunRecord:
    """Run every check of a spec, as ``ctrlcheck verify`` does.

    Parameters
    ----------
    path
        A spec file.
    only
        Glob patterns of check ids to run (e.g. ``"closed_loop.*"``).

    Returns
    -------
    RunRecord
        ``.outcomes`` (each a `CheckResult` with the spec's expectation
        applied), ``.counts()``, ``.exit_code`` and ``.to_dict()``.


    Raises
    ------
    ctrlcheck.errors.SpecError
        The spec is malformed, or a ``verify:`` key matches no check of it (checks that
        merely fail never raise: their verdicts are in the record).
    """
    from ctrlcheck.pipeline import RunOptions, run

    patterns = (only,) if isinstance(only, str) else tuple(only)
    return run(path, RunOptions(only=patterns, command="ctrlcheck.verify()"))


def simulate(spec: Spec | str | Path, controller: str | None = None, **options: Any) -> Any:
    """Simulate the nonlinear plant in closed loop with one of the spec's controllers.

    Parameters
    ----------
    spec
        A spec (or the path of one).
    controller
        Controller name (None: open loop with zero input).
    **options
        Passed to `ctrlcheck.simulate.simulate` (``duration``, ``initial``,
        ``target``, ``sample_time``, ``friction``, ``measurement``, ...).

    Returns
    -------
    ctrlcheck.simulate.Trajectory
        Samples ``t``, ``q``, ``qd``, ``u``, metrics; ``.to_pandas()`` gives a
        DataFrame when pandas is installed.


    Raises
    ------
    ctrlcheck.errors.PkgError
        A `SpecError` for a malformed spec; the simulate stage's error (an unknown
        controller, a bad horizon, ...) otherwise.
    """
    from ctrlcheck.simulate import simulate as _simulate

    s = _spec(spec)
    return _simulate(derive(s), s, controller, **options)
