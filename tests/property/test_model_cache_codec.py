"""Property: any tree of the cache format's node types survives encode -> JSON -> decode
exactly (equal srepr), and a damaged document is refused, never decoded as another tree."""

from __future__ import annotations

import json

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.model import exprjson

SYMS = [sp.Symbol("q1", real=True), sp.Symbol("q1_dot", real=True), sp.Symbol("m", real=True),
        sp.Symbol("k", positive=True)]
leaves = st.one_of(
    st.sampled_from(SYMS),
    st.integers(-10**30, 10**30).map(sp.Integer),
    st.tuples(st.integers(-999, 999), st.integers(1, 999)).map(lambda t: sp.Rational(*t)),
    st.floats(allow_nan=False, allow_infinity=False, width=64).map(sp.Float),
    st.sampled_from([sp.pi, sp.E]),
)
UNARY = [sp.sin, sp.cos, sp.tan, sp.atan, sp.tanh, sp.exp, sp.log, sp.Abs, sp.sign, sp.asin]


def _extend(children: st.SearchStrategy[sp.Expr]) -> st.SearchStrategy[sp.Expr]:
    return st.one_of(
        st.lists(children, min_size=2, max_size=4).map(lambda a: sp.Add(*a)),
        st.lists(children, min_size=2, max_size=4).map(lambda a: sp.Mul(*a)),
        st.tuples(children, st.integers(-4, 4)).map(lambda t: t[0] ** t[1]),
        st.tuples(st.sampled_from(UNARY), children).map(lambda t: t[0](t[1])),
        st.tuples(children, children).map(lambda t: sp.atan2(*t)),
    )


exprs = st.recursive(leaves, _extend, max_leaves=25)


@pytest.mark.slow
@settings(max_examples=150, deadline=None)
@given(exprs)
def test_round_trip_is_exact(e):
    enc = exprjson._Encoder()
    try:
        i = enc.expr(e)
    except exprjson.Unsupported:
        return  # e.g. zoo from 1/0 or I from log(-1): not cached, never approximated
    nodes = json.loads(json.dumps(enc.nodes))
    back = exprjson._Decoder(nodes).expr(i)
    assert sp.srepr(back) == sp.srepr(e)
    assert back == e


@pytest.mark.slow
@settings(max_examples=100, deadline=None)
@given(exprs, st.data())
def test_reference_to_a_later_node_is_refused(e, data):
    enc = exprjson._Encoder()
    try:
        enc.expr(e)
    except exprjson.Unsupported:
        return
    nodes = json.loads(json.dumps(enc.nodes))
    ops = [k for k, n in enumerate(nodes) if n[0] in exprjson.OPS]
    if not ops:
        return
    k = data.draw(st.sampled_from(ops))
    nodes[k][1] = k  # a node referring to itself: a cycle
    try:
        exprjson._Decoder(nodes)
    except exprjson.Invalid:
        return
    raise AssertionError("a self-reference was decoded")
