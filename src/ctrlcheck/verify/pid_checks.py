"""The tuning conditions of Pérez Méndez 2022, §3.4, one function per check id.

`ctrlcheck.verify.pid_conditions.check_pid` calls them in report order; the
module docstring there derives the conditions and lists the misprints corrected.
Each condition is evaluated with the model constants on their unfavourable side
(PASS is then certified) and on their favourable side (FAIL then holds for the
true constants); when the two disagree the result is INCONCLUSIVE (`_decide`).
The closed forms are shared with the tuner (`ctrlcheck.synthesize.pid_formulas`).

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), §3.4-3.5 and §4.1.
.. [2] R. Kelly, V. Santibáñez, A. Loría, "Control of Robot Manipulators in Joint
   Space", Springer, 2005, ch. 6-7 (PD), ch. 13 (PID).
.. [3] H. K. Khalil, "Nonlinear Systems", 3rd ed., Prentice Hall, 2002, Thm. 4.7.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.model import Plant
from ctrlcheck.synthesize.pid_formulas import kv_lower_bound
from ctrlcheck.verify.pid_lyapunov import (
    Constants,
    Gains,
    StepTask,
    alpha_interval,
    alpha_region,
    choose_alpha,
    eta,
    lambda_max,
    lambda_min,
    level_margin,
    level_set_alpha,
    pid_torque,
)
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]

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
    """Decide a condition evaluated on both sides of the model constants.

    PASS when it holds with the unfavourable constants, FAIL when it fails with the
    favourable ones, else INCONCLUSIVE (the true constants lie between).
    """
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


_REASON_TANH = (
    "Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov "
    "function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is "
    "missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) "
    "has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined "
    "symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated")


def hyperbolic_conditions(plant: Plant, gains: Gains, task: StepTask | None, pre: str
                          ) -> list[CheckResult]:
    """Return the conditions of a hyperbolic PID (Pérez Méndez 2022, §3.5): α > 0, the rest.

    The rest is INCONCLUSIVE: §3.5.2 proves no checkable condition (`_REASON_TANH`).

    Parameters
    ----------
    plant
        The plant (unused; for the call site's symmetry).
    gains
        The hyperbolic PID's gains.
    task
        The step (unused).
    pre
        The id prefix ``pid.<controller>.``.

    Returns
    -------
    list of CheckResult
        ``hyperbolic_alpha``, then the inconclusive conditions.
    """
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


@dataclass(frozen=True)
class _Frame:
    """What every linear-PD/PID condition of one controller reads (built once)."""

    plant: Plant
    gains: Gains
    task: StepTask | None
    pre: str
    B: Array
    cp: Mapping[str, float]  # constants on their unfavourable side
    co: Mapping[str, float]  # ... and on their favourable side
    det: Mapping[str, Any]
    lkp: float  # λmin{Kp}
    lkv: float  # λmin{Kv + B}


def linear_conditions(plant: Plant, gains: Gains, consts: Constants, task: StepTask | None,
                       pre: str, B: Array) -> list[CheckResult]:
    """Return the conditions of a PD or linear PID, in report order (one function per check id).

    Parameters
    ----------
    plant
        The plant.
    gains
        The controller's gains.
    consts
        The certified model constants.
    task
        The step (`step_task`), or None.
    pre
        The id prefix ``pid.<controller>.``.
    B
        The viscous friction matrix (K'v = Kv + B).

    Returns
    -------
    list of CheckResult
        The conditions in report order.
    """
    gc = gains.gravity_compensation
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
    f = _Frame(plant, gains, task, pre, B, cp, co, _base_details(gains, cp, B),
               lambda_min(gains.Kp), lambda_min(gains.Kv + B))
    out = [kp_condition_check(f)]
    if gains.kind == "pd":
        out += [pd_kv_condition_check(f), pd_region_radius_check(f)]
        last = pd_task_check(f)
        return out + ([last] if last is not None else [])
    alpha = choose_alpha(gains, cp, B)
    out += [kv_condition_check(f), alpha_interval_check(f), alpha_choice_check(f, alpha),
            bound_matrix_check(f, alpha), region_radius_check(f, alpha)]
    out.append(task_in_region_check(f))
    return out


def kp_condition_check(f: _Frame) -> CheckResult:
    """``kp_condition``: λmin{Kp} > k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) corrected.

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`).

    Returns
    -------
    CheckResult
        ``pid.<controller>.kp_condition``.
    """
    eq_kp = ("λmin{Kp} > k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality "
             "reversed; k_g = 0 with gravity compensation")
    return _decide(f.pre + "kp_condition", _Side(f.lkp, f.cp["k_g"]), _Side(f.lkp, f.co["k_g"]),
                   sense=">=", equation=eq_kp, tolerance=1e-12 * max(1.0, f.lkp),
                   details={**f.det, "lambda_min_Kp": f.lkp})


def pd_kv_condition_check(f: _Frame) -> CheckResult:
    """``kv_condition`` of a PD: λmin{Kv + B} > 0 (Kelly et al. 2005, ch. 6-7).

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`).

    Returns
    -------
    CheckResult
        ``pid.<controller>.kv_condition``.
    """
    return CheckResult.from_bound(
        f.pre + "kv_condition", measured=f.lkv, bound=0.0, sense=">=",
        equation="λmin{Kv + B} > 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))",
        tolerance=1e-12 * max(1.0, f.lkv), details={**f.det, "lambda_min_Kv_plus_B": f.lkv})


def pd_region_radius_check(f: _Frame) -> CheckResult:
    """``region_radius`` of a PD: V̇ = −q̇ᵀ(Kv + B)q̇ <= 0 everywhere (Kelly et al. 2005).

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`).

    Returns
    -------
    CheckResult
        ``pid.<controller>.region_radius`` (always global).
    """
    return CheckResult.from_bound(
        f.pre + "region_radius", measured=math.inf, bound=0.0, sense=">=",
        equation="V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ <= 0 "
                 "everywhere (Kelly et al. 2005, ch. 6-7): global",
        details={**f.det, "note": "the PD result is global: no region restriction"})


def pd_task_check(f: _Frame) -> CheckResult | None:
    """``task_in_region`` (PD + g, global) or ``steady_state`` (PD without g) of a PD's step.

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`).

    Returns
    -------
    CheckResult or None
        None without a step task.
    """
    plant, task = f.plant, f.task
    if task is None:
        return None
    if f.gains.gravity_compensation:
        x0 = np.concatenate([task.q0, task.qd0])
        e = task.q_d - task.q0
        v0 = 0.5 * x0[plant.n:] @ plant.M(task.q0, with_actuators=True) @ x0[plant.n:] \
            + 0.5 * e @ f.gains.Kp @ e
        return CheckResult.from_bound(
            f.pre + "task_in_region", measured=float(v0), bound=math.inf, sense="<=",
            equation="PD + gravity compensation is globally asymptotically stable "
                     "(Takegaki & Arimoto 1981; Kelly et al. 2005, Thm. 7.1)",
            details={**f.det, "V(x0)": float(v0)})
    gq = plant.g(task.q_d)
    ng = float(np.linalg.norm(gq))
    # g(q_d) = 0 up to rounding: a threshold relative to the size of g
    scale = max(1.0, float(np.abs(plant.g(task.q0)).max()), ng)
    return CheckResult.from_bound(
        f.pre + "steady_state", measured=ng, bound=1e-9 * scale, sense="<=",
        equation="PD without gravity compensation: the equilibrium solves "
                 "Kp q̃ = g(q_d − q̃), which is q̃ = 0 only if g(q_d) = 0 "
                 "(Kelly et al. 2005, ch. 6)",
        details={**f.det, "g(q_d)": gq.tolist()})


def kv_condition_check(f: _Frame) -> CheckResult:
    """``kv_condition``: Pérez Méndez 2022, eq. (4.3) (= (3.42)) corrected, equivalent to (3.30).

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`), a PID.

    Returns
    -------
    CheckResult
        ``pid.<controller>.kv_condition``.
    """
    assert f.gains.Ki is not None
    lki_max = lambda_max(f.gains.Ki)

    def kv_bound(c: Mapping[str, float]) -> float:
        return kv_lower_bound(f.lkp, lki_max, c["k_g"], c["lambda_min_M"], c["lambda_max_M"])

    eq_kv = ("λmin{Kv + B} > λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, "
             "Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, "
             "equivalent to (3.30)")
    return _decide(f.pre + "kv_condition", _Side(f.lkv, kv_bound(f.cp)),
                   _Side(f.lkv, kv_bound(f.co)), sense=">=", equation=eq_kv,
                   tolerance=1e-12 * max(1.0, f.lkv),
                   details={**f.det, "lambda_min_Kv_plus_B": f.lkv, "lambda_max_Ki": lki_max,
                            "lambda_min_Kp": f.lkp})


def alpha_interval_check(f: _Frame) -> CheckResult:
    """``alpha_interval``: the interval (3.21) of Pérez Méndez 2022 is nonempty.

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`), a PID.

    Returns
    -------
    CheckResult
        ``pid.<controller>.alpha_interval``.
    """
    lo_p, hi_p = alpha_interval(f.gains, f.cp, f.B)
    lo_o, hi_o = alpha_interval(f.gains, f.co, f.B)
    eq_ai = ("λmin{M}λmin{Kv + B}/λ²max{M} > α > λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. "
             "(3.21): the interval is nonempty")
    return _decide(f.pre + "alpha_interval", _Side(hi_p, lo_p), _Side(hi_o, lo_o), sense=">=",
                   equation=eq_ai, tolerance=1e-12 * max(1e-300, abs(hi_p)),
                   details={**f.det, "alpha_low": lo_p, "alpha_high": hi_p,
                            "alpha_low_optimistic": lo_o, "alpha_high_optimistic": hi_o})


def alpha_choice_check(f: _Frame, alpha: float) -> CheckResult:
    """``alpha_choice``: α of (3.20) inside the interval (3.21) (Pérez Méndez 2022).

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`), a PID.
    alpha
        The α used (`choose_alpha`).

    Returns
    -------
    CheckResult
        ``pid.<controller>.alpha_choice``; measured min(ln(α/α_low), ln(α_high/α)).
    """
    lo_p, hi_p = alpha_interval(f.gains, f.cp, f.B)
    lo_o, hi_o = alpha_interval(f.gains, f.co, f.B)

    def logdist(lo: float, hi: float) -> float:
        if not (alpha > 0 and lo > 0 and hi > 0) or math.isinf(lo):
            return -math.inf
        return min(math.log(alpha / lo), math.log(hi / alpha))

    return _decide(f.pre + "alpha_choice", _Side(logdist(lo_p, hi_p), 0.0),
                   _Side(logdist(lo_o, hi_o), 0.0), sense=">=",
                   equation="α of (3.20) inside the interval (3.21) (measured: "
                            "min(ln(α/α_low), ln(α_high/α)))",
                   tolerance=1e-12,
                   details={**f.det, "alpha": alpha, "alpha_given": f.gains.lyapunov_alpha
                            is not None, "alpha_low": lo_p, "alpha_high": hi_p})


def bound_matrix_check(f: _Frame, alpha: float) -> CheckResult:
    """``bound_matrix``: the matrix of Pérez Méndez 2022, eq. (3.27) positive definite.

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`), a PID.
    alpha
        The α used (`choose_alpha`).

    Returns
    -------
    CheckResult
        ``pid.<controller>.bound_matrix``; measured its smallest eigenvalue.
    """
    from ctrlcheck.verify.lyapunov import pid_bound_matrix, recheck_tol

    assert f.gains.Ki is not None
    Kvp = f.gains.Kv + f.B
    Qp = pid_bound_matrix(Kvp, f.gains.Ki, alpha, f.cp["lambda_min_M"], f.cp["lambda_max_M"])
    Qo = pid_bound_matrix(Kvp, f.gains.Ki, alpha, f.co["lambda_min_M"], f.co["lambda_max_M"])
    pm_p, pm_o = float(np.linalg.eigvalsh(Qp)[0]), float(np.linalg.eigvalsh(Qo)[0])
    # the one check of (3.27): lyapunov.<c>.pid_bound is an alias (ctrlcheck.verify.aliases);
    # eigvalsh errs by a few ε‖Q‖, so the tolerance is relative to Q's largest entry
    return _decide(f.pre + "bound_matrix", _Side(pm_p, 0.0), _Side(pm_o, 0.0), sense=">=",
                   equation="[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, "
                            "λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)",
                   tolerance=recheck_tol(3) * float(np.abs(Qp).max()),
                   details={**f.det, "alpha": alpha, "Q": Qp, "Q_optimistic": Qo})


def region_radius_check(f: _Frame, alpha: float) -> CheckResult:
    """``region_radius``: η of Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict) positive.

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`), a PID.
    alpha
        The α used (`choose_alpha`), for η_α in the details.

    Returns
    -------
    CheckResult
        ``pid.<controller>.region_radius``.
    """
    assert f.gains.Ki is not None
    lki_max = lambda_max(f.gains.Ki)

    def eta_332(c: Mapping[str, float]) -> float:
        den = f.lkp - c["k_g"]
        if den <= 0:
            return -math.inf
        num = f.lkv * den / lki_max - c["lambda_max_M"]
        if c["k_C1"] == 0:
            return math.inf if num > 0 else (0.0 if num == 0 else -math.inf)
        return num / c["k_C1"]

    e_p, e_o = eta_332(f.cp), eta_332(f.co)
    return _decide(f.pre + "region_radius", _Side(e_p, 0.0), _Side(e_o, 0.0), sense=">=",
                   equation="η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 > 0, "
                            "Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ <= 0 "
                            "for ‖q̃‖ < η_α, "
                            "η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)",
                   tolerance=0.0,
                   details={**f.det, "eta": e_p, "eta_optimistic": e_o,
                            "eta_alpha_at_3_21_alpha": eta(f.gains, f.cp, f.B, alpha),
                            "note": "the region is ‖q̃‖ < η_α for every q̇ and w; (3.33)-"
                                    "(3.36) bound ‖q̇‖ by mistake"})


_EQ_TASK = ("V(x0) < ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] <= "
            "min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) < α < λmin{Kv + B}/λmax{M}: the "
            "sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)")


def task_in_region_check(f: _Frame) -> CheckResult:
    """``task_in_region``: the step starts in a level set of V inside the region (§3.4.3).

    Parameters
    ----------
    f
        The controller's frame (`linear_conditions`), a PID.

    Returns
    -------
    CheckResult
        ``pid.<controller>.task_in_region``: PASS when V(x0) < c* with the
        guaranteed constants, else INCONCLUSIVE with the reason.
    """
    pre, det, task, cp, co = f.pre, f.det, f.task, f.cp, f.co
    if task is None:
        return CheckResult.inconclusive(pre + "task_in_region", reason="the spec has no "
                                        "set-point task (or its target varies with t)",
                                        equation=_EQ_TASK)
    a_ls = level_set_alpha(f.plant, f.gains, cp, f.B, task, cp["k_g"])
    lo_r, hi_r = alpha_region(f.gains, cp, f.B)
    if a_ls is None or not (lo_r < a_ls < hi_r):
        a_o = level_set_alpha(f.plant, f.gains, co, f.B, task, co["k_g"])
        why = ("no α makes V̇ <= 0 on a ball around q_d with the guaranteed constants "
               f"(need {lo_r:.6g} < α < {hi_r:.6g})")
        if a_ls is not None:
            why = (f"the given lyapunov_alpha = {a_ls:g} is outside ({lo_r:.6g}, {hi_r:.6g}), "
                   "where V̇ <= 0 is proved on a ball")
        if a_o is not None and a_ls is None:
            why += "; with the best values found by search there is one (refine the bounds)"
        return CheckResult.inconclusive(pre + "task_in_region", reason=why, equation=_EQ_TASK,
                                        details={**det, "alpha_low": lo_r, "alpha_high": hi_r})
    lo_p, hi_p = alpha_interval(f.gains, cp, f.B)
    v0, cs_p, eta_a = level_margin(f.plant, f.gains, cp, f.B, task, a_ls, cp["k_g"])
    _, cs_o, _ = level_margin(f.plant, f.gains, co, f.B, task, a_ls, co["k_g"])
    d = {**det, "alpha": a_ls, "alpha_in_3_21": bool(lo_p < a_ls < hi_p),
         "alpha_low": lo_r, "alpha_high": hi_r, "eta_alpha": eta_a, "V(x0)": v0,
         "c_star": cs_p, "c_star_optimistic": cs_o,
         "norm_q_tilde_0": float(np.linalg.norm(task.q_d - task.q0))}
    tol = 1e-12 * max(1.0, abs(v0))
    if v0 < cs_p - tol:
        return CheckResult.from_bound(pre + "task_in_region", measured=v0, bound=cs_p,
                                      sense="<=", equation=_EQ_TASK, tolerance=tol, details=d)
    why = ("the step starts outside the largest level set of V certified inside the "
           "region ‖q̃‖ < η_α; the proof says nothing about this step")
    if v0 < cs_o:
        why = ("the step is inside the level set only with the best values found by "
               "search, not with the guaranteed bounds (refine with a smaller --gap)")
    return CheckResult.inconclusive(pre + "task_in_region", reason=why, equation=_EQ_TASK,
                                    measured=v0, bound=cs_p, sense="<=", details=d)


def common_checks(plant: Plant, gains: Gains, task: StepTask | None, pre: str
                  ) -> list[CheckResult]:
    """Return the checks of every kind: torque at t = 0, friction model, linearization at q_d.

    Parameters
    ----------
    plant
        The plant.
    gains
        The controller's gains.
    task
        The step, or None.
    pre
        The id prefix ``pid.<controller>.``.

    Returns
    -------
    list of CheckResult
        ``initial_torque`` (with a task and effort limits), ``friction_model``,
        ``local_linearization``.
    """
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
    q_d = task.q_d if task is not None else home_configuration(plant)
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


def home_configuration(plant: Plant) -> Array:
    """Return the spec's home configuration, or zeros (serial_dh specs have no ``home:``).

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    numpy.ndarray
        The first n entries of ``home``, or zeros.
    """
    h = plant.home()
    return h[: plant.n] if h.size >= plant.n else np.zeros(plant.n)




__all__ = ["alpha_choice_check", "alpha_interval_check", "bound_matrix_check", "common_checks",
           "home_configuration", "hyperbolic_conditions", "kp_condition_check",
           "kv_condition_check", "linear_conditions", "pd_kv_condition_check",
           "pd_region_radius_check", "pd_task_check", "region_radius_check",
           "task_in_region_check"]
