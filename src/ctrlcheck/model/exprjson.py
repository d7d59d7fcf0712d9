"""Derived models as data: a versioned JSON form of sympy trees, read back through a whitelist.

Format ``ctrlcheck-model`` version 1 (documented in docs/cache.md)::

    {"format": "ctrlcheck-model", "version": 1,
     "nodes": [node, ...],          # a DAG: a node refers to earlier nodes by index
     "model": {...}}                # the SymbolicModel / SymbolicLinear fields

A node is a JSON list whose first item names its type:

==================  ============================================================
``["Integer", s]``  an integer written in decimal (at most `MAX_DIGITS` digits)
``["Rational", p, q]``  p/q, both decimal strings
``["Float", s]``    a 53-bit float, ``repr`` of the Python float
``["Symbol", name, assumptions]``  a symbol; ``assumptions`` maps keys of `ASSUMPTIONS` to bools
``["pi"]``, ``["E"]``  the constants
``[op, i, j, ...]`` an operation of `OPS` applied to the nodes with indices i, j, ...
==================  ============================================================

Reading never evaluates anything: each node is rebuilt with ``evaluate=False`` from a fixed
table of constructors (`OPS`), the same whitelisting idea as `ctrlcheck.spec.expr`; no
``sympify``, ``eval`` or unpickling, and every size is bounded (`MAX_NODES`, `MAX_DIGITS`).
Since the stored trees are already canonical, the rebuilt ones are structurally equal
(equal ``srepr``) to what the derivation produced. An expression outside this vocabulary is
not cached (`Unsupported`), never approximated.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import sympy as sp

from ctrlcheck.model.derive import ActuatorInfo, SymbolicLinear, SymbolicModel

FORMAT = "ctrlcheck-model"
VERSION = 1
#: largest node table accepted when reading
MAX_NODES = 2_000_000
#: longest decimal integer accepted when reading
MAX_DIGITS = 4000
#: symbol assumptions that may be stored
ASSUMPTIONS = ("real", "positive", "nonnegative", "integer", "commutative")



def _unevaluated(f: Callable[..., sp.Basic]) -> Callable[..., sp.Basic]:
    """``f`` called with ``evaluate=False`` (the stored tree is rebuilt node for node)."""

    def build(*a: sp.Basic) -> sp.Basic:
        return f(*a, evaluate=False)

    return build


OPS: dict[str, Callable[..., sp.Basic]] = {
    name: _unevaluated(getattr(sp, name))
    for name in ("Add", "Mul", "Pow", "sin", "cos", "tan", "asin", "acos", "atan", "atan2",
                 "sinh", "cosh", "tanh", "exp", "log", "Abs", "sign")
}
_ARITY = {"Pow": 2, "atan2": 2, "Add": None, "Mul": None}
_CONSTANTS: dict[str, sp.Basic] = {"pi": sp.pi, "E": sp.E}


class Unsupported(ValueError):
    """An expression holds a node type outside the format (the model is then not cached)."""


class Invalid(ValueError):
    """A stored document does not follow the format (the entry is then ignored)."""


class _Encoder:
    def __init__(self) -> None:
        self.nodes: list[list[Any]] = []
        self.index: dict[sp.Basic, int] = {}

    def expr(self, e: Any) -> int:
        """Index of ``e``'s node (post-order, iterative: deep trees do not recurse)."""
        if not isinstance(e, sp.Basic):
            raise Unsupported(f"not a sympy object: {type(e).__name__}")
        stack: list[tuple[sp.Basic, bool]] = [(e, False)]
        while stack:
            node, ready = stack.pop()
            if node in self.index:
                continue
            if not ready and node.args and not node.is_Atom:
                stack.append((node, True))
                stack.extend((a, False) for a in reversed(node.args) if a not in self.index)
                continue
            self.index[node] = len(self.nodes)
            self.nodes.append(self._node(node))
        return self.index[e]

    def _node(self, e: sp.Basic) -> list[Any]:
        if isinstance(e, sp.Integer):
            return ["Integer", str(int(e))]
        if isinstance(e, sp.Rational):
            return ["Rational", str(e.p), str(e.q)]
        if isinstance(e, sp.Float):
            if e._prec != 53:
                raise Unsupported(f"Float of precision {e._prec}")
            v = float(e)
            if not math.isfinite(v) or sp.Float(v)._mpf_ != e._mpf_:
                raise Unsupported("a Float that is not exactly a double (non-finite, or a "
                                  "subnormal rounded by arithmetic)")
            return ["Float", repr(v)]
        if type(e) is sp.Symbol:
            orig = dict(e._assumptions_orig)  # the assumptions it was created with
            if any(k not in ASSUMPTIONS or not isinstance(v, bool) for k, v in orig.items()):
                raise Unsupported(f"symbol {e} has assumptions {orig}")
            return ["Symbol", e.name, dict(sorted(orig.items()))]
        for name, c in _CONSTANTS.items():
            if e is c:
                return [name]
        name = type(e).__name__
        if name in OPS and e.func is getattr(sp, name):
            return [name, *(self.index[a] for a in e.args)]
        raise Unsupported(f"node type {name}")


