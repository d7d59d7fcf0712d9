"""Fuzzing the whitelisting expression parser `ctrlcheck.spec.expr.parse_expr`.

Properties:

1. On any text, parse_expr returns a sympy expression or raises `ExprError`;
   nothing else escapes (no TypeError, RecursionError, MemoryError, ...).
2. Nothing in the text is ever executed: eval/exec/compile (other than
   ``ast.parse``'s own AST-only compile), os.system, os.popen, subprocess,
   open and imports of os/subprocess are trapped while parsing.
3. Generated arithmetic over the whitelist evaluates to the value that an
   independent reference evaluator (written below over the same ``ast``, in
   floats with ``math``) gives.
4. Known attack strings are rejected with `ExprError`.
5. Parsing is bounded in time: small inputs cannot blow up (run in a
   subprocess with a timeout so a hang is a failure, not a stuck suite).
"""

from __future__ import annotations

import ast
import builtins
import math
import os
import subprocess
import sys
import types
from contextlib import ExitStack
from unittest import mock

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ctrlcheck.errors import ExprError
from ctrlcheck.spec.expr import parse_expr

NAMES = {n: sp.Symbol(n) for n in ("a", "b", "q1", "q1_dot", "m")}
VALUES = {"a": 0.7, "b": -1.3, "q1": 0.25, "q1_dot": 2.0, "m": 1.5}

