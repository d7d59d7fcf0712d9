"""The articulated-body algorithm (ABA) over the packed chain of `_rigid`.

The articulated-body algorithm (ABA) for q̈ over the packed chain of `_rigid` (a template
compiled by numba after `_rigid`, in the rigid-body module only: the simulation computes q̈ by
CRBA, RNEA and a Cholesky solve, which also give the M that stick-slip friction needs).

R. Featherstone, *Rigid Body Dynamics Algorithms*, Springer 2008, Table 7.1, in the
joint-frame conventions of Pinocchio (see `_rigid`); the transforms come from `_rigid`'s
`_pose` as full 6×6 matrices.
"""
# The prelude block must stay first (codegen replaces it), so imports are not sorted:
# ruff: noqa: I001

# --- prelude ---
from ctrlcheck.simulate._stub import (
    J_ARMATURE,
    J_AXIS,
    J_INERTIA,
    J_KIND,
    J_PARENT,
    J_SIZE,
    N_ALL,
    P_GRAVITY,
    W_JOINT,
    njit,
    njit_inline,
    rb_pose,
)
# --- end prelude ---
from typing import Any

import numpy as np


@njit_inline
def _motion_subspace(p: Any, i: Any, S: Any) -> None:
    """S_i: (axis; 0) for a revolute joint, (0; axis) for a prismatic one."""
    b = i * J_SIZE
    for k in range(6):
        S[k] = 0.0
    off = 0 if p[b + J_KIND] == 0.0 else 3
    S[off] = p[b + J_AXIS]
    S[off + 1] = p[b + J_AXIS + 1]
    S[off + 2] = p[b + J_AXIS + 2]


@njit_inline
def _xmul6(Xi: Any, x: Any, out: Any) -> None:
    """Compute out = X x (6×6 times 6)."""
    for r in range(6):
        s = 0.0
        for c in range(6):
            s += Xi[r, c] * x[c]
        out[r] = s


@njit_inline
def _xtmul_add(Xi: Any, x: Any, out: Any) -> None:
    """Add Xᵀ x to out (forces back to the parent frame)."""
    for c in range(6):
        s = 0.0
        for r in range(6):
            s += Xi[r, c] * x[r]
        out[c] += s


@njit_inline
def _congruence_add(Xi: Any, C: Any, T: Any, out: Any) -> None:
    """Add Xᵀ C X to out (a spatial inertia moved to the parent frame), T scratch."""
    for k in range(6):
        for c in range(6):
            t = 0.0
            for l_ in range(6):
                t += C[k, l_] * Xi[l_, c]
            T[k, c] = t
    for r in range(6):
        for c in range(6):
            s = 0.0
            for k in range(6):
                s += Xi[k, r] * T[k, c]
            out[r, c] += s


@njit
def rb_transforms(q: Any, p: Any, w: Any) -> Any:
    """Return the 6×6 motion transforms X_i at q (n × 6 × 6, from `rb_pose`)."""
    X = np.zeros((N_ALL, 6, 6))
    for i in range(N_ALL):
        x = i * W_JOINT
        rb_pose(q[i], p, i * J_SIZE, w, x)
        for r in range(3):
            for c in range(3):
                X[i, r, c] = w[x + 3 * r + c]
                X[i, 3 + r, 3 + c] = w[x + 3 * r + c]
                X[i, 3 + r, c] = w[x + 9 + 3 * r + c]
    return X


