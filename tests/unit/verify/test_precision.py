"""The rounding rule of `ctrlcheck.verify.precision`, checked in exact decimal arithmetic.

Oracles: `fractions.Fraction` / `decimal.Decimal` (exact) for the digits written and the
distance to the computed value; for stability, the bound of the boundary problem: two values
δ apart print differently only when a grid midpoint lies between them, so the share of pairs
that differ is at most δ / step <= δ / (2 p |x|) (binomial slack for the sample size).
"""

from __future__ import annotations

import json
import math
from decimal import ROUND_HALF_EVEN, Decimal, localcontext
from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.verify.precision import (
    DEFAULT_REL,
    NOISE_FLOOR,
    on_grid,
    rounded,
    rounded_result,
    text,
)
from ctrlcheck.verify.result import CheckResult

values = st.floats(min_value=1e-12, max_value=1e12) | st.floats(min_value=-1e12,
                                                                   max_value=-1e-12)
precisions = st.sampled_from([1e-6, 1e-4, 3e-3, 5e-3, 1e-2, 0.1])


def _required_exponent(x: float, p: float) -> int:
    """Smallest e with 10**e >= 2 p |x|, in exact rational arithmetic."""
    u = 2 * Fraction(p) * abs(Fraction(x))
    e = 0
    while Fraction(10) ** e < u:
        e += 1
    while Fraction(10) ** (e - 1) >= u:
        e -= 1
    return e


@settings(max_examples=200, deadline=None)
@given(values, precisions)
def test_never_more_digits_than_the_precision_and_within_the_grid(x, p):
    y = rounded(x, p)
    e = _required_exponent(x, p)
    last = Decimal(text(y)).normalize().as_tuple().exponent  # position of the last digit
    lead = math.floor(math.log10(abs(x)))  # the leading digit is always kept
    assert isinstance(last, int) and last >= min(e, lead)  # half a unit there covers p |x|
    e = min(e, lead + 1)
    # the written value is within half a grid step of the computed one (one step coarser
    # when rounding crossed a power of ten, 0.0996 -> 0.1): under ten times the precision
    err = abs(Fraction(text(y)) - Fraction(x))
    assert err <= Fraction(10) ** (e + 1) / 2
    assert err < 10 * Fraction(p) * abs(Fraction(x)) or err <= Fraction(10) ** e / 2


@settings(max_examples=200, deadline=None)
@given(values, precisions, st.sampled_from([0.0, 1.0, -1e-3]), st.sampled_from(["<=", ">="]))
def test_a_written_result_reads_back_to_itself(x, p, bound, sense):
    r = CheckResult.from_bound("x", measured=x, bound=bound, sense=sense, equation="e",
                               details={"precision_rel": p})
    d = r.to_dict()
    assert CheckResult.from_dict(d).to_dict() == d
    # never a larger margin (but for the guard: a millionth of a step, see `toward`)
    assert abs(d["margin"]) <= abs(r.margin) + 1e-6 * d["precision"]["step"]


@settings(max_examples=200, deadline=None)
@given(values, precisions)
def test_rounding_is_idempotent_and_json_exact(x, p):
    y = rounded(x, p)
    assert rounded(y, p) == y
    assert float(json.loads(json.dumps(y))) == y
    assert float(text(y)) == y


def test_nearby_values_print_alike_in_the_overwhelming_majority():
    rng = np.random.default_rng(26)
    n = 3000
    for p in (1e-6, 5e-3, 0.1):
        x = 10.0 ** rng.uniform(-6, 6, n) * rng.choice([-1.0, 1.0], n)
        for share in (1e-3, 1e-1, 1.0):  # δ as a share of the stated precision p |x|
            delta = share * p * np.abs(x) * rng.uniform(0, 1, n)
            differ = np.mean([rounded(float(a), p) != rounded(float(a + d), p)
                              for a, d in zip(x, delta, strict=True)])
            bound = share / 4  # E[δ] / (2 p |x|) = share / 4: the boundary-problem bound
            assert differ <= bound + 4 * math.sqrt(bound / n) + 1 / n, (p, share, differ)
    # the BLAS-kernel case: values 1e-3 of their precision apart print alike >= 99.9 %


@settings(max_examples=300, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False), st.integers(-330, 310))
def test_on_grid_is_the_exact_decimal_rounding(x, e):
    with localcontext() as ctx:
        ctx.prec = 800  # room for every digit of a double
        want = float(Decimal(x).quantize(Decimal(1).scaleb(e), rounding=ROUND_HALF_EVEN))
    if math.isfinite(want):
        assert on_grid(x, e) == want + 0.0


def test_the_leading_digit_is_kept():
    # 2·0.1·5.2 = 1.04 would ask for a step of 10: the leading digit's step 1 is used
    assert rounded(5.2, 0.1) == 5.0
    assert rounded(0.681, 0.1) == 0.7
    r = rounded_result(CheckResult.from_bound("s", measured=5.2, bound=0.0, sense=">=",
                                              equation="e", details={"precision_rel": 0.1}))
    assert r.measured == 5.0


def test_a_simulated_metric_is_written_to_the_integration_bound():
    # simulate.*: SIMULATION_REL 1e-6 (RK4 step halving held to 1e-6); 2e-6·9.53991 -> 1e-4,
    # toward the bound 15
    r = CheckResult.from_bound("simulate.lqr.l2_deg", measured=9.539912345, bound=15.0,
                               sense="<=", equation="e").to_dict()
    assert (r["measured"], r["margin"], r["precision"]["rel"]) == (9.54, 5.46, 1e-6)


