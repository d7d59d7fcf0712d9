"""The ``simulate`` check family: the spec's task run with each of its controllers.

Check ids (``<c>`` the controller, ``<q>`` a coordinate, ``<u>`` an input)::

    simulate.<c>.completed                 fraction of the duration simulated   >= 1
    simulate.<c>.integration_error         step-halving estimate (rad or m)     <= tol
    simulate.<c>.l2_deg / .l2_rad          Pérez Méndez 2022, eq. (4.2)                   <= ‖q̃(0)‖
    simulate.<c>.settling_time.<q>         2 % settling time (s)                <= T
    simulate.<c>.overshoot.<q>             percent of the step                  <= 50
    simulate.<c>.steady_state_error.<q>    |q̃(T)| (rad or m)                    <= 2 % of the step
    simulate.<c>.peak_effort.<u>           max |u| applied                      <= limit
    simulate.<c>.peak_command.<u>          max |u_cmd| before saturation        <= limit
    simulate.<c>.time_in_saturation.<u>    seconds with |u_cmd| > limit         <= T
    simulate.<c>.peak_velocity.<q>         max |q̇| (where a velocity limit is declared) <= limit
    simulate.<c>.peak_tilt                 (underactuated) max tilt, degrees    <= 90
    simulate.<c>.constraint_residual       (constrained) max |γ(ρ)|            <= 1e-9

The default bounds say "the loop does what a step response should" (it settles
in the run, without wild overshoot, to within its settling band); a spec
tightens or loosens any of them with ``verify: {simulate.pid.settling_time.q1:
{max: 2.0}}``. Never-settled coordinates report T + h, so the check fails with a
finite margin. Coordinates without a step (q̃(0) = 0) get no settling, overshoot
or steady-state checks. Simulation options come from the ``options:`` of the
family's ``verify:`` entries (see `OPTIONS`).
"""

from __future__ import annotations

import math
from typing import Any

from ctrlcheck.errors import ModelError, SimulationError, SpecError
from ctrlcheck.model import LinearModel, Plant
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import PD, PID, PIDTanh, StateFeedback
from ctrlcheck.verify.registry import CheckContext, register
from ctrlcheck.verify.result import CheckResult

#: options a ``verify:`` entry of this family may set, with their types
OPTIONS: dict[str, type | tuple[type, ...]] = {
    "duration": (int, float), "sample_time": (int, float), "friction": str, "velocity": str,
    "cutoff_hz": (int, float), "encoder_counts": (int, float, list), "delay": bool,
    "tol": (int, float), "substeps": int,
}
OVERSHOOT_MAX = 50.0
RESIDUAL_MAX = 1e-9
TILT_MAX_DEG = 90.0


def runnable_controllers(spec: Spec) -> list[str]:
    """List the spec's controllers that can be simulated.

    Parameters
    ----------
    spec
        The spec.

    Returns
    -------
    list[str]
        Names of its PD/PID/hyperbolic-PID laws and of its state feedbacks that have a
        gain ``K`` or a ``design:``, in spec order.
    """
    out = []
    for name, c in spec.model.controllers.items():
        if isinstance(c, PD | PID | PIDTanh):
            out.append(name)
        elif isinstance(c, StateFeedback) and (c.K is not None or c.design is not None):
            out.append(name)
    return out


def _applies(spec: Spec) -> bool:
    return (spec.model.task is not None and spec.model.plant.kind != "linear"
            and bool(runnable_controllers(spec)))


def _options(ctx: CheckContext, name: str) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for e in ctx.entries:
        if e.get("controller") not in (None, name):
            continue
        key = e.get("key", "")
        parts = key.split(".")
        if len(parts) > 1 and parts[1] not in ("*", name) and "*" not in parts[1]:
            continue
        for k, v in (e.get("options") or {}).items():
            if k not in OPTIONS:
                raise ctx.spec.error(("verify", key, "options", k),
                                     f"unknown option {k!r} for the simulate checks; known: "
                                     f"{sorted(OPTIONS)}")
            if not isinstance(v, OPTIONS[k]) or isinstance(v, bool) != (OPTIONS[k] is bool):
                raise ctx.spec.error(("verify", key, "options", k),
                                     f"option {k!r} has the wrong type ({type(v).__name__})")
            out[k] = v
    return out


