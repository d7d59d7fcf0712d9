"""Closed-loop simulation kernel (a template compiled by numba, see `codegen`).

`ctrlcheck.simulate.codegen` pastes this text after a generated prelude that
defines the sizes `N_Q`, `N_U`, ... and the plant's functions (`mass_full`,
`bias_full`, ..., `rk4`, in all coordinates ρ, parameters as an array argument,
each taking the address array ``F`` of a symbolic model's compiled callbacks as
its last argument), and compiles the result as one module with
``numba.njit(cache=True)``, followed by `_control` (the sampled controller and
`run`) and preceded by the integer codes of `ctrlcheck.simulate.codes`. Everything
runs without Python objects: one call of `run` is one whole simulation.

What one call does (Alvarado, Campa & Ollervides, sec. V and Pérez Méndez 2022, sec. 4.1
describe the hardware loop this reproduces):

* The controller runs at the sample instants t_k = k h. It measures q (optionally
  quantized to the encoder resolution) and q̇ (true, backward difference, or a
  backward difference through a second-order low-pass filter, as Alvarado, Campa & Ollervides does),
  computes the command, saturates it at the actuator limits and holds it
  constant until t_{k+1} (zero-order hold), optionally one sample late
  (computation delay).
* Between samples the plant is integrated by the classical fourth-order
  Runge-Kutta method with ``nsub`` equal substeps (the caller picks ``nsub`` by
  step halving until the position error estimate is below its tolerance).
* Joint friction is Pérez Méndez 2022, eq. (2.127): B q̇ + Fc sign(q̇) while a joint slides,
  and, while it is at rest, whatever force keeps it at rest up to the static
  limit fe. This is a switching (Karnopp-type) model, not a regularized one: a
  joint whose velocity reaches zero is *stuck* (q̈_i = 0 is imposed and the
  friction force is the constraint force that achieves it); it breaks away when
  that force would exceed fe, and then slides with the Coulomb level Fc. The
  instant a sliding joint's velocity crosses zero is located by a secant step
  inside the substep, so the velocity is set to zero at (very nearly) that
  instant rather than at the end of the substep; a joint slower than Karnopp's
  velocity band `V_STICK` at the start of a substep counts as at rest; release
  is checked at the start of every substep, so a breakaway is late by at most one
  substep (the step-halving error estimate then converges at first order, and
  says so by not shrinking fourfold).

Misprints of Pérez Méndez 2022 handled here (checked by deriving (2.129) from (2.127)):

* eq. (2.129) prints d/dt [q̇; q̈] = [q̇; M⁻¹(q)[τ − C q̇ − B q̇ − Fc signo(q̇) −
  Fe(1 − |signo(q̇)|)]]. The left-hand side should be d/dt [q; q̇], the bracket
  lacks the gravity vector g(q) that (2.127) and (2.128) contain, and the stiction
  term is the constant Fe where (2.127) has sat(τ; fe). The kernel integrates
  M q̈ = τ − C q̇ − g − B q̇ − f with the friction f of (2.127) as described above.

Pérez Méndez 2022, eq. (2.127) writes the stuck friction as sat(τ; fe) with τ the applied
torque. The force the joint must hold is the net generalized force on it
(τ minus gravity, Coriolis and the inertial coupling to the joints that do
move), which is τ only for one joint without gravity; the kernel uses the net
force, computed from the constrained equations of motion.

Constrained plants (a ``lagrangian`` spec with ``constraints:``) are integrated
in the independent coordinates q; at every evaluation the dependent ones are
solved from γ(ρ) = 0 by Newton's method starting from the previous solution,
R(ρ) = [I; −D_d⁻¹ D_i] maps velocities (Alvarado, Campa & Ollervides, eq. (6)), and the reduced
equation Rᵀ M R q̈ = Rᵀ(E u − C ρ̇ − g − f − M c) with ρ̈ = R q̈ + c, c the
constraint curvature term −D_d⁻¹ (ρ̇ᵀ ∂²γ ρ̇) on the dependent rows, is solved
(Alvarado, Campa & Ollervides, eqs. (6)-(7), (13)). The largest |γ| left by Newton is reported.
"""
# The prelude block must stay first (codegen replaces it), so imports are not sorted:
# ruff: noqa: I001
# A numba template: numba infers every type from the arguments at compile time, so the
# functions carry no annotations.
# mypy: allow-untyped-defs

