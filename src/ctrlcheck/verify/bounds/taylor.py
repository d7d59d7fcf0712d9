"""Interval enclosures and second-order Taylor models of M, g, ∂g/∂q and the Christoffel symbols.

The float side of the branch and bound of `ctrlcheck.verify.bounds` (see its
module docstring): interval arithmetic on sympy expressions (`IntervalProgram`),
the symbolic pieces of a model (`Prepared`, `Target`), Taylor models on batches of
boxes (`taylor_model`) and the convex functions Φ of the constants (`phi`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from itertools import product
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError
from ctrlcheck.model import Plant
from ctrlcheck.model.derive import SymbolicModel

Array = NDArray[np.float64]

# ==== interval arithmetic on sympy expressions ==========================================

Interval = tuple[Any, Any]  # (lo, hi): floats or arrays
TWO_PI = 2.0 * math.pi
INF = math.inf


def _isin(lo: Any, hi: Any) -> Interval:
    """Enclosure of sin over [lo, hi] (vectorized)."""
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    slo, shi = np.sin(lo), np.sin(hi)
    out_lo = np.minimum(slo, shi)
    out_hi = np.maximum(slo, shi)
    k = np.ceil((lo - math.pi / 2) / TWO_PI)
    out_hi = np.where(math.pi / 2 + TWO_PI * k <= hi, 1.0, out_hi)
    k = np.ceil((lo + math.pi / 2) / TWO_PI)
    out_lo = np.where(-math.pi / 2 + TWO_PI * k <= hi, -1.0, out_lo)
    wide = (hi - lo) >= TWO_PI
    return np.where(wide, -1.0, out_lo), np.where(wide, 1.0, out_hi)


def _imul(a: Interval, b: Interval) -> Interval:
    p = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    lo = np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3]))
    hi = np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))
    bad = np.isnan(lo) | np.isnan(hi)  # 0 · inf: be uninformative (sound)
    if np.any(bad):
        lo = np.where(bad, -INF, lo)
        hi = np.where(bad, INF, hi)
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
        return np.where(zero_in, -INF, inv_lo), np.where(zero_in, INF, inv_hi)
    if n % 2 == 1:
        return lo**n, hi**n
    m_lo = np.where((lo <= 0) & (hi >= 0), 0.0, np.minimum(np.abs(lo), np.abs(hi)) ** n)
    return m_lo, np.maximum(np.abs(lo), np.abs(hi)) ** n


def _monotone(fn: Callable[[Any], Any], a: Interval, *, increasing: bool = True) -> Interval:
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        x, y = fn(a[0]), fn(a[1])
    return (x, y) if increasing else (y, x)


class IntervalProgram:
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
                return np.where(ok, lo_o, -INF), np.where(ok, hi_o, INF)
            return -INF, INF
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
            return np.where(lo_a > 0, r[0], -INF), r[1]
        if isinstance(e, sp.cosh):
            a = self._eval(e.args[0], memo)
            m = _ipow_int(a, 2)  # cosh is even and increasing in x²
            return np.cosh(np.sqrt(m[0])), np.cosh(np.sqrt(m[1]))
        if isinstance(e, sp.Abs):
            a = self._eval(e.args[0], memo)
            m = _ipow_int(a, 2)
            return np.sqrt(m[0]), np.sqrt(m[1])
        return -INF, INF


def magnitude(iv: Interval) -> Array:
    """Return max(|lo|, |hi|) of an interval (inf where not finite).

    Parameters
    ----------
    iv
        An interval ``(lo, hi)`` (floats or arrays).

    Returns
    -------
    numpy.ndarray
        max(|lo|, |hi|), inf where not finite.
    """
    m = np.maximum(np.abs(np.asarray(iv[0], float)), np.abs(np.asarray(iv[1], float)))
    return np.where(np.isfinite(m), m, INF)


# ==== Taylor models of the model functions ===============================================

@dataclass
class Target:
    """A vector of model functions F(q) (flattened), its derivatives and their enclosures."""

    name: str
    exprs: list[sp.Expr]
    dims: list[int]  # indices of the coordinates F depends on
    value: Callable[..., Any]
    grad: Callable[..., Any]
    hess: IntervalProgram
    pairs: list[tuple[int, int]]  # (a, b) index pairs into dims, a <= b, for `hess`
    qsyms: list[sp.Symbol]  # the coordinates of `dims`
    psyms: list[sp.Symbol]  # base parameters, in `Plant.parameter_vector` order
    slack: Array  # |true F − F| <= slack everywhere (split-off float residues)


def _lambdify(args: Sequence[sp.Symbol], exprs: Sequence[sp.Expr]) -> Callable[..., Any]:
    return sp.lambdify(list(args), list(exprs), modules="numpy", cse=True)  # type: ignore[no-any-return]


def _stack(values: Sequence[Any], batch: int) -> Array:
    return np.stack([np.broadcast_to(np.asarray(v, dtype=float), (batch,)) for v in values],
                    axis=-1)


def entry_target(prep: Prepared, tname: str, entry: int) -> Target:
    """Return the target of one entry ``entry`` of target ``tname`` (built once).

    Parameters
    ----------
    prep
        The symbolic pieces of the model (`prepared`).
    tname
        The matrix (``M``, ``g``, ``dg``, ``Gamma``).
    entry
        Index into its flattened entries.

    Returns
    -------
    Target
        The target of that entry alone.
    """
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
        prep._targets[key] = Target(key, [e], dims, _lambdify(args, [e]),
                                     _lambdify(args, grads) if grads else (lambda *a: []),
                                     IntervalProgram(hess), pairs, qd, list(prep.params),
                                     full.slack[entry:entry + 1])
    return prep._targets[key]


class Prepared:
    """Symbolic pieces of one `SymbolicModel` (shared by plants that differ only in parameters)."""

    def __init__(self, sym: SymbolicModel):
        self.sym = sym
        self.q = list(sym.q)
        self.params = list(sym.params)
        self.n = len(self.q)
        self._targets: dict[str, Target] = {}
        self._mats: dict[str, sp.Matrix] | None = None
        self._slack: dict[str, Array] = {}

    def matrices(self) -> dict[str, sp.Matrix]:
        """Return M, g, ∂g/∂q and the Christoffel symbols in canonical form (cached).

        Returns
        -------
        dict
            ``{"M", "g", "dg", "Gamma"}`` as sympy matrices.
        """
        if self._mats is not None:
            return self._mats
        sym = self.sym
        n = self.n
        M = sp.Matrix(sym.M)
        # reflected rotor inertia r² Jm adds to M (Alvarado, Campa & Ollervides, eq. (10))
        for a in sym.actuators:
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

    def target(self, name: str) -> Target:
        """Return the `Target` of matrix ``name`` (built once).

        Parameters
        ----------
        name
            The matrix (``M``, ``g``, ``dg``, ``Gamma``).

        Returns
        -------
        Target
            Its flattened entries with derivatives and enclosures.
        """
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
            self._targets[name] = Target(name, exprs, dims, _lambdify(args, exprs),
                                          _lambdify(args, grads) if grads else
                                          (lambda *a: []), IntervalProgram(hess), pairs,
                                          qd, list(self.params), self._slack[name])
        return self._targets[name]


def _rational(e: sp.Expr) -> sp.Expr:
    """Floats (YAML numbers) as the exact decimals written, so cancellations are exact."""
    floats = e.atoms(sp.Float)
    return e.xreplace({f: sp.Rational(repr(float(f))) for f in floats}) if floats else e


def _canonical(e: sp.Expr, q: Sequence[sp.Symbol]) -> sp.Expr:
    """Return the normal form of a trigonometric polynomial modulo sin²qᵢ + cos²qᵢ = 1.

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
    """Return a term as (numeric factor, rest).

    The numeric factor collects every symbol-free factor.
    """
    num: list[sp.Expr] = []
    rest: list[sp.Expr] = []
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
    """Return True when ``e`` is a product of nonnegative powers of sin/cos of coordinates.

    Then |e| <= 1.
    """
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
                return np.full(len(Mx), INF)  # pragma: no cover - derivatives stay trig
            tot += abs(c)
        out.append(tot)
    return np.array(out, dtype=float)


