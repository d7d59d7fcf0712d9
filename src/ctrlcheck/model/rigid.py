"""Numeric rigid-body backend: `ChainData` from DH rows or a URDF, evaluated with Pinocchio.

The symbolic Euler-Lagrange route (`ctrlcheck.model.derive`) expands M(q) into a
sum of products whose size grows exponentially with the number of joints (a
6-joint Puma 560 took 330 s and 570 MB). Here the chain is kept as data and every
quantity is computed by the recursive algorithms of Featherstone [1]_ as
implemented in Pinocchio [2]_, each O(n) or O(n²) per call:

- M(q): composite rigid-body algorithm (CRBA), rotor inertia G²Jm on the diagonal;
- g(q) and ∂g/∂q: RNEA with q̇ = q̈ = 0 and its analytical derivative;
- ∂M/∂q_i: column j of M is RNEA(q, 0, e_j) without gravity, so
  ∂(M e_j)/∂q = ∂RNEA/∂q (q, 0, e_j) (n calls of `computeRNEADerivatives`);
- C(q, q̇): the Christoffel form from those derivatives (Pérez Méndez 2022, eq. (2.17)),
  C_kj = Σᵢ ½(∂M_kj/∂qᵢ + ∂M_ki/∂qⱼ − ∂M_ij/∂q_k) q̇ᵢ, so Ṁ − 2C is skew;
- Ṁ = Σᵢ ∂M/∂qᵢ q̇ᵢ.

Standard DH rows (Pérez Méndez 2022, eq. (2.2): Rz(θ) Tz(d) Tx(a) Rx(α)) become joint i
about z_{i-1} with body i carried by the fixed transform Rz(offset) Tz(d) Tx(a)
Rx(α); modified rows (Craig [3]_, eq. (3.6): Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i)
Tz(d_i)) place joint i at frame i itself.

References
----------
.. [1] R. Featherstone, "Rigid Body Dynamics Algorithms", Springer, 2008, ch. 5-6.
.. [2] J. Carpentier et al., "The Pinocchio C++ library", IEEE/SICE SII, 2019; and
   J. Carpentier, N. Mansard, "Analytical derivatives of rigid body dynamics
   algorithms", RSS, 2018.
.. [3] J. J. Craig, "Introduction to Robotics: Mechanics and Control", 3rd ed.,
   Pearson, 2005, sec. 3.4.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.model.chain import PRISMATIC, REVOLUTE, ChainData
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import Motor, Payload, SerialDHPlant, Transform, UrdfPlant

Array = NDArray[np.float64]
Path_ = tuple[str | int, ...]


# ==== numbers from the spec at given base-parameter values ==============================

class _Num:
    """Evaluate spec expressions at base-parameter values ``values``."""

    def __init__(self, spec: Spec, values: Mapping[str, float]):
        self.spec = spec
        self.subs = {s: float(values[n]) for n, s in spec.symbols.items()}

    def __call__(self, path: Path_, v: Any) -> float:
        if isinstance(v, int | float) and not isinstance(v, bool):
            return float(v)
        return float(self.spec.expr(path, v).subs(self.subs))

    def vec(self, path: Path_, vals: Any) -> Array:
        return np.array([self(path + (k,), v) for k, v in enumerate(vals)], dtype=float)

    def tensor(self, path: Path_, vals: Any) -> Array:
        ixx, iyy, izz, ixy, iyz, ixz = self.vec(path, vals)
        return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def _rz(t: float) -> Array:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rx(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _tr(x: float, y: float, z: float) -> Array:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def rpy_matrix(r: float, p: float, y: float) -> Array:
    """URDF roll-pitch-yaw: R = Rz(y) Ry(p) Rx(r) (fixed axes x, y, z)."""
    cr, sr, cp, sp_, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([[cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr],
                     [sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr],
                     [-sp_, cp * sr, cp * cr]])


def _transform(num: _Num, t: Transform | None, path: Path_) -> Array:
    T = np.eye(4)
    if t is None:
        return T
    T[:3, :3] = rpy_matrix(*num.vec(path + ("rpy",), t.rpy))
    T[:3, 3] = num.vec(path + ("xyz",), t.xyz)
    return T


def _add_body(m1: float, c1: Array, I1: Array, m2: float, c2: Array, I2: Array
              ) -> tuple[float, Array, Array]:
    """Combine two rigid bodies (same frame; inertias about their own COMs), parallel axes."""
    m = m1 + m2
    if m <= 0:
        return 0.0, np.zeros(3), I1 + I2
    c = (m1 * c1 + m2 * c2) / m

    def shift(mi: float, ci: Array) -> Array:
        d = ci - c
        return mi * (float(d @ d) * np.eye(3) - np.outer(d, d))

    return m, c, I1 + shift(m1, c1) + I2 + shift(m2, c2)


def _motor(num: _Num, mot: Motor | None, path: Path_) -> tuple[float, float, float]:
    """(G² Jm, G² B_m, |G| Tc_m) of a drive train (roboticstoolbox's Jm, G, B, Tc)."""
    if mot is None:
        return 0.0, 0.0, 0.0
    G = num(path + ("ratio",), mot.ratio)
    Jm = num(path + ("inertia",), mot.inertia)
    B = Tc = 0.0
    if mot.friction is not None:
        B = num(path + ("friction", "viscous"), mot.friction.viscous)
        Tc = num(path + ("friction", "coulomb"), mot.friction.coulomb)
    return G * G * Jm, G * G * B, abs(G) * Tc


@dataclass(frozen=True)
class ChainExtras:
    """What a chain spec adds to `ChainData`: friction and limits per coordinate (SI)."""

    viscous: Array
    coulomb: Array
    static: Array              # NaN where none
    effort: Array              # NaN where none
    velocity: Array            # NaN where none
    position: Array            # (n, 2), NaN where none


# ==== DH rows -> ChainData ================================================================

def dh_chain(spec: Spec, plant: SerialDHPlant, values: Mapping[str, float]
             ) -> tuple[ChainData, ChainExtras]:
    """Return a `ChainData` of DH rows (standard or modified) at the base-parameter ``values``."""
    num = _Num(spec, values)
    n = len(plant.joints)
    modified = plant.dh_convention == "modified"
    base_T = _transform(num, plant.base, ("plant", "base"))
    placements = np.zeros((n, 4, 4))
    coms = np.zeros((n, 3))
    inertias = np.zeros((n, 3, 3))
    masses = np.zeros(n)
    rotor = np.zeros(n)
    fr = _FrictionTable(n)
    prev_link = base_T  # standard DH: frame i-1 relative to the previous joint frame
    for i, j in enumerate(plant.joints):
        b: Path_ = ("plant", "joints", i)
        dh = j.dh
        a = num(b + ("dh", "a"), dh.a)
        alpha = num(b + ("dh", "alpha"), dh.alpha)
        off = num(b + ("dh", "offset"), dh.offset)
        if j.type == "revolute":
            d = num(b + ("dh", "d"), dh.d) if dh.d is not None else 0.0
            # the joint rotates by q about z; Rz(off) Tz(d) commute with Rz(q)
            fixed = _rz(off) @ _tr(0, 0, d)
        else:
            theta = num(b + ("dh", "theta"), dh.theta) if dh.theta is not None else 0.0
            fixed = _rz(theta) @ _tr(0, 0, off)
        if modified:
            placements[i] = (base_T if i == 0 else np.eye(4)) @ _rx(alpha) @ _tr(a, 0, 0) @ fixed
            link = np.eye(4)  # body i is given in frame i = the joint frame
        else:
            placements[i] = prev_link
            link = fixed @ _tr(a, 0, 0) @ _rx(alpha)  # joint frame -> DH frame i
            prev_link = link
        R = link[:3, :3]
        masses[i] = num(b + ("mass",), j.mass)
        coms[i] = link[:3, 3] + R @ num.vec(b + ("com",), j.com)
        inertias[i] = R @ num.tensor(b + ("inertia",), j.inertia) @ R.T
        rotor[i], bm, tcm = _motor(num, j.motor, b + ("motor",))
        fr.set(num, i, j.friction, b + ("friction",))
        fr.viscous[i] += bm
        fr.coulomb[i] += tcm
        fr.limits(num, i, j.limits, b + ("limits",))
    if plant.tool is not None:
        # the payload is given in the last link's DH frame
        last = np.eye(4) if modified else prev_link
        _attach_tool(num, plant.tool, last, masses, coms, inertias)
    chain = ChainData(
        names=tuple(j.name for j in plant.joints),
        kinds=tuple(REVOLUTE if j.type == "revolute" else PRISMATIC for j in plant.joints),
        parents=tuple(range(-1, n - 1)), axes=np.tile([0.0, 0.0, 1.0], (n, 1)),
        placements=placements, masses=masses, coms=coms, inertias=inertias,
        rotor_inertia=rotor, gravity=num.vec(("plant", "gravity"), plant.gravity))
    return chain, fr.extras()


def _attach_tool(num: _Num, tool: Payload, frame: Array, masses: Array, coms: Array,
                 inertias: Array) -> None:
    R = frame[:3, :3]
    mt = num(("plant", "tool", "mass"), tool.mass)
    ct = frame[:3, 3] + R @ num.vec(("plant", "tool", "com"), tool.com)
    It = R @ num.tensor(("plant", "tool", "inertia"), tool.inertia) @ R.T
    masses[-1], coms[-1], inertias[-1] = _add_body(masses[-1], coms[-1], inertias[-1],
                                                   mt, ct, It)


class _FrictionTable:
    def __init__(self, n: int):
        self.viscous = np.zeros(n)
        self.coulomb = np.zeros(n)
        self.static = np.full(n, np.nan)
        self.effort = np.full(n, np.nan)
        self.velocity = np.full(n, np.nan)
        self.position = np.full((n, 2), np.nan)

    def set(self, num: _Num, i: int, f: Any, path: Path_) -> None:
        if f is None:
            return
        self.viscous[i] = num(path + ("viscous",), f.viscous)
        self.coulomb[i] = num(path + ("coulomb",), f.coulomb)
        if f.static is not None:
            self.static[i] = num(path + ("static",), f.static)

    def limits(self, num: _Num, i: int, lim: Any, path: Path_) -> None:
        if lim is None:
            return
        if lim.effort is not None:
            self.effort[i] = num(path + ("effort",), lim.effort)
        if lim.velocity is not None:
            self.velocity[i] = num(path + ("velocity",), lim.velocity)
        if lim.position is not None:
            self.position[i] = num.vec(path + ("position",), lim.position)

    def extras(self) -> ChainExtras:
        return ChainExtras(self.viscous, self.coulomb, self.static, self.effort, self.velocity,
                           self.position)


# ==== URDF -> ChainData ===================================================================

def urdf_chain(spec: Spec, plant: UrdfPlant, values: Mapping[str, float]
               ) -> tuple[ChainData, ChainExtras]:
    """Read the spec's URDF as a `ChainData`, reduced to ``joints:``, with base, tool, overrides."""
    import pinocchio as pin

    from ctrlcheck.spec.urdf import build_pinocchio

    src = spec.urdf
    assert src is not None
    num = _Num(spec, values)
    full = build_pinocchio(src.text, src.path)
    keep = list(plant.joints) if plant.joints is not None else list(src.movable)
    locked = [name for name in src.movable if name not in keep]
    model = full
    if locked:
        q_ref = np.zeros(full.nq)
        for name in locked:
            jid = full.getJointId(name)
            q_ref[full.joints[jid].idx_q] = (num(("plant", "locked", name), plant.locked[name])
                                             if name in plant.locked else 0.0)
        model = pin.buildReducedModel(full, [full.getJointId(nm) for nm in locked], q_ref)
    try:
        chain = ChainData.from_pinocchio(model)
    except ValueError as exc:
        raise spec.error(("plant", "file"), f"{src.path}: {exc}") from None
    n = chain.n
    placements = chain.placements.copy()
    base_T = _transform(num, plant.base, ("plant", "base"))
    for i in range(n):
        if chain.parents[i] < 0:
            placements[i] = base_T @ placements[i]
    masses, coms, inertias = chain.masses.copy(), chain.coms.copy(), chain.inertias.copy()
    if plant.tool is not None:
        _attach_tool(num, plant.tool, np.eye(4), masses, coms, inertias)
    gravity = (num.vec(("plant", "gravity"), plant.gravity) if plant.gravity is not None
               else chain.gravity)
    fr = _FrictionTable(n)
    rotor = np.zeros(n)
    for i, name in enumerate(chain.names):
        jid = model.getJointId(name)
        iv = model.joints[jid].idx_v
        iq = model.joints[jid].idx_q
        fr.viscous[i] = float(model.damping[iv])
        fr.coulomb[i] = float(model.friction[iv])
        eff = float(model.effortLimit[iv])
        vel = float(model.velocityLimit[iv])
        lo, hi = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])
        fr.effort[i] = eff if np.isfinite(eff) and eff > 0 else np.nan
        fr.velocity[i] = vel if np.isfinite(vel) and vel > 0 else np.nan
        if np.isfinite(lo) and np.isfinite(hi) and lo < hi:
            fr.position[i] = (lo, hi)
        fr.set(num, i, plant.friction.get(name), ("plant", "friction", name))
        fr.limits(num, i, plant.limits.get(name), ("plant", "limits", name))
        rotor[i], bm, tcm = _motor(num, plant.motors.get(name), ("plant", "motors", name))
        fr.viscous[i] += bm
        fr.coulomb[i] += tcm
    out = ChainData(chain.names, chain.kinds, chain.parents, chain.axes, placements, masses,
                    coms, inertias, rotor, gravity)
    return out, fr.extras()


