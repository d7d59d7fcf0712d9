"""``ctrlcheck linearize``, ``ctrlcheck tune`` and ``ctrlcheck audit``."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer
from rich.table import Table

import ctrlcheck
from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write, handles_errors, matrix_list
from ctrlcheck.cli.spec_edit import spec_diff, write_controller
from ctrlcheck.cli.tune_verify import (
    failing,
    now_passing,
    peak_commands,
    print_failures,
    print_simulation,
    simulate_design,
    verify_candidate,
)
from ctrlcheck.errors import UsageError
from ctrlcheck.linearize import StateSpace, controller_gain, decouple, linearize
from ctrlcheck.model import derive_plant
from ctrlcheck.pipeline import apply_expectations, exit_code_of
from ctrlcheck.spec import Spec, load_spec
from ctrlcheck.spec.schema import StateFeedback
from ctrlcheck.synthesize import design_dlqr, design_lqr, place_poles
from ctrlcheck.synthesize.state_feedback import StateFeedbackDesign
from ctrlcheck.verify.audit import audit_linear, printed_entries
from ctrlcheck.verify.closed_loop import check_closed_loop, damping, loop_margins
from ctrlcheck.verify.controllability import check_controllability

SpecArg = Annotated[Path, typer.Argument(help="A plant spec (YAML).", show_default=False)]
PointOpt = Annotated[str, typer.Option("--point", help="Operating point name.")]
CoordOpt = Annotated[str, typer.Option(
    "--coordinates", help="auto: the spec's outputs when they form a change of coordinates "
    "(Alvarado, Campa & Ollervides, eq. (14)), else q; or force 'q' / 'outputs'.")]


def linear_model(spec: Spec, point: str, coordinates: str) -> StateSpace:
    """Linearize a spec and pick the state coordinates."""
    if coordinates not in {"auto", "q", "outputs"}:
        raise UsageError(f"--coordinates must be auto, q or outputs; found {coordinates!r}")
    ss = linearize(derive_plant(spec), spec, point=point)
    if coordinates == "outputs" or (coordinates == "auto" and ss.T is not None):
        ss = ss.in_output_coordinates()
    return ss


def mat_file(ss: StateSpace) -> bytes:
    """Return the linearization as MATLAB v5 .mat bytes: A, B, C, D and the signal names (cells)."""
    import io

    import scipy.io

    def cell(names: tuple[str, ...]) -> np.ndarray:
        out = np.empty((len(names), 1), dtype=object)
        for i, s in enumerate(names):
            out[i, 0] = s
        return out

    C, D, outs = ss.output_equation()
    buf = io.BytesIO()
    scipy.io.savemat(buf, {"A": ss.A, "B": ss.B, "C": C, "D": D, "StateName": cell(ss.states),
                           "InputName": cell(ss.inputs), "OutputName": cell(outs),
                           "x0": ss.x0.reshape(-1, 1), "u0": ss.u0.reshape(-1, 1)},
                     do_compression=False, oned_as="column")
    # the 116-byte text header holds a creation date: fix it so the same model gives the
    # same bytes
    return b"MATLAB 5.0 MAT-file, written by ctrlcheck".ljust(116) + buf.getvalue()[116:]


def pairs(z: Any) -> list[list[float]]:
    """Complex numbers as [re, im] pairs (JSON)."""
    return [[float(np.real(v)), float(np.imag(v))] for v in np.ravel(z)]


def _weights_arg(text: str | None, option: str) -> Any:
    if text is None:
        return None
    t = text.strip()
    m = re.fullmatch(r"diag\((.*)\)", t)
    try:
        if m:
            return np.diag([float(v) for v in m.group(1).split(",")])
        if t.startswith("["):
            return np.array(json.loads(t), dtype=float)
        return float(t)
    except (ValueError, json.JSONDecodeError):
        raise UsageError(f"{option}: expected a number, 'diag(a,b,...)' or a JSON matrix; "
                         f"found {text!r}") from None


def _poles_arg(text: str) -> list[complex]:
    try:
        return [complex(p.strip().replace(" ", "")) for p in text.split(",") if p.strip()]
    except ValueError:
        raise UsageError(f"--poles: expected comma-separated numbers such as "
                         f"'-2,-3,-4+1j,-4-1j'; found {text!r}") from None


def _spec_weights(spec: Spec, path: tuple[str | int, ...], value: Any) -> Any:
    if value is None:
        return None
    if isinstance(value, list):
        if value and isinstance(value[0], list):
            return spec.matrix(path, value)
        return np.diag([spec.value(path + (i,), v) for i, v in enumerate(value)])
    return spec.value(path, value)


def _matrix(title: str, rows: tuple[str, ...], cols: tuple[str, ...], a: np.ndarray) -> Table:
    t = Table(title=title)
    t.add_column("")
    for c in cols:
        t.add_column(c, justify="right")
    for r, row in zip(rows, a, strict=True):
        t.add_row(r, *(console.fmt(float(v), 5) if abs(v) > 1e-13 * max(1, abs(a).max())
                       else "0" for v in row))
    return t


def _design_summary(d: StateFeedbackDesign, ss: StateSpace) -> dict[str, Any]:
    return {
        "controller": {"kind": "state_feedback", "K": matrix_list(d.K),
                       "states": list(d.states),
                       **({"sample_time": d.sample_time} if d.sample_time else {})},
        "closed_loop_eigenvalues": pairs(d.closed_loop_eigenvalues),
        "damping": [{"eigenvalue": [z.real, z.imag], "wn": wn, "zeta": zeta}
                    for z, wn, zeta in damping(d.closed_loop_eigenvalues)],
        "margins": loop_margins(ss, d.K),
        "method": d.method,
        "point": ss.point,
        "blocks": [{"states": list(b.states), "inputs": list(b.inputs)} for b in d.blocks],
        "details": {k: (matrix_list(v) if isinstance(v, np.ndarray) and v.dtype != complex
                        else pairs(v) if isinstance(v, np.ndarray) else v)
                    for k, v in d.details.items()},
    }


def _write_controller(spec: Spec, name: str, summary: dict[str, Any],
                      provenance: dict[str, Any] | None = None, *,
                      dry_run: bool = False, text_only: bool = False) -> str | None:
    """Store the gains (and how they were made, in ``design:``) in the spec's ``controllers:``.

    Only that entry's lines change. With ``dry_run`` the unified diff is returned instead
    (with ``text_only`` too, the new spec text).
    """
    c = summary["controller"]
    fields: dict[str, Any] = {"kind": "state_feedback",
                              "K": [[float(f"{v:.6g}") for v in row] for row in c["K"]],
                              "states": list(c["states"])}
    if "sample_time" in c:
        fields["sample_time"] = c["sample_time"]
    if summary.get("point") not in (None, "home"):
        fields["point"] = summary["point"]
    if provenance:
        fields["design"] = provenance
    text = write_controller(spec, name, fields, dry_run=dry_run or text_only)
    return text if text_only else spec_diff(spec, text) if dry_run else None


def _provenance_weights(text: str | None, value: Any) -> Any:
    """Return a weight as `design:` records it: the diagonal when diagonal, else the matrix."""
    if value is None:
        return None

    def num(v: float) -> float | int:
        r = float(f"{float(v):.6g}")
        return int(r) if r.is_integer() and abs(r) < 1e15 else r

    a = np.asarray(value, float)
    if a.ndim == 0:
        return num(float(a))
    if np.allclose(a, np.diag(np.diag(a))):
        return [num(v) for v in np.diag(a)]
    return [[num(v) for v in row] for row in a]


JsonOpt = Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")]
MatOpt = Annotated[Path | None, typer.Option(
    "--mat", help="Also write A, B, C, D, StateName, InputName, OutputName to this "
    "MATLAB .mat file (load with `load` or scipy.io.loadmat).")]
MethodOpt = Annotated[str | None, typer.Option(
    "--method", help="lqr, dlqr, place or pid (default: the controller's "
    "`design: method`, else lqr).")]
QOpt = Annotated[str | None, typer.Option("--Q", help="State weight: 'diag(10,100,1,1)', "
                                          "a number, or a JSON matrix.")]
ROpt = Annotated[str | None, typer.Option("--R", help="Input weight.")]
PolesOpt = Annotated[str | None, typer.Option("--poles", help="For place: "
                                              "'-2,-3,-4+1j,-4-1j'.")]
SampleTimeOpt = Annotated[float | None, typer.Option(
    "--sample-time", help="For dlqr (default: the controller's sample_time).")]
ControllerOpt = Annotated[str | None, typer.Option(
    "--controller", help="Controller name to read `design:` from and to --write "
    "(default: the method's name).")]
NoBlocksOpt = Annotated[bool, typer.Option("--no-blocks", help="Design on the whole "
                                           "system even when it decouples.")]
RuleOpt = Annotated[str | None, typer.Option(
    "--rule", help="For pid: a gain rule such as 'kv=0.4*kp, ki=0.02*kv'.")]
WriteOpt = Annotated[bool, typer.Option("--write", help="Store the gains in the spec's "
                                        "controllers: section (comments kept).")]
ObjectiveOpt = Annotated[str | None, typer.Option(
    "--objective", help="For pd/pid/pid_tanh: weighted sum of l2, settling, overshoot, "
    "sse, effort, itae measured on the nonlinear simulation of the task (default "
    "'settling+0.1*effort'); 'margins' maximizes the conditions' margins "
    "instead (pd/pid).")]
ConstraintsOpt = Annotated[str, typer.Option(
    "--constraints", help="certified: every certified condition that applies; "
    "local: closed-loop linearization Hurwitz only.")]
RobustOpt = Annotated[bool, typer.Option("--robust", help="Worst case over the vertices "
                                         "of the parameters' range: box.")]
SeedOpt = Annotated[int, typer.Option("--seed", help="Seed of the optimizer.")]
MaxiterOpt = Annotated[int, typer.Option("--maxiter", help="Generations of the "
                                         "differential evolution.")]
PopsizeOpt = Annotated[int, typer.Option("--popsize", help="Population per gain "
                                         "(scipy's popsize).")]
ParetoOpt = Annotated[int | None, typer.Option(
    "--pareto", help="Also sample N points of the settling-time / peak-effort front "
    "and write an SVG plot.")]
PlotOpt = Annotated[Path | None, typer.Option(
    "--plot", help="Where --pareto writes its SVG, with its .md/.html report page "
    "(default reports/<spec>-<controller>-pareto.svg).")]
DampingOpt = Annotated[float | None, typer.Option(
    "--damping", help="For place: damping ratio of the closed-loop poles.")]
BandwidthOpt = Annotated[float | None, typer.Option(
    "--bandwidth", help="For place: closed-loop bandwidth (rad/s).")]
DryRunOpt = Annotated[bool, typer.Option("--dry-run", help="Print the unified diff "
                                         "--write would make; write nothing.")]
AgainstOpt = Annotated[Path, typer.Option("--against", help="A `linear` spec of the "
                                          "printed model to compare with.")]
ForceOpt = Annotated[bool, typer.Option("--force", help="--write even when a check verify "
                                        "will run on the written spec fails.")]
RtolOpt = Annotated[float, typer.Option(help="Relative tolerance per entry.")]


@dataclass(frozen=True)
class TuneOptions:
    """The options of ``ctrlcheck tune`` (see its ``--help``; names as in the command)."""

    method: str | None = None
    point: str = "home"
    coordinates: str = "auto"
    Q: str | None = None
    R: str | None = None
    poles: str | None = None
    sample_time: float | None = None
    controller: str | None = None
    no_blocks: bool = False
    rule: str | None = None
    write: bool = False
    as_json: bool = False
    objective: str | None = None
    constraints: str = "certified"
    robust: bool = False
    seed: int = 0
    maxiter: int = 60
    popsize: int = 10
    pareto: int | None = None
    plot: Path | None = None
    zeta: float | None = None
    bandwidth: float | None = None
    dry_run: bool = False
    force: bool = False


def register(app: typer.Typer) -> None:
    """Add the commands of this module to ``app``.

    Parameters
    ----------
    app
        The root typer application.
    """
    _register_linearize(app)
    _register_tune(app)
    _register_audit(app)


def _register_linearize(app: typer.Typer) -> None:
    @app.command("linearize")
    @handles_errors
    def linearize_command(
        spec_path: SpecArg,
        point: PointOpt = "home",
        coordinates: CoordOpt = "auto",
        as_json: JsonOpt = False,
        mat: MatOpt = None,
    ) -> None:
        """Linearize about an operating point; controllability, decoupled blocks, spec gains."""
        run_linearize(spec_path, point=point, coordinates=coordinates, as_json=as_json, mat=mat)


def _register_tune(app: typer.Typer) -> None:
    @app.command("tune")
    @handles_errors
    def tune_command(
        spec_path: SpecArg,
        method: MethodOpt = None,
        point: PointOpt = "home",
        coordinates: CoordOpt = "auto",
        Q: QOpt = None,
        R: ROpt = None,
        poles: PolesOpt = None,
        sample_time: SampleTimeOpt = None,
        controller: ControllerOpt = None,
        no_blocks: NoBlocksOpt = False,
        rule: RuleOpt = None,
        write: WriteOpt = False,
        as_json: JsonOpt = False,
        objective: ObjectiveOpt = None,
        constraints: ConstraintsOpt = "certified",
        robust: RobustOpt = False,
        seed: SeedOpt = 0,
        maxiter: MaxiterOpt = 60,
        popsize: PopsizeOpt = 10,
        pareto: ParetoOpt = None,
        plot: PlotOpt = None,
        zeta: DampingOpt = None,
        bandwidth: BandwidthOpt = None,
        dry_run: DryRunOpt = False,
        force: ForceOpt = False,
    ) -> None:
        """Design a controller: state feedback (lqr, dlqr, place; per decoupled block) or PD/PID."""
        run_tune(spec_path, TuneOptions(
            method=method, point=point, coordinates=coordinates, Q=Q, R=R, poles=poles,
            sample_time=sample_time, controller=controller, no_blocks=no_blocks, rule=rule,
            write=write, as_json=as_json, objective=objective, constraints=constraints,
            robust=robust, seed=seed, maxiter=maxiter, popsize=popsize, pareto=pareto,
            plot=plot, zeta=zeta, bandwidth=bandwidth, dry_run=dry_run, force=force))


def run_linearize(spec_path: Path, *, point: str, coordinates: str, as_json: bool,
                  mat: Path | None) -> None:
    """Run ``ctrlcheck linearize``: print the linearization and its checks.

    Parameters
    ----------
    spec_path
        The spec file.
    point, coordinates
        Operating point and state coordinates (see `linear_model`).
    as_json
        Print JSON to stdout instead of tables.
    mat
        Also write the model to this MATLAB file.

    Raises
    ------
    typer.Exit
        With the exit code of the checks when one fails or is inconclusive.
    """
    spec = load_spec(spec_path)
    ss = linear_model(spec, point, coordinates)
    if mat is not None:
        atomic_write(mat, mat_file(ss))
    ctrb, rep = check_controllability(ss)
    blocks = decouple(ss)
    results = list(ctrb)
    for name, c in spec.model.controllers.items():
        if isinstance(c, StateFeedback) and c.K is not None:
            K, h = controller_gain(spec, ss, name)
            results += check_closed_loop(ss, K, name=name, sample_time=h)
    if as_json:
        console.print_json(_linearization_json(ss, rep, blocks, results))
    else:
        _print_linearization(spec, ss, rep, blocks)
    outcomes = apply_expectations(spec, results)
    if not as_json:
        console.out.print(console.results_table(results, title="checks", statuses=outcomes))
    code = exit_code_of(outcomes)
    if code:
        if not as_json:
            console.err.print("some checks failed or are inconclusive (see the table; "
                              "documented failures show as XFAIL)")
        raise typer.Exit(code=code)


def _linearization_json(ss: StateSpace, rep: Any, blocks: Any,
                        results: list[Any]) -> dict[str, Any]:
    eig = np.linalg.eigvals(ss.A)
    Cy, Dy, oy = ss.output_equation()  # y = x (C = I) when the spec names no outputs
    return {
        "states": list(ss.states), "inputs": list(ss.inputs),
        "A": matrix_list(ss.A), "B": matrix_list(ss.B),
        **dict(zip(("C", "D", "outputs"), (matrix_list(Cy), matrix_list(Dy), list(oy)),
                   strict=True)),
        "eigenvalues": pairs(eig),
        "controllable": rep.controllable, "stabilizable": rep.stabilizable,
        "controllability": {"rank": rep.rank, "n": rep.n, "tolerance": rep.tolerance,
                            "condition_number": rep.condition
                            if np.isfinite(rep.condition) else None,
                            "modes": [{"eigenvalue": [m.eigenvalue.real,
                                                      m.eigenvalue.imag],
                                       "pbh": m.pbh, "status": m.status,
                                       "states": list(m.dominant_states)}
                                      for m in rep.modes]},
        "blocks": [{"states": list(b.states), "inputs": list(b.inputs)} for b in blocks],
        "point": ss.point, "x0": matrix_list(ss.x0), "u0": matrix_list(ss.u0),
        "method": ss.method,
        "results": [r.to_dict() for r in results],
    }


def _print_linearization(spec: Spec, ss: StateSpace, rep: Any, blocks: Any) -> None:
    o = console.out
    o.print(f"{spec.name}: linearized about {ss.point!r} ({ss.method})")
    o.print(_matrix("A", ss.states, ss.states, ss.A))
    o.print(_matrix("B", ss.states, ss.inputs, ss.B))
    t = Table(title="modes (PBH: σmin[(A − λI)/‖A‖, B/‖B‖])")
    for col in ("eigenvalue", "PBH", "status", "dominant states"):
        t.add_column(col)
    for m in rep.modes:
        t.add_row(f"{m.eigenvalue.real:.6g}{m.eigenvalue.imag:+.6g}j",
                  f"{m.pbh:.3g}", m.status, ", ".join(m.dominant_states))
    o.print(t)
    o.print(f"Kalman rank {rep.rank}/{rep.n} (tolerance {rep.tolerance:.2g}), condition "
            f"number of the scaled controllability matrix {rep.condition:.3g}: "
            f"{'controllable' if rep.controllable else 'NOT controllable'}, "
            f"{'stabilizable' if rep.stabilizable else 'NOT stabilizable'}")
    if len(blocks) > 1:
        o.print(f"decouples into {len(blocks)} independent blocks:")
        for b in blocks:
            o.print(f"  states {list(b.states)} driven by {list(b.inputs)}")


def run_tune(spec_path: Path, opts: TuneOptions) -> None:
    """Run ``ctrlcheck tune``: design a controller, check it, print or write it.

    PD/PID designs go to `ctrlcheck.cli.commands.tuning` (performance tuning) or
    `ctrlcheck.cli.commands.pid` (a gain rule, or ``--objective margins``); state
    feedback is designed here.

    Parameters
    ----------
    spec_path
        The spec file.
    opts
        The command's options.
    """
    method = opts.method
    if method in ("pd", "pid", "pid_tanh") and opts.rule is None and opts.objective != "margins":
        from ctrlcheck.cli.commands.tuning import run_tune_performance

        run_tune_performance(spec_path, kind=method, controller=opts.controller,
                             objective=opts.objective, constraints=opts.constraints,
                             robust=opts.robust, seed=opts.seed, maxiter=opts.maxiter,
                             popsize=opts.popsize, pareto=opts.pareto, plot=opts.plot,
                             write=opts.write, dry_run=opts.dry_run, as_json=opts.as_json,
                             force=opts.force)
        return
    if method in ("pd", "pid"):
        try:
            from ctrlcheck.cli.commands.pid import run_tune_pid
        except ImportError:
            raise UsageError("--method pid is not available in this installation") from None
        run_tune_pid(spec_path, controller=opts.controller, rule=opts.rule, write=opts.write,
                     as_json=opts.as_json, dry_run=opts.dry_run)
        return
    _tune_state_feedback(load_spec(spec_path), opts)


@dataclass
class _Plan:
    """How a state feedback is to be designed: method, weights, coordinates, provenance."""

    name: str
    entry: Any
    design: Any
    method: str
    coordinates: str
    Q: Any
    R: Any
    per_block: bool
    from_spec: bool
    provenance: dict[str, Any]


def _plan(spec: Spec, opts: TuneOptions) -> _Plan:
    method, coordinates = opts.method, opts.coordinates
    name = opts.controller or method or "lqr"
    entry = spec.model.controllers.get(name)
    design = entry.design if isinstance(entry, StateFeedback) else None
    if opts.controller is not None and entry is None and not opts.write:
        raise UsageError(f"the spec has no controller {opts.controller!r}; its controllers are "
                         f"{sorted(spec.model.controllers)} (add --write to create it)")
    from_spec = design is not None and opts.Q is None and opts.R is None \
        and opts.poles is None and opts.zeta is None and opts.bandwidth is None
    if design is not None:
        base = ("controllers", name, "design")
        method = method or ("place" if design.place is not None and design.poles is None
                            and design.Q is None and design.bryson is None
                            else design.method)
        coordinates = design.coordinates if coordinates == "auto" else coordinates
        Qv = _weights_arg(opts.Q, "--Q") if opts.Q is not None else _spec_weights(
            spec, base + ("Q",), design.Q)
        Rv = _weights_arg(opts.R, "--R") if opts.R is not None else _spec_weights(
            spec, base + ("R",), design.R)
        per_block = design.per_block and not opts.no_blocks
    else:
        Qv, Rv = _weights_arg(opts.Q, "--Q"), _weights_arg(opts.R, "--R")
        per_block = not opts.no_blocks
    if opts.zeta is not None or opts.bandwidth is not None:
        method = "place"
    return _Plan(name, entry, design, method or "lqr", coordinates, Qv, Rv, per_block,
                 from_spec, {})


def _bryson_weights(spec: Spec, plan: _Plan, ss: StateSpace) -> None:
    """Q and R from the spec's ``design: bryson`` (and the inputs' limits), in place."""
    from ctrlcheck.synthesize.spec_design import design_weights

    plant0 = derive_plant(spec)
    lim = dict(zip(plant0.inputs, np.asarray(getattr(
        plant0, "input_limits", np.full(len(plant0.inputs), np.nan)), float),
        strict=True))
    plan.Q, plan.R = design_weights(spec, plan.name, ss, input_limits=[lim.get(u, np.nan)
                                                                       for u in ss.inputs])


def _synthesize(spec: Spec, plan: _Plan, ss: StateSpace,
                opts: TuneOptions) -> StateFeedbackDesign:
    if plan.method == "lqr":
        return design_lqr(ss, Q=plan.Q, R=plan.R, per_block=plan.per_block)
    if plan.method == "dlqr":
        h = opts.sample_time
        entry = plan.entry
        if h is None and isinstance(entry, StateFeedback) and entry.sample_time is not None:
            h = spec.value(("controllers", plan.name, "sample_time"), entry.sample_time)
        if h is None:
            raise UsageError("dlqr needs --sample-time (or the controller's sample_time)")
        return design_dlqr(ss, sample_time=h, Q=plan.Q, R=plan.R, per_block=plan.per_block)
    if plan.method == "place":
        return place_poles(ss, _poles(spec, plan, ss, opts))
    raise UsageError(f"--method must be lqr, dlqr, place or pid; found {plan.method!r}")


def _poles(spec: Spec, plan: _Plan, ss: StateSpace, opts: TuneOptions) -> list[complex]:
    """Return the poles to place: the spec's, ``--poles``, or from damping and bandwidth."""
    design = plan.design
    if opts.poles is None and design is not None and design.poles is not None:
        base = ("controllers", plan.name, "design", "poles")
        return [complex(spec.value(base + (i, 0), p[0]), spec.value(base + (i, 1), p[1]))
                if isinstance(p, list) else complex(spec.value(base + (i,), p))
                for i, p in enumerate(design.poles)]
    if opts.poles is not None:
        pl = _poles_arg(opts.poles)
        plan.provenance["poles"] = [[z.real, z.imag] if z.imag else z.real for z in pl]
        return pl
    if opts.zeta is not None or opts.bandwidth is not None:
        from ctrlcheck.synthesize.requirements import poles_from_requirements

        if opts.zeta is None or opts.bandwidth is None:
            raise UsageError("place from requirements needs both --damping and "
                             "--bandwidth")
        plan.provenance["place"] = {"damping": opts.zeta, "bandwidth": opts.bandwidth}
        return poles_from_requirements(ss.n, damping=opts.zeta, bandwidth=opts.bandwidth)
    if design is not None and design.place is not None:
        from ctrlcheck.synthesize.spec_design import design_poles

        return design_poles(spec, plan.name, ss)
    raise UsageError("place needs --poles, --damping and --bandwidth, or `design: "
                     "{poles: [...]}` / `design: {place: {damping, bandwidth}}`")


