"""Performance indices on signals whose indices are known in closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.simulate import compute_metrics

H = 1e-3


def _t(T: float) -> np.ndarray:
    return np.arange(round(T / H) + 1) * H


def test_exponential_decay_l2_settling_overshoot_and_final_error() -> None:
    """q̃ = Δ e^{−t/τ}: L2 = Δ √(τ (1 − e^{−2T/τ}) / (2T)) (Pérez Méndez 2022, eq. (4.2)), the 2 %
    settling time is τ ln 50, no overshoot, q̃(T) = Δ e^{−T/τ}."""
    T, tau, delta = 5.0, 0.5, 0.8
    t = _t(T)
    e = delta * np.exp(-t / tau)
    q = np.column_stack([0.3 - e, np.full_like(t, 0.1)])  # coordinate 2 has no step
    ref = np.array([0.3, 0.1])
    m = compute_metrics(t, q, ref, np.zeros((len(t), 1)))
    l2 = delta * math.sqrt(tau * (1 - math.exp(-2 * T / tau)) / (2 * T))
    np.testing.assert_allclose(m.l2_rad, l2, rtol=1e-6)
    np.testing.assert_allclose(m.l2_deg, math.degrees(l2), rtol=1e-6)
    np.testing.assert_allclose(m.settling_time[0], tau * math.log(50), atol=1e-6)
    assert m.overshoot[0] == 0.0
    np.testing.assert_allclose(m.steady_state_error[0], delta * math.exp(-T / tau), rtol=1e-9)
    assert math.isnan(m.settling_time[1]) and math.isnan(m.overshoot[1])
    assert m.duration == pytest.approx(T)
    assert m.peak_tilt_deg is None and m.stayed_up is None


def test_second_order_step_overshoot() -> None:
    """Step response of ωn²/(s² + 2ζωn s + ωn²): overshoot 100 exp(−πζ/√(1−ζ²)) %."""
    zeta, wn = 0.3, 8.0
    wd = wn * math.sqrt(1 - zeta**2)
    t = _t(4.0)
    q = 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2)
                                      * np.sin(wd * t))
    m = compute_metrics(t, q[:, None], np.ones(1), np.zeros((len(t), 1)))
    expected = 100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))  # 37.23 %
    np.testing.assert_allclose(m.overshoot[0], expected, rtol=1e-4)


def test_effort_peak_rms_and_time_in_saturation() -> None:
    """u = sin 2πt over whole periods: peak 1, RMS 1/√2 (Σ sin² over a period is N/2);
    a command 2 sin 2πt against a limit 1 exceeds it 2/3 of the time."""
    T = 2.0
    t = _t(T)
    u = np.sin(2 * np.pi * t)[:, None]
    m = compute_metrics(t, np.zeros((len(t), 1)), np.zeros(1), u, u_cmd=2 * u,
                        limits=np.array([1.0]))
    np.testing.assert_allclose(m.peak_effort[0], 1.0, rtol=1e-12)
    np.testing.assert_allclose(m.rms_effort[0], 1 / math.sqrt(2), rtol=1e-12)
    # |sin(2πk/1000)| > 1/2 for k = 84..416 and 584..916: 666 of 1000 samples per period
    np.testing.assert_allclose(m.time_in_saturation[0], 2 * 0.666, atol=1e-12)
    m_no_limit = compute_metrics(t, np.zeros((len(t), 1)), np.zeros(1), u, u_cmd=2 * u)
    assert m_no_limit.time_in_saturation[0] == 0.0


def test_tilt_of_the_unactuated_coordinate() -> None:
    """The tilt indices use only the coordinates marked unactuated."""
    t = _t(3.0)
    tilt = 0.1 * np.sin(t)  # peak at t = π/2
    q = np.column_stack([np.full_like(t, 2.0), tilt])
    m = compute_metrics(t, q, np.zeros(2), np.zeros((len(t), 1)),
                        unactuated=np.array([False, True]))
    np.testing.assert_allclose(m.peak_tilt_deg, math.degrees(0.1), rtol=1e-6)
    np.testing.assert_allclose(m.final_tilt_deg, math.degrees(0.1 * math.sin(3.0)), rtol=1e-9)
    assert m.stayed_up is True
    fallen = compute_metrics(t, 2.0 * q, np.zeros(2), np.zeros((len(t), 1)),
                             unactuated=np.array([False, True]))
    assert fallen.stayed_up is True  # 0.2 rad
    q[:, 1] = 2.0 * t  # passes 90° at t = π/4
    assert compute_metrics(t, q, np.zeros(2), np.zeros((len(t), 1)),
                           unactuated=np.array([False, True])).stayed_up is False


def test_prismatic_coordinates_have_no_degree_index() -> None:
    t = _t(1.0)
    m = compute_metrics(t, np.zeros((len(t), 1)), np.ones(1), np.zeros((len(t), 1)),
                        revolute=np.array([False]))
    assert m.l2_deg is None
    assert m.l2_rad == pytest.approx(1.0)


def test_rejects_uneven_sampling() -> None:
    with pytest.raises(ValueError, match="equally spaced"):
        compute_metrics(np.array([0.0, 0.1, 0.3]), np.zeros((3, 1)), np.zeros(1),
                        np.zeros((3, 1)))


@settings(max_examples=30, deadline=None)
@given(c=st.floats(-10, 10).filter(lambda x: x == 0 or abs(x) > 1e-100),  # no underflow of c²
       a=st.floats(-5, 5).filter(lambda x: x == 0 or abs(x) > 1e-100),
       seed=st.integers(0, 10_000))
def test_l2_of_a_constant_and_its_homogeneity(c: float, a: float, seed: int) -> None:
    """L2 of a constant error is its absolute value; L2(a q̃) = |a| L2(q̃)."""
    t = _t(0.5)
    m = compute_metrics(t, np.full((len(t), 1), -c), np.zeros(1), np.zeros((len(t), 1)))
    np.testing.assert_allclose(m.l2_rad, abs(c), rtol=1e-12, atol=1e-300)
    rng = np.random.default_rng(seed)
    e = rng.normal(size=(len(t), 2))
    m1 = compute_metrics(t, -e, np.zeros(2), np.zeros((len(t), 1)))
    m2 = compute_metrics(t, -a * e, np.zeros(2), np.zeros((len(t), 1)))
    np.testing.assert_allclose(m2.l2_rad, abs(a) * m1.l2_rad, rtol=1e-12, atol=1e-300)
