"""Rigid-body dynamics of a kinematic tree of 1-DOF joints (a numba template, see `codegen`).

The composite-rigid-body algorithm (CRBA) for M(q) and the recursive Newton-Euler algorithm
(RNEA) for C(q, q̇) q̇ + g(q), after R. Featherstone, *Rigid Body Dynamics Algorithms*,
Springer 2008, Tables 5.1 (RNEA) and 6.2 (CRBA), in the joint-frame conventions of Pinocchio
(J. Carpentier et al., IEEE/SICE SII 2019; see `ctrlcheck.model.chain`); the articulated-body
algorithm (Table 7.1) is in `_aba`.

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
Only the two non-trivial blocks E = Rᵀ and L = −Rᵀ[t]× are stored (18 numbers per joint in
the scratch array ``W``), and every product with X is the 6×6 product with its exact zeros
left out, so the results are those of the full products to the last bit.

The simulation's stage function (`ctrlcheck.simulate._chain_model`) evaluates M(q) and
C(q, q̇) q̇ + g(q) in one outward and one inward sweep over the joints (`rb_sweep_out`,
`rb_sweep_in`) sharing the transforms, then M's off-diagonal entries (`rb_mass_rows`), all on
the flat scratch ``W`` indexed by offsets: no array views, which cost reference counting
in the inner loop.
"""
# The prelude block must stay first (codegen replaces it), so imports are not sorted:
# ruff: noqa: I001

# --- prelude ---
from ctrlcheck.simulate._stub import N_ALL, N_U, njit, njit_inline
# --- end prelude ---
import math
from typing import Any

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
#: scratch per joint in W: E = Rᵀ (9, row-major), L = −Rᵀ[t]× (9), the composite inertia
#: (m, h, Ī: 13), v, a, f (6 each)
W_E = 0
W_L = 9
W_C = 18
W_V = 31
W_A = 37
W_F = 43
W_JOINT = 49
#: then shared: a 3×3 product (9), the vectors S and F of the CRBA (6 each)
W_TMP = N_ALL * W_JOINT
RB_WORK = W_TMP + 21


@njit_inline
def rb_pose(qi: Any, p: Any, b: Any, W: Any, x: Any) -> None:
    """Write the two non-zero blocks of joint i's motion transform X_i into W.

    E = Rᵀ and L = −Rᵀ[t]× of X_i (parent frame -> joint frame at q_i, Featherstone 2008,
    eq. (2.24)) into W[x:x + 18]; the joint's motion exp([axis] q_i) (revolute, Rodrigues)
    or axis q_i (prismatic) follows the fixed placement.

    Parameters
    ----------
    qi : float
        The joint's coordinate.
    p : numpy.ndarray
        The packed chain.
    b : int
        Offset of the joint's record in p (i J_SIZE).
    W : numpy.ndarray
        Scratch.
    x : int
        Offset of the joint's transform in W (i W_JOINT).
    """
    ax = p[b + J_AXIS]
    ay = p[b + J_AXIS + 1]
    az = p[b + J_AXIS + 2]
    r00 = r11 = r22 = 1.0
    r01 = r02 = r10 = r12 = r20 = r21 = tjx = tjy = tjz = 0.0
    if p[b + J_KIND] == 0.0:
        s = math.sin(qi)
        c1 = 1.0 - math.cos(qi)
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
        tjx = ax * qi
        tjy = ay * qi
        tjz = az * qi
    o = b + J_ROT
    P0, P1, P2 = p[o], p[o + 1], p[o + 2]
    P3, P4, P5 = p[o + 3], p[o + 4], p[o + 5]
    P6, P7, P8 = p[o + 6], p[o + 7], p[o + 8]
    # pose of the child in the parent: R = P Rj, t = t_p + P tj; E = Rᵀ
    E00 = P0 * r00 + P1 * r10 + P2 * r20
    E10 = P0 * r01 + P1 * r11 + P2 * r21
    E20 = P0 * r02 + P1 * r12 + P2 * r22
    E01 = P3 * r00 + P4 * r10 + P5 * r20
    E11 = P3 * r01 + P4 * r11 + P5 * r21
    E21 = P3 * r02 + P4 * r12 + P5 * r22
    E02 = P6 * r00 + P7 * r10 + P8 * r20
    E12 = P6 * r01 + P7 * r11 + P8 * r21
    E22 = P6 * r02 + P7 * r12 + P8 * r22
    tx = p[b + J_TRANS] + P0 * tjx + P1 * tjy + P2 * tjz
    ty = p[b + J_TRANS + 1] + P3 * tjx + P4 * tjy + P5 * tjz
    tz = p[b + J_TRANS + 2] + P6 * tjx + P7 * tjy + P8 * tjz
    W[x] = E00
    W[x + 1] = E01
    W[x + 2] = E02
    W[x + 3] = E10
    W[x + 4] = E11
    W[x + 5] = E12
    W[x + 6] = E20
    W[x + 7] = E21
    W[x + 8] = E22
    # L = −Rᵀ [t]× ([t]x = [[0, −tz, ty], [tz, 0, −tx], [−ty, tx, 0]])
    W[x + 9] = -(E01 * tz - E02 * ty)
    W[x + 10] = -(-E00 * tz + E02 * tx)
    W[x + 11] = -(E00 * ty - E01 * tx)
    W[x + 12] = -(E11 * tz - E12 * ty)
    W[x + 13] = -(-E10 * tz + E12 * tx)
    W[x + 14] = -(E10 * ty - E11 * tx)
    W[x + 15] = -(E21 * tz - E22 * ty)
    W[x + 16] = -(-E20 * tz + E22 * tx)
    W[x + 17] = -(E20 * ty - E21 * tx)


