"""Whitelisting parser for spec expressions: text -> sympy, never eval.

Spec text is parsed with Python's `ast` in ``mode="eval"`` and every node is
checked against a whitelist: numbers, names, ``+ - * / **``, unary ``+ -``,
parentheses, and calls of the functions in `FUNCTIONS` by bare name. Anything
else (attribute access, subscripts, lambdas, comprehensions, keyword
arguments, dunder names, calls of other names, strings) raises `ExprError`
naming what was found. Nothing in the text is ever executed: sympy objects are
built node by node from the checked tree, and `sympify` is never called on
spec text.

A trailing unit ``deg`` (``45 deg``, ``-pi/4 deg``, ``45deg``) multiplies the value by
pi/180, so angles may be written in degrees at the spec boundary. ``deg`` is a unit only
as a separate word or right after a number or a closing parenthesis: ``k*kdeg`` is the
product of ``k`` and a name ``kdeg``.

Every expression has a bounded cost (`ctrlcheck.spec.limits`): its length, syntax-tree size
and depth, integer digits, exponents, and the number of terms it would expand to. Spec text
must be ASCII: Python folds full-width and other NFKC-equivalent letters into ASCII names
(``ｍ`` would silently mean ``m``), so they are refused.
"""

from __future__ import annotations

import ast
import math
import numbers
import re
from collections.abc import Callable, Mapping

import sympy as sp

from ctrlcheck.errors import ExprError
from ctrlcheck.spec import limits

FUNCTIONS: dict[str, Callable[..., sp.Expr]] = {
    "sin": sp.sin,
    "cos": sp.cos,
    "tan": sp.tan,
    "asin": sp.asin,
    "acos": sp.acos,
    "atan": sp.atan,
    "atan2": sp.atan2,
    "sinh": sp.sinh,
    "cosh": sp.cosh,
    "tanh": sp.tanh,
    "exp": sp.exp,
    "log": sp.log,
    "sqrt": sp.sqrt,
    "abs": sp.Abs,
    "sign": sp.sign,
}
_ARITY = {"atan2": 2}
CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi}
_MAX_LEN = limits.MAX_EXPR_CHARS
_MAX_POW = limits.MAX_EXPONENT
#: deepest nesting of the expression tree (guards the recursive builder)
_MAX_DEPTH = limits.MAX_EXPR_DEPTH
#: a numeric power may not exceed 10**_MAX_DIGITS in magnitude (guards against 9**64**64)
_MAX_DIGITS = limits.MAX_POWER_DIGITS
_DEG = re.compile(r"^(?P<body>.*\S)(?P<sep>\s*)deg\s*$", re.DOTALL)
#: what may stand right before a ``deg`` written without a space: a number or ``)``
_DEG_GLUED = re.compile(r"(?:(?<![A-Za-z0-9_.])(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|\))$")
_LONG_INT = re.compile(rf"\d{{{limits.MAX_INT_DIGITS + 1},}}")
_BINOPS: dict[type[ast.operator], Callable[[sp.Expr, sp.Expr], sp.Expr]] = {
    ast.Add: lambda a, b: a + b,
    ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b,
    ast.Div: lambda a, b: a / b,
    ast.Pow: lambda a, b: a**b,
}


def _describe(node: ast.AST) -> str:
    names = {
        ast.Attribute: "attribute access",
        ast.Subscript: "subscripts",
        ast.Lambda: "lambda",
        ast.Constant: "constants other than numbers",
        ast.Compare: "comparisons",
        ast.BoolOp: "boolean operators",
        ast.IfExp: "conditional expressions",
        ast.List: "lists",
        ast.Tuple: "tuples",
        ast.Dict: "dicts",
        ast.Set: "sets",
        ast.NamedExpr: "assignment expressions",
        ast.Starred: "starred arguments",
        ast.JoinedStr: "f-strings",
    }
    for kind, text in names.items():
        if isinstance(node, kind):
            return text
    return type(node).__name__