def _tune_state_feedback(spec: Spec, opts: TuneOptions) -> None:
    """Design a state feedback (lqr, dlqr, place), check and simulate it, print or write it."""
    plan = _plan(spec, opts)
    ss = linear_model(spec, opts.point, plan.coordinates)
    design = plan.design
    if (design is not None and design.bryson is not None and opts.Q is None and opts.R is None
            and plan.method in ("lqr", "dlqr")):
        _bryson_weights(spec, plan, ss)
    if not plan.from_spec:
        plan.provenance = {"method": plan.method, "Q": _provenance_weights(opts.Q, plan.Q),
                           "R": _provenance_weights(opts.R, plan.R), "bryson": None,
                           "place": None, "poles": None}
        if plan.method == "place":
            plan.provenance.update({"Q": None, "R": None})
    d = _synthesize(spec, plan, ss, opts)
    name, provenance = plan.name, plan.provenance
    summary = _design_summary(d, ss)
    checks = check_closed_loop(ss, d.K, name=name, sample_time=d.sample_time)
    summary["results"] = [r.to_dict() for r in checks]
    provenance["ctrlcheck"] = ctrlcheck.__version__
    sim = simulate_design(spec, name, d, ss, plan.entry)
    outcomes = verify_candidate(spec, name, str(_write_controller(
        spec, name, summary, provenance, text_only=True)))  # tune = verify
    bad = failing(outcomes)
    summary["verify"] = {"results": [o.to_dict() for o in outcomes],
                         "failing": [o.result.check_id for o in bad],
                         "now_passing": [o.result.check_id for o in now_passing(outcomes)]}
    if sim is not None:
        sim["peak_command"] = peak_commands(outcomes)
        summary["simulation"] = sim
    refuse = bool(opts.write and not opts.dry_run and bad and not opts.force)
    diff = None
    if opts.dry_run:
        diff = _write_controller(spec, name, summary, provenance, dry_run=True)
        summary["diff"] = diff
    elif opts.write and not refuse:
        _write_controller(spec, name, summary, provenance)
        summary["written"] = {"spec": str(spec.path), "controller": name}
    if opts.as_json:
        console.print_json(summary)
        if refuse:
            raise typer.Exit(code=1)
        return
    _print_design(spec, d, ss, summary, checks)
    if sim is not None:
        print_simulation(sim)
    print_failures(bad, refused=refuse, passing=now_passing(outcomes))
    if refuse:
        raise typer.Exit(code=1)
    if diff is not None:
        console.out.print(diff or "(no change)", end="" if diff else "\n")
    if opts.write and not opts.dry_run:
        console.out.print(f"wrote controllers.{name} (K and design:) to {spec.path}")