class _Decoder:
    def __init__(self, nodes: Any) -> None:
        if not isinstance(nodes, list) or len(nodes) > MAX_NODES:
            raise Invalid("the node table is missing or too large")
        self.built: list[sp.Basic] = []
        for k, node in enumerate(nodes):
            self.built.append(self._build(k, node))

    def _int(self, s: Any) -> int:
        if not isinstance(s, str) or not 0 < len(s) <= MAX_DIGITS or not (
                s.isascii() and (s.isdigit() or (s[0] == "-" and s[1:].isdigit()))):
            raise Invalid(f"bad integer {str(s)[:40]!r}")
        return int(s)

    def _build(self, k: int, node: Any) -> sp.Basic:
        if not isinstance(node, list) or not node or not isinstance(node[0], str):
            raise Invalid(f"node {k} is not a list starting with its type")
        typ, args = node[0], node[1:]
        if typ == "Integer" and len(args) == 1:
            return sp.Integer(self._int(args[0]))
        if typ == "Rational" and len(args) == 2:
            p, q = self._int(args[0]), self._int(args[1])
            if q <= 0:
                raise Invalid(f"node {k}: denominator {q}")
            return sp.Rational(p, q)
        if typ == "Float" and len(args) == 1 and isinstance(args[0], str) and len(args[0]) < 40:
            try:
                v = float(args[0])
            except ValueError:
                raise Invalid(f"node {k}: bad float") from None
            if not math.isfinite(v):
                raise Invalid(f"node {k}: non-finite float")
            return sp.Float(v)
        if typ == "Symbol" and len(args) == 2:
            name, assum = args
            if (not isinstance(name, str) or not 0 < len(name) <= 200 or not name.isascii()
                    or not isinstance(assum, dict)
                    or any(a not in ASSUMPTIONS or not isinstance(v, bool)
                           for a, v in assum.items())):
                raise Invalid(f"node {k}: bad symbol")
            return sp.Symbol(name, **assum)
        if typ in _CONSTANTS and not args:
            return _CONSTANTS[typ]
        if typ in OPS:
            arity = _ARITY.get(typ, 1)
            if (arity is not None and len(args) != arity) or (arity is None and len(args) < 2):
                raise Invalid(f"node {k}: {typ} with {len(args)} arguments")
            if any(not isinstance(i, int) or isinstance(i, bool) or not 0 <= i < k
                   for i in args):
                raise Invalid(f"node {k}: argument indices must refer to earlier nodes")
            return OPS[typ](*(self.built[i] for i in args))
        raise Invalid(f"node {k}: type {typ[:40]!r} is not allowed")

    def expr(self, i: Any) -> sp.Basic:
        if not isinstance(i, int) or isinstance(i, bool) or not 0 <= i < len(self.built):
            raise Invalid(f"bad node reference {i!r}")
        return self.built[i]


def _strs(v: Any) -> tuple[str, ...]:
    if not isinstance(v, list) or not all(isinstance(s, str) for s in v):
        raise Invalid("expected a list of strings")
    return tuple(v)


def encode(sym: SymbolicModel | SymbolicLinear) -> dict[str, Any]:
    """Return the JSON document of a derived model.

    Parameters
    ----------
    sym
        The model.

    Returns
    -------
    dict
        JSON-serializable document (see the module docstring).

    Raises
    ------
    Unsupported
        The model holds a node type the format does not cover.
    """
    enc = _Encoder()
    e = enc.expr

    def mat(m: sp.Matrix | None) -> Any:
        return None if m is None else [m.rows, m.cols, [e(x) for x in m]]

    def opt(x: Any) -> Any:
        return None if x is None else e(x)

    if isinstance(sym, SymbolicLinear):
        model: dict[str, Any] = {
            "type": "linear", "states": list(sym.states), "inputs": list(sym.inputs),
            "outputs": list(sym.outputs), "params": [e(p) for p in sym.params],
            "A": mat(sym.A), "B": mat(sym.B), "C": mat(sym.C), "D": mat(sym.D)}
    else:
        model = {
            "type": "mechanical", "kind": sym.kind, "coordinates": list(sym.coordinates),
            "independent": list(sym.independent), "q": [e(s) for s in sym.q],
            "qd": [e(s) for s in sym.qd], "params": [e(p) for p in sym.params],
            "M": mat(sym.M), "C": mat(sym.C), "g": mat(sym.g), "potential": opt(sym.potential),
            "actuators": [[a.name, a.coordinate, a.kind, e(a.gain), e(a.inertia), opt(a.limit)]
                          for a in sym.actuators],
            "viscous": [e(x) for x in sym.viscous], "coulomb": [e(x) for x in sym.coulomb],
            "static": [opt(x) for x in sym.static],
            "constraints": [e(x) for x in sym.constraints], "home": [e(x) for x in sym.home],
            "C_is_christoffel": bool(sym.C_is_christoffel),
            "position_limits": [None if pl is None else [e(pl[0]), e(pl[1])]
                                for pl in sym.position_limits],
            "joint_types": list(sym.joint_types),
            "outputs": [[k, e(v)] for k, v in sym.outputs.items()],
        }
    return {"format": FORMAT, "version": VERSION, "nodes": enc.nodes, "model": model}


