"""Symbolic derivation: `Spec` -> `SymbolicModel` (M, C, g, input map, friction).

- ``serial_dh``: forward kinematics by the DH product (Pérez Méndez 2022, eqs. (2.2)-(2.4)),
  centre-of-mass Jacobians, kinetic and potential energy, Euler-Lagrange
  (Pérez Méndez 2022, eqs. (2.9)-(2.16)). M = Σ mᵢ Jvᵢᵀ Jvᵢ + Jωᵢᵀ Rᵢ Iᵢ Rᵢᵀ Jωᵢ.
- ``lagrangian``: M is the Hessian of the kinetic energy in the velocities
  (checked to be exactly quadratic), g = ∂U/∂ρ; constraints are kept for the
  reduction of Alvarado, Campa & Ollervides, eqs. (6)-(7), done numerically-exactly in `plant`.
- ``matrices``: M, C, g taken exactly as printed (audited by the model checks).

C is always the Christoffel form (first kind), C_kj = Σᵢ cᵢⱼₖ q̇ᵢ with
cᵢⱼₖ = ½(∂M_kj/∂qᵢ + ∂M_ki/∂qⱼ − ∂M_ij/∂q_k), so that Ṁ − 2C is skew-symmetric
(Pérez Méndez 2022 property 2.7) -- except for ``matrices`` specs, whose printed C is used
as given so that the checks can audit it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ctrlcheck.spec import Spec, dot
from ctrlcheck.spec.schema import (
    DCMotor,
    Friction,
    LagrangianPlant,
    LinearPlant,
    MatricesPlant,
    SerialDHPlant,
)

#: Bump when the derivation changes, so cached models are re-derived.
DERIVATION_VERSION = "4"
_SIMPLIFY_OPS = 60


@dataclass(frozen=True)
class ActuatorInfo:
    """One input: which coordinate it drives and how."""

    name: str
    coordinate: str
    kind: str  # "torque" | "dc_motor"
    gain: sp.Expr  # generalized force per unit input (1 for torque, r Ka / Ra for a DC motor)
    inertia: sp.Expr  # reflected inertia added on the coordinate (r² Jm), 0 for torque
    limit: sp.Expr | None  # effort (N m / N) or voltage limit v_max


@dataclass(frozen=True)
class SymbolicModel:
    """The derived model, symbolic in coordinates, velocities and base parameters."""

    kind: str
    coordinates: tuple[str, ...]  # all coordinates ρ (spec order)
    independent: tuple[str, ...]
    q: tuple[sp.Symbol, ...]
    qd: tuple[sp.Symbol, ...]
    params: tuple[sp.Symbol, ...]
    M: sp.Matrix
    C: sp.Matrix
    g: sp.Matrix
    potential: sp.Expr | None
    actuators: tuple[ActuatorInfo, ...]
    viscous: tuple[sp.Expr, ...]
    coulomb: tuple[sp.Expr, ...]
    static: tuple[sp.Expr | None, ...]
    constraints: tuple[sp.Expr, ...] = ()
    home: tuple[sp.Expr, ...] = ()
    C_is_christoffel: bool = True
    position_limits: tuple[tuple[sp.Expr, sp.Expr] | None, ...] = ()
    joint_types: tuple[str, ...] = ()
    outputs: dict[str, sp.Expr] = field(default_factory=dict)


@dataclass(frozen=True)
class SymbolicLinear:
    """A ``linear`` spec: matrices of parameter expressions."""

    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    params: tuple[sp.Symbol, ...]
    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix | None
    D: sp.Matrix | None


def christoffel(M: sp.Matrix, q: tuple[sp.Symbol, ...], qd: tuple[sp.Symbol, ...]) -> sp.Matrix:
    """Coriolis matrix from Christoffel symbols of the first kind (Pérez Méndez 2022, eq. (2.17)).

    C_kj = Σᵢ ½(∂M_kj/∂qᵢ + ∂M_ki/∂qⱼ − ∂M_ij/∂q_k) q̇ᵢ, which makes Ṁ − 2C
    skew-symmetric (Pérez Méndez 2022 property 2.7).
    """
    n = len(q)
    dM = [M.diff(qi) for qi in q]
    C = sp.zeros(n, n)
    for k in range(n):
        for j in range(n):
            C[k, j] = sum(
                (sp.Rational(1, 2) * (dM[i][k, j] + dM[j][k, i] - dM[k][i, j]) * qd[i]
                 for i in range(n)),
                sp.Integer(0),
            )
    return C


def _pythagoras(e: sp.Expr) -> sp.Expr:
    """Expand with sin(x)^2k -> (1 - cos(x)^2)^k: cancels sin² + cos² cheaply (no trigsimp)."""
    e = sp.expand(e)

    def is_sin_power(x: sp.Basic) -> bool:
        return bool(x.is_Pow and isinstance(x.base, sp.sin) and x.exp.is_Integer
                    and x.exp >= 2)

    def rewrite(x: sp.Pow) -> sp.Expr:
        arg = x.base.args[0]
        k = int(x.exp)
        return (1 - sp.cos(arg) ** 2) ** (k // 2) * sp.sin(arg) ** (k % 2)

    return sp.expand(e.replace(is_sin_power, rewrite))


def _tidy(e: sp.Expr) -> sp.Expr:
    """Simplify an entry for display when that is cheap; never changes its value.

    Full ``trigsimp`` is used only on small entries: on a spatial 3-DOF arm it took
    about a minute for M alone, against a second for the whole derivation without it.
    """
    e = _pythagoras(e)
    if sp.count_ops(e) <= _SIMPLIFY_OPS:
        try:
            e = sp.trigsimp(sp.factor_terms(e))
        except (RecursionError, ValueError):  # pragma: no cover - sympy corner cases
            pass
    return e


def _tidy_matrix(M: sp.Matrix) -> sp.Matrix:
    return M.applyfunc(_tidy)


def _rot_z(t: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[sp.cos(t), -sp.sin(t), 0, 0], [sp.sin(t), sp.cos(t), 0, 0],
                      [0, 0, 1, 0], [0, 0, 0, 1]])


def _rot_x(a: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[1, 0, 0, 0], [0, sp.cos(a), -sp.sin(a), 0],
                      [0, sp.sin(a), sp.cos(a), 0], [0, 0, 0, 1]])


def _trans(x: sp.Expr, y: sp.Expr, z: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]])


def dh_transform(theta: sp.Expr, d: sp.Expr, a: sp.Expr, alpha: sp.Expr) -> sp.Matrix:
    """Build the DH link transform, Pérez Méndez 2022, eqs. (2.2)-(2.3): Rz(θ) Tz(d) Tx(a) Rx(α)."""
    return _rot_z(theta) * _trans(0, 0, d) * _trans(a, 0, 0) * _rot_x(alpha)


def _friction(spec: Spec, fr: Friction | None, path: tuple[str | int, ...]
              ) -> tuple[sp.Expr, sp.Expr, sp.Expr | None]:
    if fr is None:
        return sp.Integer(0), sp.Integer(0), None
    static = spec.expr(path + ("static",), fr.static) if fr.static is not None else None
    return (spec.expr(path + ("viscous",), fr.viscous),
            spec.expr(path + ("coulomb",), fr.coulomb), static)


def actuator_infos(spec: Spec, coords: list[str], default_inputs: dict[str, str],
                   all_actuated_by_default: bool) -> tuple[ActuatorInfo, ...]:
    """Return inputs in a stable order: spec input map first, then actuator-only coordinates.

    Parameters
    ----------
    spec
        The spec (its ``actuators:`` section).
    coords
        The plant's coordinates.
    default_inputs
        Input names the plant section gives, ``{coordinate: input}``.
    all_actuated_by_default
        Without ``actuators:``, every coordinate gets an input ``tau_<coordinate>``.

    Returns
    -------
    tuple[ActuatorInfo, ...]
        One entry per input.
    """
    acts = spec.model.actuators
    names: dict[str, str] = dict(default_inputs)
    if all_actuated_by_default and not acts:
        names = {c: f"tau_{c}" for c in coords}
    for c, declared in acts.items():
        if c not in names:
            prefix = "v" if isinstance(declared, DCMotor) else "tau"
            names[c] = declared.input or f"{prefix}_{c}"
        elif declared.input is not None and declared.input != names[c]:
            raise spec.error(("actuators", c, "input"), f"the input of {c} is already named "
                             f"{names[c]!r} in the plant's `inputs:`")
    out = []
    for c in coords:
        if c not in names:
            continue
        act = acts.get(c)
        base = ("actuators", c)
        if isinstance(act, DCMotor):
            gain = spec.expr(base + ("r",), act.r) * spec.expr(base + ("Ka",), act.Ka) / \
                spec.expr(base + ("Ra",), act.Ra)
            inertia = spec.expr(base + ("r",), act.r) ** 2 * spec.expr(base + ("Jm",), act.Jm)
            limit = spec.expr(base + ("v_max",), act.v_max) if act.v_max is not None else None
            out.append(ActuatorInfo(names[c], c, "dc_motor", gain, inertia, limit))
        else:
            limit = (spec.expr(base + ("effort",), act.effort)
                     if act is not None and act.effort is not None else None)
            out.append(ActuatorInfo(names[c], c, "torque", sp.Integer(1), sp.Integer(0), limit))
    return tuple(out)


def derive_symbolic(spec: Spec) -> SymbolicModel | SymbolicLinear:
    """Derive the symbolic model of a spec (no caching; see `ctrlcheck.model.derive_plant`)."""
    plant = spec.model.plant
    params = tuple(spec.symbols.values())
    if isinstance(plant, LinearPlant):
        def mat(key: str, rows: list[list[Any]] | None) -> sp.Matrix | None:
            if rows is None:
                return None
            return sp.Matrix([[spec.expr(("plant", key, i, j), v) for j, v in enumerate(r)]
                              for i, r in enumerate(rows)])
        A, B = mat("A", plant.A), mat("B", plant.B)
        assert A is not None and B is not None
        C, D = mat("C", plant.C), mat("D", plant.D)
        outputs = tuple(plant.outputs or (f"y{i + 1}" for i in range(C.rows if C else 0)))
        return SymbolicLinear(tuple(plant.states), tuple(plant.inputs), outputs, params,
                              A, B, C, D)
    if isinstance(plant, SerialDHPlant):
        return _derive_serial(spec, plant, params)
    if isinstance(plant, LagrangianPlant):
        return _derive_lagrangian(spec, plant, params)
    assert isinstance(plant, MatricesPlant)
    return _derive_matrices(spec, plant, params)


def output_expressions(spec: Spec, q: tuple[sp.Symbol, ...]) -> dict[str, sp.Expr]:
    """Return the spec's ``outputs:`` as sympy expressions of the coordinates.

    Parameters
    ----------
    spec
        The spec.
    q
        The coordinate symbols.

    Returns
    -------
    dict[str, sympy.Expr]
        ``{output name: expression}`` in spec order.
    """
    names = {str(s): s for s in q}
    return {k: spec.expr(("outputs", k), v, names) for k, v in spec.model.outputs.items()}


def _derive_serial(spec: Spec, plant: SerialDHPlant, params: tuple[sp.Symbol, ...]
                   ) -> SymbolicModel:
    coords = [j.name for j in plant.joints]
    q = tuple(sp.Symbol(c, real=True) for c in coords)
    qd = tuple(sp.Symbol(dot(c), real=True) for c in coords)
    n = len(coords)
    gvec = sp.Matrix([spec.expr(("plant", "gravity", k), v) for k, v in enumerate(plant.gravity)])
    T = sp.eye(4)
    z_prev = sp.Matrix([0, 0, 1])
    o_frames: list[sp.Matrix] = []
    z_axes: list[sp.Matrix] = []  # z_{i-1} for each joint i
    M = sp.zeros(n, n)
    U = sp.Integer(0)
    friction = []
    plimits: list[tuple[sp.Expr, sp.Expr] | None] = []
    for i, j in enumerate(plant.joints):
        base = ("plant", "joints", i)
        dh = j.dh
        offset = spec.expr(base + ("dh", "offset"), dh.offset)
        a = spec.expr(base + ("dh", "a"), dh.a)
        alpha = spec.expr(base + ("dh", "alpha"), dh.alpha)
        if j.type == "revolute":
            theta = q[i] + offset
            d = spec.expr(base + ("dh", "d"), dh.d) if dh.d is not None else sp.Integer(0)
        else:
            theta = spec.expr(base + ("dh", "theta"), dh.theta) if dh.theta is not None \
                else sp.Integer(0)
            d = q[i] + offset
        z_axes.append(z_prev)
        T = T * dh_transform(theta, d, a, alpha)
        R = T[:3, :3]
        o = T[:3, 3]
        o_frames.append(o)
        z_prev = R[:, 2]
        com = sp.Matrix([spec.expr(base + ("com", k), v) for k, v in enumerate(j.com)])
        p_c = o + R * com
        mass = spec.expr(base + ("mass",), j.mass)
        Ixx, Iyy, Izz, Ixy, Iyz, Ixz = (spec.expr(base + ("inertia", k), v)
                                        for k, v in enumerate(j.inertia))
        I_local = sp.Matrix([[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]])
        Jv = p_c.jacobian(sp.Matrix(q))
        Jw = sp.zeros(3, n)
        for k in range(i + 1):
            if plant.joints[k].type == "revolute":
                Jw[:, k] = z_axes[k]
        M += mass * Jv.T * Jv + Jw.T * R * I_local * R.T * Jw
        U += -mass * (gvec.T * p_c)[0, 0]
        friction.append(_friction(spec, j.friction, base + ("friction",)))
        if j.limits is not None and j.limits.position is not None:
            plimits.append((spec.expr(base + ("limits", "position", 0), j.limits.position[0]),
                            spec.expr(base + ("limits", "position", 1), j.limits.position[1])))
        else:
            plimits.append(None)
    M = _tidy_matrix(M)
    U = _tidy(U)
    g = sp.Matrix([_tidy(sp.diff(U, qi)) for qi in q])
    C = _tidy_matrix(christoffel(M, q, qd))
    acts = actuator_infos(spec, coords, {}, all_actuated_by_default=True)
    # joint limits double as effort limits for torque inputs
    acts = tuple(
        ActuatorInfo(a.name, a.coordinate, a.kind, a.gain, a.inertia,
                     a.limit if a.limit is not None else _joint_effort(spec, plant, a.coordinate))
        for a in acts
    )
    return SymbolicModel(
        kind="serial_dh", coordinates=tuple(coords), independent=tuple(coords), q=q, qd=qd,
        params=params, M=M, C=C, g=g, potential=U, actuators=acts,
        viscous=tuple(f[0] for f in friction), coulomb=tuple(f[1] for f in friction),
        static=tuple(f[2] for f in friction), position_limits=tuple(plimits),
        joint_types=tuple(j.type for j in plant.joints), outputs=output_expressions(spec, q),
    )


def _joint_effort(spec: Spec, plant: SerialDHPlant, coord: str) -> sp.Expr | None:
    for i, j in enumerate(plant.joints):
        if j.name == coord and j.limits is not None and j.limits.effort is not None:
            return spec.expr(("plant", "joints", i, "limits", "effort"), j.limits.effort)
    return None


def _coordinate_friction(spec: Spec, plant: LagrangianPlant | MatricesPlant,
                         coords: list[str]) -> list[tuple[sp.Expr, sp.Expr, sp.Expr | None]]:
    return [_friction(spec, plant.friction.get(c), ("plant", "friction", c)) for c in coords]


def _with_limits(spec: Spec, plant: LagrangianPlant | MatricesPlant,
                 acts: tuple[ActuatorInfo, ...]) -> tuple[ActuatorInfo, ...]:
    out = []
    for a in acts:
        lim = a.limit
        pl = plant.limits.get(a.coordinate)
        if lim is None and pl is not None and pl.effort is not None:
            lim = spec.expr(("plant", "limits", a.coordinate, "effort"), pl.effort)
        out.append(ActuatorInfo(a.name, a.coordinate, a.kind, a.gain, a.inertia, lim))
    return tuple(out)


def _derive_lagrangian(spec: Spec, plant: LagrangianPlant, params: tuple[sp.Symbol, ...]
                       ) -> SymbolicModel:
    coords = list(plant.coordinates)
    q = tuple(sp.Symbol(c, real=True) for c in coords)
    qd = tuple(sp.Symbol(dot(c), real=True) for c in coords)
    names: dict[str, sp.Expr] = {c: s for c, s in zip(coords, q, strict=True)}
    names.update({dot(c): s for c, s in zip(coords, qd, strict=True)})
    K = sp.expand(spec.expr(("plant", "kinetic"), plant.kinetic, names))
    pos = {c: s for c, s in zip(coords, q, strict=True)}
    U = spec.expr(("plant", "potential"), plant.potential, pos)
    Mraw = sp.hessian(K, qd)
    if any(s in Mraw.free_symbols for s in qd):
        raise spec.error(("plant", "kinetic"), "the kinetic energy must be quadratic in the "
                         "velocities (its Hessian in the velocities depends on them)")
    zero = {s: 0 for s in qd}
    rest = sp.expand(K - (sp.Matrix(qd).T * Mraw * sp.Matrix(qd))[0, 0] / 2)
    if sp.simplify(rest) != 0:
        raise spec.error(("plant", "kinetic"), "the kinetic energy must be a quadratic form "
                         f"½ q̇ᵀ M q̇ in the velocities; this part is not: {rest.subs(zero)} "
                         "+ terms linear in the velocities",
                         "write every term as (expression of coordinates) * (velocity product)")
    M = _tidy_matrix(Mraw)
    C = _tidy_matrix(christoffel(M, q, qd))
    g = sp.Matrix([_tidy(sp.diff(U, qi)) for qi in q])
    constraints = tuple(spec.expr(("plant", "constraints", i), c, pos)
                        for i, c in enumerate(plant.constraints))
    home = tuple(spec.expr(("plant", "home", c), (plant.home or {}).get(c, 0)) for c in coords)
    acts = _with_limits(spec, plant, actuator_infos(spec, coords, dict(plant.inputs), False))
    fr = _coordinate_friction(spec, plant, coords)
    indep = tuple(plant.independent) if plant.independent is not None else tuple(coords)
    return SymbolicModel(
        kind="lagrangian", coordinates=tuple(coords), independent=indep, q=q, qd=qd,
        params=params, M=M, C=C, g=g, potential=U, actuators=acts,
        viscous=tuple(f[0] for f in fr), coulomb=tuple(f[1] for f in fr),
        static=tuple(f[2] for f in fr), constraints=constraints, home=home,
        position_limits=tuple(_coord_limits(spec, plant, coords)),
        joint_types=tuple("revolute" for _ in coords), outputs=output_expressions(spec, q),
    )


def _coord_limits(spec: Spec, plant: LagrangianPlant | MatricesPlant, coords: list[str]
                  ) -> list[tuple[sp.Expr, sp.Expr] | None]:
    out: list[tuple[sp.Expr, sp.Expr] | None] = []
    for c in coords:
        lim = plant.limits.get(c)
        if lim is not None and lim.position is not None:
            base = ("plant", "limits", c, "position")
            out.append((spec.expr(base + (0,), lim.position[0]),
                        spec.expr(base + (1,), lim.position[1])))
        else:
            out.append(None)
    return out


def _derive_matrices(spec: Spec, plant: MatricesPlant, params: tuple[sp.Symbol, ...]
                     ) -> SymbolicModel:
    coords = list(plant.coordinates)
    n = len(coords)
    q = tuple(sp.Symbol(c, real=True) for c in coords)
    qd = tuple(sp.Symbol(dot(c), real=True) for c in coords)
    pos: dict[str, sp.Expr] = {c: s for c, s in zip(coords, q, strict=True)}
    vel: dict[str, sp.Expr] = dict(pos)
    vel.update({dot(c): s for c, s in zip(coords, qd, strict=True)})
    M = sp.Matrix([[spec.expr(("plant", "M", i, j), v, pos) for j, v in enumerate(r)]
                   for i, r in enumerate(plant.M)])
    given_C = plant.C is not None
    C = (sp.Matrix([[spec.expr(("plant", "C", i, j), v, vel) for j, v in enumerate(r)]
                    for i, r in enumerate(plant.C)]) if plant.C is not None
         else christoffel(M, q, qd))
    U = spec.expr(("plant", "potential"), plant.potential, pos) if plant.potential is not None \
        else None
    if plant.g is not None:
        g = sp.Matrix([spec.expr(("plant", "g", i), v, pos) for i, v in enumerate(plant.g)])
    elif U is not None:
        g = sp.Matrix([sp.diff(U, qi) for qi in q])
    else:
        g = sp.zeros(n, 1)
    acts = _with_limits(spec, plant, actuator_infos(spec, coords, dict(plant.inputs), False))
    fr = _coordinate_friction(spec, plant, coords)
    return SymbolicModel(
        kind="matrices", coordinates=tuple(coords), independent=tuple(coords), q=q, qd=qd,
        params=params, M=M, C=C, g=g, potential=U, actuators=acts,
        viscous=tuple(f[0] for f in fr), coulomb=tuple(f[1] for f in fr),
        static=tuple(f[2] for f in fr), C_is_christoffel=not given_C,
        position_limits=tuple(_coord_limits(spec, plant, coords)),
        joint_types=tuple("revolute" for _ in coords), outputs=output_expressions(spec, q),
    )