@njit_inline
def _xmul(W: Any, x: Any, src: Any, dst: Any) -> None:
    """W[dst:dst + 6] = X W[src:src + 6] (X = [[E, 0], [L, E]] at W[x])."""
    w0, w1, w2 = W[src], W[src + 1], W[src + 2]
    u0, u1, u2 = W[src + 3], W[src + 4], W[src + 5]
    for r in range(3):
        e = x + 3 * r
        W[dst + r] = W[e] * w0 + W[e + 1] * w1 + W[e + 2] * w2
        W[dst + 3 + r] = (W[e + 9] * w0 + W[e + 10] * w1 + W[e + 11] * w2 + W[e] * u0
                          + W[e + 1] * u1 + W[e + 2] * u2)


@njit_inline
def _xtmul(W: Any, x: Any, src: Any, k: Any) -> Any:
    """(Xᵀ W[src:src + 6])_k (a force moved to the parent frame), X at W[x]."""
    if k < 3:
        return (W[x + k] * W[src] + W[x + 3 + k] * W[src + 1] + W[x + 6 + k] * W[src + 2]
                + W[x + 9 + k] * W[src + 3] + W[x + 12 + k] * W[src + 4]
                + W[x + 15 + k] * W[src + 5])
    k -= 3
    return W[x + k] * W[src + 3] + W[x + 3 + k] * W[src + 4] + W[x + 6 + k] * W[src + 5]


@njit_inline
def _body_force(p: Any, o: Any, W: Any, vi: Any, ai: Any, fi: Any) -> None:
    """Compute f = I a + v ×f (I v) for the body inertia at p[o] (6×6, row-major)."""
    h0 = h1 = h2 = h3 = h4 = h5 = 0.0
    for r in range(6):
        s = 0.0
        h = 0.0
        for c in range(6):
            e = p[o + 6 * r + c]
            s += e * W[ai + c]
            h += e * W[vi + c]
        W[fi + r] = s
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
    v0, v1, v2 = W[vi], W[vi + 1], W[vi + 2]
    v3, v4, v5 = W[vi + 3], W[vi + 4], W[vi + 5]
    # (ω, u) ×f (n, l) = (ω × n + u × l, ω × l)
    W[fi] += v1 * h2 - v2 * h1 + v4 * h5 - v5 * h4
    W[fi + 1] += v2 * h0 - v0 * h2 + v5 * h3 - v3 * h5
    W[fi + 2] += v0 * h1 - v1 * h0 + v3 * h4 - v4 * h3
    W[fi + 3] += v1 * h5 - v2 * h4
    W[fi + 4] += v2 * h3 - v0 * h5
    W[fi + 5] += v0 * h4 - v1 * h3