def parse_expr(
    text: str | int | float,
    names: Mapping[str, sp.Expr],
    *,
    allow_deg: bool = True,
) -> sp.Expr:
    """Parse one spec expression into a sympy expression.

    Parameters
    ----------
    text
        The expression as written in the spec (a YAML number is accepted too).
    names
        The names the expression may use (parameters, coordinates, velocities
        written ``q1_dot``), each mapped to its sympy value or symbol.
    allow_deg
        Accept a trailing ``deg`` unit, converting degrees to radians.

    Returns
    -------
    sympy.Expr
        The expression; numbers become exact rationals where they are written
        as decimals, so symbolic derivation stays exact.

    Raises
    ------
    ExprError
        Anything outside the whitelist, an undefined name, a syntax error.
    """
    if isinstance(text, bool):
        raise ExprError(f"expected a number or an expression, found the boolean {text}")
    if isinstance(text, int):
        return sp.Integer(text)
    if isinstance(text, float):
        if not math.isfinite(text):
            raise ExprError(f"expected a finite number, found {text}")
        return sp.Float(text)
    if not isinstance(text, str):
        raise ExprError(f"expected a number or an expression string, found {type(text).__name__}")
    if len(text) > _MAX_LEN:
        raise ExprError(f"expression is {len(text)} characters long "
                        f"({limits.named('MAX_EXPR_CHARS')})")
    if not text.isascii():
        k, ch = next((k, c) for k, c in enumerate(text) if not c.isascii())
        raise ExprError(f"non-ASCII character {ch!r} (U+{ord(ch):04X}) in {text[:60]!r}; "
                        "write names and numbers in ASCII (full-width or other look-alike "
                        "letters would silently be read as different names)", column=k + 1)
    if _LONG_INT.search(text):
        raise ExprError(f"an integer in {text[:40]!r}... has more than "
                        f"{limits.MAX_INT_DIGITS} digits ({limits.named('MAX_INT_DIGITS')})")
    scale: sp.Expr = sp.Integer(1)
    body = text.strip()
    m = _DEG.match(body) if allow_deg else None
    if m and (m.group("sep") or _DEG_GLUED.search(m.group("body"))):
        body = m.group("body")
        scale = sp.pi / 180
    if not body:
        raise ExprError("empty expression")
    try:
        tree = ast.parse(body, mode="eval")
    except SyntaxError as exc:
        raise ExprError(f"cannot parse {text!r}: {exc.msg}", column=exc.offset) from None
    except (MemoryError, RecursionError):
        raise ExprError(f"expression is nested too deeply to parse ({len(text)} characters; "
                        f"{limits.named('MAX_EXPR_DEPTH')})") from None
    depth, count = _depth(tree.body)
    if depth > _MAX_DEPTH:
        raise ExprError(f"expression is nested more than {_MAX_DEPTH} levels deep "
                        f"({limits.named('MAX_EXPR_DEPTH')})")
    if count > limits.MAX_EXPR_NODES:
        raise ExprError(f"expression has more than {limits.MAX_EXPR_NODES} syntax nodes "
                        f"({limits.named('MAX_EXPR_NODES')})")
    result = scale * _build(tree.body, names, text)
    terms = expanded_terms(result, cap=limits.MAX_EXPANDED_TERMS)
    if terms > limits.MAX_EXPANDED_TERMS:
        raise ExprError(f"{text[:60]!r} would expand to more than {limits.MAX_EXPANDED_TERMS} "
                        f"terms during derivation ({limits.named('MAX_EXPANDED_TERMS')}); "
                        "write it in expanded form or simplify it")
    return result


def _depth(node: ast.AST) -> tuple[int, int]:
    """(nesting depth, node count) of an AST, computed without recursion (stops early)."""
    best, count, stack = 0, 0, [(node, 1)]
    while stack:
        cur, d = stack.pop()
        best = max(best, d)
        count += 1
        if d > _MAX_DEPTH or count > limits.MAX_EXPR_NODES:
            return best, count
        stack.extend((child, d + 1) for child in ast.iter_child_nodes(cur))
    return best, count


def expanded_terms(e: sp.Basic, *, cap: int) -> int:
    """Bound the work of expanding ``e`` from above; stop counting past ``cap``.

    Counts the terms of ``expand(e)`` plus those of the function arguments and bases
    expanded inside it.

    Sums add, products multiply, an integer power n of a sum of t terms gives at most
    C(n + t - 1, t - 1) terms, and sin(x)**n becomes n//2 + 1 terms once sin² = 1 − cos²
    is substituted (as the derivation does).
    """
    memo: dict[sp.Basic, tuple[int, int]] = {}  # node -> (terms, inner work)
    stack: list[tuple[sp.Basic, bool]] = [(e, False)]
    while stack:
        node, ready = stack.pop()
        if node in memo:
            continue
        if not ready and node.args:
            stack.append((node, True))
            stack.extend((a, False) for a in node.args if a not in memo)
            continue
        args = [memo[a] for a in node.args]
        inner = min(cap + 1, sum(w for _, w in args))
        if isinstance(node, sp.Add):
            terms = min(cap + 1, sum(t for t, _ in args))
        elif isinstance(node, sp.Mul):
            terms = 1
            for t, _ in args:
                terms = min(cap + 1, terms * t)
        elif isinstance(node, sp.Pow) and node.exp.is_Integer and node.exp > 0:
            t, n = args[0][0], int(node.exp)
            if isinstance(node.base, sp.Function):
                terms = n // 2 + 1
            else:
                terms = min(cap + 1, math.comb(n + t - 1, t - 1) if t < cap else cap + 1)
        else:  # atoms, functions, other powers: one term; their insides count as work
            terms = 1
            inner = min(cap + 1, inner + sum(t for t, _ in args))
        memo[node] = (terms, inner)
    t, w = memo[e]
    return min(cap + 1, t + w)


