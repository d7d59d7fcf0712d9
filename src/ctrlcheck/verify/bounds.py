"""Certified model constants of Pérez Méndez 2022, §2.6 (properties 2.1-2.13) by branch and bound.

Every constant is the smallest number satisfying its defining inequality over
the whole configuration space (revolute coordinates are periodic; prismatic
ones, and coordinates that enter non-periodically, need a declared position
range). For each constant two numbers are reported:

* a **search** value: the constant evaluated exactly at the best point found
  (for a supremum this is a lower bound on it, for an infimum an upper bound);
* a **guaranteed** bound on the other side, from a second-order Taylor model on
  each box of a branch-and-bound partition:

  - F(q) = F(c) + J(c) δ + R(δ) on the box c ± r, with every entry of R
    enclosed by ½ Σ_jk |∂²F/∂q_j∂q_k|(box) r_j r_k, the Hessian enclosed by
    interval arithmetic on the symbolic derivatives (`_IntervalProgram`);
  - the constants are Φ(F(q)) with Φ convex (λmax, −λmin, spectral norm,
    Euclidean norm, largest |entry|), so Φ of the affine part is convex in δ and
    its maximum over the box is attained at one of the 2^d vertices; Φ is
    1-Lipschitz in the matching norm, so Φ(F) <= max_vertices Φ(F(c) + J δ) + ‖R‖
    (for a symmetric perturbation E with |E| <= R entrywise,
    |λ(A + E) − λ(A)| <= ‖E‖₂ <= ‖R‖₂, Weyl and Perron-Frobenius).

  The overestimate shrinks like the square of the box size, so boxes are split
  (largest one first) until ``(upper − lower) <= gap · max(|upper|, |lower|)``.
  The search runs in floats; the guaranteed end is then re-proved in ``arb`` ball
  arithmetic (python-flint, outward rounding) on the boxes left at the end: F(c),
  ∂F(c) and the Hessian enclosure in balls, λmax bounded by an arb LDLᵀ of μI − A
  (`_arb_upper`). A box is dropped during the search only when its float bound is
  below the best value found by a relative 1e-9 (`DROP_MARGIN`), far beyond the
  rounding of the float evaluation. ``k_C1`` is not re-proved in arb yet: its
  float bound is inflated by a relative 1e-9, and its ``details.arithmetic`` says so.

``k_C1`` (2.24) also needs a supremum over unit vectors:
k_C1 = sup_q sup_{‖x‖=‖y‖=‖z‖=1} zᵀ C(q, x) y = sup_q sup_{‖z‖=1} ‖A(q, z)‖₂
with A(q, z)_ij = Σ_k z_k c_ijk(q) and c_ijk the Christoffel symbols of the
first kind (C(q, x)y)_k = Σ_ij c_ijk x_i y_j (C is always the Christoffel form
here, whatever a ``matrices`` spec prints). The unit sphere of z is split into
cube-face cells; on a cell with corner directions ĉ_i and centre direction d,
the radial projection onto the plane {p·d = 1} is the quadrilateral with
vertices ĉ_i/(ĉ_i·d), and because ‖A(q, ·)‖₂ is convex and homogeneous,
sup over the cell <= max_i ‖A(q, ĉ_i)‖₂ / (ĉ_i·d) (an O(cell²) overestimate).

Misprints in Pérez Méndez 2022, §2.6 met here (documented where they matter):

* (2.19) names the lower bound of M(q) ``α``, the same letter as the constant of
  the Lyapunov function (3.21) and the hyperbolic gain (3.57); here it is
  ``lambda_min_M``.
* (2.21) ``β ≥ n max |m_ij|`` is a bound *on* λmax{M} (and stated for revolute
  robots only); it is reported as ``beta`` next to the certified ``lambda_max_M``.
* (2.22) names the constant k'_M; since M(q) is symmetric positive definite,
  sup ‖M(q) y‖/‖y‖ = sup λmax{M(q)}, so ``k_M`` equals ``lambda_max_M``.
* (2.31) prints ``λMax{g(q)/∂q}`` and (2.32) ``|g_i(q)/∂q_j|`` without the ∂ of
  the numerator; the constant of (2.30)-(2.31) is the Lipschitz constant of g,
  sup ‖∂g/∂q‖₂ (``k_g``), and (2.32)'s n · max |∂g_i/∂q_j| (``k_g_elementwise``)
  is a cruder bound on it (‖A‖₂ <= n max |a_ij|).

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), sec. 2.6, eqs. (2.19)-(2.33).
.. [2] R. Kelly, V. Santibáñez, A. Loría, "Control of Robot Manipulators in Joint
   Space", Springer, 2005, ch. 4 (properties of the dynamic model).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from itertools import product
from typing import Any, Literal

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError
from ctrlcheck.model import Plant
from ctrlcheck.model.derive import SymbolicModel
from ctrlcheck.spec.expr import as_expr

Array = NDArray[np.float64]

#: The constants, in report order, with the equation each comes from.
CONSTANTS: dict[str, str] = {
    "lambda_min_M": "λmin{M} = inf_q λmin{M(q)}, Pérez Méndez 2022, eq. (2.19)",
    "lambda_max_M": "λmax{M} = sup_q λmax{M(q)}, Pérez Méndez 2022, eq. (2.20)",
    "beta": "β = n · max_{i,j,q} |m_ij(q)|, Pérez Méndez 2022, eq. (2.21)",
    "k_M": "k_M = sup_q ‖M(q)‖₂, Pérez Méndez 2022, eq. (2.22)",
    "k_C1": "k_C1 = sup ‖C(q, x) y‖ / (‖x‖ ‖y‖), Pérez Méndez 2022, eq. (2.24)",
    "k_g": "k_g = sup_q ‖∂g/∂q‖₂ (Lipschitz constant of g), Pérez Méndez 2022, eqs. (2.30)-(2.31)",
    "k_g_elementwise": "n · max_{i,j,q} |∂g_i/∂q_j|, Pérez Méndez 2022, eq. (2.32)",
    "k_prime": "k' = sup_q ‖g(q)‖, Pérez Méndez 2022, eq. (2.33)",
}

#: Relative inflation of a guaranteed bound that is not re-proved in arb (k_C1).
ROUNDING = 1e-9
#: Boxes whose float upper bound is below the best value by this relative margin are dropped.
DROP_MARGIN = 1e-9
#: At most this many final boxes are re-proved in arb (else: float + ROUNDING, stated).
ARB_MAX_BOXES = 20_000

ProgressFn = Callable[[str, float, float, float], None]


@dataclass(frozen=True)
class ConstantBound:
    """One certified constant: the search value and the guaranteed bound.

    Attributes
    ----------
    name
        ``lambda_min_M``, ``k_C1``, ...
    lower, upper
        The true constant lies in ``[lower, upper]``. For a supremum ``lower``
        is the search value and ``upper`` the guaranteed bound; for an infimum
        (``lambda_min_M``) the other way round. ``upper = inf`` (``lower =
        -inf`` for an infimum) when no bound exists (see ``unbounded``).
    kind
        ``"sup"`` or ``"inf"``.
    equation
        Where the constant is defined.
    gap
        Achieved relative gap ``(upper − lower) / max(|lower|, |upper|)``.
    converged
        Whether the requested gap was reached within the node budget.
    nodes
        Boxes evaluated.
    at
        Coordinates (and, for ``k_C1``, the direction) of the search value.
    unbounded
        Why there is no guaranteed bound (an unranged prismatic coordinate), else None.
    """

    name: str
    lower: float
    upper: float
    kind: Literal["sup", "inf"]
    equation: str
    gap: float
    converged: bool
    nodes: int
    at: Mapping[str, float] = field(default_factory=dict)
    unbounded: str | None = None
    #: which arithmetic proved the guaranteed end
    arithmetic: str = "float, inflated by a relative 1e-9"

    @property
    def search(self) -> float:
        """The value found by search (attained, up to rounding)."""
        return self.lower if self.kind == "sup" else self.upper

    @property
    def guaranteed(self) -> float:
        """The certified side: an upper bound of a supremum, a lower bound of an infimum."""
        return self.upper if self.kind == "sup" else self.lower

    def to_dict(self) -> dict[str, float | None]:
        """``{"lower": x, "upper": y}`` (infinite values become None)."""
        return {"lower": _finite_or_none(self.lower), "upper": _finite_or_none(self.upper)}

    def details(self) -> dict[str, Any]:
        """Everything else, JSON-ready."""
        return {"kind": self.kind, "equation": self.equation,
                "gap": _finite_or_none(self.gap), "converged": self.converged,
                "nodes": self.nodes, "at": dict(self.at), "unbounded": self.unbounded,
                "arithmetic": self.arithmetic}


@dataclass(frozen=True)
class ModelBounds:
    """The certified constants of one plant."""

    plant: str
    target_gap: float
    constants: Mapping[str, ConstantBound]
    domain: Mapping[str, tuple[float, float] | str]

    def __getitem__(self, name: str) -> ConstantBound:
        return self.constants[name]

    def to_dict(self) -> dict[str, dict[str, float | None]]:
        """``{name: {"lower": x, "upper": y}}`` for every constant computed."""
        return {k: v.to_dict() for k, v in self.constants.items()}


def _finite_or_none(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


# ==== interval arithmetic on sympy expressions ==========================================

Interval = tuple[Any, Any]  # (lo, hi): floats or arrays
_TWO_PI = 2.0 * math.pi
_INF = math.inf


def _isin(lo: Any, hi: Any) -> Interval:
    """Enclosure of sin over [lo, hi] (vectorized)."""
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    slo, shi = np.sin(lo), np.sin(hi)
    out_lo = np.minimum(slo, shi)
    out_hi = np.maximum(slo, shi)
    k = np.ceil((lo - math.pi / 2) / _TWO_PI)
    out_hi = np.where(math.pi / 2 + _TWO_PI * k <= hi, 1.0, out_hi)
    k = np.ceil((lo + math.pi / 2) / _TWO_PI)
    out_lo = np.where(-math.pi / 2 + _TWO_PI * k <= hi, -1.0, out_lo)
    wide = (hi - lo) >= _TWO_PI
    return np.where(wide, -1.0, out_lo), np.where(wide, 1.0, out_hi)


def _imul(a: Interval, b: Interval) -> Interval:
    p = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    lo = np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3]))
    hi = np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))
    bad = np.isnan(lo) | np.isnan(hi)  # 0 · inf: be uninformative (sound)
    if np.any(bad):
        lo = np.where(bad, -_INF, lo)
        hi = np.where(bad, _INF, hi)
    return lo, hi


def _ipow_int(a: Interval, n: int) -> Interval:
    lo, hi = np.asarray(a[0], float), np.asarray(a[1], float)
    if n == 0:
        return np.ones_like(lo), np.ones_like(hi)
    if n < 0:
        r_lo, r_hi = _ipow_int(a, -n)
        zero_in = (r_lo <= 0) & (r_hi >= 0)
        with np.errstate(divide="ignore"):
            inv_lo, inv_hi = 1.0 / r_hi, 1.0 / r_lo
        return np.where(zero_in, -_INF, inv_lo), np.where(zero_in, _INF, inv_hi)
    if n % 2 == 1:
        return lo**n, hi**n
    m_lo = np.where((lo <= 0) & (hi >= 0), 0.0, np.minimum(np.abs(lo), np.abs(hi)) ** n)
    return m_lo, np.maximum(np.abs(lo), np.abs(hi)) ** n


def _monotone(fn: Callable[[Any], Any], a: Interval, *, increasing: bool = True) -> Interval:
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        x, y = fn(a[0]), fn(a[1])
    return (x, y) if increasing else (y, x)


class _IntervalProgram:
    """Interval enclosures of a list of sympy expressions (vectorized over boxes).

    The expressions are reduced with `sympy.cse` once; every evaluation walks
    the reduced trees with numpy arrays of interval ends. Anything the
    evaluator does not know encloses as (−inf, inf), which is sound.
    """

    def __init__(self, exprs: Sequence[sp.Expr]):
        self.replacements, self.reduced = sp.cse(list(exprs))

    def __call__(self, env: Mapping[sp.Symbol, Interval]) -> list[Interval]:
        """Enclose every expression; ``env`` maps each free symbol to an interval."""
        memo: dict[Any, Interval] = dict(env)
        for sym, e in self.replacements:
            memo[sym] = self._eval(e, memo)
        return [self._eval(e, memo) for e in self.reduced]

    def _eval(self, e: sp.Expr, memo: dict[Any, Interval]) -> Interval:
        if e in memo:
            return memo[e]
        r = self._eval_new(e, memo)
        memo[e] = r
        return r

    def _eval_new(self, e: sp.Expr, memo: dict[Any, Interval]) -> Interval:
        if e.is_Number:
            v = float(e)
            return v, v
        if isinstance(e, sp.Symbol):
            raise ModelError(f"interval evaluation: no value for the symbol {e}")
        if isinstance(e, sp.Add):
            lo: Any = 0.0
            hi: Any = 0.0
            for a in e.args:
                alo, ahi = self._eval(a, memo)
                lo, hi = lo + alo, hi + ahi
            return lo, hi
        if isinstance(e, sp.Mul):
            acc: Interval = (1.0, 1.0)
            for a in e.args:
                if a.is_Number:
                    c = float(a)
                    acc = (acc[0] * c, acc[1] * c) if c >= 0 else (acc[1] * c, acc[0] * c)
                else:
                    acc = _imul(acc, self._eval(a, memo))
            return acc
        if isinstance(e, sp.Pow):
            base = self._eval(e.base, memo)
            ex = e.exp
            if ex.is_Integer:
                return _ipow_int(base, int(ex))
            if ex.is_Number:
                p = float(ex)
                lo_b = np.asarray(base[0], float)
                ok = lo_b > 0 if p < 0 else lo_b >= 0
                with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                    a = np.maximum(lo_b, 0.0) ** p
                    b = np.maximum(np.asarray(base[1], float), 0.0) ** p
                lo_o, hi_o = (a, b) if p > 0 else (b, a)
                return np.where(ok, lo_o, -_INF), np.where(ok, hi_o, _INF)
            return -_INF, _INF
        if isinstance(e, sp.sin | sp.cos):
            alo, ahi = self._eval(e.args[0], memo)
            if isinstance(e, sp.cos):
                alo, ahi = alo + math.pi / 2, ahi + math.pi / 2
            return _isin(alo, ahi)
        if isinstance(e, sp.exp):
            return _monotone(np.exp, self._eval(e.args[0], memo))
        if isinstance(e, sp.tanh):
            return _monotone(np.tanh, self._eval(e.args[0], memo))
        if isinstance(e, sp.sinh):
            return _monotone(np.sinh, self._eval(e.args[0], memo))
        if isinstance(e, sp.atan):
            return _monotone(np.arctan, self._eval(e.args[0], memo))
        if isinstance(e, sp.log):
            a = self._eval(e.args[0], memo)
            lo_a = np.asarray(a[0], float)
            with np.errstate(invalid="ignore", divide="ignore"):
                r = np.log(np.maximum(lo_a, 0.0)), np.log(np.asarray(a[1], float))
            return np.where(lo_a > 0, r[0], -_INF), r[1]
        if isinstance(e, sp.cosh):
            a = self._eval(e.args[0], memo)
            m = _ipow_int(a, 2)  # cosh is even and increasing in x²
            return np.cosh(np.sqrt(m[0])), np.cosh(np.sqrt(m[1]))
        if isinstance(e, sp.Abs):
            a = self._eval(e.args[0], memo)
            m = _ipow_int(a, 2)
            return np.sqrt(m[0]), np.sqrt(m[1])
        return -_INF, _INF


def _mag(iv: Interval) -> Array:
    m = np.maximum(np.abs(np.asarray(iv[0], float)), np.abs(np.asarray(iv[1], float)))
    return np.where(np.isfinite(m), m, _INF)


# ==== Taylor models of the model functions ===============================================

@dataclass
class _Target:
    """A vector of model functions F(q) (flattened), its derivatives and their enclosures."""

    name: str
    exprs: list[sp.Expr]
    dims: list[int]  # indices of the coordinates F depends on
    value: Callable[..., Any]
    grad: Callable[..., Any]
    hess: _IntervalProgram
    pairs: list[tuple[int, int]]  # (a, b) index pairs into dims, a <= b, for `hess`
    qsyms: list[sp.Symbol]  # the coordinates of `dims`
    psyms: list[sp.Symbol]  # base parameters, in `Plant.parameter_vector` order
    slack: Array  # |true F − F| <= slack everywhere (split-off float residues)


def _lambdify(args: Sequence[sp.Symbol], exprs: Sequence[sp.Expr]) -> Callable[..., Any]:
    return sp.lambdify(list(args), list(exprs), modules="numpy", cse=True)  # type: ignore[no-any-return]


def _stack(values: Sequence[Any], batch: int) -> Array:
    return np.stack([np.broadcast_to(np.asarray(v, dtype=float), (batch,)) for v in values],
                    axis=-1)


def _entry_target(prep: _Prepared, tname: str, entry: int) -> _Target:
    key = f"{tname}[{entry}]"
    if key not in prep._targets:
        full = prep.target(tname)
        e = full.exprs[entry]
        qd = [s for s in prep.q if s in e.free_symbols]
        dims = [prep.q.index(s) for s in qd]
        pairs = [(a, b) for a in range(len(dims)) for b in range(a, len(dims))]
        args = qd + prep.params
        grads = [sp.diff(e, s) for s in qd]
        hess = [sp.diff(e, qd[a], qd[b]) for a, b in pairs]
        prep._targets[key] = _Target(key, [e], dims, _lambdify(args, [e]),
                                     _lambdify(args, grads) if grads else (lambda *a: []),
                                     _IntervalProgram(hess), pairs, qd, list(prep.params),
                                     full.slack[entry:entry + 1])
    return prep._targets[key]


class _Prepared:
    """Symbolic pieces of one `SymbolicModel` (shared by plants that differ only in parameters)."""

    def __init__(self, sym: SymbolicModel):
        self.sym = sym
        self.q = list(sym.q)
        self.params = list(sym.params)
        self.n = len(self.q)
        self._targets: dict[str, _Target] = {}
        self._mats: dict[str, sp.Matrix] | None = None
        self._slack: dict[str, Array] = {}

    def matrices(self) -> dict[str, sp.Matrix]:
        if self._mats is not None:
            return self._mats
        sym = self.sym
        n = self.n
        M = sp.Matrix(sym.M)
        for a in sym.actuators:  # reflected rotor inertia r² Jm adds to M (Alvarado, Campa & Ollervides, eq. (10))
            i = list(sym.coordinates).index(a.coordinate)
            M[i, i] = M[i, i] + a.inertia
        M = M.applyfunc(lambda e: _canonical(e, self.q))
        g = sp.Matrix(sym.g).applyfunc(lambda e: _canonical(e, self.q))
        # float residues of the derivation (terms ~1e-19 that should cancel) are split off;
        # their derivatives are bounded and carried as a slack, so nothing is lost
        M, Md = _split_tiny(M, self.q)
        g, gd = _split_tiny(g, self.q)
        qv = sp.Matrix(self.q)

        def christoffel(Mx: sp.Matrix) -> sp.Matrix:
            dM = [Mx.diff(s) for s in self.q]
            gam = []
            for i in range(n):  # c_ijk, flattened as [i, j, k]
                for j in range(n):
                    for k in range(n):
                        gam.append(sp.expand(sp.Rational(1, 2) *
                                             (dM[i][k, j] + dM[j][k, i] - dM[k][i, j])))
            return sp.Matrix(gam)

        self._mats = {"M": M, "g": g, "dg": g.jacobian(qv).applyfunc(sp.expand),
                      "Gamma": christoffel(M)}
        self._slack = {"M": _trig_sup(Md), "g": _trig_sup(gd),
                       "dg": _trig_sup(gd.jacobian(qv).applyfunc(sp.expand)),
                       "Gamma": _trig_sup(christoffel(Md))}
        return self._mats

    def target(self, name: str) -> _Target:
        if name not in self._targets:
            mats = self.matrices()
            exprs = list(mats[name])
            free = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
            dims = [i for i, s in enumerate(self.q) if s in free]
            qd = [self.q[i] for i in dims]
            args = qd + self.params
            grads = [sp.diff(e, s) for e in exprs for s in qd]
            pairs = [(a, b) for a in range(len(dims)) for b in range(a, len(dims))]
            hess = [sp.diff(e, qd[a], qd[b]) for e in exprs for a, b in pairs]
            self._targets[name] = _Target(name, exprs, dims, _lambdify(args, exprs),
                                          _lambdify(args, grads) if grads else
                                          (lambda *a: []), _IntervalProgram(hess), pairs,
                                          qd, list(self.params), self._slack[name])
        return self._targets[name]


def _rational(e: sp.Expr) -> sp.Expr:
    """Floats (YAML numbers) as the exact decimals written, so cancellations are exact."""
    floats = e.atoms(sp.Float)
    return e.xreplace({f: sp.Rational(repr(float(f))) for f in floats}) if floats else e


def _canonical(e: sp.Expr, q: Sequence[sp.Symbol]) -> sp.Expr:
    """Normal form of a trigonometric polynomial modulo sin²qᵢ + cos²qᵢ = 1.

    sin/cos of sums are expanded, every cos²qᵢ is replaced by 1 − sin²qᵢ, so
    each monomial has cos-degree <= 1 in each coordinate. The normal form is
    unique, so a coordinate that cancels (e.g. q1 in M(q) of a serial arm whose
    symbolic entries keep sin²q1 + cos²q1) disappears from the expression, and
    the search runs in fewer dimensions. Expressions that are not polynomial in
    sin qᵢ, cos qᵢ (and the other symbols) are returned unchanged.
    """
    e = _rational(e)
    try:
        e1 = sp.expand(sp.expand_trig(e))
        S = [sp.Dummy(f"s{i}") for i in range(len(q))]
        Cs = [sp.Dummy(f"c{i}") for i in range(len(q))]
        rep: dict[sp.Expr, sp.Expr] = {}
        for qi, si, ci in zip(q, S, Cs, strict=True):
            rep[sp.sin(qi)] = si
            rep[sp.cos(qi)] = ci
        e2 = e1.xreplace(rep)
        P = sp.Poly(e2, *Cs, *S)
    except (sp.PolynomialError, sp.CoercionFailed, RecursionError):  # pragma: no cover
        return e
    n = len(q)
    out = sp.Integer(0)
    for mon, coef in P.terms():
        term = coef
        for i in range(n):
            a, b = mon[i], mon[n + i]
            term *= Cs[i] ** (a % 2) * (1 - S[i] ** 2) ** (a // 2) * S[i] ** b
        out += term
    back: dict[sp.Expr, sp.Expr] = {}
    for qi, si, ci in zip(q, S, Cs, strict=True):
        back[si] = sp.sin(qi)
        back[ci] = sp.cos(qi)
    return sp.expand(out).xreplace(back)


#: Terms whose numeric coefficient is below this fraction of the largest one are residues.
_TINY = 1e-13


def _coeff(t: sp.Expr) -> tuple[float | None, sp.Expr]:
    """A term as (numeric factor, rest); the numeric factor collects every symbol-free factor."""
    num, rest = [], []
    for f in sp.Mul.make_args(t):
        (rest if f.free_symbols else num).append(f)
    try:
        c = float(sp.Mul(*num))
    except TypeError:
        return None, t
    return c, sp.Mul(*rest)


def _split_tiny(Mx: sp.Matrix, q: Sequence[sp.Symbol]) -> tuple[sp.Matrix, sp.Matrix]:
    """Split off terms c·(product of sin/cos of q) with |c| < 1e-13 · max |coefficient|."""
    coefs = [abs(c) for e in Mx for t in sp.Add.make_args(e)
             if (c := _coeff(t)[0]) is not None]
    thr = _TINY * max(coefs, default=0.0)
    qs = set(q)
    kept, dropped = [], []
    for e in Mx:
        k, d = [], []
        for t in sp.Add.make_args(e):
            c, rest = _coeff(t)
            if c is not None and abs(c) < thr and _pure_trig(rest, qs):
                d.append(t)
            else:
                k.append(t)
        kept.append(sp.Add(*k))
        dropped.append(sp.Add(*d))
    return (sp.Matrix(Mx.rows, Mx.cols, kept), sp.Matrix(Mx.rows, Mx.cols, dropped))


def _pure_trig(e: sp.Expr, qs: set[sp.Symbol]) -> bool:
    """A product of nonnegative integer powers of sin/cos of single coordinates (|e| <= 1)."""
    for f in sp.Mul.make_args(e):
        if f == 1:
            continue
        base, ex = f.as_base_exp()
        if not (ex.is_Integer and int(ex) >= 0):
            return False
        if not (isinstance(base, sp.sin | sp.cos) and base.args[0] in qs):
            return False
    return True


def _trig_sup(Mx: sp.Matrix) -> Array:
    """Σ |c| over the terms c·(sin/cos products) of each entry: a bound on |entry| for all q."""
    out = []
    for e in Mx:
        tot = 0.0
        for t in sp.Add.make_args(sp.expand(e)):
            if t == 0:
                continue
            c, rest = _coeff(t)
            if c is None or not _pure_trig(rest, set(rest.free_symbols)):
                return np.full(len(Mx), _INF)  # pragma: no cover - derivatives stay trig
            tot += abs(c)
        out.append(tot)
    return np.array(out, dtype=float)


_PREPARED: dict[int, _Prepared] = {}


def _prepared(plant: Plant) -> _Prepared:
    sym = plant.symbolic
    p = _PREPARED.get(id(sym))
    if p is None or p.sym is not sym:
        p = _Prepared(sym)
        _PREPARED[id(sym)] = p
    return p


@dataclass
class _Taylor:
    """F(c), J(c) and the entrywise remainder enclosure R on a batch of boxes."""

    F: Array  # (B, m)
    J: Array  # (B, m, d)
    R: Array  # (B, m), |F(q) − F(c) − J(c)(q − c)| <= R on the box


def _taylor(t: _Target, p: Array, c: Array, r: Array) -> _Taylor:
    """Second-order Taylor model of target ``t`` on boxes ``c ± r`` (only t.dims columns)."""
    B, d = c.shape
    m = len(t.exprs)
    cols = [c[:, a] for a in range(d)]
    pv = list(p)
    F = _stack(t.value(*cols, *pv), B) if m else np.zeros((B, 0))
    if d == 0:
        return _Taylor(F, np.zeros((B, m, 0)), np.broadcast_to(t.slack, (B, m)).copy())
    J = _stack(t.grad(*cols, *pv), B).reshape(B, m, d)
    env: dict[sp.Symbol, Interval] = {}
    for a, s in enumerate(t.qsyms):
        env[s] = (c[:, a] - r[:, a], c[:, a] + r[:, a])
    for s, v in zip(t.psyms, pv, strict=True):
        env[s] = (v, v)
    encl = t.hess(env)
    H = np.stack([np.broadcast_to(_mag(iv), (B,)) for iv in encl], axis=-1)
    H = H.reshape(B, m, len(t.pairs))
    R = np.zeros((B, m))
    for k, (a, b) in enumerate(t.pairs):
        w = r[:, a] * r[:, b] * (0.5 if a == b else 1.0)  # ½ Σ_ab H_ab r_a r_b, symmetric
        R += H[:, :, k] * w[:, None]
    R = np.where(np.isfinite(R), R + t.slack[None, :], _INF)
    return _Taylor(F, J, R)


def _vertices(d: int) -> Array:
    """The 2^d sign patterns (a single empty one for d = 0)."""
    if d == 0:
        return np.zeros((1, 0))
    return np.array(list(product((-1.0, 1.0), repeat=d)), dtype=float)


# ==== Φ: convex functions of F ============================================================

def _phi(kind: str, A: Array, n: int) -> Array:
    """Φ(F) on the last axis of A (flattened F)."""
    if kind == "lam_max":
        S = A.reshape(A.shape[:-1] + (n, n))
        return np.linalg.eigvalsh(0.5 * (S + np.swapaxes(S, -1, -2)))[..., -1]  # type: ignore[no-any-return]
    if kind == "neg_lam_min":
        S = A.reshape(A.shape[:-1] + (n, n))
        return -np.linalg.eigvalsh(0.5 * (S + np.swapaxes(S, -1, -2)))[..., 0]  # type: ignore[no-any-return]
    if kind == "spec_norm":
        S = A.reshape(A.shape[:-1] + (n, n))
        return np.linalg.norm(S, ord=2, axis=(-2, -1))  # type: ignore[no-any-return]
    if kind == "norm2":
        return np.linalg.norm(A, axis=-1)  # type: ignore[no-any-return]
    if kind == "max_abs":
        return np.abs(A).max(axis=-1)  # type: ignore[no-any-return]
    raise ValueError(kind)


def _phi_remainder(kind: str, R: Array, n: int) -> Array:
    """A bound on Φ(A + E) − Φ(A) for |E| <= R entrywise."""
    if kind in ("lam_max", "neg_lam_min", "spec_norm"):
        S = R.reshape(R.shape[:-1] + (n, n))
        if not np.all(np.isfinite(S)):
            out = np.full(S.shape[:-2], _INF)
            ok = np.all(np.isfinite(S), axis=(-2, -1))
            if np.any(ok):
                out[ok] = np.linalg.norm(S[ok], ord=2, axis=(-2, -1))
            return out
        return np.linalg.norm(S, ord=2, axis=(-2, -1))  # type: ignore[no-any-return]
    if kind == "norm2":
        return np.linalg.norm(R, axis=-1)  # type: ignore[no-any-return]
    raise ValueError(kind)


# ==== branch and bound ====================================================================

@dataclass
class _Result:
    lower: float  # best value found (of the maximized function)
    upper: float  # guaranteed
    nodes: int
    converged: bool
    at: Array
    at_extra: Array | None = None
    #: the boxes left at the end (centres, half-widths, tags, float upper bounds)
    final: tuple[Array, Array, Array, Array] | None = None


def _gap(lo: float, hi: float) -> float:
    if hi == lo:
        return 0.0
    scale = max(abs(lo), abs(hi))
    return (hi - lo) / scale if scale > 0 else math.inf


def _branch_and_bound(
    evaluate: Callable[[Array, Array, Array], tuple[Array, Array, Array]],
    centers: Array,
    halfwidths: Array,
    tags: Array,
    scales: Array,
    *,
    gap: float,
    max_nodes: int,
    time_limit: float | None,
    report: Callable[[float, float], None] | None,
) -> _Result:
    """Maximize over a union of boxes; ``evaluate(c, r, tags) -> (ub, lb, lb_point)``.

    Best-first: the boxes with the largest upper bound are split in half along
    their widest (scaled) side until the gap is reached or the budget is spent.
    Boxes whose upper bound is below the best value found are dropped.
    """
    t0 = time.monotonic()
    ub, lb, pts = evaluate(centers, halfwidths, tags)
    nodes = len(ub)
    best = int(np.argmax(lb))
    best_lb, best_pt = float(lb[best]), pts[best].copy()
    C, R, T, U = centers, halfwidths, tags, ub
    converged = False
    while True:
        # a box is dropped only when its float bound is below the best value by a relative
        # DROP_MARGIN, far beyond the rounding of these float evaluations (~1e-14), so the
        # boxes left at the end carry the guaranteed end (re-proved in arb, `_arb_upper`)
        keep = U >= best_lb - DROP_MARGIN * abs(best_lb) - 1e-300
        C, R, T, U = C[keep], R[keep], T[keep], U[keep]
        top = float(U.max()) if len(U) else best_lb
        top = max(top, best_lb)
        if report is not None:
            report(best_lb, top)
        if top - best_lb <= gap * max(abs(top), abs(best_lb)):
            converged = True
            break
        if nodes >= max_nodes or (time_limit is not None and time.monotonic() - t0 > time_limit):
            break
        k = min(len(U), max(32, len(U) // 16))
        idx = np.argpartition(-U, k - 1)[:k] if k < len(U) else np.arange(len(U))
        sc, sr, st = C[idx], R[idx], T[idx]
        dim = np.argmax(sr * scales[None, :], axis=1)
        rows = np.arange(k)
        half = sr[rows, dim] / 2
        r_new = sr.copy()
        r_new[rows, dim] = half
        c1, c2 = sc.copy(), sc.copy()
        c1[rows, dim] -= half
        c2[rows, dim] += half
        cc = np.concatenate([c1, c2])
        rr = np.concatenate([r_new, r_new])
        tt = np.concatenate([st, st])
        nub, nlb, npts = evaluate(cc, rr, tt)
        nodes += len(nub)
        j = int(np.argmax(nlb))
        if nlb[j] > best_lb:
            best_lb, best_pt = float(nlb[j]), npts[j].copy()
        mask = np.ones(len(U), dtype=bool)
        mask[idx] = False
        C = np.concatenate([C[mask], cc])
        R = np.concatenate([R[mask], rr])
        T = np.concatenate([T[mask], tt])
        U = np.concatenate([U[mask], nub])
    return _Result(best_lb, top, nodes, converged, best_pt, None, (C, R, T, U))


# ==== domains =============================================================================

def _periodic_in(e: sp.Expr, s: sp.Symbol) -> bool:
    """True when ``e`` is 2π-periodic in ``s`` because s enters only as sin/cos(k s + ...)."""
    if s not in e.free_symbols:
        return True
    if isinstance(e, sp.sin | sp.cos):
        arg = e.args[0]
        k = sp.diff(arg, s)
        return bool(k.is_Integer) and s not in (arg - k * s).free_symbols
    if isinstance(e, sp.Symbol):
        return False
    return all(_periodic_in(a, s) for a in e.args)


def _domains(plant: Plant, prep: _Prepared) -> list[tuple[float, float, bool] | None]:
    """Per coordinate: (lo, hi, periodic) or None when it has no bounded domain."""
    sym = plant.symbolic
    subs = dict(zip(sym.params, plant.parameter_vector, strict=True))
    mats = prep.matrices()
    every = [e for m in mats.values() for e in m]
    out: list[tuple[float, float, bool] | None] = []
    for i, s in enumerate(prep.q):
        typ = sym.joint_types[i] if i < len(sym.joint_types) else "revolute"
        lim = sym.position_limits[i] if i < len(sym.position_limits) else None
        periodic = typ == "revolute" and all(_periodic_in(e, s) for e in every)
        if periodic and lim is not None:  # a revolute joint's declared range is searched
            lo, hi = (float(as_expr(b).subs(subs)) for b in lim)
            if hi - lo < 2 * math.pi:
                out.append((lo, hi, False))
                continue
        if periodic:
            out.append((-math.pi, math.pi, True))
        elif lim is not None:
            lo, hi = (float(as_expr(b).subs(subs)) for b in lim)
            out.append((lo, hi, False))
        else:
            out.append(None)
    return out


def domain_description(plant: Plant) -> dict[str, tuple[float, float] | str]:
    """How each coordinate is searched: its interval, or why it is unbounded."""
    if plant.chain is not None:
        from ctrlcheck.verify.chain_bounds import chain_domains

        return dict(zip(plant.coordinates, chain_domains(plant), strict=True))
    prep = _prepared(plant)
    out: dict[str, tuple[float, float] | str] = {}
    for c, dom in zip(plant.coordinates, _domains(plant, prep), strict=True):
        if dom is None:
            out[c] = "unbounded (declare limits.position)"
        else:
            out[c] = (dom[0], dom[1])
    return out


# ==== the constants ======================================================================

_PHI = {
    "lambda_min_M": ("M", "neg_lam_min", "inf"),
    "lambda_max_M": ("M", "lam_max", "sup"),
    "beta": ("M", "max_abs", "sup"),
    "k_M": ("M", "lam_max", "sup"),
    "k_g": ("dg", "spec_norm", "sup"),
    "k_g_elementwise": ("dg", "max_abs", "sup"),
    "k_prime": ("g", "norm2", "sup"),
}


def certified_bounds(
    plant: Plant,
    *,
    gap: float = 1e-3,
    names: Sequence[str] | None = None,
    progress: ProgressFn | None = None,
    max_nodes: int = 400_000,
    time_limit: float | None = None,
) -> ModelBounds:
    """Certified model constants of Pérez Méndez 2022, §2.6 (see the module docstring).

    Parameters
    ----------
    plant
        An unconstrained mechanical plant (``serial_dh``, ``lagrangian`` without
        constraints, ``matrices``). The inertia includes reflected actuator
        inertia r² Jm, as in the closed loop.
    gap
        Requested relative gap between the search value and the guaranteed bound.
    names
        Constants to compute (default: all of `CONSTANTS`).
    progress
        Called as ``progress(name, lower, upper, fraction_done)`` while a constant
        is refined.
    max_nodes, time_limit
        Budget per constant; when it runs out the achieved gap is reported with
        ``converged = False`` (the bounds are still valid). The default budget is work
        (boxes) only, so the result does not depend on the machine's load; a time limit
        in seconds makes it load-dependent.

    Returns
    -------
    ModelBounds

    Raises
    ------
    ModelError
        For a constrained plant (its reduced M̄ has no closed form to bound).
    """
    if plant.constrained:
        raise ModelError(f"{plant.name}: certified bounds need an unconstrained model; "
                         "this one is reduced through holonomic constraints")
    if not gap > 0:
        raise ModelError(f"the requested gap must be > 0 (got {gap})")
    wanted = list(names) if names is not None else list(CONSTANTS)
    if plant.chain is not None:  # no symbolic model: searched values, honestly unbounded
        from ctrlcheck.verify.chain_bounds import chain_domains, searched_constants

        for name in wanted:
            if name not in CONSTANTS:
                raise ModelError(f"unknown constant {name!r}; known: {list(CONSTANTS)}")
        return ModelBounds(plant.name, gap, searched_constants(plant, wanted, CONSTANTS, gap=gap),
                           dict(zip(plant.coordinates, chain_domains(plant), strict=True)))
    prep = _prepared(plant)
    doms = _domains(plant, prep)
    out: dict[str, ConstantBound] = {}
    cache: dict[str, ConstantBound] = {}
    for name in wanted:
        if name not in CONSTANTS:
            raise ModelError(f"unknown constant {name!r}; known: {list(CONSTANTS)}")
        if name == "k_M" and "lambda_max_M" in cache:
            out[name] = _renamed(cache["lambda_max_M"], "k_M")
            continue
        if name == "lambda_max_M" and "k_M" in cache:
            out[name] = _renamed(cache["k_M"], "lambda_max_M")
            continue
        rep = _reporter(progress, name, gap)
        if name == "k_C1":
            b = _bound_kc1(plant, prep, doms, gap=gap, max_nodes=max_nodes,
                           time_limit=time_limit, report=rep)
        else:
            b = _bound_phi(plant, prep, doms, name, gap=gap, max_nodes=max_nodes,
                           time_limit=time_limit, report=rep)
        cache[name] = b
        out[name] = b
    desc: dict[str, tuple[float, float] | str] = {}
    for c, dom in zip(plant.coordinates, doms, strict=True):
        desc[c] = "unbounded" if dom is None else (dom[0], dom[1])
    return ModelBounds(plant.name, gap, out, desc)


def gravity_sup(plant: Plant, *, gap: float = 1e-3, max_nodes: int = 100_000,
                time_limit: float | None = None) -> list[ConstantBound]:
    """sup_q |g_i(q)| for each coordinate i (the largest gravity torque on joint i).

    Same certified branch and bound as `certified_bounds` (a bound on each entry
    of the vector whose norm is k' of (2.33)). Names are ``g_max_<coordinate>``.
    """
    if plant.constrained:
        raise ModelError(f"{plant.name}: certified bounds need an unconstrained model")
    if plant.chain is not None:
        return _chain_gravity_sup(plant)
    prep = _prepared(plant)
    doms = _domains(plant, prep)
    out = []
    for i, c in enumerate(plant.coordinates):
        out.append(_bound_phi(plant, prep, doms, "k_prime", gap=gap, max_nodes=max_nodes,
                              time_limit=time_limit, report=None, entry=i,
                              label=f"g_max_{c}"))
    return out


def _chain_gravity_sup(plant: Plant) -> list[ConstantBound]:
    """Searched sup |g_i| of a chain plant (no guaranteed bound; see `chain_bounds`)."""
    from ctrlcheck.verify.chain_bounds import SAMPLES, chain_domains

    doms = chain_domains(plant)
    lo, hi = np.array([d[0] for d in doms]), np.array([d[1] for d in doms])
    Q = lo + (hi - lo) * np.random.default_rng(0).uniform(size=(SAMPLES, plant.n))
    G = np.abs(np.array([plant.g(q) for q in Q]))
    out = []
    for i, c in enumerate(plant.coordinates):
        k = int(np.argmax(G[:, i]))
        out.append(ConstantBound(
            f"g_max_{c}", float(G[k, i]), math.inf, "sup", CONSTANTS["k_prime"], math.inf,
            False, SAMPLES, dict(zip(plant.coordinates, Q[k].tolist(), strict=True)),
            "no guaranteed bound (numeric Pinocchio model): searched value only"))
    return out


def _renamed(b: ConstantBound, name: str) -> ConstantBound:
    return ConstantBound(name, b.lower, b.upper, b.kind, CONSTANTS[name], b.gap, b.converged,
                         b.nodes, b.at, b.unbounded, b.arithmetic)


def _reporter(progress: ProgressFn | None, name: str, target: float
              ) -> Callable[[float, float], None] | None:
    if progress is None:
        return None
    first: list[float] = []

    def rep(lo: float, hi: float) -> None:
        g = _gap(lo, hi)
        if not first:
            first.append(max(g, target * 1.0001))
        g0 = first[0]
        if g <= target or not math.isfinite(g):
            frac = 1.0 if g <= target else 0.0
        else:
            frac = max(0.0, min(1.0, math.log(g0 / g) / math.log(g0 / target)))
        progress(name, lo, hi, frac)

    return rep


def _initial_boxes(doms: list[tuple[float, float, bool]], splits: int) -> tuple[Array, Array]:
    d = len(doms)
    if d == 0:
        return np.zeros((1, 0)), np.zeros((1, 0))
    per = []
    for lo, hi, _ in doms:
        w = (hi - lo) / splits
        per.append([(lo + (k + 0.5) * w, w / 2) for k in range(splits)])
    cs, rs = [], []
    for combo in product(*per):
        cs.append([c for c, _ in combo])
        rs.append([r for _, r in combo])
    return np.array(cs, dtype=float), np.array(rs, dtype=float)


def _scales(doms: list[tuple[float, float, bool]]) -> Array:
    """Weights making widths comparable: radians for periodic, range → 2π for ranged."""
    return np.array([1.0 if per else _TWO_PI / max(hi - lo, 1e-300) for lo, hi, per in doms])


def _unbounded(plant: Plant, name: str, kind: str, missing: list[str]) -> ConstantBound:
    reason = (f"coordinate(s) {', '.join(missing)} enter {name} and have no bounded domain "
              "(a prismatic or non-periodic coordinate needs limits.position)")
    lo, hi = (-math.inf, math.nan) if kind == "inf" else (math.nan, math.inf)
    return ConstantBound(name, lo, hi, kind, CONSTANTS[name], math.inf, False, 0, {}, reason)


def _sample_search(values: Callable[[Array], Array], d: int, rng: np.random.Generator
                   ) -> tuple[float, Array]:
    pts = rng.uniform(-1.0, 1.0, size=(512, d))
    v = values(pts)
    i = int(np.argmax(v))
    return float(v[i]), pts[i]


def _bound_phi(plant: Plant, prep: _Prepared, doms: list[Any], name: str, *, gap: float,
               max_nodes: int, time_limit: float | None,
               report: Callable[[float, float], None] | None, entry: int | None = None,
               label: str | None = None) -> ConstantBound:
    tname, kind, sense = _PHI[name]
    t = prep.target(tname)
    if entry is not None:  # one entry of the target: sup |F_entry| (kind max_abs)
        t = _entry_target(prep, tname, entry)
        kind = "max_abs"
    n = prep.n
    p = plant.parameter_vector
    factor = float(n) if name in ("beta", "k_g_elementwise") else 1.0
    missing = [plant.coordinates[i] for i in t.dims if doms[i] is None]
    if missing:
        b = _unbounded(plant, name, sense, missing)
        # still report a search value over ±1 around 0 in the missing coordinates
        rng = np.random.default_rng(0)

        def vals(pts: Array) -> Array:
            c = np.array([[pt[k] if doms[i] is None else
                           0.5 * (doms[i][0] + doms[i][1]) for k, i in enumerate(t.dims)]
                          for pt in pts])
            tay = _taylor(t, p, c, np.zeros_like(c))
            return _phi(kind, tay.F, n)

        v, _ = _sample_search(vals, len(t.dims), rng)
        v *= factor
        if sense == "inf":
            return ConstantBound(name, -math.inf, -v, "inf", b.equation, math.inf, False, 512,
                                 {}, b.unbounded)
        return ConstantBound(name, v, math.inf, "sup", b.equation, math.inf, False, 512, {},
                             b.unbounded)
    sub = [doms[i] for i in t.dims]
    d = len(sub)
    verts = _vertices(d)
    slack = float(t.slack.sum())  # >= Φ(F_true) − Φ(F) for every Φ used here
    shown = report
    if report is not None:  # report the constant itself, not the maximized function

        def shown_fn(lo: float, hi: float) -> None:
            assert report is not None
            lo, hi = lo * factor, hi * factor
            report(*((-hi, -lo) if sense == "inf" else (lo, hi)))

        shown = shown_fn

    def evaluate(c: Array, r: Array, tags: Array) -> tuple[Array, Array, Array]:
        tay = _taylor(t, p, c, r)
        lb = _phi(kind, tay.F, n) - slack
        if d == 0:
            return lb.copy(), lb, c
        aff = tay.F[:, None, :] + np.einsum("bmd,vd,bd->bvm", tay.J, verts, r)
        top = _phi(kind, aff, n).max(axis=1)
        if kind == "max_abs":
            ub = (np.abs(aff) + tay.R[:, None, :]).max(axis=(1, 2))
        else:
            ub = top + _phi_remainder(kind, tay.R, n)
        return np.maximum(ub, lb), lb, c

    c0, r0 = _initial_boxes(sub, 4)
    res = _branch_and_bound(evaluate, c0, r0, np.zeros(len(c0), dtype=int), _scales(sub),
                            gap=gap, max_nodes=max_nodes, time_limit=time_limit, report=shown)
    at = {plant.coordinates[i]: float(res.at[k]) for k, i in enumerate(t.dims)}
    rig = _arb_upper(t, p, kind, n, res, slack)
    if rig is not None:
        top, arithmetic = rig
        hi = max(top, res.lower) * factor
        lo = res.lower * factor
    else:
        lo, hi = res.lower * factor, res.upper * factor
        hi = hi + ROUNDING * abs(hi)
        arithmetic = ROUNDED_FLOATS
    if sense == "inf":
        lo, hi = -hi, -lo
    eq = CONSTANTS[name] if label is None else f"sup_q |g_i(q)| ({label})"
    return ConstantBound(label or name, lo, hi, sense, eq, _gap(lo, hi), res.converged,
                         res.nodes, at, arithmetic=arithmetic)


ROUNDED_FLOATS = "float Taylor models, guaranteed end inflated by a relative 1e-9 (not in arb)"


def _arb_programs(t: _Target) -> tuple[Any, Any, Any]:
    """arb programs of F, ∂F and the Hessian entries of a target (built once per target)."""
    progs = getattr(t, "_arb", None)
    if progs is None:
        from ctrlcheck.verify._intervals import Program

        grads = [sp.diff(e, s) for e in t.exprs for s in t.qsyms]
        hess = [sp.diff(e, t.qsyms[a], t.qsyms[b]) for e in t.exprs for a, b in t.pairs]
        progs = (Program(t.exprs), Program(grads), Program(hess))
        t._arb = progs  # type: ignore[attr-defined]
    return progs  # type: ignore[no-any-return]


def _arb_lam_max(A: list[list[Any]], guess: float) -> float | None:
    """A float μ >= λmax of every symmetric matrix in the ball matrix A (arb LDLᵀ of μI − A)."""
    from flint import arb

    from ctrlcheck.verify._intervals import arb_negative_definite

    n = len(A)
    if all(A[i][j].is_exact() and A[i][j].is_zero() for i in range(n) for j in range(n)):
        return 0.0  # the zero matrix (e.g. a constant gravity vector's Jacobian)
    scale = max(1e-300, max(abs(float(A[i][j].mid())) for i in range(n) for j in range(n)))
    mu = guess
    for k in range(8):
        mu_k = mu + scale * 1e-15 * 4**k
        M = [[A[i][j] - (arb(mu_k) if i == j else 0) for j in range(n)] for i in range(n)]
        if arb_negative_definite(M):
            return math.nextafter(mu_k, math.inf)
    return None


def _arb_phi(kind: str, vals: list[Any], n: int, guess: float) -> float | None:
    """A float upper bound of Φ over the ball vector ``vals`` (flattened F)."""
    from ctrlcheck.verify._intervals import upper

    if kind in ("lam_max", "neg_lam_min"):
        sgn = 1 if kind == "lam_max" else -1
        A = [[(vals[i * n + j] + vals[j * n + i]) * (0.5 * sgn) for j in range(n)]
             for i in range(n)]
        return _arb_lam_max(A, guess)
    if kind == "spec_norm":
        A = [[vals[i * n + j] for j in range(n)] for i in range(n)]
        AtA = [[sum((A[k][i] * A[k][j] for k in range(n)), 0 * A[0][0]) for j in range(n)]
               for i in range(n)]
        lam = _arb_lam_max(AtA, guess * guess)
        if lam == 0.0:
            return 0.0
        return None if lam is None else math.nextafter(math.sqrt(max(lam, 0.0)), math.inf) \
            * (1 + 4e-16)
    if kind == "norm2":
        return upper(sum((v * v for v in vals), 0 * vals[0]).sqrt())
    raise ValueError(kind)


def _arb_upper(t: _Target, p: Array, kind: str, n: int, res: _Result, slack: float
               ) -> tuple[float, str] | None:
    """The guaranteed end re-proved in arb on the boxes left by the branch and bound.

    On each box c ± r: F(c), ∂F(c) and the Hessian enclosure over the box in ball
    arithmetic; the remainder R = ½ Σ |H_ab| r_a r_b (+ the split-off slack); Φ at the
    2^d vertices of the affine part bounded by arb LDLᵀ (λmax) or ball sums, plus
    ‖R‖₂ (= λmax of the non-negative symmetric R, or √λmax(RᵀR)). Boxes dropped during
    the search had a float bound below the best value by the relative `DROP_MARGIN`.
    Returns None when there are too many boxes (the caller then inflates the float bound).
    """
    if res.final is None:
        return None
    from flint import arb

    from ctrlcheck.verify._intervals import arb_description, arb_interval, upper

    C, R, _, _ = res.final
    if len(C) > ARB_MAX_BOXES:
        return None
    fprog, gprog, hprog = _arb_programs(t)
    d = len(t.dims)
    m = len(t.exprs)
    verts = _vertices(d)
    pv = {s: arb(float(v)) for s, v in zip(t.psyms, p, strict=True)}
    best = -math.inf
    for c, r in zip(C, R, strict=True):
        env_c = dict(pv)
        env_c.update({s: arb(float(c[a])) for a, s in enumerate(t.qsyms)})
        F = fprog.arb(env_c)
        G = gprog.arb(env_c)
        env_b = dict(pv)
        env_b.update({s: arb_interval(float(c[a] - r[a]), float(c[a] + r[a]))
                      for a, s in enumerate(t.qsyms)})
        H = hprog.arb(env_b)
        # entrywise remainder magnitudes (floats, rounded up)
        Rm = []
        for i in range(m):
            acc = arb(0)
            for k, (a, b) in enumerate(t.pairs):
                w = arb(float(r[a])) * arb(float(r[b])) * (0.5 if a == b else 1.0)
                acc = acc + H[i * len(t.pairs) + k].abs_upper() * w
            Rm.append(upper(acc) + float(t.slack[i]) * (1 + 1e-12) if m else 0.0)
        if any(not math.isfinite(x) for x in Rm):
            return None
        top = -math.inf
        for v in verts:
            aff = [F[i] + sum((G[i * d + a] * float(v[a] * r[a]) for a in range(d)), arb(0))
                   for i in range(m)]
            if kind == "max_abs":
                val = max(upper(abs(aff[i])) + Rm[i] for i in range(m))
            else:
                mids = np.array([float(x.mid()) for x in aff])
                guess = float(_phi(kind, mids[None, :], n)[0])
                ph = _arb_phi(kind, aff, n, guess)
                if ph is None:
                    return None
                val = ph
            top = max(top, val)
        if kind != "max_abs":
            Rb = [arb(x) for x in Rm]
            if kind in ("lam_max", "neg_lam_min"):
                Rs = [[Rb[i * n + j] for j in range(n)] for i in range(n)]
                rn = _arb_lam_max(Rs, float(np.linalg.norm(np.reshape(Rm, (n, n)), 2)))
            elif kind == "spec_norm":
                Rs = [[Rb[i * n + j] for j in range(n)] for i in range(n)]
                RtR = [[sum((Rs[k][i] * Rs[k][j] for k in range(n)), arb(0)) for j in range(n)]
                       for i in range(n)]
                lam = _arb_lam_max(RtR, float(np.linalg.norm(np.reshape(Rm, (n, n)), 2)) ** 2)
                rn = None if lam is None else 0.0 if lam == 0.0 else \
                    math.nextafter(math.sqrt(max(lam, 0.0)), math.inf) * (1 + 4e-16)
            else:  # norm2
                rn = upper(sum((x * x for x in Rb), arb(0)).sqrt())
            if rn is None:
                return None
            if rn != 0.0:
                top = math.nextafter(top + rn, math.inf)
        best = max(best, top)
    # the slack of lb (float) was subtracted from the search value; Φ(F_true) <= bound + slack
    # is already in R (entrywise slack), so nothing more is added here
    return best, (arb_description() + "; search boxes in floats, the boxes left at the end "
                  f"({len(C)}) re-proved in arb, dropped boxes below the best value by a "
                  f"relative {DROP_MARGIN:g}")


def _face_frames(n: int) -> list[tuple[int, list[int]]]:
    return [(a, [b for b in range(n) if b != a]) for a in range(n)]


def _bound_kc1(plant: Plant, prep: _Prepared, doms: list[Any], *, gap: float, max_nodes: int,
               time_limit: float | None, report: Callable[[float, float], None] | None
               ) -> ConstantBound:
    """k_C1 (2.24) = sup over q and unit z of ‖Σ_k z_k A_k(q)‖₂, A_k(q)_ij = c_ijk(q)."""
    t = prep.target("Gamma")
    n = prep.n
    p = plant.parameter_vector
    missing = [plant.coordinates[i] for i in t.dims if doms[i] is None]
    if missing:
        return _unbounded(plant, "k_C1", "sup", missing)
    sub = [doms[i] for i in t.dims]
    dq = len(sub)
    dt = n - 1
    faces = _face_frames(n)
    qverts = _vertices(dq)
    slack = float(t.slack.sum())
    tcorners = _vertices(dt)  # (K, dt)

    def directions(tc: Array, tr: Array, face: Array) -> tuple[Array, Array]:
        """Unit corner directions (B, K, n) and 1/(ĉ·d) factors (B, K) of z-cells."""
        B = len(tc)
        K = len(tcorners)
        U = np.zeros((B, K, n))
        Uc = np.zeros((B, n))
        for f, (a, others) in enumerate(faces):
            sel = face == f
            if not np.any(sel):
                continue
            U[sel, :, a] = 1.0
            Uc[sel, a] = 1.0
            for k, b in enumerate(others):
                U[sel, :, b] = tc[sel, None, k] + tcorners[None, :, k] * tr[sel, None, k]
                Uc[sel, b] = tc[sel, k]
        Z = U / np.linalg.norm(U, axis=-1, keepdims=True)
        dvec = Uc / np.linalg.norm(Uc, axis=-1, keepdims=True)
        cosang = np.einsum("bkn,bn->bk", Z, dvec)
        return Z, 1.0 / cosang

    def evaluate(c: Array, r: Array, tags: Array) -> tuple[Array, Array, Array]:
        cq, rq = c[:, :dq], r[:, :dq]
        tc, tr = c[:, dq:], r[:, dq:]
        B = len(c)
        tay = _taylor(t, p, cq, rq)
        G = tay.F.reshape(B, n, n, n)  # [i, j, k]
        Z, sec = directions(tc, tr, tags)
        A = np.einsum("bijk,bck->bcij", G, Z)  # (B, K, n, n)
        lbv = np.abs(np.linalg.eigvalsh(A)).max(axis=-1) - slack  # (B, K)
        best = np.argmax(lbv, axis=1)
        lb = lbv[np.arange(B), best]
        if dq:
            Jt = tay.J.reshape(B, n, n, n, dq)
            AJ = np.einsum("bijkd,bck->bcijd", Jt, Z)
            aff = A[:, :, None] + np.einsum("bcijd,vd,bd->bcvij", AJ, qverts, rq)
            top = np.abs(np.linalg.eigvalsh(aff)).max(axis=-1).max(axis=-1)  # (B, K)
        else:
            top = lbv
        Rt = tay.R.reshape(B, n, n, n)
        Rz = np.einsum("bijk,bck->bcij", Rt, np.abs(Z))
        ok = np.all(np.isfinite(Rz), axis=(-2, -1))
        rem = np.full(Rz.shape[:2], _INF)
        if np.any(ok):
            rem[ok] = np.linalg.norm(Rz[ok], ord=2, axis=(-2, -1))
        ub = ((top + rem) * sec).max(axis=1)
        pts = np.concatenate([cq, Z[np.arange(B), best]], axis=1)
        return np.maximum(ub, lb), lb, pts

    cq0, rq0 = _initial_boxes(sub, 4)
    tsplit = 2
    tb = [(-1 + (k + 0.5) * (2 / tsplit), 1 / tsplit) for k in range(tsplit)]
    cells = list(product(tb, repeat=dt))
    C, R, T = [], [], []
    for f in range(len(faces)):
        for cell in cells:
            for i in range(len(cq0)):
                C.append(list(cq0[i]) + [x for x, _ in cell])
                R.append(list(rq0[i]) + [w for _, w in cell])
                T.append(f)
    scales = np.concatenate([_scales(sub), np.full(dt, math.pi / 4)])
    res = _branch_and_bound(evaluate, np.array(C, dtype=float).reshape(len(C), dq + dt),
                            np.array(R, dtype=float).reshape(len(R), dq + dt),
                            np.array(T, dtype=int), scales, gap=gap, max_nodes=max_nodes,
                            time_limit=time_limit, report=report)
    at = {plant.coordinates[i]: float(res.at[k]) for k, i in enumerate(t.dims)}
    at.update({f"z{k + 1}": float(res.at[dq + k]) for k in range(n)})
    hi = res.upper + ROUNDING * abs(res.upper)
    return ConstantBound("k_C1", res.lower, hi, "sup", CONSTANTS["k_C1"], _gap(res.lower, hi),
                         res.converged, res.nodes, at, arithmetic=ROUNDED_FLOATS)


__all__ = ["CONSTANTS", "ConstantBound", "ModelBounds", "certified_bounds",
           "domain_description", "gravity_sup"]
