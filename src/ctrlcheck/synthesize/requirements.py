"""State-feedback design from requirements: Bryson's rule and poles from damping and bandwidth."""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import SynthesisError

Array = NDArray[np.float64]


def bryson_weights(states: tuple[str, ...], inputs: tuple[str, ...], *,
                   max_state: Mapping[str, float], max_input: Mapping[str, float]
                   ) -> tuple[Array, Array]:
    """LQR weights by Bryson's rule [1]_: Q_ii = 1/x_i,max², R_jj = 1/u_j,max².

    States without a maximum get Q_ii = 0; every input needs one.

    Parameters
    ----------
    states, inputs
        Names of the model's states and inputs (the order of Q and R).
    max_state
        Largest acceptable deviation of some states (SI units, rad).
    max_input
        Largest acceptable input of every input (e.g. its effort limit).

    Returns
    -------
    (Q, R)
        Diagonal weights.

    References
    ----------
    .. [1] A. E. Bryson, Y.-C. Ho, *Applied Optimal Control*, Hemisphere, 1975, sec. 5.4;
       G. F. Franklin, J. D. Powell, A. Emami-Naeini, *Feedback Control of Dynamic
       Systems*, "Bryson's rule" (LQR design).
    """
    unknown = sorted(set(max_state) - set(states))
    if unknown:
        raise SynthesisError(f"bryson.max_state: {unknown} are not states of the model "
                             f"{list(states)}")
    unknown = sorted(set(max_input) - set(inputs))
    if unknown:
        raise SynthesisError(f"bryson.max_input: {unknown} are not inputs of the model "
                             f"{list(inputs)}")
    missing = [u for u in inputs if u not in max_input]
    if missing:
        raise SynthesisError(f"bryson: no maximum for the inputs {missing}; give "
                             "`max_input:` or effort limits in the spec")
    q = np.zeros(len(states))
    for i, s in enumerate(states):
        if s in max_state:
            v = float(max_state[s])
            if not (v > 0 and math.isfinite(v)):
                raise SynthesisError(f"bryson.max_state.{s} must be a positive number (got {v})")
            q[i] = 1.0 / v**2
    r = np.zeros(len(inputs))
    for j, u in enumerate(inputs):
        v = float(max_input[u])
        if not (v > 0 and math.isfinite(v)):
            raise SynthesisError(f"bryson.max_input.{u} must be a positive number (got {v})")
        r[j] = 1.0 / v**2
    if not q.any():
        raise SynthesisError("bryson.max_state names no state of the model")
    return np.diag(q), np.diag(r)


def natural_frequency(damping: float, bandwidth: float) -> float:
    """ω_n of the second-order system with damping ζ and -3 dB bandwidth ω_b [1]_.

    ω_b = ω_n √(1 − 2ζ² + √(4ζ⁴ − 4ζ² + 2)) for T(s) = ω_n² / (s² + 2ζω_n s + ω_n²).

    Parameters
    ----------
    damping
        Damping ratio ζ.
    bandwidth
        Closed-loop bandwidth in rad/s.

    Returns
    -------
    float
        ω_n in rad/s.

    References
    ----------
    .. [1] K. Ogata, *Modern Control Engineering*, 5th ed., Prentice Hall, 2010, sec. 8-2
       (bandwidth of the standard second-order system).
    """
    z = float(damping)
    return float(bandwidth) / math.sqrt(1 - 2 * z**2 + math.sqrt(4 * z**4 - 4 * z**2 + 2))


def poles_from_requirements(n: int, *, damping: float, bandwidth: float,
                            spread: float = 0.25) -> list[complex]:
    """``n`` closed-loop poles with damping ζ and bandwidth at least ω_b [1]_.

    Pole pair k (k = 0, 1, ...) is −ζω_k ± jω_k√(1 − ζ²) with ω_k = ω_n (1 + spread k)
    and ω_n = `natural_frequency` (ζ, ω_b); for ζ >= 1 the pair is real,
    −ω_k (ζ ± √(ζ² − 1)). An odd n adds the real pole −ω_n (1 + spread k). The pairs
    are kept apart (distinct poles can be placed with any number of inputs); the slowest
    pair sets the bandwidth.

    Parameters
    ----------
    n
        Number of poles.
    damping
        Damping ratio ζ.
    bandwidth
        Closed-loop bandwidth in rad/s.
    spread
        Relative spacing of the extra real poles.

    Returns
    -------
    list of complex
        The poles.

    References
    ----------
    .. [1] K. Ogata, *Modern Control Engineering*, 5th ed., Prentice Hall, 2010, sec. 8-2.
    """
    if not damping > 0:
        raise SynthesisError(f"place.damping must be > 0 (got {damping})")
    if not bandwidth > 0:
        raise SynthesisError(f"place.bandwidth must be > 0 (got {bandwidth})")
    wn = natural_frequency(damping, bandwidth)
    out: list[complex] = []
    k = 0
    while len(out) + 2 <= n:
        w = wn * (1 + spread * k)
        if damping < 1:
            re, im = -damping * w, w * math.sqrt(1 - damping**2)
            out += [complex(re, im), complex(re, -im)]
        else:
            d = math.sqrt(damping**2 - 1)
            # a double real pole would need two inputs: split it by 1 %
            out += [complex(-w * (damping - d), 0), complex(-w * (damping + d) * (1.01 if d == 0
                                                                                   else 1), 0)]
        k += 1
    if len(out) < n:
        out.append(complex(-wn * (1 + spread * k), 0))
    return out


__all__ = ["bryson_weights", "natural_frequency", "poles_from_requirements"]