def _check_power(base: sp.Expr, exponent: sp.Expr, text: str) -> None:
    """Reject exponents that are not real numbers of modest size, and huge numeric powers."""
    if not exponent.is_number:
        return
    if exponent.has(sp.zoo, sp.nan, sp.oo) or not exponent.is_real:
        raise ExprError(f"the exponent {exponent} in {text!r} is not a finite real number")
    e = float(exponent)
    if abs(e) > _MAX_POW:
        raise ExprError(f"exponent {exponent} is larger than {_MAX_POW} in {text[:60]!r} "
                        f"({limits.named('MAX_EXPONENT')})")
    if base.is_number and base.is_real and base != 0:
        digits = abs(e) * math.log10(max(abs(float(sp.Abs(base).evalf(15))), 1e-300))
        if abs(digits) > _MAX_DIGITS:
            raise ExprError(f"{text[:60]!r} has a power of about 10^{digits:.0f}; numbers in "
                            f"specs are limited to 10^{_MAX_DIGITS} "
                            f"({limits.named('MAX_POWER_DIGITS')})")


def _build(node: ast.AST, names: Mapping[str, sp.Expr], text: str) -> sp.Expr:
    if isinstance(node, ast.Constant):
        v = node.value
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise ExprError(f"{type(v).__name__} literals are not allowed in {text!r}")
        if isinstance(v, int):
            return sp.Integer(v)
        if not math.isfinite(v):
            raise ExprError(f"non-finite number in {text!r}")
        # decimals become exact rationals (0.127 -> 127/1000) so derivation stays exact
        return sp.Rational(repr(v)) if 1e-300 < abs(v) < 1e15 else sp.Float(v)
    if isinstance(node, ast.Name):
        ident = node.id
        if ident.startswith("_"):
            raise ExprError(f"names starting with an underscore are not allowed: {ident!r}")
        if ident in names:
            return names[ident]
        if ident in CONSTANTS:
            return CONSTANTS[ident]
        if ident in FUNCTIONS:
            raise ExprError(f"{ident!r} is a function; call it as {ident}(...)")
        raise ExprError(
            f"undefined name {ident!r}",
            column=node.col_offset + 1,
        )
    if isinstance(node, ast.BinOp):
        op = _BINOPS.get(type(node.op))
        if op is None:
            raise ExprError(f"operator {type(node.op).__name__} is not allowed in {text!r}")
        left = _build(node.left, names, text)
        right = _build(node.right, names, text)
        if isinstance(node.op, ast.Pow):
            _check_power(left, right, text)
        result = op(left, right)
        if result.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            raise ExprError(f"{text!r} is not finite (division by zero or an infinite power)")
        return result
    if isinstance(node, ast.UnaryOp):
        operand = _build(node.operand, names, text)
        if isinstance(node.op, ast.USub):
            return -operand
        if isinstance(node.op, ast.UAdd):
            return operand
        raise ExprError(f"operator {type(node.op).__name__} is not allowed in {text!r}")
    if isinstance(node, ast.Call):
        if not isinstance(node.func, ast.Name):
            raise ExprError("only the whitelisted functions may be called "
                            f"({_describe(node.func)})")
        fname = node.func.id
        if fname not in FUNCTIONS:
            raise ExprError(
                f"call of {fname!r} is not allowed; allowed functions: {', '.join(FUNCTIONS)}"
            )
        if node.keywords:
            raise ExprError(f"keyword arguments are not allowed in the call of {fname}")
        arity = _ARITY.get(fname, 1)
        if len(node.args) != arity:
            raise ExprError(f"{fname} takes {arity} argument(s), found {len(node.args)}")
        args = [_build(a, names, text) for a in node.args]
        return FUNCTIONS[fname](*args)
    raise ExprError(f"{_describe(node)} not allowed in expressions (in {text!r})")


def as_expr(x: object) -> sp.Expr:
    """``x`` as a sympy expression *without parsing anything*.

    Accepts a sympy object (returned as is) or a real number; a string or anything else is a
    programmer error (`TypeError`). Used instead of ``sympify``, which would parse text.
    """
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        raise TypeError(f"expected a sympy expression or a real number, found {type(x).__name__}")
    return sp.Integer(int(x)) if isinstance(x, numbers.Integral) else sp.Float(float(x))
