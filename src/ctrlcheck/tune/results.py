"""What a performance-tuning run returns, and how its gains and results are written out.

`Evaluation` (one gain set measured), `PerformanceDesign` (a finished run), which
conditions are constraints of a run (`is_constraint`), the spec fields of a gain set
(`gains_fields`, `rounded`) and the JSON summary (`summary`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.tune.objective import Objective
from ctrlcheck.verify.pid_conditions import Gains
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]
Kind = Literal["pd", "pid", "pid_tanh"]
ConstraintMode = Literal["certified", "local"]

#: checks that do not depend on the gains (reported, never constraints)
GAIN_FREE = frozenset({"friction_model"})
#: conditions Pérez Méndez 2022, §3.5.2 does not prove for the hyperbolic PID (always
#: inconclusive): not applicable, so not constraints
TANH_UNPROVED = frozenset({"kp_condition", "kv_condition", "lyapunov_decrease",
                           "task_in_region"})
#: the only conditions of ``constraints="local"``
LOCAL_CONDITIONS = frozenset({"gains_positive_definite", "local_linearization"})


def is_constraint(kind: str, constraints: str, check_id: str) -> bool:
    """Whether a condition of `check_pid` is a constraint of a run.

    Parameters
    ----------
    kind
        ``pd``, ``pid`` or ``pid_tanh``.
    constraints
        ``certified`` or ``local``.
    check_id
        The condition's check id (its last component decides).

    Returns
    -------
    bool
        False for `GAIN_FREE` checks, for `TANH_UNPROVED` ones of the hyperbolic PID
        and, with ``local``, for all but `LOCAL_CONDITIONS`.
    """
    short = check_id.rsplit(".", 1)[-1]
    if short in GAIN_FREE:
        return False
    if kind == "pid_tanh" and short in TANH_UNPROVED:
        return False
    return constraints != "local" or short in LOCAL_CONDITIONS


@dataclass(frozen=True)
class Evaluation:
    """One gain set: its indices (worst over the vertices), conditions and objective.

    Attributes
    ----------
    gains
        The gain set.
    indices
        Every index of `ctrlcheck.tune.objective.INDICES`, worst over the runs.
    per_coordinate
        settling, overshoot, sse, effort, peak_command, peak_effort per coordinate.
    objective
        The objective's value.
    conditions
        Results of `check_pid` (with the task checks once fully evaluated).
    violation
        Sum of the relative constraint violations (0: feasible).
    ok
        Every run finished and every index is finite.
    """

    gains: Gains
    indices: dict[str, float]
    per_coordinate: dict[str, list[float]]
    objective: float
    conditions: tuple[CheckResult, ...]
    violation: float
    ok: bool

    @property
    def feasible(self) -> bool:
        """Every constraint holds and every run finished."""
        return self.ok and self.violation == 0.0


@dataclass(frozen=True)
class PerformanceDesign:
    """The outcome of `tune_performance`.

    Attributes
    ----------
    kind, controller, objective, constraints, robust, seed
        The run's settings.
    best, baseline
        The tuned gains and the spec's (None when the spec has no such controller),
        both re-simulated at the default tolerance.
    vertices, friction_scale
        Parameter sets and dry-friction factors every index is the worst over.
    evaluations, generations, wall_s, simulate_s
        Simulations run, generations done, wall time and time simulating (s).
    substeps, sample_time, duration
        RK4 substeps per period of the final simulation, h and T (s).
    bounds
        Search box per gain label (lower, upper).
    archive
        (indices, feasible) of every evaluation (the Pareto cloud).
    """

    kind: Kind
    controller: str
    objective: Objective
    constraints: ConstraintMode
    robust: bool
    seed: int
    best: Evaluation
    baseline: Evaluation | None
    vertices: tuple[dict[str, float], ...]
    friction_scale: tuple[float, ...]
    evaluations: int
    generations: int
    wall_s: float
    simulate_s: float
    substeps: int
    sample_time: float
    duration: float
    bounds: dict[str, tuple[list[float], list[float]]]
    archive: tuple[tuple[dict[str, float], bool], ...] = field(default=(), repr=False)


def gains_fields(g: Gains) -> dict[str, Any]:
    """Return the spec fields of a gain set (diagonals, 6 significant digits).

    Parameters
    ----------
    g
        The gains.

    Returns
    -------
    dict
        ``Kp``, ``Kv`` (and ``Ki``, ``alpha``) as written in a spec.
    """
    def diag(K: Array) -> list[float]:
        return [float(f"{v:.6g}") for v in np.diag(K)]

    out: dict[str, Any] = {"Kp": diag(g.Kp), "Kv": diag(g.Kv)}
    if g.Ki is not None:
        out["Ki"] = diag(g.Ki)
    if g.alpha is not None:
        out["alpha"] = float(f"{g.alpha:.6g}")
    return out


def rounded(g: Gains) -> Gains:
    """Round the gains as `gains_fields` writes them (what --write stores).

    Parameters
    ----------
    g
        The gains.

    Returns
    -------
    Gains
        The same gains with 6 significant digits.
    """
    f = gains_fields(g)
    return Gains(g.name, g.kind, np.diag(f["Kp"]), np.diag(f["Kv"]),
                 np.diag(f["Ki"]) if "Ki" in f else None, f.get("alpha"), g.lyapunov_alpha,
                 g.gravity_compensation)


def summary(d: PerformanceDesign) -> dict[str, Any]:
    """JSON-ready summary of a design.

    Parameters
    ----------
    d
        The finished design.

    Returns
    -------
    dict
        Settings, the tuned and the baseline evaluations, timing.
    """
    def ev(e: Evaluation | None) -> Any:
        if e is None:
            return None
        return {"gains": gains_fields(e.gains), "objective": e.objective,
                "indices": e.indices, "per_coordinate": e.per_coordinate,
                "feasible": e.feasible, "violation": e.violation,
                "conditions": [r.to_dict() for r in e.conditions]}

    return {"kind": d.kind, "controller": d.controller, "objective": d.objective.text,
            "constraints": d.constraints, "robust": d.robust, "seed": d.seed,
            "vertices": list(d.vertices), "friction_scale": list(d.friction_scale),
            "evaluations": d.evaluations,
            "generations": d.generations, "sample_time": d.sample_time,
            "duration": d.duration, "substeps": d.substeps,
            "tuned": ev(d.best), "baseline": ev(d.baseline),
            "timing": {"wall_s": d.wall_s, "simulate_s": d.simulate_s}}


def applicable(d: PerformanceDesign, r: CheckResult) -> bool:
    """Whether a condition of the result was a constraint of the design.

    Parameters
    ----------
    d
        The design.
    r
        One of its conditions.

    Returns
    -------
    bool
        False for gain-free checks, unproved ones (hyperbolic PID) and, with
        ``constraints="local"``, all but the local ones.
    """
    return is_constraint(d.kind, d.constraints, r.check_id)


def values_of(evs: Sequence[Evaluation], name: str) -> Array:
    """One index over several evaluations.

    Parameters
    ----------
    evs
        Evaluations.
    name
        Index name.

    Returns
    -------
    numpy.ndarray
        The index of each evaluation.
    """
    return np.array([e.indices[name] for e in evs])


__all__ = ["GAIN_FREE", "LOCAL_CONDITIONS", "TANH_UNPROVED", "ConstraintMode", "Evaluation",
           "Kind", "PerformanceDesign", "applicable", "gains_fields", "is_constraint", "rounded",
           "summary", "values_of"]