def test_published_examples_of_the_issue():
    # decay_sdp 0.807551 with precision_rel 5e-3: 2·5e-3·0.807551 = 0.00808 -> step 0.01
    assert rounded(0.807551, 5e-3) == rounded(0.807554, 5e-3) == 0.81
    # saturated tilt 39.0192 vs 39.022 with precision_rel 0.1: 7.8 -> step 10
    assert rounded(39.0192, 0.1) == rounded(39.022, 0.1) == 40.0
    # a closed form at DEFAULT_REL 1e-9: 2e-9·15.7756 = 3.2e-8 -> step 1e-7
    assert rounded(15.775609756097563) == 15.7756098


def test_matrix_entries_round_on_their_own_grid_above_the_noise_floor():
    P = np.array([[2.156197365478397, 0.06996588553337382, 4.9e-19],
                  [0.06996588553337382, 0.009019628902885704, -1e-17],
                  [4.9e-19, -1e-17, 1.0]])
    R = rounded(P, 5e-3)
    assert isinstance(R, np.ndarray) and R.shape == P.shape
    # 2·5e-3·2.156 = 0.0216 -> 0.1; 2·5e-3·0.0700 = 7e-4 -> 1e-3; 9.0e-5 -> 1e-4
    np.testing.assert_array_equal(R, [[2.2, 0.07, 0.0], [0.07, 0.009, 0.0], [0.0, 0.0, 1.0]])
    # entries below NOISE_FLOOR of the largest one are noise, whatever their own size
    v = rounded([100.0, 0.5 * NOISE_FLOOR * 100.0])
    assert v == [100.0, 0.0]
    # complex numbers share one grid from the modulus; ints, strings, None pass through
    assert rounded([complex(-1.23456789, 2.5)], 5e-3) == [complex(-1.2, 2.5)]
    assert rounded({"n": 3, "s": "x", "z": None, "b": True}) == {"n": 3, "s": "x",
                                                                   "z": None, "b": True}


def test_check_result_json_says_how_it_was_rounded_and_keeps_its_keys():
    r = CheckResult.from_bound(
        "lyapunov.lqr.decay_sdp", measured=0.807551, bound=0.0, sense=">=", equation="eq",
        tolerance=1e-9, details={"precision_rel": 5e-3, "P": [[1.2345678, 0.1]],
                                 "A_cl": [[0.0033466893464725407, -158.0]]})
    d = r.to_dict()
    assert {"check_id", "verdict", "measured", "bound", "sense", "margin", "equation",
            "details"} <= set(d)
    # toward the bound: a certified 0.807551 at step 0.01 is written 0.80, never 0.81
    assert d["measured"] == d["margin"] == 0.8 and d["bound"] == 0.0
    assert d["precision"] == {"rel": 5e-3, "abs": 1e-9, "step": 0.01}
    # the certificate's data in full (a reader re-checks the LMI with them) ...
    assert d["details"]["P"] == [[1.2345678, 0.1]]
    assert d["details"]["A_cl"] == [[0.0033466893464725407, -158.0]]
    assert r.measured == 0.807551  # the result itself is not changed
    back = CheckResult.from_dict(d).to_dict()
    assert back == d
    rr = rounded_result(r)  # ... and rounded where a report shows them
    assert (rr.measured, rr.margin, rr.verdict) == (0.8, 0.8, r.verdict)
    assert rr.details["P"] == [[1.2, 0.1]]
    # an exact input: DEFAULT_REL, with the noise floor 2·1e-9·158 = 3.2e-7 -> step 1e-6
    assert rr.details["A_cl"] == [[0.003347, -158.0]]
    # the margin is the written bound minus the written measured value, exactly
    m = CheckResult.from_bound("m", measured=0.015835966544241183, bound=1.0, sense="<=",
                               equation="e", tolerance=1e-6).to_dict()
    assert m["measured"] == 0.0158359666  # 2e-9·0.0158 -> step 1e-10, toward the bound 1
    assert m["margin"] == m["bound"] - m["measured"]
    # a failing value rounds toward its bound too: 1.66402 <= 1 at p = 5e-3 -> 1.6
    f = rounded_result(CheckResult.from_bound("x", measured=1.66402, bound=1.0, sense="<=",
                                              equation="e", details={"precision_rel": 5e-3}))
    assert (f.measured, f.margin) == (1.6, -0.6)
    # a value a few ulps below an exact grid point keeps it (1 − 4e-16 >= 1e-9 is 1)
    o = rounded_result(CheckResult.from_bound("o", measured=0.9999999999999996, bound=1e-9,
                                              sense=">=", equation="e"))
    assert o.measured == 1.0
    # eigenvalues in one order whatever order LAPACK gave them
    e1 = CheckResult.from_bound("c", measured=-1.0, bound=0.0, sense="<=", equation="e",
                                details={"eigenvalues": [complex(-1, 2), complex(-3, 0)]})
    e2 = CheckResult.from_bound("c", measured=-1.0, bound=0.0, sense="<=", equation="e",
                                details={"eigenvalues": [complex(-3, 0), complex(-1, 2)]})
    assert e1.to_dict() == e2.to_dict()
    # a detail holding the measured value (the certified tilt) is written like measured
    t = CheckResult.from_bound("s", measured=39.0192, bound=0.0, sense=">=", equation="e",
                               details={"precision_rel": 0.1, "tilt_deg": 39.0192})
    assert t.to_dict()["details"]["tilt_deg"] == t.to_dict()["measured"] == 30.0
    assert DEFAULT_REL == 1e-9
