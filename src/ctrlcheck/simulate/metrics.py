"""Performance indices (typed): L2 of Pérez Méndez 2022, eq. (4.2), settling, overshoot, effort.

The numbers are computed by the compiled `_metrics.indices` (the same code the
batch simulations run), so a single run and a batch report identical values;
see `_metrics.py` for the definitions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
RAD2DEG = 180.0 / math.pi
#: a pendulum "stayed up" while its tilt never reached this (rad): past horizontal it has fallen
FALLEN_TILT = math.pi / 2


@dataclass(frozen=True)
class Metrics:
    """Indices of one trajectory (SI units; angles in rad unless the name says deg).

    Attributes
    ----------
    l2_rad, l2_deg
        √((1/T) ∫ ‖q̃‖²), Pérez Méndez 2022, eq. (4.2); ``l2_deg`` is None when some coordinate is
        prismatic (a mixed norm in degrees would mean nothing).
    settling_time
        2 % settling time per coordinate (s); NaN: no step, or not settled by T.
    overshoot
        Percent of the step per coordinate (NaN without a step).
    steady_state_error
        q̃(T) per coordinate (rad or m).
    peak_effort, rms_effort, time_in_saturation
        Per input (N m, N or V; seconds).
    peak_tilt_deg, final_tilt_deg, stayed_up
        For underactuated plants: the largest |q̃| of an unactuated coordinate over the
        run and at T (degrees), and whether the tilt stayed below 90°; None otherwise.
    duration
        T (s).
    """

    l2_rad: float
    l2_deg: float | None
    settling_time: tuple[float, ...]
    overshoot: tuple[float, ...]
    steady_state_error: tuple[float, ...]
    peak_effort: tuple[float, ...]
    rms_effort: tuple[float, ...]
    time_in_saturation: tuple[float, ...]
    peak_tilt_deg: float | None
    final_tilt_deg: float | None
    stayed_up: bool | None
    duration: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (NaN -> None)."""
        def num(x: float | None) -> float | None:
            return None if x is None or not math.isfinite(x) else float(x)

        return {
            "l2_rad": num(self.l2_rad), "l2_deg": num(self.l2_deg),
            "settling_time": [num(v) for v in self.settling_time],
            "overshoot": [num(v) for v in self.overshoot],
            "steady_state_error": [num(v) for v in self.steady_state_error],
            "peak_effort": [num(v) for v in self.peak_effort],
            "rms_effort": [num(v) for v in self.rms_effort],
            "time_in_saturation": [num(v) for v in self.time_in_saturation],
            "peak_tilt_deg": num(self.peak_tilt_deg),
            "final_tilt_deg": num(self.final_tilt_deg),
            "stayed_up": self.stayed_up,
            "duration": self.duration,
        }


def from_arrays(h: float, l2: float, ts: Array, os_: Array, sse: Array, peak: Array,
                rms: Array, sat: Array, tilt: Array, *, revolute: Array, unactuated: Array,
                duration: float) -> Metrics:
    """Wrap the kernel's index arrays."""
    under = bool(np.any(unactuated))
    return Metrics(
        l2_rad=float(l2), l2_deg=float(l2) * RAD2DEG if bool(np.all(revolute)) else None,
        settling_time=tuple(float(v) for v in ts), overshoot=tuple(float(v) for v in os_),
        steady_state_error=tuple(float(v) for v in sse),
        peak_effort=tuple(float(v) for v in peak), rms_effort=tuple(float(v) for v in rms),
        time_in_saturation=tuple(float(v) for v in sat),
        peak_tilt_deg=float(tilt[0]) * RAD2DEG if under else None,
        final_tilt_deg=float(tilt[1]) * RAD2DEG if under else None,
        stayed_up=bool(tilt[0] < FALLEN_TILT) if under else None,
        duration=float(duration),
    )


def compute_metrics(t: Array, q: Array, q_ref: Array, u: Array, *,
                    u_cmd: Array | None = None, limits: Array | None = None,
                    unactuated: Array | None = None, revolute: Array | None = None
                    ) -> Metrics:
    """Compute the indices of a trajectory sampled at a constant step (from any source).

    Parameters
    ----------
    t
        Sample instants, equally spaced from t[0].
    q, q_ref
        Positions and targets, shape (K + 1, n).
    u
        Applied inputs, shape (K + 1, m) (held over [t_k, t_k+1)).
    u_cmd, limits
        Commanded inputs and their limits (NaN: none) for the time in saturation.
    unactuated, revolute
        Masks over the coordinates (tilt indices; degrees).
    """
    from ctrlcheck.simulate import codegen

    t = np.asarray(t, float)
    q = np.atleast_2d(np.asarray(q, float))
    q_ref = np.broadcast_to(np.asarray(q_ref, float), q.shape).copy()
    u = np.asarray(u, float).reshape(len(t), -1)
    ucmd = u if u_cmd is None else np.asarray(u_cmd, float).reshape(u.shape)
    m = u.shape[1]
    lim = np.full(m, np.nan) if limits is None else np.asarray(limits, float).reshape(m)
    n = q.shape[1]
    unact = np.zeros(n, bool) if unactuated is None else np.asarray(unactuated, bool)
    rev = np.ones(n, bool) if revolute is None else np.asarray(revolute, bool)
    if len(t) < 2:
        raise ValueError("need at least two samples")
    steps = np.diff(t)
    h = float(steps.mean())
    if not np.allclose(steps, h, rtol=1e-9, atol=1e-12):
        raise ValueError("the samples must be equally spaced")
    mod = codegen.metrics_module()
    e = q_ref - q
    out = [np.zeros(1), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(m), np.zeros(m),
           np.zeros(m), np.zeros(2)]
    mod.indices(h, np.ascontiguousarray(e), np.ascontiguousarray(u), np.ascontiguousarray(ucmd),
                lim, unact, len(t), *out)
    return from_arrays(h, out[0][0], *out[1:], revolute=rev, unactuated=unact,
                       duration=float(t[-1] - t[0]))
