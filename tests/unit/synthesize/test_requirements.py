"""Bryson's rule and poles from damping and bandwidth (closed forms, python-control oracle)."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctrlcheck.errors import SynthesisError
from ctrlcheck.synthesize.requirements import (
    bryson_weights,
    natural_frequency,
    poles_from_requirements,
)


def test_bryson_closed_form() -> None:
    Q, R = bryson_weights(("x", "th", "x_dot", "th_dot"), ("u",),
                          max_state={"x": 0.5, "th": math.radians(5)}, max_input={"u": 10.0})
    np.testing.assert_allclose(np.diag(Q), [4.0, 1 / math.radians(5) ** 2, 0, 0])
    np.testing.assert_allclose(R, [[0.01]])


@pytest.mark.parametrize(("xs", "us"), [({"nope": 1.0}, {"u": 1.0}), ({"x": 1.0}, {}),
                                        ({"x": -1.0}, {"u": 1.0}), ({"x": 1.0}, {"u": 0.0})])
def test_bryson_rejects(xs: dict[str, float], us: dict[str, float]) -> None:
    with pytest.raises(SynthesisError):
        bryson_weights(("x", "x_dot"), ("u",), max_state=xs, max_input=us)


@given(st.floats(0.1, 2.0), st.floats(0.1, 100.0))
def test_bandwidth_of_the_second_order_system(zeta: float, wb: float) -> None:
    """|T(jω_b)| = 1/√2 for T = ω_n²/(s² + 2ζω_n s + ω_n²) (evaluated by python-control)."""
    wn = natural_frequency(zeta, wb)
    T = control.tf([wn**2], [1, 2 * zeta * wn, wn**2])
    mag = abs(complex(T(1j * wb)))
    assert mag == pytest.approx(1 / math.sqrt(2), rel=1e-9)


@given(st.integers(1, 9), st.floats(0.2, 0.95), st.floats(0.5, 50.0))
def test_poles_meet_the_requirement(n: int, zeta: float, wb: float) -> None:
    p = np.array(poles_from_requirements(n, damping=zeta, bandwidth=wb))
    assert p.size == n
    assert np.all(p.real < 0)
    wn = natural_frequency(zeta, wb)
    assert np.abs(p).min() >= wn * (1 - 1e-12)  # every pole at least as fast as required
    cplx = p[np.abs(p.imag) > 0]
    np.testing.assert_allclose(-cplx.real / np.abs(cplx), zeta, rtol=1e-12)
    assert np.unique(np.round(p, 9)).size == n  # distinct: placeable with one input
