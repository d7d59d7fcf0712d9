"""Linearization about an operating point: `Plant` -> `StateSpace` (exact Jacobians).

State x = (q, q̇) of the independent coordinates, input u = the actuator inputs
(torques, or voltages with ``dc_motor`` actuators). An equilibrium of a
mechanical system has q̇* = 0 and Rᵀ(E u* − g(ρ*)) = 0, so at one

    A = [[0, I], [M̄ₜ⁻¹ ∂(Rᵀ(E u* − g))/∂q,  −M̄ₜ⁻¹ B̄_v]],   B = [[0], [M̄ₜ⁻¹ Rᵀ E]]

exactly: the derivative of M̄ₜ⁻¹ multiplies a zero force, and C̄(q, q̇) q̇ is
quadratic in q̇. M̄ₜ includes the motor inertia (Alvarado, Campa & Ollervides, eq. (10)), B̄_v is the
viscous friction; Coulomb friction is not differentiable at q̇ = 0 and is left
out (stated in `StateSpace.method`). ∂g/∂ρ and ∂D/∂ρ are symbolic Jacobians
compiled once; nothing is differenced numerically.

With ``outputs:`` that form a change of coordinates z = h(q) (e.g. the platform
position x, y and the tilts δ, ε of Alvarado, Campa & Ollervides), the model is also given in
(z, ż) through the linearized map ż = H q̇, H = ∂h/∂q (Alvarado, Campa & Ollervides, eq. (14)).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import LinearizationError
from ctrlcheck.model import LinearModel, Plant
from ctrlcheck.spec import Spec, dot

Array = NDArray[np.float64]
#: f(x*, u*) must vanish to this relative accuracy for x* to be an equilibrium.
EQUILIBRIUM_TOL = 1e-9


@dataclass(frozen=True)
class StateSpace:
    """A linear model x' = A x + B u, y = C x + D u about an operating point."""

    states: tuple[str, ...]
    inputs: tuple[str, ...]
    A: Array
    B: Array
    C: Array
    D: Array
    outputs: tuple[str, ...] = ()
    point: str = ""
    x0: Array = field(default_factory=lambda: np.zeros(0))
    u0: Array = field(default_factory=lambda: np.zeros(0))
    method: str = ""
    equilibrium_residual: float = 0.0
    #: z = T x maps to output coordinates (None when outputs are not a change of coordinates)
    T: Array | None = None
    output_states: tuple[str, ...] = ()
    input_limits: Array = field(default_factory=lambda: np.zeros(0))

    @property
    def n(self) -> int:
        """Number of states."""
        return len(self.states)

    @property
    def m(self) -> int:
        """Number of inputs."""
        return len(self.inputs)

    def to_control(self) -> Any:
        """Return this model as a python-control ``StateSpace`` with named signals.

        States and inputs keep their names; outputs are the spec's ``outputs:``
        (y = C x + D u) or, when it names none, the full state (C = I, D = 0).

        Returns
        -------
        control.StateSpace
            ``sys.state_labels``, ``sys.input_labels`` and ``sys.output_labels``
            carry the names, so ``control.lqr(sys, Q, R)`` and friends apply.
        """
        import control

        C, D, outs = self.output_equation()
        return control.ss(self.A, self.B, C, D, states=list(self.states),
                          inputs=list(self.inputs), outputs=list(outs))

    def output_equation(self) -> tuple[Array, Array, tuple[str, ...]]:
        """(C, D, output names) of y = C x + D u: the spec's outputs, else y = x (C = I)."""
        if self.C.size and self.outputs:
            return self.C, self.D, self.outputs
        return np.eye(self.n), np.zeros((self.n, self.m)), self.states

    def in_output_coordinates(self) -> StateSpace:
        """Return the same model in z = T x (Alvarado, Campa & Ollervides, eq. (14)).

        Raises `LinearizationError` when the outputs do not form a change of coordinates.
        """
        if self.T is None:
            raise LinearizationError("the spec's outputs do not form a change of coordinates "
                                     "(need one output per coordinate with ∂h/∂q invertible)")
        Ti = np.linalg.inv(self.T)
        C = np.eye(self.n)
        return replace(self, states=self.output_states, A=self.T @ self.A @ Ti, B=self.T @ self.B,
                       C=C, D=np.zeros((self.n, self.m)), outputs=self.output_states,
                       x0=self.T @ self.x0 if self.x0.size else self.x0,
                       method=self.method + "; in output coordinates z = T x, T = diag(H, H), "
                       "H = ∂h/∂q (Alvarado, Campa & Ollervides, eq. (14))", T=None,
                       output_states=())

    def gain_in_states(self, K: Array, names: tuple[str, ...] | list[str] | None) -> Array:
        """Express a gain given over ``names`` over this model's states.

        ``names`` is a permutation of these states or of the output-coordinate states.
        """
        K = np.atleast_2d(np.asarray(K, dtype=float))
        if K.shape[0] != self.m:
            raise LinearizationError(f"the gain has {K.shape[0]} rows; the plant has {self.m} "
                                     f"inputs {list(self.inputs)}")
        if names is None:
            names = self.states
        names = tuple(names)
        if K.shape[1] != len(names):
            raise LinearizationError(f"the gain has {K.shape[1]} columns for {len(names)} "
                                     f"states {list(names)}")
        for basis, T in ((self.states, np.eye(self.n)), (self.output_states, self.T)):
            if T is not None and sorted(names) == sorted(basis):
                P = np.zeros((len(names), self.n))
                for i, s in enumerate(names):
                    P[i, basis.index(s)] = 1.0
                return K @ P @ T
        raise LinearizationError(f"the gain's states {list(names)} are neither the "
                                 f"linearization's states {list(self.states)} nor the output "
                                 f"coordinates {list(self.output_states)}")