def chain_of(spec: Spec, values: Mapping[str, float]) -> tuple[ChainData, ChainExtras]:
    """Return the chain of a ``serial_dh`` or ``urdf`` spec at the base-parameter ``values``."""
    plant = spec.model.plant
    if isinstance(plant, UrdfPlant):
        return urdf_chain(spec, plant, values)
    assert isinstance(plant, SerialDHPlant)
    return dh_chain(spec, plant, values)


def uses_chain(spec: Spec) -> bool:
    """Return True when the spec's plant is evaluated by this backend (see `SerialDHPlant`)."""
    plant = spec.model.plant
    if isinstance(plant, UrdfPlant):
        return True
    if not isinstance(plant, SerialDHPlant) or plant.backend == "sympy":
        return False
    if plant.backend == "pinocchio":
        return True
    extended = (plant.dh_convention != "standard" or plant.base is not None
                or plant.tool is not None or any(j.motor for j in plant.joints))
    return extended or len(plant.joints) > SYMPY_MAX_JOINTS


#: ``backend: auto`` derives chains of up to this many joints symbolically (unchanged results).
SYMPY_MAX_JOINTS = 3


# ==== Pinocchio evaluation ===============================================================

class PinocchioDynamics:
    """M, C, g, ∂g/∂q, ∂M/∂q and Ṁ of a `ChainData` by Pinocchio's recursive algorithms.

    Every method takes the configuration first and an ignored parameter vector
    last, the calling convention of the compiled symbolic model in
    `ctrlcheck.model.plant`.
    """

    def __init__(self, chain: ChainData):
        import pinocchio as pin

        self.pin = pin
        self.chain = chain
        self.model = chain.to_pinocchio()
        self.data = self.model.createData()
        self.model0 = chain.to_pinocchio()
        self.model0.gravity.linear = np.zeros(3)
        self.data0 = self.model0.createData()
        self.n = chain.n

    def M(self, q: Any, p: Any = None) -> Array:
        """Inertia matrix by the CRBA (Featherstone 2008, sec. 6.2), rotor inertia included."""
        q = np.asarray(q, dtype=float).reshape(-1)
        U = np.array(self.pin.crba(self.model, self.data, q), dtype=float)
        M: Array = np.triu(U) + np.triu(U, 1).T
        return M

    def g(self, q: Any, p: Any = None) -> Array:
        """Gravity vector g(q) = RNEA(q, 0, 0)."""
        q = np.asarray(q, dtype=float).reshape(-1)
        return np.array(self.pin.computeGeneralizedGravity(self.model, self.data, q),
                        dtype=float).reshape(self.n, 1)

    def dg(self, q: Any, p: Any = None) -> Array:
        """∂g/∂q, analytical (Carpentier & Mansard 2018)."""
        q = np.asarray(q, dtype=float).reshape(-1)
        return np.array(self.pin.computeGeneralizedGravityDerivatives(self.model, self.data, q),
                        dtype=float)

    def dM(self, q: Any) -> Array:
        """D[i] = ∂M/∂q_i (n, n, n): ∂(M e_j)/∂q = ∂RNEA/∂q (q, 0, e_j) without gravity."""
        q = np.asarray(q, dtype=float).reshape(-1)
        n = self.n
        D = np.zeros((n, n, n))
        zero = np.zeros(n)
        for j in range(n):
            e = np.zeros(n)
            e[j] = 1.0
            dq, _, _ = self.pin.computeRNEADerivatives(self.model0, self.data0, q, zero, e)
            D[:, :, j] = np.asarray(dq, dtype=float).T  # D[i, k, j] = ∂M_kj/∂q_i
        return D

    def C(self, q: Any, qd: Any, p: Any = None) -> Array:
        """Christoffel-form C (Pérez Méndez 2022, eq. (2.17)) from ∂M/∂q."""
        qd = np.asarray(qd, dtype=float).reshape(-1)
        D = self.dM(q)
        t1 = np.einsum("ikj,i->kj", D, qd)   # Σ_i ∂M_kj/∂q_i q̇_i
        t2 = np.einsum("jki,i->kj", D, qd)   # Σ_i ∂M_ki/∂q_j q̇_i
        t3 = np.einsum("kij,i->kj", D, qd)   # Σ_i ∂M_ij/∂q_k q̇_i
        C: Array = 0.5 * (t1 + t2 - t3)
        return C

    def Mdot(self, q: Any, qd: Any, p: Any = None) -> Array:
        """Ṁ = Σ_i ∂M/∂q_i q̇_i."""
        qd = np.asarray(qd, dtype=float).reshape(-1)
        Md: Array = np.einsum("ikj,i->kj", self.dM(q), qd)
        return Md

    def aba(self, q: Any, qd: Any, tau: Any) -> Array:
        """q̈ by the articulated-body algorithm (no friction)."""
        return np.array(self.pin.aba(self.model, self.data, np.asarray(q, float),
                                     np.asarray(qd, float), np.asarray(tau, float)))


