"""``ctrlcheck linearize``, ``ctrlcheck tune`` and ``ctrlcheck audit``."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer
from rich.table import Table

from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write, handles_errors, matrix_list
from ctrlcheck.cli.spec_edit import spec_diff, write_controller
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
    """The linearization as MATLAB v5 .mat bytes: A, B, C, D and the signal names (cells)."""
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


def _spec_weights(spec: Spec, path: tuple, value: Any) -> Any:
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


def _write_controller(spec: Spec, name: str, summary: dict[str, Any], *,
                      dry_run: bool = False) -> str:
    """Store the gains in the spec's ``controllers:`` (only that entry's lines change)."""
    c = summary["controller"]
    fields: dict[str, Any] = {"kind": "state_feedback",
                              "K": [[float(f"{v:.6g}") for v in row] for row in c["K"]],
                              "states": list(c["states"])}
    if "sample_time" in c:
        fields["sample_time"] = c["sample_time"]
    if summary.get("point") not in (None, "home"):
        fields["point"] = summary["point"]
    return write_controller(spec, name, fields, dry_run=dry_run)


def register(app: typer.Typer) -> None:
    """Add the commands of this module to ``app``."""

    @app.command("linearize")
    @handles_errors
    def linearize_command(
        spec_path: SpecArg,
        point: PointOpt = "home",
        coordinates: CoordOpt = "auto",
        as_json: Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")] = False,
        mat: Annotated[Path | None, typer.Option(
            "--mat", help="Also write A, B, C, D, StateName, InputName, OutputName to this "
            "MATLAB .mat file (load with `load` or scipy.io.loadmat).")] = None,
    ) -> None:
        """Linearize about an operating point; controllability, decoupled blocks, spec gains."""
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
        eig = np.linalg.eigvals(ss.A)
        Cy, Dy, oy = ss.output_equation()  # y = x (C = I) when the spec names no outputs
        if as_json:
            console.print_json({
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
            })
        else:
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
        outcomes = apply_expectations(spec, results)
        if not as_json:
            o.print(console.results_table(results, title="checks", statuses=outcomes))
        code = exit_code_of(outcomes)
        if code:
            if not as_json:
                console.err.print("some checks failed or are inconclusive (see the table; "
                                  "documented failures show as XFAIL)")
            raise typer.Exit(code=code)

    @app.command("tune")
    @handles_errors
    def tune_command(
        spec_path: SpecArg,
        method: Annotated[str | None, typer.Option(
            "--method", help="lqr, dlqr, place or pid (default: the controller's "
            "`design: method`, else lqr).")] = None,
        point: PointOpt = "home",
        coordinates: CoordOpt = "auto",
        Q: Annotated[str | None, typer.Option("--Q", help="State weight: 'diag(10,100,1,1)', "
                                              "a number, or a JSON matrix.")] = None,
        R: Annotated[str | None, typer.Option("--R", help="Input weight.")] = None,
        poles: Annotated[str | None, typer.Option("--poles", help="For place: "
                                                  "'-2,-3,-4+1j,-4-1j'.")] = None,
        sample_time: Annotated[float | None, typer.Option(
            "--sample-time", help="For dlqr (default: the controller's sample_time).")] = None,
        controller: Annotated[str | None, typer.Option(
            "--controller", help="Controller name to read `design:` from and to --write "
            "(default: the method's name).")] = None,
        no_blocks: Annotated[bool, typer.Option("--no-blocks", help="Design on the whole "
                                                "system even when it decouples.")] = False,
        rule: Annotated[str | None, typer.Option(
            "--rule", help="For pid: a gain rule such as 'kv=0.4*kp, ki=0.02*kv'.")] = None,
        write: Annotated[bool, typer.Option("--write", help="Store the gains in the spec's "
                                            "controllers: section (comments kept).")] = False,
        dry_run: Annotated[bool, typer.Option("--dry-run", help="Show what --write would "
                                              "change (a unified diff) without writing.")
                           ] = False,
        as_json: Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")] = False,
    ) -> None:
        """Design a controller: state feedback (lqr, dlqr, place; per decoupled block) or pid."""
        write = write or dry_run
        if method == "pid":
            try:
                from ctrlcheck.cli.commands.pid import run_tune_pid
            except ImportError:
                raise UsageError("--method pid is not available in this installation") from None
            run_tune_pid(spec_path, controller=controller, rule=rule, write=write,
                         as_json=as_json, dry_run=dry_run)
            return
        spec = load_spec(spec_path)
        name = controller or method or "lqr"
        entry = spec.model.controllers.get(name)
        design = entry.design if isinstance(entry, StateFeedback) else None
        if controller is not None and entry is None and not write:
            raise UsageError(f"the spec has no controller {controller!r}; its controllers are "
                             f"{sorted(spec.model.controllers)} (add --write to create it)")
        if design is not None:
            base = ("controllers", name, "design")
            method = method or design.method
            coordinates = design.coordinates if coordinates == "auto" else coordinates
            Qv = _weights_arg(Q, "--Q") if Q is not None else _spec_weights(spec, base + ("Q",),
                                                                              design.Q)
            Rv = _weights_arg(R, "--R") if R is not None else _spec_weights(spec, base + ("R",),
                                                                              design.R)
            per_block = design.per_block and not no_blocks
        else:
            Qv, Rv, per_block = _weights_arg(Q, "--Q"), _weights_arg(R, "--R"), not no_blocks
        method = method or "lqr"
        ss = linear_model(spec, point, coordinates)
        if method == "lqr":
            d = design_lqr(ss, Q=Qv, R=Rv, per_block=per_block)
        elif method == "dlqr":
            h = sample_time
            if h is None and isinstance(entry, StateFeedback) and entry.sample_time is not None:
                h = spec.value(("controllers", name, "sample_time"), entry.sample_time)
            if h is None:
                raise UsageError("dlqr needs --sample-time (or the controller's sample_time)")
            d = design_dlqr(ss, sample_time=h, Q=Qv, R=Rv, per_block=per_block)
        elif method == "place":
            if poles is None and design is not None and design.poles is not None:
                base = ("controllers", name, "design", "poles")
                pl = [complex(spec.value(base + (i, 0), p[0]), spec.value(base + (i, 1), p[1]))
                      if isinstance(p, list) else complex(spec.value(base + (i,), p))
                      for i, p in enumerate(design.poles)]
            elif poles is not None:
                pl = _poles_arg(poles)
            else:
                raise UsageError("place needs --poles (or `design: {poles: [...]}`)")
            d = place_poles(ss, pl)
        else:
            raise UsageError(f"--method must be lqr, dlqr, place or pid; found {method!r}")
        summary = _design_summary(d, ss)
        checks = check_closed_loop(ss, d.K, name=name, sample_time=d.sample_time)
        summary["results"] = [r.to_dict() for r in checks]
        diff = None
        if write:
            new_text = _write_controller(spec, name, summary, dry_run=dry_run)
            if dry_run:
                diff = spec_diff(spec, new_text)
                summary["diff"] = diff
            else:
                summary["written"] = {"spec": str(spec.path), "controller": name}
        if as_json:
            console.print_json(summary)
            return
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
        if diff is not None:
            print(diff or f"(no change to {spec.path})\n", end="")
        elif write:
            o.print(f"wrote controllers.{name} to {spec.path}")

    @app.command("audit")
    @handles_errors
    def audit_command(
        spec_path: SpecArg,
        against: Annotated[Path, typer.Option("--against", help="A `linear` spec of the "
                                              "printed model to compare with.")],
        point: PointOpt = "home",
        rtol: Annotated[float, typer.Option(help="Relative tolerance per entry.")] = 0.01,
        as_json: Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")] = False,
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

