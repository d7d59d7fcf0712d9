"""Outward-rounded numpy intervals (`ctrlcheck.verify.rounded`) and batched matrix products.

Oracles: exact rational arithmetic (`fractions.Fraction`: a float is an exact binary
number) for +, −, ×, / and integer powers, mpmath at 200 bits for √, sin and cos,
and the defining property of an enclosure: every sampled point value lies inside.
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.verify.roa_arith import IntervalMatrix, VectorOps, matvec
from ctrlcheck.verify.rounded import RoundedBoxes

_f = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
_w = st.floats(0, 10, allow_nan=False)
_t = st.floats(0, 1)


def _inside(x: RoundedBoxes, v: Fraction | mpmath.mpf, i: int = 0) -> bool:
    lo, hi = np.atleast_1d(x.lo)[i], np.atleast_1d(x.hi)[i]
    if np.isnan(lo) or np.isnan(hi):
        return True  # NaN ends carry no claim (0 · inf); they never close a box
    conv = Fraction if isinstance(v, Fraction) else mpmath.mpf
    ok_lo = lo == -np.inf or (np.isfinite(lo) and conv(float(lo)) <= v)
    ok_hi = hi == np.inf or (np.isfinite(hi) and v <= conv(float(hi)))
    return bool(ok_lo and ok_hi)


def _point(lo: float, w: float, t: float) -> float:
    return float(min(lo + t * w, lo + w))


@settings(max_examples=300, deadline=None)
@given(a=_f, wa=_w, b=_f, wb=_w, ta=_t, tb=_t, n=st.integers(-3, 5))
def test_arithmetic_encloses_exact_results(a: float, wa: float, b: float, wb: float,
                                           ta: float, tb: float, n: int) -> None:
    with np.errstate(all="ignore"):  # as in the search: overflow gives inf, 0 · inf NaN
        _check_arithmetic(a, wa, b, wb, ta, tb, n)


def _check_arithmetic(a: float, wa: float, b: float, wb: float, ta: float, tb: float,
                      n: int) -> None:
    x = RoundedBoxes(np.array([a]), np.array([a + wa]))
    y = RoundedBoxes(np.array([b]), np.array([b + wb]))
    px, py = Fraction(_point(a, wa, ta)), Fraction(_point(b, wb, tb))
    if not (Fraction(float(x.lo[0])) <= px <= Fraction(float(x.hi[0]))):
        return  # a + wa rounded below the sample: not a point of x
    if not (Fraction(float(y.lo[0])) <= py <= Fraction(float(y.hi[0]))):
        return
    assert _inside(x + y, px + py)
    assert _inside(x - y, px - py)
    assert _inside(x * y, px * py)
    assert _inside(x * 0.1, px * Fraction(0.1))
    assert _inside(0.3 - x, Fraction(0.3) - px)
    if py != 0 and not (y.lo[0] <= 0 <= y.hi[0]):
        assert _inside(x / y, px / py)
    if n >= 0 or px != 0:
        if n >= 0 or not (x.lo[0] <= 0 <= x.hi[0]):
            assert _inside(x.pow_int(n), px**n)


@settings(max_examples=300, deadline=None)
@given(a=st.floats(-60, 60), w=st.floats(0, 3), t=_t)
def test_sin_cos_sqrt_enclose_mpmath(a: float, w: float, t: float) -> None:
    mpmath.mp.prec = 200
    x = RoundedBoxes(np.array([a]), np.array([a + w]))
    p = _point(a, w, t)
    mp = mpmath.mpf(p)
    assert _inside(x.sin(), mpmath.sin(mp))
    assert _inside(x.cos(), mpmath.cos(mp))
    pt = RoundedBoxes(np.array([p]))  # a point: one evaluation, no extremum test
    assert _inside(pt.sin(), mpmath.sin(mp))
    assert _inside(pt.cos(), mpmath.cos(mp))
    assert float(pt.sin().hi[0] - pt.sin().lo[0]) < 1e-12
    s = RoundedBoxes(np.array([abs(a)]), np.array([abs(a) + w]))
    assert _inside(s.sqrt(), mpmath.sqrt(mpmath.mpf(_point(abs(a), w, t))))


def test_rounding_is_outward_where_floats_are_not_exact() -> None:
    x = RoundedBoxes(0.1) + RoundedBoxes(0.2)
    exact = Fraction(0.1) + Fraction(0.2)
    assert float(x.lo) < float(x.hi)
    assert Fraction(float(x.lo)) < exact < Fraction(float(x.hi))
    assert 0.1 + 0.2 != exact  # the float sum alone is not the exact value


def test_nan_ends_never_prove() -> None:
    with np.errstate(invalid="ignore"):
        x = RoundedBoxes(np.array([0.0]), np.array([np.inf])) * RoundedBoxes(np.array([0.0]))
    assert not (x.hi[0] < 0) and not (x.lo[0] > 0)  # 0 · inf: no sign is claimed


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), scale=st.floats(1e-3, 1e3))
def test_batched_matvec_encloses_exact_products(seed: int, scale: float) -> None:
    rng = np.random.default_rng(seed)
    n, B = 4, 5
    M = rng.normal(size=(n, n)) * scale
    Mr = np.abs(rng.normal(size=(n, n))) * 1e-10
    c = rng.normal(size=(B, n))
    r = np.abs(rng.normal(size=(B, n))) * 1e-3
    ops = VectorOps(B)
    v = ops.box(c - r, c + r)
    iv = IntervalMatrix([[RoundedBoxes(M[i, j] - Mr[i, j], M[i, j] + Mr[i, j])
                          for j in range(n)] for i in range(n)])
    out_f = matvec(M, v, ops)
    out_i = matvec(iv, v, ops)
    t = rng.uniform(size=(B, n))
    pts = c - r + 2 * r * t
    pts = np.clip(pts, c - r, c + r)
    for b in range(B):
        for i in range(n):
            exact = sum(Fraction(M[i, j]) * Fraction(pts[b, j]) for j in range(n))
            assert _inside(out_f[i], exact, b)
            assert _inside(out_i[i], exact, b)  # M itself lies in the interval matrix


def test_products_of_parameters_are_rounded_outward() -> None:
    import sympy as sp

    from ctrlcheck.verify._intervals import Program

    p, q = sp.symbols("p q", real=True)
    prog = Program([p * q + sp.Rational(1, 3) * p])
    vals = VectorOps(1).params([0.1, 0.3])  # as the search passes the model's parameters
    (out,) = prog.rounded({p: vals[0], q: vals[1]})
    exact = Fraction(0.1) * Fraction(0.3) + Fraction(1, 3) * Fraction(0.1)
    assert _inside(out, exact)
    assert float(out.lo) < float(out.hi)  # an inexact result is an interval, not a float


# ---- spectral norms and definiteness (oracle: mpmath at 60 digits) ---------------------

def _mp_sigma_max(A: np.ndarray) -> mpmath.mpf:
    with mpmath.workdps(60):
        M = mpmath.matrix([[mpmath.mpf(float(x)) for x in row] for row in A])
        return max(mpmath.svd_r(M, compute_uv=False))


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 4), scale=st.floats(1e-6, 1e6),
       width=st.sampled_from([0.0, 1e-12, 1e-3]))
def test_spectral_norm_upper_bounds_every_member(seed: int, n: int, scale: float,
                                                 width: float) -> None:
    from ctrlcheck.verify.rounded import spectral_norm_upper

    rng = np.random.default_rng(seed)
    mid = rng.normal(size=(n, n)) * scale
    rad = np.abs(rng.normal(size=(n, n))) * width * scale
    A = [[RoundedBoxes(np.array([mid[i, j] - rad[i, j]]), np.array([mid[i, j] + rad[i, j]]))
          for j in range(n)] for i in range(n)]
    bound = spectral_norm_upper(A, 1)[0]
    assert np.isfinite(bound)
    members = [mid] + [mid + rad * rng.choice([-1.0, 1.0], size=(n, n)) for _ in range(6)]
    for X in members:
        assert mpmath.mpf(float(bound)) >= _mp_sigma_max(X)
    if width == 0.0:  # a point matrix: the bound is tight to the ε of the first attempt
        assert mpmath.mpf(float(bound)) <= _mp_sigma_max(mid) * (1 + mpmath.mpf("1e-11"))


def test_spectral_norm_of_zero_and_rank_one() -> None:
    from ctrlcheck.verify.rounded import spectral_norm_upper

    z = [[RoundedBoxes(np.zeros(2)) for _ in range(3)] for _ in range(3)]
    assert np.all(spectral_norm_upper(z, 2) == 0.0)
    u, v = np.array([1.0, 2.0, 3.0]), np.array([0.5, -1.0, 4.0])
    R = [[RoundedBoxes(np.array([u[i] * v[j]])) for j in range(3)] for i in range(3)]
    exact = mpmath.sqrt(sum(mpmath.mpf(x) ** 2 for x in u) * sum(mpmath.mpf(x) ** 2 for x in v))
    b = spectral_norm_upper(R, 1)[0]
    assert exact <= b <= exact * (1 + 1e-11)


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 5), shift=st.floats(-2.0, 2.0))
def test_negative_definite_is_sound(seed: int, n: int, shift: float) -> None:
    from ctrlcheck.verify.rounded import negative_definite

    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, n))
    S = -(X @ X.T) / n + shift * np.eye(n)
    S = (S + S.T) / 2
    with mpmath.workdps(60):
        ev = mpmath.eigsy(mpmath.matrix(S.tolist()), eigvals_only=True)
        top = max(ev)
    said = bool(negative_definite([[RoundedBoxes(np.array([S[i, j]])) for j in range(n)]
                                   for i in range(n)], 1)[0])
    if said:
        assert top < 0
    if top < -1e-8 * max(1.0, float(np.abs(S).max())):  # well inside: proved
        assert said