def run_task(ctx: CheckContext, name: str, options: dict[str, Any]) -> Any:
    """Simulate controller ``name`` on the spec's task (memoized in ``ctx``).

    Parameters
    ----------
    ctx
        The check context (spec, model, memo).
    name
        A runnable controller of the spec.
    options
        The family's simulation options (`OPTIONS`).

    Returns
    -------
    Trajectory
        The run (`ctrlcheck.simulate.Trajectory`).

    Raises
    ------
    SimulationError
        An unknown velocity mode.
    """
    from ctrlcheck.simulate.core import simulate
    from ctrlcheck.simulate.trajectory import Measurement

    meas = Measurement(
        encoder_counts=(tuple(options["encoder_counts"]) if isinstance(
            options.get("encoder_counts"), list) else (options["encoder_counts"],)
            if "encoder_counts" in options else None),
        velocity=options.get("velocity", "true"), cutoff_hz=float(options.get("cutoff_hz", 50)),
        delay=bool(options.get("delay", False)))
    if meas.velocity not in ("true", "difference", "filtered"):
        raise SimulationError(f"option velocity must be true, difference or filtered; found "
                         f"{meas.velocity!r}")
    key = ("simulate", name, tuple(sorted((k, repr(v)) for k, v in options.items())))
    model = ctx.model
    assert isinstance(model, Plant | LinearModel)
    return ctx.memo(key, lambda: simulate(
        model, ctx.spec, name, duration=options.get("duration"),
        sample_time=options.get("sample_time"), friction=options.get("friction", "full"),
        measurement=meas, tol=float(options.get("tol", 1e-6)),
        substeps=options.get("substeps")))


def results_for(traj: Any, name: str) -> list[CheckResult]:
    """Compute the CheckResults of one trajectory (ids and bounds in the module docstring).

    Parameters
    ----------
    traj
        The trajectory (`ctrlcheck.simulate.Trajectory`).
    name
        The controller's name (the ``<c>`` of the check ids).

    Returns
    -------
    list of CheckResult
        In the order of the module docstring.
    """
    m = traj.metrics
    base = f"simulate.{name}"
    # the task's length, not the rows kept: a run that stopped early has fewer rows
    planned = traj.planned_samples if traj.planned_samples >= 0 else traj.q_ref.shape[0] - 1
    done = (traj.t[-1] / (traj.sample_time * planned)) if planned else 1.0
    integ = {"method": traj.method, "substeps": traj.substeps, "status": traj.status.value,
             "simulate_s": traj.simulate_s, "law": traj.law}
    out = [CheckResult.from_bound(
        f"{base}.completed", measured=float(done), bound=1.0, sense=">=",
        equation="the closed loop ran to the end of the task without diverging or reaching a "
                 "singular configuration", details={**integ, "notes": list(traj.notes)})]
    err = traj.error_estimate
    if math.isfinite(err):
        out.append(CheckResult.from_bound(
            f"{base}.integration_error", measured=err, bound=traj.tolerance, sense="<=",
            equation="max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)",
            details=integ))
    else:
        out.append(CheckResult.inconclusive(
            f"{base}.integration_error", reason="the runs with k and 2k substeps ended "
            "differently (one diverged or stopped)", equation="RK4 step halving",
            details=integ))
    e0 = traj.q_ref[0] - traj.q[0]
    norm0 = math.sqrt(float((e0 ** 2).sum()))
    if m.l2_deg is not None:
        out.append(CheckResult.from_bound(
            f"{base}.l2_deg", measured=m.l2_deg, bound=math.degrees(norm0), sense="<=",
            equation="L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), "
                     "in degrees",
            details={"l2_rad": m.l2_rad, "T": m.duration}))
    else:
        out.append(CheckResult.from_bound(
            f"{base}.l2_rad", measured=m.l2_rad, bound=norm0, sense="<=",
            equation="L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (SI units)",
            details={"T": m.duration}))
    out += _step_checks(traj, base, e0)
    out += _effort_checks(traj, base)
    out += _limit_checks(traj, base)
    if traj.status.value == "inaccurate":
        out = _inaccurate(traj, base, out)
    return out


