"""Per-sample random streams and the distributions' moments (closed forms)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import ndtr

from ctrlcheck.sweep.sampling import Draw, draw, uniforms

N = 40_000


def test_streams_are_the_children_of_seedsequence_spawn():
    kids = np.random.SeedSequence(7).spawn(25)
    expected = np.array([np.random.default_rng(k).random(3) for k in kids])
    np.testing.assert_array_equal(uniforms(7, 0, 25, 3), expected)
    # any window of samples draws the same values as the whole run
    np.testing.assert_array_equal(uniforms(7, 11, 19, 3), expected[11:19])


def _phi(x: float) -> float:
    return math.exp(-x * x / 2) / math.sqrt(2 * math.pi)


def _check(x: np.ndarray, mean: float, var: float) -> None:
    se_mean = math.sqrt(var / len(x))
    assert abs(x.mean() - mean) < 5 * se_mean
    # the sample variance's standard error is ~ var sqrt(2 / n) for these light tails
    assert abs(x.var() - var) < 6 * var * math.sqrt(2 / len(x))


@pytest.mark.slow
def test_uniform_moments():
    d = Draw("m", "uniform", 0.9, 1.1)
    x = draw((d,), 0, 0, N)[:, 0]
    assert x.min() >= 0.9 and x.max() <= 1.1
    _check(x, 1.0, 0.2 ** 2 / 12)


@pytest.mark.slow
def test_truncated_normal_moments():
    # Johnson, Kotz & Balakrishnan (1994), eq. (13.134): mean m + s (φ(α) − φ(β)) / Z,
    # variance s² [1 + (α φ(α) − β φ(β)) / Z − ((φ(α) − φ(β)) / Z)²], Z = Φ(β) − Φ(α)
    m, s, lo, hi = 1.0, 0.08, 0.95, 1.2
    d = Draw("m", "normal", lo, hi, m, s)
    x = draw((d,), 3, 0, N)[:, 0]
    a, b = (lo - m) / s, (hi - m) / s
    Z = ndtr(b) - ndtr(a)
    mean = m + s * (_phi(a) - _phi(b)) / Z
    var = s * s * (1 + (a * _phi(a) - b * _phi(b)) / Z - ((_phi(a) - _phi(b)) / Z) ** 2)
    assert x.min() >= lo and x.max() <= hi
    _check(x, mean, var)


@pytest.mark.slow
def test_truncated_lognormal_moments():
    # E[X^k | a < ln X < b] = exp(k mu + k² s²/2) (Φ(β − k s) − Φ(α − k s)) / (Φ(β) − Φ(α))
    mu, s, lo, hi = math.log(0.5), 0.15, 0.4, 0.7
    d = Draw("l", "lognormal", lo, hi, mu, s)
    x = draw((d,), 5, 0, N)[:, 0]
    a, b = (math.log(lo) - mu) / s, (math.log(hi) - mu) / s
    Z = ndtr(b) - ndtr(a)

    def moment(k: int) -> float:
        return math.exp(k * mu + k * k * s * s / 2) * (ndtr(b - k * s) - ndtr(a - k * s)) / Z

    assert x.min() >= lo and x.max() <= hi
    _check(x, moment(1), moment(2) - moment(1) ** 2)


def test_columns_use_separate_uniforms():
    ds = (Draw("a", "uniform", 0, 1), Draw("b", "uniform", 0, 1))
    x = draw(ds, 1, 0, 5000)
    assert abs(np.corrcoef(x.T)[0, 1]) < 0.05


def test_degenerate_range_gives_the_value():
    assert np.all(draw((Draw("a", "normal", 2.0, 2.0, 2.0, 1.0),), 0, 0, 10) == 2.0)


@pytest.mark.parametrize("kind", ["normal", "lognormal"])
def test_far_tail_truncation_stays_in_range(kind):
    # a range 8 standard deviations above the mean: the inverse CDF must not return inf
    d = Draw("a", kind, 1.8, 1.9, 1.0 if kind == "normal" else 0.0, 0.1)
    x = draw((d,), 0, 0, 200)[:, 0]
    assert np.all(np.isfinite(x)) and x.min() >= 1.8 and x.max() <= 1.9
