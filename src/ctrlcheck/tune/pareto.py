"""Trade-off between settling time and peak effort: ε-constraint runs and a deterministic SVG.

Each point of the front minimizes the settling time subject to the tuning constraints
and a peak command of at most ε times the effort limit, for ε evenly spaced in
[ε_min, 1] (the ε-constraint method, Haimes, Lasdon & Wismer 1971). The points every
run evaluated are filtered for the non-dominated ones too, so the front is sampled
between the ε levels as well. The plot and report page: `ctrlcheck.report.pareto`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ctrlcheck.model import Plant
from ctrlcheck.spec import Spec
from ctrlcheck.tune.objective import parse_objective
from ctrlcheck.tune.pid import tune_performance
from ctrlcheck.tune.results import ConstraintMode, Evaluation, Kind, gains_fields

X_INDEX, Y_INDEX = "settling", "effort"


@dataclass(frozen=True)
class ParetoFront:
    """Non-dominated (settling, effort) points, the ε levels and every feasible point seen.

    Attributes
    ----------
    x, y
        Index names of the two axes (``settling``, ``effort``).
    points
        The ε-constraint optima that are non-dominated: ε, both indices, gains.
    levels
        The ε levels run.
    cloud
        Non-dominated (x, y) of every feasible evaluation.
    """

    x: str
    y: str
    points: list[dict[str, Any]]
    levels: list[float]
    cloud: list[tuple[float, float]]


def non_dominated(pts: Sequence[tuple[float, float]]) -> list[int]:
    """Return the indices of the points no other point beats in both coordinates.

    Parameters
    ----------
    pts
        (x, y) pairs, both minimized.

    Returns
    -------
    list of int
        Indices of the non-dominated points, by increasing x.
    """
    order = sorted(range(len(pts)), key=lambda i: (pts[i][0], pts[i][1]))
    keep: list[int] = []
    best_y = np.inf
    for i in order:
        if pts[i][1] < best_y:
            keep.append(i)
            best_y = pts[i][1]
    return keep


def pareto_front(spec: Spec, plant: Plant, *, kind: Kind, controller: str,
                 constraints: ConstraintMode, robust: bool, seed: int, points: int,
                 maxiter: int = 12, popsize: int = 8, eps_min: float = 0.3,
                 archive: Sequence[tuple[dict[str, float], bool]] = (),
                 start: Sequence[Evaluation] = (),
                 progress: Callable[[int], None] | None = None) -> ParetoFront:
    """Sample the settling-time / peak-effort front with ``points`` ε-constraint runs.

    Parameters
    ----------
    archive
        (indices, feasible) of points evaluated before (e.g. by the main tuning run),
        added to the cloud the non-dominated filter sees.
    spec, plant, kind, controller, constraints, robust, seed
        As `ctrlcheck.tune.tune_performance`.
    points, eps_min
        Number of ε levels, evenly spaced in [eps_min, 1].
    maxiter, popsize
        Budget of each ε-constraint run (no polish).
    start
        Evaluations (e.g. the main run's result) whose gains seed every run's
        population; the runs go from ε = 1 down, each seeded with the previous optimum
        too, so a short run starts next to the front.
    progress
        Called with the number of runs done.

    Returns
    -------
    ParetoFront
        The front and the cloud of evaluated points.
    """
    obj = parse_objective(X_INDEX)
    levels = [float(v) for v in np.linspace(eps_min, 1.0, points)]
    cloud: list[tuple[float, float]] = [(a[X_INDEX], a[Y_INDEX]) for a, ok in archive if ok]
    runs: list[tuple[float, Evaluation]] = []
    seeds = [e.gains for e in start]
    for k, eps in enumerate(reversed(levels)):
        d = tune_performance(spec, plant, kind=kind, objective=obj, controller=controller,
                             constraints=constraints, robust=robust, seed=seed,
                             maxiter=maxiter, popsize=popsize, polish=False, effort_cap=eps,
                             start=seeds)
        cloud += [(a[X_INDEX], a[Y_INDEX]) for a, ok in d.archive
                  if ok and a[Y_INDEX] <= 1.0]
        if d.best.feasible:
            runs.append((eps, d.best))
            seeds = [*seeds[:len(start)], d.best.gains]
        if progress is not None:
            progress(k + 1)
    runs.reverse()
    cand = [(e.indices[X_INDEX], e.indices[Y_INDEX]) for _, e in runs]
    front = []
    for i in non_dominated(cand):
        eps, e = runs[i]
        front.append({"epsilon": eps, X_INDEX: e.indices[X_INDEX], Y_INDEX: e.indices[Y_INDEX],
                      "gains": gains_fields(e.gains), "indices": e.indices})
    # the cloud's own front (between the ε levels)
    cloud = [cloud[i] for i in non_dominated(cloud)] if cloud else []
    return ParetoFront(X_INDEX, Y_INDEX, front, levels, cloud)


__all__ = ["ParetoFront", "non_dominated", "pareto_front"]