def _step_checks(traj: Any, base: str, e0: Any) -> list[CheckResult]:
    """Check settling time, overshoot and steady-state error of each stepped coordinate."""
    m = traj.metrics
    T = m.duration
    out: list[CheckResult] = []
    h = traj.sample_time
    for i, c in enumerate(traj.coordinates):
        step = float(e0[i])
        if step == 0.0:
            continue
        ts = m.settling_time[i]
        settled = math.isfinite(ts)
        out.append(CheckResult.from_bound(
            f"{base}.settling_time.{c}", measured=ts if settled else T + h, bound=T,
            sense="<=", tolerance=0.0,
            equation="2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, "
                     "Tabla 4.2)",
            details={"settled": settled, "step": step, "resolution_s": h}))
        out.append(CheckResult.from_bound(
            f"{base}.overshoot.{c}", measured=m.overshoot[i], bound=OVERSHOOT_MAX, sense="<=",
            equation="percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)",
            details={"step": step}))
        out.append(CheckResult.from_bound(
            f"{base}.steady_state_error.{c}", measured=abs(m.steady_state_error[i]),
            bound=0.02 * abs(step), sense="<=",
            equation="|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, "
                     "4.8)",
            details={"signed": m.steady_state_error[i], "step": step}))
    return out


def _effort_checks(traj: Any, base: str) -> list[CheckResult]:
    """Check peak effort, peak command and time in saturation of each limited input."""
    m = traj.metrics
    out: list[CheckResult] = []
    for j, u in enumerate(traj.inputs):
        lim = float(traj.limits[j]) if len(traj.limits) > j else math.nan
        if math.isfinite(lim):
            cmd = float(abs(traj.u_cmd[:-1, j]).max()) if len(traj.u_cmd) > 1 else 0.0
            out.append(CheckResult.from_bound(
                f"{base}.peak_effort.{u}", measured=m.peak_effort[j], bound=lim, sense="<=",
                equation="max |u| applied (after saturation)",
                details={"rms": m.rms_effort[j]}))
            out.append(CheckResult.from_bound(
                f"{base}.peak_command.{u}", measured=cmd, bound=lim, sense="<=",
                equation="max |u_cmd| the law asks before saturation (the actuator limit is "
                         "never reached when it passes)", details={}))
            out.append(CheckResult.from_bound(
                f"{base}.time_in_saturation.{u}", measured=m.time_in_saturation[j],
                bound=m.duration, sense="<=",
                equation="Σ h over the samples with |u_cmd| > u_max (informative unless the "
                         "spec sets a max)", details={"limit": lim}))
    return out


