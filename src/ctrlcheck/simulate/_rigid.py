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


@njit
def rb_transforms(q, p, X):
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
        P = p[b + J_ROT:b + J_ROT + 9]
        # pose of the child in the parent: R = P Rj, t = t_p + P tj
        R00 = P[0] * r00 + P[1] * r10 + P[2] * r20
        R01 = P[0] * r01 + P[1] * r11 + P[2] * r21
        R02 = P[0] * r02 + P[1] * r12 + P[2] * r22
        R10 = P[3] * r00 + P[4] * r10 + P[5] * r20
        R11 = P[3] * r01 + P[4] * r11 + P[5] * r21
        R12 = P[3] * r02 + P[4] * r12 + P[5] * r22
        R20 = P[6] * r00 + P[7] * r10 + P[8] * r20
        R21 = P[6] * r01 + P[7] * r11 + P[8] * r21
        R22 = P[6] * r02 + P[7] * r12 + P[8] * r22
        tx = p[b + J_TRANS] + P[0] * tjx + P[1] * tjy + P[2] * tjz
        ty = p[b + J_TRANS + 1] + P[3] * tjx + P[4] * tjy + P[5] * tjz
        tz = p[b + J_TRANS + 2] + P[6] * tjx + P[7] * tjy + P[8] * tjz
        Xi = X[i]
        for r in range(6):
            for c in range(6):
                Xi[r, c] = 0.0
        # Rᵀ blocks
        Xi[0, 0] = R00
        Xi[0, 1] = R10
        Xi[0, 2] = R20
        Xi[1, 0] = R01
        Xi[1, 1] = R11
        Xi[1, 2] = R21
        Xi[2, 0] = R02
        Xi[2, 1] = R12
        Xi[2, 2] = R22
        for r in range(3):
            for c in range(3):
                Xi[3 + r, 3 + c] = Xi[r, c]
        # lower-left: −Rᵀ [t]x, [t]x = [[0, −tz, ty], [tz, 0, −tx], [−ty, tx, 0]]
        for r in range(3):
            e0 = Xi[r, 0]
            e1 = Xi[r, 1]
            e2 = Xi[r, 2]
            Xi[3 + r, 0] = -(e1 * tz - e2 * ty)
            Xi[3 + r, 1] = -(-e0 * tz + e2 * tx)
            Xi[3 + r, 2] = -(e0 * ty - e1 * tx)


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


@njit
def rb_inverse(q, qd, qdd, p, with_gravity, X, v, a, f, tmp, tau):
    """τ = M(q) q̈ + C(q, q̇) q̇ [+ g(q)] by the RNEA, Featherstone 2008, Table 5.1 (base
    acceleration −gravity), with the rotor inertia's G²Jm q̈ on each joint; X from
    `rb_transforms` at q. Without gravity and with q̈ = 0 this is C(q, q̇) q̇."""
    S = tmp[0:6]
    w = tmp[6:12]
    for i in range(N_ALL):
        b = i * J_SIZE
        par = int(p[b + J_PARENT])
        _motion_subspace(p, i, S)
        vi = v[i]
        ai = a[i]
        if par < 0:
            for k in range(6):
                w[k] = 0.0
            if with_gravity:
                w[3] = -p[P_GRAVITY]
                w[4] = -p[P_GRAVITY + 1]
                w[5] = -p[P_GRAVITY + 2]
            _xmul(X[i], w, ai)
            for k in range(6):
                vi[k] = S[k] * qd[i]
        else:
            _xmul(X[i], v[par], vi)
            _xmul(X[i], a[par], ai)
            for k in range(6):
                vi[k] += S[k] * qd[i]
        # a_i += S q̈ + v_i ×m (S q̇)
        ws0 = S[0] * qd[i]
        ws1 = S[1] * qd[i]
        ws2 = S[2] * qd[i]
        vs0 = S[3] * qd[i]
        vs1 = S[4] * qd[i]
        vs2 = S[5] * qd[i]
        ai[0] += S[0] * qdd[i] + vi[1] * ws2 - vi[2] * ws1
        ai[1] += S[1] * qdd[i] + vi[2] * ws0 - vi[0] * ws2
        ai[2] += S[2] * qdd[i] + vi[0] * ws1 - vi[1] * ws0
        ai[3] += (S[3] * qdd[i] + vi[1] * vs2 - vi[2] * vs1
                  + vi[4] * ws2 - vi[5] * ws1)
        ai[4] += (S[4] * qdd[i] + vi[2] * vs0 - vi[0] * vs2
                  + vi[5] * ws0 - vi[3] * ws2)
        ai[5] += (S[5] * qdd[i] + vi[0] * vs1 - vi[1] * vs0
                  + vi[3] * ws1 - vi[4] * ws0)
        # f_i = I a_i + v_i ×f (I v_i)
        In = p[b + J_INERTIA:b + J_INERTIA + 36].reshape((6, 6))
        fi = f[i]
        for r in range(6):
            s = 0.0
            h = 0.0
            for c in range(6):
                s += In[r, c] * ai[c]
                h += In[r, c] * vi[c]
            fi[r] = s
            w[r] = h
        # (ω, u) ×f (n, l) = (ω × n + u × l, ω × l)
        fi[0] += vi[1] * w[2] - vi[2] * w[1] + vi[4] * w[5] - vi[5] * w[4]
        fi[1] += vi[2] * w[0] - vi[0] * w[2] + vi[5] * w[3] - vi[3] * w[5]
        fi[2] += vi[0] * w[1] - vi[1] * w[0] + vi[3] * w[4] - vi[4] * w[3]
        fi[3] += vi[1] * w[5] - vi[2] * w[4]
        fi[4] += vi[2] * w[3] - vi[0] * w[5]
        fi[5] += vi[0] * w[4] - vi[1] * w[3]
    for i in range(N_ALL - 1, -1, -1):
        b = i * J_SIZE
        _motion_subspace(p, i, S)
        s = p[b + J_ARMATURE] * qdd[i]
        for k in range(6):
            s += S[k] * f[i, k]
        tau[i] = s
        par = int(p[b + J_PARENT])
        if par >= 0:
            _xtmul_add(X[i], f[i], f[par])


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


