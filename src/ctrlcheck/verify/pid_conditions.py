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

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError, PkgError
from ctrlcheck.model import Plant
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import PD, PID, PIDTanh
from ctrlcheck.verify.bounds import ModelBounds, certified_bounds
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]

Kind = Literal["pd", "pid", "pid_tanh"]

#: Relative asymmetry above which a gain matrix is not symmetric.
SYMMETRY_TOL = 1e-12

_EQ_REF = "Pérez Méndez 2022"


# ==== the hyperbolic function ============================================================

def hyperbolic_s(x: Any) -> Any:
    """s(x) = sinh(x) / (1 + cosh(x)) of Pérez Méndez 2022, eq. (3.57), evaluated as tanh(x/2).

    The two are the same function (half-angle identity: tanh(x/2) = sinh x / (1 +
    cosh x)); sinh and cosh overflow for |x| > 710 and their ratio is then NaN,
    whereas tanh(x/2) is bounded by 1 and exact to rounding for every x.
    """
    return np.tanh(np.asarray(x, dtype=float) / 2.0)


def hyperbolic_potential(x: Any, alpha: float) -> Any:
    """∫₀ˣ s(α y) dy = (2/α) ln cosh(α x / 2), the potential of Kp s(α q̃) (cf. Pérez Méndez
    2022, eq. (3.61)).

    Pérez Méndez 2022, eq. (3.61) prints ln(cosh(α q̃) + 1 − ln 2) without the factor 1/α (and
    with the ``− ln 2`` inside the logarithm); ln(1 + cosh αx) − ln 2 =
    2 ln cosh(αx/2), so the correct potential is (1/α)(ln(1 + cosh αx) − ln 2).
    Evaluated without overflow as (2/α)(|y| + log1p(e^{−2|y|}) − ln 2), y = αx/2.
    """
    y = np.abs(alpha * np.asarray(x, dtype=float) / 2.0)
    return (2.0 / alpha) * (y + np.log1p(np.exp(-2.0 * y)) - math.log(2.0))


# ==== gains and task =====================================================================

@dataclass(frozen=True)
class Gains:
    """The gains of one pd / pid / pid_tanh controller (SI, radians)."""

    name: str
    kind: Kind
    Kp: Array
    Kv: Array
    Ki: Array | None = None
    alpha: float | None = None  # hyperbolic gain α of (3.57)
    lyapunov_alpha: float | None = None  # α of the Lyapunov function (3.20)-(3.21)
    gravity_compensation: bool = True

    @property
    def n(self) -> int:
        """Number of joints."""
        return int(self.Kp.shape[0])


def controller_gains(spec: Spec, name: str, n: int) -> Gains:
    """Read controller ``name`` of ``spec`` (kind pd, pid or pid_tanh) as `Gains`."""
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


@dataclass(frozen=True)
class StepTask:
    """A set-point step: start q0 (at velocity qd0, integral 0) and constant target q_d."""

    q0: Array
    qd0: Array
    q_d: Array


