"""Bounded-cost parsing and the wrong-model cases of issue 11, on the expression parser."""

from __future__ import annotations

import math

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.errors import ExprError
from ctrlcheck.spec import limits, load_spec_text
from ctrlcheck.spec.expr import expanded_terms, parse_expr

k, kdeg, q1 = sp.symbols("k kdeg q1", real=True)


def test_deg_is_a_unit_only_as_a_word_or_after_a_number():
    names = {"k": k, "kdeg": kdeg, "q1": q1}
    assert parse_expr("k*kdeg", names) == k * kdeg
    assert parse_expr("45 deg", names) == sp.pi / 4
    assert parse_expr("45deg", names) == sp.pi / 4
    assert parse_expr("(90 - 45)deg", names) == sp.pi / 4
    assert parse_expr("k deg", names) == k * sp.pi / 180
    assert parse_expr("1.5e1deg", names) == sp.pi / 12
    with pytest.raises(ExprError, match="undefined name 'q1deg'"):
        parse_expr("2*q1deg", names)


def test_spec_with_kdeg_parameter_means_the_product():
    text = ("name: a\nparameters: {k: 2, kdeg: 3, k2: k*kdeg}\nplant: {kind: linear, "
            "states: [x], inputs: [u], A: [[0]], B: [[k2]]}\n")
    assert load_spec_text(text).nominal["k2"] == 6.0


@pytest.mark.parametrize("text", ["ｍ*2", "m\u00b2", "ｑ1 + 1", "k\u200b"])
def test_non_ascii_is_refused(text):
    with pytest.raises(ExprError, match="non-ASCII"):
        parse_expr(text, {"m": k, "q1": q1, "k": k})


@pytest.mark.parametrize(("text", "limit"), [
    ("sin(" * 65 + "k" + ")" * 65, "MAX_EXPR_DEPTH"),
    ("9" * 301, "MAX_INT_DIGITS"),
    ("k**65", "MAX_EXPONENT"),
    ("(1 + k + q1 + k*q1)**60", "MAX_EXPANDED_TERMS"),
])
def test_limit_is_named_in_the_error(text, limit):
    with pytest.raises(ExprError, match=limit):
        parse_expr(text, {"k": k, "q1": q1})


def test_limits_hold_just_below():
    assert parse_expr("sin(" * 60 + "k" + ")" * 60, {"k": k}).has(sp.sin)
    assert parse_expr("9" * 300, {}) == sp.Integer(int("9" * 300))


SYMS = sp.symbols("a b c d", real=True)
polys = st.recursive(
    st.one_of(st.sampled_from(SYMS), st.integers(1, 5).map(sp.Integer)),
    lambda ch: st.one_of(
        st.lists(ch, min_size=2, max_size=3).map(lambda a: sp.Add(*a)),
        st.lists(ch, min_size=2, max_size=3).map(lambda a: sp.Mul(*a)),
        st.tuples(ch, st.integers(2, 4)).map(lambda t: t[0] ** t[1]),
        ch.map(sp.cos),
    ),
    max_leaves=8,
)


@settings(max_examples=80, deadline=None)
@given(polys)
def test_expansion_estimate_bounds_the_actual_expansion(e):
    """The estimate is an upper bound of the terms of expand(e) (a mathematical property:
    multinomial counts bound every product and power)."""
    est = expanded_terms(e, cap=10**9)
    actual = len(sp.Add.make_args(sp.expand(e)))
    assert actual <= est


def test_multinomial_count_is_exact_for_a_power_of_a_sum():
    a, b, c = SYMS[:3]
    e = (a + b + c) ** 5
    assert expanded_terms(e, cap=10**9) >= math.comb(7, 2)
    assert len(sp.expand(e).args) == math.comb(7, 2)


def test_every_limit_has_a_positive_value():
    for name in (n for n in dir(limits) if n.isupper()):
        assert getattr(limits, name) > 0
        assert name in limits.named(name)
