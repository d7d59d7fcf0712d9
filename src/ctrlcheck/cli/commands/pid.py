"""``ctrlcheck bounds`` (certified model constants) and ``ctrlcheck tune --method pid``."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer
from numpy.typing import NDArray
from rich.progress import BarColumn, Progress, TextColumn
from rich.table import Table

from ctrlcheck.cli import console
from ctrlcheck.cli.common import handles_errors
from ctrlcheck.cli.spec_edit import spec_diff, write_controller
from ctrlcheck.errors import SynthesisError, UsageError
from ctrlcheck.model import Plant, derive_plant
from ctrlcheck.spec import Spec, load_spec
from ctrlcheck.spec.schema import PD, PID, PIDTanh
from ctrlcheck.synthesize.pid import (
    PIDDesign,
    PIDProblem,
    evaluate_gains,
    table_4_2_gains,
    tune_pid,
)
from ctrlcheck.verify.bounds import CONSTANTS, certified_bounds, gravity_sup
from ctrlcheck.verify.pid_conditions import (
    Constants,
    Gains,
    StepTask,
    actuation_problem,
    check_pid,
    model_constants,
    step_task,
)
from ctrlcheck.verify.result import CheckResult, Verdict, worst

SpecArg = Annotated[Path, typer.Argument(help="A plant spec (YAML).", show_default=False)]


def _mechanical(spec: Spec) -> Plant:
    plant = derive_plant(spec)
    if not isinstance(plant, Plant):
        raise UsageError(f"{spec.path}: {spec.name} is a linear model; model constants and PID "
                         "conditions need a mechanical plant (serial_dh, urdf, lagrangian, "
                         "matrices)")
    return plant


def _num(x: float) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    if isinstance(x, float) and math.isinf(x):
        return "∞" if x > 0 else "−∞"
    return f"{x:.8g}"


def _list(a: np.ndarray) -> str:
    return "[" + ", ".join(f"{float(v):.6g}" for v in a) + "]"


def _round6(a: np.ndarray) -> NDArray[np.float64]:
    return np.array([float(f"{v:.6g}") for v in a])


def _rounded(a: np.ndarray | None) -> NDArray[np.float64] | None:
    return None if a is None else _round6(a)


def run_bounds(spec_path: Path, *, gap: float, as_json: bool) -> None:
    """Body of ``ctrlcheck bounds``."""
    if not gap > 0:
        raise UsageError(f"--gap must be > 0; found {gap}")
    spec = load_spec(spec_path)
    plant = _mechanical(spec)
    columns = (TextColumn("{task.description:<16}"), BarColumn(),
               TextColumn("{task.fields[interval]}"))
    # a live bar only on a terminal: piped stderr stays clean (no carriage-return frames)
    with Progress(*columns, console=console.err, transient=True,
                  disable=not console.err.is_terminal) as prog:
        tasks: dict[str, Any] = {}

        def progress(name: str, lo: float, hi: float, frac: float) -> None:
            if name not in tasks:
                tasks[name] = prog.add_task(name, total=1.0, interval="")
            prog.update(tasks[name], completed=frac,
                        interval=f"[{_num(lo)}, {_num(hi)}]")

        b = certified_bounds(plant, gap=gap, progress=progress)
    if as_json:
        data: dict[str, Any] = b.to_dict()
        data["spec"] = spec.name
        data["gap"] = gap
        data["details"] = {k: v.details() for k, v in b.constants.items()}
        data["domain"] = {k: (list(v) if isinstance(v, tuple) else v)
                          for k, v in b.domain.items()}
        console.print_json(data)
        return
    t = Table(title=f"{spec.name}: certified model constants (requested gap {gap:g})")
    for col in ("constant", "lower", "upper", "gap", "equation"):
        t.add_column(col, justify="right" if col in ("lower", "upper", "gap") else "left")
    for name, c in b.constants.items():
        t.add_row(name, _num(c.lower), _num(c.upper),
                  ("—" if not math.isfinite(c.gap) else f"{c.gap:.1e}")
                  + ("" if c.converged else " *"), c.equation)
    console.out.print(t)
    dom = ", ".join(f"{k} ∈ [{v[0]:.6g}, {v[1]:.6g}]" if isinstance(v, tuple) else f"{k}: {v}"
                    for k, v in b.domain.items())
    console.out.print(f"configuration space: {dom}")
    console.out.print("lower <= constant <= upper; for a supremum the lower value is attained "
                      "(search) and the upper one guaranteed, for λmin{M} the other way round.")
    notes = [c for c in b.constants.values() if not c.converged]
    for c in notes:
        why = c.unbounded or f"gap {c.gap:.1e} after {c.nodes} boxes (budget reached)"
        console.err.print(f"note: {c.name}: not converged: {why}")


def _pick_controller(spec: Spec, controller: str | None, write: bool) -> tuple[str, str, bool]:
    """(name, kind, gravity_compensation) of the controller to tune."""
    ctrls = spec.model.controllers
    if controller is not None:
        c = ctrls.get(controller)
        if c is None:
            if not write:
                raise UsageError(f"the spec has no controller {controller!r}; its controllers are "
                                 f"{sorted(ctrls)} (add --write to create it as a pid)")
            return controller, "pid", True
        if isinstance(c, PIDTanh):
            raise SynthesisError(
                f"controller {controller!r} is a hyperbolic PID: Pérez Méndez 2022, §3.5.2 "
                "proves no tuning "
                "condition for it (`ctrlcheck verify` shows why); tune a pd or pid controller")
        if not isinstance(c, PD | PID):
            raise UsageError(f"controller {controller!r} is a {c.kind}, not a pd or pid; use "
                             "--method lqr/dlqr/place for state feedback")
        return controller, c.kind, c.gravity_compensation
    for kind in ("pid", "pd"):
        for name, c in ctrls.items():
            if c.kind == kind:
                return name, kind, c.gravity_compensation
    return "pid", "pid", True


def _problem(plant: Plant, consts: Constants, task: StepTask, kind: str, gc: bool,
             g_max: np.ndarray) -> PIDProblem:
    c = consts.side("pessimistic", gravity_compensation=False)
    e = task.q_d - task.q0
    u0, ud = plant.potential(task.q0), plant.potential(task.q_d)
    bracket = (u0 - ud + e @ plant.g(task.q_d)) if math.isfinite(u0) and math.isfinite(ud) \
        else 0.5 * c["k_g"] * float(e @ e)
    lim = plant.input_limits
    return PIDProblem(
        kind="pd" if kind == "pd" else "pid", gravity_compensation=gc,
        lambda_min_M=c["lambda_min_M"], lambda_max_M=c["lambda_max_M"], k_C1=c["k_C1"],
        k_g=c["k_g"], b=np.diag(plant.viscous_matrix(task.q_d)).copy(), g_max=g_max,
        q0=task.q0, qd0=task.qd0, q_d=task.q_d, M0=plant.M(task.q0, with_actuators=True),
        g_qd=plant.g(task.q_d), u_bracket=float(bracket),
        tau_max=np.where(np.isfinite(lim), lim, np.inf))


def _searched_constants(plant: Plant, consts: Constants) -> Constants:
    """Design-only constants of a plant without certified bounds: the searched values.

    Raises `SynthesisError` when there are none (the certified ones are missing for
    another reason, e.g. an unbounded coordinate, and no search value exists).
    """
    if plant.chain is None:
        raise SynthesisError(f"the model constants are not available: {consts.reason}")
    b = certified_bounds(plant, names=["lambda_min_M", "lambda_max_M", "k_C1", "k_g"])
    v = {k: b[k].search for k in ("lambda_min_M", "lambda_max_M", "k_C1", "k_g")}
    if not all(math.isfinite(x) for x in v.values()) or not v["lambda_min_M"] > 0:
        raise SynthesisError(f"the model constants are not available: {consts.reason}")
    return Constants(lambda_min_M=(v["lambda_min_M"], v["lambda_min_M"]),
                     lambda_max_M=(v["lambda_max_M"], v["lambda_max_M"]),
                     k_C1=(v["k_C1"], v["k_C1"]), k_g=(v["k_g"], v["k_g"]))


def _design_json(d: PIDDesign, results: list[CheckResult]) -> dict[str, Any]:
    return {
        "Kp": d.kp.tolist(), "Kv": d.kv.tolist(),
        **({"Ki": d.ki.tolist()} if d.ki is not None else {}),
        "margins": d.margins, "smallest_margin": d.smallest_margin,
        "alpha": d.alpha, "torque_estimate": d.torque_estimate.tolist(),
        "torque_margins": d.torque_margins.tolist(),
        "results": [r.to_dict() for r in results],
    }


def _write_gains(spec: Spec, name: str, kind: str, d: PIDDesign, *,
                 dry_run: bool = False) -> str:
    """Store Kp, Kv (, Ki) in ``controllers.<name>``; only that entry's lines change."""
    fields: dict[str, Any] = {}
    if name not in spec.model.controllers:
        fields["kind"] = kind
    for key, vals in (("Kp", d.kp), ("Kv", d.kv), ("Ki", d.ki)):
        if vals is not None:
            fields[key] = [float(f"{v:.6g}") for v in vals]
    import ctrlcheck

    # provenance (issue 15): how the gains were made, in the same edit
    fields["design"] = {"method": "conditions", "rule": d.rule, "objective": None,
                        "constraints": "certified", "robust": None, "seed": None,
                        "ctrlcheck": ctrlcheck.__version__}
    return write_controller(spec, name, fields, dry_run=dry_run)