_PREPARED: dict[int, Prepared] = {}


def prepared(plant: Plant) -> Prepared:
    """Return the `Prepared` pieces of ``plant``'s symbolic model (cached per model).

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    Prepared
        Shared by every plant with the same symbolic model.
    """
    sym = plant.symbolic
    p = _PREPARED.get(id(sym))
    if p is None or p.sym is not sym:
        p = Prepared(sym)
        _PREPARED[id(sym)] = p
    return p


@dataclass
class Taylor:
    """F(c), J(c) and the entrywise remainder enclosure R on a batch of boxes."""

    F: Array  # (B, m)
    J: Array  # (B, m, d)
    R: Array  # (B, m), |F(q) − F(c) − J(c)(q − c)| <= R on the box


def taylor_model(t: Target, p: Array, c: Array, r: Array) -> Taylor:
    """Second-order Taylor model of target ``t`` on boxes ``c ± r`` (only t.dims columns).

    Parameters
    ----------
    t
        The target.
    p
        The plant's parameter vector.
    c
        Box centres, (B, d) (only the target's coordinates).
    r
        Box half-widths, (B, d).

    Returns
    -------
    Taylor
        F(c), J(c) and the remainder enclosure R per box.
    """
    B, d = c.shape
    m = len(t.exprs)
    cols = [c[:, a] for a in range(d)]
    pv = list(p)
    F = _stack(t.value(*cols, *pv), B) if m else np.zeros((B, 0))
    if d == 0:
        return Taylor(F, np.zeros((B, m, 0)), np.broadcast_to(t.slack, (B, m)).copy())
    J = _stack(t.grad(*cols, *pv), B).reshape(B, m, d)
    env: dict[sp.Symbol, Interval] = {}
    for a, s in enumerate(t.qsyms):
        env[s] = (c[:, a] - r[:, a], c[:, a] + r[:, a])
    for s, v in zip(t.psyms, pv, strict=True):
        env[s] = (v, v)
    encl = t.hess(env)
    H = np.stack([np.broadcast_to(magnitude(iv), (B,)) for iv in encl], axis=-1)
    H = H.reshape(B, m, len(t.pairs))
    R = np.zeros((B, m))
    for k, (a, b) in enumerate(t.pairs):
        w = r[:, a] * r[:, b] * (0.5 if a == b else 1.0)  # ½ Σ_ab H_ab r_a r_b, symmetric
        R += H[:, :, k] * w[:, None]
    R = np.where(np.isfinite(R), R + t.slack[None, :], INF)
    return Taylor(F, J, R)


