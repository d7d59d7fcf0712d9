"""Rigid-body dynamics of a kinematic tree of 1-DOF joints (a template compiled by numba, see
`codegen`): the composite-rigid-body algorithm (CRBA) for M(q), the recursive Newton-Euler
algorithm (RNEA) for C(q, q̇) q̇ + g(q), and the articulated-body algorithm (ABA) for q̈,
after R. Featherstone, *Rigid Body Dynamics Algorithms*, Springer 2008, Tables 5.1 (RNEA),
6.2 (CRBA) and 7.1 (ABA), in the joint-frame conventions of Pinocchio (J. Carpentier et al.,
IEEE/SICE SII 2019; see `ctrlcheck.model.chain`).

Nothing here depends on a particular robot: the chain is a packed float array ``p`` (built
by `ctrlcheck.simulate.rigidbody.pack`), so one compiled module serves every chain with
``N_ALL`` joints and ``N_U`` inputs. Layout of ``p`` (``J_SIZE`` numbers per joint, then the
chain-wide data):

* joint i at ``i * J_SIZE``: kind (0 revolute, 1 prismatic), parent index (−1 = base), unit
  axis (3, joint frame), placement rotation R (9, row-major) and translation t (3) from the
  parent's joint frame to joint i's frame at q_i = 0, the 6×6 spatial inertia of body i about
  joint i's origin (36, row-major, (ω; v) ordering), the rotor inertia G²·Jm (armature);
* then gravity (3, base frame), the input map E (N_ALL × N_U, row-major), viscous, Coulomb and
  static friction per joint (NaN: no static limit), and the effort limit per input (NaN: none).

Spatial vectors are (angular; linear), motion transforms X map parent-frame motion to the
child frame: X = [[Rᵀ, 0], [−Rᵀ[t]×, Rᵀ]] for the child frame's pose (R, t) in the parent.
"""
# The prelude block must stay first (codegen replaces it), so imports are not sorted:
# ruff: noqa: I001

# --- prelude ---
from ctrlcheck.simulate._stub import N_ALL, N_U, njit, njit_inline
# --- end prelude ---
import math

import numpy as np


J_SIZE = 54
J_KIND = 0
J_PARENT = 1
J_AXIS = 2
J_ROT = 5
J_TRANS = 14
J_INERTIA = 17
J_ARMATURE = 53
P_GRAVITY = N_ALL * J_SIZE
P_E = P_GRAVITY + 3
P_VISC = P_E + N_ALL * max(N_U, 1)
P_COUL = P_VISC + N_ALL
P_STAT = P_COUL + N_ALL
P_LIM = P_STAT + N_ALL
P_SIZE = P_LIM + max(N_U, 1)
#: scratch per joint: X (36), composite/articulated inertia (36), v, a, f (6 each), a zero q̈
#: and τ (1 each); then 48 shared
RB_PER_JOINT = 92
RB_WORK = N_ALL * RB_PER_JOINT + 48


@njit_inline
def rb_views(w):
    """Scratch views (X, Ic, v, a, f, tmp, zero q̈, τ) in a flat array of RB_WORK floats
    (the zero q̈ must stay zero: nothing writes it)."""
    n = N_ALL
    X = w[0:36 * n].reshape((n, 6, 6))
    Ic = w[36 * n:72 * n].reshape((n, 6, 6))
    v = w[72 * n:78 * n].reshape((n, 6))
    a = w[78 * n:84 * n].reshape((n, 6))
    f = w[84 * n:90 * n].reshape((n, 6))
    tmp = w[90 * n:90 * n + 48]
    zq = w[90 * n + 48:91 * n + 48]
    tau = w[91 * n + 48:92 * n + 48]
    return X, Ic, v, a, f, tmp, zq, tau


