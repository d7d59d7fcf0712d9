"""A certified lower bound of λmin{M} = inf_q λmin{M(q)} (Pérez Méndez 2022, eq. (2.19)) for chains.

Plants evaluated by Pinocchio (`ctrlcheck.model.rigid`) have no symbolic model for
the Taylor-model branch and bound of `ctrlcheck.verify.bounds`. Here M(q) is
enclosed directly on a box of configurations in arb ball arithmetic (python-flint,
outward rounding): the forward kinematics with sin/cos of the coordinate balls
(Rodrigues' formula per joint), then

    M(q) = Σ_b m_b J_v,bᵀ J_v,b + J_ω,bᵀ (R_b I_b R_bᵀ) J_ω,b + diag(G² Jm + r² Jm),

J_v,b column k = a_k × (c_b − o_k) (revolute k) or a_k (prismatic k), J_ω,b column
k = a_k (revolute) or 0, for the joints k on body b's path (Featherstone 2008,
sec. 6.2 writes the same sum as the CRBA). Each entry is a ball; with Mc the
matrix of their midpoints and R the matrix of their radii, every M(q) on the
box is Mc + E with |E| <= R entrywise, so (Weyl and Perron-Frobenius)

    λmin{M(q)} >= λmin{Mc} − ‖R‖₂ >= μ − max_i Σ_j R_ij,

with μ a float proved <= λmin{Mc} by an arb LDLᵀ of Mc − μI (every pivot > 0).
The lowest box is split in half along its widest side (best first) until the gap
to the smallest λmin found at the box centres is below the requested relative gap
or the budget of boxes (`MAX_BOXES`, work, not seconds) is spent; the bound is
then the smallest over the boxes left, and the result says how wide the interval
is. M(q) does not depend on the coordinate of a joint attached to the base (the
kinetic energy is invariant under moving the whole subtree rigidly), so those
coordinates are fixed at 0 and not searched.

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), eq. (2.19).
.. [2] R. Featherstone, "Rigid Body Dynamics Algorithms", Springer, 2008, sec. 6.2.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.model import Plant
from ctrlcheck.model.chain import REVOLUTE, ChainData

Array = NDArray[np.float64]

#: Boxes evaluated at most (each is one arb evaluation of M over the box).
MAX_BOXES = 3000

Ball = Any  # a flint.arb
Vec = list[Ball]
Mat = list[list[Ball]]


@dataclass(frozen=True)
class LambdaMinBound:
    """The outcome of `lambda_min_lower_bound`.

    Attributes
    ----------
    lower
        Certified: λmin{M(q)} >= lower for every q in the domain.
    upper
        The smallest λmin{M} found (at box centres, in floats): inf_q λmin <= upper.
    at
        Where ``upper`` was found.
    boxes
        Boxes evaluated.
    converged
        Whether the requested relative gap was reached within `MAX_BOXES`.
    width
        The largest half-width (radians or metres) of the boxes left at the end.
    """

    lower: float
    upper: float
    at: Array
    boxes: int
    converged: bool
    width: float


class _Dual:
    """A ball value with its ball gradient (forward-mode derivatives, for the mean-value form)."""

    __slots__ = ("d", "v")

    def __init__(self, v: Ball, d: list[Ball]):
        self.v = v
        self.d = d

    def __add__(self, o: Any) -> _Dual:
        if isinstance(o, _Dual):
            return _Dual(self.v + o.v, [a + b for a, b in zip(self.d, o.d, strict=True)])
        return _Dual(self.v + o, self.d)

    __radd__ = __add__

    def __neg__(self) -> _Dual:
        return _Dual(-self.v, [-a for a in self.d])

    def __sub__(self, o: Any) -> _Dual:
        return self.__add__(-o)

    def __rsub__(self, o: Any) -> _Dual:
        return (-self).__add__(o)

    def __mul__(self, o: Any) -> _Dual:
        if isinstance(o, _Dual):
            return _Dual(self.v * o.v, [a * o.v + self.v * b
                                        for a, b in zip(self.d, o.d, strict=True)])
        return _Dual(self.v * o, [a * o for a in self.d])

    __rmul__ = __mul__

    def sin(self) -> _Dual:
        c = self.v.cos()
        return _Dual(self.v.sin(), [a * c for a in self.d])

    def cos(self) -> _Dual:
        s = -self.v.sin()
        return _Dual(self.v.cos(), [a * s for a in self.d])


def _value(x: Any) -> Ball:
    return x.v if isinstance(x, _Dual) else x


def _mat_mul(A: Mat, B: Mat) -> Mat:
    return [[A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j] for j in range(3)]
            for i in range(3)]


def _mat_vec(A: Mat, v: Vec) -> Vec:
    return [A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2] for i in range(3)]


def _cross(a: Vec, b: Vec) -> Vec:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _rotation(axis: Array, q: Ball) -> Mat:
    """Rodrigues: I + sin q [u]× + (1 − cos q) [u]×² for the unit axis u (floats)."""
    from flint import arb

    s, c = q.sin(), q.cos()
    u = [arb(float(x)) for x in axis]
    K = [[arb(0), -u[2], u[1]], [u[2], arb(0), -u[0]], [-u[1], u[0], arb(0)]]
    K2 = _mat_mul(K, K)
    one_c = 1 - c
    return [[(1 if i == j else 0) + s * K[i][j] + one_c * K2[i][j] for j in range(3)]
            for i in range(3)]


def _kinematics(chain: ChainData, q: Sequence[Ball]) -> tuple[list[Mat], list[Vec], list[Vec]]:
    """World rotation, origin and axis of every joint frame (arb balls)."""
    from flint import arb

    Rs: list[Mat] = []
    ps: list[Vec] = []
    axes: list[Vec] = []
    for i in range(chain.n):
        P = chain.placements[i]
        PR = [[arb(float(P[a, b])) for b in range(3)] for a in range(3)]
        Pt = [arb(float(P[a, 3])) for a in range(3)]
        par = chain.parents[i]
        if par < 0:
            R0, p0 = PR, Pt
        else:
            R0 = _mat_mul(Rs[par], PR)
            p0 = [ps[par][a] + v for a, v in enumerate(_mat_vec(Rs[par], Pt))]
        axis_w = _mat_vec(R0, [arb(float(x)) for x in chain.axes[i]])
        if chain.kinds[i] == REVOLUTE:
            R, p = _mat_mul(R0, _rotation(chain.axes[i], q[i])), p0
        else:
            R, p = R0, [p0[a] + axis_w[a] * q[i] for a in range(3)]
        Rs.append(R)
        ps.append(p)
        axes.append(axis_w)
    return Rs, ps, axes


def _paths(chain: ChainData) -> list[list[int]]:
    out = []
    for b in range(chain.n):
        p, j = [], b
        while j >= 0:
            p.append(j)
            j = chain.parents[j]
        out.append(p[::-1])
    return out


def inertia_enclosure(chain: ChainData, diagonal: Array, q: Sequence[Ball]) -> Mat:
    """Every entry of M(q) for q in the balls ``q``, as balls (module docstring).

    Parameters
    ----------
    chain
        The kinematic tree.
    diagonal
        Added to M's diagonal (rotor G² Jm and actuator r² Jm inertia), per joint.
    q
        One arb ball per coordinate.

    Returns
    -------
    list of list of flint.arb
        The n × n enclosure (symmetric: entry (j, i) is the same ball as (i, j)).
    """
    from flint import arb

    n = chain.n
    Rs, ps, axes = _kinematics(chain, q)
    M = [[arb(0) for _ in range(n)] for _ in range(n)]
    for b, path in enumerate(_paths(chain)):
        m = float(chain.masses[b])
        c = [ps[b][a] + v for a, v in enumerate(_mat_vec(Rs[b], [arb(float(x))
                                                                for x in chain.coms[b]]))]
        Ib = [[arb(float(chain.inertias[b][i, j])) for j in range(3)] for i in range(3)]
        RT = [[Rs[b][j][i] for j in range(3)] for i in range(3)]
        Iw = _mat_mul(_mat_mul(Rs[b], Ib), RT)
        Jv: dict[int, Vec] = {}
        Jw: dict[int, Vec | None] = {}
        for k in path:
            if chain.kinds[k] == REVOLUTE:
                Jv[k] = _cross(axes[k], [c[a] - ps[k][a] for a in range(3)])
                Jw[k] = axes[k]
            else:
                Jv[k], Jw[k] = axes[k], None
        for x, i in enumerate(path):
            wi = Jw[i]
            Iwi = _mat_vec(Iw, wi) if wi is not None else None
            for j in path[x:]:
                e = m * (Jv[i][0] * Jv[j][0] + Jv[i][1] * Jv[j][1] + Jv[i][2] * Jv[j][2])
                wj = Jw[j]
                if Iwi is not None and wj is not None:
                    e = e + Iwi[0] * wj[0] + Iwi[1] * wj[1] + Iwi[2] * wj[2]
                M[i][j] = M[i][j] + e
    for i in range(n):
        M[i][i] = M[i][i] + arb(float(diagonal[i]))
        for j in range(i + 1, n):
            M[j][i] = M[i][j]
    return M


def certified_lambda_min(M: Mat) -> float:
    """Return a float <= λmin of every symmetric matrix whose entries lie in the balls ``M``.

    Parameters
    ----------
    M
        A symmetric ball matrix (`inertia_enclosure`).

    Returns
    -------
    float
        μ − max_i Σ_j R_ij (module docstring), or ``-inf`` when a ball is not finite.
    """
    from flint import arb

    from ctrlcheck.verify._intervals import arb_negative_definite, upper

    n = len(M)
    if not all(x.is_finite() for row in M for x in row):
        return -math.inf
    Mc = np.array([[float(x.mid()) for x in row] for row in M])
    rows = [upper(sum((arb(x.rad()) for x in row), arb(0))) for row in M]
    spread = max(rows)
    lam = float(np.linalg.eigvalsh(Mc)[0])
    scale = max(1e-300, float(np.abs(Mc).max()))
    for k in range(6):
        mu = lam - scale * 1e-14 * 4**k
        S = [[arb(mu) - arb(Mc[i, j]) if i == j else -arb(Mc[i, j]) for j in range(n)]
             for i in range(n)]  # μI − Mc negative definite <=> λmin{Mc} > μ
        if arb_negative_definite(S):
            return math.nextafter(mu - spread, -math.inf) if spread else mu
    return -math.inf


def eigenbasis_lambda_min(M: Mat, V: Array) -> float:
    """Return a float <= λmin of every symmetric matrix in the balls ``M``, via Vᵀ M V.

    A = Vᵀ M V in ball arithmetic (V ≈ the eigenvectors of the midpoint matrix, so A is
    nearly diagonal); Gershgorin on A gives λmin{A} >= min_i (A_ii − Σ_{j≠i} |A_ij|), and
    λmin{M} >= λmin{A}/σ²max(V) when positive, σ²max(V) <= 1 + max_i Σ_j |(VᵀV − I)_ij|
    (λmin{A}/σ²min(V), σ²min(V) >= 1 − that, when negative).

    Parameters
    ----------
    M
        A symmetric ball matrix.
    V
        A float matrix, nearly orthogonal.

    Returns
    -------
    float
        The bound (``-inf`` when a ball is not finite or V is far from orthogonal).
    """
    from flint import arb

    from ctrlcheck.verify._intervals import lower, upper

    n = len(M)
    Vb = [[arb(float(V[i, j])) for j in range(n)] for i in range(n)]
    MV = [[sum((M[i][k] * Vb[k][j] for k in range(n)), arb(0)) for j in range(n)]
          for i in range(n)]
    A = [[sum((Vb[k][i] * MV[k][j] for k in range(n)), arb(0)) for j in range(n)]
         for i in range(n)]
    lam = min(lower(A[i][i] - sum((abs(A[i][j]) for j in range(n) if j != i), arb(0)))
              for i in range(n))
    G = [[sum((Vb[k][i] * Vb[k][j] for k in range(n)), arb(0)) - (1 if i == j else 0)
          for j in range(n)] for i in range(n)]
    eps = max(upper(sum((abs(x) for x in row), arb(0))) for row in G)
    if not (math.isfinite(lam) and eps < 0.5):
        return -math.inf
    if lam > 0:
        return lower(arb(lam) / (1 + arb(eps)))
    return lower(arb(lam) / (1 - arb(eps)))


def _box_lower(chain: ChainData, diagonal: Array, c: Array, r: Array) -> float:
    """Return a certified lower bound of λmin{M} on the box c ± r (mean-value form).

    M(q) ∈ M(c) + Σ_i ∂M/∂q_i(box) [−r_i, r_i], with M(c) a tight ball evaluation and the
    derivative enclosed over the whole box by forward-mode differentiation in arb; the
    bound is the best of `certified_lambda_min` on that and on the direct enclosure, and
    of `eigenbasis_lambda_min` on the mean-value enclosure.
    """
    from flint import arb

    from ctrlcheck.verify._intervals import arb_interval

    n = len(c)
    free = [i for i in range(n) if r[i] > 0]
    qc = [arb(float(c[i])) for i in range(n)]
    Mc = inertia_enclosure(chain, diagonal, qc)
    mid = np.array([[float(x.mid()) for x in row] for row in Mc])
    V = np.linalg.eigh(0.5 * (mid + mid.T))[1]
    if not free:
        return max(certified_lambda_min(Mc), eigenbasis_lambda_min(Mc, V))
    zero = [arb(0)] * len(free)
    qd: list[Any] = []
    for i in range(n):
        ball = arb_interval(float(c[i] - r[i]), float(c[i] + r[i]))
        der = list(zero)
        if i in free:
            der[free.index(i)] = arb(1)
        qd.append(_Dual(ball, der))
    Md = inertia_enclosure(chain, diagonal, qd)
    direct = certified_lambda_min([[_value(x) for x in row] for row in Md])
    widths = [arb_interval(-float(r[i]), float(r[i])) for i in free]
    mv = [[Mc[i][j] + sum((Md[i][j].d[k] * widths[k] for k in range(len(free))), arb(0))
           if isinstance(Md[i][j], _Dual) else Mc[i][j] for j in range(n)] for i in range(n)]
    return max(direct, certified_lambda_min(mv), eigenbasis_lambda_min(mv, V))


def lambda_min_lower_bound(plant: Plant, domains: Sequence[tuple[float, float]], *,
                           gap: float = 1e-3, max_boxes: int = MAX_BOXES) -> LambdaMinBound:
    """Branch and bound for a certified lower bound of inf_q λmin{M(q)} (module docstring).

    Parameters
    ----------
    plant
        A chain plant (``plant.chain`` set); M includes rotor and actuator inertia.
    domains
        The range of every coordinate (`ctrlcheck.verify.chain_bounds.chain_domains`).
    gap
        Requested relative gap between the certified bound and the smallest value found.
    max_boxes
        Budget of boxes (work, so the result does not depend on the machine's load).

    Returns
    -------
    LambdaMinBound
        The certified bound, the smallest value found and how far refinement got.
    """
    chain = plant.chain
    assert chain is not None
    diagonal = np.asarray(chain.rotor_inertia, dtype=float) + plant.actuator_inertia()
    lo = np.array([d[0] for d in domains], dtype=float)
    hi = np.array([d[1] for d in domains], dtype=float)
    # M is 2π-periodic in a revolute coordinate: one period covers a wider range
    per = np.array([k == REVOLUTE for k in chain.kinds]) & (hi - lo >= 2 * math.pi)
    lo, hi = np.where(per, -math.pi, lo), np.where(per, math.pi, hi)
    roots = [i for i, p in enumerate(chain.parents) if p < 0]
    c0 = 0.5 * (lo + hi)
    r0 = 0.5 * (hi - lo)
    c0[roots] = np.clip(0.0, lo[roots], hi[roots])
    r0[roots] = 0.0
    scale = np.where(r0 > 0, 1.0 / np.where(r0 > 0, r0, 1.0), 0.0)  # split relative widths

    def centre_value(c: Array) -> float:
        return float(np.linalg.eigvalsh(plant.M(c, with_actuators=True))[0])

    best_up, best_at = centre_value(c0), c0.copy()
    heap: list[tuple[float, int, Array, Array]] = [(_box_lower(chain, diagonal, c0, r0), 0, c0,
                                                    r0)]
    boxes, tick, converged = 1, 1, False
    while True:
        low = heap[0][0]
        if best_up - low <= gap * max(abs(best_up), abs(low)):
            converged = True
            break
        if boxes + 2 > max_boxes or not np.any(heap[0][3] > 0):
            break
        _, _, c, r = heapq.heappop(heap)
        k = int(np.argmax(r * scale))
        for sgn in (-1.0, 1.0):
            cc, rr = c.copy(), r.copy()
            rr[k] = r[k] / 2
            cc[k] = c[k] + sgn * rr[k]
            v = centre_value(cc)
            if v < best_up:
                best_up, best_at = v, cc.copy()
            heapq.heappush(heap, (_box_lower(chain, diagonal, cc, rr), tick, cc, rr))
            tick += 1
            boxes += 1
    width = float(max(float(np.max(h[3])) for h in heap))
    return LambdaMinBound(min(heap[0][0], best_up), best_up, best_at, boxes, converged, width)


__all__ = ["MAX_BOXES", "LambdaMinBound", "certified_lambda_min", "eigenbasis_lambda_min",
           "inertia_enclosure", "lambda_min_lower_bound"]
