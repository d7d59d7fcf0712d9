"""The widened boxes of the proofs cover the whole domain despite float splits.

Oracle: exact rational arithmetic (`fractions.Fraction`): the boxes produced by the
branch and bound's splits (`_split_top`: c ± r/2 in floats) from its first grid
(`initial_boxes`), each widened by `covering_radius`, must leave no point of the
domain [lo, hi] uncovered, however deep and uneven the splitting.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.verify.bounds.search import (
    _split_top,
    covering_radius,
    domain_magnitudes,
    initial_boxes,
)


@settings(max_examples=60, deadline=None)
@given(lo=st.floats(-50.0, 50.0), width=st.floats(1e-3, 40.0),
       picks=st.lists(st.integers(0, 10**6), min_size=1, max_size=300))
def test_widened_boxes_cover_the_domain(lo: float, width: float, picks: list[int]) -> None:
    hi = lo + width
    doms = [(lo, hi, False)]
    C, R = initial_boxes(doms, 4)
    T = np.zeros(len(C), dtype=int)
    for p in picks:  # split one box chosen by hypothesis, deep and uneven
        U = np.zeros(len(C))
        U[p % len(C)] = 1.0
        idx, cc, rr, tt = _split_top(C[p % len(C):p % len(C) + 1], R[p % len(C):p % len(C) + 1],
                                     T[:1], U[:1], np.ones(1))
        keep = np.ones(len(C), dtype=bool)
        keep[p % len(C)] = False
        C, R, T = np.concatenate([C[keep], cc]), np.concatenate([R[keep], rr]), \
            np.concatenate([T[keep], tt])
        del idx
    W = covering_radius(R, domain_magnitudes(doms))
    ivs = sorted((Fraction(float(c)) - Fraction(float(w)), Fraction(float(c)) + Fraction(float(w)))
                 for c, w in zip(C[:, 0], W[:, 0], strict=True))
    reach = Fraction(lo)
    assert ivs[0][0] <= reach
    for a, b in ivs:
        assert a <= reach, "a gap between boxes"
        reach = max(reach, b)
    assert reach >= Fraction(hi)
    assert np.all(W >= R)
    assert np.all(W <= R + 1e-12 * max(1.0, abs(lo) + width))  # and only by ulps


def test_periodic_float_ends_cover_a_whole_period() -> None:
    pi_f = float(np.pi)  # below π: [−pi_f, pi_f] misses 2(π − pi_f) of the period
    doms = [(-pi_f, pi_f, True)]
    C, R = initial_boxes(doms, 4)
    W = covering_radius(R, domain_magnitudes(doms))
    covered = Fraction(float(C[-1, 0])) + Fraction(float(W[-1, 0])) - \
        (Fraction(float(C[0, 0])) - Fraction(float(W[0, 0])))
    # 2π < 6.2831853071795864770 (20 digits)
    assert covered > Fraction("6.2831853071795864770")
