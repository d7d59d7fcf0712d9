"""The spec format (a contract): pydantic models with ``extra="forbid"``.

One plant per file. SI units; angles in radians, or written ``45 deg``.
Every field that holds a number may hold an expression string instead
(see `ctrlcheck.spec.expr`); those are checked for names and whitelisted
syntax by `ctrlcheck.spec.load`, which also checks physical sanity
(positive masses, PSD inertia tensors, symmetric M, ...).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, StrictInt

#: A number or an expression string (whitelisted, parsed later).
Expr = StrictInt | StrictFloat | str
Ident = Annotated[str, Field(pattern=r"^[A-Za-z][A-Za-z0-9_]*$")]
Vector3 = Annotated[list[Expr], Field(min_length=3, max_length=3)]


def _exprs(*values: Expr) -> list[Expr]:
    """Return a default list of numbers, typed as the field's list of expressions."""
    return list(values)


class Strict(BaseModel):
    """Base: unknown keys are errors (misspellings must not pass silently)."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class Distribution(Strict):
    """How a Monte Carlo sweep (`ctrlcheck sweep`) draws a ranged parameter.

    Exactly one of ``normal: [mean, std]`` or ``lognormal: [mu, sigma]`` (of ln x),
    each truncated to the parameter's ``range:``; ``distribution: uniform`` (the
    default) draws uniformly over the range.
    """

    normal: Annotated[list[Expr], Field(min_length=2, max_length=2)] | None = None
    lognormal: Annotated[list[Expr], Field(min_length=2, max_length=2)] | None = None


class UncertainParameter(Strict):
    """A parameter with a nominal value and an uncertainty range ``[lo, hi]``."""

    value: Expr
    range: Annotated[list[Expr], Field(min_length=2, max_length=2)]
    unit: str | None = None
    note: str | None = None
    distribution: Literal["uniform"] | Distribution | None = None


Parameter = Expr | UncertainParameter


class Friction(Strict):
    """Joint friction, Pérez Méndez 2022, eq. (2.127): B q̇ + Fc sign(q̇), static limit fe."""

    viscous: Expr = 0
    coulomb: Expr = 0
    static: Expr | None = None


class Limits(Strict):
    """Actuator and joint limits."""

    effort: Expr | None = None
    velocity: Expr | None = None
    position: Annotated[list[Expr], Field(min_length=2, max_length=2)] | None = None


class DH(Strict):
    """Standard Denavit-Hartenberg row, Pérez Méndez 2022, eq. (2.2): Rz(θ) Tz(d) Tx(a) Rx(α).

    Revolute joints: θ = q + offset, and ``d`` is constant.
    Prismatic joints: d = q + offset, and ``theta`` is constant.
    """

    a: Expr = 0
    alpha: Expr = 0
    d: Expr | None = None
    theta: Expr | None = None
    offset: Expr = 0


class MotorFriction(Strict):
    """Friction measured on the motor side: viscous B_m and Coulomb Tc_m (before the gears)."""

    viscous: Expr = 0
    coulomb: Expr = 0


class Motor(Strict):
    """Drive train of one joint: rotor inertia Jm and gear ratio G (roboticstoolbox's Jm, G).

    Adds G²·Jm to M's diagonal; motor-side friction is reflected as G²·B_m
    (viscous) and |G|·Tc_m (Coulomb). G may be negative (Puma 560 joint 1).
    """

    inertia: Expr
    ratio: Expr = 1
    friction: MotorFriction | None = None


class Transform(Strict):
    """A fixed transform: translation ``xyz`` then rotation ``rpy`` (URDF's roll-pitch-yaw)."""

    xyz: Vector3 = Field(default_factory=lambda: _exprs(0, 0, 0))
    rpy: Vector3 = Field(default_factory=lambda: _exprs(0, 0, 0))


class Payload(Strict):
    """A rigid tool or payload fixed to the last link (centre of mass in that link's frame)."""

    mass: Expr
    com: Vector3 = Field(default_factory=lambda: _exprs(0, 0, 0))
    inertia: Annotated[list[Expr], Field(min_length=6, max_length=6)] = Field(
        default_factory=lambda: _exprs(0, 0, 0, 0, 0, 0)
    )


class Joint(Strict):
    """One joint and the link it moves (standard DH: link i carries frame i)."""

    name: Ident
    type: Literal["revolute", "prismatic"]
    dh: DH
    mass: Expr
    com: Vector3 = Field(default_factory=lambda: _exprs(0, 0, 0))
    inertia: Annotated[list[Expr], Field(min_length=6, max_length=6)] = Field(
        default_factory=lambda: _exprs(0, 0, 0, 0, 0, 0)
    )
    friction: Friction | None = None
    limits: Limits | None = None
    motor: Motor | None = None


class SerialDHPlant(Strict):
    """A serial chain described by DH rows (standard, or Craig's modified convention).

    ``backend``: ``sympy`` derives M, C, g symbolically (Euler-Lagrange);
    ``pinocchio`` evaluates them numerically (CRBA, RNEA and their derivatives);
    ``auto`` uses sympy for up to 3 joints without the drive-train / base /
    tool / modified-DH extensions, Pinocchio otherwise.
    """

    kind: Literal["serial_dh"]
    gravity: Vector3 = Field(default_factory=lambda: _exprs(0, 0, -9.81))
    joints: Annotated[list[Joint], Field(min_length=1)]
    dh_convention: Literal["standard", "modified"] = "standard"
    base: Transform | None = None
    tool: Payload | None = None
    backend: Literal["auto", "sympy", "pinocchio"] = "auto"
    #: ``true`` for published parameter sets whose link inertias are lumped values rather than
    #: those of one rigid body (Corke's Puma 560: link 1 [0, 0.35, 0], link 3 violates
    #: I1 + I2 >= I3): the triangle inequality is then not enforced (positive semidefinite is).
    lumped_inertia: bool = False


class UrdfPlant(Strict):
    """A fixed-base robot read from a URDF file (path relative to the spec file).

    Coordinates are the URDF's movable joints in Pinocchio's kinematic order;
    ``joints`` keeps a subset (the others are locked at ``locked`` positions,
    default 0). ``friction`` and ``limits`` override the URDF's
    ``<dynamics damping friction>`` and ``<limit>`` per joint.
    """

    kind: Literal["urdf"]
    file: str
    joints: list[str] | None = None
    locked: dict[str, Expr] = Field(default_factory=dict)
    gravity: Vector3 | None = None
    base: Transform | None = None
    tool: Payload | None = None
    friction: dict[str, Friction] = Field(default_factory=dict)
    limits: dict[str, Limits] = Field(default_factory=dict)
    motors: dict[str, Motor] = Field(default_factory=dict)
    #: as for `SerialDHPlant`: the URDF's inertias are lumped values, the triangle inequality
    #: of the principal moments is not enforced (positive semidefinite still is)
    lumped_inertia: bool = False


class LagrangianPlant(Strict):
    """Kinetic and potential energy in generalized coordinates, optionally constrained."""

    kind: Literal["lagrangian"]
    coordinates: Annotated[list[Ident], Field(min_length=1)]
    kinetic: Expr
    potential: Expr = 0
    constraints: list[Expr] = Field(default_factory=list)
    independent: list[Ident] | None = None
    home: dict[str, Expr] | None = None
    inputs: dict[str, Ident] = Field(default_factory=dict)
    friction: dict[str, Friction] = Field(default_factory=dict)
    limits: dict[str, Limits] = Field(default_factory=dict)


class MatricesPlant(Strict):
    """M(q), C(q, q̇), g(q) as a paper prints them (audited, never fixed)."""

    kind: Literal["matrices"]
    coordinates: Annotated[list[Ident], Field(min_length=1)]
    M: list[list[Expr]]
    C: list[list[Expr]] | None = None
    g: list[Expr] | None = None
    potential: Expr | None = None
    inputs: dict[str, Ident] = Field(default_factory=dict)
    friction: dict[str, Friction] = Field(default_factory=dict)
    limits: dict[str, Limits] = Field(default_factory=dict)


class LinearPlant(Strict):
    """A linear state-space model x' = A x + B u, y = C x + D u."""

    kind: Literal["linear"]
    states: Annotated[list[Ident], Field(min_length=1)]
    inputs: Annotated[list[Ident], Field(min_length=1)]
    A: list[list[Expr]]
    B: list[list[Expr]]
    C: list[list[Expr]] | None = None
    D: list[list[Expr]] | None = None
    outputs: list[Ident] | None = None


PlantModel = Annotated[
    SerialDHPlant | LagrangianPlant | MatricesPlant | LinearPlant | UrdfPlant,
    Field(discriminator="kind"),
]


class TorqueActuator(Strict):
    """A torque (or force) source with an optional effort limit."""

    kind: Literal["torque"]
    effort: Expr | None = None
    input: Ident | None = None


class DCMotor(Strict):
    """Geared DC motor, Alvarado, Campa & Ollervides, eqs. (8)-(10): r²Jm q̈ + τ = r Ka / Ra · v."""

    kind: Literal["dc_motor"]
    Jm: Expr
    Ka: Expr
    Ra: Expr
    r: Expr
    v_max: Expr | None = None
    input: Ident | None = None


Actuator = Annotated[TorqueActuator | DCMotor, Field(discriminator="kind")]


class OperatingPoint(Strict):
    """A named point: independent coordinates (velocities default to 0) and optional inputs."""

    coordinates: dict[str, Expr]
    velocities: dict[str, Expr] | None = None
    inputs: dict[str, Expr] | None = None
    description: str | None = None


class Bryson(Strict):
    """LQR weights by Bryson's rule: Q_ii = 1/x_i,max², R_jj = 1/u_j,max² (inputs: the limits)."""

    max_state: dict[Ident, Expr]
    max_input: dict[Ident, Expr] | None = None


class PoleRequirement(Strict):
    """Pole placement from a damping ratio and a closed-loop bandwidth (rad/s)."""

    damping: Expr
    bandwidth: Expr


class Design(Strict):
    """How `ctrlcheck tune` designs a state-feedback controller."""

    method: Literal["lqr", "dlqr", "place"] = "lqr"
    Q: Expr | list[Expr] | list[list[Expr]] | None = None
    R: Expr | list[Expr] | list[list[Expr]] | None = None
    poles: list[Expr | Annotated[list[Expr], Field(min_length=2, max_length=2)]] | None = None
    coordinates: Literal["auto", "q", "outputs"] = "auto"
    per_block: bool = True
    bryson: Bryson | None = None
    place: PoleRequirement | None = None
    #: version of ctrlcheck that wrote the gain (provenance, written by ``tune --write``)
    ctrlcheck: str | None = None


class PIDTuning(Strict):
    """How `ctrlcheck tune` made a PD / PID gain set (provenance, written by ``--write``)."""

    method: Literal["performance", "conditions"] = "performance"
    objective: str | None = None
    constraints: Literal["certified", "local"] | None = None
    robust: bool = False
    seed: int | None = None
    rule: str | None = None
    ctrlcheck: str | None = None
    note: str | None = None


class StateFeedback(Strict):
    """u = u* - K (x - x*), x in the linearization's state order unless ``states`` is given."""

    kind: Literal["state_feedback"]
    K: list[list[Expr]] | None = None
    design: Design | None = None
    states: list[Ident] | None = None
    point: str | None = None
    sample_time: Expr | None = None
    note: str | None = None


class _PDBase(Strict):
    Kp: list[Expr] | list[list[Expr]]
    Kv: list[Expr] | list[list[Expr]]
    gravity_compensation: bool = True
    sample_time: Expr | None = None
    design: PIDTuning | None = None
    note: str | None = None


class PD(_PDBase):
    """τ = Kp q̃ - Kv q̇ + g(q), Pérez Méndez 2022, sec. 4.1."""

    kind: Literal["pd"]


class PID(_PDBase):
    """τ = Kp q̃ + Ki ∫q̃ - Kv q̇ + g(q), Pérez Méndez 2022, eq. (3.43)."""

    kind: Literal["pid"]
    Ki: list[Expr] | list[list[Expr]]
    anti_windup: Literal["none", "clamp", "back_calculation"] = "none"
    lyapunov_alpha: Expr | None = None


class PIDTanh(PID):
    """Hyperbolic PID, Pérez Méndez 2022, eq. (3.57), s(x) = sinh x / (1 + cosh x) = tanh(x/2)."""

    kind: Literal["pid_tanh"]  # type: ignore[assignment]
    alpha: Expr = 1


Controller = Annotated[StateFeedback | PD | PID | PIDTanh, Field(discriminator="kind")]


class Task(Strict):
    """A simulated task: initial coordinates, constant or time-varying target, duration."""

    initial: dict[str, Expr]
    target: dict[str, Expr]
    duration: Expr = 10
    initial_velocity: dict[str, Expr] | None = None
    #: Monte Carlo sweeps draw the initial state uniformly from these ``[lo, hi]`` per
    #: independent coordinate (or its velocity, ``<coordinate>_dot``)
    initial_range: dict[str, Annotated[list[Expr], Field(min_length=2, max_length=2)]] | None = None


class VerifyEntry(Strict):
    """Options for the checks whose id matches a key of ``verify:`` (an id or a glob).

    ``min`` / ``max`` replace the check's bound (pass when measured >= min /
    <= max); ``expect: fail`` documents a known failure (exit code 0 while it
    fails; an expected failure that starts passing is reported and fails the run).
    """

    min: Expr | None = None
    max: Expr | None = None
    expect: Literal["pass", "fail", "inconclusive"] = "pass"
    controller: str | None = None
    point: str | None = None
    note: str | None = None
    options: dict[str, Any] = Field(default_factory=dict)
    #: Monte Carlo checks (``montecarlo.<controller>.success_rate``): number of samples and seed
    samples: StrictInt | None = None
    seed: StrictInt | None = None


class SpecModel(Strict):
    """The whole spec file."""

    name: Annotated[str, Field(pattern=r"^[a-z0-9]+(-[a-z0-9]+)*$")]
    title: str | None = None
    source: str | None = None
    references: list[str] = Field(default_factory=list)
    notes: str | list[str] | None = None
    parameters: dict[Ident, Parameter] = Field(default_factory=dict)
    plant: PlantModel
    actuators: dict[Ident, Actuator] = Field(default_factory=dict)
    operating_points: dict[Ident, OperatingPoint] = Field(default_factory=dict)
    outputs: dict[Ident, Expr] = Field(default_factory=dict)
    controllers: dict[Ident, Controller] = Field(default_factory=dict)
    task: Task | None = None
    verify: dict[str, VerifyEntry] = Field(default_factory=dict)