@njit_inline
def _inertia_times(p: Any, o: Any, W: Any, ai: Any, fi: Any) -> None:
    """Compute f = I a for the body inertia at p[o] (6×6, row-major)."""
    for r in range(6):
        s = 0.0
        for c in range(6):
            s += p[o + 6 * r + c] * W[ai + c]
        W[fi + r] = s


@njit_inline
def _joint_motion(p: Any, b: Any, qdi: Any, qddi: Any, W: Any, vi: Any, ai: Any) -> None:
    """Add S q̇ to v and S q̈ + v ×m (S q̇) to a for joint i (S = (axis; 0) or (0; axis))."""
    prism = p[b + J_KIND] != 0.0
    s0 = p[b + J_AXIS]
    s1 = p[b + J_AXIS + 1]
    s2 = p[b + J_AXIS + 2]
    o = 3 if prism else 0
    W[vi + o] += s0 * qdi
    W[vi + o + 1] += s1 * qdi
    W[vi + o + 2] += s2 * qdi
    w0 = 0.0 if prism else s0 * qdi
    w1 = 0.0 if prism else s1 * qdi
    w2 = 0.0 if prism else s2 * qdi
    u0 = s0 * qdi if prism else 0.0
    u1 = s1 * qdi if prism else 0.0
    u2 = s2 * qdi if prism else 0.0
    v0, v1, v2 = W[vi], W[vi + 1], W[vi + 2]
    v3, v4, v5 = W[vi + 3], W[vi + 4], W[vi + 5]
    if qddi != 0.0:  # (adding a zero changes nothing)
        W[ai + o] += s0 * qddi
        W[ai + o + 1] += s1 * qddi
        W[ai + o + 2] += s2 * qddi
    W[ai] += v1 * w2 - v2 * w1
    W[ai + 1] += v2 * w0 - v0 * w2
    W[ai + 2] += v0 * w1 - v1 * w0
    W[ai + 3] += v1 * u2 - v2 * u1 + v4 * w2 - v5 * w1
    W[ai + 4] += v2 * u0 - v0 * u2 + v5 * w0 - v3 * w2
    W[ai + 5] += v0 * u1 - v1 * u0 + v3 * w1 - v4 * w0


@njit_inline
def _composite_init(p: Any, b: Any, W: Any, ci: Any) -> None:
    """Start the composite inertia of body i (m, h = m c, Ī about the joint origin)."""
    o = b + J_INERTIA
    W[ci] = p[o + 35]
    W[ci + 1] = p[o + 16]  # [h]× is the upper-right block: hx = In[2, 4], ...
    W[ci + 2] = p[o + 5]
    W[ci + 3] = p[o + 9]
    for r in range(3):
        for k in range(3):
            W[ci + 4 + 3 * r + k] = p[o + 6 * r + k]


