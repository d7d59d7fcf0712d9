"""What the certified PID conditions allow on the Pelican arm (issue 15, target 1).

Not a benchmark (not run by ``make bench``): the numerical argument quoted in
docs/tuning.md. Two parts.

1. Linear bound. With the torque at t = 0 within the limit, kp2 <= 15/(pi/2) = 9.549;
   the corrected (4.3) (= the upper end of (3.21) = (3.27) positive definite) gives
   lambda_max{Ki} < lambda_min{Kv + B} lambda_min{Kp} lambda_min{M} / lambda_max{M}^2.
   For joint 2 alone (inertia m22 at q_d, viscous b2) the loop
   m s^3 + c s^2 + kp s + ki (c = kv2 + b2) is scanned for the largest slowest decay
   rate sigma under those bounds, and the step-disturbance error d/(m s^3 + ...) for
   d = the Coulomb level f_c2 is integrated to find when it enters the 2 % band for good.
2. Nonlinear sampled loop. The spec's task simulated (``simulate_gains``: ZOH,
   saturation, stick-slip friction, nominal and 0.75 x dry friction) on a grid of
   joint-2 gains on and inside the certified boundary, joint 1 fixed at the tuner's.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from scipy import signal

from ctrlcheck.model import derive_plant
from ctrlcheck.simulate import simulate_gains
from ctrlcheck.spec import load_spec
from ctrlcheck.verify.pid_conditions import model_constants


def main(path: str = "specs/planar-2dof-arm.yaml") -> None:
    """Print both parts."""
    spec = load_spec(path)
    plant = derive_plant(spec)
    c = model_constants(plant)
    lmin, lmax = c.side("pessimistic", gravity_compensation=True)["lambda_min_M"], \
        c.side("pessimistic", gravity_compensation=True)["lambda_max_M"]
    r = lmin / lmax**2
    fr = plant.friction
    b2, fc2 = float(fr["viscous"][1]), float(fr["coulomb"][1])
    q_d = np.array([math.pi / 4, math.pi / 2])
    m22 = float(plant.M(q_d, with_actuators=True)[1, 1])
    kp_max = float(plant.input_limits[1]) / (math.pi / 2)
    band = 0.02 * math.pi / 2
    print(f"lambda_min(M) = {lmin:.5g}, lambda_max(M) = {lmax:.5g}, ratio r = {r:.5g} "
          f"(1/{1 / r:.4g}); m22(q_d) = {m22:.5g}; kp2 <= {kp_max:.5g}")
    print(f"=> ki2 <= r kp2 (kv2 + b2) = {r * kp_max:.4g} (kv2 + {b2:g})")
    best = (0.0, None)
    best_ts = (math.inf, None)
    t = np.linspace(0, 10, 5001)
    step = math.pi / 2
    for kp in np.linspace(0.5, 1.0, 6) * kp_max:
        for cc in np.geomspace(0.2, 200, 160):
            for frac in (1.0, 0.7, 0.5, 0.25, 0.1):
                ki = frac * r * kp * cc
                den = [m22, cc, kp, ki]
                sigma = -max(np.roots(den).real)
                if sigma > best[0]:
                    best = (sigma, (kp, cc, ki))
                # error of the step with a constant friction torque opposing the motion:
                # e(s) = (step (m s^2 + c s) + f_c) / (m s^3 + c s^2 + kp s + ki)
                _, e = signal.impulse(signal.lti([step * m22, step * cc, fc2], den), T=t)
                if e.min() < -0.05 * step:
                    continue  # overshoot above 5 %
                out = np.nonzero(np.abs(e) > band)[0]
                ts = t[out[-1]] if len(out) else 0.0
                if ts < best_ts[0]:
                    best_ts = (ts, (kp, cc, ki))
    print(f"largest slowest decay rate: sigma = {best[0]:.4g} 1/s at kp2 = {best[1][0]:.4g}, "
          f"kv2 + b2 = {best[1][1]:.4g}, ki2 = {best[1][2]:.4g} (e^(-sigma t) = 2 % at "
          f"{math.log(50) / best[0]:.3g} s)")
    print(f"linear loop with a constant {fc2:g} N m friction torque: earliest 2 % settling of "
          f"the step (overshoot <= 5 %) {best_ts[0]:.4g} s at kp2 = {best_ts[1][0]:.4g}, "
          f"kv2 + b2 = {best_ts[1][1]:.4g}, ki2 = {best_ts[1][2]:.4g}")
    if "--linear" in sys.argv:
        return
    # part 2: the nonlinear sampled loop
    kp1, kv1, ki1 = 105.026, 5.52646, 1.00818
    gains, keys = [], []
    for kp2 in (6.0, 8.0, 9.53):
        for kv2 in np.geomspace(0.3, 60, 40):
            lv = min(kv1 + float(fr["viscous"][0]), kv2 + b2)
            kimax = 0.998 * r * min(kp1, kp2) * lv
            for frac in (1.0, 0.5, 0.2):
                ki2 = frac * kimax
                gains.append({"Kp": np.diag([kp1, kp2]), "Kv": np.diag([kv1, kv2]),
                              "Ki": np.diag([min(ki1, kimax), ki2])})
                keys.append((kp2, kv2, ki2))
    res = simulate_gains(plant, spec, "pid", gains, friction_scale=(1.0, 0.75), tol=1e-4,
                         max_step=math.inf)
    S = res.param_count
    ts = np.array([np.nan_to_num(res.settling_time[g * S:(g + 1) * S, 1], nan=np.inf).max()
                   for g in range(len(gains))])
    sse = np.array([np.abs(res.steady_state_error[g * S:(g + 1) * S]).max(axis=0)
                    for g in range(len(gains))])
    cmd = np.array([res.peak_command[g * S:(g + 1) * S, 1].max() for g in range(len(gains))])
    ok = cmd <= 15.0
    i = int(np.argmin(np.where(ok, ts, np.inf)))
    print(f"nonlinear grid ({len(gains)} gain sets x {S} friction cases): best joint-2 settling "
          f"{ts[i]:.3g} s at kp2 = {keys[i][0]:g}, kv2 = {keys[i][1]:.4g}, ki2 = {keys[i][2]:.4g} "
          f"(|q~(T)| = {np.degrees(sse[i, 0]):.3g} deg, {np.degrees(sse[i, 1]):.3g} deg)")
    j = int(np.argmin(np.where(ok, sse.max(axis=1), np.inf)))
    print(f"smallest worst |q~(T)| on the grid: {np.degrees(sse[j]).round(4).tolist()} deg "
          f"(joint-2 settling {ts[j]:.3g} s)")
    print(f"joint-2 settling <= 1 s on the grid: {int(np.sum(ok & (ts <= 1.0)))} of {len(gains)}")


if __name__ == "__main__":
    main(*[a for a in sys.argv[1:] if not a.startswith("--")])
