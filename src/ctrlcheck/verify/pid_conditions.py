"""Lyapunov tuning conditions of Pérez Méndez 2022 (§3.4, §4.1) for PD, PID and hyperbolic PID.

Closed loop (Pérez Méndez 2022, §3.4, the model (2.16) without the Coulomb/static part f_f)::

    M(q) q̈ + C(q, q̇) q̇ + B q̇ + g(q) = τ,   q̃ = q_d − q,  q_d constant,
    PD   (sec. 4.1):   τ = Kp q̃ − Kv q̇ + g(q)
    PID  (eq. (3.43)): τ = Kp q̃ + Ki ξ − Kv q̇ + g(q),  ξ̇ = q̃,  ξ(0) = 0
    hyperbolic PID (eq. (3.57)): τ = Kp s(α q̃) + Ki ∫ s(α q̃) − Kv s(α q̇) + g(q),
                                 s(x) = sinh x / (1 + cosh x) = tanh(x/2).

With ``gravity_compensation: false`` the ``+ g(q)`` is dropped; that is the
case Kelly, Santibáñez and Loría analyse (ref. [2], ch. 13), and the only one in
which the k_g terms of the thesis's conditions mean anything: with g(q)
compensated exactly they vanish (k_g := 0 below). Every result says which
variant it used (``details["variant"]``).

**The local PID analysis, re-derived** (ref. [2], ch. 13; it is what Pérez Méndez 2022,
§3.4.1-3.4.4 transcribes). Let ξ* = Ki⁻¹ g(q_d) (0 with gravity compensation),
z = ξ − ξ*, and the state x = (w, q̃, q̇) with **w = α z + q̃** (Pérez Méndez 2022 uses w
in (3.20) without defining it). With K'v = Kv + B::

    V = (1/2α) wᵀ Ki w + (α/2) q̃ᵀ K'v q̃ − α q̃ᵀ M(q) q̇ + ½ q̇ᵀ M(q) q̇
        + ½ q̃ᵀ (Kp − Ki/α) q̃ + U(q_d − q̃) − U(q_d) + q̃ᵀ g(q_d)          (3.20)
    V̇ = −q̇ᵀ [K'v − α M(q)] q̇ − q̃ᵀ [α Kp − Ki] q̃ − α q̃ᵀ Cᵀ(q, q̇) q̇
        − α q̃ᵀ [g(q_d) − g(q)]                                            (3.28)

(checked numerically against the closed loop in tests/unit/verify). With
‖C(q, x) y‖ <= k_C1 ‖x‖ ‖y‖ and ‖g(x) − g(y)‖ <= k_g ‖x − y‖::

    V̇ <= −[λmin{K'v} − α (λmax{M} + k_C1 ‖q̃‖)] ‖q̇‖² − [α (λmin{Kp} − k_g) − λmax{Ki}] ‖q̃‖²

so V̇ <= 0 (and = 0 only at q̃ = q̇ = 0) wherever ‖q̃‖ < η_α,
η_α = (λmin{K'v}/α − λmax{M}) / k_C1, for any α > λmax{Ki}/(λmin{Kp} − k_g).
V is positive definite when λmin{Kp − Ki/α} > k_g and, as (3.26)-(3.27) bound
it, when α < λmin{M} λmin{K'v}/λ²max{M}; both together are the interval (3.21),
which is nonempty exactly when (3.30) = the corrected (4.3) holds. The local
conclusion (LaSalle) needs a sublevel set of V inside ‖q̃‖ < η_α; completing
the square, V >= ½ ‖q̃‖² [α(λmin{K'v} − α λmax{M}) + λmin{Kp − Ki/α} − k_g], so
a step that starts with V(x0) below ½ η_α² times that bracket converges to q_d.

**Misprints of Pérez Méndez 2022 corrected here** (printed → correct, and how we know):

* (3.15) ``− Kv q̃̇`` → ``+ Kv q̃̇`` (= −Kv q̇): (3.17), (3.43) and sec. 4.1 have
  −Kv q̇, and only that sign damps.
* (3.18)/(3.19) equilibrium ``ζ* = Ki⁻¹ g(q_d)`` for a controller that adds
  g(q): with gravity compensation ζ* = 0; Ki⁻¹ g(q_d) is the equilibrium of the
  PID without it (ref. [2] eq. for the PID closed loop).
* (3.20): the vector is (w, q̃, q̇), not (w, q̃, q̃̇) (the cross term must be
  −α q̃ᵀ M q̇ for V̇ to contain −α q̃ᵀ Kp q̃; (3.25)-(3.27) use q̇); w = α z + q̃ is
  not defined in the thesis.
* (3.24) is a sufficient condition for (3.23) (Weyl), not a consequence of it.
* (3.28) prints ``−q̇ᵀ[Kv − αM] q̃ − q̇ᵀ[αKp − Ki] q̃``; the quadratic forms are in
  q̇ and in q̃ respectively: derived above, and the printed form disagrees with
  the numerical dV/dt along the closed loop (test_pid_conditions.py).
* viscous friction: (3.18) keeps B q̇, but (3.20)-(3.42) ignore it; B enters V
  next to Kv (K'v = Kv + B), so every Kv of the conditions is K'v.
* (3.31) ``>= 0`` must be ``> 0`` (η = 0 proves nothing); it follows from (3.30)
  because λmin{M} <= λmax{M}.
* (3.33)-(3.36) bound ``‖q̇‖ < η``; the Coriolis term is bounded by
  α k_C1 ‖q̃‖ ‖q̇‖², so the region is ‖q̃‖ < η_α (any q̇, any w). (3.32)'s η is
  the supremum of η_α over the admissible α (α → its lower end).
* (3.40)-(3.42) and (4.2)-(4.3) print ``<`` where the proof needs ``>``:
  (3.40) λmin{Ki} < 0 contradicts Ki > 0 (4.1 has it right), (3.41)/(4.2)
  λmin{Kp} < k_g makes V indefinite, (3.42)/(4.3) is (3.30) reversed.
* (3.46) ``ρ̇ = Ki ρ`` → ``ρ̇ = q̃``; §3.4.6's "strict" Lyapunov function (3.47)
  (½ q̇ᵀ Kp q̃ for ½ q̃ᵀ Kp q̃, ½ q̇ᵀ M q̇ and ½ ρᵀ Ki ρ written twice, ε0
  intervals (3.48)-(3.51) with λmax where positivity needs λmin) and its claim
  of *global* asymptotic stability are not used: the thesis's own ch. 1 and
  ref. [2] state that the linear PID is only locally asymptotically stable.

**Hyperbolic PID.** §3.5 proves no condition that can be checked: (3.61)
writes the proportional potential as √(ln(cosh(αq̃) + 1 − ln 2))ᵀ Kp √(...) (the
potential of Kp s(αq̃) is Σ k_pi (2/α) ln cosh(α q̃_i / 2), the 1/α is missing)
and contains terms that cancel pairwise (ε0² ρᵀMρ/(1+‖ρ‖)² and
ε0² q̃ᵀMq̃/(1+‖q̃‖)² appear with both signs); (3.62)-(3.63) use ρ̇ = q̃ although
(3.60) defines ρ̇ = s(αq̃); the entries of Θ in (3.65)-(3.66) depend on the
state and on symbols never defined (γ1, K_c, λ_{K_o}), and the ε0 intervals
(3.66) appeals to are never given for this controller. The gain conditions of
a hyperbolic PID are therefore reported INCONCLUSIVE with that reason; what is
checked is what does not need the proof: gains symmetric positive definite,
α > 0, the torque at t = 0, and the linearization at q_d (s'(0) = 1/2, so it
is the linear PID with gains (α/2) K; Hurwitz ⇒ locally exponentially stable,
ref. [3], Thm. 4.7).

Sound use of the model constants: every condition is monotone in λmin{M}
(helps), λmax{M}, k_C1, k_g (hurt); it is evaluated with the guaranteed bounds
on the unfavourable side (PASS is then certified) and with the search values on
the favourable side (FAIL then holds for the true constants); when the two
disagree the result is INCONCLUSIVE with both margins in ``details``.

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), §3.4-3.5 and §4.1, eqs. (3.15)-(3.66), (4.1)-(4.3).
.. [2] R. Kelly, V. Santibáñez, A. Loría, "Control of Robot Manipulators in Joint
   Space", Springer, 2005, ch. 6-7 (PD), ch. 13 (PID).
.. [3] H. K. Khalil, "Nonlinear Systems", 3rd ed., Prentice Hall, 2002, Thm. 4.7.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError, PkgError
from ctrlcheck.model import Plant
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import PD, PID, PIDTanh
from ctrlcheck.verify.bounds import certified_bounds
from ctrlcheck.verify.pid_checks import (
    common_checks,
    home_configuration,
    hyperbolic_conditions,
    linear_conditions,
)
from ctrlcheck.verify.pid_lyapunov import (
    Constants,
    Gains,
    StepTask,
    choose_alpha,
    closed_loop,
    hyperbolic_potential,
    hyperbolic_s,
    lambda_min,
    level_set_alpha,
    lyapunov_derivative,
    lyapunov_function,
    pid_torque,
    symmetric_part,
)
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]

#: Relative asymmetry above which a gain matrix is not symmetric.
SYMMETRY_TOL = 1e-12

_EQ_REF = "Pérez Méndez 2022"


def controller_gains(spec: Spec, name: str, n: int) -> Gains:
    """Read controller ``name`` of ``spec`` (kind pd, pid or pid_tanh) as `Gains`.

    Parameters
    ----------
    spec
        The loaded spec.
    name
        The controller's name in the spec.
    n
        Number of coordinates.

    Returns
    -------
    Gains
        Kp, Kv (and Ki) as n × n matrices, α, and the variant.
    """
    c = spec.model.controllers.get(name)
    base: tuple[Any, ...] = ("controllers", name)
    if not isinstance(c, PD | PID | PIDTanh):
        raise spec.error(base, f"controller {name!r} is not a pd, pid or pid_tanh controller")
    Kp = spec.gain_matrix(base + ("Kp",), c.Kp, n)
    Kv = spec.gain_matrix(base + ("Kv",), c.Kv, n)
    Ki = spec.gain_matrix(base + ("Ki",), c.Ki, n) if isinstance(c, PID) else None
    alpha = spec.value(base + ("alpha",), c.alpha) if isinstance(c, PIDTanh) else None
    la = None
    if isinstance(c, PID) and not isinstance(c, PIDTanh) and c.lyapunov_alpha is not None:
        la = spec.value(base + ("lyapunov_alpha",), c.lyapunov_alpha)
        if not la > 0:
            raise spec.error(base + ("lyapunov_alpha",), f"must be > 0 (got {la:g})")
    return Gains(name, c.kind, Kp, Kv, Ki, alpha, la, c.gravity_compensation)


def step_task(spec: Spec, coordinates: Sequence[str]) -> StepTask | None:
    """Return the spec's ``task:`` as a step, or None (no task, or a time-varying target).

    Coordinates missing from ``initial`` / ``initial_velocity`` / ``target`` are 0.

    Parameters
    ----------
    spec
        The loaded spec.
    coordinates
        The plant's coordinates, in order.

    Returns
    -------
    StepTask or None
        q0, q̇0 and q_d, or None.
    """
    task = spec.model.task
    if task is None:
        return None
    t = sp.Symbol("t", real=True)
    q_d = []
    for c in coordinates:
        v = task.target.get(c, 0)
        e = spec.expr(("task", "target", c), v, {"t": t})
        if t in e.free_symbols:
            return None
        q_d.append(float(e.subs(spec.symbols_to_nominal())))
    q0 = [spec.value(("task", "initial", c), task.initial.get(c, 0)) for c in coordinates]
    vel = task.initial_velocity or {}
    qd0 = [spec.value(("task", "initial_velocity", c), vel.get(c, 0)) for c in coordinates]
    return StepTask(np.array(q0, float), np.array(qd0, float), np.array(q_d, float))



def check_pid(plant: Plant, gains: Gains, constants: Constants, *,
              task: StepTask | None = None) -> list[CheckResult]:
    """Every tuning condition of one controller (see the module docstring).

    Parameters
    ----------
    plant
        The plant (unconstrained, fully actuated by torques).
    gains
        The controller (`controller_gains`).
    constants
        Certified model constants (`Constants.from_bounds`).
    task
        The step (`step_task`), for the region-of-attraction and torque checks.

    Returns
    -------
    list of CheckResult
        Ids ``pid.<controller>.<check>``; which checks depend on the kind.
    """
    pre = f"pid.{gains.name}."
    out: list[CheckResult] = []
    q_ref = task.q_d if task is not None else np.zeros(plant.n)
    B = symmetric_part(plant.viscous_matrix(q_ref))
    mats = {"Kp": gains.Kp, "Kv": gains.Kv}
    if gains.Ki is not None:
        mats["Ki"] = gains.Ki

    # --- gains symmetric, positive definite ---------------------------------------------
    asym = {k: float(np.abs(K - K.T).max() / max(1e-300, float(np.abs(K).max())))
            for k, K in mats.items()}
    out.append(CheckResult.from_bound(
        pre + "gains_symmetric", measured=max(asym.values()), bound=SYMMETRY_TOL, sense="<=",
        equation=f"{_EQ_REF} eq. (3.15): Kp, Kv, Ki symmetric",
        details={f"asymmetry_{k}": v for k, v in asym.items()}))
    lmins = {k: lambda_min(K) for k, K in mats.items()}
    eq_pd = ("Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite "
             "((3.40) prints λmin{Ki} < 0)")
    out.append(CheckResult.from_bound(
        pre + "gains_positive_definite", measured=min(lmins.values()), bound=0.0, sense=">=",
        equation=eq_pd, tolerance=1e-12 * max(1.0, max(abs(v) for v in lmins.values())),
        details={f"lambda_min_{k}": v for k, v in lmins.items()}))

    if gains.kind == "pid_tanh":
        out += hyperbolic_conditions(plant, gains, task, pre)
    else:
        out += linear_conditions(plant, gains, constants, task, pre, B)

    out += common_checks(plant, gains, task, pre)
    return out


# ==== registry family ====================================================================

_PID_KINDS = ("pd", "pid", "pid_tanh")


def _applies(spec: object) -> bool:
    assert isinstance(spec, Spec)
    return spec.model.plant.kind != "linear" and any(
        c.kind in _PID_KINDS for c in spec.model.controllers.values())


def _gap_option(entries: Sequence[Mapping[str, Any]]) -> float:
    for e in entries:
        opts = e.get("options") or {}
        if isinstance(opts, Mapping) and "gap" in opts:
            return float(opts["gap"])
    return 1e-3


def model_constants(plant: Plant, *, gap: float = 1e-3) -> Constants:
    """Return the four constants the conditions need (or why they are unavailable).

    Parameters
    ----------
    plant
        The plant.
    gap
        Requested relative gap between the search value and the guaranteed bound.

    Returns
    -------
    Constants
        λmin{M}, λmax{M}, k_C1, k_g as intervals, or the reason they are unavailable.
    """
    try:
        b = certified_bounds(plant, gap=gap, names=["lambda_min_M", "lambda_max_M", "k_C1",
                                                     "k_g"])
    except ModelError as exc:
        return Constants.unavailable(str(exc))
    return Constants.from_bounds(b)


def check_spec_controllers(spec: Spec, plant: Plant, constants: Constants | None = None, *,
                           gap: float = 1e-3) -> list[CheckResult]:
    """`check_pid` for every pd / pid / pid_tanh controller of ``spec``.

    Parameters
    ----------
    spec
        The loaded spec.
    plant
        The plant.
    constants
        Precomputed model constants, or None to compute them when needed.
    gap
        Requested relative gap between the search value and the guaranteed bound.

    Returns
    -------
    list of CheckResult
        Ids ``pid.<controller>.<check>``.
    """
    names = [n for n, c in spec.model.controllers.items() if c.kind in _PID_KINDS]
    if not names:
        return []
    bad = actuation_problem(plant)
    if bad:
        return [CheckResult.inconclusive(f"pid.{n}.actuation", reason=bad,
                                         equation="Pérez Méndez 2022, eq. (2.16): τ ∈ Rⁿ acts on "
                                                  "every joint")
                for n in names]
    if constants is None:
        constants = (model_constants(plant, gap=gap) if _needs_constants(spec, names) else
                     Constants.unavailable("not needed: PD with gravity compensation only"))
    consts = constants
    task = step_task(spec, plant.coordinates)
    out: list[CheckResult] = []
    for n in names:
        out += check_pid(plant, controller_gains(spec, n, plant.n), consts, task=task)
    return out


def _needs_constants(spec: Spec, names: Sequence[str]) -> bool:
    """Only the PID and the PD without gravity compensation use the model constants."""
    ctrls = spec.model.controllers
    return any(ctrls[n].kind == "pid" or not getattr(ctrls[n], "gravity_compensation", True)
               for n in names)


def actuation_problem(plant: Plant) -> str | None:
    """Return why the PID conditions do not apply to ``plant`` (None when they do).

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    str or None
        The reason, or None.
    """
    if plant.constrained:
        return "the plant is reduced through constraints; the PID analysis needs q ∈ Rⁿ free"
    if plant.m != plant.n:
        return f"the plant has {plant.m} inputs for {plant.n} coordinates (not fully actuated)"
    try:
        Bm = plant.input_matrix(home_configuration(plant))
    except PkgError as exc:  # pragma: no cover - unconstrained plants always evaluate
        return str(exc)
    if not np.allclose(Bm, np.eye(plant.n)):
        return ("the inputs are not joint torques (e.g. DC-motor voltages); the conditions are "
                "stated for τ")
    return None


from ctrlcheck.verify.registry import CheckContext, register  # noqa: E402


@register("pid", applies=_applies, order=40)
def pid_family(ctx: CheckContext) -> list[CheckResult]:
    """Check the Lyapunov tuning conditions of PD / PID / hyperbolic PID (Pérez Méndez 2022).

    Pérez Méndez 2022, §3.4; one result per condition and controller.

    Parameters
    ----------
    ctx
        The check context (spec, model, entries).

    Returns
    -------
    list of CheckResult
        Ids ``pid.<controller>.<check>``.
    """
    plant = ctx.model
    if not isinstance(plant, Plant):
        return []
    gap = _gap_option(ctx.entries)
    names = [n for n, c in ctx.spec.model.controllers.items() if c.kind in _PID_KINDS]
    consts = (ctx.memo(("pid.constants", gap), lambda: model_constants(plant, gap=gap))
              if _needs_constants(ctx.spec, names) and not plant.constrained else None)
    return check_spec_controllers(ctx.spec, plant, consts, gap=gap)


__all__ = ["Constants", "Gains", "StepTask", "actuation_problem", "check_pid",
           "check_spec_controllers", "choose_alpha", "closed_loop", "controller_gains",
           "hyperbolic_potential", "hyperbolic_s", "level_set_alpha", "lyapunov_derivative",
           "lyapunov_function", "model_constants", "pid_torque", "step_task"]