def run_tune_pid(spec_path: Path, *, controller: str | None, rule: str | None, write: bool,
                 as_json: bool, dry_run: bool = False) -> None:
    """``ctrlcheck tune SPEC --method pid``: tune diagonal PD/PID gains, show and re-check them.

    Exit code 1 when the tuned gains still fail a condition (re-checked by
    `ctrlcheck.verify.pid_conditions`), 0 otherwise.
    """
    spec = load_spec(spec_path)
    plant = _mechanical(spec)
    bad = actuation_problem(plant)
    if bad:
        raise UsageError(f"{spec.path}: {bad}")
    name, kind, gc = _pick_controller(spec, controller, write)
    task = step_task(spec, plant.coordinates)
    if task is None:
        raise UsageError(f"{spec.path}: tune --method pid needs a set-point `task:` (initial "
                         "coordinates and a constant target)")
    with console.err.status("certified model constants ..."):
        consts = model_constants(plant)
        design_consts = consts
        if not consts.available:
            design_consts = _searched_constants(plant, consts)
        gsup = gravity_sup(plant)
        gmax = np.array([b.upper if math.isfinite(b.upper) else b.lower for b in gsup])
    if design_consts is not consts:
        console.err.print(
            "warning: the model constants are searched, not certified (no symbolic model to "
            "bound); the gains are designed with the searched values and every condition "
            "that needs a certified constant is re-checked as inconclusive")
    prob = _problem(plant, design_consts, task, kind, gc, gmax)
    with console.err.status("tuning ..."):
        d = tune_pid(prob, rule=rule)
    design_prob = replace(prob, b=np.zeros(prob.n))  # the tuner's margins leave friction out
    d = evaluate_gains(design_prob, _round6(d.kp), _round6(d.kv), _rounded(d.ki),
                       rule=d.rule, coefficients=d.coefficients)

    def recheck(des: PIDDesign, cname: str) -> list[CheckResult]:
        g = Gains(cname, "pd" if kind == "pd" else "pid", np.diag(des.kp), np.diag(des.kv),
                  np.diag(des.ki) if des.ki is not None else None, None, None, gc)
        return check_pid(plant, g, consts, task=task)

    results = recheck(d, name)
    table: tuple[PIDDesign, list[CheckResult]] | None = None
    try:
        kp, kv, ki = table_4_2_gains(prob)
        td = evaluate_gains(design_prob, kp, kv, ki, rule="Tabla 4.2: kp = tau_max, kv = c_i kp, "
                            "ki = 0.02 kv")
        table = (td, recheck(td, "table_4_2"))
    except SynthesisError:
        table = None
    diff = None
    if write or dry_run:
        new_text = _write_gains(spec, name, kind, d, dry_run=dry_run)
        diff = spec_diff(spec, new_text) if dry_run else None
    if as_json:
        data: dict[str, Any] = {
            "spec": spec.name, "controller": {"name": name, "kind": kind,
                                              "gravity_compensation": gc},
            "rule": d.rule, "coefficients": d.coefficients, **_design_json(d, results),
            "effort_limits": [v if math.isfinite(v) else None for v in prob.tau_max],
            "headroom": prob.headroom,
            "constants": {"lambda_min_M": prob.lambda_min_M, "lambda_max_M": prob.lambda_max_M,
                          "k_C1": prob.k_C1, "k_g": prob.k_g, "g_max": gmax.tolist()},
        }
        if table is not None:
            data["table_4_2"] = _design_json(*table)
        if diff is not None:
            data["diff"] = diff
        elif write:
            data["written"] = {"spec": str(spec.path), "controller": name}
        console.print_json(data)
    else:
        _print_design(spec, plant, name, kind, gc, prob, d, results, table,
                      write and diff is None)
        if diff is not None:
            print(diff or f"(no change to {spec.path})\n", end="")
    if worst(results) is Verdict.FAIL:
        raise typer.Exit(code=1)