@njit_inline
def _rb_transforms(q, p, X):
    """Motion transforms X_i (parent frame -> joint i's frame at q_i), Featherstone 2008,
    eq. (2.24), with the joint's motion exp([axis] q_i) (revolute, Rodrigues) or axis q_i
    (prismatic) applied after the fixed placement."""
    for i in range(N_ALL):
        b = i * J_SIZE
        ax = p[b + J_AXIS]
        ay = p[b + J_AXIS + 1]
        az = p[b + J_AXIS + 2]
        # joint motion: rotation Rj, translation tj (in the placed frame)
        r00 = 1.0
        r01 = 0.0
        r02 = 0.0
        r10 = 0.0
        r11 = 1.0
        r12 = 0.0
        r20 = 0.0
        r21 = 0.0
        r22 = 1.0
        tjx = 0.0
        tjy = 0.0
        tjz = 0.0
        if p[b + J_KIND] == 0.0:
            s = math.sin(q[i])
            c1 = 1.0 - math.cos(q[i])
            # R = I + s [a]x + (1 - c) [a]x^2, [a]x^2 = a a^T - I
            r00 = 1.0 + c1 * (ax * ax - 1.0)
            r11 = 1.0 + c1 * (ay * ay - 1.0)
            r22 = 1.0 + c1 * (az * az - 1.0)
            r01 = -s * az + c1 * ax * ay
            r10 = s * az + c1 * ax * ay
            r02 = s * ay + c1 * ax * az
            r20 = -s * ay + c1 * ax * az
            r12 = -s * ax + c1 * ay * az
            r21 = s * ax + c1 * ay * az
        else:
            tjx = ax * q[i]
            tjy = ay * q[i]
            tjz = az * q[i]
        o = b + J_ROT
        P0 = p[o]
        P1 = p[o + 1]
        P2 = p[o + 2]
        P3 = p[o + 3]
        P4 = p[o + 4]
        P5 = p[o + 5]
        P6 = p[o + 6]
        P7 = p[o + 7]
        P8 = p[o + 8]
        # pose of the child in the parent: R = P Rj, t = t_p + P tj
        R00 = P0 * r00 + P1 * r10 + P2 * r20
        R01 = P0 * r01 + P1 * r11 + P2 * r21
        R02 = P0 * r02 + P1 * r12 + P2 * r22
        R10 = P3 * r00 + P4 * r10 + P5 * r20
        R11 = P3 * r01 + P4 * r11 + P5 * r21
        R12 = P3 * r02 + P4 * r12 + P5 * r22
        R20 = P6 * r00 + P7 * r10 + P8 * r20
        R21 = P6 * r01 + P7 * r11 + P8 * r21
        R22 = P6 * r02 + P7 * r12 + P8 * r22
        tx = p[b + J_TRANS] + P0 * tjx + P1 * tjy + P2 * tjz
        ty = p[b + J_TRANS + 1] + P3 * tjx + P4 * tjy + P5 * tjz
        tz = p[b + J_TRANS + 2] + P6 * tjx + P7 * tjy + P8 * tjz
        # upper-left and lower-right blocks Rᵀ, upper-right 0, lower-left −Rᵀ [t]×
        # ([t]x = [[0, −tz, ty], [tz, 0, −tx], [−ty, tx, 0]])
        E00, E01, E02 = R00, R10, R20
        E10, E11, E12 = R01, R11, R21
        E20, E21, E22 = R02, R12, R22
        X[i, 0, 0] = E00
        X[i, 0, 1] = E01
        X[i, 0, 2] = E02
        X[i, 1, 0] = E10
        X[i, 1, 1] = E11
        X[i, 1, 2] = E12
        X[i, 2, 0] = E20
        X[i, 2, 1] = E21
        X[i, 2, 2] = E22
        X[i, 3, 3] = E00
        X[i, 3, 4] = E01
        X[i, 3, 5] = E02
        X[i, 4, 3] = E10
        X[i, 4, 4] = E11
        X[i, 4, 5] = E12
        X[i, 5, 3] = E20
        X[i, 5, 4] = E21
        X[i, 5, 5] = E22
        for r in range(3):
            for c in range(3):
                X[i, r, 3 + c] = 0.0
        X[i, 3, 0] = -(E01 * tz - E02 * ty)
        X[i, 3, 1] = -(-E00 * tz + E02 * tx)
        X[i, 3, 2] = -(E00 * ty - E01 * tx)
        X[i, 4, 0] = -(E11 * tz - E12 * ty)
        X[i, 4, 1] = -(-E10 * tz + E12 * tx)
        X[i, 4, 2] = -(E10 * ty - E11 * tx)
        X[i, 5, 0] = -(E21 * tz - E22 * ty)
        X[i, 5, 1] = -(-E20 * tz + E22 * tx)
        X[i, 5, 2] = -(E20 * ty - E21 * tx)