# --- prelude ---
from ctrlcheck.simulate._stub import (
    DEP,
    IND,
    N_ALL,
    N_DEP,
    N_Q,
    N_U,
    N_Z,
    R_ACC,
    R_CAP,
    R_COUL,
    R_DIR,
    R_F,
    R_FS,
    R_HELD,
    R_L,
    R_M,
    R_Q,
    R_QD,
    R_QDD,
    R_QN,
    R_SQ,
    R_SV,
    R_VEL,
    R_VISC,
    R_VN,
    ST_BREAKAWAYS,
    ST_REST_EVENTS,
    W_EXTRA,
    bias_full,
    gamma,
    gravity_full,
    inputmap_full,
    jac,
    mass_full,
    njit,
    njit_inline,
    outputs_full,
    outputs_jac_full,
    quad,
    rk4,
    stage_accel,
)
# --- end prelude ---
import math

import numpy as np


#: Newton on γ(ρ) = 0 stops at this max |γ| (units of the constraints, e.g. metres).
NEWTON_TOL = 1e-13
#: A pivot smaller than this times the largest entry means a singular matrix.
PIVOT_RTOL = 1e-12
#: Karnopp's velocity band (rad/s or m/s): a sliding joint slower than this at the start of
#: a substep is treated as at rest. Without it a joint whose drive force decays to exactly
#: the Coulomb level approaches zero velocity asymptotically and creeps forever (D. Karnopp,
#: "Computer simulation of stick-slip friction in mechanical dynamic systems", ASME J. Dyn.
#: Syst. Meas. Control 107 (1985) 100-103).
V_STICK = 1e-6
#: A state beyond this (rad or m, per second for velocities) counts as diverged.
DIVERGED = 1e6



@njit_inline
def _sign(x):
    if x > 0.0:
        return 1.0
    if x < 0.0:
        return -1.0
    return 0.0


@njit_inline
def lu_factor(A, n, a, perm):
    """Factor A[:n, :n] by LU with partial pivoting into a, perm.

    Returns the smallest |pivot| relative to the largest |entry| (0 when singular).
    """
    scale = 0.0
    for i in range(n):
        perm[i] = i
        for j in range(n):
            a[i, j] = A[i, j]
            if abs(a[i, j]) > scale:
                scale = abs(a[i, j])
    if scale == 0.0:
        return 0.0
    smallest = math.inf
    for c in range(n):
        pr = c
        best = abs(a[c, c])
        for r in range(c + 1, n):
            if abs(a[r, c]) > best:
                best = abs(a[r, c])
                pr = r
        if best < smallest:
            smallest = best
        if best <= PIVOT_RTOL * scale:
            return 0.0
        if pr != c:
            for j in range(n):
                tmp = a[c, j]
                a[c, j] = a[pr, j]
                a[pr, j] = tmp
            tp = perm[c]
            perm[c] = perm[pr]
            perm[pr] = tp
        inv = 1.0 / a[c, c]
        for r in range(c + 1, n):
            f = a[r, c] * inv
            a[r, c] = f
            if f != 0.0:
                for j in range(c + 1, n):
                    a[r, j] -= f * a[c, j]
    return smallest / scale


@njit_inline
def lu_apply(a, perm, n, b, x):
    """Solve with the factors of `lu_factor`: x = A⁻¹ b (b and x may not alias)."""
    for i in range(n):
        x[i] = b[perm[i]]
    for i in range(n):
        s = x[i]
        for j in range(i):
            s -= a[i, j] * x[j]
        x[i] = s
    for i in range(n - 1, -1, -1):
        s = x[i]
        for j in range(i + 1, n):
            s -= a[i, j] * x[j]
        x[i] = s / a[i, i]


