"""The plant functions of the kernel for a rigid-body tree (a template, see `codegen`).

On the chain route `codegen` pastes, after its header, `_rigid` (CRBA, RNEA, ABA), this
file, `_metrics` and `_kernel`: the functions the kernel calls (``mass_full``,
``bias_full``, ``stage_accel``, ...) are thin calls into `_rigid` with the packed chain
``p``, and the input map, friction and limits are read from ``p`` too, so the module
depends only on the numbers of joints and inputs. ``F`` (the symbolic route's tuple of
compiled model functions) is unused here.
"""
# The prelude block must stay first (codegen replaces it), so imports are not sorted:
# ruff: noqa: I001

# --- prelude ---
from ctrlcheck.simulate._stub import (
    N_ALL,
    N_Q,
    N_U,
    O_RB,
    P_COUL,
    P_E,
    P_LIM,
    P_STAT,
    P_VISC,
    R_COUL,
    R_DIR,
    R_F,
    R_FU,
    R_HELD,
    R_L,
    R_M,
    R_SQ,
    R_SV,
    R_VISC,
    RB_WORK,
    njit,
    njit_inline,
    rb_mass,
    rb_mass_rows,
    rb_sweeps,
    rk4_direct,
)
# --- end prelude ---
import math
from typing import Any

import numpy as np


W_EXTRA = RB_WORK


@njit
def mass_full(r: Any, p: Any, out: Any, F: Any) -> None:
    """M(q) with the rotor inertias (CRBA)."""
    rb_mass(r, p, np.empty(RB_WORK), out)  # (every scratch entry is written before read)


@njit
def bias_full(r: Any, rd: Any, p: Any, out: Any, F: Any) -> None:
    """C(q, q̇) q̇ + g(q) (RNEA with q̈ = 0)."""
    Q = np.empty((2, N_ALL))
    for i in range(N_ALL):
        Q[0, i] = r[i]
        Q[1, i] = rd[i]
    rb_sweeps(Q, 0, 1, 1, p, True, True, False, False, np.empty(RB_WORK), 0,
              out.reshape((1, N_ALL)), 0)


@njit
def gravity_full(r: Any, p: Any, out: Any, F: Any) -> None:
    """g(q) (RNEA with q̇ = q̈ = 0)."""
    rb_sweeps(r.reshape((1, N_ALL)), 0, 0, 0, p, True, False, False, False, np.empty(RB_WORK),
              0, out.reshape((1, N_ALL)), 0)


@njit
def inputmap_full(p: Any, out: Any, F: Any) -> None:
    """E from the packed array."""
    mu = max(N_U, 1)
    for a_ in range(N_ALL):
        for j in range(mu):
            out[a_, j] = p[P_E + a_ * mu + j]


@njit
def friction_all(p: Any, visc: Any, coul: Any, stat: Any, F: Any) -> None:
    """Viscous, Coulomb and static friction per joint from the packed array."""
    for i in range(N_ALL):
        visc[i] = p[P_VISC + i]
        coul[i] = p[P_COUL + i]
        stat[i] = p[P_STAT + i]


@njit
def limits_all(p: Any, out: Any, F: Any) -> None:
    """Effort limit per input from the packed array (NaN: none)."""
    for j in range(max(N_U, 1)):
        out[j] = p[P_LIM + j]


@njit_inline
def _solve_rows(S: Any, s: Any) -> Any:
    """Solve M q̈ = f on the rows of S, the held joints fixed.

    Row s of S = M⁻¹ f with the held joints fixed (q̈_i = 0 where S[R_HELD, i] != 0), M in rows
    R_M, f in row R_F, the Cholesky factor into rows R_L: the kernel's `masked_solve` on the
    rows of S in place of views of them. False if M is not positive definite.
    """
    for j in range(N_Q):
        if S[R_HELD, j] != 0.0:
            for i in range(j, N_Q):
                S[R_L + i, j] = 0.0
            S[R_L + j, j] = 1.0
            continue
        d = S[R_M + j, j]
        for k in range(j):
            d -= S[R_L + j, k] * S[R_L + j, k]
        if not d > 0.0:
            return False
        d = math.sqrt(d)
        S[R_L + j, j] = d
        for i in range(j + 1, N_Q):
            if S[R_HELD, i] != 0.0:
                S[R_L + i, j] = 0.0
            else:
                t = S[R_M + i, j]
                for k in range(j):
                    t -= S[R_L + i, k] * S[R_L + j, k]
                S[R_L + i, j] = t / d
    for i in range(N_Q):
        t = 0.0 if S[R_HELD, i] != 0.0 else S[R_F, i]
        for k in range(i):
            t -= S[R_L + i, k] * S[s, k]
        S[s, i] = t / S[R_L + i, i]
    for i in range(N_Q - 1, -1, -1):
        t = S[s, i]
        for k in range(i + 1, N_Q):
            t -= S[R_L + k, i] * S[s, k]
        S[s, i] = t / S[R_L + i, i]
    return True


@njit
def stage_accel(S: Any, s: Any, u: Any, p: Any, fr: Any, W: Any, WP: Any, F: Any) -> Any:
    """Compute q̈ at the RK4 stage (M by the CRBA, C q̇ + g by the RNEA, one sweep pair).

    q̈ at the stage in rows R_SQ, R_SV into row s, the held joints fixed: M (CRBA) and C q̇ + g
    (RNEA) from one outward and one inward sweep sharing the transforms, then the held-masked
    Cholesky solve; row R_F gets the force minus the sliding friction and rows R_M the inertia
    matrix, which `stick_update` needs.
    """
    # everything on the flat scratch W[O_RB:] and the rows of S, by index (no views: they
    # cost reference counting); the sweeps are one compiled function shared with g(q)
    # τ = C q̇ + g goes to row R_F, then R_F = E u − τ − friction
    rb_sweeps(S, R_SQ, R_SV, R_SV, p, True, True, False, True, W, O_RB, S, R_F)
    rb_mass_rows(p, W, O_RB, S, R_M)
    for i in range(N_Q):
        S[R_F, i] = (S[R_FU, i] - S[R_F, i] - S[R_VISC, i] * S[R_SV, i]
                     - S[R_COUL, i] * S[R_DIR, i])
    if not _solve_rows(S, s):
        return math.nan
    return 0.0


@njit_inline
def rk4(S: Any, dt: Any, u: Any, p: Any, fr: Any, W: Any, WP: Any, F: Any) -> Any:
    """Take the kernel's RK4 step with the stage function above inlined."""
    return rk4_direct(S, dt, u, p, fr, W, WP, F)


@njit_inline
def gamma(r: Any, p: Any, out: Any, F: Any) -> None:
    """No constraints on a tree."""


@njit_inline
def jac(r: Any, p: Any, out: Any, F: Any) -> None:
    """No constraints on a tree."""


@njit_inline
def quad(r: Any, rd: Any, p: Any, out: Any, F: Any) -> None:
    """No constraints on a tree."""


@njit_inline
def outputs_full(r: Any, p: Any, out: Any, F: Any) -> None:
    """No output map on the chain route."""


@njit_inline
def outputs_jac_full(r: Any, p: Any, out: Any, F: Any) -> None:
    """No output map on the chain route."""