def _limit_checks(traj: Any, base: str) -> list[CheckResult]:
    """Check peak velocity, peak tilt and constraint residual where they apply."""
    m = traj.metrics
    out: list[CheckResult] = []
    vlim = getattr(traj, "velocity_limits", ())
    for i, c in enumerate(traj.coordinates):
        if i < len(vlim) and math.isfinite(float(vlim[i])):
            out.append(CheckResult.from_bound(
                f"{base}.peak_velocity.{c}", measured=float(abs(traj.qd[:, i]).max()),
                bound=float(vlim[i]), sense="<=",
                equation="max |q̇| over the samples within the joint's declared velocity "
                         "limit", details={}))
    if m.peak_tilt_deg is not None:
        out.append(CheckResult.from_bound(
            f"{base}.peak_tilt", measured=m.peak_tilt_deg, bound=TILT_MAX_DEG, sense="<=",
            equation="max over t of the unactuated coordinates' |q̃| in degrees (the pendulum "
                     "stayed up while below 90°)",
            details={"final_tilt_deg": m.final_tilt_deg, "stayed_up": m.stayed_up}))
    if traj.constraint_residual > 0.0:
        out.append(CheckResult.from_bound(
            f"{base}.constraint_residual", measured=traj.constraint_residual,
            bound=RESIDUAL_MAX, sense="<=",
            equation="max |γ(ρ)| left by Newton on the loop-closure constraints (Alvarado, "
                     "Campa & Ollervides "
                     "eq. (4)) over the run", details={}))
    return out


def _inaccurate(traj: Any, base: str, out: list[CheckResult]) -> list[CheckResult]:
    """Make every check of an inaccurate trajectory inconclusive except its integration error."""
    # nothing measured on a trajectory outside its own error tolerance may pass (or
    # fail) on it; only the integration-error check itself keeps its verdict (FAIL)
    reason = (f"the simulated trajectory is not accurate to its tolerance (error estimate "
              f"{traj.error_estimate:.3g} > {traj.tolerance:g}); a value measured on it "
              "decides nothing")
    out = [r if r.check_id == f"{base}.integration_error" else CheckResult.inconclusive(
        r.check_id, reason=reason, equation=r.equation, measured=r.measured,
        bound=r.bound, sense=r.sense, details=dict(r.details)) for r in out]
    return out


@register("simulate", applies=_applies, default=True, order=80)
def simulate_family(ctx: CheckContext) -> list[CheckResult]:
    """Closed-loop simulation of the spec's task with each of its controllers."""
    out: list[CheckResult] = []
    for name in runnable_controllers(ctx.spec):
        try:
            traj = run_task(ctx, name, _options(ctx, name))
        except SpecError as exc:
            if any(i.path[:1] == ("verify",) for i in exc.issues):
                raise
            out.append(CheckResult.inconclusive(
                f"simulate.{name}.error", reason=str(exc),
                equation="the controller could not be simulated on this plant"))
            continue
        except ModelError as exc:
            out.append(CheckResult.inconclusive(
                f"simulate.{name}.error", reason=str(exc),
                equation="the task could not be started (initial configuration)"))
            continue
        out += results_for(traj, name)
        ctx.artifacts.setdefault("simulate", []).append(_artifact(traj))
    return out


def _artifact(traj: Any) -> dict[str, Any]:
    """Collect what a report plots: q̃(t), q̇(t) and u(t), at most ~1000 samples."""
    step = max(1, len(traj.t) // 1000)
    m = traj.metrics

    def f(x: Any) -> str:
        return "—" if x is None or (isinstance(x, float) and not math.isfinite(x)) \
            else f"{x:.4g}"

    return {
        "trajectory": traj,  # the report plots q with its target and u with its limits
        "title": f"{traj.controller}: {traj.law} ({traj.method})",
        "t": traj.t[::step],
        "signals": {"q̃ (rad)": (traj.q_ref - traj.q)[::step], "q̇ (rad/s)": traj.qd[::step],
                    "u": traj.u[::step]},
        "labels": list(traj.coordinates),
        "metrics": {"L2 (deg), Pérez Méndez 2022, eq. (4.2)": f(m.l2_deg), "L2 (rad)": f(m.l2_rad),
                    "settling time (s)": ", ".join(f(v) for v in m.settling_time),
                    "overshoot (%)": ", ".join(f(v) for v in m.overshoot),
                    "peak effort": ", ".join(f(v) for v in m.peak_effort),
                    "simulate_s": f(traj.simulate_s)},
    }