@njit_inline
def masked_solve(M, b, held, L, x):
    """Solve x = M⁻¹ b with the held coordinates fixed (x_i = 0 where held[i] != 0).

    M is the (reduced) inertia matrix, symmetric positive definite, and so is the
    matrix with the held rows and columns replaced by the identity: a Cholesky
    factorization without pivoting is stable. Returns False if M is not positive
    definite (e.g. a singular mechanism).
    """
    for j in range(N_Q):
        if held[j] != 0.0:
            for i in range(j, N_Q):
                L[i, j] = 0.0
            L[j, j] = 1.0
            continue
        s = M[j, j]
        for k in range(j):
            s -= L[j, k] * L[j, k]
        if not s > 0.0:
            return False
        d = math.sqrt(s)
        L[j, j] = d
        for i in range(j + 1, N_Q):
            if held[i] != 0.0:
                L[i, j] = 0.0
            else:
                t = M[i, j]
                for k in range(j):
                    t -= L[i, k] * L[j, k]
                L[i, j] = t / d
    for i in range(N_Q):
        s = 0.0 if held[i] != 0.0 else b[i]
        for k in range(i):
            s -= L[i, k] * x[k]
        x[i] = s / L[i, i]
    for i in range(N_Q - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, N_Q):
            s -= L[k, i] * x[k]
        x[i] = s / L[i, i]
    return True


# Offsets of the constrained-plant scratch in one flat array (passing a tuple of many
# arrays through the hot functions costs far more than the arithmetic).
_NK = max(N_DEP, 1)
_NU1 = max(N_U, 1)
O_RHO = 0
O_R = O_RHO + N_ALL
O_RHOD = O_R + N_ALL * N_Q
O_MF = O_RHOD + N_ALL
O_HF = O_MF + N_ALL * N_ALL
O_E = O_HF + N_ALL
O_D = O_E + N_ALL * _NU1
O_LU = O_D + _NK * N_ALL
O_GK = O_LU + _NK * _NK
O_CK = O_GK + _NK
O_MR = O_CK + _NK
O_COL = O_MR + N_ALL * N_Q
O_SOL = O_COL + _NK
#: the plant functions' own scratch (the chain route's rigid-body work arrays)
O_RB = O_SOL + _NK
W_SIZE = O_RB + W_EXTRA


@njit
def make_work():
    """Scratch of `configure` / `constrained_dynamics` (ρ keeps the last dependent solution)."""
    return np.zeros(W_SIZE), np.zeros(_NK, dtype=np.int64)


@njit_inline
def _rho(W):
    return W[O_RHO:O_RHO + N_ALL]


@njit_inline
def _R(W):
    return W[O_R:O_R + N_ALL * N_Q].reshape((N_ALL, N_Q))


@njit
def configure(q, p, W, perm, F):
    """Solve the dependent coordinates from γ(ρ) = 0 and fill R(ρ).

    Newton from the last solution; R(ρ) as in Alvarado, Campa & Ollervides, eq. (6).
    Returns max |γ|, or NaN at a singular configuration.
    """
    rho = _rho(W)
    for i in range(N_Q):
        rho[IND[i]] = q[i]
    if N_DEP == 0:
        return 0.0
    R = _R(W)
    D = W[O_D:O_D + _NK * N_ALL].reshape((_NK, N_ALL))
    lu = W[O_LU:O_LU + _NK * _NK].reshape((_NK, _NK))
    gk = W[O_GK:O_GK + _NK]
    col = W[O_COL:O_COL + _NK]
    sol = W[O_SOL:O_SOL + _NK]
    res = math.inf
    for _it in range(40):
        gamma(rho, p, gk, F)
        res = 0.0
        for j in range(N_DEP):
            if abs(gk[j]) > res:
                res = abs(gk[j])
        if not res < math.inf:
            return math.nan
        jac(rho, p, D, F)
        for r in range(N_DEP):
            for c in range(N_DEP):
                lu[r, c] = D[r, DEP[c]]
        if lu_factor(lu, N_DEP, lu, perm) == 0.0:
            return math.nan
        if res <= NEWTON_TOL:
            break
        for j in range(N_DEP):
            col[j] = -gk[j]
        lu_apply(lu, perm, N_DEP, col, sol)
        for j in range(N_DEP):
            rho[DEP[j]] += sol[j]
    if res > 1e-9:
        return math.nan
    # R: identity on the independent rows, -D_d^{-1} D_i on the dependent ones
    for a in range(N_ALL):
        for i in range(N_Q):
            R[a, i] = 0.0
    for i in range(N_Q):
        R[IND[i], i] = 1.0
        for j in range(N_DEP):
            col[j] = -D[j, IND[i]]
        lu_apply(lu, perm, N_DEP, col, sol)
        for j in range(N_DEP):
            R[DEP[j], i] = sol[j]
    return res