@njit_inline
def rb_sweep_out(Q: Any, rq: Any, rqd: Any, rqdd: Any, p: Any, with_gravity: Any,
                 with_vel: Any, with_accel: Any, with_mass: Any, W: Any, o: Any) -> None:
    """Run the outward sweep of the RNEA (and start the CRBA's composite inertias).

    Outward sweep: the transforms X_i at q (`rb_pose`), the RNEA's v_i, a_i and f_i
    (Featherstone 2008, Table 5.1, base acceleration −gravity) and, ``with_mass``, each body's
    own inertia as the start of the CRBA's composite inertias (Table 6.2).

    Parameters
    ----------
    Q : numpy.ndarray
        2-D, with the joint positions, velocities and accelerations in rows rq, rqd, rqdd
        (rows, not views: a view costs reference counting in the simulation's inner loop).
    rq, rqd, rqdd : int
        Their rows.
    p : numpy.ndarray
        The packed chain (`ctrlcheck.simulate.rigidbody.pack`).
    with_gravity, with_vel, with_accel, with_mass : bool
        Include gravity; read q̇ (else 0); read q̈ (else 0); start the composite inertias.
    W : numpy.ndarray
        Scratch, RB_WORK floats from offset o.
    o : int
        The scratch's offset in W.
    """
    gx = -p[P_GRAVITY] if with_gravity else 0.0
    gy = -p[P_GRAVITY + 1] if with_gravity else 0.0
    gz = -p[P_GRAVITY + 2] if with_gravity else 0.0
    for i in range(N_ALL):
        b = i * J_SIZE
        x = o + i * W_JOINT
        rb_pose(Q[rq, i], p, b, W, x)
        par = int(p[b + J_PARENT])
        vi = x + W_V
        ai = x + W_A
        if par < 0:
            # v = S q̇; a = X (0; −g)
            for r in range(3):
                e = x + 3 * r
                W[vi + r] = 0.0
                W[vi + 3 + r] = 0.0
                W[ai + r] = 0.0
                W[ai + 3 + r] = W[e] * gx + W[e + 1] * gy + W[e + 2] * gz
        else:
            xp = o + par * W_JOINT
            _xmul(W, x, xp + W_A, ai)
            if with_vel:
                _xmul(W, x, xp + W_V, vi)
            else:
                for r in range(6):
                    W[vi + r] = 0.0
        if with_vel or with_accel:
            _joint_motion(p, b, Q[rqd, i] if with_vel else 0.0,
                          Q[rqdd, i] if with_accel else 0.0, W, vi, ai)
            _body_force(p, b + J_INERTIA, W, vi, ai, x + W_F)
        else:
            # v = 0 (g(q) of the controller, once per sample): v ×m (S q̇) and v ×f (I v)
            # vanish, f = I a; the skipped terms add exact zeros, so nothing changes
            _inertia_times(p, b + J_INERTIA, W, ai, x + W_F)
        if with_mass:
            _composite_init(p, b, W, x + W_C)


@njit_inline
def _composite_add(W: Any, x: Any, ci: Any, cp: Any, a: Any) -> None:
    """Add a child's composite inertia to its parent's (Featherstone 2008, eq. (2.66)).

    Add the composite inertia at W[ci] (child frame, transform at W[x]) to the one at W[cp]
    (parent frame), Featherstone 2008, eq. (2.66): h' = R h + m t, Ī' = R Ī Rᵀ − [t]×[R h]× −
    [h']×[t]× for the child's pose (R, t) in the parent (a fifth of the cost of the 6×6
    congruence Xᵀ I X); W[a:a + 9] scratch.
    """
    # R = Eᵀ, [t]× = −R L, so t = (−(R L)[1, 2]... )
    tx = 0.0
    ty = 0.0
    tz = 0.0
    for k in range(3):
        tx -= W[x + 3 * k + 2] * W[x + 9 + 3 * k + 1]
        ty -= W[x + 3 * k] * W[x + 9 + 3 * k + 2]
        tz -= W[x + 3 * k + 1] * W[x + 9 + 3 * k]
    m = W[ci]
    # R h (R[a, k] = E[k, a])
    rh0 = W[x] * W[ci + 1] + W[x + 3] * W[ci + 2] + W[x + 6] * W[ci + 3]
    rh1 = W[x + 1] * W[ci + 1] + W[x + 4] * W[ci + 2] + W[x + 7] * W[ci + 3]
    rh2 = W[x + 2] * W[ci + 1] + W[x + 5] * W[ci + 2] + W[x + 8] * W[ci + 3]
    hp0 = rh0 + m * tx
    hp1 = rh1 + m * ty
    hp2 = rh2 + m * tz
    W[cp] += m
    W[cp + 1] += hp0
    W[cp + 2] += hp1
    W[cp + 3] += hp2
    # A = Ī Rᵀ, then R A
    for r in range(3):
        for k in range(3):
            W[a + 3 * r + k] = (W[ci + 4 + 3 * r] * W[x + k] + W[ci + 5 + 3 * r] * W[x + 3 + k]
                                + W[ci + 6 + 3 * r] * W[x + 6 + k])
    for r in range(3):
        for k in range(3):
            W[cp + 4 + 3 * r + k] += (W[x + r] * W[a + k] + W[x + 3 + r] * W[a + 3 + k]
                                      + W[x + 6 + r] * W[a + 6 + k])
    # − [t]×[R h]× − [h']×[t]×; [a]×[b]× = b aᵀ − (a·b) I
    tr = tx * rh0 + ty * rh1 + tz * rh2
    th = tx * hp0 + ty * hp1 + tz * hp2
    dg = tr + th
    W[cp + 4] += dg - (rh0 * tx + tx * hp0)
    W[cp + 5] -= rh0 * ty + tx * hp1
    W[cp + 6] -= rh0 * tz + tx * hp2
    W[cp + 7] -= rh1 * tx + ty * hp0
    W[cp + 8] += dg - (rh1 * ty + ty * hp1)
    W[cp + 9] -= rh1 * tz + ty * hp2
    W[cp + 10] -= rh2 * tx + tz * hp0
    W[cp + 11] -= rh2 * ty + tz * hp1
    W[cp + 12] += dg - (rh2 * tz + tz * hp2)