def operating_point(spec: Spec, plant: Plant, point: str) -> tuple[Array, Array, Array | None]:
    """(q*, q̇*, u* or None) of the named operating point; ``home`` defaults to the spec's home."""
    ops = spec.model.operating_points
    q = plant.home()[list(plant.independent_indices)] if plant.constrained else np.zeros(plant.n)
    qd = np.zeros(plant.n)
    u = None
    if point not in ops:
        if point == "home":
            return q, qd, None
        raise LinearizationError(f"{spec.path}: no operating point {point!r}; the spec has "
                                 f"{sorted(ops) or 'none'} (add it under `operating_points:`)")
    op = ops[point]
    base = ("operating_points", point)
    for c, v in op.coordinates.items():
        q[plant.coordinates.index(c)] = spec.value(base + ("coordinates", c), v)
    for c, v in (op.velocities or {}).items():
        qd[plant.coordinates.index(c)] = spec.value(base + ("velocities", c), v)
    if op.inputs is not None:
        u = np.zeros(plant.m)
        for name, v in op.inputs.items():
            if name not in plant.inputs:
                raise spec.error(base + ("inputs", name), f"{name!r} is not an input; the "
                                 f"plant's inputs are {list(plant.inputs)}")
            u[plant.inputs.index(name)] = spec.value(base + ("inputs", name), v)
    return q, qd, u