FUZZ = settings(max_examples=400, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


# --- execution trap


class Executed(Exception):
    pass


class _Trap:
    """Record (and block) anything that would execute or touch the system."""

    def __init__(self) -> None:
        self.calls: list[str] = []

    def _blocker(self, what: str):
        def f(*args, **kwargs):
            self.calls.append(what)
            raise Executed(what)

        return f

    def __enter__(self):
        self._stack = ExitStack()
        real_compile = builtins.compile
        real_import = builtins.__import__

        def guarded_compile(source, filename, mode, flags=0, *args, **kwargs):
            if not flags & ast.PyCF_ONLY_AST:
                self.calls.append("compile")
                raise Executed("compile")
            return real_compile(source, filename, mode, flags, *args, **kwargs)

        def guarded_import(name, *args, **kwargs):
            if name.split(".")[0] in {"os", "subprocess", "shutil", "socket", "pty"}:
                self.calls.append(f"import {name}")
                raise Executed(f"import {name}")
            return real_import(name, *args, **kwargs)

        real_exec = builtins.exec

        def guarded_exec(source, *args, **kwargs):
            # the import machinery runs module code objects read from files (sympy
            # imports lazily); anything else is execution of spec text
            if isinstance(source, types.CodeType) and os.path.isfile(source.co_filename):
                return real_exec(source, *args, **kwargs)
            self.calls.append("exec")
            raise Executed("exec")

        self._stack.enter_context(mock.patch("builtins.exec", guarded_exec))
        for target, what in [
            ("builtins.eval", "eval"), ("builtins.open", "open"),
            ("os.system", "os.system"), ("os.popen", "os.popen"),
            ("subprocess.Popen", "subprocess.Popen"), ("subprocess.run", "subprocess.run"),
        ]:
            self._stack.enter_context(mock.patch(target, self._blocker(what)))
        self._stack.enter_context(mock.patch("builtins.compile", guarded_compile))
        self._stack.enter_context(mock.patch("builtins.__import__", guarded_import))
        return self

    def __exit__(self, *exc):
        self._stack.close()
        return False


def _parse_trapped(text: str):
    with _Trap() as trap:
        try:
            result = parse_expr(text, NAMES)
        except ExprError:
            result = None
    assert trap.calls == [], f"parse_expr({text!r}) executed {trap.calls}"
    if result is not None:
        assert isinstance(result, sp.Basic)
    return result


def test_trap_detects_execution():
    """The trap itself works: eval and os.system are caught."""
    with _Trap() as trap:
        with pytest.raises(Executed):
            eval("1")
        with pytest.raises(Executed):
            os.system("true")
        with pytest.raises(Executed):
            exec("x = 1")
    assert trap.calls == ["eval", "os.system", "exec"]


# --- 1 + 2: random text

TOKENS = [
    "a", "b", "q1", "q1_dot", "m", "x", "pi", "deg", "1", "2", "0", "0.5", "1e3", "1e400",
    "+", "-", "*", "/", "**", "//", "%", "@", "(", ")", "[", "]", "{", "}", ",", ":", ".",
    " ", "'", '"', "=", "==", "<", "lambda", "if", "else", "not", "and", "__import__",
    "__class__", "os", "system", "open", "sin", "cos", "atan2", "sqrt", "exp", "log", "abs",
    "sign", "eval", "\\", "\n", "\x00", "j", "_", "#",
]


@pytest.mark.slow
@FUZZ
@given(st.text(max_size=200))
def test_random_text_only_raises_expr_error(text):
    _parse_trapped(text)


# Inputs that escaped as something other than ExprError when these tests were written.
KNOWN_ESCAPES = [
    "2**(1/0)",           # exponent zoo: the exponent bound does float(zoo) -> TypeError
    "2**sqrt(-1)",        # complex exponent I: float(I) -> TypeError
    "a**(1/0)",
    "-" * 1000 + "1",     # deep unary chain (2001 chars): RecursionError in _build
    "a+" * 1000 + "a",    # a flat 1001-term sum (2001 chars): RecursionError in _build
    "a**" * 900 + "1",    # power tower: RecursionError
    "-" * 6000 + "1",     # 6001 chars, under the 20000 limit: MemoryError from ast.parse
    "a**0.5**(1/0)",
    "\x00",
    "(1/0)**2",
    "0/0",
]


@pytest.mark.parametrize("text", KNOWN_ESCAPES, ids=lambda t: repr(t[:20]) + f"[{len(t)}]")
def test_known_escapes_raise_only_expr_error(text):
    _parse_trapped(text)


@pytest.mark.slow
@FUZZ
@given(st.lists(st.sampled_from(TOKENS), max_size=40).map("".join))
def test_token_soup_only_raises_expr_error(text):
    _parse_trapped(text)


# --- 4: attack strings

ATTACKS = [
    "__import__('os').system('x')",
    "().__class__",
    "().__class__.__bases__[0].__subclasses__()",
    "lambda: 0",
    "(lambda: 0)()",
    "a.b",
    "a[0]",
    "open('f')",
    "eval('1')",
    "exec('1')",
    "compile('1', 'f', 'eval')",
    "globals()",
    "__builtins__",
    "[x for x in (1,)]",
    "(x := 1)",
    "f'{a}'",
    "'s'",
    "sin(x=1)",
    "sin(*a)",
    "a if b else 1",
    "a < b",
    "a and b",
    "sin.__call__(1)",
    "sp.sin(1)",
    "Symbol('a')",
    "S(1)",
    "undefined_name",
    "1; 2",
    "import os",
]


@pytest.mark.parametrize("text", ATTACKS)
def test_attack_rejected(text):
    with _Trap() as trap:
        with pytest.raises(ExprError):
            parse_expr(text, NAMES)
    assert trap.calls == []


# --- 3: valid arithmetic vs reference


def _reference_eval(node: ast.AST, values: dict[str, float]) -> float:
    """Independent float evaluator over Python's ast (the whitelist, in math)."""
    if isinstance(node, ast.Expression):
        return _reference_eval(node.body, values)
    if isinstance(node, ast.Constant):
        return float(node.value)
    if isinstance(node, ast.Name):
        if node.id == "pi":
            return math.pi
        return values[node.id]
    if isinstance(node, ast.UnaryOp):
        v = _reference_eval(node.operand, values)
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp):
        lhs = _reference_eval(node.left, values)
        rhs = _reference_eval(node.right, values)
        op = type(node.op)
        if op is ast.Add:
            return lhs + rhs
        if op is ast.Sub:
            return lhs - rhs
        if op is ast.Mult:
            return lhs * rhs
        if op is ast.Div:
            return lhs / rhs
        if op is ast.Pow:
            return lhs**rhs
    if isinstance(node, ast.Call):
        fn = {"sin": math.sin, "cos": math.cos, "atan": math.atan, "tanh": math.tanh,
              "exp": math.exp, "sqrt": math.sqrt, "abs": abs, "atan2": math.atan2}[node.func.id]
        return fn(*(_reference_eval(a, values) for a in node.args))
    raise AssertionError(f"generator produced {ast.dump(node)}")


