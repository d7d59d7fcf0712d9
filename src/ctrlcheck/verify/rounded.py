"""Rigorous interval arithmetic vectorized in numpy: float ends rounded outward.

`RoundedBoxes` holds intervals [lo, hi] with float64 ends over a batch of boxes,
like `ctrlcheck.verify._intervals.FloatBoxes`, but every operation rounds its
ends outward, so the result contains every exact value. The argument:

* IEEE 754 (binary64, round to nearest, as numpy computes +, −, ×, / and √)
  returns the correctly rounded exact result, so the exact value x of each
  operation on float operands satisfies ``nextafter(fl(x), −inf) <= x <=
  nextafter(fl(x), +inf)`` (also under gradual underflow, and at overflow, where
  ``fl(x) = ±inf`` is on the safe side). Each lower end is therefore moved one
  float down and each upper end one float up (`numpy.nextafter`): an interval
  operation on enclosures returns an enclosure (the ends of x·y are among the
  four products of the ends; x/y = x·(1/y) for 0 ∉ y).
* Negation, comparisons, ``min``/``max``/``clip`` and ``abs`` are exact.
* Integer powers are repeated rounded products (libm's ``pow`` is not relied on).
* sin and cos do not use libm either: the argument is reduced by k·π/2 with π/2
  enclosed by two adjacent floats (in this arithmetic), and sin r, cos r
  (|r| < 0.8) are Taylor polynomials in Horner form with a bound on the tail
  and on the rounding of the evaluation (`_series`); an interval's image takes
  the ends' enclosures and ±1 where an extremum may lie inside (tested with a
  margin, so an extremum is never missed).

A NaN end (0 · inf, √ of a negative number) propagates: every test that closes
a box is a strict comparison, false on NaN, so a NaN never proves anything.

This needs the processor's default rounding mode (round to nearest) and no
flush-to-zero, which numpy does not change. Constants that are not floats (π,
1/3) enter as enclosures computed by ``arb`` (python-flint). Used for the search
*and* proof of `ctrlcheck.verify.roa` (the boxes it closes are proved).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
_INF = math.inf
_NINF = -math.inf


def down(x: Any) -> Array:
    """Return the float just below ``x`` (a lower bound of any exact value ``x`` rounds to).

    Parameters
    ----------
    x
        Floats (computed with round to nearest).

    Returns
    -------
    numpy.ndarray
        ``nextafter(x, -inf)``.
    """
    return np.nextafter(x, _NINF)  # type: ignore[no-any-return]


def up(x: Any) -> Array:
    """Return the float just above ``x`` (an upper bound of any exact value ``x`` rounds to).

    Parameters
    ----------
    x
        Floats (computed with round to nearest).

    Returns
    -------
    numpy.ndarray
        ``nextafter(x, +inf)``.
    """
    return np.nextafter(x, _INF)  # type: ignore[no-any-return]


def _arb_bounds(value: Any) -> tuple[float, float]:
    """Float ends enclosing an arb ball (outward)."""
    from flint import arb

    a = value if isinstance(value, arb) else arb(value)
    lo, hi = a.lower(), a.upper()
    flo, fhi = float(lo), float(hi)
    if arb(flo) > lo:
        flo = math.nextafter(flo, _NINF)
    if arb(fhi) < hi:
        fhi = math.nextafter(fhi, _INF)
    return flo, fhi


class RoundedBoxes:
    """Intervals [lo, hi] with float ends over a batch of boxes, rounded outward.

    Parameters
    ----------
    lo, hi
        The ends (arrays or scalars, broadcast together); ``hi`` defaults to ``lo``
        (a point, exact).
    """

    __slots__ = ("hi", "lo")
    __array_priority__ = 1000
    __array_ufunc__ = None

    def __init__(self, lo: Any, hi: Any | None = None):
        self.lo = np.asarray(lo, dtype=float)
        self.hi = self.lo if hi is None else np.asarray(hi, dtype=float)

    @classmethod
    def of_arb(cls, value: Any) -> RoundedBoxes:
        """Return the float interval enclosing an ``arb`` ball (or a number arb holds exactly).

        Parameters
        ----------
        value
            An ``arb`` ball or an int / float / string arb accepts.

        Returns
        -------
        RoundedBoxes
            A 0-d interval containing the ball.
        """
        return cls(*_arb_bounds(value))

    @staticmethod
    def _wrap(o: Any) -> tuple[Any, Any]:
        if isinstance(o, RoundedBoxes):
            return o.lo, o.hi
        c = np.asarray(o, dtype=float)
        return c, c

    # arithmetic ---------------------------------------------------------------------
    def __add__(self, o: Any) -> RoundedBoxes:
        """Return x + o, rounded outward."""
        olo, ohi = self._wrap(o)
        return RoundedBoxes(down(self.lo + olo), up(self.hi + ohi))

    def __radd__(self, o: Any) -> RoundedBoxes:
        """Return o + x, rounded outward."""
        return self.__add__(o)

    def __neg__(self) -> RoundedBoxes:
        """Return −x (exact)."""
        return RoundedBoxes(-self.hi, -self.lo)

    def __sub__(self, o: Any) -> RoundedBoxes:
        """Return x − o, rounded outward."""
        olo, ohi = self._wrap(o)
        return RoundedBoxes(down(self.lo - ohi), up(self.hi - olo))

    def __rsub__(self, o: Any) -> RoundedBoxes:
        """Return o − x, rounded outward."""
        return (-self).__add__(o)

    def __mul__(self, o: Any) -> RoundedBoxes:
        """Return x · o, rounded outward."""
        if not isinstance(o, RoundedBoxes) or o.lo is o.hi:  # times a point: 2 products
            c = o.lo if isinstance(o, RoundedBoxes) else np.asarray(o, dtype=float)
            a, b = self.lo * c, self.hi * c
            return RoundedBoxes(down(np.minimum(a, b)), up(np.maximum(a, b)))
        p0, p1, p2, p3 = self.lo * o.lo, self.lo * o.hi, self.hi * o.lo, self.hi * o.hi
        # 0 · inf gives NaN, which every later test treats as "not proved"
        return RoundedBoxes(down(np.minimum(np.minimum(p0, p1), np.minimum(p2, p3))),
                            up(np.maximum(np.maximum(p0, p1), np.maximum(p2, p3))))

    def __rmul__(self, o: Any) -> RoundedBoxes:
        """Return o · x, rounded outward."""
        return self.__mul__(o)

    def reciprocal(self) -> RoundedBoxes:
        """1/x; the whole line where the interval contains 0.

        Returns
        -------
        RoundedBoxes
            An enclosure of 1/x.
        """
        zero_in = (self.lo <= 0) & (self.hi >= 0)
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            lo = np.where(zero_in, _NINF, down(1.0 / self.hi))
            hi = np.where(zero_in, _INF, up(1.0 / self.lo))
        return RoundedBoxes(lo, hi)

    def __truediv__(self, o: Any) -> RoundedBoxes:
        """Return x / o, rounded outward."""
        other = o if isinstance(o, RoundedBoxes) else RoundedBoxes(o)
        return self * other.reciprocal()

    def __rtruediv__(self, o: Any) -> RoundedBoxes:
        """Return o / x, rounded outward."""
        return self.reciprocal().__mul__(o)

    def pow_int(self, n: int) -> RoundedBoxes:
        """x**n for an integer n, by rounded products (even powers are tight).

        Parameters
        ----------
        n
            The exponent.

        Returns
        -------
        RoundedBoxes
            An enclosure of x**n.
        """
        if n == 0:
            return RoundedBoxes(np.ones_like(self.lo))
        if n < 0:
            return self.pow_int(-n).reciprocal()
        if n % 2 == 1:
            return self * self.pow_int(n - 1) if n > 1 else self
        zero_in = (self.lo <= 0) & (self.hi >= 0)
        a = np.where(zero_in, 0.0, np.minimum(np.abs(self.lo), np.abs(self.hi)))
        b = np.maximum(np.abs(self.lo), np.abs(self.hi))
        plo, phi = np.ones_like(a), np.ones_like(b)
        for _ in range(n):  # nonnegative factors: round each product down / up
            plo, phi = down(plo * a), up(phi * b)
        return RoundedBoxes(np.maximum(plo, 0.0), phi)

    def sqrt(self) -> RoundedBoxes:
        """√x (correctly rounded by IEEE 754; NaN where the interval reaches below 0).

        Returns
        -------
        RoundedBoxes
            An enclosure of √x.
        """
        with np.errstate(invalid="ignore"):
            return RoundedBoxes(np.maximum(down(np.sqrt(self.lo)), 0.0), up(np.sqrt(self.hi)))

    def sin(self) -> RoundedBoxes:
        """Enclosure of sin x (see the module docstring).

        Returns
        -------
        RoundedBoxes
            An enclosure of sin over each interval.
        """
        return _trig(self, 0)

    def cos(self) -> RoundedBoxes:
        """Enclosure of cos x (sin shifted by a quarter turn in the reduction).

        Returns
        -------
        RoundedBoxes
            An enclosure of cos over each interval.
        """
        return _trig(self, 1)

    # helpers ------------------------------------------------------------------------
    @property
    def mag(self) -> Array:
        """max(|lo|, |hi|) (exact)."""
        return np.maximum(np.abs(self.lo), np.abs(self.hi))  # type: ignore[no-any-return]

    def broadcast(self, n: int) -> RoundedBoxes:
        """Return the interval repeated over a batch of ``n`` boxes.

        Parameters
        ----------
        n
            Batch size.

        Returns
        -------
        RoundedBoxes
            Ends of shape (n,).
        """
        return RoundedBoxes(np.broadcast_to(self.lo, (n,)), np.broadcast_to(self.hi, (n,)))


# ==== sin / cos without libm ==========================================================
#: π/2 enclosed by two floats, and the Taylor depth N (|r| <= π/4 + 1e-15 < 0.8)
_PIO2: tuple[float, float] | None = None
_TAYLOR_N = 12
#: |x| above this gets [−1, 1] (the reduction below is meant for angles, not 1e300)
_MAX_ARG = 1.0e6


def _pio2() -> tuple[float, float]:
    global _PIO2
    if _PIO2 is None:
        from flint import arb

        _PIO2 = _arb_bounds(arb.pi() / 2)
    return _PIO2


def _series(r: RoundedBoxes) -> tuple[RoundedBoxes, RoundedBoxes]:
    """(sin r, cos r) for r in narrow intervals with |r| <= 0.8.

    The Taylor polynomials are evaluated in plain floats (Horner) at the midpoint
    m of r; the exact values differ from those by at most

    * rad(r): |sin'|, |cos'| <= 1 over r;
    * the tail of the alternating series after degree 2N−1 (sin) and 2N−2 (cos),
      at most the next term, |m|^(2N+1)/(2N+1)! < 1e-26 and |m|^(2N)/(2N)! < 1e-25;
    * the rounding of the nested Horner form s_k = 1 − m² c_k s_{k+1}: at most
      3N + 2 roundings, each relative u = 2⁻⁵³ on a value of magnitude ≤ 1 (the
      factors m² c_k ≤ 0.64/2 keep every partial value in [0, 1]), so the error
      compounds to below (3N + 2) u (1 + 0.32 + 0.32² + …) < 1.2e-14 (the argument of
      Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., SIAM 2002,
      sec. 5.1), plus the coefficients' own rounding (relative u each).

    `_HORNER_MARGIN` (5e-14) covers the last two with a factor 4 to spare, as an
    absolute bound for cos and relative to |m| for sin (sin r = r · (nested value
    in [0.9, 1]), whose rounding errors are relative; the final product adds one
    more rounding, and `_TINY_ABS` covers underflow).
    """
    m = 0.5 * (r.lo + r.hi)
    rad = np.maximum(up(r.hi - m), up(m - r.lo))
    m2 = m * m
    s = np.ones_like(m)
    c = np.ones_like(m)
    for k in range(_TAYLOR_N - 1, 0, -1):
        s = 1.0 - m2 * _SIN_COEF[k] * s
        c = 1.0 - m2 * _COS_COEF[k] * c
    s = m * s
    # the nested sine is m times a value in [0.9, 1]: its error is relative to |m|
    err_s = up(rad + up(np.abs(m) * _HORNER_MARGIN) + _TINY_ABS)
    err_c = up(rad + _HORNER_MARGIN)
    return (RoundedBoxes(down(s - err_s), up(s + err_s)),
            RoundedBoxes(down(c - err_c), up(c + err_c)))


#: 1/((2k)(2k+1)) and 1/((2k−1)(2k)) of the Horner forms
#: sin r = r(1 − r²/(2·3)(1 − r²/(4·5)(…))), cos r = 1 − r²/(1·2)(1 − r²/(3·4)(…))
_SIN_COEF = [0.0] + [1.0 / ((2 * k) * (2 * k + 1)) for k in range(1, _TAYLOR_N)]
_COS_COEF = [0.0] + [1.0 / ((2 * k - 1) * (2 * k)) for k in range(1, _TAYLOR_N)]
_HORNER_MARGIN = 5e-14
_TINY_ABS = 1e-300


def _trig_points(x: Array, shift: int) -> RoundedBoxes:
    """Enclosure of sin(x + shift·π/2) at float points x (|x| <= _MAX_ARG)."""
    plo, phi = _pio2()
    k = np.rint(x / 1.5707963267948966)
    kpio2 = RoundedBoxes(k) * RoundedBoxes(plo, phi)  # k is an exact integer float
    r = RoundedBoxes(x) - kpio2
    s, c = _series(r)
    q = (k.astype(np.int64) + shift) % 4
    lo = np.select([q == 0, q == 1, q == 2], [s.lo, c.lo, -s.hi], -c.hi)
    hi = np.select([q == 0, q == 1, q == 2], [s.hi, c.hi, -s.lo], -c.lo)
    return RoundedBoxes(np.maximum(lo, -1.0), np.minimum(hi, 1.0))


def _contains(lo: Array, hi: Array, phase: float) -> Array:
    """Tell whether [lo, hi] may contain a point phase + 2πk (with a margin: never missed)."""
    t = np.floor((lo - phase) / (2 * math.pi))
    tol = 1e-9 * (1.0 + np.abs(lo) + np.abs(hi))
    out = np.zeros(lo.shape, dtype=bool)
    for dk in (-1.0, 0.0, 1.0, 2.0):
        c = phase + 2 * math.pi * (t + dk)
        out |= (c >= lo - tol) & (c <= hi + tol)
    return out


def _trig(x: RoundedBoxes, shift: int) -> RoundedBoxes:
    """Enclosure of sin(x + shift·π/2) over intervals x."""
    point = x.lo is x.hi
    lo, hi = np.broadcast_arrays(x.lo, x.hi)
    lo, hi = lo.astype(float), hi.astype(float)
    finite = np.isfinite(lo) & np.isfinite(hi) & (np.abs(lo) <= _MAX_ARG) & \
        (np.abs(hi) <= _MAX_ARG)
    slo = np.where(finite, lo, 0.0)
    shi = np.where(finite, hi, 0.0)
    if point:  # the centre of a box: one evaluation, no extremum inside
        a = _trig_points(slo, shift)
        return RoundedBoxes(np.where(finite, a.lo, -1.0), np.where(finite, a.hi, 1.0))
    n = slo.size
    both = _trig_points(np.concatenate([slo.ravel(), shi.ravel()]), shift)
    out_lo = np.minimum(both.lo[:n], both.lo[n:]).reshape(slo.shape)
    out_hi = np.maximum(both.hi[:n], both.hi[n:]).reshape(slo.shape)
    # sin(x + s π/2) has its maxima at x = π/2 − s π/2 + 2πk, minima π further
    ph = math.pi / 2 - shift * math.pi / 2
    out_hi = np.where(_contains(slo, shi, ph), 1.0, out_hi)
    out_lo = np.where(_contains(slo, shi, ph + math.pi), -1.0, out_lo)
    wide = ~finite | ~((shi - slo) < 6.0)  # wider than ~2π minus a margin
    return RoundedBoxes(np.where(wide, -1.0, out_lo), np.where(wide, 1.0, out_hi))


def _common(a: RoundedBoxes, b: RoundedBoxes) -> RoundedBoxes:
    """Return an interval containing a value known to lie in both a and b."""
    lo, hi = np.maximum(a.lo, b.lo), np.minimum(a.hi, b.hi)
    split = lo > hi
    return RoundedBoxes(np.where(split, np.minimum(a.lo, b.lo), lo),
                        np.where(split, np.maximum(a.hi, b.hi), hi))


def negative_definite(S: list[list[RoundedBoxes]], batch: int) -> Array:
    """Return True where every symmetric member of the interval matrix S is negative definite.

    Symmetric Gaussian elimination (LDLᵀ) of −S in rounded intervals: each exact
    pivot of every member lies in the computed interval, so positive lower ends prove
    every member positive definite (Sylvester's criterion in Gauss form). NaN fails.

    Parameters
    ----------
    S
        An n × n matrix of intervals over a batch (the mirror entries may differ:
        the symmetric members take a value in both).
    batch
        The batch size.

    Returns
    -------
    numpy.ndarray
        (batch,) booleans.
    """
    n = len(S)
    A = [[-(_common(S[i][j], S[j][i]) if i != j else S[i][i]) for j in range(n)]
         for i in range(n)]
    ok = np.ones(batch, dtype=bool)
    with np.errstate(all="ignore"):
        for k in range(n):
            piv = A[k][k]
            ok &= np.broadcast_to(piv.lo > 0, (batch,))
            for i in range(k + 1, n):
                f = A[i][k] / piv
                for j in range(k + 1, n):
                    A[i][j] = A[i][j] - f * A[k][j]
    return ok


def spectral_norm_upper(A: list[list[RoundedBoxes]], batch: int) -> Array:
    """Upper bounds of ‖A‖₂ over every member of a batch of n × n interval matrices.

    The float norm of the midpoint plus the Frobenius norm of the radii is a guess σ
    (Weyl); μ = σ²(1 + ε) is proved >= λmax(AᵀA) by `negative_definite` of the interval
    AᵀA − μI, for ε = 1e-12, 1e-9, 1e-6, 1e-3 in turn; the bound is √μ rounded up. Where
    no ε was proved the bound is the Frobenius norm of the entries' magnitudes (rounded
    up; NaN entries give NaN, never a small bound); 0 for the zero matrix.

    Parameters
    ----------
    A
        The matrices, A[i][j] an interval over the batch.
    batch
        The batch size.

    Returns
    -------
    numpy.ndarray
        (batch,) upper bounds.
    """
    n = len(A)
    A = [[x.broadcast(batch) for x in row] for row in A]
    mid = np.stack([np.stack([0.5 * (x.lo + x.hi) for x in row], axis=-1) for row in A],
                   axis=-2)
    rad = np.stack([np.stack([0.5 * (x.hi - x.lo) for x in row], axis=-1) for row in A],
                   axis=-2)
    with np.errstate(all="ignore"):
        clean = np.nan_to_num(mid, nan=0.0, posinf=0.0, neginf=0.0)
        sig = np.linalg.norm(clean, 2, axis=(-2, -1)) + np.linalg.norm(
            np.nan_to_num(rad, nan=0.0, posinf=0.0), "fro", axis=(-2, -1))
    S = [[sum((A[k][i] * A[k][j] for k in range(1, n)), A[0][i] * A[0][j]) for j in range(n)]
         for i in range(n)]
    zero = np.ones(batch, dtype=bool)
    for row in A:
        for x in row:
            zero &= (x.lo == 0) & (x.hi == 0)
    out = np.where(zero, 0.0, _INF)
    for eps in (1e-12, 1e-9, 1e-6, 1e-3):
        todo = ~np.isfinite(out)
        if not np.any(todo):
            break
        mu = up(up(sig * sig) * (1.0 + eps) + 1e-300)
        M = [[S[i][j] - (mu if i == j else 0.0) for j in range(n)] for i in range(n)]
        ok = negative_definite(M, batch) & todo
        out = np.where(ok, up(np.sqrt(mu)), out)
    # what no μ proved: the Frobenius norm of the entries' magnitudes (>= ‖A‖₂)
    fro = np.zeros(batch)
    for row in A:
        for x in row:
            fro = up(fro + up(x.mag * x.mag))
    with np.errstate(invalid="ignore"):
        out = np.where(np.isfinite(out), out, up(np.sqrt(fro)))
    return out