def _equilibrium_input(spec: Spec, plant: Plant, point: str, q: Array, u: Array | None,
                       where: dict[str, Any]) -> tuple[Array, float]:
    """u* with Bq u* = g(q*) (least squares when the point gives none) and its residual."""
    m = plant.m
    g = plant.g(q)
    Bq = plant.input_matrix(q)
    scale = max(1.0, float(np.abs(g).max(initial=0.0)), float(np.abs(Bq).max(initial=0.0)))
    if u is None:
        if m:
            u = np.asarray(np.linalg.lstsq(Bq, g, rcond=None)[0], dtype=float)
        else:
            u = np.zeros(0)
        residual = float(np.abs(Bq @ u - g).max(initial=0.0)) / scale
        if residual > EQUILIBRIUM_TOL:
            raise LinearizationError(
                f"{spec.path}: operating point {point!r} at {where} is not an equilibrium: the "
                f"gravity torques {np.round(g, 6).tolist()} cannot be balanced by the inputs "
                f"{list(plant.inputs)} (residual {residual:.3g}); choose a point where the "
                "unactuated coordinates are balanced")
    else:
        residual = float(np.abs(Bq @ u - g).max(initial=0.0)) / scale
        if residual > EQUILIBRIUM_TOL:
            raise LinearizationError(
                f"{spec.path}: operating point {point!r} at {where} with inputs "
                f"{dict(zip(plant.inputs, u.tolist(), strict=True))} is not an equilibrium: "
                f"f(x*, u*) has residual {residual:.3g} > {EQUILIBRIUM_TOL:g}; omit `inputs:` "
                "to use the equilibrium input")
    return u, residual


def _require_regular_inertia(spec: Spec, point: str, where: dict[str, Any], Mt: Array,
                             n: int) -> None:
    """Raise `LinearizationError` when M(q*) is singular (cond > 1e12)."""
    cond = np.linalg.cond(Mt) if n else 1.0
    if not np.isfinite(cond) or cond > 1e12:
        eig = np.linalg.eigvalsh((Mt + Mt.T) / 2) if n else np.zeros(0)
        raise LinearizationError(
            f"{spec.path}: the inertia matrix M(q) is singular at operating point {point!r} "
            f"{where} (smallest eigenvalue {eig.min(initial=0.0):.3g}, condition number "
            f"{cond:.3g}); the accelerations are not determined there. Check for links "
            "without mass or inertia about their joint axis (e.g. a massless last link), "
            "or add the drive-train inertia with `motor:`")


def linearize(model: Plant | LinearModel, spec: Spec, *, point: str = "home") -> StateSpace:
    """Linearize about a named operating point with exact Jacobians.

    Parameters
    ----------
    model
        The derived plant (or a linear spec's model, returned as it is).
    spec
        Its spec (operating points, outputs).
    point
        Name of the operating point (default ``home``).

    Returns
    -------
    StateSpace

    Raises
    ------
    LinearizationError
        The point is not an equilibrium (f(x*, u*) ≠ 0 beyond `EQUILIBRIUM_TOL`),
        or no input can hold it there.
    """
    if isinstance(model, LinearModel):
        return StateSpace(model.states, model.inputs, model.A, model.B,
                          model.C if model.C.size else np.zeros((0, len(model.states))),
                          model.D if model.D.size else np.zeros((0, len(model.inputs))),
                          outputs=model.outputs, point="home",
                          x0=np.zeros(len(model.states)), u0=np.zeros(len(model.inputs)),
                          method="linear spec: A, B as given",
                          input_limits=np.full(len(model.inputs), np.nan))
    plant = model
    q, qd, u = operating_point(spec, plant, point)
    n, m = plant.n, plant.m
    where = dict(zip(plant.coordinates, np.round(q, 6).tolist(), strict=True))
    if np.any(qd != 0):
        raise LinearizationError(f"{spec.path}: operating point {point!r} has nonzero "
                                 f"velocities; a mechanical equilibrium needs q̇ = 0")
    u, residual = _equilibrium_input(spec, plant, point, q, u, where)
    Mt = plant.M(q, with_actuators=True)
    Kq = plant.generalized_force_jacobian(q, u)
    Bv = plant.viscous_matrix(q)
    Bq = plant.input_matrix(q)
    _require_regular_inertia(spec, point, where, Mt, n)
    Minv = np.linalg.inv(Mt)
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = Minv @ Kq
    A[n:, n:] = -Minv @ Bv
    B = np.zeros((2 * n, m))
    B[n:, :] = Minv @ Bq
    states = tuple(plant.coordinates) + tuple(dot(c) for c in plant.coordinates)
    outs = tuple(plant.symbolic.outputs)
    H = plant.output_jacobian(q)
    C = np.hstack([H, np.zeros_like(H)]) if outs else np.zeros((0, 2 * n))
    T = None
    if len(outs) == n and n and np.linalg.cond(H) < 1e10:
        T = np.block([[H, np.zeros((n, n))], [np.zeros((n, n)), H]])
    friction = "; Coulomb friction omitted (not differentiable at q̇ = 0)" if np.any(
        plant.friction["coulomb"]) else ""
    return StateSpace(
        states=states, inputs=tuple(plant.inputs), A=A, B=B, C=C, D=np.zeros((C.shape[0], m)),
        outputs=outs, point=point, x0=np.concatenate([q, qd]), u0=np.asarray(u, float),
        method=("exact Jacobian of the symbolic model" if plant.chain is None else
                "exact Jacobian (Pinocchio's analytical RNEA derivatives)")
        + " at an equilibrium (q̇* = 0)" + friction,
        equilibrium_residual=residual, T=T,
        output_states=tuple(outs) + tuple(dot(o) for o in outs) if T is not None else (),
        input_limits=plant.input_limits,
    )


