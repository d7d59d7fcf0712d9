"""The simulator's chain route (compiled CRBA/RNEA kernel over a packed `ChainData`) for n = 2…7.

For each number of joints n (a serial chain with random unaligned axes, placements and
inertias, seed 0, half of the joints with rotor inertia):

* compile: the first call of the chain-route module for (n, n) in a fresh numba cache
  (cold, once per machine and size: every robot with n joints and n inputs reuses it);
* eval: one M(q), C(q, q̇) q̇ and g(q) evaluation (CRBA + 2 RNEA, compiled, one call from
  Python) against Pinocchio's ``crba`` + ``rnea`` + ``computeGeneralizedGravity``, best of
  many, ratio in the same run;
* sim: a 10 s, 1 kHz PD + gravity compensation run (RK4, 1 substep, viscous friction) by
  the kernel against a scipy ``solve_ivp`` (RK45, rtol 1e-8) loop over ``pin.aba`` once per
  period with the held torque (measured over 1 s and scaled by 10);
* rtb: the same PD + gravity compensation loop on a random standard-DH arm of n revolute
  joints (seed n), by the kernel (the arm as a ``serial_dh`` spec on the Pinocchio backend,
  so the chain route) and by roboticstoolbox-python's ``DHRobot.fdyn`` (scipy RK45 with
  its default tolerances, continuous torque ``Kp (q_d − q) − Kv q̇ + gravload(q) − B q̇``),
  over 1 s (the transient; scaled by 10 for the ratio, which favours roboticstoolbox: its
  adaptive steps lengthen once the arm settles, ours do not);
* forward dynamics as the kernel computes it (CRBA + RNEA + Cholesky) against the ABA
  (``rb_forward``), one call each from Python;
* the exponent of the sim and eval times fitted by least squares on log t = a + k log n
  over n = 3…7.

Nothing here asserts a time.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "tests" / "unit" / "simulate"))

H, T = 1e-3, 10.0
REPS = 2000  # evaluations per timing


def _chain(n: int) -> Any:
    """Build a serial chain of n joints (random axes, placements, inertias; every body massive).

    A serial chain of n joints (random axes, placements, inertias; every body massive).
    """
    from test_rigidbody import random_chain

    from ctrlcheck.model.chain import ChainData

    c = random_chain(0, n, tree=False)
    light = c.masses <= 0
    inertias = c.inertias.copy()
    inertias[light] = np.eye(3) * 0.01
    return ChainData(**{**c.__dict__, "masses": np.where(light, 1.0, c.masses),
                        "inertias": inertias})


def _run_args(mod: Any, p: np.ndarray, n: int, nsamp: int) -> tuple[Any, ...]:
    """Arguments of the kernel's ``run`` for a PD + gravity compensation step to q_d = 0.5 rad."""
    from ctrlcheck.simulate import codes

    Kp, Kv = np.eye(n) * 50.0, np.eye(n) * 10.0
    z = np.zeros((n, n))
    qref = np.full((nsamp + 1, n), 0.5)
    task = codes.TaskRecord(np.zeros(n), np.zeros(n), np.zeros(n), qref, H, nsamp, 1)
    plant = codes.PlantRecord(p, p, np.full(n, 0.5), np.zeros(n), np.full(n, np.nan),
                              np.full(n, np.nan), np.full((2, n), np.nan))
    law = codes.LawRecord(int(codes.LawId.PD), Kp, Kv, z, np.zeros((1, 1)), np.zeros(n),
                          np.zeros(1), 1.0, True, int(codes.AntiWindup.NONE), np.ones(n), False,
                          np.eye(n), np.eye(n))
    meas = codes.MeasureRecord(np.zeros(n), int(codes.VelocityMode.TRUE), np.zeros(5), False)
    return (task, plant, law, meas, codes.new_output(nsamp, n, n), np.zeros(1, dtype=np.int64))


def _best(fn: Any, repeat: int) -> float:
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def _scipy_pin(chain: Any, duration: float) -> float:
    import pinocchio as pin
    from scipy.integrate import solve_ivp

    model = chain.to_pinocchio()
    data = model.createData()
    n = chain.n
    x = np.zeros(2 * n)
    t0 = time.perf_counter()
    for _ in range(round(duration / H)):
        q, v = x[:n], x[n:]
        tau = 50.0 * (0.5 - q) - 10.0 * v + pin.computeGeneralizedGravity(model, data, q)
        r = solve_ivp(lambda _t, y, tau=tau: np.concatenate(
            [y[n:], pin.aba(model, data, y[:n], y[n:], tau - 0.5 * y[n:])]), (0.0, H), x,
            rtol=1e-8, atol=1e-10)
        x = r.y[:, -1]
    return time.perf_counter() - t0


