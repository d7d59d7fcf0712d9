"""Time of ``ctrlcheck tune --method pid`` (issue 15): wall and CPU, against one batch.

Rows, per spec (the Pelican arm, objective ``settling+0.1*effort``; the anthropomorphic
3-DOF arm, objective ``l2``; both with the certified conditions as constraints and the
default budget, ``TUNE_MAXITER`` generations, default 60, population 10 per gain):

* the tuning run (`ctrlcheck.tune.tune_performance`): wall time, process CPU time
  (every thread), simulations of the task and the time spent simulating;
* the baseline measured in the same run: one batch of simulations of one generation's
  size (population x friction cases) at the search tolerance, the unit the optimizer
  pays per generation. The ratio "tuning / batch" is the cost of a tuning run in
  generation-batches, which moves much less with the machine's load than the seconds.

The machine's load average is printed before and after: on a shared machine wall times
are upper bounds. Nothing here asserts a time.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

MAXITER = int(os.environ.get("TUNE_MAXITER", "60"))
POPSIZE = 10
CASES = (("specs/planar-2dof-arm.yaml", "settling+0.1*effort"),
         ("specs/anthropomorphic-3dof.yaml", "l2"))


def _load() -> str:
    a, b, c = os.getloadavg()
    return f"{a:.2f}, {b:.2f}, {c:.2f}"


def _batch(spec: Any, plant: Any, size: int) -> tuple[float, float]:
    """Wall and CPU time of one generation's batch (random gains inside the search box)."""
    import numpy as np

    from ctrlcheck.simulate import simulate_gains
    from ctrlcheck.tune.pid import SEARCH_TOL

    rng = np.random.default_rng(0)
    n = plant.n
    lim = np.asarray(plant.input_limits, float)
    gains = [{"Kp": np.diag(lim / np.pi * rng.uniform(0.1, 1.0, n)),
              "Kv": np.diag(lim / 30 * rng.uniform(0.05, 1.0, n)),
              "Ki": np.diag(lim / 100 * rng.uniform(0.01, 1.0, n))} for _ in range(size)]
    simulate_gains(plant, spec, "pid", gains[:2], tol=SEARCH_TOL, max_step=math.inf,
                   friction_scale=(1.0, 0.75))  # compile / load the kernel first
    w0, c0 = time.perf_counter(), time.process_time()
    simulate_gains(plant, spec, "pid", gains, tol=SEARCH_TOL, max_step=math.inf,
                   friction_scale=(1.0, 0.75))
    return time.perf_counter() - w0, time.process_time() - c0


def main() -> list[dict[str, Any]]:
    """Tune each case once; print and return the rows."""
    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec import load_spec
    from ctrlcheck.tune import parse_objective, tune_performance

    print(f"load average before: {_load()}; {MAXITER} generations, population {POPSIZE} "
          "per gain")
    rows = []
    for path, objective in CASES:
        spec = load_spec(ROOT / path)
        plant = derive_plant(spec)
        size = POPSIZE * 3 * plant.n
        bw, bc = _batch(spec, plant, size)
        w0, c0 = time.perf_counter(), time.process_time()
        d = tune_performance(spec, plant, kind="pid", objective=parse_objective(objective),
                             controller="pid", maxiter=MAXITER, popsize=POPSIZE)
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
        rows.append({"spec": Path(path).stem, "objective": objective, "wall_s": wall,
                     "cpu_s": cpu, "simulations": d.evaluations, "simulate_s": d.simulate_s,
                     "batch_size": size, "batch_wall_s": bw, "batch_cpu_s": bc,
                     "ratio_wall": wall / bw, "ratio_cpu": cpu / bc,
                     "feasible": d.best.feasible,
                     "settling_s": d.best.per_coordinate["settling"]})
    print(f"load average after: {_load()}")
    print(f"{'spec':24s} {'objective':20s} {'wall s':>7s} {'CPU s':>7s} {'sims':>6s} "
          f"{'batch':>5s} {'batch wall s':>12s} {'batch CPU s':>11s} {'tune/batch wall':>15s} "
          f"{'tune/batch CPU':>14s}")
    for r in rows:
        print(f"{r['spec']:24s} {r['objective']:20s} {r['wall_s']:7.1f} {r['cpu_s']:7.1f} "
              f"{r['simulations']:6d} {r['batch_size']:5d} {r['batch_wall_s']:12.2f} "
              f"{r['batch_cpu_s']:11.2f} {r['ratio_wall']:15.1f} {r['ratio_cpu']:14.1f}")
    return rows


if __name__ == "__main__":
    main()