def interval_programs(t: Target) -> tuple[Any, Any, Any]:
    """Programs of F, ∂F and the Hessian entries of a target, built once per target.

    `ctrlcheck.verify._intervals.Program` evaluates them in arb balls (``.arb``) or
    in outward-rounded numpy intervals (``.rounded``); the re-proofs of the
    guaranteed ends use them (`ctrlcheck.verify.bounds.arb`, `ctrlcheck.verify.bounds.kc1_proof`).

    Parameters
    ----------
    t
        The target.

    Returns
    -------
    tuple
        (F, ∂F flattened [entry, coordinate], ∂²F flattened [entry, pair of `Target.pairs`]).
    """
    progs = getattr(t, "_interval_programs", None)
    if progs is None:
        from ctrlcheck.verify._intervals import Program

        grads = [sp.diff(e, s) for e in t.exprs for s in t.qsyms]
        hess = [sp.diff(e, t.qsyms[a], t.qsyms[b]) for e in t.exprs for a, b in t.pairs]
        progs = (Program(t.exprs), Program(grads), Program(hess))
        t._interval_programs = progs  # type: ignore[attr-defined]
    return progs


def vertices(d: int) -> Array:
    """Return the 2^d sign patterns (a single empty one for d = 0).

    Parameters
    ----------
    d
        Dimension.

    Returns
    -------
    numpy.ndarray
        (2^d, d) array of ±1.
    """
    if d == 0:
        return np.zeros((1, 0))
    return np.array(list(product((-1.0, 1.0), repeat=d)), dtype=float)


# ==== Φ: convex functions of F ============================================================

def phi(kind: str, A: Array, n: int) -> Array:
    """Φ(F) on the last axis of A (flattened F).

    Parameters
    ----------
    kind
        ``lam_max``, ``neg_lam_min``, ``spec_norm``, ``norm2`` or ``max_abs``.
    A
        Flattened F on the last axis.
    n
        Matrix size (n × n).

    Returns
    -------
    numpy.ndarray
        Φ per leading index.
    """
    if kind == "lam_max":
        S = A.reshape(A.shape[:-1] + (n, n))
        top: Array = np.asarray(np.linalg.eigvalsh(0.5 * (S + np.swapaxes(S, -1, -2)))[..., -1],
                                dtype=float)
        return top
    if kind == "neg_lam_min":
        S = A.reshape(A.shape[:-1] + (n, n))
        low: Array = -np.asarray(np.linalg.eigvalsh(0.5 * (S + np.swapaxes(S, -1, -2)))[..., 0],
                                 dtype=float)
        return low
    if kind == "spec_norm":
        S = A.reshape(A.shape[:-1] + (n, n))
        return np.linalg.norm(S, ord=2, axis=(-2, -1))  # type: ignore[no-any-return]
    if kind == "norm2":
        return np.linalg.norm(A, axis=-1)  # type: ignore[no-any-return]
    if kind == "max_abs":
        return np.abs(A).max(axis=-1)  # type: ignore[no-any-return]
    raise ValueError(kind)


def phi_remainder(kind: str, R: Array, n: int) -> Array:
    """Return a bound on Φ(A + E) − Φ(A) for |E| <= R entrywise.

    Parameters
    ----------
    kind
        As in `phi`.
    R
        Entrywise bounds |E| <= R, flattened on the last axis.
    n
        Matrix size (n × n).

    Returns
    -------
    numpy.ndarray
        The bound per leading index.
    """
    if kind in ("lam_max", "neg_lam_min", "spec_norm"):
        S = R.reshape(R.shape[:-1] + (n, n))
        if not np.all(np.isfinite(S)):
            out = np.full(S.shape[:-2], INF)
            ok = np.all(np.isfinite(S), axis=(-2, -1))
            if np.any(ok):
                out[ok] = np.linalg.norm(S[ok], ord=2, axis=(-2, -1))
            return out
        return np.linalg.norm(S, ord=2, axis=(-2, -1))  # type: ignore[no-any-return]
    if kind == "norm2":
        return np.linalg.norm(R, axis=-1)  # type: ignore[no-any-return]
    raise ValueError(kind)