def compiled_for_chain(chain: ChainData, consts: Callable[..., Any], home: Callable[..., Any],
                       h: Callable[..., Any] | None, dh: Callable[..., Any] | None) -> Any:
    """Return a `CompiledModel` whose model callables are Pinocchio's (see `PinocchioDynamics`)."""
    from ctrlcheck.model.plant import CompiledModel

    dyn = PinocchioDynamics(chain)
    return CompiledModel(M=dyn.M, C=dyn.C, g=dyn.g, dg=dyn.dg, U=None, gamma=None, D=None, dD=None,
                     consts=consts, home=home, h=h, dh=dh, Mdot=dyn.Mdot, gradU=None,
                     C_christoffel=dyn.C)


def sympy_numbers(values: Array) -> tuple[sp.Expr, ...]:
    """Numbers as sympy floats (NaN for missing), for the model's symbolic facade."""
    return tuple(sp.nan if not np.isfinite(v) else sp.Float(float(v)) for v in values)


# ==== the Plant ============================================================================

def chain_plant(spec: Spec, values: Mapping[str, float] | None = None) -> Any:
    """Return the `Plant` of a chain spec at ``values`` (default: nominal), evaluated by Pinocchio.

    ``plant.symbolic`` is a facade without M, C, g (``None``): it carries the
    coordinates, inputs, friction and limits only. ``plant.chain`` is the `ChainData`.
    """
    from ctrlcheck.model.derive import (
        ActuatorInfo,
        SymbolicModel,
        actuator_infos,
        output_expressions,
    )
    from ctrlcheck.model.plant import Plant, lambdify_numpy
    from ctrlcheck.spec import dot

    vals = dict(spec.nominal) if values is None else dict(values)
    chain, ex = chain_of(spec, vals)
    coords = list(chain.names)
    q = tuple(sp.Symbol(c, real=True) for c in coords)
    qd = tuple(sp.Symbol(dot(c), real=True) for c in coords)
    params = tuple(spec.symbols.values())
    acts = actuator_infos(spec, coords, {}, all_actuated_by_default=True)
    eff = dict(zip(coords, ex.effort, strict=True))
    acts = tuple(ActuatorInfo(a.name, a.coordinate, a.kind, a.gain, a.inertia,
                              a.limit if a.limit is not None else
                              (sp.Float(float(eff[a.coordinate]))
                               if np.isfinite(eff[a.coordinate]) else None))
                 for a in acts)
    plimits = tuple((sp.Float(float(lo)), sp.Float(float(hi))) if np.isfinite(lo) else None
                    for lo, hi in ex.position)
    outputs = output_expressions(spec, q)
    sym = SymbolicModel(
        kind=spec.model.plant.kind, coordinates=tuple(coords), independent=tuple(coords),
        q=q, qd=qd, params=params, M=None, C=None, g=None,
        potential=None, actuators=acts, viscous=sympy_numbers(ex.viscous),
        coulomb=sympy_numbers(ex.coulomb),
        static=tuple(None if not np.isfinite(s) else sp.Float(float(s)) for s in ex.static),
        position_limits=plimits, joint_types=chain.kinds, outputs=outputs)
    nan = sp.nan
    P = list(params)
    consts = lambdify_numpy([P], [
        [a.gain for a in acts], [a.inertia for a in acts],
        [a.limit if a.limit is not None else nan for a in acts],
        list(sym.viscous), list(sym.coulomb), [s if s is not None else nan for s in sym.static]])
    home = lambdify_numpy([P], [sp.Integer(0)] * len(coords))
    h = dh = None
    if outputs:
        hm = sp.Matrix(list(outputs.values()))
        h = lambdify_numpy([list(q), P], hm)
        dh = lambdify_numpy([list(q), P], hm.jacobian(sp.Matrix(q)))
    fn = compiled_for_chain(chain, consts, home, h, dh)
    plant = Plant.from_symbolic(spec.name, sym, {**spec.nominal, **vals}, compiled=fn)

    def rebuild(new: Mapping[str, float]) -> Any:
        return chain_plant(spec, new)

    from dataclasses import replace
    return replace(plant, chain=chain, chain_extras=ex, _rebuild=rebuild)