def _dh_arm(n: int) -> tuple[str, Any]:
    """Build a random standard-DH arm of n revolute joints: (spec text, roboticstoolbox DHRobot).

    A random standard-DH arm of n revolute joints: (spec text, roboticstoolbox DHRobot).
    """
    import roboticstoolbox as rtb

    rng = np.random.default_rng(n)
    rows, links = [], []
    for i in range(n):
        a, d = (float(x) for x in rng.uniform(0.05, 0.4, 2))
        alpha = float(rng.choice([0.0, np.pi / 2, -np.pi / 2]))
        m = float(rng.uniform(0.5, 3.0))
        r = [float(x) for x in rng.uniform(-0.1, 0.1, 3)]
        inertia = [float(x) for x in rng.uniform(0.025, 0.04, 3)] + [0.0, 0.0, 0.0]
        rows.append(f"    - {{name: q{i + 1}, type: revolute, dh: {{a: {a!r}, alpha: {alpha!r}, "
                    f"d: {d!r}, offset: 0}}, mass: {m!r}, com: {r!r}, inertia: {inertia!r}}}")
        links.append(rtb.RevoluteDH(a=a, alpha=alpha, d=d, m=m, r=r, I=inertia, Jm=0.0, G=1.0))
    text = (f"name: dh-{n}\nplant:\n  kind: serial_dh\n  backend: pinocchio\n"
            "  gravity: [0, 0, -9.81]\n  joints:\n" + "\n".join(rows) + "\n")
    return text, rtb.DHRobot(links)


def _rtb_pair(n: int, duration: float) -> tuple[float, float, float]:
    """(kernel s, roboticstoolbox fdyn s, max |q_kernel − q_rtb| at the end) for `_dh_arm`."""
    from ctrlcheck.model import derive_plant
    from ctrlcheck.simulate import codegen, rigidbody
    from ctrlcheck.spec.load import load_spec_text

    text, robot = _dh_arm(n)
    plant = derive_plant(load_spec_text(text))
    p = rigidbody.pack(plant.chain, friction={"viscous": np.full(n, 0.5)})
    mod = codegen.chain_module(n, n)
    nsamp = round(duration / H)
    args = _run_args(mod, p, n, nsamp)
    mod.run(*args)
    t_ours = _best(lambda: mod.run(*args), 5)
    q_ours = args[-6][-1].copy()
    Kp, Kv, qd_ref = 50.0, 10.0, np.full(n, 0.5)

    def torque(rob: Any, _t: float, q: Any, qd: Any) -> Any:
        return Kp * (qd_ref - q) - Kv * qd + rob.gravload(q) - 0.5 * qd

    t0 = time.perf_counter()
    tg = robot.fdyn(duration, np.zeros(n), torque)
    t_rtb = time.perf_counter() - t0
    return t_ours, t_rtb, float(np.abs(tg.q[-1] - q_ours).max())


def _print_row(r: dict[str, Any]) -> None:
    """Print one row of the table."""
    print(f"n={r['n']}: compile {r['compile_s']:6.1f} s | eval {r['eval_us']:6.2f} µs vs "
          f"Pinocchio {r['pin_eval_us']:6.2f} µs ({r['eval_ratio']:.2f}×) | 10 s @ 1 kHz "
          f"{r['sim_ms']:7.2f} ms (status {r['status']}) vs scipy+pin.aba "
          f"{r['scipy_pin_s']:6.1f} s "
          f"({r['sim_speedup']:.0f}× faster) | q̈: CRBA+Cholesky {r['crba_fd_us']:.2f} µs, "
          f"ABA {r['aba_fd_us']:.2f} µs", flush=True)
    print(f"     DH arm, 10 s @ 1 kHz: kernel {r['dh_sim_ms']:7.2f} ms vs roboticstoolbox "
          f"fdyn {r['rtb_fdyn_s']:6.1f} s ({r['rtb_speedup']:.0f}× faster; both scaled "
          f"from 1 s; end-point |Δq| {r['rtb_dq']:.1e} rad: sampled vs continuous torque)",
          flush=True)