def decode(doc: Any) -> SymbolicModel | SymbolicLinear:
    """Rebuild a derived model from its JSON document, checking every node against `OPS`.

    Parameters
    ----------
    doc
        The parsed JSON document.

    Returns
    -------
    SymbolicModel or SymbolicLinear

    Raises
    ------
    Invalid
        The document does not follow the format.
    """
    if not isinstance(doc, dict) or doc.get("format") != FORMAT or doc.get("version") != VERSION:
        raise Invalid("not a ctrlcheck-model document of this version")
    dec = _Decoder(doc.get("nodes"))
    m = doc.get("model")
    if not isinstance(m, dict):
        raise Invalid("missing model")
    f = _Fields(m, dec)
    try:
        if m.get("type") == "linear":
            return _decode_linear(f)
        if m.get("type") != "mechanical":
            raise Invalid("unknown model type")
        return _decode_mechanical(f)
    except (TypeError, ValueError, IndexError) as exc:
        if isinstance(exc, Invalid):
            raise
        raise Invalid(f"malformed model: {exc}") from None


class _Fields:
    """Typed, checked access to the fields of a document's ``model`` object."""

    def __init__(self, m: dict[str, Any], dec: _Decoder):
        self.m, self.dec = m, dec

    def get(self, key: str) -> Any:
        if key not in self.m:
            raise Invalid(f"missing field {key!r}")
        return self.m[key]

    def lst(self, key: str) -> list[Any]:
        v = self.get(key)
        if not isinstance(v, list):
            raise Invalid(f"{key} must be a list")
        return v

    def exprs(self, key: str) -> tuple[Any, ...]:
        return tuple(self.dec.expr(i) for i in self.lst(key))

    def opt(self, i: Any) -> Any:
        return None if i is None else self.dec.expr(i)

    def mat(self, key: str) -> sp.Matrix | None:
        v = self.get(key)
        if v is None:
            return None
        if (not isinstance(v, list) or len(v) != 3 or not all(isinstance(x, int) for x in v[:2])
                or not isinstance(v[2], list) or v[0] < 0 or v[1] < 0
                or len(v[2]) != v[0] * v[1]):
            raise Invalid(f"{key}: bad matrix")
        return sp.Matrix(v[0], v[1], [self.dec.expr(i) for i in v[2]])

    def symbols(self, key: str) -> tuple[sp.Symbol, ...]:
        out = self.exprs(key)
        if not all(type(s) is sp.Symbol for s in out):
            raise Invalid(f"{key} must hold symbols")
        return out


def _decode_linear(f: _Fields) -> SymbolicLinear:
    A, B = f.mat("A"), f.mat("B")
    if A is None or B is None:
        raise Invalid("A and B are required")
    return SymbolicLinear(_strs(f.get("states")), _strs(f.get("inputs")),
                          _strs(f.get("outputs")), f.symbols("params"), A, B, f.mat("C"),
                          f.mat("D"))


def _decode_mechanical(f: _Fields) -> SymbolicModel:
    dec = f.dec
    M, C, g = f.mat("M"), f.mat("C"), f.mat("g")
    if M is None or C is None or g is None:
        raise Invalid("M, C and g are required")
    acts = []
    for a in f.lst("actuators"):
        if not isinstance(a, list) or len(a) != 6 or not all(isinstance(s, str)
                                                              for s in a[:3]):
            raise Invalid("bad actuator")
        acts.append(ActuatorInfo(a[0], a[1], a[2], dec.expr(a[3]), dec.expr(a[4]),
                                 f.opt(a[5])))
    plimits = []
    for pl in f.lst("position_limits"):
        if pl is not None and (not isinstance(pl, list) or len(pl) != 2):
            raise Invalid("bad position limit")
        plimits.append(None if pl is None else (dec.expr(pl[0]), dec.expr(pl[1])))
    outputs = {}
    for o in f.lst("outputs"):
        if not isinstance(o, list) or len(o) != 2 or not isinstance(o[0], str):
            raise Invalid("bad output")
        outputs[o[0]] = dec.expr(o[1])
    kind = f.get("kind")
    christ = f.get("C_is_christoffel")
    if not isinstance(kind, str) or not isinstance(christ, bool):
        raise Invalid("bad kind")
    return SymbolicModel(
        kind=kind, coordinates=_strs(f.get("coordinates")),
        independent=_strs(f.get("independent")), q=f.symbols("q"), qd=f.symbols("qd"),
        params=f.symbols("params"), M=M, C=C, g=g, potential=f.opt(f.get("potential")),
        actuators=tuple(acts), viscous=f.exprs("viscous"), coulomb=f.exprs("coulomb"),
        static=tuple(f.opt(i) for i in f.lst("static")), constraints=f.exprs("constraints"),
        home=f.exprs("home"), C_is_christoffel=christ, position_limits=tuple(plimits),
        joint_types=_strs(f.get("joint_types")), outputs=outputs)
