"""A finished sweep: per-sample arrays in sample order, and what is reported of them."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.sweep.engine import ChunkResult, Execution, SweepPlan
from ctrlcheck.sweep.requirements import margins
from ctrlcheck.sweep.stats import spearman, wilson_interval

Array = NDArray[np.float64]
#: how many of the worst samples the summary lists
WORST = 10


def _num(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def _relative(plan: SweepPlan, margin: Array, bounds: Array) -> Array:
    """Return margin / |bound| (the margin itself for a zero bound).

    A run that stopped early is −inf on ``completed`` and NaN elsewhere (its indices do not
    describe the task).
    """
    scale = np.where(np.isfinite(bounds) & (bounds != 0), np.abs(bounds), 1.0)
    rel = margin / scale
    for c, r in enumerate(plan.requirements):
        if r.kind == "completed":
            # pass/fail only: a completed run says nothing about how close it came
            rel[:, c] = np.where(margin[:, c] < 0, -np.inf, np.inf)
    return rel


def _worst_relative(plan: SweepPlan, margin: Array, bounds: Array) -> Array:
    rel = _relative(plan, margin, bounds)
    rel = np.where(np.isnan(rel), -np.inf, rel)
    w = rel.min(axis=1) if rel.shape[1] else np.zeros(len(rel))
    out: Array = np.where(np.isfinite(w), w, np.where(w > 0, math.nan, -np.inf))
    return out


@dataclass(frozen=True)
class SweepResult:
    """Every sample of a sweep (rows in sample order) and its verdicts.

    Attributes
    ----------
    names
        Column names of ``values``: sampled parameters, then initial-state entries.
    values
        The drawn values (samples × names).
    measured, bounds, margin, passed
        Per sample (rows) and requirement (columns, as ``plan.requirements``).
    worst_margin
        Per sample: the smallest margin relative to its bound (margin / |bound|, or the
        margin itself when the bound is 0); NaN when a run stopped early. Negative:
        the sample misses a requirement.
    """

    plan: SweepPlan
    names: tuple[str, ...]
    values: Array
    measured: Array
    bounds: Array
    margin: Array
    passed: NDArray[np.bool_]
    worst_margin: Array
    timing: dict[str, Any] = field(default_factory=dict)
    #: (start, stop, reason) of the sample ranges that did not run (their workers were
    #: lost beyond Dask's retries); their rows are NaN and never pass
    missing: tuple[tuple[int, int, str], ...] = ()

    @classmethod
    def gather(cls, plan: SweepPlan, parts: list[ChunkResult], execution: Execution,
               wall_s: float) -> SweepResult:
        """Concatenate chunks (already in sample order) and compute the verdicts."""
        values = np.concatenate([p.values for p in parts])
        measured = np.concatenate([p.measured for p in parts])
        bounds = np.concatenate([p.bounds for p in parts])
        m, ok = margins(plan.requirements, measured, bounds)
        worst = _worst_relative(plan, m, bounds)
        sim = float(sum(p.simulate_s for p in parts))
        per_worker = sim / max(execution.workers, 1)
        compute = wall_s - execution.startup_s - execution.shutdown_s
        timing = {
            "scheduler": execution.scheduler, "workers": execution.workers,
            "chunks": len(parts), "chunk_size": max(p.stop - p.start for p in parts),
            "wall_s": round(wall_s, 4), "startup_s": round(execution.startup_s, 4),
            "shutdown_s": round(execution.shutdown_s, 4),
            "chunk_compute_s": round(sim, 4),
            # wall time beyond the chunks' own compute time spread over the workers
            "scheduling_overhead_s": round(compute - per_worker, 4),
            "samples_per_s": round(plan.samples / wall_s, 2) if wall_s > 0 else None,
            # without starting and closing a LocalCluster (what a long-lived cluster sees)
            "samples_per_s_excluding_startup": round(plan.samples / compute, 2)
            if compute > 0 else None,
            "processes": len({p.pid for p in parts if p.pid >= 0}),
            # throughput on a shared machine depends on what else runs there
            "load_average_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg")
            else None,
        }
        names = tuple(d.name for d in plan.parameters + plan.initial)
        return cls(plan, names, values, measured, bounds, m, ok, worst, timing,
                   tuple(execution.missing))

    @property
    def completed(self) -> int:
        """Number of samples that ran (the requested ones minus the missing)."""
        return self.count - sum(b - a for a, b, _ in self.missing)

    # ------------------------------------------------------------------ statistics
    @property
    def count(self) -> int:
        """Number of samples."""
        return len(self.values)

    @property
    def all_passed(self) -> NDArray[np.bool_]:
        """Per sample: every requirement met."""
        out: NDArray[np.bool_] = np.asarray(self.passed.all(axis=1), dtype=bool)
        return out

    def success_rate(self) -> tuple[float, tuple[float, float]]:
        """(fraction of samples meeting every requirement, Wilson 95 % interval)."""
        k = int(self.all_passed.sum())
        return k / self.count, wilson_interval(k, self.count)

    def influence(self) -> dict[str, float]:
        """Spearman ρ of each sampled quantity with the worst relative margin."""
        return {n: spearman(self.values[:, j], self.worst_margin)
                for j, n in enumerate(self.names)}

    def most_influential(self, k: int = 2) -> list[str]:
        """Return the ``k`` quantities with the largest |ρ| (ties: spec order)."""
        inf = self.influence()
        return sorted(inf, key=lambda n: (-abs(inf[n]), self.names.index(n)))[:k]

    def worst(self, k: int = WORST) -> list[dict[str, Any]]:
        """Return the ``k`` samples with the smallest relative margin (a failed run first)."""
        key = np.where(np.isnan(self.worst_margin), -np.inf, self.worst_margin)
        ran = np.ones(self.count, dtype=bool)
        for a, b, _ in self.missing:
            ran[a:b] = False  # a sample that did not run is not a worst case
        order = [i for i in np.lexsort((np.arange(self.count), key)) if ran[i]][:k]
        out = []
        reqs = self.plan.requirements
        for i in order:
            row = self.margin[i]
            rel = _relative(self.plan, self.margin[i:i + 1], self.bounds[i:i + 1])[0]
            c = int(np.argmin(np.where(np.isnan(rel), -np.inf, rel)))
            out.append({"sample": int(i),
                        "parameters": {n: float(self.values[i, j])
                                       for j, n in enumerate(self.names)},
                        "check_id": reqs[c].check_id, "margin": _num(float(row[c])),
                        "measured": _num(float(self.measured[i, c])),
                        "bound": _num(float(self.bounds[i, c]))})
        return out

    # ------------------------------------------------------------------ outputs
    def summary(self) -> dict[str, Any]:
        """Return the JSON summary (``timing`` is the only part that depends on the scheduler)."""
        rate, ci = self.success_rate()
        reqs: dict[str, Any] = {}
        for c, r in enumerate(self.plan.requirements):
            k = int(self.passed[:, c].sum())
            reqs[r.check_id] = {"success_rate": k / self.count,
                                "ci95": list(wilson_interval(k, self.count)),
                                "passed": k, **{key: v for key, v in r.to_dict().items()
                                                if key != "check_id"}}
        return {
            "spec": self.plan.spec_path, "controller": self.plan.controller,
            "samples": self.count, "seed": self.plan.seed,
            # requested vs run: a missing sample counts as failing every requirement
            "requested": self.count, "completed": self.completed,
            "missing": [{"start": a, "stop": b, "samples": b - a, "reason": r}
                        for a, b, r in self.missing],
            "success_rate": rate,
            "ci95": list(ci), "passed": int(self.all_passed.sum()),
            "requirements": reqs, "worst": self.worst(),
            "influence": {n: round(v, 12) for n, v in self.influence().items()},
            "sampled": [d.describe() for d in self.plan.parameters + self.plan.initial],
            "duration_s": self.plan.duration, "substeps": self.plan.substeps,
            "interval": "Wilson (1927) score interval, 95 %",
            "timing": dict(self.timing),
        }

    def to_csv(self) -> str:
        """One row per sample: index, drawn values, per requirement measured and margin."""
        cols = ["sample", *self.names]
        for r in self.plan.requirements:
            cols += [r.check_id, f"{r.check_id}:margin"]
        cols.append("passed")
        lines = [",".join(cols)]

        def f(x: float) -> str:
            return repr(float(x)) if math.isfinite(x) else "nan"

        for i in range(self.count):
            row = [str(i), *(f(v) for v in self.values[i])]
            for c in range(len(self.plan.requirements)):
                row += [f(self.measured[i, c]), f(self.margin[i, c])]
            row.append("1" if self.all_passed[i] else "0")
            lines.append(",".join(row))
        return "\n".join(lines) + "\n"


__all__ = ["SweepResult"]