@njit
def constrained_dynamics(q, qd, u, p, fr, M, f, W, perm, F):
    """Reduce the model of a constrained plant (Alvarado, Campa & Ollervides, eqs. (6)-(7), (13)).

    M̄ = Rᵀ M R (with motor inertia) and f = Rᵀ(E u − C ρ̇ − g − f_dep − M c). Returns the
    constraint residual (NaN at a singular configuration).
    """
    res = configure(q, p, W, perm, F)
    rho = _rho(W)
    R = _R(W)
    rhod = W[O_RHOD:O_RHOD + N_ALL]
    Mf = W[O_MF:O_MF + N_ALL * N_ALL].reshape((N_ALL, N_ALL))
    hf = W[O_HF:O_HF + N_ALL]
    E = W[O_E:O_E + N_ALL * _NU1].reshape((N_ALL, _NU1))
    lu = W[O_LU:O_LU + _NK * _NK].reshape((_NK, _NK))
    gk = W[O_GK:O_GK + _NK]
    ck = W[O_CK:O_CK + _NK]
    MR = W[O_MR:O_MR + N_ALL * N_Q].reshape((N_ALL, N_Q))
    if not res >= 0.0:
        return math.nan
    for a in range(N_ALL):
        s = 0.0
        for i in range(N_Q):
            s += R[a, i] * qd[i]
        rhod[a] = s
    quad(rho, rhod, p, gk, F)  # ρ̇ᵀ ∂²γ_j ρ̇ = Ḋ ρ̇ (Alvarado, Campa & Ollervides, eq. (13))
    lu_apply(lu, perm, N_DEP, gk, ck)  # ρ̈_dep = R_dep q̈ − D_d⁻¹ Ḋ ρ̇
    mass_full(rho, p, Mf, F)
    bias_full(rho, rhod, p, hf, F)
    inputmap_full(p, E, F)
    for a in range(N_ALL):
        s = 0.0
        for j in range(N_U):
            s += E[a, j] * u[j]
        hf[a] -= s
    for j in range(N_DEP):
        a = DEP[j]
        hf[a] += fr[0, a] * rhod[a] + fr[1, a] * _sign(rhod[a])
    for a in range(N_ALL):
        s = 0.0
        for j in range(N_DEP):
            s -= Mf[a, DEP[j]] * ck[j]
        hf[a] += s
    for a in range(N_ALL):
        for i in range(N_Q):
            s = 0.0
            for b in range(N_ALL):
                s += Mf[a, b] * R[b, i]
            MR[a, i] = s
    for i in range(N_Q):
        for j in range(N_Q):
            s = 0.0
            for a in range(N_ALL):
                s += R[a, i] * MR[a, j]
            M[i, j] = s
        s = 0.0
        for a in range(N_ALL):
            s -= R[a, i] * hf[a]
        f[i] = s
    return res


@njit_inline
def reduced_gravity(q, p, g, W, perm, F):
    """ḡ(q) = Rᵀ g(ρ(q)) (gravity compensation of the control laws)."""
    if N_DEP == 0:
        gravity_full(q, p, g, F)
        return 0.0
    res = configure(q, p, W, perm, F)
    rho = _rho(W)
    R = _R(W)
    hf = W[O_HF:O_HF + N_ALL]
    gravity_full(rho, p, hf, F)
    for i in range(N_Q):
        s = 0.0
        for a in range(N_ALL):
            s += R[a, i] * hf[a]
        g[i] = s
    return res


