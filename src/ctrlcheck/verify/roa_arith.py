"""The two rigorous arithmetics of the region-of-attraction certificate.

`VectorOps` evaluates a batch of boxes at once in
`ctrlcheck.verify.rounded.RoundedBoxes` (numpy, every end rounded outward);
`ArbOps` evaluates one box in python-flint ``arb`` balls. Both offer the same
operations, so the enclosures of `ctrlcheck.verify.roa_enclosures` are written
once. `matvec` multiplies a float (exact) or interval matrix by a vector of
intervals; for batches it uses the midpoint-radius product with a rigorous
bound on the float rounding.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.verify._intervals import (
    Program,
    arb_interval,
    arb_negative_definite,
    lower,
    upper,
)
from ctrlcheck.verify.rounded import RoundedBoxes, down, negative_definite
from ctrlcheck.verify.rounded import up as round_up

Array = NDArray[np.float64]
IMatrix = list[list[Any]]

class VectorOps:
    """`RoundedBoxes` operations on a batch of B boxes (rigorous, numpy).

    Parameters
    ----------
    B
        Batch size.
    """

    arb = False

    def __init__(self, B: int):
        self.B = B

    def box(self, lo: Array, hi: Array) -> list[RoundedBoxes]:
        """One interval per coordinate of boxes (B, n)."""
        return [RoundedBoxes(lo[:, j], hi[:, j]) for j in range(lo.shape[1])]

    def points(self, c: Array) -> list[RoundedBoxes]:
        """One exact point per coordinate of points (B, n)."""
        return [RoundedBoxes(c[:, j]) for j in range(c.shape[1])]

    def point(self, x: Any) -> RoundedBoxes:
        """Return an exact point (broadcast over the batch)."""
        return RoundedBoxes(np.broadcast_to(np.asarray(x, float), (self.B,)))

    def lift(self, v: Any) -> RoundedBoxes:
        """Return a program output as an interval over the batch."""
        if isinstance(v, RoundedBoxes):
            return v.broadcast(self.B)
        return self.point(v)

    def sym(self, v: Any) -> RoundedBoxes:
        """[−v, v] for v >= 0."""
        return RoundedBoxes(-np.asarray(v, float), np.asarray(v, float))

    def square(self, a: Array, b: Array) -> RoundedBoxes:
        """{x²: a <= |x| <= b} for 0 <= a <= b, from the ends."""
        return RoundedBoxes(down(a * a), round_up(b * b))

    def run(self, prog: Program, env: dict[sp.Symbol, Any]) -> list[Any]:
        """Evaluate a program."""
        return [self.lift(v) for v in prog.rounded(env)]

    def params(self, pvals: list[float]) -> list[Any]:
        """Return the parameter values as exact point intervals.

        Not plain floats: a product of two parameters must be rounded outward too.
        """
        return [RoundedBoxes(float(p)) for p in pvals]

    def sat(self, x: RoundedBoxes, L: float) -> RoundedBoxes:
        """Image of the saturation at ±L (exact)."""
        return RoundedBoxes(np.clip(x.lo, -L, L), np.clip(x.hi, -L, L))

    def dsat(self, x: RoundedBoxes, L: float) -> RoundedBoxes:
        """Clarke's generalized derivative of the saturation over x, in [0, 1]."""
        inside = (x.lo > -L) & (x.hi < L)
        outside = (x.lo > L) | (x.hi < -L)
        return RoundedBoxes(np.where(inside, 1.0, 0.0), np.where(outside, 0.0, 1.0))

    def sigma(self, x: RoundedBoxes, wstar: float, L: float) -> RoundedBoxes:
        """Return the difference quotient (sat(w) − sat(w*))/(w − w*) for w in x: [σ_lo, 1]."""
        q = np.ones(self.B)
        if math.isfinite(L):
            with np.errstate(divide="ignore", invalid="ignore"):
                qh = ((RoundedBoxes(L) - wstar) / (RoundedBoxes(x.hi) - wstar)).lo
                ql = ((RoundedBoxes(-L) - wstar) / (RoundedBoxes(x.lo) - wstar)).lo
            q = np.where(x.hi > L, np.minimum(q, qh), q)
            q = np.where(x.lo < -L, np.minimum(q, ql), q)
            q = np.where(np.isnan(q), -math.inf, q)
        return RoundedBoxes(q, np.ones(self.B))

    def lo(self, v: Any) -> Array:
        """Lower ends (floats)."""
        return np.broadcast_to(self.lift(v).lo, (self.B,)).copy()

    def hi(self, v: Any) -> Array:
        """Upper ends (floats)."""
        return np.broadcast_to(self.lift(v).hi, (self.B,)).copy()

    def mag(self, v: Any) -> Array:
        """Upper bounds of |v|."""
        return np.broadcast_to(self.lift(v).mag, (self.B,)).copy()

    def neg_definite(self, S: IMatrix) -> Array:
        """Return True where every symmetric member of the interval matrix S is negative definite.

        `ctrlcheck.verify.rounded.negative_definite` (as
        `ctrlcheck.verify._intervals.arb_negative_definite` does in arb).
        """
        return negative_definite(S, self.B)


