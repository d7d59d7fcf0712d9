"""The state-feedback gain a controller's ``design:`` block produces (tune, simulate, verify)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.linearize import StateSpace
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import StateFeedback
from ctrlcheck.synthesize.requirements import bryson_weights, poles_from_requirements
from ctrlcheck.synthesize.state_feedback import (
    StateFeedbackDesign,
    design_dlqr,
    design_lqr,
    place_poles,
)

Array = NDArray[np.float64]


def design_coordinates(c: StateFeedback, ss: StateSpace) -> StateSpace:
    """Return the model the design is made on.

    The output coordinates when ``design.coordinates`` says so, else ``ss``.

    Parameters
    ----------
    c
        The state-feedback controller.
    ss
        The (linearized) state space.

    Returns
    -------
    StateSpace
        ``ss`` or its output-coordinate form.
    """
    d = c.design
    assert d is not None
    if d.coordinates == "outputs" or (d.coordinates == "auto" and ss.T is not None):
        return ss.in_output_coordinates()
    return ss


def design_weights(spec: Spec, name: str, ss: StateSpace, *,
                   input_limits: Any = None) -> tuple[Any, Any]:
    """(Q, R) of controller ``name``'s design: ``Q``/``R`` as written or Bryson's rule.

    Parameters
    ----------
    spec
        The loaded spec.
    name
        The controller's name in the spec.
    ss
        The (linearized) state space.
    input_limits
        Effort limits per input (Bryson's rule), or None.

    Returns
    -------
    tuple
        (Q, R), each None when not given.
    """
    c = spec.model.controllers[name]
    assert isinstance(c, StateFeedback) and c.design is not None
    d = c.design
    base: tuple[str | int, ...] = ("controllers", name, "design")

    def weights(key: str, value: Any) -> Any:
        if value is None:
            return None
        if isinstance(value, list):
            if value and isinstance(value[0], list):
                return np.array([[spec.value(base + (key, i, j), v) for j, v in enumerate(r)]
                                 for i, r in enumerate(value)])
            return np.diag([spec.value(base + (key, i), v) for i, v in enumerate(value)])
        return spec.value(base + (key,), value)

    if d.bryson is None:
        return weights("Q", d.Q), weights("R", d.R)
    b = d.bryson
    bb = base + ("bryson",)
    xs = {k: spec.value(bb + ("max_state", k), v) for k, v in b.max_state.items()}
    if b.max_input is not None:
        us = {k: spec.value(bb + ("max_input", k), v) for k, v in b.max_input.items()}
    else:
        lim = np.asarray(input_limits if input_limits is not None else [], float)
        us = {u: float(lim[j]) for j, u in enumerate(ss.inputs)
              if j < lim.size and np.isfinite(lim[j])}
    return bryson_weights(ss.states, ss.inputs, max_state=xs, max_input=us)


def design_poles(spec: Spec, name: str, ss: StateSpace) -> list[complex]:
    """Poles of a ``place`` design: ``poles:`` as written, or from ``place:`` requirements.

    Parameters
    ----------
    spec
        The loaded spec.
    name
        The controller's name in the spec.
    ss
        The (linearized) state space.

    Returns
    -------
    list of complex
        The poles.
    """
    c = spec.model.controllers[name]
    assert isinstance(c, StateFeedback) and c.design is not None
    d = c.design
    base: tuple[str | int, ...] = ("controllers", name, "design")
    if d.poles is not None:
        return [complex(spec.value(base + ("poles", i, 0), p[0]),
                        spec.value(base + ("poles", i, 1), p[1])) if isinstance(p, list)
                else complex(spec.value(base + ("poles", i), p))
                for i, p in enumerate(d.poles)]
    if d.place is None:
        raise spec.error(base, "method place needs `poles:` or `place: {damping, bandwidth}`")
    zeta = spec.value(base + ("place", "damping"), d.place.damping)
    wb = spec.value(base + ("place", "bandwidth"), d.place.bandwidth)
    return poles_from_requirements(ss.n, damping=zeta, bandwidth=wb)


def design_from_spec(spec: Spec, name: str, ss: StateSpace, *, sample_time: float | None = None,
                     input_limits: Any = None) -> StateFeedbackDesign:
    """Run controller ``name``'s ``design:`` (lqr, dlqr, place; Bryson's rule; damping/bandwidth).

    Parameters
    ----------
    ss
        The linearization about the controller's point (plant coordinates; the
        design's ``coordinates`` are applied here).
    sample_time
        For dlqr (the controller's ``sample_time``).
    input_limits
        Effort limits in ``ss.inputs`` order, Bryson's default ``max_input``.

    Returns
    -------
    StateFeedbackDesign
        The designed gain.
    """
    c = spec.model.controllers[name]
    assert isinstance(c, StateFeedback) and c.design is not None
    d = c.design
    ssd = design_coordinates(c, ss)
    method = "place" if d.place is not None and d.method == "lqr" and d.poles is None \
        and d.Q is None and d.bryson is None else d.method
    if method == "place":
        return place_poles(ssd, design_poles(spec, name, ssd))
    Q, R = design_weights(spec, name, ssd, input_limits=input_limits)
    if method == "dlqr":
        if sample_time is None:
            raise spec.error(("controllers", name), "a dlqr design needs the controller's "
                             "sample_time")
        return design_dlqr(ssd, sample_time=sample_time, Q=Q, R=R, per_block=d.per_block)
    return design_lqr(ssd, Q=Q, R=R, per_block=d.per_block)


__all__ = ["design_coordinates", "design_from_spec", "design_poles", "design_weights"]
