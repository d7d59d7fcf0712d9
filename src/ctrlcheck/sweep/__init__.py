"""Monte Carlo robustness sweeps: sample the plant and the initial state, simulate, count.

``run_sweep(spec, plant, "lqr", samples=10_000, seed=0)`` draws each sample's
parameters from their ``range:`` (uniform, or the parameter's ``distribution:``) and its
initial state from ``task.initial_range:``, simulates the task with the compiled batch
simulator, checks every requirement (the spec's ``verify:`` thresholds on the
``simulate.*`` indices, plus the linear certificate of a state feedback at the sample's
parameters) and reports the success rate with its Wilson (1927) interval, per
requirement and overall, the worst samples and the most influential parameters.

Chunks of samples run on a thread pool, a `distributed.LocalCluster` or an existing
Dask cluster with identical results (`ctrlcheck.sweep.engine`). The layer sits between
`ctrlcheck.report` (which shows its figures) and `ctrlcheck.simulate`.
"""

from __future__ import annotations

import time
from collections.abc import Mapping

from ctrlcheck.model import LinearModel, Plant
from ctrlcheck.spec import Spec
from ctrlcheck.sweep.engine import Progress, SweepPlan, execute, plan_sweep, prime
from ctrlcheck.sweep.result import SweepResult
from ctrlcheck.sweep.scheduler import CONNECT_TIMEOUT, WORKER_TIMEOUT
from ctrlcheck.sweep.stats import spearman, wilson_interval


def run_sweep(spec: Spec, plant: Plant | LinearModel, controller: str, *, samples: int,
              seed: int = 0, scheduler: str = "auto", chunk: int | None = None,
              workers: int | None = None,
              ranges: Mapping[str, tuple[float, float]] | None = None,
              duration: float | None = None, linear: bool = True,
              progress: Progress | None = None, connect_timeout: float = CONNECT_TIMEOUT,
              worker_timeout: float = WORKER_TIMEOUT) -> SweepResult:
    """Run a Monte Carlo sweep of controller ``controller`` on the spec's task.

    Parameters
    ----------
    spec, plant
        The spec and its derived plant.
    controller
        Name of a spec controller.
    samples, seed
        Number of samples; seed of their per-sample random streams.
    scheduler, chunk, workers
        Where the chunks run (see `ctrlcheck.sweep.engine.execute`); the results do
        not depend on them.
    ranges, duration, linear
        See `ctrlcheck.sweep.engine.plan_sweep`.
    progress
        ``progress(done, total, passed)`` after each chunk.
    connect_timeout, worker_timeout
        Longest waits (s) for a Dask scheduler and for its first worker
        (`ctrlcheck.sweep.scheduler`).

    Returns
    -------
    SweepResult
    """
    t0 = time.perf_counter()
    plan = plan_sweep(spec, plant, controller, samples=samples, seed=seed, ranges=ranges,
                      duration=duration, linear=linear)
    if isinstance(plant, Plant):
        prime(spec, plant)
    parts, ex = execute(plan, scheduler=scheduler, chunk=chunk, workers=workers,
                        progress=progress, connect_timeout=connect_timeout,
                        worker_timeout=worker_timeout)
    return SweepResult.gather(plan, parts, ex, time.perf_counter() - t0)


__all__ = ["SweepPlan", "SweepResult", "run_sweep", "spearman", "wilson_interval"]
