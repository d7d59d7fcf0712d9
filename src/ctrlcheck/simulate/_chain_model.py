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
    _rb_inverse,
    _rb_mass,
    _rb_transforms,
    masked_solve,
    njit,
    njit_inline,
    rb_inverse,
    rb_mass,
    rb_transforms,
    rb_views,
    rk4_direct,
)
# --- end prelude ---
import math

import numpy as np


W_EXTRA = RB_WORK


@njit
def mass_full(r, p, out, F):
    """M(q) with the rotor inertias (CRBA)."""
    w = np.zeros(RB_WORK)
    X, Ic, _v, _a, _f, tmp, _zq, _tau = rb_views(w)
    rb_transforms(r, p, X)
    rb_mass(p, X, Ic, tmp, out)


@njit
def bias_full(r, rd, p, out, F):
    """C(q, q̇) q̇ + g(q) (RNEA with q̈ = 0)."""
    w = np.zeros(RB_WORK)
    X, _Ic, v, a, f, tmp, zq, _tau = rb_views(w)
    rb_transforms(r, p, X)
    rb_inverse(r, rd, zq, p, True, X, v, a, f, tmp, out)


@njit
def gravity_full(r, p, out, F):
    """g(q) (RNEA with q̇ = q̈ = 0)."""
    w = np.zeros(RB_WORK)
    X, _Ic, v, a, f, tmp, zq, _tau = rb_views(w)
    rb_transforms(r, p, X)
    rb_inverse(r, zq, zq, p, True, X, v, a, f, tmp, out)


@njit
def inputmap_full(p, out, F):
    """E from the packed array."""
    mu = max(N_U, 1)
    for a_ in range(N_ALL):
        for j in range(mu):
            out[a_, j] = p[P_E + a_ * mu + j]


@njit
def friction_all(p, visc, coul, stat, F):
    """Viscous, Coulomb and static friction per joint from the packed array."""
    for i in range(N_ALL):
        visc[i] = p[P_VISC + i]
        coul[i] = p[P_COUL + i]
        stat[i] = p[P_STAT + i]


@njit
def limits_all(p, out, F):
    """Effort limit per input from the packed array (NaN: none)."""
    for j in range(max(N_U, 1)):
        out[j] = p[P_LIM + j]


@njit
def stage_accel(S, s, u, p, fr, W, WP, F):
    """q̈ at the stage in rows R_SQ, R_SV into row s, the held joints fixed: M by the CRBA
    and C q̇ + g by the RNEA at the stage, then the held-masked Cholesky solve of the
    kernel (`masked_solve`); row R_F gets the force minus the sliding friction and rows
    R_M the inertia matrix, which `stick_update` needs."""
    X, Ic, v, a, f, tmp, zq, tau = rb_views(W[O_RB:O_RB + RB_WORK])
    q = S[R_SQ]
    qd = S[R_SV]
    M = S[R_M:R_M + N_Q]
    # the rigid-body functions inlined here (once: this function is called, not inlined, by
    # the RK4 step and the stick-slip update), so the array views they share cost nothing
    _rb_transforms(q, p, X)
    _rb_mass(p, X, Ic, tmp, M)
    _rb_inverse(q, qd, zq, p, True, X, v, a, f, tmp, tau)
    for i in range(N_Q):
        S[R_F, i] = S[R_FU, i] - tau[i] - S[R_VISC, i] * qd[i] - S[R_COUL, i] * S[R_DIR, i]
    if not masked_solve(M, S[R_F], S[R_HELD], S[R_L:R_L + N_Q], S[s]):
        return math.nan
    return 0.0


@njit_inline
def rk4(S, dt, u, p, fr, W, WP, F):
    """The kernel's RK4 step with the stage function above inlined."""
    return rk4_direct(S, dt, u, p, fr, W, WP, F)


@njit_inline
def gamma(r, p, out, F):
    """No constraints on a tree."""


@njit_inline
def jac(r, p, out, F):
    """No constraints on a tree."""


@njit_inline
def quad(r, rd, p, out, F):
    """No constraints on a tree."""


@njit_inline
def outputs_full(r, p, out, F):
    """No output map on the chain route."""


@njit_inline
def outputs_jac_full(r, p, out, F):
    """No output map on the chain route."""
