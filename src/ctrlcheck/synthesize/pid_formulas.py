"""Closed forms of the corrected PID tuning conditions of Pérez Méndez 2022, §3.4 (one per formula).

The verifier (`ctrlcheck.verify.pid_conditions`) evaluates them with the certified
model constants to decide each check; the tuner (`ctrlcheck.synthesize.pid`) evaluates
the same functions, vectorized over α, to build its margins. They live here, below
both layers, so that the two cannot drift apart. Every argument is a number already
reduced to the scalar the formula uses (λmin{Kp}, λmax{Ki}, λmin{K'v} with
K'v = Kv + B, and the model constants λmin{M}, λmax{M}, k_C1, k_g); the
derivation and the misprints corrected are in the docstring of
`ctrlcheck.verify.pid_conditions`.

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), §3.4, eqs. (3.20)-(3.32), (4.2)-(4.3).
.. [2] R. Kelly, V. Santibáñez, A. Loría, "Control of Robot Manipulators in Joint
   Space", Springer, 2005, ch. 13.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def kv_lower_bound(lambda_min_Kp: float, lambda_max_Ki: float, k_g: float,
                   lambda_min_M: float, lambda_max_M: float) -> float:
    """λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) corrected.

    λmin{K'v} must exceed it ((4.3) = (3.42) with the inequality reversed, equivalent
    to (3.30)).

    Parameters
    ----------
    lambda_min_Kp, lambda_max_Ki
        λmin{Kp} and λmax{Ki}.
    k_g
        Lipschitz constant of g (0 with gravity compensation).
    lambda_min_M, lambda_max_M
        Bounds of the inertia matrix's eigenvalues.

    Returns
    -------
    float
        The bound; ``inf`` when λmin{Kp} <= k_g (no Kv satisfies the condition).
    """
    den = lambda_min_Kp - k_g
    if den <= 0:
        return math.inf
    return lambda_max_Ki / den * lambda_max_M ** 2 / lambda_min_M


def alpha_lower(lambda_min_Kp: float, lambda_max_Ki: float, k_g: float) -> float:
    """α > λmax{Ki}/(λmin{Kp} − k_g), the lower end of Pérez Méndez 2022, eq. (3.21).

    Parameters
    ----------
    lambda_min_Kp, lambda_max_Ki
        λmin{Kp} and λmax{Ki}.
    k_g
        Lipschitz constant of g (0 with gravity compensation).

    Returns
    -------
    float
        The lower end; ``inf`` when λmin{Kp} <= k_g.
    """
    den = lambda_min_Kp - k_g
    return lambda_max_Ki / den if den > 0 else math.inf


def alpha_upper_3_21(lambda_min_Kv: float, lambda_min_M: float, lambda_max_M: float) -> float:
    """α < λmin{M} λmin{K'v}/λ²max{M}, the upper end of Pérez Méndez 2022, eq. (3.21).

    It comes from the bound (3.26)-(3.27) of V from below.

    Parameters
    ----------
    lambda_min_Kv
        λmin{Kv + B}.
    lambda_min_M, lambda_max_M
        Bounds of the inertia matrix's eigenvalues.

    Returns
    -------
    float
        The upper end of the interval (3.21).
    """
    return lambda_min_M * lambda_min_Kv / lambda_max_M ** 2


def alpha_upper_region(lambda_min_Kv: float, lambda_max_M: float) -> float:
    """α < λmin{K'v}/λmax{M}: η_α > 0, so V̇ <= 0 holds on a ball (Pérez Méndez 2022, §3.4.3).

    Parameters
    ----------
    lambda_min_Kv
        λmin{Kv + B}.
    lambda_max_M
        Upper bound of λmax{M(q)}.

    Returns
    -------
    float
        The upper end of the α for which the region ‖q̃‖ < η_α is not empty.
    """
    return lambda_min_Kv / lambda_max_M


def eta_alpha(lambda_min_Kv: float, alpha: ArrayLike, lambda_max_M: float,
              k_C1: float) -> Array:
    """η_α = (λmin{K'v}/α − λmax{M})/k_C1: V̇ <= 0 for ‖q̃‖ < η_α (Pérez Méndez 2022, (3.32)).

    Parameters
    ----------
    lambda_min_Kv
        λmin{Kv + B}.
    alpha
        α of the Lyapunov function (3.20), a number or an array of them.
    lambda_max_M, k_C1
        Upper bounds of λmax{M(q)} and of the Coriolis constant (2.24).

    Returns
    -------
    numpy.ndarray
        η_α per α (shape of ``alpha``): 0 where the numerator is <= 0 (no region),
        ``inf`` where k_C1 = 0.
    """
    a = np.asarray(alpha, dtype=float)
    num = lambda_min_Kv / a - lambda_max_M
    with np.errstate(divide="ignore", invalid="ignore"):
        eta = num / k_C1 if k_C1 != 0 else np.full_like(num, math.inf)
    return np.where(num > 0, eta, 0.0)


def level_gamma(alpha: ArrayLike, lambda_min_Kv: float, lambda_max_M: float,
                lambda_min_Kp_Ki: ArrayLike, k_g: float) -> Array:
    """γ(α) = α(λmin{K'v} − α λmax{M}) + λmin{Kp − Ki/α} − k_g, so V >= ½ γ ‖q̃‖².

    Completing the square in V of Pérez Méndez 2022, eq. (3.20) (corrected; module
    docstring of `ctrlcheck.verify.pid_conditions`).

    Parameters
    ----------
    alpha
        α of (3.20), a number or an array.
    lambda_min_Kv
        λmin{Kv + B}.
    lambda_max_M
        Upper bound of λmax{M(q)}.
    lambda_min_Kp_Ki
        λmin{Kp − Ki/α} for each α.
    k_g
        Lipschitz constant of g (0 with gravity compensation).

    Returns
    -------
    numpy.ndarray
        γ per α.
    """
    a = np.asarray(alpha, dtype=float)
    out: Array = a * (lambda_min_Kv - a * lambda_max_M) + np.asarray(lambda_min_Kp_Ki) - k_g
    return out


def level_bound(eta: ArrayLike, gamma: ArrayLike) -> Array:
    """c* = ½ η_α² γ(α) <= min_{‖q̃‖=η_α} V: a step with V(x0) < c* converges (LaSalle).

    Pérez Méndez 2022, §3.4.3 (the level set inside the region ‖q̃‖ < η_α).

    Parameters
    ----------
    eta
        η_α (`eta_alpha`).
    gamma
        γ(α) (`level_gamma`).

    Returns
    -------
    numpy.ndarray
        c*: 0 where γ <= 0 (V is not bounded below by the ball), ``inf`` where
        η_α = inf (k_C1 = 0, the whole space).
    """
    e = np.asarray(eta, dtype=float)
    g = np.asarray(gamma, dtype=float)
    with np.errstate(invalid="ignore", over="ignore"):
        return np.where(g <= 0, 0.0, np.where(np.isinf(e), math.inf, 0.5 * e**2 * g))


__all__ = ["alpha_lower", "alpha_upper_3_21", "alpha_upper_region", "eta_alpha",
           "kv_lower_bound", "level_bound", "level_gamma"]