@njit_inline
def rb_sweep_in(Q: Any, rqdd: Any, p: Any, with_accel: Any, with_mass: Any, W: Any, o: Any,
                T: Any, rt: Any) -> None:
    """Run the inward sweep of the RNEA (and the CRBA's composite inertias).

    Inward sweep after `rb_sweep_out`: τ_i = S_iᵀ f_i (+ G²Jm q̈_i ``with_accel``) with the
    forces passed to the parents (RNEA, Featherstone 2008, Table 5.1) and, ``with_mass``, the
    composite inertias (CRBA, Table 6.2, `_composite_add`).

    Parameters
    ----------
    Q : numpy.ndarray
        2-D, with the joint accelerations in row rqdd (read only ``with_accel``).
    rqdd : int
        Their row.
    p : numpy.ndarray
        The packed chain.
    with_accel, with_mass : bool
        Add the rotor inertia's G²Jm q̈; accumulate the composite inertias.
    W : numpy.ndarray
        The scratch `rb_sweep_out` filled.
    o : int
        Its offset in W.
    T : numpy.ndarray
        Output, M q̈ + C q̇ + g into row rt (2-D, N_ALL columns).
    rt : int
        That row.
    """
    for i in range(N_ALL - 1, -1, -1):
        b = i * J_SIZE
        x = o + i * W_JOINT
        fi = x + W_F
        k = fi + (3 if p[b + J_KIND] != 0.0 else 0)
        t = p[b + J_AXIS] * W[k] + p[b + J_AXIS + 1] * W[k + 1]
        if with_accel:
            t = (p[b + J_ARMATURE] * Q[rqdd, i] + p[b + J_AXIS] * W[k]
                 + p[b + J_AXIS + 1] * W[k + 1])
        T[rt, i] = t + p[b + J_AXIS + 2] * W[k + 2]
        par = int(p[b + J_PARENT])
        if par >= 0:
            xp = o + par * W_JOINT
            for c in range(6):
                W[xp + W_F + c] += _xtmul(W, x, fi, c)
            if with_mass:
                _composite_add(W, x, x + W_C, xp + W_C, o + W_TMP)


@njit_inline
def _subspace(p: Any, i: Any, W: Any, s: Any) -> None:
    """W[s:s + 6] = S_i: (axis; 0) for a revolute joint, (0; axis) for a prismatic one."""
    b = i * J_SIZE
    for k in range(6):
        W[s + k] = 0.0
    off = 0 if p[b + J_KIND] == 0.0 else 3
    W[s + off] = p[b + J_AXIS]
    W[s + off + 1] = p[b + J_AXIS + 1]
    W[s + off + 2] = p[b + J_AXIS + 2]