@dataclass(frozen=True)
class Block:
    """An independent subsystem: states and inputs that couple only among themselves."""

    states: tuple[str, ...]
    inputs: tuple[str, ...]
    state_index: tuple[int, ...]
    input_index: tuple[int, ...]


#: Entries below this fraction of the largest |A| (|B|) entry count as zero when decoupling.
DECOUPLING_TOL = 1e-9


def decouple(ss: StateSpace, *, tol: float = DECOUPLING_TOL) -> list[Block]:
    """Independent subsystems: connected components of the state/input coupling graph.

    States i and j are linked when |A_ij| or |A_ji| exceeds ``tol`` times the
    largest |A| entry; state i and input k when |B_ik| exceeds ``tol`` times the
    largest |B| entry (Alvarado, Campa & Ollervides, sec. IV: the spherical pendulum at home splits
    into the (x, δ) and (y, ε) planar pendula).
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    n, m = ss.n, ss.m
    a_scale = float(np.abs(ss.A).max()) or 1.0
    b_scale = float(np.abs(ss.B).max()) or 1.0
    adj = np.zeros((n + m, n + m), dtype=bool)
    adj[:n, :n] = np.abs(ss.A) > tol * a_scale
    adj[:n, n:] = np.abs(ss.B) > tol * b_scale
    adj = adj | adj.T
    count, labels = connected_components(csr_matrix(adj), directed=False)
    blocks = []
    for c in range(count):
        si = tuple(int(i) for i in np.flatnonzero(labels[:n] == c))
        ui = tuple(int(i) for i in np.flatnonzero(labels[n:] == c))
        if not si:
            continue
        blocks.append(Block(tuple(ss.states[i] for i in si), tuple(ss.inputs[i] for i in ui),
                            si, ui))
    blocks.sort(key=lambda b: b.state_index[0])
    return blocks


def sub_system(ss: StateSpace, block: Block) -> tuple[Array, Array]:
    """(A_b, B_b) of one block."""
    si, ui = list(block.state_index), list(block.input_index)
    return ss.A[np.ix_(si, si)], ss.B[np.ix_(si, ui)]


def controller_gain(spec: Spec, ss: StateSpace, name: str) -> tuple[Array, float | None]:
    """(K over ``ss.states``, sample time or None) of the spec's state-feedback controller.

    The gain is given over the controller's ``states:`` (a permutation of the
    linearization's states or of its output coordinates) and mapped to ``ss``.
    """
    from ctrlcheck.spec.schema import StateFeedback

    ctrl = spec.model.controllers.get(name)
    base = ("controllers", name)
    if not isinstance(ctrl, StateFeedback) or ctrl.K is None:
        raise spec.error(base, f"controller {name!r} has no state-feedback gain K (run "
                         "`ctrlcheck tune --controller NAME --write` first)")
    try:
        Kx = ss.gain_in_states(spec.matrix(base + ("K",), ctrl.K), ctrl.states)
    except LinearizationError as exc:
        raise spec.error(base + ("K",), str(exc)) from None
    h = spec.value(base + ("sample_time",), ctrl.sample_time) if ctrl.sample_time else None
    return Kx, h


# ===== PD/PID closed loops of manipulators (Pérez Méndez 2022) =========================
def pid_closed_loop(plant: Any, q_d: Array, *, Kp: Array, Kv: Array, Ki: Array | None,
                    gravity_compensation: bool, tanh_alpha: float | None = None
                    ) -> tuple[Array, tuple[str, ...], dict[str, Any]]:
    """Linearized PD/PID closed loop of a manipulator, states (∫q̃, q̃, q̇) (PD: (q̃, q̇)).

    Control law (Pérez Méndez 2022, eqs. (3.17), (3.43); PD: sec. 4.1; hyperbolic (3.57)):
    u = Kp q̃ − Kv q̇ + Ki ζ + [gc] ḡ(q), ζ' = q̃, q̃ = q_d − q. The plant is
    M̄ q̈ + C̄ q̇ + B̄v q̇ + ḡ = Rᵀ(E u) (Coulomb friction is not differentiable at
    q̇ = 0 and is left out). About the equilibrium q* (q_d for PID; for PD
    without gravity compensation the root of Bq Kp (q_d − q) = ḡ(q)) and
    u* with Bq u* = ḡ(q*):

        ζ̃' = q̃,   q̃' = −q̇,
        M̄ q̈ = Bq Ki ζ̃ + (Bq Kp − J₀ − [gc] Bq Ḡ) q̃ − (Bq Kv + B̄v) q̇,

    with Bq = Rᵀ E, J₀ = ∂/∂q [Rᵀ(E u* − g)] (the exact Jacobian of
    `Plant.generalized_force_jacobian`) and Ḡ = ∂ḡ/∂q. For a serial arm
    (Bq = I, J₀ = −Ḡ) this is M q̈ = Ki ζ̃ + (Kp + [not gc] Ḡ) q̃ − (Kv + B) q̇.

    For ``pid_tanh`` (3.57), s(x) = sinh x/(1 + cosh x) = tanh(x/2) has
    s'(0) = 1/2, so near the origin the law is the PID with gains scaled by
    α/2 (and ζ = ∫ s(α q̃) ≈ (α/2) ∫ q̃).
    """
    n = plant.n
    q_d = np.asarray(q_d, dtype=float)
    c = 0.5 * tanh_alpha if tanh_alpha is not None else 1.0
    Kp, Kv = c * np.asarray(Kp, float), c * np.asarray(Kv, float)
    Kic = c * np.asarray(Ki, float) if Ki is not None else None
    Bq = plant.input_matrix(q_d)
    if Bq.shape != (n, n) or np.linalg.matrix_rank(Bq) < n:
        raise ValueError(f"PID needs a fully actuated plant: the input matrix is {Bq.shape} "
                         f"with rank {np.linalg.matrix_rank(Bq)}")
    gc = bool(gravity_compensation)

    def gbar(q: Array) -> Array:
        return np.asarray(plant.g(q), dtype=float)

    def gbar_jac(q: Array) -> Array:
        return -np.asarray(plant.generalized_force_jacobian(q, np.zeros(plant.m)), dtype=float)

    q_star = q_d.copy()
    if Ki is None and not gc:
        # PD without gravity compensation: Bq Kp (q_d − q) − ḡ(q) = 0, Newton from q_d
        for _ in range(50):
            F = Bq @ Kp @ (q_d - q_star) - gbar(q_star)
            if np.abs(F).max() < 1e-12 * max(1.0, float(np.abs(Bq @ Kp).max())):
                break
            J = -Bq @ Kp - gbar_jac(q_star)
            q_star = q_star - np.linalg.solve(J, F)
    u_star = np.linalg.solve(Bq, gbar(q_star))
    Mt = plant.M(q_star, with_actuators=True)
    Minv = np.linalg.inv(Mt)
    J0 = np.asarray(plant.generalized_force_jacobian(q_star, u_star), dtype=float)
    Gbar = gbar_jac(q_star)
    Bv = plant.viscous_matrix(q_star)
    stiff = Bq @ Kp - J0 - (Bq @ Gbar if gc else 0.0)
    damp = Bq @ Kv + Bv
    Z, I_ = np.zeros((n, n)), np.eye(n)
    names = tuple(plant.coordinates)
    if Kic is not None:
        A = np.block([[Z, I_, Z], [Z, Z, -I_], [Minv @ Bq @ Kic, Minv @ stiff, -Minv @ damp]])
        states = (tuple(f"int_e_{s}" for s in names) + tuple(f"e_{s}" for s in names)
                  + tuple(f"{s}_dot" for s in names))
    else:
        A = np.block([[Z, -I_], [Minv @ stiff, -Minv @ damp]])
        states = tuple(f"e_{s}" for s in names) + tuple(f"{s}_dot" for s in names)
    info = {"q_d": q_d, "q_star": q_star, "u_star": u_star, "M": Mt, "gravity_jacobian": Gbar,
            "gain_scale": c, "gravity_compensation": gc,
            "integrator_equilibrium": (np.linalg.solve(Kic, np.linalg.solve(Bq, gbar(q_star))
                                                       - (gbar(q_star) if gc else 0.0))
                                       if Kic is not None else None)}
    return A, states, info


def pid_open_loop(plant: Any, A_cl: Array, info: Mapping[str, Any]
                  ) -> tuple[Array, Array, Array]:
    """Open loop (A, B) and gain K of a linearized PD/PID loop, A_cl = A − BK.

    The input is u = u* + v with u* = Bq⁻¹ḡ(q*) (the equilibrium torque; with
    gravity compensation the integral's equilibrium offset is zero) and v = −Kx
    linear in x = (ζ̃, q̃, q̇) (PD: (q̃, q̇)); from the law of `pid_closed_loop`
    with q = q* − q̃, ḡ(q) ≈ ḡ(q*) − Ḡq̃:

        v = Kᵢζ̃ + (Kp − [gc] Ḡ) q̃ − Kv q̇   (gains × s'(0) = α/2 for pid_tanh),

    so K = −[Kᵢ, Kp − [gc]Ḡ, −Kv] and B = [0; 0; M̄⁻¹Bq]; A = A_cl + BK is the
    plant linearized at constant u = u* (ζ̃' = q̃, q̃' = −q̇,
    M̄q̈ = −J₀q̃ − B̄v q̇; checked against finite differences in the tests).
    """
    n = plant.n
    c = float(info["gain_scale"])
    q_star = np.asarray(info["q_star"], dtype=float)
    Kp, Kv = c * np.asarray(info["Kp"], float), c * np.asarray(info["Kv"], float)
    Gbar = np.asarray(info["gravity_jacobian"], float) if info["gravity_compensation"] else 0.0
    Bq = plant.input_matrix(q_star)
    Minv = np.linalg.inv(np.asarray(info["M"], dtype=float))
    blocks = [Kp - Gbar, -Kv]
    if info.get("Ki") is not None:
        blocks.insert(0, c * np.asarray(info["Ki"], float))
    K = -np.hstack(blocks)
    B = np.vstack([np.zeros((K.shape[1] - n, Bq.shape[1])), Minv @ Bq])
    return np.asarray(A_cl + B @ K, dtype=float), B, K