def main() -> list[dict[str, Any]]:
    """Measure every n, print the table and the fitted exponents, return the rows."""
    import pinocchio as pin

    os.environ["CTRLCHECK_SIM_CACHE_DIR"] = tempfile.mkdtemp(prefix="ctrlcheck-bench-chain-")
    from ctrlcheck.simulate import codegen, codes, rigidbody

    rows: list[dict[str, Any]] = []
    only = [int(a) for a in os.environ.get("BENCH_CHAIN_N", "2,3,4,5,6,7").split(",")]
    nsamp = round(T / H)
    for n in only:
        chain = _chain(n)
        p = rigidbody.pack(chain, friction={"viscous": np.full(n, 0.5)})
        t0 = time.perf_counter()
        mod = codegen.chain_module(n, n)
        args = _run_args(mod, p, n, nsamp)
        mod.run(*args)
        compile_s = time.perf_counter() - t0
        t_sim = _best(lambda mod=mod, args=args: mod.run(*args), 5)
        status = int(args[-2].stats[codes.Stat.STATUS])
        # one M, C q̇, g evaluation
        rmod = codegen.rigid_module(n)
        M = np.zeros((n, n))
        rng = np.random.default_rng(1)
        q, qd = rng.uniform(-1, 1, n), rng.normal(size=n)

        wm, hv, gv = np.zeros(rmod.RB_WORK), np.zeros(n), np.zeros(n)

        def ours(q=q, qd=qd, wm=wm, M=M, hv=hv, gv=gv, rmod=rmod, p=p) -> None:
            rmod.rb_mcg(q, qd, p, wm, M, hv, gv)  # one call: M, C q̇ + g, g

        model = chain.to_pinocchio()
        data = model.createData()

        def theirs(q=q, qd=qd, model=model, data=data) -> None:
            pin.crba(model, data, q)
            pin.rnea(model, data, q, qd, np.zeros(model.nv))
            pin.computeGeneralizedGravity(model, data, q)

        # forward dynamics inside the RK4 loop: CRBA + RNEA + Cholesky (the kernel's way, which
        # also gives the M the stick-slip friction needs) against the ABA
        L, qdd, tq = np.zeros((n, n)), np.zeros(n), rng.normal(size=n)
        w = np.zeros(rmod.RB_WORK)

        def crba_path(q=q, qd=qd, tq=tq, p=p, w=w, M=M, L=L, qdd=qdd, rmod=rmod) -> None:
            rmod.rb_accel_crba(q, qd, tq, p, w, M, L, qdd)

        def aba_path(q=q, qd=qd, tq=tq, p=p, w=w, qdd=qdd, rmod=rmod) -> None:
            rmod.rb_forward(q, qd, tq, p, w, qdd)

        crba_path()
        aba_path()
        ours()
        t_crba = _best(lambda: [crba_path() for _ in range(REPS)], 5) / REPS
        t_aba = _best(lambda: [aba_path() for _ in range(REPS)], 5) / REPS
        t_ours = _best(lambda: [ours() for _ in range(REPS)], 5) / REPS
        t_pin = _best(lambda: [theirs() for _ in range(REPS)], 5) / REPS
        t_ref = _scipy_pin(chain, 1.0) * (T / 1.0)
        k_dh, r_dh, dq = _rtb_pair(n, 1.0)
        rows.append({"n": n, "compile_s": compile_s, "eval_us": t_ours * 1e6,
                     "pin_eval_us": t_pin * 1e6, "eval_ratio": t_ours / t_pin,
                     "sim_ms": t_sim * 1e3, "status": status, "scipy_pin_s": t_ref,
                     "sim_speedup": t_ref / t_sim, "crba_fd_us": t_crba * 1e6,
                     "aba_fd_us": t_aba * 1e6, "dh_sim_ms": k_dh * 1e4,
                     "rtb_fdyn_s": r_dh * 10.0, "rtb_speedup": r_dh / k_dh, "rtb_dq": dq})
        _print_row(rows[-1])
    fit = [r for r in rows if 3 <= r["n"] <= 7]
    if len(fit) >= 2:
        ln = np.log([r["n"] for r in fit])
        for key in ("sim_ms", "eval_us", "compile_s", "dh_sim_ms"):
            k = np.polyfit(ln, np.log([r[key] for r in fit]), 1)[0]
            print(f"fitted exponent of {key} over n = 3…7: {k:.2f}")
    return rows


if __name__ == "__main__":
    main()
