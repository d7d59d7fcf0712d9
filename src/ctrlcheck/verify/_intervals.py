"""Interval evaluation of our own sympy expression trees, in two arithmetics.

This module only *encloses* values; what is asserted with the enclosures lives
in `ctrlcheck.verify.roa` (and `ctrlcheck.verify.bounds`).

* `FloatBoxes`: intervals with float ends, vectorized over a batch of boxes
  (numpy). Fast, used for *search*; rounding is not directed, so nothing is
  proved with it.
* python-flint's ``arb`` (ball arithmetic, Arb library, outward rounding: every
  operation returns a ball containing the exact result). Used for every
  *guaranteed* end of a bound.

`Program` walks a list of sympy expressions (reduced once with `sympy.cse`)
with either arithmetic. The trees come from our own derivation
(`ctrlcheck.model.derive`), never from ``sympify`` of text; an operation the
walker does not know raises `ModelError` (it is never silently approximated).
Rationals enter ``arb`` exactly (p / q rounded outward); a float constant is
taken as the exact binary number it is (that *is* the model's parameter value).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import sympy as sp
from flint import arb
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError
from ctrlcheck.spec.expr import as_expr
from ctrlcheck.verify.rounded import RoundedBoxes

Array = NDArray[np.float64]
_INF = math.inf
_TWO_PI = 2.0 * math.pi

#: Name of the arithmetic that proves the guaranteed ends (reported in results).
ARB_NAME = "arb ball arithmetic (python-flint {v}, Arb), outward rounding, {p}-bit".format


def arb_description() -> str:
    """Which rigorous arithmetic is in use, for a result's ``details``.

    Returns
    -------
    str
        Library, version and precision.
    """
    import flint

    return ARB_NAME(v=flint.__version__, p=flint.ctx.prec)


# ==== float intervals, vectorized ======================================================

class FloatBoxes:
    """Intervals [lo, hi] with float ends over a batch of boxes (not rigorous: search only)."""

    __slots__ = ("hi", "lo")
    __array_priority__ = 1000
    __array_ufunc__ = None  # numpy arrays and scalars defer to the reflected operators

    def __init__(self, lo: Any, hi: Any | None = None):
        self.lo = np.asarray(lo, dtype=float)
        self.hi = self.lo if hi is None else np.asarray(hi, dtype=float)

    # arithmetic -----------------------------------------------------------------------
    def __add__(self, o: Any) -> FloatBoxes:
        if isinstance(o, FloatBoxes):
            return FloatBoxes(self.lo + o.lo, self.hi + o.hi)
        return FloatBoxes(self.lo + o, self.hi + o)

    __radd__ = __add__

    def __neg__(self) -> FloatBoxes:
        return FloatBoxes(-self.hi, -self.lo)

    def __sub__(self, o: Any) -> FloatBoxes:
        neg: Any = -o if isinstance(o, FloatBoxes) else -np.asarray(o, float)
        return self.__add__(neg)

    def __rsub__(self, o: Any) -> FloatBoxes:
        return (-self).__add__(o)

    def __mul__(self, o: Any) -> FloatBoxes:
        if not isinstance(o, FloatBoxes):
            c = np.asarray(o, dtype=float)
            a, b = self.lo * c, self.hi * c
            return FloatBoxes(np.minimum(a, b), np.maximum(a, b))
        p = (self.lo * o.lo, self.lo * o.hi, self.hi * o.lo, self.hi * o.hi)
        lo = np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3]))
        hi = np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))
        bad = np.isnan(lo) | np.isnan(hi)
        if np.any(bad):
            lo = np.where(bad, -_INF, lo)
            hi = np.where(bad, _INF, hi)
        return FloatBoxes(lo, hi)

    __rmul__ = __mul__

    def __truediv__(self, o: Any) -> FloatBoxes:
        if not isinstance(o, FloatBoxes):
            # __mul__ by name: for `self * ndarray` mypy may pick ndarray.__rmul__ (Any)
            return self.__mul__(1.0 / np.asarray(o, dtype=float))
        return self * o.pow_int(-1)

    def __rtruediv__(self, o: Any) -> FloatBoxes:
        return self.pow_int(-1).__mul__(o)

    def pow_int(self, n: int) -> FloatBoxes:
        """x**n for an integer n (even powers are tight; 1/x is (−inf, inf) across 0)."""
        lo, hi = self.lo, self.hi
        if n == 0:
            return FloatBoxes(np.ones_like(lo))
        if n < 0:
            r = self.pow_int(-n)
            zero_in = (r.lo <= 0) & (r.hi >= 0)
            with np.errstate(divide="ignore"):
                return FloatBoxes(np.where(zero_in, -_INF, 1.0 / r.hi),
                                  np.where(zero_in, _INF, 1.0 / r.lo))
        if n % 2 == 1:
            return FloatBoxes(lo**n, hi**n)
        m_lo = np.where((lo <= 0) & (hi >= 0), 0.0, np.minimum(np.abs(lo), np.abs(hi)) ** n)
        return FloatBoxes(m_lo, np.maximum(np.abs(lo), np.abs(hi)) ** n)

    def sin(self) -> FloatBoxes:
        """Enclosure of sin (extrema at π/2 + 2kπ inside the interval are included)."""
        lo, hi = self.lo, self.hi
        slo, shi = np.sin(lo), np.sin(hi)
        out_lo, out_hi = np.minimum(slo, shi), np.maximum(slo, shi)
        with np.errstate(invalid="ignore"):
            k = np.ceil((lo - math.pi / 2) / _TWO_PI)
            out_hi = np.where(math.pi / 2 + _TWO_PI * k <= hi, 1.0, out_hi)
            k = np.ceil((lo + math.pi / 2) / _TWO_PI)
            out_lo = np.where(-math.pi / 2 + _TWO_PI * k <= hi, -1.0, out_lo)
        wide = ~((hi - lo) < _TWO_PI)
        return FloatBoxes(np.where(wide, -1.0, out_lo), np.where(wide, 1.0, out_hi))

    def cos(self) -> FloatBoxes:
        """Return cos x = sin(x + π/2)."""
        return (self + math.pi / 2).sin()

    def sqrt(self) -> FloatBoxes:
        """√x for x ≥ 0 (NaN where the interval reaches below 0)."""
        with np.errstate(invalid="ignore"):
            return FloatBoxes(np.sqrt(self.lo), np.sqrt(self.hi))

    # helpers --------------------------------------------------------------------------
    @property
    def mag(self) -> Array:
        """max(|lo|, |hi|)."""
        return np.maximum(np.abs(self.lo), np.abs(self.hi))  # type: ignore[no-any-return]


# ==== the tree walker ===================================================================

def _arb_const(e: sp.Expr) -> Any:
    if e.is_Integer:
        return arb(int(e))
    if e.is_Rational:
        return arb(int(e.p)) / int(e.q)
    if e.is_Float:
        return arb(float(e))
    if e is sp.pi:
        return arb.pi()
    if e is sp.E:
        return arb(1).exp()
    raise ModelError(f"interval evaluation: unsupported constant {e!r}")


def _float_const(e: sp.Expr) -> float:
    return float(e)


class Program:
    """Enclosures of a list of sympy expressions in float-box or arb arithmetic.

    Parameters
    ----------
    exprs
        The expressions (free symbols must all be given a value at evaluation).
    """

    def __init__(self, exprs: Sequence[sp.Expr]):
        self._aconsts: list[Any] | None = None
        self._rconsts: list[Any] | None = None
        self.replacements, self.reduced = sp.cse([as_expr(e) for e in exprs])
        self._compile()

    def floats(self, env: Mapping[sp.Symbol, Any]) -> list[Any]:
        """Evaluate with `FloatBoxes` (or plain float arrays for point evaluation).

        Parameters
        ----------
        env
            A `FloatBoxes` or float array per free symbol.

        Returns
        -------
        list
            One value per expression (not rigorous).
        """
        return self._exec(env, self._fconsts)

    def arb(self, env: Mapping[sp.Symbol, Any]) -> list[Any]:
        """Evaluate with ``arb`` balls (rigorous).

        Parameters
        ----------
        env
            A ball (or a float, taken exactly) per free symbol.

        Returns
        -------
        list
            One ball per expression.
        """
        if self._aconsts is None:
            self._aconsts = [_arb_const(c) for c in self._consts]
        return self._exec(env, self._aconsts)

    def rounded(self, env: Mapping[sp.Symbol, Any]) -> list[Any]:
        """Evaluate with `RoundedBoxes` (rigorous, vectorized over a batch of boxes).

        Constants that are not floats (π, 1/3) enter as their arb enclosures.

        Parameters
        ----------
        env
            A `RoundedBoxes` (or a float, taken exactly) per free symbol.

        Returns
        -------
        list
            One `RoundedBoxes` (or a constant) per expression.
        """
        if self._rconsts is None:
            self._rconsts = [RoundedBoxes(float(c)) if c.is_Float or c.is_Integer else
                             RoundedBoxes.of_arb(_arb_const(c)) for c in self._consts]
        return self._exec(env, self._rconsts)

    # a flat instruction list: walking sympy trees (hashing every node) cost ~15 µs a node
    def _compile(self) -> None:
        slots: dict[Any, int] = {}
        code: list[tuple[int, int, Any]] = []  # (op, out slot, args)
        consts: list[sp.Expr] = []
        inputs: list[sp.Symbol] = []

        def emit(e: sp.Expr) -> int:
            if e in slots:
                return slots[e]
            if e.is_Number or e is sp.pi or e is sp.E:
                consts.append(e)
                k = len(slots)
                slots[e] = k
                code.append((_CONST, k, len(consts) - 1))
                return k
            if isinstance(e, sp.Symbol):
                k = len(slots)
                slots[e] = k
                inputs.append(e)
                code.append((_INPUT, k, e))
                return k
            if isinstance(e, sp.Add | sp.Mul):
                args = tuple(emit(a) for a in e.args)
                op = _ADD if isinstance(e, sp.Add) else _MUL
            elif isinstance(e, sp.Pow):
                args = (emit(e.base), e.exp)
                op = _POW
            elif isinstance(e, sp.sin):
                args = (emit(e.args[0]),)
                op = _SIN
            elif isinstance(e, sp.cos):
                args = (emit(e.args[0]),)
                op = _COS
            else:
                raise ModelError(f"interval evaluation: unsupported operation "
                                 f"{type(e).__name__} in {e}")
            k = len(slots)
            slots[e] = k
            code.append((op, k, args))
            return k

        for sym, e in self.replacements:
            k = emit(e)
            slots[sym] = k
        self._outputs = [emit(e) for e in self.reduced]
        self._code = code
        self._nslots = len(slots)
        self._consts = consts
        self._fconsts = [float(c) for c in consts]
        self._aconsts = None
        self._rconsts = None

    def _exec(self, env: Mapping[sp.Symbol, Any], consts: list[Any]) -> list[Any]:
        v: list[Any] = [None] * self._nslots
        for op, k, a in self._code:
            if op == _ADD:
                r = v[a[0]]
                for j in a[1:]:
                    r = r + v[j]
            elif op == _MUL:
                r = v[a[0]]
                for j in a[1:]:
                    r = r * v[j]
            elif op == _CONST:
                r = consts[a]
            elif op == _INPUT:
                if a not in env:
                    raise ModelError(f"interval evaluation: no value for the symbol {a}")
                r = env[a]
            elif op == _POW:
                r = _pow(v[a[0]], a[1], _float_const)
            elif op == _SIN:
                r = _sin(v[a[0]])
            else:
                r = _cos(v[a[0]])
            v[k] = r
        return [v[k] for k in self._outputs]


_ADD, _MUL, _POW, _SIN, _COS, _CONST, _INPUT = range(7)


def _sin(x: Any) -> Any:
    if isinstance(x, FloatBoxes | RoundedBoxes | arb):
        return x.sin()
    return np.sin(x)


def _cos(x: Any) -> Any:
    if isinstance(x, FloatBoxes | RoundedBoxes | arb):
        return x.cos()
    return np.cos(x)


def _pow(b: Any, ex: sp.Expr, const: Callable[[sp.Expr], Any]) -> Any:
    if ex.is_Integer:
        n = int(ex)
        if isinstance(b, FloatBoxes | RoundedBoxes):
            return b.pow_int(n)
        if isinstance(b, arb):
            if n >= 0:
                return b**n
            return 1 / (b ** (-n))
        return b**n
    if ex == sp.Rational(1, 2):
        return b.sqrt() if isinstance(b, FloatBoxes | RoundedBoxes | arb) else np.sqrt(b)
    if ex == sp.Rational(-1, 2):
        r = b.sqrt() if isinstance(b, FloatBoxes | RoundedBoxes | arb) else np.sqrt(b)
        return 1 / r
    raise ModelError(f"interval evaluation: unsupported power with exponent {ex}")


# ==== rigorous helpers on arb ===========================================================

def arb_interval(lo: float, hi: float) -> Any:
    """Return the ball enclosing [lo, hi] exactly (float ends are exact binary numbers).

    Parameters
    ----------
    lo, hi
        The ends.

    Returns
    -------
    flint.arb
        A ball containing [lo, hi].
    """
    return arb(lo).union(arb(hi))


def upper(x: Any) -> float:
    """Return a float >= every value of the ball ``x`` (+inf when it is not finite).

    Parameters
    ----------
    x
        A ball.

    Returns
    -------
    float
        The upper bound.
    """
    if not x.is_finite():
        return _INF
    u = x.upper()
    f = float(u)
    if u.is_exact() and arb(f) == u:  # exactly representable: no rounding to cover
        return f
    return math.nextafter(f, _INF)


def lower(x: Any) -> float:
    """Return a float <= every value of the ball ``x`` (−inf when it is not finite).

    Parameters
    ----------
    x
        A ball.

    Returns
    -------
    float
        The lower bound.
    """
    if not x.is_finite():
        return -_INF
    lo = x.lower()
    f = float(lo)
    if lo.is_exact() and arb(f) == lo:
        return f
    return math.nextafter(f, -_INF)


def arb_negative_definite(S: Sequence[Sequence[Any]]) -> bool:
    """Return True only if every symmetric matrix in the interval matrix ``S`` is negative definite.

    Symmetric Gaussian elimination (LDLᵀ) of −S in ball arithmetic: if every
    pivot is a ball of positive numbers, −Sym is positive definite for every
    symmetric Sym whose entries lie in the balls (the pivots of each member lie
    in the computed balls, and a symmetric matrix is positive definite iff all
    its LDLᵀ pivots are positive, Sylvester's criterion in Gauss form).

    Parameters
    ----------
    S
        Square matrix of balls (symmetric members).

    Returns
    -------
    bool
        True when negative definiteness is proved.
    """
    n = len(S)
    A = [[-_common(S[i][j], S[j][i]) if i != j else -S[i][i] for j in range(n)]
         for i in range(n)]
    for k in range(n):
        piv = A[k][k]
        if not piv > 0:
            return False
        for i in range(k + 1, n):
            f = A[i][k] / piv
            for j in range(k + 1, n):
                A[i][j] = A[i][j] - f * A[k][j]
    return True


def _common(a: Any, b: Any) -> Any:
    """Return a ball containing the (symmetric) entry known to lie in both ``a`` and ``b``."""
    return a.intersection(b) if a.overlaps(b) else a.union(b)
