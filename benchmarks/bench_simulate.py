"""Speed of ``ctrlcheck.simulate`` against python-control, scipy and a hand-written numba loop.

One run, one model, one duration: the 2-DOF Pelican arm (specs/planar-2dof-arm.yaml)
under a PID (Kp = [30, 30], Kv = [7, 3], Ki = [70, 100], no gravity compensation,
torque limits 150 / 15 N m) sampled at 1 kHz with a zero-order hold, 10 s from
q = 0 to q_d = [45°, 90°]. Friction is viscous only in every implementation (the
spec's Coulomb friction and stiction would leave the adaptive solvers of
python-control and scipy chattering on sign(q̇); ctrlcheck handles them, see the
last row).

Implementations (each integrates the same sampled closed loop; the hand loop,
python-control and scipy use the closed-form M, C, g of Pérez Méndez 2022, eqs.
(2.125)-(2.126), ctrlcheck the code it generates from the spec):

* ctrlcheck ``simulate``: generated RHS + RK4 + control law, one compiled call; the
  substeps are what its step-halving search picks for tol = 1e-6 rad.
* hand-written numba loop: the same RK4 with the same substeps, everything in scalars.
* python-control ``input_output_response`` on an ``nlsys`` of the plant, called once
  per 1 ms period with the held input (its default RK45, rtol 1e-8, atol 1e-10).
* scipy ``solve_ivp`` (RK45, same tolerances) on a plain numpy right-hand side, once per
  period.
* one call each of python-control and scipy on the *continuous* closed loop (PID inside
  the right-hand side, outputs at 1 kHz): not the sampled loop, listed because it is
  how these tools are usually timed; its error is against the continuous loop.
* ``simulate_batch``: 1000 runs with m2, lc2, I2 sampled ±20 % (a payload).

Accuracy is the largest |q − q_ref| over the run, q_ref from the hand loop with 64
RK4 substeps per period (sampled loop) or DOP853 at rtol 1e-12 (continuous loop).
Times are the best of several repeats, after compilation; nothing here asserts a
time.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

# Kelly, Santibáñez & Loría (2005) Table 5.1, as in specs/planar-2dof-arm.yaml
L1, LC1, LC2, M1, M2, I1, I2, G0 = 0.26, 0.0983, 0.0229, 6.5225, 2.0458, 0.1213, 0.0116, 9.81
B1, B2 = 2.288, 0.175
KP, KV, KI = (30.0, 30.0), (7.0, 3.0), (70.0, 100.0)
LIM = (150.0, 15.0)
QD = (math.radians(45), math.radians(90))
H, T = 1e-3, 10.0
N = round(T / H)


def _rhs_numpy(x: np.ndarray, u: np.ndarray) -> np.ndarray:
    q1, q2, v1, v2 = x
    c2, s2, a = math.cos(q2), math.sin(q2), M2 * L1 * LC2
    m11 = M1 * LC1**2 + M2 * (L1**2 + LC2**2 + 2 * L1 * LC2 * c2) + I1 + I2
    m12 = M2 * (LC2**2 + L1 * LC2 * c2) + I2
    m22 = M2 * LC2**2 + I2
    h1 = (-a * s2 * (2 * v1 * v2 + v2 * v2)
          + G0 * ((M1 * LC1 + M2 * L1) * math.sin(q1) + M2 * LC2 * math.sin(q1 + q2)) + B1 * v1)
    h2 = a * s2 * v1 * v1 + G0 * M2 * LC2 * math.sin(q1 + q2) + B2 * v2
    r1, r2 = u[0] - h1, u[1] - h2
    det = m11 * m22 - m12 * m12
    return np.array([v1, v2, (m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det])


def _pid(q: np.ndarray, v: np.ndarray, z: np.ndarray) -> np.ndarray:
    tau = np.array(KP) * (np.array(QD) - q) + np.array(KI) * z - np.array(KV) * v
    return np.clip(tau, -np.array(LIM), np.array(LIM))


def _hand_loop() -> Any:
    """The sampled loop written out by hand in numba (scalars only)."""
    from numba import njit

    @njit(cache=False, error_model="numpy")
    def rhs(q1, q2, v1, v2, t1, t2):  # type: ignore[no-untyped-def]
        c2, s2, a = math.cos(q2), math.sin(q2), M2 * L1 * LC2
        m11 = M1 * LC1**2 + M2 * (L1**2 + LC2**2 + 2 * L1 * LC2 * c2) + I1 + I2
        m12 = M2 * (LC2**2 + L1 * LC2 * c2) + I2
        m22 = M2 * LC2**2 + I2
        h1 = (-a * s2 * (2 * v1 * v2 + v2 * v2) + G0 * ((M1 * LC1 + M2 * L1) * math.sin(q1)
                                                        + M2 * LC2 * math.sin(q1 + q2))
              + B1 * v1)
        h2 = a * s2 * v1 * v1 + G0 * M2 * LC2 * math.sin(q1 + q2) + B2 * v2
        r1, r2 = t1 - h1, t2 - h2
        det = m11 * m22 - m12 * m12
        return (m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det

    @njit(cache=False, error_model="numpy")
    def loop(nsub, out):  # type: ignore[no-untyped-def]
        q1 = q2 = v1 = v2 = 0.0
        z1 = z2 = 0.0
        dt = H / nsub
        for k in range(N + 1):
            e1, e2 = QD[0] - q1, QD[1] - q2
            t1 = min(max(KP[0] * e1 + KI[0] * z1 - KV[0] * v1, -LIM[0]), LIM[0])
            t2 = min(max(KP[1] * e2 + KI[1] * z2 - KV[1] * v2, -LIM[1]), LIM[1])
            z1 += H * e1
            z2 += H * e2
            out[k, 0], out[k, 1] = q1, q2
            if k == N:
                break
            for _ in range(nsub):
                a1, a2 = rhs(q1, q2, v1, v2, t1, t2)
                b1, b2 = rhs(q1 + 0.5 * dt * v1, q2 + 0.5 * dt * v2, v1 + 0.5 * dt * a1,
                             v2 + 0.5 * dt * a2, t1, t2)
                c1, c2 = rhs(q1 + 0.5 * dt * (v1 + 0.5 * dt * a1),
                             q2 + 0.5 * dt * (v2 + 0.5 * dt * a2),
                             v1 + 0.5 * dt * b1, v2 + 0.5 * dt * b2, t1, t2)
                d1, d2 = rhs(q1 + dt * (v1 + 0.5 * dt * b1), q2 + dt * (v2 + 0.5 * dt * b2),
                             v1 + dt * c1, v2 + dt * c2, t1, t2)
                q1n = q1 + dt / 6 * (v1 + 2 * (v1 + 0.5 * dt * a1) + 2 * (v1 + 0.5 * dt * b1)
                                     + (v1 + dt * c1))
                q2n = q2 + dt / 6 * (v2 + 2 * (v2 + 0.5 * dt * a2) + 2 * (v2 + 0.5 * dt * b2)
                                     + (v2 + dt * c2))
                v1 += dt / 6 * (a1 + 2 * b1 + 2 * c1 + d1)
                v2 += dt / 6 * (a2 + 2 * b2 + 2 * c2 + d2)
                q1, q2 = q1n, q2n
        return out

    return loop


def _sampled_by_calls(step: Any) -> np.ndarray:
    """The sampled loop driven from Python: one integrator call per period."""
    x, z = np.zeros(4), np.zeros(2)
    out = np.zeros((N + 1, 2))
    for k in range(N + 1):
        u = _pid(x[:2], x[2:], z)
        z += H * (np.array(QD) - x[:2])
        out[k] = x[:2]
        if k < N:
            x = step(x, u)
    return out


def _continuous_rhs(_t: float, y: np.ndarray) -> np.ndarray:
    x, z = y[:4], y[4:]
    u = _pid(x[:2], x[2:], z)
    return np.concatenate([_rhs_numpy(x, u), np.array(QD) - x[:2]])


def _best(fn: Any, repeat: int) -> tuple[float, Any]:
    best, out = math.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main() -> list[dict[str, Any]]:
    """Run every implementation, print the table, return its rows."""
    import control as ct
    from scipy.integrate import solve_ivp

    from ctrlcheck.model import derive_plant
    from ctrlcheck.simulate import core, simulate, simulate_batch
    from ctrlcheck.spec import load_spec
    from ctrlcheck.spec.schema import PID

    os.environ.setdefault("CTRLCHECK_SIM_CACHE_DIR", str(
        Path(os.environ.get("TMPDIR", "/tmp")) / f"ctrlcheck-sim-bench-{os.getuid()}"))
    spec = load_spec(ROOT / "specs" / "planar-2dof-arm.yaml")
    plant = derive_plant(spec)
    ctrl = PID(kind="pid", Kp=list(KP), Kv=list(KV), Ki=list(KI), gravity_compensation=False,
               sample_time=H)
    target = {"q1": QD[0], "q2": QD[1]}
    rows: list[dict[str, Any]] = []

    hand = _hand_loop()
    ref = hand(64, np.zeros((N + 1, 2)))
    traj = simulate(plant, spec, ctrl, target=target, duration=T, friction="viscous", tol=1e-6)
    nsub = traj.substeps
    setup = core.prepare(plant, spec, ctrl, target=target, duration=T, friction="viscous")
    t_cc = core.time_run(setup, nsub, repeat=15)
    err_cc = float(np.abs(traj.q - ref).max())
    hand(nsub, np.zeros((N + 1, 2)))
    t_hand, q_hand = _best(lambda: hand(nsub, np.zeros((N + 1, 2))), 15)
    err_hand = float(np.abs(q_hand - ref).max())

    sys_pc = ct.nlsys(lambda t, x, u, params: _rhs_numpy(x, u), None, inputs=2, states=4,
                      outputs=4, name="arm")
    tol = {"rtol": 1e-8, "atol": 1e-10}

    def pc_step(x: np.ndarray, u: np.ndarray) -> np.ndarray:
        r = ct.input_output_response(sys_pc, [0.0, H], np.column_stack([u, u]), x,
                                     solve_ivp_kwargs=tol)
        return np.asarray(r.states)[:, -1]

    def sp_step(x: np.ndarray, u: np.ndarray) -> np.ndarray:
        r = solve_ivp(lambda _t, y: _rhs_numpy(y, u), (0.0, H), x, **tol)
        return r.y[:, -1]

    t_pc, q_pc = _best(lambda: _sampled_by_calls(pc_step), 1)
    t_sp, q_sp = _best(lambda: _sampled_by_calls(sp_step), 2)

    teval = np.arange(N + 1) * H
    cref = solve_ivp(_continuous_rhs, (0, T), np.zeros(6), method="DOP853", rtol=1e-12,
                     atol=1e-12, t_eval=teval).y[:2].T
    sys_cl = ct.nlsys(lambda t, y, u, params: _continuous_rhs(t, y), None, inputs=0, states=6,
                      outputs=6, name="closed")
    t_pc1, r_pc1 = _best(lambda: ct.input_output_response(sys_cl, teval, 0, np.zeros(6),
                                                          solve_ivp_kwargs=tol), 2)
    t_sp1, r_sp1 = _best(lambda: solve_ivp(_continuous_rhs, (0, T), np.zeros(6), t_eval=teval,
                                           **tol), 2)

    ranges = {"m2": (0.8 * M2, 1.2 * M2), "lc2": (0.8 * LC2, 1.2 * LC2),
              "I2": (0.8 * I2, 1.2 * I2)}
    simulate_batch(plant, spec, ctrl, count=2, ranges=ranges, target=target, duration=T,
                   friction="viscous", substeps=nsub)  # compile
    t_b0 = time.perf_counter()
    batch = simulate_batch(plant, spec, ctrl, count=1000, ranges=ranges, target=target,
                           duration=T, friction="viscous", substeps=nsub)
    t_batch = time.perf_counter() - t_b0
    full = simulate(plant, spec, ctrl, target=target, duration=T)

    def row(name: str, loop: str, t: float, err: float | None, **extra: Any) -> None:
        rows.append({"implementation": name, "closed loop": loop, "time_s": t,
                     "max_error_rad": err, "ratio_to_ctrlcheck": t / t_cc, **extra})

    row("ctrlcheck simulate", "sampled 1 kHz", t_cc, err_cc, substeps=nsub)
    row("hand-written numba loop", "sampled 1 kHz", t_hand, err_hand, substeps=nsub)
    row("python-control input_output_response (per period)", "sampled 1 kHz", t_pc,
        float(np.abs(q_pc - ref).max()))
    row("scipy solve_ivp, numpy RHS (per period)", "sampled 1 kHz", t_sp,
        float(np.abs(q_sp - ref).max()))
    row("python-control input_output_response (one call)", "continuous PID", t_pc1,
        float(np.abs(np.asarray(r_pc1.states)[:2].T - cref).max()))
    row("scipy solve_ivp, numpy RHS (one call)", "continuous PID", t_sp1,
        float(np.abs(r_sp1.y[:2].T - cref).max()))
    row("ctrlcheck simulate_batch, 1000 runs (m2, lc2, I2 ±20 %)", "sampled 1 kHz", t_batch,
        None, per_run_s=t_batch / 1000, kernel_s=batch.simulate_s)
    row("ctrlcheck simulate, full friction (stiction, search + estimate)", "sampled 1 kHz",
        full.simulate_s, full.error_estimate, substeps=full.substeps)

    print(f"{'implementation':58} {'loop':15} {'time':>10} {'× ctrlcheck':>11} "
          f"{'max |q − q_ref|':>15}")
    for r in rows:
        err = "—" if r["max_error_rad"] is None else f"{r['max_error_rad']:.1e}"
        print(f"{r['implementation']:58} {r['closed loop']:15} {r['time_s'] * 1e3:8.2f} ms "
              f"{r['ratio_to_ctrlcheck']:10.1f}× {err:>15}")
    print(f"\nctrlcheck is {t_pc / t_cc:.0f}× faster than python-control on the sampled loop "
          f"({t_pc1 / t_cc:.0f}× than its one-call continuous run), {t_sp / t_cc:.0f}× faster "
          f"than scipy per period, and {t_cc / t_hand:.2f}× the hand-written loop; 1000 "
          f"sampled-parameter runs take {t_batch:.2f} s ({t_batch:.2f} ms per run).")
    return rows


if __name__ == "__main__":
    main()