class ArbOps:
    """The same operations on one box, in arb balls (rigorous)."""

    arb = True
    B = 1

    def box(self, lo: Array, hi: Array) -> list[Any]:
        """One ball per coordinate of a box (n,)."""
        return [arb_interval(float(a), float(b)) for a, b in zip(lo, hi, strict=True)]

    def points(self, c: Array) -> list[Any]:
        """One exact ball per coordinate of a point (n,)."""
        return [self.point(x) for x in c]

    def point(self, x: Any) -> Any:
        """Return an exact point."""
        from flint import arb

        return arb(float(x))

    def lift(self, v: Any) -> Any:
        """Return a program output as a ball."""
        from flint import arb

        return v if isinstance(v, arb) else arb(float(v))

    def sym(self, v: Any) -> Any:
        """Return the ball [−v, v] (radius rounded up)."""
        from flint import arb

        return arb(0, float(v))

    def square(self, a: Any, b: Any) -> Any:
        """Return {x²: a <= |x| <= b} for 0 <= a <= b, from the ends.

        A ball product would lose 2 rad² at the lower end.
        """
        from flint import arb

        return (arb(float(a)) ** 2).union(arb(float(b)) ** 2)

    def run(self, prog: Program, env: dict[sp.Symbol, Any]) -> list[Any]:
        """Evaluate a program."""
        return [self.lift(v) for v in prog.arb(env)]

    def params(self, pvals: list[float]) -> list[Any]:
        """Return the parameter values as exact balls."""
        return [self.point(p) for p in pvals]

    def sat(self, x: Any, L: float) -> Any:
        """Image of the saturation at ±L."""
        from flint import arb

        if not math.isfinite(L):
            return x
        lo, hi, Lb = x.lower(), x.upper(), arb(L)
        lo = -Lb if lo < -Lb else (Lb if lo > Lb else lo)
        hi = Lb if hi > Lb else (-Lb if hi < -Lb else hi)
        return lo.union(hi)

    def dsat(self, x: Any, L: float) -> Any:
        """Clarke's generalized derivative of the saturation over x."""
        from flint import arb

        if not math.isfinite(L) or (x > -L and x < L):
            return arb(1)
        if x > L or x < -L:
            return arb(0)
        return arb_interval(0.0, 1.0)

    def sigma(self, x: Any, wstar: float, L: float) -> Any:
        """Return the difference quotient of the saturation: [σ_lo, 1]."""
        from flint import arb

        if not math.isfinite(L):
            return arb(1)
        q = 1.0
        hi, lo = x.upper(), x.lower()
        if hi > L:
            q = min(q, lower((arb(L) - wstar) / (hi - wstar)))
        if lo < -L:
            q = min(q, lower((arb(-L) - wstar) / (lo - wstar)))
        return arb_interval(q, 1.0)

    def lo(self, v: Any) -> float:
        """Lower end (a float below the ball)."""
        return lower(self.lift(v))

    def hi(self, v: Any) -> float:
        """Upper end (a float above the ball)."""
        return upper(self.lift(v))

    def mag(self, v: Any) -> float:
        """Return a float above |v|."""
        return upper(self.lift(v).abs_upper())

    def neg_definite(self, S: IMatrix) -> bool:
        """Every symmetric member of S negative definite (arb LDLᵀ)."""
        return arb_negative_definite(S)