@njit_inline
def _motion_subspace(p, i, S):
    """S_i: (axis; 0) for a revolute joint, (0; axis) for a prismatic one."""
    b = i * J_SIZE
    for k in range(6):
        S[k] = 0.0
    off = 0 if p[b + J_KIND] == 0.0 else 3
    S[off] = p[b + J_AXIS]
    S[off + 1] = p[b + J_AXIS + 1]
    S[off + 2] = p[b + J_AXIS + 2]


@njit_inline
def _xmul(Xi, x, out):
    """out = X x (6×6 times 6)."""
    for r in range(6):
        s = 0.0
        for c in range(6):
            s += Xi[r, c] * x[c]
        out[r] = s


@njit_inline
def _xtmul_add(Xi, x, out):
    """out += Xᵀ x (forces back to the parent frame)."""
    for c in range(6):
        s = 0.0
        for r in range(6):
            s += Xi[r, c] * x[r]
        out[c] += s


@njit_inline
def _xrow(X, i, src, si, dst, di):
    """dst[di] = X_i src[si] (rows of 2-D arrays; no views: views cost reference counts)."""
    for r in range(6):
        s = 0.0
        for c in range(6):
            s += X[i, r, c] * src[si, c]
        dst[di, r] = s


@njit_inline
def _rb_inverse(q, qd, qdd, p, with_gravity, X, v, a, f, tmp, tau):
    """τ = M(q) q̈ + C(q, q̇) q̇ [+ g(q)] by the RNEA, Featherstone 2008, Table 5.1 (base
    acceleration −gravity), with the rotor inertia's G²Jm q̈ on each joint; X from
    `rb_transforms` at q. Without gravity and with q̈ = 0 this is C(q, q̇) q̇."""
    gx = -p[P_GRAVITY] if with_gravity else 0.0
    gy = -p[P_GRAVITY + 1] if with_gravity else 0.0
    gz = -p[P_GRAVITY + 2] if with_gravity else 0.0
    for i in range(N_ALL):
        b = i * J_SIZE
        par = int(p[b + J_PARENT])
        prism = p[b + J_KIND] != 0.0
        s0 = p[b + J_AXIS]
        s1 = p[b + J_AXIS + 1]
        s2 = p[b + J_AXIS + 2]
        qdi = qd[i]
        qddi = qdd[i]
        if par < 0:
            # v = S q̇; a = X (0; −g)
            for r in range(6):
                v[i, r] = 0.0
                a[i, r] = X[i, r, 3] * gx + X[i, r, 4] * gy + X[i, r, 5] * gz
        else:
            _xrow(X, i, v, par, v, i)
            _xrow(X, i, a, par, a, i)
        # motion subspace S = (axis; 0) or (0; axis)
        o = 3 if prism else 0
        v[i, o] += s0 * qdi
        v[i, o + 1] += s1 * qdi
        v[i, o + 2] += s2 * qdi
        w0 = 0.0 if prism else s0 * qdi
        w1 = 0.0 if prism else s1 * qdi
        w2 = 0.0 if prism else s2 * qdi
        u0 = s0 * qdi if prism else 0.0
        u1 = s1 * qdi if prism else 0.0
        u2 = s2 * qdi if prism else 0.0
        v0 = v[i, 0]
        v1 = v[i, 1]
        v2 = v[i, 2]
        v3 = v[i, 3]
        v4 = v[i, 4]
        v5 = v[i, 5]
        # a += S q̈ + v ×m (S q̇)
        a[i, o] += s0 * qddi
        a[i, o + 1] += s1 * qddi
        a[i, o + 2] += s2 * qddi
        a[i, 0] += v1 * w2 - v2 * w1
        a[i, 1] += v2 * w0 - v0 * w2
        a[i, 2] += v0 * w1 - v1 * w0
        a[i, 3] += v1 * u2 - v2 * u1 + v4 * w2 - v5 * w1
        a[i, 4] += v2 * u0 - v0 * u2 + v5 * w0 - v3 * w2
        a[i, 5] += v0 * u1 - v1 * u0 + v3 * w1 - v4 * w0
        # f = I a + v ×f (I v)
        o = b + J_INERTIA
        h0 = 0.0
        h1 = 0.0
        h2 = 0.0
        h3 = 0.0
        h4 = 0.0
        h5 = 0.0
        for r in range(6):
            s = 0.0
            h = 0.0
            for c in range(6):
                e = p[o + 6 * r + c]
                s += e * a[i, c]
                h += e * v[i, c]
            f[i, r] = s
            if r == 0:
                h0 = h
            elif r == 1:
                h1 = h
            elif r == 2:
                h2 = h
            elif r == 3:
                h3 = h
            elif r == 4:
                h4 = h
            else:
                h5 = h
        # (ω, u) ×f (n, l) = (ω × n + u × l, ω × l)
        f[i, 0] += v1 * h2 - v2 * h1 + v4 * h5 - v5 * h4
        f[i, 1] += v2 * h0 - v0 * h2 + v5 * h3 - v3 * h5
        f[i, 2] += v0 * h1 - v1 * h0 + v3 * h4 - v4 * h3
        f[i, 3] += v1 * h5 - v2 * h4
        f[i, 4] += v2 * h3 - v0 * h5
        f[i, 5] += v0 * h4 - v1 * h3
    for i in range(N_ALL - 1, -1, -1):
        b = i * J_SIZE
        o = 3 if p[b + J_KIND] != 0.0 else 0
        tau[i] = (p[b + J_ARMATURE] * qdd[i] + p[b + J_AXIS] * f[i, o]
                  + p[b + J_AXIS + 1] * f[i, o + 1] + p[b + J_AXIS + 2] * f[i, o + 2])
        par = int(p[b + J_PARENT])
        if par >= 0:
            # f_par += X_iᵀ f_i
            for c in range(6):
                s = 0.0
                for r in range(6):
                    s += X[i, r, c] * f[i, r]
                f[par, c] += s