def _print_design(spec: Spec, d: StateFeedbackDesign, ss: StateSpace, summary: dict[str, Any],
                  checks: list[Any]) -> None:
    o = console.out
    o.print(f"{spec.name}: {d.method} about {ss.point!r}"
            + (f", designed per block ({len(d.blocks)} blocks)" if d.blocks else ""))
    o.print(_matrix("K (u = u* − K (x − x*))", ss.inputs, ss.states, d.K))
    t = Table(title="closed-loop poles")
    for col in ("eigenvalue", "ωn (rad/s)", "ζ"):
        t.add_column(col, justify="right")
    for z, wn, zeta in damping(d.closed_loop_eigenvalues):
        t.add_row(f"{z.real:.6g}{z.imag:+.6g}j", f"{wn:.4g}", f"{zeta:.3f}")
    o.print(t)
    t = Table(title="single-loop margins at the plant input (other loops closed)")
    for col in ("input", "gain margin (dB)", "phase margin (°)", "crossover (rad/s)"):
        t.add_column(col, justify="right")
    for mg in summary["margins"]:
        t.add_row(str(mg["input"]), console.fmt(mg["gain_margin_db"], 4),
                  console.fmt(mg["phase_margin_deg"], 4),
                  console.fmt(mg["gain_crossover_rad_s"], 4))
    o.print(t)
    o.print(console.results_table(checks))
    if "riccati_residual" in d.details:
        o.print(f"Riccati residual (relative): {d.details['riccati_residual']:.2e}")


def _register_audit(app: typer.Typer) -> None:
    @app.command("audit")
    @handles_errors
    def audit_command(
        spec_path: SpecArg,
        against: AgainstOpt,
        point: PointOpt = "home",
        rtol: RtolOpt = 0.01,
        as_json: JsonOpt = False,
    ) -> None:
        """Compare the derived linearization with a printed linear model, entry by entry."""
        spec = load_spec(spec_path)
        paper = load_spec(against)
        derived = linear_model(spec, point, "auto")
        printed = linearize(derive_plant(paper), paper)
        results = audit_linear(derived, printed, rtol=rtol,
                               equation=paper.model.source or paper.model.title or paper.name,
                               printed_text=printed_entries(paper))
        outcomes = apply_expectations(spec, results)  # documented differences are XFAIL
        if as_json:
            console.print_json({"results": [o.to_dict() for o in outcomes]})
        else:
            console.out.print(console.results_table(
                results, title=f"{spec.name} (derived) vs {paper.name} (printed)",
                statuses=outcomes))
        code = exit_code_of(outcomes)
        if code:
            raise typer.Exit(code=code)

