"""The PID closed loop of Pérez Méndez 2022, §3.4, its Lyapunov function (3.20) and the α choice.

The data the conditions of `ctrlcheck.verify.pid_conditions` are stated for (the
gains, the step, the model constants), the controller's torque and closed loop,
the corrected V of (3.20) and V̇ of (3.28), and the choice of α within the
interval (3.21) / the level-set region. The derivation and the misprints of
Pérez Méndez 2022 corrected here are in the docstring of
`ctrlcheck.verify.pid_conditions`; the closed forms themselves are in
`ctrlcheck.synthesize.pid_formulas` (shared with the tuner).

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), §3.4-3.5, eqs. (3.20)-(3.57).
.. [2] R. Kelly, V. Santibáñez, A. Loría, "Control of Robot Manipulators in Joint
   Space", Springer, 2005, ch. 13 (PID).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.model import Plant
from ctrlcheck.synthesize.pid_formulas import (
    alpha_lower,
    alpha_upper_3_21,
    alpha_upper_region,
    eta_alpha,
    level_bound,
    level_gamma,
)
from ctrlcheck.verify.bounds import ModelBounds

Array = NDArray[np.float64]

Kind = Literal["pd", "pid", "pid_tanh"]

# ==== the hyperbolic function ============================================================

def hyperbolic_s(x: Any) -> Any:
    """s(x) = sinh(x) / (1 + cosh(x)) of Pérez Méndez 2022, eq. (3.57), evaluated as tanh(x/2).

    The two are the same function (half-angle identity: tanh(x/2) = sinh x / (1 +
    cosh x)); sinh and cosh overflow for |x| > 710 and their ratio is then NaN,
    whereas tanh(x/2) is bounded by 1 and exact to rounding for every x.

    Parameters
    ----------
    x
        A number or an array.

    Returns
    -------
    numpy.ndarray
        tanh(x/2), elementwise.
    """
    return np.tanh(np.asarray(x, dtype=float) / 2.0)


def hyperbolic_potential(x: Any, alpha: float) -> Any:
    """∫₀ˣ s(α y) dy = (2/α) ln cosh(α x / 2), the potential of Kp s(α q̃) (cf. (3.61)).

    Equation (3.61) of Pérez Méndez 2022, corrected.

    Pérez Méndez 2022, eq. (3.61) prints ln(cosh(α q̃) + 1 − ln 2) without the factor 1/α (and
    with the ``− ln 2`` inside the logarithm); ln(1 + cosh αx) − ln 2 =
    2 ln cosh(αx/2), so the correct potential is (1/α)(ln(1 + cosh αx) − ln 2).
    Evaluated without overflow as (2/α)(|y| + log1p(e^{−2|y|}) − ln 2), y = αx/2.

    Parameters
    ----------
    x
        A number or an array.
    alpha
        The hyperbolic gain α > 0.

    Returns
    -------
    numpy.ndarray
        The potential, elementwise.
    """
    y = np.abs(alpha * np.asarray(x, dtype=float) / 2.0)
    return (2.0 / alpha) * (y + np.log1p(np.exp(-2.0 * y)) - math.log(2.0))


# ==== gains and task =====================================================================

@dataclass(frozen=True)
class Gains:
    """The gains of one pd / pid / pid_tanh controller (SI, radians)."""

    name: str
    kind: Kind
    Kp: Array
    Kv: Array
    Ki: Array | None = None
    alpha: float | None = None  # hyperbolic gain α of (3.57)
    lyapunov_alpha: float | None = None  # α of the Lyapunov function (3.20)-(3.21)
    gravity_compensation: bool = True

    @property
    def n(self) -> int:
        """Number of joints."""
        return int(self.Kp.shape[0])


@dataclass(frozen=True)
class StepTask:
    """A set-point step: start q0 (at velocity qd0, integral 0) and constant target q_d."""

    q0: Array
    qd0: Array
    q_d: Array



# ==== constants ==========================================================================

@dataclass(frozen=True)
class Constants:
    """The model constants the conditions use, each as an interval [lower, upper].

    ``available`` is False when they could not be computed (constrained model,
    unbounded coordinate); ``reason`` says why.
    """

    lambda_min_M: tuple[float, float]
    lambda_max_M: tuple[float, float]
    k_C1: tuple[float, float]
    k_g: tuple[float, float]
    reason: str | None = None

    @property
    def available(self) -> bool:
        """True when every constant has a finite guaranteed bound."""
        return self.reason is None

    @classmethod
    def from_bounds(cls, b: ModelBounds) -> Constants:
        """Take the four constants from `certified_bounds` output.

        Parameters
        ----------
        b
            Output of `ctrlcheck.verify.bounds.certified_bounds`.

        Returns
        -------
        Constants
            The four intervals, with a reason when one is unbounded or λmin{M} <= 0.
        """
        vals = {k: (b[k].lower, b[k].upper) for k in ("lambda_min_M", "lambda_max_M",
                                                       "k_C1", "k_g")}
        bad = [b[k].unbounded for k in vals if b[k].unbounded]
        if not bad and not (vals["lambda_min_M"][0] > 0):
            bad.append(f"the certified λmin{{M}} is not positive ({vals['lambda_min_M'][0]:g})")
        bad = list(dict.fromkeys(bad))  # one reason shared by every constant is said once
        return cls(**vals, reason="; ".join(str(x) for x in bad) if bad else None)

    @classmethod
    def unavailable(cls, reason: str) -> Constants:
        """Return the placeholder when the bounds cannot be computed.

        Parameters
        ----------
        reason
            Why the bounds are missing.

        Returns
        -------
        Constants
            NaN intervals with the reason.
        """
        nan = (math.nan, math.nan)
        return cls(nan, nan, nan, nan, reason)

    def side(self, which: Literal["pessimistic", "optimistic"], *, gravity_compensation: bool
             ) -> dict[str, float]:
        """One value per constant: the unfavourable ends, or the favourable ones.

        Parameters
        ----------
        which
            ``pessimistic`` (unfavourable ends) or ``optimistic``.
        gravity_compensation
            Whether k_g := 0.

        Returns
        -------
        dict
            One value per constant.
        """
        p = which == "pessimistic"
        return {"lambda_min_M": self.lambda_min_M[0] if p else self.lambda_min_M[1],
                "lambda_max_M": self.lambda_max_M[1] if p else self.lambda_max_M[0],
                "k_C1": self.k_C1[1] if p else self.k_C1[0],
                "k_g": 0.0 if gravity_compensation else (self.k_g[1] if p else self.k_g[0])}


# ==== the Lyapunov function of (3.20) and its derivative (3.28), corrected ===============

def symmetric_part(K: Array) -> Array:
    """½ (K + Kᵀ).

    Parameters
    ----------
    K
        A square matrix.

    Returns
    -------
    numpy.ndarray
        Its symmetric part.
    """
    return 0.5 * (K + K.T)


def lambda_min(K: Array) -> float:
    """λmin of the symmetric part of K.

    Parameters
    ----------
    K
        A square matrix.

    Returns
    -------
    float
        Its smallest eigenvalue (of ½ (K + Kᵀ)).
    """
    return float(np.linalg.eigvalsh(symmetric_part(K))[0])


def lambda_max(K: Array) -> float:
    """λmax of the symmetric part of K.

    Parameters
    ----------
    K
        A square matrix.

    Returns
    -------
    float
        Its largest eigenvalue (of ½ (K + Kᵀ)).
    """
    return float(np.linalg.eigvalsh(symmetric_part(K))[-1])


def xi_star(plant: Plant, gains: Gains, q_d: Array) -> Array:
    """Return ξ* = Ki⁻¹ g(q_d), the integral's equilibrium (0 with gravity compensation).

    Parameters
    ----------
    plant
        The plant.
    gains
        The controller's gains.
    q_d
        The constant target.

    Returns
    -------
    numpy.ndarray
        ξ*.
    """
    if gains.gravity_compensation or gains.Ki is None:
        return np.zeros(plant.n)
    xi: Array = np.asarray(np.linalg.solve(gains.Ki, plant.g(q_d)), dtype=float)
    return xi


def pid_torque(plant: Plant, gains: Gains, x: Array, q_d: Array) -> Array:
    """τ of the controller at state x = (ξ, q, q̇) (Pérez Méndez 2022, eq. (3.43), (3.57)).

    PD: sec. 4.1 of Pérez Méndez 2022.

    Parameters
    ----------
    plant
        The plant (for g(q) with gravity compensation).
    gains
        The controller's gains.
    x
        The state (ξ, q, q̇).
    q_d
        The constant target.

    Returns
    -------
    numpy.ndarray
        The joint torques.
    """
    n = plant.n
    xi, q, qd = x[:n], x[n:2 * n], x[2 * n:]
    e = q_d - q
    if gains.kind == "pid_tanh":
        a = float(gains.alpha or 1.0)
        tau = gains.Kp @ hyperbolic_s(a * e) - gains.Kv @ hyperbolic_s(a * qd)
    else:
        tau = gains.Kp @ e - gains.Kv @ qd
    if gains.Ki is not None:
        tau = tau + gains.Ki @ xi
    if gains.gravity_compensation:
        tau = tau + plant.g(q)
    return np.asarray(tau, dtype=float)


def closed_loop(plant: Plant, gains: Gains, x: Array, q_d: Array) -> Array:
    """ẋ of the closed loop, x = (ξ, q, q̇); ξ̇ = q̃ (or s(αq̃) for the hyperbolic PID).

    Pérez Méndez 2022, eq. (3.46) prints ρ̇ = Ki ρ; the integral state obeys ρ̇ = q̃ (its own
    definition ρ = ∫ q̃ two lines above).

    Parameters
    ----------
    plant
        The plant.
    gains
        The controller's gains.
    x
        The state (ξ, q, q̇).
    q_d
        The constant target.

    Returns
    -------
    numpy.ndarray
        ẋ.
    """
    n = plant.n
    q, qd = x[n:2 * n], x[2 * n:]
    tau = pid_torque(plant, gains, x, q_d)
    qdd = plant.forward_dynamics(q, qd, np.linalg.solve(plant.input_matrix(q), tau))
    e = q_d - q
    xid = hyperbolic_s(float(gains.alpha or 1.0) * e) if gains.kind == "pid_tanh" else e
    return np.concatenate([xid, qd, qdd])


def lyapunov_function(plant: Plant, gains: Gains, x: Array, q_d: Array, alpha: float) -> float:
    """V of Pérez Méndez 2022, eq. (3.20), corrected, at x = (ξ, q, q̇) (linear PID).

    V = (1/2α) wᵀKi w + (α/2) q̃ᵀ(Kv + B) q̃ − α q̃ᵀ M q̇ + ½ q̇ᵀ M q̇ + ½ q̃ᵀ(Kp − Ki/α) q̃
    + [U(q) − U(q_d) + q̃ᵀ g(q_d)] (the bracket only without gravity compensation),
    w = α (ξ − ξ*) + q̃, M including actuator inertia.

    Parameters
    ----------
    plant
        The plant.
    gains
        The controller's gains.
    x
        The state (ξ, q, q̇).
    q_d
        The constant target.
    alpha
        α of the Lyapunov function (3.20).

    Returns
    -------
    float
        V(x).
    """
    n = plant.n
    assert gains.Ki is not None
    xi, q, qd = x[:n], x[n:2 * n], x[2 * n:]
    e = q_d - q
    w = alpha * (xi - xi_star(plant, gains, q_d)) + e
    M = plant.M(q, with_actuators=True)
    Kvp = gains.Kv + plant.viscous_matrix(q)
    V = (w @ gains.Ki @ w / (2 * alpha) + 0.5 * alpha * e @ Kvp @ e - alpha * e @ M @ qd
         + 0.5 * qd @ M @ qd + 0.5 * e @ (gains.Kp - gains.Ki / alpha) @ e)
    if not gains.gravity_compensation:
        V += plant.potential(q) - plant.potential(q_d) + e @ plant.g(q_d)
    return float(V)


def lyapunov_derivative(plant: Plant, gains: Gains, x: Array, q_d: Array, alpha: float
                        ) -> float:
    """V̇ of Pérez Méndez 2022, eq. (3.28), corrected (linear PID, no Coulomb friction).

    V̇ = −q̇ᵀ[Kv + B − αM] q̇ − q̃ᵀ[αKp − Ki] q̃ − α q̃ᵀ Cᵀ(q, q̇) q̇ − α q̃ᵀ[g(q_d) − g(q)],
    the last term only without gravity compensation. Pérez Méndez 2022 prints the first
    two quadratic forms as q̇ᵀ[·]q̃ (see the module docstring).

    Parameters
    ----------
    plant
        The plant.
    gains
        The controller's gains.
    x
        The state (ξ, q, q̇).
    q_d
        The constant target.
    alpha
        α of the Lyapunov function (3.20).

    Returns
    -------
    float
        V̇(x).
    """
    n = plant.n
    assert gains.Ki is not None
    q, qd = x[n:2 * n], x[2 * n:]
    e = q_d - q
    M = plant.M(q, with_actuators=True)
    Kvp = gains.Kv + plant.viscous_matrix(q)
    C = plant.C(q, qd)
    Vd = (-qd @ (Kvp - alpha * M) @ qd - e @ (alpha * gains.Kp - gains.Ki) @ e
          - alpha * e @ C.T @ qd)
    if not gains.gravity_compensation:
        Vd -= alpha * e @ (plant.g(q_d) - plant.g(q))
    return float(Vd)


def alpha_interval(gains: Gains, c: Mapping[str, float], B: Array) -> tuple[float, float]:
    """(3.21): λmax{Ki}/(λmin{Kp} − k_g) < α < λmin{M} λmin{K'v} / λ²max{M}.

    Parameters
    ----------
    gains
        A PID's gains (Ki set).
    c
        One side of the model constants (`Constants.side`).
    B
        The viscous friction matrix (K'v = Kv + B).

    Returns
    -------
    tuple of float
        The interval's ends (lower end ``inf`` when λmin{Kp} <= k_g).
    """
    assert gains.Ki is not None
    lo = alpha_lower(lambda_min(gains.Kp), lambda_max(gains.Ki), c["k_g"])
    hi = alpha_upper_3_21(lambda_min(gains.Kv + B), c["lambda_min_M"], c["lambda_max_M"])
    return lo, hi


def eta(gains: Gains, c: Mapping[str, float], B: Array, alpha: float) -> float:
    """η_α = (λmin{K'v}/α − λmax{M}) / k_C1: V̇ <= 0 is proved for ‖q̃‖ < η_α.

    Parameters
    ----------
    gains
        The controller's gains.
    c
        One side of the model constants (`Constants.side`).
    B
        The viscous friction matrix.
    alpha
        α of (3.20).

    Returns
    -------
    float
        η_α (`ctrlcheck.synthesize.pid_formulas.eta_alpha`).
    """
    return float(eta_alpha(lambda_min(gains.Kv + B), alpha, c["lambda_max_M"], c["k_C1"]))


def _gamma(gains: Gains, c: Mapping[str, float], B: Array, alpha: float) -> float:
    """V >= ½ γ ‖q̃‖²: γ = α(λmin{K'v} − α λmax{M}) + λmin{Kp − Ki/α} − k_g."""
    assert gains.Ki is not None
    return float(level_gamma(alpha, lambda_min(gains.Kv + B), c["lambda_max_M"],
                             lambda_min(gains.Kp - gains.Ki / alpha), c["k_g"]))


def _v0(plant: Plant, gains: Gains, task: StepTask, alpha: float, kg_upper: float) -> float:
    """V(x0) at the start of the step (ξ(0) = 0); potential bounded by ½ k_g ‖q̃‖² if unknown."""
    x0 = np.concatenate([np.zeros(plant.n), task.q0, task.qd0])
    if gains.gravity_compensation or not math.isnan(plant.potential(task.q0)):
        return lyapunov_function(plant, gains, x0, task.q_d, alpha)
    g2 = replace(gains, gravity_compensation=True)
    e = task.q_d - task.q0
    # without U: V without the bracket, with w shifted by ξ*, plus ½ k_g ‖q̃‖² >= bracket
    w = alpha * (0 - xi_star(plant, gains, task.q_d)) + e
    assert gains.Ki is not None
    base = lyapunov_function(plant, g2, x0, task.q_d, alpha)
    base += float(w @ gains.Ki @ w - e @ gains.Ki @ e) / (2 * alpha)
    return float(base + 0.5 * kg_upper * e @ e)


def level_margin(plant: Plant, gains: Gains, c: Mapping[str, float], B: Array,
                 task: StepTask, alpha: float, kg_upper: float) -> tuple[float, float, float]:
    """(V(x0), c* = ½ η_α² γ(α), η_α): the step is certified when V(x0) < c*.

    Parameters
    ----------
    plant
        The plant.
    gains
        A PID's gains.
    c
        One side of the model constants (`Constants.side`).
    B
        The viscous friction matrix.
    task
        The step.
    alpha
        α of (3.20).
    kg_upper
        Upper bound of k_g, bounding the potential term when U is unknown.

    Returns
    -------
    tuple of float
        V(x0), c* (`ctrlcheck.synthesize.pid_formulas.level_bound`) and η_α.
    """
    e = eta(gains, c, B, alpha)
    gam = _gamma(gains, c, B, alpha)
    v0 = _v0(plant, gains, task, alpha, kg_upper)
    return v0, float(level_bound(e, gam)), e


def alpha_region(gains: Gains, c: Mapping[str, float], B: Array) -> tuple[float, float]:
    """α for which V̇ <= 0 is proved on a ball ‖q̃‖ < η_α, η_α > 0, and V > 0.

    α > λmax{Ki}/(λmin{Kp} − k_g) (the ‖q̃‖² coefficient of V̇ is negative) and
    α < λmin{K'v}/λmax{M} (η_α > 0). Completing the square in V (module docstring
    of `ctrlcheck.verify.pid_conditions`) shows V > 0 for every such α: the upper
    end λmin{M}λmin{K'v}/λ²max{M} of (3.21) comes from the cruder bound
    (3.26)-(3.27) and is not needed.

    Parameters
    ----------
    gains
        A PID's gains.
    c
        One side of the model constants (`Constants.side`).
    B
        The viscous friction matrix.

    Returns
    -------
    tuple of float
        The ends of the α range.
    """
    assert gains.Ki is not None
    lo = alpha_lower(lambda_min(gains.Kp), lambda_max(gains.Ki), c["k_g"])
    return lo, alpha_upper_region(lambda_min(gains.Kv + B), c["lambda_max_M"])


def choose_alpha(gains: Gains, c: Mapping[str, float], B: Array) -> float:
    """Choose α of (3.20) from the interval (3.21) of Pérez Méndez 2022.

    The spec's ``lyapunov_alpha``, else the geometric mean of the interval's ends
    (the middle in log scale).

    Parameters
    ----------
    gains
        A PID's gains.
    c
        One side of the model constants (`Constants.side`).
    B
        The viscous friction matrix.

    Returns
    -------
    float
        α.
    """
    if gains.lyapunov_alpha is not None:
        return gains.lyapunov_alpha
    lo, hi = alpha_interval(gains, c, B)
    if math.isfinite(lo) and lo > 0 and hi > 0:
        return math.sqrt(lo * hi)
    return hi if hi > 0 else 1.0


def level_set_alpha(plant: Plant, gains: Gains, c: Mapping[str, float], B: Array,
                    task: StepTask, kg_upper: float, *, points: int = 241) -> float | None:
    """Return the α that certifies the step best: max (c* − V(x0))/c* over `alpha_region`.

    The spec's ``lyapunov_alpha`` is used as given. None when the region is empty.

    Parameters
    ----------
    plant
        The plant.
    gains
        The controller's gains.
    c
        One side of the model constants (`Constants.side`).
    B
        The viscous friction matrix (K'v = Kv + B).
    task
        The step.
    kg_upper
        Upper bound of k_g (bounds the potential when U is unknown).
    points
        Grid points in log α.

    Returns
    -------
    float or None
        α, or None when the region is empty.
    """
    if gains.lyapunov_alpha is not None:
        return gains.lyapunov_alpha
    lo, hi = alpha_region(gains, c, B)
    if not (math.isfinite(lo) and lo > 0 and hi > lo):
        return None
    grid = np.exp(np.linspace(math.log(lo), math.log(hi), points + 2)[1:-1])
    best, best_a = -math.inf, float(grid[len(grid) // 2])
    for a in grid:
        v0, cstar, _ = level_margin(plant, gains, c, B, task, float(a), kg_upper)
        score = 1.0 if math.isinf(cstar) else ((cstar - v0) / cstar if cstar > 0 else -math.inf)
        if score > best:
            best, best_a = score, float(a)
    return best_a



__all__ = ["Constants", "Gains", "Kind", "StepTask", "alpha_interval", "alpha_region",
           "choose_alpha", "closed_loop", "eta", "hyperbolic_potential", "hyperbolic_s",
           "lambda_max", "lambda_min", "level_margin", "level_set_alpha", "lyapunov_derivative",
           "lyapunov_function", "pid_torque", "symmetric_part", "xi_star"]