@njit_inline
def output_state(q, qd, p, z, zd, H, W, perm, F):
    """Compute z = h(ρ(q)) and ż = ∂h/∂ρ R q̇ (state feedback on output coordinates)."""
    res = configure(q, p, W, perm, F)
    rho = _rho(W)
    R = _R(W)
    outputs_full(rho, p, z, F)
    outputs_jac_full(rho, p, H, F)
    for r in range(N_Z):
        s = 0.0
        for i in range(N_Q):
            hr = 0.0
            if N_DEP == 0:
                hr = H[r, i]
            else:
                for a in range(N_ALL):
                    hr += H[r, a] * R[a, i]
            s += hr * qd[i]
        zd[r] = s
    return res


@njit
def accel(S, s, u, p, fr, W, WP, F):
    """Compute q̈ of a constrained plant at the stage in rows R_SQ, R_SV into row s.

    The held joints are fixed (q̈_i = 0); row R_F gets the force minus the sliding
    friction.
    """
    q = S[R_SQ]
    qd = S[R_SV]
    M = S[R_M:R_M + N_Q]
    f = S[R_F]
    res = constrained_dynamics(q, qd, u, p, fr, M, f, W, WP, F)
    if not res >= 0.0:
        return math.nan
    for i in range(N_Q):
        f[i] -= S[R_VISC, i] * qd[i] + S[R_COUL, i] * S[R_DIR, i]
    if not masked_solve(M, f, S[R_HELD], S[R_L:R_L + N_Q], S[s]):
        return math.nan
    return res


@njit_inline
def stick_update(S, u, p, fr, W, WP, F):
    """Decide which joints at rest stay stuck (|net force| <= fe) and which break away.

    A joint at rest (|q̇_i| below Karnopp's velocity band `V_STICK`; its velocity is set
    to 0) is first held. With the held set, the net force on
    each held joint is d_i = (E u − C q̇ − g)_i − Σ_j M_ij q̈_j (the friction it needs);
    the one exceeding its static limit fe_i by the largest ratio is released to slide
    in the direction of d_i, and the rest are re-examined, until every held joint has
    |d_i| <= fe_i. Returns the number of breakaways.
    """
    anyheld = False
    for i in range(N_Q):
        if S[R_CAP, i] != 0.0 and abs(S[R_QD, i]) < V_STICK:
            S[R_QD, i] = 0.0
            S[R_HELD, i] = 1.0
            S[R_DIR, i] = 0.0
            anyheld = True
        else:
            S[R_HELD, i] = 0.0
            S[R_DIR, i] = _sign(S[R_QD, i])
    if not anyheld:
        return 0
    released = 0
    for _it in range(N_Q + 1):
        for i in range(N_Q):
            S[R_SQ, i] = S[R_Q, i]
            S[R_SV, i] = S[R_QD, i]
        stage_accel(S, R_QDD, u, p, fr, W, WP, F)
        worst = -1
        ratio = 1.0
        dw = 0.0
        for i in range(N_Q):
            if S[R_HELD, i] != 0.0:
                d = S[R_F, i]
                for j in range(N_Q):
                    d -= S[R_M + i, j] * S[R_QDD, j]
                r = abs(d) / S[R_FS, i]
                if r > ratio:
                    ratio = r
                    worst = i
                    dw = d
        if worst < 0:
            break
        S[R_HELD, worst] = 0.0
        S[R_DIR, worst] = _sign(dw)
        released += 1
    return released


@njit_inline
def _stage(S, s, c):
    """Velocity of stage s into row R_VEL + s; position and velocity of stage s + 1."""
    for i in range(N_Q):
        v_stage = S[R_SV, i]
        S[R_VEL + s, i] = v_stage
        S[R_SQ, i] = S[R_Q, i] + c * v_stage
        S[R_SV, i] = S[R_QD, i] + c * S[R_ACC + s, i]