@njit_inline
def _congruence_add(Xi, C, T, out):
    """out += Xᵀ C X (a spatial inertia moved to the parent frame), T scratch."""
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


@njit_inline
def _rb_mass(p, X, Ic, tmp, M):
    """M(q) by the CRBA, Featherstone 2008, Table 6.2, plus the rotor inertia G²Jm on the
    diagonal; X from `rb_transforms` at q.

    The composite inertias are kept as rigid-body inertias (m, h = m c, Ī about the frame
    origin; 13 numbers in Ic[i]) and moved to the parent frame with Featherstone 2008,
    eq. (2.66): h' = R h + m t, Ī' = R Ī Rᵀ − [t]×[R h]× − [h']×[t]× for the child frame's
    pose (R, t) in the parent, which costs a fifth of the 6×6 congruence Xᵀ I X."""
    S = tmp[0:6]
    F = tmp[6:12]
    A = tmp[12:21].reshape((3, 3))
    C = Ic.reshape((N_ALL, 36))  # composite inertias, 13 numbers each (views cost)
    # M[i, j] = 0 unless one of i, j is an ancestor of the other (branches of a tree)
    for i in range(N_ALL):
        for j in range(N_ALL):
            M[i, j] = 0.0
    for i in range(N_ALL):
        o = i * J_SIZE + J_INERTIA
        C[i, 0] = p[o + 35]
        C[i, 1] = p[o + 16]  # [h]× is the upper-right block: hx = In[2, 4], ...
        C[i, 2] = p[o + 5]
        C[i, 3] = p[o + 9]
        for r in range(3):
            for k in range(3):
                C[i, 4 + 3 * r + k] = p[o + 6 * r + k]
    for i in range(N_ALL - 1, -1, -1):
        par = int(p[i * J_SIZE + J_PARENT])
        if par < 0:
            continue
        # child pose in the parent: R = (upper-left block of X)ᵀ, [t]× = −R (lower-left)
        tx = 0.0
        ty = 0.0
        tz = 0.0
        for k in range(3):
            tx -= X[i, k, 2] * X[i, 3 + k, 1]
            ty -= X[i, k, 0] * X[i, 3 + k, 2]
            tz -= X[i, k, 1] * X[i, 3 + k, 0]
        m = C[i, 0]
        # R h (R[a, k] = X[i, k, a])
        rh0 = X[i, 0, 0] * C[i, 1] + X[i, 1, 0] * C[i, 2] + X[i, 2, 0] * C[i, 3]
        rh1 = X[i, 0, 1] * C[i, 1] + X[i, 1, 1] * C[i, 2] + X[i, 2, 1] * C[i, 3]
        rh2 = X[i, 0, 2] * C[i, 1] + X[i, 1, 2] * C[i, 2] + X[i, 2, 2] * C[i, 3]
        hp0 = rh0 + m * tx
        hp1 = rh1 + m * ty
        hp2 = rh2 + m * tz
        C[par, 0] += m
        C[par, 1] += hp0
        C[par, 2] += hp1
        C[par, 3] += hp2
        # A = Ī Rᵀ, then R A
        for r in range(3):
            for k in range(3):
                A[r, k] = (C[i, 4 + 3 * r] * X[i, 0, k] + C[i, 5 + 3 * r] * X[i, 1, k]
                           + C[i, 6 + 3 * r] * X[i, 2, k])
        for r in range(3):
            for k in range(3):
                C[par, 4 + 3 * r + k] += (X[i, 0, r] * A[0, k] + X[i, 1, r] * A[1, k]
                                          + X[i, 2, r] * A[2, k])
        # − [t]×[R h]× − [h']×[t]×; [a]×[b]× = b aᵀ − (a·b) I
        tr = tx * rh0 + ty * rh1 + tz * rh2
        th = tx * hp0 + ty * hp1 + tz * hp2
        dg = tr + th
        C[par, 4] += dg - (rh0 * tx + tx * hp0)
        C[par, 5] -= rh0 * ty + tx * hp1
        C[par, 6] -= rh0 * tz + tx * hp2
        C[par, 7] -= rh1 * tx + ty * hp0
        C[par, 8] += dg - (rh1 * ty + ty * hp1)
        C[par, 9] -= rh1 * tz + ty * hp2
        C[par, 10] -= rh2 * tx + tz * hp0
        C[par, 11] -= rh2 * ty + tz * hp1
        C[par, 12] += dg - (rh2 * tz + tz * hp2)
    for i in range(N_ALL):
        b = i * J_SIZE
        _motion_subspace(p, i, S)
        # F = Ic S = (Ī s_ω + h × s_v, m s_v − h × s_ω)
        for r in range(3):
            F[r] = C[i, 4 + 3 * r] * S[0] + C[i, 5 + 3 * r] * S[1] + C[i, 6 + 3 * r] * S[2]
        F[0] += C[i, 2] * S[5] - C[i, 3] * S[4]
        F[1] += C[i, 3] * S[3] - C[i, 1] * S[5]
        F[2] += C[i, 1] * S[4] - C[i, 2] * S[3]
        F[3] = C[i, 0] * S[3] - (C[i, 2] * S[2] - C[i, 3] * S[1])
        F[4] = C[i, 0] * S[4] - (C[i, 3] * S[0] - C[i, 1] * S[2])
        F[5] = C[i, 0] * S[5] - (C[i, 1] * S[1] - C[i, 2] * S[0])
        d = p[b + J_ARMATURE]
        for k in range(6):
            d += S[k] * F[k]
        M[i, i] = d
        j = i
        while True:
            par = int(p[j * J_SIZE + J_PARENT])
            if par < 0:
                break
            # F = X_jᵀ F
            for c_ in range(6):
                s = 0.0
                for r in range(6):
                    s += X[j, r, c_] * F[r]
                S[c_] = s
            for k in range(6):
                F[k] = S[k]
            j = par
            _motion_subspace(p, j, S)
            s = 0.0
            for k in range(6):
                s += S[k] * F[k]
            M[i, j] = s
            M[j, i] = s