@njit_inline
def rb_mass_rows(p: Any, W: Any, o: Any, M: Any, rm: Any) -> None:
    """Write M(q) from the composite inertias into rows of M (CRBA, Table 6.2).

    M(q) from the composite inertias `rb_sweep_in` left in W (CRBA, Featherstone 2008, Table
    6.2), plus the rotor inertia G²Jm on the diagonal, into rows rm … rm + N_ALL − 1 of M (M[i,
    j] = 0 unless one of i, j is an ancestor of the other).

    Parameters
    ----------
    p : numpy.ndarray
        The packed chain.
    W : numpy.ndarray
        The scratch of the sweeps.
    o : int
        Its offset in W.
    M : numpy.ndarray
        Output rows (2-D, N_ALL columns).
    rm : int
        First row of M written.
    """
    S = o + W_TMP + 9
    F = o + W_TMP + 15
    for i in range(N_ALL):
        for j in range(N_ALL):
            M[rm + i, j] = 0.0
    for i in range(N_ALL):
        ci = o + i * W_JOINT + W_C
        _subspace(p, i, W, S)
        # F = Ic S = (Ī s_ω + h × s_v, m s_v − h × s_ω)
        s0, s1, s2 = W[S], W[S + 1], W[S + 2]
        s3, s4, s5 = W[S + 3], W[S + 4], W[S + 5]
        m, h0, h1, h2 = W[ci], W[ci + 1], W[ci + 2], W[ci + 3]
        for r in range(3):
            W[F + r] = W[ci + 4 + 3 * r] * s0 + W[ci + 5 + 3 * r] * s1 + W[ci + 6 + 3 * r] * s2
        W[F] += h1 * s5 - h2 * s4
        W[F + 1] += h2 * s3 - h0 * s5
        W[F + 2] += h0 * s4 - h1 * s3
        W[F + 3] = m * s3 - (h1 * s2 - h2 * s1)
        W[F + 4] = m * s4 - (h2 * s0 - h0 * s2)
        W[F + 5] = m * s5 - (h0 * s1 - h1 * s0)
        d = p[i * J_SIZE + J_ARMATURE]
        for k in range(6):
            d += W[S + k] * W[F + k]
        M[rm + i, i] = d
        j = i
        while True:
            par = int(p[j * J_SIZE + J_PARENT])
            if par < 0:
                break
            # F = X_jᵀ F
            x = o + j * W_JOINT
            for c in range(6):
                W[S + c] = _xtmul(W, x, F, c)
            for k in range(6):
                W[F + k] = W[S + k]
            j = par
            _subspace(p, j, W, S)
            s = 0.0
            for k in range(6):
                s += W[S + k] * W[F + k]
            M[rm + i, j] = s
            M[rm + j, i] = s


@njit
def rb_sweeps(Q: Any, rq: Any, rqd: Any, rqdd: Any, p: Any, with_gravity: Any, with_vel: Any,
              with_accel: Any, with_mass: Any, W: Any, o: Any, T: Any, rt: Any) -> None:
    """Run both sweeps (`rb_sweep_out`, `rb_sweep_in`): τ by the RNEA, composite inertias.

    One compiled copy serves the simulation's stage function, g(q) for the controller and
    the direct evaluations (compiling the sweeps once per module instead of once per caller
    saves seconds of the first simulation's compile; the call costs nanoseconds).

    Parameters
    ----------
    Q : numpy.ndarray
        2-D, joint positions, velocities, accelerations in rows rq, rqd, rqdd.
    rq, rqd, rqdd : int
        Their rows.
    p : numpy.ndarray
        The packed chain.
    with_gravity, with_vel, with_accel, with_mass : bool
        Include gravity; read q̇ (else 0); read q̈ (else 0); the CRBA's composite inertias.
    W : numpy.ndarray
        Scratch, RB_WORK floats from offset o.
    o : int
        Its offset.
    T : numpy.ndarray
        Output, M q̈ + C q̇ [+ g] into row rt (2-D, N_ALL columns).
    rt : int
        That row.
    """
    rb_sweep_out(Q, rq, rqd, rqdd, p, with_gravity, with_vel, with_accel, with_mass, W, o)
    rb_sweep_in(Q, rqdd, p, with_accel, with_mass, W, o, T, rt)