def step_task(spec: Spec, coordinates: Sequence[str]) -> StepTask | None:
    """The spec's ``task:`` as a step, or None (no task, or a time-varying target).

    Coordinates missing from ``initial`` / ``initial_velocity`` / ``target`` are 0.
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


# ==== constants ==========================================================================

@dataclass(frozen=True)
class Constants:
    """The model constants the conditions use, each as an interval [lower, upper].

    ``available`` is False when they could not be computed (constrained model,
    unbounded coordinate); ``reason`` says why.
    """

    lambda_min_M: tuple[float, float]
    lambda_max_M: tuple[float, float]
    k_C1: tuple[float, float]
    k_g: tuple[float, float]
    reason: str | None = None

    @property
    def available(self) -> bool:
        """True when every constant has a finite guaranteed bound."""
        return self.reason is None

    @classmethod
    def from_bounds(cls, b: ModelBounds) -> Constants:
        """Take the four constants from `certified_bounds` output."""
        vals = {k: (b[k].lower, b[k].upper) for k in ("lambda_min_M", "lambda_max_M",
                                                       "k_C1", "k_g")}
        bad = [b[k].unbounded for k in vals if b[k].unbounded]
        if not bad and not (vals["lambda_min_M"][0] > 0):
            bad.append(f"the certified λmin{{M}} is not positive ({vals['lambda_min_M'][0]:g})")
        bad = list(dict.fromkeys(bad))  # one reason shared by every constant is said once
        return cls(**vals, reason="; ".join(str(x) for x in bad) if bad else None)

    @classmethod
    def unavailable(cls, reason: str) -> Constants:
        """Placeholder when the bounds cannot be computed."""
        nan = (math.nan, math.nan)
        return cls(nan, nan, nan, nan, reason)

    def side(self, which: Literal["pessimistic", "optimistic"], *, gravity_compensation: bool
             ) -> dict[str, float]:
        """One value per constant: the unfavourable ends, or the favourable ones."""
        p = which == "pessimistic"
        return {"lambda_min_M": self.lambda_min_M[0] if p else self.lambda_min_M[1],
                "lambda_max_M": self.lambda_max_M[1] if p else self.lambda_max_M[0],
                "k_C1": self.k_C1[1] if p else self.k_C1[0],
                "k_g": 0.0 if gravity_compensation else (self.k_g[1] if p else self.k_g[0])}


# ==== the Lyapunov function of (3.20) and its derivative (3.28), corrected ===============

def _sym(K: Array) -> Array:
    return 0.5 * (K + K.T)


def _lmin(K: Array) -> float:
    return float(np.linalg.eigvalsh(_sym(K))[0])


def _lmax(K: Array) -> float:
    return float(np.linalg.eigvalsh(_sym(K))[-1])


def _xi_star(plant: Plant, gains: Gains, q_d: Array) -> Array:
    if gains.gravity_compensation or gains.Ki is None:
        return np.zeros(plant.n)
    return np.linalg.solve(gains.Ki, plant.g(q_d))


def pid_torque(plant: Plant, gains: Gains, x: Array, q_d: Array) -> Array:
    """τ of the controller at state x = (ξ, q, q̇) (Pérez Méndez 2022, eq. (3.43), (3.57),
    sec. 4.1).
    """
    n = plant.n
    xi, q, qd = x[:n], x[n:2 * n], x[2 * n:]
    e = q_d - q
    if gains.kind == "pid_tanh":
        a = float(gains.alpha or 1.0)
        tau = gains.Kp @ hyperbolic_s(a * e) - gains.Kv @ hyperbolic_s(a * qd)
    else:
        tau = gains.Kp @ e - gains.Kv @ qd
    if gains.Ki is not None:
        tau = tau + gains.Ki @ xi
    if gains.gravity_compensation:
        tau = tau + plant.g(q)
    return np.asarray(tau, dtype=float)


def closed_loop(plant: Plant, gains: Gains, x: Array, q_d: Array) -> Array:
    """ẋ of the closed loop, x = (ξ, q, q̇); ξ̇ = q̃ (or s(αq̃) for the hyperbolic PID).

    Pérez Méndez 2022, eq. (3.46) prints ρ̇ = Ki ρ; the integral state obeys ρ̇ = q̃ (its own
    definition ρ = ∫ q̃ two lines above).
    """
    n = plant.n
    q, qd = x[n:2 * n], x[2 * n:]
    tau = pid_torque(plant, gains, x, q_d)
    qdd = plant.forward_dynamics(q, qd, np.linalg.solve(plant.input_matrix(q), tau))
    e = q_d - q
    xid = hyperbolic_s(float(gains.alpha or 1.0) * e) if gains.kind == "pid_tanh" else e
    return np.concatenate([xid, qd, qdd])


def lyapunov_function(plant: Plant, gains: Gains, x: Array, q_d: Array, alpha: float) -> float:
    """V of Pérez Méndez 2022, eq. (3.20), corrected, at x = (ξ, q, q̇) (linear PID).

    V = (1/2α) wᵀKi w + (α/2) q̃ᵀ(Kv + B) q̃ − α q̃ᵀ M q̇ + ½ q̇ᵀ M q̇ + ½ q̃ᵀ(Kp − Ki/α) q̃
    + [U(q) − U(q_d) + q̃ᵀ g(q_d)] (the bracket only without gravity compensation),
    w = α (ξ − ξ*) + q̃, M including actuator inertia.
    """
    n = plant.n
    assert gains.Ki is not None
    xi, q, qd = x[:n], x[n:2 * n], x[2 * n:]
    e = q_d - q
    w = alpha * (xi - _xi_star(plant, gains, q_d)) + e
    M = plant.M(q, with_actuators=True)
    Kvp = gains.Kv + plant.viscous_matrix(q)
    V = (w @ gains.Ki @ w / (2 * alpha) + 0.5 * alpha * e @ Kvp @ e - alpha * e @ M @ qd
         + 0.5 * qd @ M @ qd + 0.5 * e @ (gains.Kp - gains.Ki / alpha) @ e)
    if not gains.gravity_compensation:
        V += plant.potential(q) - plant.potential(q_d) + e @ plant.g(q_d)
    return float(V)


def lyapunov_derivative(plant: Plant, gains: Gains, x: Array, q_d: Array, alpha: float
                        ) -> float:
    """V̇ of Pérez Méndez 2022, eq. (3.28), corrected (linear PID, no Coulomb friction).

    V̇ = −q̇ᵀ[Kv + B − αM] q̇ − q̃ᵀ[αKp − Ki] q̃ − α q̃ᵀ Cᵀ(q, q̇) q̇ − α q̃ᵀ[g(q_d) − g(q)],
    the last term only without gravity compensation. Pérez Méndez 2022 prints the first
    two quadratic forms as q̇ᵀ[·]q̃ (see the module docstring).
    """
    n = plant.n
    assert gains.Ki is not None
    q, qd = x[n:2 * n], x[2 * n:]
    e = q_d - q
    M = plant.M(q, with_actuators=True)
    Kvp = gains.Kv + plant.viscous_matrix(q)
    C = plant.C(q, qd)
    Vd = (-qd @ (Kvp - alpha * M) @ qd - e @ (alpha * gains.Kp - gains.Ki) @ e
          - alpha * e @ C.T @ qd)
    if not gains.gravity_compensation:
        Vd -= alpha * e @ (plant.g(q_d) - plant.g(q))
    return float(Vd)


# ==== the conditions =====================================================================

@dataclass(frozen=True)
class _Side:
    """Numbers of one condition evaluated on one side of the constants."""

    measured: float
    bound: float

    @property
    def margin_ge(self) -> float:
        return self.measured - self.bound

    @property
    def margin_le(self) -> float:
        return self.bound - self.measured


def _decide(check_id: str, pess: _Side, opt: _Side, *, sense: Literal["<=", ">="],
            equation: str, details: Mapping[str, Any], tolerance: float = 0.0) -> CheckResult:
    """PASS when it holds with the unfavourable constants, FAIL when it fails with the
    favourable ones, else INCONCLUSIVE (the true constants lie between)."""
    d = dict(details)
    d["measured_optimistic"] = opt.measured
    d["bound_optimistic"] = opt.bound
    r = CheckResult.from_bound(check_id, measured=pess.measured, bound=pess.bound, sense=sense,
                               equation=equation, tolerance=tolerance, details=d)
    if r.verdict.value == "fail":
        m_opt = opt.margin_le if sense == "<=" else opt.margin_ge
        if not (m_opt < -tolerance):
            return CheckResult.inconclusive(
                check_id, reason="fails with the guaranteed bounds of the model constants but "
                "holds with the best values found by search; the true constants lie between "
                "(refine with a smaller --gap)", equation=equation, measured=pess.measured,
                bound=pess.bound, sense=sense, details=d)
    return r


def _base_details(gains: Gains, c: Mapping[str, float], B: Array) -> dict[str, Any]:
    return {
        "variant": ("gravity_compensation: true — τ adds g(q), the k_g terms vanish (k_g := 0)"
                    if gains.gravity_compensation else
                    "gravity_compensation: false — the PID of Kelly et al. ch. 13, with k_g"),
        "friction": "viscous B added to Kv (K'v = Kv + B)" if np.any(B) else "no viscous friction",
        **{f"{k}_used": v for k, v in c.items()},
    }


def _alpha_interval(gains: Gains, c: Mapping[str, float], B: Array) -> tuple[float, float]:
    """(3.21): λmax{Ki}/(λmin{Kp} − k_g) < α < λmin{M} λmin{K'v} / λ²max{M}."""
    assert gains.Ki is not None
    den = _lmin(gains.Kp) - c["k_g"]
    lo = _lmax(gains.Ki) / den if den > 0 else math.inf
    hi = c["lambda_min_M"] * _lmin(gains.Kv + B) / c["lambda_max_M"] ** 2
    return lo, hi


def _eta(gains: Gains, c: Mapping[str, float], B: Array, alpha: float) -> float:
    """η_α = (λmin{K'v}/α − λmax{M}) / k_C1: V̇ <= 0 is proved for ‖q̃‖ < η_α."""
    num = _lmin(gains.Kv + B) / alpha - c["lambda_max_M"]
    if num <= 0:
        return 0.0
    return math.inf if c["k_C1"] == 0 else num / c["k_C1"]


def _gamma(gains: Gains, c: Mapping[str, float], B: Array, alpha: float) -> float:
    """V >= ½ γ ‖q̃‖²: γ = α(λmin{K'v} − α λmax{M}) + λmin{Kp − Ki/α} − k_g."""
    assert gains.Ki is not None
    return (alpha * (_lmin(gains.Kv + B) - alpha * c["lambda_max_M"])
            + _lmin(gains.Kp - gains.Ki / alpha) - c["k_g"])


def _v0(plant: Plant, gains: Gains, task: StepTask, alpha: float, kg_upper: float) -> float:
    """V(x0) at the start of the step (ξ(0) = 0); potential bounded by ½ k_g ‖q̃‖² if unknown."""
    x0 = np.concatenate([np.zeros(plant.n), task.q0, task.qd0])
    if gains.gravity_compensation or not math.isnan(plant.potential(task.q0)):
        return lyapunov_function(plant, gains, x0, task.q_d, alpha)
    g2 = replace(gains, gravity_compensation=True)
    e = task.q_d - task.q0
    # without U: V without the bracket, with w shifted by ξ*, plus ½ k_g ‖q̃‖² >= bracket
    w = alpha * (0 - _xi_star(plant, gains, task.q_d)) + e
    assert gains.Ki is not None
    base = lyapunov_function(plant, g2, x0, task.q_d, alpha)
    base += (w @ gains.Ki @ w - e @ gains.Ki @ e) / (2 * alpha)
    return float(base + 0.5 * kg_upper * e @ e)


def _level_margin(plant: Plant, gains: Gains, c: Mapping[str, float], B: Array,
                  task: StepTask, alpha: float, kg_upper: float) -> tuple[float, float, float]:
    """(V(x0), c* = ½ η_α² γ(α), η_α): the step is certified when V(x0) < c*."""
    eta = _eta(gains, c, B, alpha)
    gam = _gamma(gains, c, B, alpha)
    v0 = _v0(plant, gains, task, alpha, kg_upper)
    if gam <= 0 or eta <= 0:
        return v0, 0.0 if gam <= 0 else 0.5 * eta**2 * gam, eta
    cstar = math.inf if math.isinf(eta) else 0.5 * eta**2 * gam
    return v0, cstar, eta


def _alpha_region(gains: Gains, c: Mapping[str, float], B: Array) -> tuple[float, float]:
    """α for which V̇ <= 0 is proved on a ball ‖q̃‖ < η_α, η_α > 0, and V > 0.

    α > λmax{Ki}/(λmin{Kp} − k_g) (the ‖q̃‖² coefficient of V̇ is negative) and
    α < λmin{K'v}/λmax{M} (η_α > 0). Completing the square in V (module docstring)
    shows V > 0 for every such α: the upper end λmin{M}λmin{K'v}/λ²max{M} of
    (3.21) comes from the cruder bound (3.26)-(3.27) and is not needed.
    """
    assert gains.Ki is not None
    den = _lmin(gains.Kp) - c["k_g"]
    lo = _lmax(gains.Ki) / den if den > 0 else math.inf
    return lo, _lmin(gains.Kv + B) / c["lambda_max_M"]


def choose_alpha(gains: Gains, c: Mapping[str, float], B: Array) -> float:
    """α of (3.20) from the interval (3.21): the spec's ``lyapunov_alpha``, else the
    geometric mean of the interval's ends (the middle in log scale)."""
    if gains.lyapunov_alpha is not None:
        return gains.lyapunov_alpha
    lo, hi = _alpha_interval(gains, c, B)
    if math.isfinite(lo) and lo > 0 and hi > 0:
        return math.sqrt(lo * hi)
    return hi if hi > 0 else 1.0


def level_set_alpha(plant: Plant, gains: Gains, c: Mapping[str, float], B: Array,
                    task: StepTask, kg_upper: float, *, points: int = 241) -> float | None:
    """The α that certifies the step best: max (c* − V(x0))/c* over `_alpha_region`.

    The spec's ``lyapunov_alpha`` is used as given. None when the region is empty.
    """
    if gains.lyapunov_alpha is not None:
        return gains.lyapunov_alpha
    lo, hi = _alpha_region(gains, c, B)
    if not (math.isfinite(lo) and lo > 0 and hi > lo):
        return None
    grid = np.exp(np.linspace(math.log(lo), math.log(hi), points + 2)[1:-1])
    best, best_a = -math.inf, float(grid[len(grid) // 2])
    for a in grid:
        v0, cstar, _ = _level_margin(plant, gains, c, B, task, float(a), kg_upper)
        score = 1.0 if math.isinf(cstar) else ((cstar - v0) / cstar if cstar > 0 else -math.inf)
        if score > best:
            best, best_a = score, float(a)
    return best_a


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
    B = _sym(plant.viscous_matrix(q_ref))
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
    lmins = {k: _lmin(K) for k, K in mats.items()}
    eq_pd = ("Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite "
             "((3.40) prints λmin{Ki} < 0)")
    out.append(CheckResult.from_bound(
        pre + "gains_positive_definite", measured=min(lmins.values()), bound=0.0, sense=">=",
        equation=eq_pd, tolerance=1e-12 * max(1.0, max(abs(v) for v in lmins.values())),
        details={f"lambda_min_{k}": v for k, v in lmins.items()}))

    if gains.kind == "pid_tanh":
        out += _hyperbolic(plant, gains, task, pre)
    else:
        out += _linear_conditions(plant, gains, constants, task, pre, B)

    out += _common(plant, gains, task, pre)
    return out


_REASON_TANH = (
    "Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov "
    "function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is "
    "missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) "
    "has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined "
    "symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated")


def _hyperbolic(plant: Plant, gains: Gains, task: StepTask | None, pre: str
                ) -> list[CheckResult]:
    out = []
    a = float(gains.alpha if gains.alpha is not None else math.nan)
    out.append(CheckResult.from_bound(
        pre + "hyperbolic_alpha", measured=a, bound=0.0, sense=">=",
        equation="Pérez Méndez 2022, sec. 4.1: α of (3.57) a positive constant",
        details={"alpha": a, "s(x)": "tanh(x/2) = sinh x / (1 + cosh x)"}))
    for cid, eq in (("kp_condition", "Pérez Méndez 2022, eq. (3.41)/(4.2) analogue for (3.57)"),
                    ("kv_condition", "Pérez Méndez 2022, eq. (3.42)/(4.3) analogue for (3.57)"),
                    ("lyapunov_decrease", "Pérez Méndez 2022, eq. (3.66): Θ positive definite"),
                    ("task_in_region", "Pérez Méndez 2022, §3.5.2 (region of attraction)")):
        out.append(CheckResult.inconclusive(pre + cid, reason=_REASON_TANH, equation=eq))
    return out


def _linear_conditions(plant: Plant, gains: Gains, consts: Constants, task: StepTask | None,
                       pre: str, B: Array) -> list[CheckResult]:
    out: list[CheckResult] = []
    gc = gains.gravity_compensation
    Kvp = gains.Kv + B
    need_constants = gains.kind == "pid" or not gc
    if need_constants and not consts.available:
        reason = f"the model constants are not available: {consts.reason}"
        ids = ["kp_condition", "kv_condition"] if gains.kind == "pd" else \
            ["kp_condition", "kv_condition", "alpha_interval", "alpha_choice", "bound_matrix",
             "region_radius", "task_in_region"]
        return [CheckResult.inconclusive(pre + i, reason=reason, equation="Pérez Méndez 2022, §3.4")
                for i in ids]
    cp = consts.side("pessimistic", gravity_compensation=gc) if need_constants else \
        {"lambda_min_M": math.nan, "lambda_max_M": math.nan, "k_C1": math.nan, "k_g": 0.0}
    co = consts.side("optimistic", gravity_compensation=gc) if need_constants else cp
    det = _base_details(gains, cp, B)
    lkp = _lmin(gains.Kp)

    # --- Kp condition: λmin{Kp} > k_g (Pérez Méndez 2022, eq. (3.41)/(4.2) corrected)
    eq_kp = ("λmin{Kp} > k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality "
             "reversed; k_g = 0 with gravity compensation")
    out.append(_decide(pre + "kp_condition", _Side(lkp, cp["k_g"]), _Side(lkp, co["k_g"]),
                       sense=">=", equation=eq_kp, tolerance=1e-12 * max(1.0, lkp),
                       details={**det, "lambda_min_Kp": lkp}))

    if gains.kind == "pd":
        lkv = _lmin(Kvp)
        out.append(CheckResult.from_bound(
            pre + "kv_condition", measured=lkv, bound=0.0, sense=">=",
            equation="λmin{Kv + B} > 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))",
            tolerance=1e-12 * max(1.0, lkv), details={**det, "lambda_min_Kv_plus_B": lkv}))
        out.append(CheckResult.from_bound(
            pre + "region_radius", measured=math.inf, bound=0.0, sense=">=",
            equation="V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ <= 0 "
                     "everywhere (Kelly et al. 2005, ch. 6-7): global",
            details={**det, "note": "the PD result is global: no region restriction"}))
        if gc:
            if task is not None:
                x0 = np.concatenate([task.q0, task.qd0])
                e = task.q_d - task.q0
                v0 = 0.5 * x0[plant.n:] @ plant.M(task.q0, with_actuators=True) @ x0[plant.n:] \
                    + 0.5 * e @ gains.Kp @ e
                out.append(CheckResult.from_bound(
                    pre + "task_in_region", measured=float(v0), bound=math.inf, sense="<=",
                    equation="PD + gravity compensation is globally asymptotically stable "
                             "(Takegaki & Arimoto 1981; Kelly et al. 2005, Thm. 7.1)",
                    details={**det, "V(x0)": float(v0)}))
        elif task is not None:
            gq = plant.g(task.q_d)
            ng = float(np.linalg.norm(gq))
            # g(q_d) = 0 up to rounding: a threshold relative to the size of g
            scale = max(1.0, float(np.abs(plant.g(task.q0)).max()), ng)
            out.append(CheckResult.from_bound(
                pre + "steady_state", measured=ng, bound=1e-9 * scale, sense="<=",
                equation="PD without gravity compensation: the equilibrium solves "
                         "Kp q̃ = g(q_d − q̃), which is q̃ = 0 only if g(q_d) = 0 "
                         "(Kelly et al. 2005, ch. 6)",
                details={**det, "g(q_d)": gq.tolist()}))
        return out

    assert gains.Ki is not None
    lki_max = _lmax(gains.Ki)
    lkv = _lmin(Kvp)

    # --- Kv condition (3.30) = (4.3) corrected ----------------------------------------
    def kv_bound(c: Mapping[str, float]) -> float:
        den = lkp - c["k_g"]
        if den <= 0:
            return math.inf
        return lki_max / den * c["lambda_max_M"] ** 2 / c["lambda_min_M"]

    eq_kv = ("λmin{Kv + B} > λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, "
             "Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)")
    out.append(_decide(pre + "kv_condition", _Side(lkv, kv_bound(cp)), _Side(lkv, kv_bound(co)),
                       sense=">=", equation=eq_kv, tolerance=1e-12 * max(1.0, lkv),
                       details={**det, "lambda_min_Kv_plus_B": lkv, "lambda_max_Ki": lki_max,
                                "lambda_min_Kp": lkp}))

    # --- α interval (3.21) and the α chosen --------------------------------------------
    lo_p, hi_p = _alpha_interval(gains, cp, B)
    lo_o, hi_o = _alpha_interval(gains, co, B)
    eq_ai = ("λmin{M}λmin{Kv + B}/λ²max{M} > α > λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. "
             "(3.21): the interval is nonempty")
    out.append(_decide(pre + "alpha_interval", _Side(hi_p, lo_p), _Side(hi_o, lo_o), sense=">=",
                       equation=eq_ai, tolerance=1e-12 * max(1e-300, abs(hi_p)),
                       details={**det, "alpha_low": lo_p, "alpha_high": hi_p,
                                "alpha_low_optimistic": lo_o, "alpha_high_optimistic": hi_o}))
    alpha = choose_alpha(gains, cp, B)

    def logdist(lo: float, hi: float) -> float:
        if not (alpha > 0 and lo > 0 and hi > 0) or math.isinf(lo):
            return -math.inf
        return min(math.log(alpha / lo), math.log(hi / alpha))

    out.append(_decide(pre + "alpha_choice", _Side(logdist(lo_p, hi_p), 0.0),
                       _Side(logdist(lo_o, hi_o), 0.0), sense=">=",
                       equation="α of (3.20) inside the interval (3.21) (measured: "
                                "min(ln(α/α_low), ln(α_high/α)))",
                       tolerance=1e-12,
                       details={**det, "alpha": alpha, "alpha_given": gains.lyapunov_alpha
                                is not None, "alpha_low": lo_p, "alpha_high": hi_p}))

    # --- (3.27): the bound matrix positive definite (the one check of (3.27); the old id
    # lyapunov.<c>.pid_bound is an alias, ctrlcheck.verify.aliases) -----------------------
    from ctrlcheck.verify.lyapunov import pid_bound_matrix, recheck_tol

    Qp = pid_bound_matrix(Kvp, gains.Ki, alpha, cp["lambda_min_M"], cp["lambda_max_M"])
    Qo = pid_bound_matrix(Kvp, gains.Ki, alpha, co["lambda_min_M"], co["lambda_max_M"])
    pm_p, pm_o = float(np.linalg.eigvalsh(Qp)[0]), float(np.linalg.eigvalsh(Qo)[0])
    # eigvalsh errs by a few ε‖Q‖: a tolerance relative to Q's largest entry
    out.append(_decide(pre + "bound_matrix", _Side(pm_p, 0.0), _Side(pm_o, 0.0), sense=">=",
                       equation="[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, "
                                "λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)",
                       tolerance=recheck_tol(3) * float(np.abs(Qp).max()),
                       details={**det, "alpha": alpha, "Q": Qp, "Q_optimistic": Qo}))

    # --- the region where V̇ <= 0 is proved: η of (3.32) --------------------------------
    def eta_332(c: Mapping[str, float]) -> float:
        den = lkp - c["k_g"]
        if den <= 0:
            return -math.inf
        num = lkv * den / lki_max - c["lambda_max_M"]
        if c["k_C1"] == 0:
            return math.inf if num > 0 else (0.0 if num == 0 else -math.inf)
        return num / c["k_C1"]

    e_p, e_o = eta_332(cp), eta_332(co)
    out.append(_decide(pre + "region_radius", _Side(e_p, 0.0), _Side(e_o, 0.0), sense=">=",
                       equation="η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 > 0, "
                                "Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ <= 0 "
                                "for ‖q̃‖ < η_α, "
                                "η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)",
                       tolerance=0.0,
                       details={**det, "eta": e_p, "eta_optimistic": e_o,
                                "eta_alpha_at_3_21_alpha": _eta(gains, cp, B, alpha),
                                "note": "the region is ‖q̃‖ < η_α for every q̇ and w; (3.33)-"
                                        "(3.36) bound ‖q̇‖ by mistake"}))

    # --- the step starts inside a level set within the region ---------------------------
    eq_t = ("V(x0) < ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] <= "
            "min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) < α < λmin{Kv + B}/λmax{M}: the "
            "sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)")
    if task is None:
        out.append(CheckResult.inconclusive(pre + "task_in_region", reason="the spec has no "
                                            "set-point task (or its target varies with t)",
                                            equation=eq_t))
        return out
    a_ls = level_set_alpha(plant, gains, cp, B, task, cp["k_g"])
    lo_r, hi_r = _alpha_region(gains, cp, B)
    if a_ls is None or not (lo_r < a_ls < hi_r):
        a_o = level_set_alpha(plant, gains, co, B, task, co["k_g"])
        why = ("no α makes V̇ <= 0 on a ball around q_d with the guaranteed constants "
               f"(need {lo_r:.6g} < α < {hi_r:.6g})")
        if a_ls is not None:
            why = (f"the given lyapunov_alpha = {a_ls:g} is outside ({lo_r:.6g}, {hi_r:.6g}), "
                   "where V̇ <= 0 is proved on a ball")
        if a_o is not None and a_ls is None:
            why += "; with the best values found by search there is one (refine the bounds)"
        out.append(CheckResult.inconclusive(pre + "task_in_region", reason=why, equation=eq_t,
                                            details={**det, "alpha_low": lo_r,
                                                     "alpha_high": hi_r}))
        return out
    v0, cs_p, eta_a = _level_margin(plant, gains, cp, B, task, a_ls, cp["k_g"])
    _, cs_o, _ = _level_margin(plant, gains, co, B, task, a_ls, co["k_g"])
    d = {**det, "alpha": a_ls, "alpha_in_3_21": bool(lo_p < a_ls < hi_p),
         "alpha_low": lo_r, "alpha_high": hi_r, "eta_alpha": eta_a, "V(x0)": v0,
         "c_star": cs_p, "c_star_optimistic": cs_o,
         "norm_q_tilde_0": float(np.linalg.norm(task.q_d - task.q0))}
    tol = 1e-12 * max(1.0, abs(v0))
    if v0 < cs_p - tol:
        out.append(CheckResult.from_bound(pre + "task_in_region", measured=v0, bound=cs_p,
                                          sense="<=", equation=eq_t, tolerance=tol, details=d))
    else:
        why = ("the step starts outside the largest level set of V certified inside the "
               "region ‖q̃‖ < η_α; the proof says nothing about this step")
        if v0 < cs_o:
            why = ("the step is inside the level set only with the best values found by "
                   "search, not with the guaranteed bounds (refine with a smaller --gap)")
        out.append(CheckResult.inconclusive(pre + "task_in_region", reason=why, equation=eq_t,
                                            measured=v0, bound=cs_p, sense="<=", details=d))
    return out


def _common(plant: Plant, gains: Gains, task: StepTask | None, pre: str) -> list[CheckResult]:
    out: list[CheckResult] = []
    n = plant.n
    # --- torque at t = 0 against the effort limits --------------------------------------
    lim = plant.input_limits
    if task is not None and np.any(np.isfinite(lim)):
        x0 = np.concatenate([np.zeros(n), task.q0, task.qd0])
        tau = pid_torque(plant, gains, x0, task.q_d)
        u = np.linalg.solve(plant.input_matrix(task.q0), tau)
        ratio = np.where(np.isfinite(lim), np.abs(u) / np.where(np.isfinite(lim), lim, 1.0),
                         0.0)
        i = int(np.argmax(ratio))
        out.append(CheckResult.from_bound(
            pre + "initial_torque", measured=float(ratio[i]), bound=1.0, sense="<=",
            equation="|τ_i(0)| <= τ_max,i: the commanded torque at the start of the step "
                     "(Pérez Méndez 2022, Tabla 4.1 limits)",
            details={"tau_0": u.tolist(), "limits": [float(v) if np.isfinite(v) else None
                                                     for v in lim],
                     "worst_input": plant.inputs[i], "variant": gains.kind}))
    # --- friction outside the analysis ------------------------------------------------
    fr = plant.friction
    fc = float(np.nanmax(np.concatenate([np.abs(fr["coulomb"]),
                                         np.nan_to_num(np.abs(fr["static"]))])))
    eq_f = "Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)"
    if fc > 0:
        out.append(CheckResult.inconclusive(
            pre + "friction_model", reason="the spec has Coulomb/static friction "
            f"(up to {fc:g}); the Lyapunov analysis covers viscous friction only, so with it "
            "the conclusions about the step (convergence to q_d) are not proved",
            equation=eq_f, measured=fc, bound=0.0, sense="<="))
    else:
        out.append(CheckResult.from_bound(pre + "friction_model", measured=fc, bound=0.0,
                                          sense="<=", equation=eq_f,
                                          details={"note": "no Coulomb or static friction"}))
    # --- linearization at q_d ----------------------------------------------------------
    out.append(_linearization(plant, gains, task, pre))
    return out


def _linearization(plant: Plant, gains: Gains, task: StepTask | None, pre: str) -> CheckResult:
    """Eigenvalues of the closed loop linearized at (q_d, 0, ξ*) (Khalil Thm. 4.7)."""
    n = plant.n
    q_d = task.q_d if task is not None else _home(plant)
    M = plant.M(q_d, with_actuators=True)
    Minv = np.linalg.inv(M)
    B = plant.viscous_matrix(q_d)
    k = 0.5 * float(gains.alpha or 1.0) if gains.kind == "pid_tanh" else 1.0
    Kp, Kv = k * gains.Kp, k * gains.Kv
    G = np.zeros((n, n)) if gains.gravity_compensation else plant.g_full_jacobian(q_d)
    eye, zero = np.eye(n), np.zeros((n, n))
    # states (ξ, e = q − q_d, ė): ξ̇ = −k e, M ë = −(Kp + G) e − (Kv + B) ė + Ki (ξ − ξ*)
    if gains.Ki is not None:
        A = np.block([[zero, -k * eye, zero],
                      [zero, zero, eye],
                      [Minv @ gains.Ki, -Minv @ (Kp + G), -Minv @ (Kv + B)]])
    else:
        A = np.block([[zero, eye], [-Minv @ (Kp + G), -Minv @ (Kv + B)]])
    ev = np.linalg.eigvals(A)
    worst = float(ev.real.max())
    scale = float(np.abs(ev).max()) if ev.size else 1.0
    return CheckResult.from_bound(
        pre + "local_linearization", measured=worst, bound=0.0, sense="<=",
        equation="max Re λ(A) < 0 of the closed loop linearized at q_d: locally exponentially "
                 "stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022",
        tolerance=1e-9 * max(1.0, scale),
        details={"eigenvalues": [[float(z.real), float(z.imag)] for z in ev],
                 "at": q_d.tolist(), "linearized_gains_factor": k,
                 "note": ("s'(0) = 1/2: the hyperbolic PID linearizes to the PID with gains "
                          "(α/2) K") if gains.kind == "pid_tanh" else ""})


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
    """The four constants the conditions need (or why they are unavailable)."""
    try:
        b = certified_bounds(plant, gap=gap, names=["lambda_min_M", "lambda_max_M", "k_C1",
                                                     "k_g"])
    except ModelError as exc:
        return Constants.unavailable(str(exc))
    return Constants.from_bounds(b)


def check_spec_controllers(spec: Spec, plant: Plant, constants: Constants | None = None, *,
                           gap: float = 1e-3) -> list[CheckResult]:
    """`check_pid` for every pd / pid / pid_tanh controller of ``spec``."""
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


def _home(plant: Plant) -> Array:
    """The spec's home configuration, or zeros (serial_dh specs have no ``home:``)."""
    h = plant.home()
    return h[: plant.n] if h.size >= plant.n else np.zeros(plant.n)


def actuation_problem(plant: Plant) -> str | None:
    if plant.constrained:
        return "the plant is reduced through constraints; the PID analysis needs q ∈ Rⁿ free"
    if plant.m != plant.n:
        return f"the plant has {plant.m} inputs for {plant.n} coordinates (not fully actuated)"
    try:
        Bm = plant.input_matrix(_home(plant))
    except PkgError as exc:  # pragma: no cover - unconstrained plants always evaluate
        return str(exc)
    if not np.allclose(Bm, np.eye(plant.n)):
        return ("the inputs are not joint torques (e.g. DC-motor voltages); the conditions are "
                "stated for τ")
    return None


from ctrlcheck.verify.registry import CheckContext, register  # noqa: E402


@register("pid", applies=_applies, order=40)
def pid_family(ctx: CheckContext) -> list[CheckResult]:
    """Lyapunov tuning conditions of PD / PID / hyperbolic PID controllers (Pérez Méndez 2022,
    §3.4).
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
