"""The certified ROA level and its extents, against the pendulum's own closed-form dynamics.

The PD + g loop of the 1-DOF pendulum (Pérez Méndez 2022, §2.7.1; the numbers are the
spec's) with the search box widened to q̇ ±40 rad/s, so that the certified level is
limited by V̇, not by the box: the level must then sit just below the smallest V at
which V̇ ≥ 0, which this module finds by itself.

Oracles, all independent of the interval search:

* the loop written here from the spec's parameters, e = q_d − q,
  (m lc² + I_r) q̈ = sat(Kp e − Kv q̇ + m g0 lc sin q) − m g0 lc sin q − b q̇,
  |τ| ≤ the effort limit, and V̇ = 2 eᵀP ė sampled on a polar grid of {V ≤ ρ};
* the counterexample the JSON gives: V and V̇ recomputed here (V̇ ≥ 0, V above ρ);
* the extent of the ellipsoid {eᵀPe ≤ ρ} along the angle axis at rest is √(ρ/P₁₁)
  (the point (√(ρ/P₁₁), 0) is on its boundary), in degrees × 180/π (docs/roa.md).

A certified level inflated by 10 % would contain sampled states with V̇ ≥ 0 (the
sampled first V̇ ≥ 0 lies 0.3 % above the certified level) and the counterexample.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from ctrlcheck.spec import load_spec
from ctrlcheck.verify import roa
from ctrlcheck.verify.registry import CheckContext

SPEC = Path(__file__).resolve().parents[3] / "specs" / "pendulum-1dof.yaml"
#: q̇ half-width of the search box: the default 20 rad/s caps the level before V̇ does
WIDE_BOX = {"q1_dot": 40}


def _number(v: Any) -> float:
    """A spec parameter (plain or ``{value: ...}``) or a ``"90 deg"`` string, in SI."""
    if isinstance(v, dict):
        v = v["value"]
    if isinstance(v, str):
        num, unit = v.split()
        assert unit == "deg"
        return math.radians(float(num))
    return float(v)


class _Pendulum:
    """ė of the PD + g loop, written from the spec file's numbers (yaml, not ctrlcheck)."""

    def __init__(self, path: Path) -> None:
        doc = yaml.safe_load(path.read_text())
        p = {k: _number(v) for k, v in doc["parameters"].items()}
        self.M = p["m"] * p["lc"] ** 2 + p["Ir"]
        self.mgl, self.b = p["m"] * p["g0"] * p["lc"], p["b"]
        pd = doc["controllers"]["pd"]
        self.kp, self.kv = float(pd["Kp"][0]), float(pd["Kv"][0])
        self.limit = float(doc["plant"]["limits"]["q1"]["effort"])
        self.q_d = _number(doc["task"]["target"]["q1"])

    def f(self, e: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        g = self.mgl * np.sin(self.q_d - e)
        tau = np.clip(self.kp * e - self.kv * v + g, -self.limit, self.limit)
        return -v, (tau - g - self.b * v) / self.M

    def vdot(self, P: np.ndarray, e: np.ndarray, v: np.ndarray) -> np.ndarray:
        de, dv = self.f(e, v)
        return 2 * (P[0, 0] * e * de + P[0, 1] * (e * dv + v * de) + P[1, 1] * v * dv)


@pytest.fixture(scope="module")
def cert() -> dict[str, Any]:
    ctx = CheckContext(load_spec(SPEC))
    d: dict[str, Any] = roa.certificate_for(ctx, "pd", {"search_box": WIDE_BOX}).to_dict()
    assert d["states"] == ["e_q1", "q1_dot"]
    assert d["units"] == {"e_q1": "rad", "q1_dot": "rad/s"}
    np.testing.assert_array_equal(d["x_star"], [0.0, 0.0])  # error states: x* = 0
    return d


def _sublevel_grid(P: np.ndarray, rho: float, radii: int = 80, angles: int = 720
                   ) -> tuple[np.ndarray, np.ndarray]:
    """States (e, q̇) with V = eᵀPe = s·ρ, s on (0, 1], on `angles` rays: a polar grid."""
    Lc = np.linalg.cholesky(P)  # V = |Lcᵀ x|²
    ang = np.linspace(0, 2 * np.pi, angles, endpoint=False)
    Y = np.linalg.solve(Lc.T, np.stack([np.cos(ang), np.sin(ang)]))  # V(Y[:, k]) = 1
    r = np.sqrt(np.linspace(1.0 / radii, 1.0, radii) * rho)
    return r[:, None] * Y[0][None, :], r[:, None] * Y[1][None, :]


def test_certified_level_holds_on_the_pendulums_own_dynamics(cert: dict[str, Any]) -> None:
    P, rho = np.array(cert["P"]), float(cert["level"])
    loop = _Pendulum(SPEC)
    assert cert["verdict"] == "pass" and rho > 0
    # the search box does not cap the level: the largest sublevel set inside ±(π, 40) is larger
    h = np.array([np.pi, WIDE_BOX["q1_dot"]])
    assert rho < 0.99 * float(np.min(h**2 / np.diag(np.linalg.inv(P))))
    # V̇ < 0 on the whole sampled set {0 < V ≤ ρ}
    e, v = _sublevel_grid(P, rho)
    vd = loop.vdot(P, e, v)
    assert np.all(vd < 0), f"sampled V̇ reaches {np.max(vd):.3g} on {{V ≤ {rho:.6g}}}"
    # and the level is tight: slightly above it, the sampled V̇ turns non-negative (so a
    # level inflated by a few per cent would contain states where V̇ ≥ 0)
    e, v = _sublevel_grid(P, 1.1 * rho)
    V = P[0, 0] * e**2 + 2 * P[0, 1] * e * v + P[1, 1] * v**2
    rho_sampled = float(V[loop.vdot(P, e, v) >= 0].min())
    assert rho < rho_sampled < 1.03 * rho


def test_counterexample_refutes_the_next_level(cert: dict[str, Any]) -> None:
    P, rho = np.array(cert["P"]), float(cert["level"])
    cex = cert["counterexample"]
    assert cex is not None  # the bracket closed on a refuted level (V̇-limited)
    x = np.array([cex["e_q1"], cex["q1_dot"]]) - np.array(cert["x_star"])
    V = float(x @ P @ x)
    assert V == pytest.approx(cert["level_refuted"], rel=1e-9)
    assert float(_Pendulum(SPEC).vdot(P, x[:1], x[1:])[0]) >= 0
    assert rho < V  # a certified set cannot contain a state where V̇ ≥ 0
    gap = float((cert.get("proof") or {}).get("gap", roa.GAP))
    assert rho >= (1 - gap) * V  # within the stated gap of the refuted level


def test_certified_extent_is_the_ellipsoids_axis_in_degrees(cert: dict[str, Any]) -> None:
    P, rho = np.array(cert["P"]), float(cert["level"])
    ext = math.sqrt(rho / P[0, 0])  # the ellipse meets the q̇ = 0 axis at ±ext
    x = np.array([ext, 0.0])
    assert float(x @ P @ x) == pytest.approx(rho, rel=1e-12)
    assert cert["certified_extent"]["e_q1"] == pytest.approx(ext, rel=1e-12)
    assert cert["certified_extent"]["q1_dot"] == pytest.approx(math.sqrt(rho / P[1, 1]),
                                                               rel=1e-12)
    # only the angle (unit rad) is given in degrees: 180/π degrees per radian
    assert set(cert["certified_extent_deg"]) == {"e_q1"}
    assert cert["certified_extent_deg"]["e_q1"] == pytest.approx(ext * 180 / np.pi, rel=1e-12)
    assert 90 < cert["certified_extent_deg"]["e_q1"] < 180  # past the horizontal, below π