@njit_inline
def _aba_out(q: Any, qd: Any, p: Any, X: Any, IA: Any, v: Any, c: Any, pA: Any, S: Any,
             w: Any) -> None:
    """ABA, first sweep: velocities, bias accelerations c_i and bias forces p_i^A."""
    for i in range(N_ALL):
        b = i * J_SIZE
        par = int(p[b + J_PARENT])
        _motion_subspace(p, i, S)
        vi = v[i]
        if par < 0:
            for k in range(6):
                vi[k] = S[k] * qd[i]
        else:
            _xmul6(X[i], v[par], vi)
            for k in range(6):
                vi[k] += S[k] * qd[i]
        # c_i = v_i ×m (S q̇)
        ci = c[i]
        ws0, ws1, ws2 = S[0] * qd[i], S[1] * qd[i], S[2] * qd[i]
        vs0, vs1, vs2 = S[3] * qd[i], S[4] * qd[i], S[5] * qd[i]
        ci[0] = vi[1] * ws2 - vi[2] * ws1
        ci[1] = vi[2] * ws0 - vi[0] * ws2
        ci[2] = vi[0] * ws1 - vi[1] * ws0
        ci[3] = vi[1] * vs2 - vi[2] * vs1 + vi[4] * ws2 - vi[5] * ws1
        ci[4] = vi[2] * vs0 - vi[0] * vs2 + vi[5] * ws0 - vi[3] * ws2
        ci[5] = vi[0] * vs1 - vi[1] * vs0 + vi[3] * ws1 - vi[4] * ws0
        In = p[b + J_INERTIA:b + J_INERTIA + 36].reshape((6, 6))
        for r in range(6):
            h = 0.0
            for cc in range(6):
                IA[i, r, cc] = In[r, cc]
                h += In[r, cc] * vi[cc]
            w[r] = h
        pi = pA[i]
        pi[0] = vi[1] * w[2] - vi[2] * w[1] + vi[4] * w[5] - vi[5] * w[4]
        pi[1] = vi[2] * w[0] - vi[0] * w[2] + vi[5] * w[3] - vi[3] * w[5]
        pi[2] = vi[0] * w[1] - vi[1] * w[0] + vi[3] * w[4] - vi[4] * w[3]
        pi[3] = vi[1] * w[5] - vi[2] * w[4]
        pi[4] = vi[2] * w[3] - vi[0] * w[5]
        pi[5] = vi[0] * w[4] - vi[1] * w[3]


@njit_inline
def _aba_in(tau: Any, p: Any, X: Any, IA: Any, c: Any, pA: Any, U: Any, D: Any, uu: Any,
            S: Any) -> None:
    """ABA, second sweep: articulated inertias and bias forces passed to the parents."""
    Ia = np.zeros((6, 6))
    T = np.zeros((6, 6))
    pa = np.zeros(6)
    for i in range(N_ALL - 1, -1, -1):
        b = i * J_SIZE
        _motion_subspace(p, i, S)
        Ui = U[i]
        for r in range(6):
            s = 0.0
            for cc in range(6):
                s += IA[i, r, cc] * S[cc]
            Ui[r] = s
        d = p[b + J_ARMATURE]
        su = 0.0
        for k in range(6):
            d += S[k] * Ui[k]
            su += S[k] * pA[i, k]
        D[i] = d
        uu[i] = tau[i] - su
        par = int(p[b + J_PARENT])
        if par >= 0:
            for r in range(6):
                for cc in range(6):
                    Ia[r, cc] = IA[i, r, cc] - Ui[r] * Ui[cc] / d
            for r in range(6):
                s = pA[i, r] + Ui[r] * uu[i] / d
                for cc in range(6):
                    s += Ia[r, cc] * c[i, cc]
                pa[r] = s
            _congruence_add(X[i], Ia, T, IA[par])
            _xtmul_add(X[i], pa, pA[par])


@njit
def rb_forward(q: Any, qd: Any, tau: Any, p: Any, w: Any, qdd: Any) -> Any:
    """Compute q̈ = M⁻¹(τ − C q̇ − g) by the ABA (Featherstone 2008, Table 7.1).

    q̈ = M⁻¹(τ − C q̇ − g) by the ABA, Featherstone 2008, Table 7.1 (with the rotor inertia
    G²Jm in each joint's D_i, as Pinocchio's ``aba`` with ``armature``); w a scratch of RB_WORK
    floats.
    """
    n = N_ALL
    X = rb_transforms(q, p, w)
    IA = np.zeros((n, 6, 6))
    v = np.zeros((n, 6))
    c = np.zeros((n, 6))
    pA = np.zeros((n, 6))
    U = np.zeros((n, 6))
    D = np.zeros(n)
    uu = np.zeros(n)
    S = np.zeros(6)
    a = np.zeros(6)
    g = np.zeros(6)
    _aba_out(q, qd, p, X, IA, v, c, pA, S, g)
    _aba_in(tau, p, X, IA, c, pA, U, D, uu, S)
    for i in range(n):
        b = i * J_SIZE
        par = int(p[b + J_PARENT])
        _motion_subspace(p, i, S)
        if par < 0:
            for k in range(6):
                g[k] = 0.0
            g[3] = -p[P_GRAVITY]
            g[4] = -p[P_GRAVITY + 1]
            g[5] = -p[P_GRAVITY + 2]
            _xmul6(X[i], g, a)
        else:
            _xmul6(X[i], c[par], a)  # c[par] holds the parent's acceleration by now
        for k in range(6):
            a[k] += c[i, k]
        s = uu[i]
        for k in range(6):
            s -= U[i, k] * a[k]
        qdd[i] = s / D[i]
        for k in range(6):
            c[i, k] = a[k] + S[k] * qdd[i]  # c now holds the joint's acceleration
    return qdd
