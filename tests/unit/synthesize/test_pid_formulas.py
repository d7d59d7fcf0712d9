"""Closed forms of the corrected PID conditions (ctrlcheck.synthesize.pid_formulas), by hand.

Each expected value is the formula of Pérez Méndez 2022, §3.4 (as corrected in
`ctrlcheck.verify.pid_conditions`) evaluated on paper for small round numbers.
"""

from __future__ import annotations

import math

import numpy as np

from ctrlcheck.synthesize.pid_formulas import (
    alpha_lower,
    alpha_upper_3_21,
    alpha_upper_region,
    eta_alpha,
    kv_lower_bound,
    level_bound,
    level_gamma,
)


def test_kv_bound_of_4_3_corrected():
    # λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M} = 2/(10 − 2) · 4/0.5 = 2
    assert kv_lower_bound(10.0, 2.0, 2.0, 0.5, 2.0) == 2.0
    assert kv_lower_bound(2.0, 2.0, 2.0, 0.5, 2.0) == math.inf  # λmin{Kp} <= k_g


def test_alpha_interval_ends():
    assert alpha_lower(10.0, 2.0, 2.0) == 0.25
    assert alpha_lower(1.0, 2.0, 2.0) == math.inf
    assert alpha_upper_3_21(4.0, 0.5, 2.0) == 0.5  # 0.5 · 4 / 2²
    assert alpha_upper_region(4.0, 2.0) == 2.0


def test_eta_alpha_region_radius():
    # (4/α − 2)/0.5 at α = 1; no region (0) where 4/α <= 2
    np.testing.assert_array_equal(eta_alpha(4.0, [1.0, 2.0, 4.0], 2.0, 0.5), [4.0, 0.0, 0.0])
    np.testing.assert_array_equal(eta_alpha(4.0, [1.0, 4.0], 2.0, 0.0), [math.inf, 0.0])


def test_level_set_value():
    assert float(level_gamma(1.0, 4.0, 2.0, 3.0, 1.0)) == 4.0  # 1·(4 − 1·2) + 3 − 1
    np.testing.assert_array_equal(level_bound([2.0, math.inf, 2.0, 0.0], [3.0, 1.0, -1.0, 5.0]),
                                  [6.0, math.inf, 0.0, 0.0])  # ½ η² γ