_leaf = st.one_of(
    st.sampled_from(sorted(VALUES)),
    st.sampled_from(["pi"]),
    st.integers(0, 9).map(str),
    st.floats(0.1, 9.9, allow_nan=False).map(lambda v: f"{v:.3f}"),
)


def _extend(children):
    return st.one_of(
        st.tuples(children, st.sampled_from(["+", "-", "*"]), children).map(
            lambda t: f"({t[0]} {t[1]} {t[2]})"),
        st.tuples(children, children).map(lambda t: f"({t[0]}) / (2 + cos({t[1]}))"),
        st.tuples(children, st.integers(0, 3)).map(lambda t: f"({t[0]})**{t[1]}"),
        children.map(lambda e: f"-({e})"),
        st.tuples(st.sampled_from(["sin", "cos", "atan", "tanh"]), children).map(
            lambda t: f"{t[0]}({t[1]})"),
        children.map(lambda e: f"exp(sin({e}))"),
        children.map(lambda e: f"sqrt(1 + ({e})**2)"),
        children.map(lambda e: f"abs({e})"),
        st.tuples(children, children).map(lambda t: f"atan2({t[0]}, 1 + abs({t[1]}))"),
    )


EXPRS = st.recursive(_leaf, _extend, max_leaves=12)


def _to_float(expr: sp.Expr) -> float:
    subs = {NAMES[k]: sp.Float(v, 30) for k, v in VALUES.items()}
    return float(sp.N(expr.xreplace(subs), 30))


@pytest.mark.slow
@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(EXPRS)
def test_valid_arithmetic_matches_reference_evaluator(text):
    expected = _reference_eval(ast.parse(text, mode="eval"), VALUES)
    got = _to_float(parse_expr(text, NAMES))
    assert got == pytest.approx(expected, rel=1e-9, abs=1e-9), text


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("45 deg", math.pi / 4),
        ("-pi/4 deg", -math.pi**2 / 720),
        ("90deg", math.pi / 2),
        ("1_000", 1000.0),
        ("2**-3", 0.125),
        ("atan2(1, -1)", 3 * math.pi / 4),
        ("m*q1_dot**2/2", 3.0),
    ],
)
def test_specific_values(text, expected):
    assert _to_float(parse_expr(text, NAMES)) == pytest.approx(expected, rel=1e-12)


def test_decimal_becomes_exact_rational():
    assert parse_expr("0.127", NAMES) == sp.Rational(127, 1000)


# --- 5: bounded time

_BLOWUPS = [
    "((((9**64)**64)**64)**64)**64",  # 29 characters; 9**(64**5) has ~1e9 digits
    "(((((a+1)**64)**64)**64)**64)**64",
]


@pytest.mark.slow
@pytest.mark.parametrize("text", _BLOWUPS)
def test_small_input_parses_in_bounded_time(text):
    """A 30-character expression must be rejected (or parsed) within seconds, not hang."""
    code = (
        "import sympy as sp\n"
        "from ctrlcheck.errors import ExprError\n"
        "from ctrlcheck.spec.expr import parse_expr\n"
        f"try:\n    parse_expr({text!r}, {{'a': sp.Symbol('a')}})\n"
        "except ExprError:\n    pass\n"
    )
    try:
        subprocess.run([sys.executable, "-c", code], timeout=20, check=True,
                       capture_output=True)
    except subprocess.TimeoutExpired:
        pytest.fail(f"parse_expr({text!r}) did not finish within 20 s")
