"""What a simulation returns: `Trajectory`, its `Status`, and the `Measurement` options.

Shared by the mechanical kernel (`ctrlcheck.simulate.core`) and the linear path
(`ctrlcheck.simulate.linear`), which therefore do not import each other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.simulate.codes import KernelStatus
from ctrlcheck.simulate.metrics import Metrics
from ctrlcheck.spec import dot

Array = NDArray[np.float64]
#: controller period when the controller gives no sample_time (s)
DEFAULT_SAMPLE_TIME = 1e-3
#: duration of a run without a task (s)
DEFAULT_DURATION = 10.0
#: cutoff of the velocity filter (Hz)
DEFAULT_CUTOFF_HZ = 50.0


class Status(StrEnum):
    """How a simulation ended."""

    OK = "ok"
    #: the model cannot be evaluated: the constraint Jacobian ∂γ/∂ρ_dependent is singular
    #: (a five-bar whose links align) or the inertia matrix is not positive definite
    #: (the (δ, ε) angles of a pendulum fallen to 90°)
    SINGULAR = "singular"
    DIVERGED = "diverged"  # a state left ±1e6
    #: ran to the end, but the step-halving error estimate exceeds the tolerance (e.g. an
    #: unstable or very stiff loop at the sample rate): the trajectory is not trustworthy
    INACCURATE = "inaccurate"


@dataclass(frozen=True)
class Measurement:
    """How the controller sees the plant.

    Attributes
    ----------
    encoder_counts
        Counts per revolution per coordinate (per metre for prismatic ones); None or 0:
        exact. Positions are rounded to the nearest count (Pérez Méndez 2022, Table 4.1:
        1 024 000, 1 024 000, 655 360).
    velocity
        ``true`` (the exact q̇), ``difference`` ((q_k − q_{k−1}) / h of the measured
        positions) or ``filtered`` (that difference through a second-order Butterworth
        low-pass at ``cutoff_hz``, discretized by the bilinear transform with
        pre-warping; Alvarado, Campa & Ollervides, sec. V filters its differentiated encoders with
        second-order low-pass filters, cutoff not stated).
    cutoff_hz
        Cutoff of the velocity filter.
    delay
        Apply each command one sample late (computation delay).
    """

    encoder_counts: tuple[float, ...] | None = None
    velocity: Literal["true", "difference", "filtered"] = "true"
    cutoff_hz: float = DEFAULT_CUTOFF_HZ
    delay: bool = False


@dataclass(frozen=True)
class Trajectory:
    """A simulated run, sampled at the controller instants t_k = k h.

    ``u`` is the input applied on [t_k, t_{k+1}) (after saturation and delay),
    ``u_cmd`` what the law commanded at t_k before saturation.
    """

    spec_name: str
    controller: str
    coordinates: tuple[str, ...]
    inputs: tuple[str, ...]
    t: Array
    q: Array
    qd: Array
    u: Array
    u_cmd: Array
    q_ref: Array
    metrics: Metrics
    status: Status
    sample_time: float
    substeps: int
    error_estimate: float
    tolerance: float
    constraint_residual: float
    rest_events: int
    breakaways: int
    simulate_s: float
    method: str
    law: str
    notes: tuple[str, ...] = ()
    limits: Array = field(default_factory=lambda: np.zeros(0))
    #: velocity limit per coordinate (NaN: none), checked by ``simulate.<c>.peak_velocity``
    velocity_limits: Array = field(default_factory=lambda: np.zeros(0))
    #: times a joint hit one of its stops (velocity into the stop removed)
    stop_contacts: int = 0
    #: samples the task asked for (t_end = planned_samples · h); -1: as many as were run
    planned_samples: int = -1

    @property
    def final_state(self) -> Array:
        """(q(T), q̇(T))."""
        return np.concatenate([self.q[-1], self.qd[-1]])

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary: metrics, timing, final state, integration details."""
        def num(x: float) -> float | None:
            return float(x) if math.isfinite(x) else None

        return {
            "spec": self.spec_name, "controller": self.controller, "law": self.law,
            "status": self.status.value,
            "coordinates": list(self.coordinates), "inputs": list(self.inputs),
            "metrics": self.metrics.to_dict(),
            "timing": {"simulate_s": self.simulate_s},
            "final_state": [num(v) for v in self.final_state],
            "integration": {"method": self.method, "sample_time": self.sample_time,
                            "substeps": self.substeps, "step": self.sample_time / self.substeps,
                            "error_estimate": num(self.error_estimate),
                            "tolerance": self.tolerance,
                            "constraint_residual": num(self.constraint_residual),
                            "rest_events": self.rest_events, "breakaways": self.breakaways},
            "notes": list(self.notes),
        }

    def to_pandas(self) -> Any:
        """Return the samples as a pandas ``DataFrame`` indexed by t (columns of `to_csv`).

        Returns
        -------
        pandas.DataFrame

        Raises
        ------
        ImportError
            pandas is not installed (it is not a dependency of ctrlcheck).
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Trajectory.to_pandas() needs pandas: pip install pandas") from None
        cols = (list(self.coordinates) + [dot(c) for c in self.coordinates]
                + [f"{c}_ref" for c in self.coordinates] + list(self.inputs)
                + [f"{u}_cmd" for u in self.inputs])
        data = np.column_stack([self.q, self.qd, self.q_ref, self.u, self.u_cmd])
        return pd.DataFrame(data, columns=cols, index=pd.Index(self.t, name="t"))

    def to_csv(self) -> str:
        """Columns t, q, q̇, q_d, u, u_cmd (SI units, radians)."""
        cols = (["t"] + list(self.coordinates) + [dot(c) for c in self.coordinates]
                + [f"{c}_ref" for c in self.coordinates] + list(self.inputs)
                + [f"{u}_cmd" for u in self.inputs])
        data = np.column_stack([self.t, self.q, self.qd, self.q_ref, self.u, self.u_cmd])
        lines = [",".join(cols)]
        lines += [",".join(f"{v:.10g}" for v in row) for row in data]
        return "\n".join(lines) + "\n"


_FROM_KERNEL = {KernelStatus.OK: Status.OK, KernelStatus.SINGULAR: Status.SINGULAR,
                KernelStatus.DIVERGED: Status.DIVERGED}


def status_of(code: float) -> Status:
    """Name a kernel status code (slot ``Stat.STATUS`` of its ``stats``) as a `Status`.

    Parameters
    ----------
    code
        A `ctrlcheck.simulate.codes.KernelStatus` value (int or the float in ``stats``).

    Returns
    -------
    Status
    """
    return _FROM_KERNEL[KernelStatus(int(code))]


__all__ = ["DEFAULT_CUTOFF_HZ", "DEFAULT_DURATION", "DEFAULT_SAMPLE_TIME", "Measurement",
           "Status", "Trajectory", "status_of"]