@njit_inline
def _rows(a: Any, b: Any, c: Any) -> Any:
    """Stack three vectors of N_ALL floats as the rows of a new 3 × N_ALL array."""
    Q = np.empty((3, N_ALL))
    for i in range(N_ALL):
        Q[0, i] = a[i]
        Q[1, i] = b[i]
        Q[2, i] = c[i]
    return Q


@njit
def rb_inverse(q: Any, qd: Any, qdd: Any, p: Any, with_gravity: Any, W: Any, tau: Any) -> None:
    """Compute τ = M q̈ + C q̇ [+ g] by the RNEA (Featherstone 2008, Table 5.1).

    With the rotor inertia's G²Jm q̈ on each joint; W a scratch of RB_WORK floats.

    Parameters
    ----------
    q, qd, qdd : numpy.ndarray
        Joint positions, velocities, accelerations.
    p : numpy.ndarray
        The packed chain.
    with_gravity : bool
        Include g(q).
    W : numpy.ndarray
        Scratch.
    tau : numpy.ndarray
        Output.
    """
    rb_sweeps(_rows(q, qd, qdd), 0, 1, 2, p, with_gravity, True, True, False, W, 0,
              tau.reshape((1, N_ALL)), 0)


@njit
def rb_mass(q: Any, p: Any, W: Any, M: Any) -> None:
    """Compute M(q) with the rotor inertias by the CRBA (Featherstone 2008, Table 6.2).

    Parameters
    ----------
    q : numpy.ndarray
        Joint positions.
    p : numpy.ndarray
        The packed chain.
    W : numpy.ndarray
        Scratch of RB_WORK floats.
    M : numpy.ndarray
        Output (N_ALL × N_ALL).
    """
    Q = q.reshape((1, N_ALL))
    rb_sweeps(Q, 0, 0, 0, p, False, False, False, True, W, 0, np.zeros((1, N_ALL)), 0)
    rb_mass_rows(p, W, 0, M, 0)


@njit
def rb_mcg(q: Any, qd: Any, p: Any, w: Any, M: Any, h: Any, g: Any) -> None:
    """Compute M(q), C(q, q̇) q̇ + g(q) and g(q) in one call.

    One CRBA + RNEA sweep pair and one gravity RNEA, w a scratch of RB_WORK floats
    (benchmarks and direct evaluations).
    """
    Q = _rows(q, qd, qd)
    rb_sweeps(Q, 0, 1, 1, p, True, True, False, True, w, 0, h.reshape((1, N_ALL)), 0)
    rb_mass_rows(p, w, 0, M, 0)
    rb_sweeps(Q, 0, 1, 1, p, True, False, False, False, w, 0, g.reshape((1, N_ALL)), 0)


@njit
def rb_accel_crba(q: Any, qd: Any, tau: Any, p: Any, w: Any, M: Any, L: Any, qdd: Any) -> None:
    """Compute q̈ the way the simulation kernel does (CRBA, RNEA, Cholesky).

    q̈ = M⁻¹(τ − C q̇ − g): CRBA and RNEA in one sweep pair, then a Cholesky solve (what
    `rb_forward`'s ABA is measured against in the benchmark).
    """
    h = np.empty(N_ALL)
    rb_sweeps(_rows(q, qd, qd), 0, 1, 1, p, True, True, False, True, w, 0,
              h.reshape((1, N_ALL)), 0)
    rb_mass_rows(p, w, 0, M, 0)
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
