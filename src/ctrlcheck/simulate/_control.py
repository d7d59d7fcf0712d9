"""The sampled controller of the simulation kernel and its loop over the samples (`run`).

A template like `_kernel` (which it follows in the compiled module; `codegen` pastes
both after the generated prelude). At every sample instant t_k = k h, `run` measures q
and q̇, computes the command (open loop, state feedback, or the PD / PID / hyperbolic
PID of `ctrlcheck.simulate.laws`), saturates it at the actuator limits, updates the PID
integral with anti-windup and holds the input over the period (optionally one sample
late); between samples it integrates the plant with `_kernel.advance` and applies the
joint stops (`joint_stops`). The integer codes (``LAW_PID``, ``VEL_TRUE``,
``ST_STATUS``, ...) are those of `ctrlcheck.simulate.codes`, written into the module by
`codegen`.
"""
# The prelude block must stay first (codegen replaces it), so imports are not sorted:
# ruff: noqa: I001
# A numba template: numba infers every type from the arguments at compile time, so the
# functions carry no annotations.
# mypy: allow-untyped-defs

# --- prelude ---
from ctrlcheck.simulate._kernel import (
    DIVERGED,
    O_RHO,
    advance,
    make_work,
    output_state,
    reduced_gravity,
)
from ctrlcheck.simulate._stub import (
    AW_BACK_CALCULATION,
    AW_CLAMP,
    IND,
    LAW_OPEN_LOOP,
    LAW_PID,
    LAW_PID_TANH,
    LAW_STATE_FEEDBACK,
    N_ALL,
    N_DEP,
    N_Q,
    N_U,
    N_Z,
    R_CAP,
    R_COUL,
    R_FS,
    R_FU,
    R_Q,
    R_QD,
    R_VISC,
    S_ROWS,
    ST_RESIDUAL,
    ST_SAMPLES,
    ST_STATUS,
    ST_STOP_CONTACTS,
    STATUS_DIVERGED,
    STATUS_OK,
    STATUS_SINGULAR,
    VEL_DIFFERENCE,
    VEL_TRUE,
    inputmap_full,
    njit,
    njit_inline,
)
# --- end prelude ---
import math

import numpy as np


@njit_inline
def _quantize(x, step):
    """Round x to the encoder resolution step (exact when step is 0)."""
    return round(x / step) * step if step > 0.0 else x


@njit_inline
def setup_plant(S, W, Wc, fr, q0, qd0, rho0, visc, coul, stat):
    """Load the initial state into S, ρ₀ into the work arrays and friction into fr and S.

    Returns the number of joints with Coulomb friction or stiction (they can stick).
    """
    for i in range(N_Q):
        S[R_Q, i] = q0[i]
        S[R_QD, i] = qd0[i]
    for a in range(N_ALL):
        W[O_RHO + a] = rho0[a]
        Wc[O_RHO + a] = rho0[a]
    for a in range(N_ALL):
        fr[0, a] = visc[a]
        fr[1, a] = coul[a]
    ncap = 0
    for i in range(N_Q):
        a = IND[i]
        S[R_VISC, i] = visc[a]
        S[R_COUL, i] = coul[a]
        s = stat[a] if stat[a] == stat[a] else 0.0
        S[R_FS, i] = max(s, coul[a])
        if S[R_FS, i] > 0.0:
            S[R_CAP, i] = 1.0
            ncap += 1
        else:
            S[R_FS, i] = 1.0
    return ncap


@njit_inline
def joint_stops(S, stops):
    """Put coordinates past a stop back on it, removing their velocity into it.

    Joint stops (``stops[0]``, ``stops[1]``: lower and upper position limit per
    coordinate, NaN for none) are rigid and perfectly inelastic: after every substep a
    coordinate past its stop is put back on it and its velocity into the stop is removed
    (q̇_i = 0), so a joint driven into its stop stays there, like a joint held by the
    stop's reaction. The contact instant is not located inside the substep (the error is
    at most one substep's travel, and the step-halving estimate sees it). Returns the
    number of contacts (velocities removed).
    """
    contacts = 0
    for i in range(N_Q):
        if S[R_Q, i] < stops[0, i]:  # False for NaN: no stop
            S[R_Q, i] = stops[0, i]
            if S[R_QD, i] < 0.0:
                S[R_QD, i] = 0.0
                contacts += 1
        elif S[R_Q, i] > stops[1, i]:
            S[R_Q, i] = stops[1, i]
            if S[R_QD, i] > 0.0:
                S[R_QD, i] = 0.0
                contacts += 1
    return contacts