@njit_inline
def rk4_direct(S, dt, u, p, fr, W, WP, F):
    """Take one classical Runge-Kutta step of size dt from rows R_Q, R_QD into R_QN, R_VN.

    Held joints and slip directions stay fixed; returns the constraint residual.

    The prelude's ``rk4`` calls this, or, for a symbolic plant without constraints, the
    copy of this block compiled into the plant's model module (one call per step through
    a function pointer instead of one per stage).
    """
    res = 0.0
    for i in range(N_Q):
        S[R_SQ, i] = S[R_Q, i]
        S[R_SV, i] = S[R_QD, i]
    ok = True
    for s in range(4):
        r = stage_accel(S, R_ACC + s, u, p, fr, W, WP, F)
        ok = ok and r >= 0.0
        res = max(res, r)
        _stage(S, s, 0.5 * dt if s < 2 else dt)
    for i in range(N_Q):
        g = 1.0 - S[R_HELD, i]  # a held joint does not move
        S[R_QN, i] = S[R_Q, i] + g * dt / 6.0 * (S[R_VEL, i] + 2.0 * S[R_VEL + 1, i]
                                                 + 2.0 * S[R_VEL + 2, i] + S[R_VEL + 3, i])
        S[R_VN, i] = g * (S[R_QD, i] + dt / 6.0 * (S[R_ACC, i] + 2.0 * S[R_ACC + 1, i]
                                                   + 2.0 * S[R_ACC + 2, i] + S[R_ACC + 3, i]))
    return res if ok else math.nan


@njit_inline
def _crossed(S, i):
    """Sliding joint i whose velocity changed sign (or reached 0) over the trial step."""
    return (S[R_CAP, i] != 0.0 and S[R_HELD, i] == 0.0 and S[R_DIR, i] != 0.0
            and S[R_VN, i] * S[R_DIR, i] <= 0.0)


@njit
def advance(S, u, dt, p, fr, W, WP, has_cap, stats, F):
    """Integrate one substep dt, locating the instants where sliding joints come to rest.

    A trial RK4 step over what is left of the substep; if a sliding joint's velocity
    changes sign in it, the step is redone up to the secant estimate of that instant,
    the joint is put at rest, and the rest of the substep follows.
    """
    if not has_cap:  # no Coulomb friction or stiction: a plain RK4 step
        r = rk4(S, dt, u, p, fr, W, WP, F)
        for i in range(N_Q):
            S[R_Q, i] = S[R_QN, i]
            S[R_QD, i] = S[R_VN, i]
        return r
    rem = dt
    res = 0.0
    max_events = 4 * N_Q + 4
    events = 0
    step = dt
    trial = True
    keep = -1
    while True:
        if trial:
            stats[ST_BREAKAWAYS] += stick_update(S, u, p, fr, W, WP, F)
            step = rem
        r = rk4(S, step, u, p, fr, W, WP, F)
        if not r >= 0.0:
            return math.nan
        if r > res:
            res = r
        theta = 1.0
        who = -1
        for i in range(N_Q):
            if _crossed(S, i):
                v0 = S[R_QD, i]
                v1 = S[R_VN, i]
                th = v0 / (v0 - v1) if v0 != v1 else 0.0
                if th < theta:
                    theta = th
                    who = i
        if trial and who < 0:
            for i in range(N_Q):
                S[R_Q, i] = S[R_QN, i]
                S[R_QD, i] = S[R_VN, i]
            return res
        if trial and (theta * rem <= 1e-9 * dt or events >= max_events):
            # the crossing is at the start (or too many events): rest from here
            for i in range(N_Q):
                S[R_Q, i] = S[R_QN, i]
                S[R_QD, i] = 0.0 if _crossed(S, i) else S[R_VN, i]
            stats[ST_REST_EVENTS] += 1.0
            return res
        if trial:
            step = theta * rem  # redo up to the secant estimate of the rest instant
            trial = False
            keep = who
            continue
        for i in range(N_Q):
            S[R_Q, i] = S[R_QN, i]
            S[R_QD, i] = 0.0 if (_crossed(S, i) or i == keep) else S[R_VN, i]
        stats[ST_REST_EVENTS] += 1.0
        events += 1
        rem -= step
        trial = True
        if rem <= 1e-12 * dt:
            return res