def _print_design(spec: Spec, plant: Plant, name: str, kind: str, gc: bool, prob: PIDProblem,
                  d: PIDDesign, results: list[CheckResult],
                  table: tuple[PIDDesign, list[CheckResult]] | None, write: bool) -> None:
    o = console.out
    o.print(f"{spec.name}: {kind} gains for controllers.{name} "
            f"({'with' if gc else 'without'} gravity compensation), rule {d.rule!r}"
            + (f", {', '.join(f'{k} = {v:.4g}' for k, v in d.coefficients.items())}"
               if d.coefficients else ""))
    t = Table(title="gains (diagonal) and the peak-torque estimate |kp q̃(0)| + kv |q̇(0)| + "
                    "max|g|")
    for col in ("joint", "kp", "kv", *(["ki"] if d.ki is not None else []), "torque est.",
                "limit"):
        t.add_column(col, justify="right")
    for i, c in enumerate(plant.coordinates):
        row = [c, f"{d.kp[i]:.6g}", f"{d.kv[i]:.6g}"]
        if d.ki is not None:
            row.append(f"{d.ki[i]:.6g}")
        row += [f"{d.torque_estimate[i]:.4g}", _num(float(prob.tau_max[i]))]
        t.add_row(*row)
    o.print(t)
    o.print("design margins (1 − required/available, viscous friction left out): "
            + ", ".join(f"{k} {v:.4g}" for k, v in d.margins.items())
            + (f"; α = {d.alpha:.4g}" if d.alpha is not None else ""))
    o.print(console.results_table(results, title=f"conditions of the tuned gains "
                                                 f"(re-checked, controllers.{name})"))
    if table is not None:
        td, tr = table
        o.print("Tabla 4.2 rule (kp_i = τ_max,i, kv_i = c_i kp_i, ki_i = 0.02 kv_i): "
                f"Kp {_list(td.kp)}, Kv {_list(td.kv)}"
                + (f", Ki {_list(td.ki)}" if td.ki is not None else "")
                + "; margins " + ", ".join(f"{k} {v:.4g}" for k, v in td.margins.items()))
        it = [r for r in tr if r.check_id.endswith("initial_torque")]
        if it:
            r0 = it[0]
            o.print(f"  torque at t = 0: {np.round(r0.details['tau_0'], 4).tolist()} N m"
                    f" ({'exceeds' if r0.verdict is Verdict.FAIL else 'within'} the limits)")
        failed = [r.check_id.split(".")[-1] for r in tr if r.verdict is Verdict.FAIL]
        o.print("  conditions failed: " + (", ".join(failed) if failed else "none"))
    if write:
        o.print(f"wrote controllers.{name} to {spec.path}")


def register(app: typer.Typer) -> None:
    """Add ``ctrlcheck bounds``."""

    @app.command("bounds")
    @handles_errors
    def bounds_command(
        spec_path: SpecArg,
        gap: Annotated[float, typer.Option("--gap", help="Relative gap between the search value "
                                           "and the guaranteed bound.")] = 1e-3,
        as_json: Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")] = False,
    ) -> None:
        """Certified model constants of Pérez Méndez 2022, §2.6 (λmin/λmax of M, k_C1, k_g, k', ...)."""  # noqa: E501 (the --help text)
        run_bounds(spec_path, gap=gap, as_json=as_json)


__all__ = ["CONSTANTS", "register", "run_bounds", "run_tune_pid"]