Ops = VectorOps | ArbOps


class IntervalMatrix:
    """A float interval matrix as midpoint ± radius (radius rounded up).

    Then M v ⊆ mid v + [−1, 1] rad |v| costs one float matrix product (`matvec`).

    Parameters
    ----------
    entries
        `RoundedBoxes` 0-d entries (nested lists).
    """

    def __init__(self, entries: IMatrix):
        lo = np.array([[float(x.lo) for x in row] for row in entries])
        hi = np.array([[float(x.hi) for x in row] for row in entries])
        self.mid = 0.5 * (lo + hi)
        self.rad = np.maximum(round_up(hi - self.mid), round_up(self.mid - lo))
        self.entries = entries

    def __len__(self) -> int:
        """Return the number of rows."""
        return len(self.entries)

    def __getitem__(self, i: int) -> list[Any]:
        """Row i of the interval entries."""
        return self.entries[i]


def matvec(M: Any, v: list[Any], ops: Ops) -> list[Any]:
    """M v with M a float matrix (exact) or an interval matrix, v intervals.

    Parameters
    ----------
    M
        Matrix (numpy array of floats, or nested lists of intervals).
    v
        Vector of intervals.
    ops
        The arithmetic.

    Returns
    -------
    list
        The product's entries.
    """
    if isinstance(ops, VectorOps) and (isinstance(M, IntervalMatrix | np.ndarray)):
        if isinstance(M, IntervalMatrix):
            return _matvec_midrad(M.mid, M.rad, v, ops)
        return _matvec_midrad(np.asarray(M, float), None, v, ops)
    out = []
    for i in range(len(M)):
        acc = ops.point(0.0)
        for j in range(len(v)):
            mij = M[i][j]
            if isinstance(mij, float):
                if mij != 0.0:
                    acc = acc + v[j] * float(mij)
            else:
                acc = acc + v[j] * mij
        out.append(acc)
    return out


_U = 2.0**-53
_TINY = 2.0**-1074


def _matvec_midrad(Mm: Array, Mr: Array | None, v: list[Any], ops: VectorOps
                   ) -> list[RoundedBoxes]:
    """M v in midpoint-radius form for a batch: one float matrix product and a bound.

    With v = c ± r and M = Mm ± Mr: M v ⊆ fl(Mm c) ± (γ_{n+2} |Mm||c| + |Mm| r +
    Mr(|c| + r)), where γ_k = k u/(1 − k u) bounds the rounding of any float inner
    product of length n (Higham, *Accuracy and Stability of Numerical Algorithms*,
    2nd ed., 2002, eq. (3.5), any summation order, with or without FMA; Rump,
    "Fast and parallel interval arithmetic", BIT 39, 1999). The bound, a sum of
    nonnegative float products, is itself inflated by (1 + 4(n + 3)u) and by n
    times the smallest subnormal (products that underflow), then rounded up.
    """
    n = len(v)
    lo = np.stack(np.broadcast_arrays(*[x.lo for x in v]), axis=-1).reshape(-1, n)
    hi = np.stack(np.broadcast_arrays(*[x.hi for x in v]), axis=-1).reshape(-1, n)
    c = 0.5 * (lo + hi)
    r = np.maximum(round_up(hi - c), round_up(c - lo))
    y = c @ Mm.T
    A = np.abs(Mm)
    ac = np.abs(c)
    g = (n + 2) * _U / (1 - (n + 2) * _U)
    rad = g * (ac @ A.T) + r @ A.T
    if Mr is not None:
        rad = rad + (ac + r) @ Mr.T
    rad = round_up(rad * (1 + 4 * (n + 3) * _U) + (n + 3) * _TINY)
    rad = np.where(np.isfinite(y), rad, np.nan)  # an infinite end: nothing proved
    return [RoundedBoxes(down(y[:, i] - rad[:, i]), round_up(y[:, i] + rad[:, i]))
            for i in range(Mm.shape[0])]