@njit
def rb_mass(p, X, Ic, tmp, M):
    """M(q) by the CRBA, Featherstone 2008, Table 6.2, plus the rotor inertia G²Jm on the
    diagonal; X from `rb_transforms` at q.

    The composite inertias are kept as rigid-body inertias (m, h = m c, Ī about the frame
    origin; 13 numbers in Ic[i]) and moved to the parent frame with Featherstone 2008,
    eq. (2.66): h' = R h + m t, Ī' = R Ī Rᵀ − [t]×[R h]× − [h']×[t]× for the child frame's
    pose (R, t) in the parent, which costs a fifth of the 6×6 congruence Xᵀ I X."""
    S = tmp[0:6]
    F = tmp[6:12]
    A = tmp[12:21].reshape((3, 3))
    # M[i, j] = 0 unless one of i, j is an ancestor of the other (branches of a tree)
    for i in range(N_ALL):
        for j in range(N_ALL):
            M[i, j] = 0.0
    for i in range(N_ALL):
        b = i * J_SIZE
        In = p[b + J_INERTIA:b + J_INERTIA + 36].reshape((6, 6))
        c = Ic[i].reshape(36)
        c[0] = In[5, 5]
        c[1] = In[2, 4]  # [h]× is the upper-right block
        c[2] = In[0, 5]
        c[3] = In[1, 3]
        for r in range(3):
            for k in range(3):
                c[4 + 3 * r + k] = In[r, k]
    for i in range(N_ALL - 1, -1, -1):
        par = int(p[i * J_SIZE + J_PARENT])
        if par < 0:
            continue
        Xi = X[i]
        c = Ic[i].reshape(36)
        d = Ic[par].reshape(36)
        # child pose in the parent: R = (upper-left block of X)ᵀ, [t]× = −R (lower-left)
        tx = 0.0
        ty = 0.0
        tz = 0.0
        for k in range(3):
            tx -= Xi[k, 2] * Xi[3 + k, 1]
            ty -= Xi[k, 0] * Xi[3 + k, 2]
            tz -= Xi[k, 1] * Xi[3 + k, 0]
        m = c[0]
        # R h (R[a, k] = Xi[k, a])
        rh0 = Xi[0, 0] * c[1] + Xi[1, 0] * c[2] + Xi[2, 0] * c[3]
        rh1 = Xi[0, 1] * c[1] + Xi[1, 1] * c[2] + Xi[2, 1] * c[3]
        rh2 = Xi[0, 2] * c[1] + Xi[1, 2] * c[2] + Xi[2, 2] * c[3]
        hp0 = rh0 + m * tx
        hp1 = rh1 + m * ty
        hp2 = rh2 + m * tz
        d[0] += m
        d[1] += hp0
        d[2] += hp1
        d[3] += hp2
        # A = Ī Rᵀ, then R A
        for r in range(3):
            for k in range(3):
                A[r, k] = (c[4 + 3 * r] * Xi[0, k] + c[5 + 3 * r] * Xi[1, k]
                           + c[6 + 3 * r] * Xi[2, k])
        for r in range(3):
            for k in range(3):
                d[4 + 3 * r + k] += Xi[0, r] * A[0, k] + Xi[1, r] * A[1, k] + Xi[2, r] * A[2, k]
        # − [t]×[R h]× − [h']×[t]×; [a]×[b]× = b aᵀ − (a·b) I
        tr = tx * rh0 + ty * rh1 + tz * rh2
        th = tx * hp0 + ty * hp1 + tz * hp2
        t3 = (tx, ty, tz)
        r3 = (rh0, rh1, rh2)
        h3 = (hp0, hp1, hp2)
        for r in range(3):
            for k in range(3):
                v_ = -(r3[r] * t3[k] + t3[r] * h3[k])
                if r == k:
                    v_ += tr + th
                d[4 + 3 * r + k] += v_
    for i in range(N_ALL):
        b = i * J_SIZE
        _motion_subspace(p, i, S)
        c = Ic[i].reshape(36)
        # F = Ic S = (Ī s_ω + h × s_v, m s_v − h × s_ω)
        for r in range(3):
            F[r] = c[4 + 3 * r] * S[0] + c[5 + 3 * r] * S[1] + c[6 + 3 * r] * S[2]
        F[0] += c[2] * S[5] - c[3] * S[4]
        F[1] += c[3] * S[3] - c[1] * S[5]
        F[2] += c[1] * S[4] - c[2] * S[3]
        F[3] = c[0] * S[3] - (c[2] * S[2] - c[3] * S[1])
        F[4] = c[0] * S[4] - (c[3] * S[0] - c[1] * S[2])
        F[5] = c[0] * S[5] - (c[1] * S[1] - c[2] * S[0])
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
            Xj = X[j]
            for c_ in range(6):
                s = 0.0
                for r in range(6):
                    s += Xj[r, c_] * F[r]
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