@njit
def rb_transforms(q, p, X):
    """`_rb_transforms` as a function of its own (Python callers, the controller's g(q)); the
    simulation's stage function inlines `_rb_transforms` instead."""
    _rb_transforms(q, p, X)

@njit
def rb_inverse(q, qd, qdd, p, with_gravity, X, v, a, f, tmp, tau):
    """`_rb_inverse` as a function of its own (Python callers, the controller's g(q)); the
    simulation's stage function inlines `_rb_inverse` instead."""
    _rb_inverse(q, qd, qdd, p, with_gravity, X, v, a, f, tmp, tau)

@njit
def rb_mass(p, X, Ic, tmp, M):
    """`_rb_mass` as a function of its own (Python callers, the controller's g(q)); the
    simulation's stage function inlines `_rb_mass` instead."""
    _rb_mass(p, X, Ic, tmp, M)


@njit
def rb_mcg(q, qd, p, w, M, h, g):
    """M(q), C(q, q̇) q̇ + g(q) and g(q) in one call (CRBA and two RNEA passes), w a scratch
    of RB_WORK floats (benchmarks and direct evaluations)."""
    X, Ic, v, a, f, tmp, zq, _tau = rb_views(w)
    rb_transforms(q, p, X)
    rb_mass(p, X, Ic, tmp, M)
    rb_inverse(q, qd, zq, p, True, X, v, a, f, tmp, h)
    rb_inverse(q, zq, zq, p, True, X, v, a, f, tmp, g)