@njit
def run(task, plant, law, meas, out, F):
    """Simulate the sampled closed loop from (q0, q̇0) for nsamp samples of length h.

    The records are those of `ctrlcheck.simulate.codes` (``task``: `TaskRecord`,
    ``plant``: `PlantRecord`, ``law``: `LawRecord`, ``meas``: `MeasureRecord`,
    ``out``: `OutputRecord`). Records q, q̇, the applied input and the commanded
    (unsaturated) input at every sample instant (rows 0..nsamp; the last row repeats
    the last input); ``out.stats`` gets the slots of `Stat`. Returns the status
    (STATUS_OK, STATUS_SINGULAR configuration, STATUS_DIVERGED).

    Each sample runs, in this order, the blocks marked below: measure, control law,
    saturation, integral update, zero-order hold (and record), then the plant over the
    period (``nsub`` calls of `advance`, then `joint_stops`).

    One function on purpose: the per-sample blocks as separate numba functions (inlined
    or not) cost one reference-count update per array argument per call, which measured
    4-5 times the whole run's time at one substep (2-DOF arm, 10 000 samples: 10 ms
    instead of 2.3 ms), so they stay inline here; the records are unpacked once for the
    same reason.
    """
    q0, qd0, rho0, qref, h, nsamp, nsub = task
    p, pc, visc, coul, stat, lim, stops = plant
    law_id, Kp, Kv, Ki, Kx, ustar, zstar, alpha, gcomp, aw, Tt, sfout, Binv, Ec = law
    enc, vmode, filt, delay = meas
    out_q, out_qd, out_u, out_ucmd, stats = out
    S = np.zeros((S_ROWS, N_Q))
    q = S[R_Q]
    qd = S[R_QD]
    W, WP = make_work()
    Wc, WPc = make_work()
    fr = np.zeros((2, N_ALL))  # viscous, Coulomb of every coordinate
    ncap = setup_plant(S, W, Wc, fr, q0, qd0, rho0, visc, coul, stat)
    Eq = np.zeros((N_ALL, max(N_U, 1)))
    inputmap_full(p, Eq, F)
    # controller state
    qm = np.zeros(N_Q)
    qm_prev = np.zeros(N_Q)
    vm = np.zeros(N_Q)
    fx1 = np.zeros(N_Q)
    fx2 = np.zeros(N_Q)
    fy1 = np.zeros(N_Q)
    fy2 = np.zeros(N_Q)
    zint = np.zeros(N_Q)
    e = np.zeros(N_Q)
    se = np.zeros(N_Q)
    sv = np.zeros(N_Q)
    tau = np.zeros(N_Q)
    tau_sat = np.zeros(N_Q)
    gq = np.zeros(N_Q)
    ucmd = np.zeros(max(N_U, 1))
    usat = np.zeros(max(N_U, 1))
    uapp = np.zeros(max(N_U, 1))
    uprev = np.zeros(max(N_U, 1))
    nzs = max(N_Z, 1)
    zz = np.zeros(nzs)
    zzd = np.zeros(nzs)
    Hz = np.zeros((nzs, N_ALL))
    dx = np.zeros(Kx.shape[1])
    for i in range(N_Q):
        qm_prev[i] = _quantize(q[i], enc[i])
        fx1[i] = qd[i]
        fx2[i] = qd[i]
        fy1[i] = qd[i]
        fy2[i] = qd[i]
    has_cap = ncap > 0
    has_stops = False
    for i in range(N_Q):
        if stops[0, i] == stops[0, i] or stops[1, i] == stops[1, i]:
            has_stops = True
    nstop = 0
    dt = h / nsub
    status = STATUS_OK
    res_max = 0.0
    done = 0
    for k in range(nsamp + 1):
        # ---- measurement
        for i in range(N_Q):
            qm[i] = _quantize(q[i], enc[i])
            if vmode == VEL_TRUE:
                vm[i] = qd[i]
            else:
                raw = (qm[i] - qm_prev[i]) / h if k > 0 else qd[i]
                if vmode == VEL_DIFFERENCE:
                    vm[i] = raw
                else:
                    y = (filt[0] * raw + filt[1] * fx1[i] + filt[2] * fx2[i]
                         - filt[3] * fy1[i] - filt[4] * fy2[i])
                    fx2[i] = fx1[i]
                    fx1[i] = raw
                    fy2[i] = fy1[i]
                    fy1[i] = y
                    vm[i] = y
            qm_prev[i] = qm[i]
        # ---- control law
        if law_id == LAW_OPEN_LOOP:
            for j in range(N_U):
                ucmd[j] = ustar[j]
        elif law_id == LAW_STATE_FEEDBACK:
            if sfout:
                r = output_state(qm, vm, pc, zz, zzd, Hz, Wc, WPc, F)
                if not r >= 0.0:
                    status = STATUS_SINGULAR
                    break
                for r_ in range(N_Z):
                    dx[r_] = zz[r_] - zstar[r_]
                    dx[N_Z + r_] = zzd[r_] - zstar[N_Z + r_]
            else:
                for i in range(N_Q):
                    dx[i] = qm[i] - qref[k, i]
                    dx[N_Q + i] = vm[i]
            for j in range(N_U):
                s = ustar[j]
                for c in range(dx.shape[0]):
                    s -= Kx[j, c] * dx[c]
                ucmd[j] = s
        else:
            for i in range(N_Q):
                e[i] = qref[k, i] - qm[i]
                if law_id == LAW_PID_TANH:
                    # Pérez Méndez 2022, eq. (3.57): sinh(x) / (1 + cosh(x)) = tanh(x / 2)
                    se[i] = math.tanh(0.5 * alpha * e[i])
                    sv[i] = math.tanh(0.5 * alpha * vm[i])
                else:
                    se[i] = e[i]
                    sv[i] = vm[i]
            if gcomp:
                r = reduced_gravity(qm, pc, gq, Wc, WPc, F)
                if not r >= 0.0:
                    status = STATUS_SINGULAR
                    break
            for i in range(N_Q):
                s = gq[i] if gcomp else 0.0
                for j in range(N_Q):
                    # Ki = 0 and the integral stays 0 for a PD
                    s += Kp[i, j] * se[j] - Kv[i, j] * sv[j] + Ki[i, j] * zint[j]
                tau[i] = s
            for j in range(N_U):
                s = 0.0
                for i in range(N_Q):
                    s += Binv[j, i] * tau[i]
                ucmd[j] = s
        # ---- saturation
        for j in range(N_U):
            v = ucmd[j]
            if lim[j] == lim[j]:
                if v > lim[j]:
                    v = lim[j]
                elif v < -lim[j]:
                    v = -lim[j]
            usat[j] = v
        # ---- integral update (forward Euler at the sample rate) with anti-windup
        if law_id == LAW_PID or law_id == LAW_PID_TANH:
            for i in range(N_Q):
                s = 0.0
                for j in range(N_U):
                    s += Ec[i, j] * usat[j]
                tau_sat[i] = s
            for i in range(N_Q):
                inc = se[i]
                saturated = abs(tau_sat[i] - tau[i]) > 1e-12 * (1.0 + abs(tau[i]))
                if aw == AW_CLAMP:
                    # conditional integration: hold while saturated and the error pushes
                    # further into the limit
                    if saturated and se[i] * tau[i] > 0.0:
                        inc = 0.0
                elif aw == AW_BACK_CALCULATION and saturated and Ki[i, i] > 0.0:
                    inc += (tau_sat[i] - tau[i]) / (Ki[i, i] * Tt[i])
                zint[i] += h * inc
        # ---- zero-order hold, optional one-sample delay
        for j in range(N_U):
            if delay and k > 0:
                uapp[j] = uprev[j]
            else:
                uapp[j] = usat[j]
            uprev[j] = usat[j]
        for i in range(N_Q):
            out_q[k, i] = q[i]
            out_qd[k, i] = qd[i]
        for j in range(N_U):
            out_u[k, j] = uapp[j]
            out_ucmd[k, j] = ucmd[j]
        done = k
        if k == nsamp:
            break
        # ---- plant between samples (E u is constant there for unconstrained plants)
        if N_DEP == 0:
            for i in range(N_Q):
                s = 0.0
                for j in range(N_U):
                    s += Eq[i, j] * uapp[j]
                S[R_FU, i] = s
        for _s in range(nsub):
            r = advance(S, uapp, dt, p, fr, W, WP, has_cap, stats, F)
            if not r >= 0.0:
                status = STATUS_SINGULAR
                break
            if r > res_max:
                res_max = r
            if has_stops:
                nstop += joint_stops(S, stops)
        if status != STATUS_OK:
            break
        for i in range(N_Q):
            if not (abs(q[i]) < DIVERGED and abs(qd[i]) < DIVERGED):
                status = STATUS_DIVERGED
        if status != STATUS_OK:
            break
    stats[ST_RESIDUAL] = res_max
    stats[ST_SAMPLES] = done
    stats[ST_STATUS] = status
    stats[ST_STOP_CONTACTS] = nstop
    return status
