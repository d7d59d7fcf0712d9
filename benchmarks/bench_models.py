"""Benchmark of the model layer on serial chains of n = 2 … 7 joints (and the UR5/Panda URDFs).

For each chain (a seeded spatial DH table, ``backend: pinocchio``):

* ``build``: cold `load_spec_text` + `derive_plant` (spec parse, ChainData, Pinocchio model);
* ``M``, ``C``, ``g``: one evaluation of `Plant.M`, `Plant.C` (Christoffel form, from
  n analytical RNEA derivatives) and `Plant.g` (best of 50);
* ``pin``: the same three quantities straight from Pinocchio (`crba`,
  `computeCoriolisMatrix`, `computeGeneralizedGravity`) on the same model, measured in
  the same run; ``ratio`` = ctrlcheck / Pinocchio.

The cost exponent is the least-squares slope of log(M + C + g time) against log n
for n = 3 … 7 (target ≤ 3). ``--sympy`` adds the cold symbolic derivation for
n = 2, 3 (the route ``backend: auto`` keeps for up to 3 joints).

Run ``python benchmarks/bench_models.py``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _best(fn: Any, repeat: int) -> float:
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return min(out)


def chain_spec(n: int, *, backend: str = "pinocchio", seed: int = 0) -> str:
    """A spatial n-joint DH chain with full inertial data (seeded)."""
    rng = np.random.default_rng(seed)
    rows = []
    for i in range(n):
        a, d = rng.uniform(0.05, 0.4, 2)
        alpha = float(rng.choice([0.0, 1.5707963267948966, -1.5707963267948966]))
        c = rng.uniform(-0.1, 0.1, 3)
        Id = rng.uniform(0.02, 0.04, 3)  # principal moments that satisfy the triangle inequality
        rows.append(
            f"    - {{name: q{i + 1}, type: revolute, dh: {{a: {a:.4f}, d: {d:.4f}, "
            f"alpha: {alpha:.6f}}}, mass: {rng.uniform(0.5, 5):.3f}, "
            f"com: [{c[0]:.3f}, {c[1]:.3f}, {c[2]:.3f}], "
            f"inertia: [{Id[0]:.4f}, {Id[1]:.4f}, {Id[2]:.4f}, 0, 0, 0]}}")
    return (f"name: chain-{n}\nplant:\n  kind: serial_dh\n  backend: {backend}\n"
            "  gravity: [0, 0, -9.81]\n  joints:\n" + "\n".join(rows) + "\n")


def row(label: str, build: Any, repeat: int = 50) -> dict[str, Any]:
    """Time one chain: cold build, M/C/g through ctrlcheck and through Pinocchio."""
    import pinocchio as pin

    t0 = time.perf_counter()
    plant = build()
    t_build = time.perf_counter() - t0
    n = plant.n
    rng = np.random.default_rng(1)
    q, qd = rng.uniform(-1, 1, n), rng.normal(size=n)
    model = plant.chain.to_pinocchio()
    data = model.createData()
    t_m = _best(lambda: plant.M(q), repeat)
    t_c = _best(lambda: plant.C(q, qd), repeat)
    t_g = _best(lambda: plant.g(q), repeat)
    p_m = _best(lambda: pin.crba(model, data, q), repeat)
    p_c = _best(lambda: pin.computeCoriolisMatrix(model, data, q, qd), repeat)
    p_g = _best(lambda: pin.computeGeneralizedGravity(model, data, q), repeat)
    ours, theirs = t_m + t_c + t_g, p_m + p_c + p_g
    return {"chain": label, "n": n, "build_s": t_build, "M_us": t_m * 1e6, "C_us": t_c * 1e6,
            "g_us": t_g * 1e6, "pin_MCg_us": theirs * 1e6, "ratio": ours / theirs,
            "MCg_us": ours * 1e6}


def main(argv: list[str] | None = None) -> list[dict[str, Any]]:
    """Print the table and the fitted cost exponent; return the rows."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--sympy", action="store_true", help="also time the symbolic route n=2,3")
    args = ap.parse_args(argv or [])
    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec import load_spec, load_spec_text

    rows = []
    for n in range(2, 8):
        text = chain_spec(n)
        rows.append(row(f"dh-{n}", lambda text=text: derive_plant(load_spec_text(text))))
    for name in ("ur5", "panda"):
        path = ROOT / "specs" / "robots" / f"{name}.yaml"
        rows.append(row(name, lambda path=path: derive_plant(load_spec(path))))
    hdr = (f"{'chain':8} {'n':>2} {'build s':>8} {'M µs':>8} {'C µs':>8} {'g µs':>7} "
           f"{'pin M+C+g µs':>13} {'ratio':>6}")
    print(hdr)
    for r in rows:
        print(f"{r['chain']:8} {r['n']:>2} {r['build_s']:8.3f} {r['M_us']:8.1f} "
              f"{r['C_us']:8.1f} {r['g_us']:7.1f} {r['pin_MCg_us']:13.1f} {r['ratio']:6.1f}")
    dh = [r for r in rows if r["chain"].startswith("dh-") and r["n"] >= 3]
    slope = float(np.polyfit(np.log([r["n"] for r in dh]), np.log([r["MCg_us"] for r in dh]),
                             1)[0])
    print(f"fitted exponent of the M + C + g cost, n = 3 … 7: {slope:.2f} (target <= 3)")
    if args.sympy:
        for n in (2, 3):
            text = chain_spec(n, backend="sympy")
            t0 = time.perf_counter()
            derive_plant(load_spec_text(text), use_cache=False)
            print(f"sympy route, cold derivation, n = {n}: {time.perf_counter() - t0:.2f} s")
    return rows


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
