"""Control laws as the kernel runs them: a spec's controller -> gain arrays.

Laws (q̃ = q_d − q, all in SI units and radians; measured q and q̇ as the
hardware has them, see `ctrlcheck.simulate.Measurement`):

* ``state_feedback``: u = u* − K (x − x_ref), x = (q, q̇) with x_ref = (q_d, 0), or, when
  the gain is written over the spec's output coordinates (Alvarado, Campa & Ollervides:
  platform x, y and
  tilts δ, ε), x = (h(q), ∂h/∂q q̇) computed from the measured q through the nonlinear
  output map and x_ref = (h(q*), 0), which is what the hardware computes from its
  encoders. u* is the operating point's input.
* ``pd``: τ = Kp q̃ − Kv q̇ + g(q) (Pérez Méndez 2022, sec. 4.1; Takegaki & Arimoto 1981).
* ``pid``: τ = Kp q̃ + Ki ∫q̃ − Kv q̇ + g(q), Pérez Méndez 2022, eq. (3.43).
* ``pid_tanh``: τ = Kp s(α q̃) + Ki ∫s(α q̃) − Kv s(α q̇) + g(q), Pérez Méndez 2022, eq. (3.57), with
  s(x) = sinh x / (1 + cosh x) = tanh(x / 2) (half-angle identity; checked in the tests).
  The last paragraph of Pérez Méndez 2022, sec. 4.4 writes the derivative action as
  Kv sinh(q̇) / (1 + cosh(α q̇)), without α in the numerator: a misprint, since
  (3.57) and the list of algorithms in sec. 4.1 both have sinh(α q̇), and only that
  form is the odd, bounded s(α q̇) the stability argument of sec. 3.5 uses.

The gravity term is present when ``gravity_compensation`` is true and is
evaluated with the controller's model parameters (nominal unless told
otherwise), at the measured q. The torques τ become inputs through the
constant input map: u = E⁻¹ τ (for DC motors E = r Ka / Ra per joint, Alvarado, Campa &
Ollervides, eq. (9)), so PD/PID laws need one input per coordinate.

The integral is updated at the sample rate by forward Euler, z_{k+1} = z_k + h e_k.
Anti-windup (``anti_windup``):

* ``none``: integrate always.
* ``clamp``: conditional integration; while the input of joint i is saturated and
  e_i has the sign of the commanded τ_i (integrating would push further into the
  limit), z_i is held.
* ``back_calculation``: ż_i = e_i + (τ_sat,i − τ_i) / (Ki_ii T_t,i), with the tracking
  time constant T_t = √(T_i T_d) = √(Kv_ii / Ki_ii) (Åström & Hägglund, *Advanced
  PID Control*, ISA 2006, sec. 3.5).

For a time-varying target the regulator form is kept as published (the damping
acts on q̇, not on q̇_d − q̇).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import LinearizationError, SimulationError
from ctrlcheck.linearize import StateSpace, linearize
from ctrlcheck.model import Plant
from ctrlcheck.simulate.codes import ANTI_WINDUP_IDS, LAW_IDS, AntiWindup, LawId, LawRecord
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import PD, PID, PIDTanh, StateFeedback

Array = NDArray[np.float64]
AnyController = StateFeedback | PD | PID | PIDTanh



@dataclass(frozen=True)
class Law:
    """Gain arrays of one control law (the kernel's `LawRecord`, with names and notes).

    Attributes
    ----------
    name, kind
        The controller's name in the spec and its kind (``pd``, ``pid``, ...).
    law
        Its `ctrlcheck.simulate.codes.LawId`.
    Kp, Kv, Ki, Kx, ustar, zstar, alpha, gravity_compensation, anti_windup, Tt
        Gains, as in `ctrlcheck.simulate.codes.LawRecord`.
    output_coordinates, Binv, Ec
        As ``sfout``, ``Binv`` and ``Ec`` of `ctrlcheck.simulate.codes.LawRecord`.
    sample_time
        The controller's period (s), None if it gives none.
    q_star
        q of the operating point a state feedback regulates to (None for PD/PID).
    description, details
        What the law computes, for reports.
    """

    name: str
    kind: str
    law: int
    Kp: Array
    Kv: Array
    Ki: Array
    Kx: Array
    ustar: Array
    zstar: Array
    alpha: float
    gravity_compensation: bool
    anti_windup: int
    Tt: Array
    output_coordinates: bool
    Binv: Array
    Ec: Array
    sample_time: float | None
    #: q of the operating point a state feedback regulates to (None for PD/PID)
    q_star: Array | None = None
    description: str = ""
    details: dict[str, Any] = field(default_factory=dict)

    def record(self) -> LawRecord:
        """Pack the arrays the kernel takes (ints and bools as plain Python values).

        Returns
        -------
        LawRecord
        """
        return LawRecord(int(self.law), self.Kp, self.Kv, self.Ki, self.Kx, self.ustar,
                         self.zstar, float(self.alpha), bool(self.gravity_compensation),
                         int(self.anti_windup), self.Tt, bool(self.output_coordinates),
                         self.Binv, self.Ec)


def _input_inverse(plant: Plant, spec: Spec, name: str, pc: Array) -> tuple[Array, Array]:
    """(E⁻¹, E) of a fully actuated, unconstrained plant at the controller's parameters."""
    base = ("controllers", name)
    if plant.constrained or plant.m != plant.n:
        raise spec.error(base, f"a joint-space {spec.model.controllers[name].kind} law needs one "
                         f"input per coordinate and no constraints; {plant.name} has inputs "
                         f"{list(plant.inputs)} for coordinates {list(plant.coordinates)}",
                         "use a state_feedback controller for underactuated or constrained "
                         "plants")
    if getattr(plant, "chain", None) is not None:
        E = plant.input_map_full()  # a rigid-body tree: pc is the packed chain, E is constant
    else:
        E = plant.with_params(**_named(plant, pc)).input_map_full()
    if abs(np.linalg.det(E)) < 1e-12 * max(1.0, float(np.abs(E).max())) ** plant.n:
        raise spec.error(base, "the input map E is singular: some coordinate has no actuator")
    return np.asarray(np.linalg.inv(E), dtype=np.float64), E


def _named(plant: Plant, p: Array) -> dict[str, float]:
    return {str(s): float(v) for s, v in zip(plant.symbolic.params, p, strict=True)}


def resolve_controller(plant: Plant, spec: Spec, name: str | None,
                       controller: AnyController | None = None, *,
                       pc: Array | None = None,
                       open_loop_input: Array | None = None) -> Law:
    """Build the `Law` of controller ``name`` of ``spec`` (or of ``controller`` if given).

    ``name=None`` and ``controller=None`` give the open loop with a constant input
    (``open_loop_input``, zeros by default).
    """
    n, m = plant.n, plant.m
    pc = plant.parameter_vector if pc is None else np.asarray(pc, float)
    one = np.zeros((1, 1))
    zeros_n = np.zeros((n, n))
    if controller is None and name is not None:
        if name not in spec.model.controllers:
            raise SimulationError(f"{spec.path}: no controller {name!r}; the spec has "
                             f"{sorted(spec.model.controllers) or 'none'}")
        controller = spec.model.controllers[name]
    label = name or (controller.kind if controller is not None else "open_loop")
    if controller is None:
        u0 = np.zeros(m) if open_loop_input is None else np.asarray(open_loop_input, float)
        if u0.shape != (m,):
            raise ValueError(f"open_loop_input needs {m} values {list(plant.inputs)}")
        return Law(label, "open_loop", LawId.OPEN_LOOP, zeros_n, zeros_n, zeros_n, one, u0,
                   np.zeros(1), 1.0, False, AntiWindup.NONE, np.ones(n), False,
                   np.zeros((max(m, 1), n)), np.zeros((n, max(m, 1))),
                   None, description="open loop, constant input")
    base: tuple[str | int, ...] = ("controllers", label)
    h = (spec.value(base + ("sample_time",), controller.sample_time)
         if controller.sample_time is not None else None)
    if isinstance(controller, StateFeedback):
        return _state_feedback(plant, spec, label, controller, h)
    Kp = spec.gain_matrix(base + ("Kp",), controller.Kp, n)
    Kv = spec.gain_matrix(base + ("Kv",), controller.Kv, n)
    Ki = (spec.gain_matrix(base + ("Ki",), controller.Ki, n) if isinstance(controller, PID)
          else zeros_n)
    Binv, E = _input_inverse(plant, spec, label, pc)
    alpha = (spec.value(base + ("alpha",), controller.alpha)
             if isinstance(controller, PIDTanh) else 1.0)
    aw = (ANTI_WINDUP_IDS[controller.anti_windup] if isinstance(controller, PID)
          else AntiWindup.NONE)
    ki, kv = np.diag(Ki), np.diag(Kv)
    Tt = np.where(ki > 0, np.sqrt(np.where(ki > 0, kv / np.where(ki > 0, ki, 1.0), 1.0)), 1.0)
    kind = controller.kind
    forms = {"pd": "τ = Kp q̃ − Kv q̇",
             "pid": "τ = Kp q̃ + Ki ∫q̃ − Kv q̇ (Pérez Méndez 2022, eq. (3.43))",
             "pid_tanh": "τ = Kp s(αq̃) + Ki ∫s(αq̃) − Kv s(αq̇), s(x) = tanh(x/2) "
                         "(Pérez Méndez 2022, eq. (3.57))"}
    desc = forms[kind] + (" + g(q)" if controller.gravity_compensation else "")
    if isinstance(controller, PID):
        desc += f"; anti-windup: {controller.anti_windup}"
    return Law(label, kind, LAW_IDS[kind], Kp, Kv, Ki, one, np.zeros(m), np.zeros(1),
               float(alpha), bool(controller.gravity_compensation), aw, Tt, False, Binv, E, h,
               description=desc)


def _state_feedback(plant: Plant, spec: Spec, name: str, c: StateFeedback,
                    h: float | None) -> Law:
    base: tuple[str | int, ...] = ("controllers", name)
    point = c.point or "home"
    try:
        ss = linearize(plant, spec, point=point)
    except LinearizationError as exc:
        raise spec.error(base, f"cannot linearize about {point!r} for this controller: {exc}"
                         ) from None
    if c.K is not None:
        K = spec.matrix(base + ("K",), c.K)
        names = tuple(c.states) if c.states is not None else ss.states
    else:
        lim = dict(zip(plant.inputs, np.asarray(plant.input_limits, float), strict=True))
        K, names = _design(spec, name, c, ss, h,
                           np.array([lim.get(u, np.nan) for u in ss.inputs], float))
    n = plant.n
    if K.shape[0] != plant.m:
        raise spec.error(base + ("K",), f"K has {K.shape[0]} rows; the plant has {plant.m} "
                         f"inputs {list(plant.inputs)}")
    q_star = ss.x0[:n].copy()
    out_states = ss.output_states
    if out_states and sorted(names) == sorted(out_states) and sorted(names) != sorted(ss.states):
        # gain over (z, ż): evaluate the nonlinear output map on the measured q
        P = np.zeros((len(names), len(out_states)))
        for i, s in enumerate(names):
            P[i, out_states.index(s)] = 1.0
        Kz = K @ P
        nz = len(out_states) // 2
        zstar = np.concatenate([plant.outputs(q_star), np.zeros(nz)])
        return Law(name, "state_feedback", LawId.STATE_FEEDBACK, np.zeros((n, n)),
                   np.zeros((n, n)),
                   np.zeros((n, n)), Kz, np.asarray(ss.u0, float).reshape(-1), zstar, 1.0,
                   False, 0, np.ones(n), True, np.zeros((max(plant.m, 1), n)),
                   np.zeros((n, max(plant.m, 1))), h, q_star=q_star,
                   description="u = u* − K (z − z*), z = (h(q), ∂h/∂q q̇) from the measured q "
                   f"(output coordinates {list(out_states[:nz])}), about {point!r}",
                   details={"K": K.tolist(), "states": list(names)})
    try:
        Kx = ss.gain_in_states(K, names)
    except LinearizationError as exc:
        raise spec.error(base + ("K",), str(exc)) from None
    return Law(name, "state_feedback", LawId.STATE_FEEDBACK, np.zeros((n, n)),
               np.zeros((n, n)), np.zeros((n, n)),
               Kx, np.asarray(ss.u0, float).reshape(-1), np.zeros(1), 1.0, False, 0, np.ones(n),
               False, np.zeros((max(plant.m, 1), n)), np.zeros((n, max(plant.m, 1))), h,
               q_star=q_star, description=f"u = u* − K (x − x_ref), x = (q, q̇), about {point!r}",
               details={"K": Kx.tolist(), "states": list(ss.states)})


def _design(spec: Spec, name: str, c: StateFeedback, ss: StateSpace, h: float | None,
            limits: Array | None = None) -> tuple[Array, tuple[str, ...]]:
    """K from the controller's ``design:`` block (same rules as ``ctrlcheck tune``)."""
    from ctrlcheck.synthesize.spec_design import design_from_spec

    des = design_from_spec(spec, name, ss, sample_time=h, input_limits=limits)
    return np.asarray(des.K, float), tuple(des.states)

