"""The nonlinear closed loop of a controller, for `ctrlcheck.verify.roa`.

ė = F(e, sat(w(e))) in error coordinates e = x − x* from the symbolic model
(`plant.symbolic`: M, C, g, actuator gains and reflected inertia, viscous
friction), q̈ = adj(M)(E u − C q̇ − g − B q̇)/det M, and the law: state feedback
u = u* − K(x − x*) over (q, q̇), or PD/PID τ = Kp q̃ + Ki ∫q̃ − Kv q̇ (+ g(q)),
u = E⁻¹τ; each input clipped to ±limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.spec.expr import as_expr
from ctrlcheck.verify import roa_enclosures as E
from ctrlcheck.verify.registry import CheckContext

Array = NDArray[np.float64]


class NotApplicable(Exception):
    """The loop is outside what the certificate handles (reported, never raised to users)."""


@dataclass(frozen=True)
class RoaLoop:
    """A closed loop ready for the certificate."""

    name: str
    kind: str
    states: tuple[str, ...]
    x_star: Array
    A_cl: Array
    loop: E.LoopExpressions
    units: tuple[str, ...]  # "rad", "m", "rad/s", "m/s", "rad s", "m s"
    box_kind: tuple[str, ...]
    linear: Any = None  # the `ctrlcheck.verify.lyapunov.ClosedLoop` it linearizes to


def _e_symbols(n: int) -> tuple[sp.Symbol, ...]:
    return tuple(sp.Symbol(f"roa_e{j}", real=True) for j in range(n))


def _plant_dynamics(plant: Any) -> tuple[Any, Any, Any, Any]:
    """(q̈(q, q̇, u), u symbols, E, g) symbolic, with actuator inertia and viscous friction."""
    sym = plant.symbolic
    n, m = plant.n, plant.m
    coords = list(sym.coordinates)
    M = sp.Matrix(sym.M)
    E = sp.zeros(n, m)
    for j, a in enumerate(sym.actuators):
        i = coords.index(a.coordinate)
        M[i, i] = M[i, i] + a.inertia
        E[i, j] = a.gain
    u = tuple(sp.Symbol(f"roa_u{k}", real=True) for k in range(m))
    qd = sp.Matrix(sym.qd)
    b = sp.diag(*sym.viscous) if n else sp.zeros(0, 0)
    r = E * sp.Matrix(u) - sp.Matrix(sym.C) * qd - sp.Matrix(sym.g) - b * qd
    if n == 1:
        qdd = sp.Matrix([r[0] / M[0, 0]])
    else:
        qdd = M.adjugate() * r / M.det()
    return qdd, u, E, sp.Matrix(sym.g)


def _joint_type(plant: Any, i: int) -> str:
    """Return ``revolute`` or ``prismatic`` for coordinate i.

    A ``lagrangian`` coordinate is taken as an angle when it enters a trigonometric
    function of M, g or the potential (the cart of a cart-pole does not; a cyclic
    wheel angle is then also reported in m).
    """
    sym = plant.symbolic
    if sym.kind != "lagrangian":
        return sym.joint_types[i] if i < len(sym.joint_types) else "revolute"
    s = sym.q[i]
    exprs = list(sym.M) + list(sym.g) + ([sym.potential] if sym.potential is not None else [])
    for e in exprs:
        for f in as_expr(e).atoms(sp.sin, sp.cos):
            if s in f.free_symbols:
                return "revolute"
    return "prismatic"


def loop_of(ctx: CheckContext, name: str, *, coulomb: str = "refuse") -> RoaLoop:
    """Return the nonlinear closed loop of controller ``name`` in error coordinates.

    ``coulomb="ignore"`` leaves Coulomb friction out (as the linearization does); the
    certificate is then about the loop with viscous friction only, and says so.

    Parameters
    ----------
    ctx
        The check context.
    name
        The controller.
    coulomb
        ``refuse`` or ``ignore``.

    Returns
    -------
    RoaLoop
        The loop, its equilibrium and its linearization.

    Raises
    ------
    NotApplicable
        For a loop the certificate does not handle (with the reason).
    """
    from ctrlcheck.model import Plant
    from ctrlcheck.spec.schema import PD, PID, StateFeedback
    from ctrlcheck.verify.lyapunov import closed_loop

    spec = ctx.spec
    c = spec.model.controllers[name]
    plant = ctx.model
    if not isinstance(plant, Plant):
        raise NotApplicable("the spec is a linear model: there is no nonlinear loop")
    if plant.constrained:
        raise NotApplicable("constrained plants (holonomic constraints) are not handled yet")
    if np.any(np.asarray(plant.friction["coulomb"], float) != 0) and coulomb != "ignore":
        raise NotApplicable("Coulomb friction is discontinuous at q̇ = 0 (and makes a PD "
                            "loop stop short of x*); not handled. `options: {coulomb: "
                            "ignore}` certifies the loop with viscous friction only")
    if not isinstance(c, StateFeedback | PD | PID) or str(c.kind) == "pid_tanh":
        raise NotApplicable(f"controller kind {c.kind!r} is not handled")
    sym = plant.symbolic
    qdd, u, _, g = _plant_dynamics(plant)
    limits = tuple(float(x) if np.isfinite(x) else math.inf
                   for x in np.asarray(plant.input_limits, float))
    pvals = tuple(float(v) for v in plant.parameter_vector)
    cl = closed_loop(ctx, name)
    if isinstance(c, StateFeedback):
        states, x_star, e, w, F, units, kinds = _state_feedback_law(plant, cl, c, qdd)
    else:
        states, x_star, e, w, F, units, kinds = _pd_law(plant, cl, c, qdd, g)
    loop = E.LoopExpressions(e=e, u=u, params=tuple(sym.params), param_values=pvals,
                             F=tuple(as_expr(f) for f in F),
                             w=tuple(as_expr(x) for x in w), limits=limits)
    return RoaLoop(name, c.kind, states, x_star, np.asarray(cl.A_cl, float), loop, units, kinds,
                   cl)


_Law = tuple[tuple[str, ...], Array, tuple[sp.Symbol, ...], list[Any], list[Any],
             tuple[str, ...], tuple[str, ...]]


def _state_feedback_law(plant: Any, cl: Any, c: Any, qdd: Any) -> _Law:
    """Build u = u* − K(x − x*) over (q, q̇): states, x*, e, w, F, units, box kinds."""
    sym = plant.symbolic
    n = plant.n
    coords = list(plant.coordinates)
    lin_types = [_joint_type(plant, i) for i in range(n)]
    if c.states is not None and sorted(c.states) != sorted(cl.states):
        raise NotApplicable("the gain is written over output coordinates; the law then "
                            "uses the nonlinear output map, not handled yet")
    states = tuple(cl.states)
    if list(states) != coords + [f"{s}_dot" for s in coords]:
        raise NotApplicable(f"unexpected state order {list(states)}")
    assert cl.K is not None and cl.x0 is not None and cl.u0 is not None
    e = _e_symbols(2 * n)
    x_star = np.asarray(cl.x0, float)
    qsub = {sym.q[i]: float(x_star[i]) + e[i] for i in range(n)}
    qsub.update({sym.qd[i]: e[n + i] for i in range(n)})
    K = np.asarray(cl.K, float)
    w = [float(cl.u0[k]) - sum((float(K[k, j]) * e[j] for j in range(2 * n) if K[k, j]),
                                sp.Integer(0)) for k in range(plant.m)]
    F = list(e[n:]) + [qdd[i].xreplace(qsub) for i in range(n)]
    units = tuple(("m" if t == "prismatic" else "rad") for t in lin_types) + \
        tuple(("m/s" if t == "prismatic" else "rad/s") for t in lin_types)
    kinds = tuple(("prismatic" if t == "prismatic" else "revolute") for t in lin_types) + \
        ("velocity",) * n
    return states, x_star, e, w, F, units, kinds


def _pd_law(plant: Any, cl: Any, c: Any, qdd: Any, g: Any) -> _Law:
    """τ = Kp q̃ + Ki ∫q̃ − Kv q̇ (+ g(q)), u = E⁻¹τ: states, x*, e, w, F, units, box kinds."""
    sym = plant.symbolic
    n = plant.n
    lin_types = [_joint_type(plant, i) for i in range(n)]
    info = cl.info
    q_d = np.asarray(info["q_d"], float)
    q_star = np.asarray(info["q_star"], float)
    Kp, Kv = np.asarray(info["Kp"], float), np.asarray(info["Kv"], float)
    Ki = np.asarray(info["Ki"], float) if info.get("Ki") is not None else None
    zstar = (np.asarray(info["integrator_equilibrium"], float)
             if Ki is not None else np.zeros(0))
    ni = n if Ki is not None else 0
    e = _e_symbols(ni + 2 * n)
    ez, eq, ev = e[:ni], e[ni:ni + n], e[ni + n:]
    qsub = {sym.q[i]: float(q_star[i]) - eq[i] for i in range(n)}
    qsub.update({sym.qd[i]: ev[i] for i in range(n)})
    qtil = [float(q_d[i] - q_star[i]) + eq[i] for i in range(n)]
    tau = []
    for i in range(n):
        t = sum((float(Kp[i, j]) * qtil[j] - float(Kv[i, j]) * ev[j] for j in range(n)),
                sp.Integer(0))
        if Ki is not None:
            t += sum((float(Ki[i, j]) * (float(zstar[j]) + ez[j]) for j in range(n)),
                     sp.Integer(0))
        if c.gravity_compensation:
            t += g[i].xreplace(qsub)
        tau.append(t)
    Enum = np.asarray(plant.input_map_full(), float)
    if Enum.shape != (n, n):
        raise NotApplicable("a PD/PID law needs one input per coordinate")
    Einv = np.linalg.inv(Enum)
    w = [sum((float(Einv[k, i]) * tau[i] for i in range(n) if Einv[k, i]), sp.Integer(0))
         for k in range(n)]
    F = (list(qtil) if ni else []) + [-v for v in ev] + \
        [qdd[i].xreplace(qsub) for i in range(n)]
    states = tuple(cl.states)
    x_star = np.concatenate([zstar, q_d - q_star, np.zeros(n)]) if ni else \
        np.concatenate([q_d - q_star, np.zeros(n)])
    unit = ["m" if t == "prismatic" else "rad" for t in lin_types]
    units = tuple(f"{x} s" for x in unit[:ni]) + tuple(unit) + tuple(f"{x}/s" for x in unit)
    kinds = ("integral",) * ni + tuple(("prismatic" if t == "prismatic" else "revolute")
                                       for t in lin_types) + ("velocity",) * n
    return states, x_star, e, w, F, units, kinds
