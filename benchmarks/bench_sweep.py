"""Throughput of ``ctrlcheck sweep`` (issue 16): threads against a 2-worker LocalCluster.

The sweep: cart-pole LQR (specs/cart-pole.yaml), every ranged parameter (mc, mp, l)
±10 % around nominal (``--spread 10%``; the spec's own ranges are mc ±10 %, mp ±20 %,
l ±10 %), initial tilt uniform in ±5° (the spec's ``task.initial_range``), 5 s at the
controller's 1 ms period (RK4, the substeps the step-halving search picks), each sample
checked against the spec's simulate thresholds and its linear certificate.

Rows (``SWEEP_N`` samples, default 10⁵, 0 for the single-chunk rows only;
``SWEEP_SCALING_N`` for the 1-worker runs):

* one chunk in this thread: the per-core rate with no scheduler at all (with and
  without the per-sample linear certificate), and the best of several short chunks
  (the least-interrupted one: what a core does when it is not shared);
* threads (2): a thread pool in this process (the compiled runs release the GIL);
* LocalCluster, 1 and 2 one-thread worker processes on 127.0.0.1: startup (spawning
  the workers, importing ctrlcheck, loading the cached compiled model) and the
  scheduling overhead (wall time beyond the chunks' own compute time per worker) are
  printed apart.

The machine's load (``os.getloadavg``) is printed before and after: on a shared machine
the absolute rates move with it; the ratios are measured in the same run. Nothing here
asserts a time. Also checks that threaded and cluster summaries agree (minus timing).
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

N = int(os.environ.get("SWEEP_N", "100000"))
N_SCALING = int(os.environ.get("SWEEP_SCALING_N", str(max(N // 5, 1000))))
SINGLE = 2000
BEST_CHUNK, BEST_REPEAT = 200, 7


def _load() -> str:
    a, b, c = os.getloadavg()
    return f"{a:.2f}, {b:.2f}, {c:.2f}"


def _timed(run_chunk: Any, plan: Any, k: int) -> float:
    t0 = time.perf_counter()
    run_chunk(plan, 0, k)
    return time.perf_counter() - t0


def _table(rows: list[dict[str, Any]]) -> None:
    print(f"\nload average after: {_load()}")
    print(f"{'run':50s} {'samples':>8s} {'wall s':>8s} {'samples/s':>10s} {'startup s':>9s} "
          f"{'sched. overhead s':>17s}")
    for r in rows:
        print(f"{r['run']:50s} {r['samples']:8d} {r['wall_s']:8.2f} {r['samples_per_s']:10.0f} "
              f"{r['startup_s']:9.2f} {r['overhead_s']:17.2f}")


def main() -> list[dict[str, Any]]:
    """Run the sweeps, print the table, return its rows."""
    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec import load_spec
    from ctrlcheck.sweep import run_sweep
    from ctrlcheck.sweep.engine import plan_sweep, prime, run_chunk

    spec = load_spec(ROOT / "specs" / "cart-pole.yaml")
    plant = derive_plant(spec)
    ranges = {k: (spec.nominal[k] * 0.9, spec.nominal[k] * 1.1) for k in spec.ranges}
    print(f"load average before (1, 5, 15 min): {_load()}; {os.cpu_count()} CPUs", flush=True)
    rows: list[dict[str, Any]] = []

    for linear in (True, False):
        plan = plan_sweep(spec, plant, "lqr", samples=SINGLE, seed=0, ranges=ranges,
                          linear=linear)
        prime(spec, plant)
        run_chunk(plan, 0, 20)  # load the compiled model
        t0 = time.perf_counter()
        run_chunk(plan, 0, SINGLE)
        dt = time.perf_counter() - t0
        rows.append({"run": "one chunk, this thread" + ("" if linear else
                                                        ", no linear certificate"),
                     "samples": SINGLE, "wall_s": dt, "samples_per_s": SINGLE / dt,
                     "startup_s": 0.0, "overhead_s": 0.0})
        print(rows[-1], flush=True)
        # the least-interrupted of several short chunks: what one core does when it is
        # not shared (timeit's "min" convention)
        best = min(_timed(run_chunk, plan, BEST_CHUNK) for _ in range(BEST_REPEAT))
        rows.append({"run": f"best of {BEST_REPEAT} chunks of {BEST_CHUNK}, this thread"
                     + ("" if linear else ", no linear cert."), "samples": BEST_CHUNK,
                     "wall_s": best, "samples_per_s": BEST_CHUNK / best, "startup_s": 0.0,
                     "overhead_s": 0.0})
        print(rows[-1], flush=True)
    if N == 0:
        _table(rows)
        return rows

    summaries = {}
    for label, sched, workers, n in [("threads (2)", "threads", 2, N),
                                     ("LocalCluster, 2 workers", "processes", 2, N),
                                     ("LocalCluster, 1 worker", "processes", 1, N_SCALING),
                                     ("threads (1)", "threads", 1, N_SCALING)]:
        res = run_sweep(spec, plant, "lqr", samples=n, seed=0, scheduler=sched,
                        workers=workers, ranges=ranges)
        tm = res.timing
        rows.append({"run": label, "samples": n, "wall_s": tm["wall_s"],
                     "samples_per_s": tm["samples_per_s"], "startup_s": tm["startup_s"],
                     "overhead_s": tm["scheduling_overhead_s"],
                     "samples_per_s_excl_startup": tm["samples_per_s_excluding_startup"],
                     "success_rate": res.summary()["success_rate"]})
        print(rows[-1], f"load {_load()}", flush=True)
        s = res.summary()
        s.pop("timing")
        summaries.setdefault(n, []).append(json.dumps(s, sort_keys=True))

    _table(rows)
    by = {r["run"]: r for r in rows}
    thr, clu = by["threads (2)"], by["LocalCluster, 2 workers"]
    ratio = clu["samples_per_s"] / thr["samples_per_s"]
    print(f"LocalCluster(2) / threads(2) throughput: {ratio:.3f}"
          f" (excluding the cluster's startup and shutdown: "
          f"{clu['samples_per_s_excl_startup'] / thr['samples_per_s']:.3f}); target >= 0.8")
    one, two = by["LocalCluster, 1 worker"], clu
    print(f"scaling 1 -> 2 workers (LocalCluster, excluding startup): "
          f"{two['samples_per_s_excl_startup'] / one['samples_per_s_excl_startup']:.2f}x; "
          f"threads 1 -> 2: {thr['samples_per_s'] / by['threads (1)']['samples_per_s']:.2f}x")
    print(f"target: {N} samples at >= 1000 samples/s; threads(2) measured "
          f"{thr['samples_per_s']:.0f}/s")
    for n, ss in summaries.items():
        print(f"summaries (minus timing) identical across schedulers for N = {n}: "
              f"{len(set(ss)) == 1}")
    return rows


if __name__ == "__main__":
    main()
