"""Simulation of a ``linear`` spec: x' = A x + B u under a sampled state feedback.

The same sampling as the mechanical kernel (zero-order hold at the controller's
``sample_time``, saturation-free since a linear spec declares no limits), but
the plant is linear, so each controller period is integrated exactly: with the
input held, x_{k+1} = e^{A h} x_k + ∫₀ʰ e^{A s} ds B u_k (Van Loan's block
exponential). This path is plain numpy; it has no friction or measurement
options (a linear spec has no joints).
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import expm

from ctrlcheck.errors import SimulationError
from ctrlcheck.linearize import linearize
from ctrlcheck.model import LinearModel
from ctrlcheck.simulate.laws import AnyController
from ctrlcheck.simulate.metrics import from_arrays
from ctrlcheck.simulate.trajectory import (
    DEFAULT_DURATION,
    DEFAULT_SAMPLE_TIME,
    Status,
    Trajectory,
)
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import StateFeedback


def _feedback(model: LinearModel, spec: Spec, controller: str | AnyController | None,
              sample_time: float | None
              ) -> tuple[str, AnyController | None, NDArray[np.float64], float | None]:
    """Return the controller's label, object, gain over the model's states and period."""
    n, m = len(model.states), len(model.inputs)
    name = controller if isinstance(controller, str) else None
    ctrl = spec.model.controllers.get(name) if name is not None else controller
    if name is not None and ctrl is None:
        raise SimulationError(f"{spec.path}: no controller {name!r}; the spec has "
                              f"{sorted(spec.model.controllers) or 'none'}")
    K = np.zeros((m, n))
    h = sample_time
    label = name or "open_loop"
    if ctrl is not None:
        if not isinstance(ctrl, StateFeedback) or ctrl.K is None:
            raise SimulationError("a linear spec can be simulated with a state_feedback "
                                  "controller that has K")
        base = ("controllers", label)
        Kr = spec.matrix(base + ("K",), ctrl.K)
        K = linearize(model, spec).gain_in_states(Kr, ctrl.states)
        if h is None and ctrl.sample_time is not None:
            h = spec.value(base + ("sample_time",), ctrl.sample_time)
    return label, ctrl, K, h


def simulate_linear(model: LinearModel, spec: Spec, controller: str | AnyController | None, *,
                    duration: float | None = None, initial: Mapping[str, Any] | None = None,
                    sample_time: float | None = None,
                    open_loop_input: Sequence[float] | None = None,
                    **_ignored: Any) -> Trajectory:
    """Simulate x' = A x + B u with u = −K x held over each period (exact discretization).

    Parameters
    ----------
    model
        The linear plant.
    spec
        Its spec.
    controller
        A state-feedback controller of the spec (by name or object), or None (open loop).
    duration, initial, sample_time, open_loop_input
        As in `ctrlcheck.simulate.simulate`.
    **_ignored
        Options of the mechanical simulation that a linear plant does not have.

    Returns
    -------
    Trajectory
        The states in ``q`` (``qd`` unused).

    Raises
    ------
    SimulationError
        An unknown controller or state, or a controller that is not a state feedback.
    """
    n, m = len(model.states), len(model.inputs)
    label, ctrl, K, h = _feedback(model, spec, controller, sample_time)
    u0 = np.zeros(m) if open_loop_input is None else np.asarray(open_loop_input, float)
    h = DEFAULT_SAMPLE_TIME if h is None else float(h)
    T = DEFAULT_DURATION if duration is None else float(duration)
    nsamp = max(1, round(T / h))
    x = np.zeros(n)
    for s, v in (initial or {}).items():
        if s not in model.states:
            raise SimulationError(f"{s!r} is not a state of {model.name}; expected one of "
                                  f"{list(model.states)}")
        x[model.states.index(s)] = float(v)
    big = np.zeros((n + m, n + m))
    big[:n, :n] = model.A * h
    big[:n, n:] = model.B * h
    E = expm(big)
    Ad, Bd = E[:n, :n], E[:n, n:]
    X = np.zeros((nsamp + 1, n))
    U = np.zeros((nsamp + 1, m))
    t0 = time.perf_counter()
    for k in range(nsamp + 1):
        u = u0 - K @ x
        X[k], U[k] = x, u
        x = Ad @ x + Bd @ u
    wall = time.perf_counter() - t0
    e = -X
    nz = np.zeros(n)
    l2 = math.sqrt(np.sum(0.5 * h * (np.sum(e[:-1] ** 2, 1) + np.sum(e[1:] ** 2, 1))) / T)
    peak = np.abs(U[:-1]).max(0) if m else np.zeros(0)
    rms = np.sqrt((U[:-1] ** 2).mean(0)) if m else np.zeros(0)
    metrics = from_arrays(h, l2, np.full(n, np.nan), np.full(n, np.nan), e[-1], peak, rms,
                          np.zeros(m), np.zeros(2), revolute=np.zeros(n, bool),
                          unactuated=nz.astype(bool), duration=nsamp * h)
    return Trajectory(
        spec_name=spec.name, controller=label, coordinates=model.states, inputs=model.inputs,
        t=np.asarray(np.arange(nsamp + 1) * h, dtype=np.float64), q=X, qd=np.zeros_like(X), u=U,
        u_cmd=U.copy(), q_ref=np.zeros_like(X), metrics=metrics, status=Status.OK,
        sample_time=h, substeps=1, error_estimate=0.0, tolerance=0.0, constraint_residual=0.0,
        rest_events=0, breakaways=0, simulate_s=wall,
        method="exact zero-order-hold discretization of x' = A x + B u (matrix exponential)",
        law="u = u0 − K x" if ctrl is not None else "open loop",
        notes=("a linear spec: the states are in `q`, `qd` is unused",),
        limits=np.full(m, np.nan))