@njit
def rb_accel_crba(q, qd, tau, p, w, M, L, qdd):
    """q̈ = M⁻¹(τ − C q̇ − g) the way the simulation kernel computes it: CRBA, RNEA, then a
    Cholesky solve (what `rb_forward`'s ABA is measured against in the benchmark)."""
    X, Ic, v, a, f, tmp, zq, h = rb_views(w)
    rb_transforms(q, p, X)
    rb_mass(p, X, Ic, tmp, M)
    rb_inverse(q, qd, zq, p, True, X, v, a, f, tmp, h)
    n = N_ALL
    for j in range(n):
        s = M[j, j]
        for k in range(j):
            s -= L[j, k] * L[j, k]
        d = math.sqrt(s)
        L[j, j] = d
        for i in range(j + 1, n):
            t = M[i, j]
            for k in range(j):
                t -= L[i, k] * L[j, k]
            L[i, j] = t / d
    for i in range(n):
        s = tau[i] - h[i]
        for k in range(i):
            s -= L[i, k] * qdd[k]
        qdd[i] = s / L[i, i]
    for i in range(n - 1, -1, -1):
        s = qdd[i]
        for k in range(i + 1, n):
            s -= L[k, i] * qdd[k]
        qdd[i] = s / L[i, i]


@njit
def rb_forward(q, qd, tau, p, X, IA, v, c, pA, tmp, qdd):
    """q̈ = M⁻¹(τ − C q̇ − g) by the ABA, Featherstone 2008, Table 7.1 (with the rotor
    inertia G²Jm in each joint's D_i, as Pinocchio's ``aba`` with ``armature``)."""
    S = tmp[0:6]
    w = tmp[6:12]
    n = N_ALL
    U = np.zeros((n, 6))
    D = np.zeros(n)
    uu = np.zeros(n)
    a = np.zeros(6)
    Ia = np.zeros((6, 6))
    T = np.zeros((6, 6))
    pa = np.zeros(6)
    rb_transforms(q, p, X)
    for i in range(n):
        b = i * J_SIZE
        par = int(p[b + J_PARENT])
        _motion_subspace(p, i, S)
        vi = v[i]
        if par < 0:
            for k in range(6):
                vi[k] = S[k] * qd[i]
        else:
            _xmul(X[i], v[par], vi)
            for k in range(6):
                vi[k] += S[k] * qd[i]
        # c_i = v_i ×m (S q̇)
        ci = c[i]
        ws0 = S[0] * qd[i]
        ws1 = S[1] * qd[i]
        ws2 = S[2] * qd[i]
        vs0 = S[3] * qd[i]
        vs1 = S[4] * qd[i]
        vs2 = S[5] * qd[i]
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
    for i in range(n - 1, -1, -1):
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
            Xi = X[i]
            _congruence_add(Xi, Ia, T, IA[par])
            _xtmul_add(Xi, pa, pA[par])
    for i in range(n):
        b = i * J_SIZE
        par = int(p[b + J_PARENT])
        _motion_subspace(p, i, S)
        if par < 0:
            for k in range(6):
                w[k] = 0.0
            w[3] = -p[P_GRAVITY]
            w[4] = -p[P_GRAVITY + 1]
            w[5] = -p[P_GRAVITY + 2]
            _xmul(X[i], w, a)
        else:
            _xmul(X[i], c[par], a)  # c[par] holds the parent's acceleration by now
        for k in range(6):
            a[k] += c[i, k]
        s = uu[i]
        for k in range(6):
            s -= U[i, k] * a[k]
        qdd[i] = s / D[i]
        for k in range(6):
            c[i, k] = a[k] + S[k] * qdd[i]  # c now holds the joint's acceleration
    return qdd
