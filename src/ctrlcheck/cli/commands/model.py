"""``ctrlcheck model`` and ``ctrlcheck check-spec``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import numpy as np
import sympy as sp
import typer
from rich.table import Table

from ctrlcheck.cli import console
from ctrlcheck.cli.common import handles_errors, matrix_list, parse_assignments, printable
from ctrlcheck.errors import PkgError, SpecError
from ctrlcheck.model import LinearModel, Plant, derive_plant
from ctrlcheck.spec import Spec, iter_spec_files, load_spec
from ctrlcheck.verify.model_checks import check_model
from ctrlcheck.verify.outcome import Outcome, apply_expectations, exit_code_of

SpecArg = Annotated[Path, typer.Argument(help="A plant spec (YAML).", show_default=False)]


def default_configuration(plant: Plant) -> np.ndarray:
    """Home for constrained plants, else zeros."""
    if plant.constrained:
        return plant.home()[list(plant.independent_indices)]
    return np.zeros(plant.n)


def _matrix_table(title: str, rows: list[str], cols: list[str], a: np.ndarray) -> Table:
    t = Table(title=title)
    t.add_column("")
    for c in cols:
        t.add_column(c, justify="right")
    for name, row in zip(rows, np.atleast_2d(a), strict=True):
        t.add_row(name, *(console.fmt(float(v), 8) for v in row))
    return t


def _symbolic_table(title: str, rows: list[str], cols: list[str], a: sp.Matrix) -> Table:
    t = Table(title=title, show_lines=True)
    t.add_column("")
    for c in cols:
        t.add_column(c, overflow="fold")
    for i, name in enumerate(rows):
        t.add_row(name, *(sp.sstr(a[i, j]) for j in range(a.cols)))
    return t


def _show_linear(model: LinearModel, name: str, *, as_json: bool) -> None:
    """Show a linear spec's model: its matrices."""
    if as_json:
        console.print_json({"states": list(model.states), "inputs": list(model.inputs),
                            "A": matrix_list(model.A), "B": matrix_list(model.B),
                            "C": matrix_list(model.C), "D": matrix_list(model.D),
                            "outputs": list(model.outputs)})
        return
    o = console.out
    o.print(f"{name}: linear model, states {list(model.states)}, inputs {list(model.inputs)}")
    sym = model.symbolic
    o.print(_symbolic_table("A (as written)", list(model.states), list(model.states), sym.A))
    o.print(_symbolic_table("B (as written)", list(model.states), list(model.inputs), sym.B))
    o.print(_matrix_table("A", list(model.states), list(model.states), model.A))
    o.print(_matrix_table("B", list(model.states), list(model.inputs), model.B))


AtOpt = Annotated[str | None, typer.Option(
    "--at", help="Configuration, e.g. q1=0.3,q2=-1.2 (values may be 'pi/4' or "
    "'45 deg'); missing coordinates are 0 (home for constrained plants).")]
VelocityOpt = Annotated[str | None, typer.Option(
    "--velocity", help="Velocities for C, e.g. q1=0.1,q2=0 (default 0).")]
WithActuatorsOpt = Annotated[bool, typer.Option(
    "--with-actuators", help="Add the reflected motor inertia r²Jm (Alvarado, Campa & "
    "Ollervides, eq. (10)).")]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")]
PathsArg = Annotated[list[Path], typer.Argument(help="Spec files or folders.")]
SamplesOpt = Annotated[int, typer.Option(help="Random configurations per check.")]


def register(app: typer.Typer) -> None:
    """Add the commands of this module to ``app``.

    Parameters
    ----------
    app
        The root typer application.
    """

    @app.command("model")
    @handles_errors
    def model_command(
        spec_path: SpecArg,
        at: AtOpt = None,
        velocity: VelocityOpt = None,
        with_actuators: WithActuatorsOpt = False,
        as_json: JsonOpt = False,
    ) -> None:
        """Show the derived M(q), C(q, q̇) and g(q), symbolically or at a point."""
        run_model(spec_path, at=at, velocity=velocity, with_actuators=with_actuators,
                  as_json=as_json)

    @app.command("check-spec")
    @handles_errors
    def check_spec_command(
        paths: PathsArg,
        as_json: JsonOpt = False,
        samples: SamplesOpt = 64,
    ) -> None:
        """Validate specs and run the model property checks (M symmetric PD, Ṁ − 2C skew, ...)."""
        run_check_spec(paths, as_json=as_json, samples=samples)


def run_model(spec_path: Path, *, at: str | None, velocity: str | None, with_actuators: bool,
              as_json: bool) -> None:
    """Run ``ctrlcheck model``: M(q), C(q, q̇), g(q) symbolically, or at a configuration.

    Parameters
    ----------
    spec_path
        The spec file.
    at, velocity
        ``--at`` and ``--velocity`` assignments (None: home / zero).
    with_actuators
        Add the reflected actuator inertia to M.
    as_json
        Print JSON to stdout instead of tables.
    """
    spec = load_spec(spec_path)
    plant = derive_plant(spec)
    if isinstance(plant, LinearModel):
        if at or velocity or with_actuators:
            raise SpecError([spec.issue(("plant", "kind"), "a linear spec has no "
                                        "configuration: --at, --velocity and "
                                        "--with-actuators need a mechanical plant")])
        _show_linear(plant, spec.name, as_json=as_json)
        return
    names = list(plant.coordinates)
    q = default_configuration(plant)
    for k, v in parse_assignments(at, names, option="--at").items():
        q[names.index(k)] = v
    qd = np.zeros(plant.n)
    for k, v in parse_assignments(velocity, names, option="--velocity").items():
        qd[names.index(k)] = v
    M = plant.M(q, with_actuators=with_actuators)
    C = plant.C(q, qd)
    g = plant.g(q)
    if as_json:
        data = {
            "coordinates": names,
            "M": matrix_list(M), "C": matrix_list(C), "g": matrix_list(g),
            "at": dict(zip(names, q.tolist(), strict=True)),
            "velocity": dict(zip(names, qd.tolist(), strict=True)),
            "with_actuators": with_actuators,
            "inputs": list(plant.inputs),
            "input_matrix": matrix_list(plant.input_matrix(q)),
        }
        if plant.constrained:
            data["all_coordinates"] = dict(zip(plant.all_coordinates,
                                               plant.solve_configuration(q).tolist(),
                                               strict=True))
        console.print_json(data)
        return
    _print_model(spec, plant, q, M=M, C=C, g=g, symbolic=at is None and velocity is None,
                 with_actuators=with_actuators)


def _print_model(spec: Spec, plant: Plant, q: np.ndarray, *, M: np.ndarray, C: np.ndarray,
                 g: np.ndarray, symbolic: bool, with_actuators: bool) -> None:
    names = list(plant.coordinates)
    o = console.out
    o.print(f"{spec.name}: {plant.kind} model, coordinates {names}, "
            f"inputs {list(plant.inputs)}")
    sym = plant.symbolic
    show_symbolic = symbolic and sym.M is not None
    if plant.chain is not None and symbolic:
        o.print(f"numeric rigid-body model ({plant.chain.n} joints, Pinocchio: CRBA, RNEA "
                "and its derivatives); no symbolic form, shown at the configuration below")
    if show_symbolic:
        allc = list(sym.coordinates)
        label = "" if not plant.constrained else " (all coordinates, before reduction)"
        o.print(_symbolic_table(f"M(q){label}", allc, allc, sym.M))
        o.print(_symbolic_table(f"C(q, q̇){label}", allc, allc, sym.C))
        o.print(_symbolic_table(f"g(q){label}", allc, ["g"], sym.g))
        if plant.constrained:
            o.print(_symbolic_table("constraints γ(ρ) = 0 (Alvarado, Campa & Ollervides, "
                                    "eq. (4))",
                                    [f"γ{i + 1}" for i in range(len(sym.constraints))],
                                    ["γ"], sp.Matrix(sym.constraints)))
            o.print("reduced to the independent coordinates by Alvarado, Campa & "
                    "Ollervides, eqs. (6)-(7); numerically at home:")
    where = ", ".join(f"{c}={v:.6g}" for c, v in zip(names, q, strict=True))
    if not show_symbolic or plant.constrained:
        act = " + actuator inertia" if with_actuators else ""
        o.print(_matrix_table(f"M(q){act} at {where}", names, names, M))
        o.print(_matrix_table("C(q, q̇)", names, names, C))
        o.print(_matrix_table("g(q)", names, ["g"], g[:, None]))


def run_check_spec(paths: list[Path], *, as_json: bool, samples: int) -> None:
    """Run ``ctrlcheck check-spec``: validate every spec, run the model property checks.

    Parameters
    ----------
    paths
        Spec files or folders.
    as_json
        Print JSON to stdout instead of tables.
    samples
        Random configurations per model check.

    Raises
    ------
    typer.Exit
        With the largest exit code of the errors, else that of the checks.
    """
    files = list(iter_spec_files(paths))
    if not files:
        raise SpecError.single(", ".join(map(str, paths)), (), "no spec files found")
    report: list[dict[str, Any]] = []
    errors: list[PkgError] = []
    all_outcomes: list[Outcome] = []
    for f in files:
        try:
            spec = load_spec(f)
            plant = derive_plant(spec)
            _validate(spec, plant)  # everything `verify` would reject before computing
            results = [] if isinstance(plant, LinearModel) else check_model(
                plant, samples=samples)
        except PkgError as exc:
            errors.append(exc)
            console.err.print(printable(f"error: {exc}").replace("\n", "\n       "))
            report.append({"spec": str(f), "error": str(exc)})
            continue
        outcomes = apply_expectations(spec, results)  # the spec's documented failures
        all_outcomes += outcomes
        report.append({"spec": str(f), "sha256": spec.sha256, "kind": plant.kind,
                       "results": [o.to_dict() for o in outcomes]})
        if not as_json:
            label = f"{f}: {plant.kind}, valid"
            if results:
                console.out.print(console.results_table(results, title=label,
                                                        statuses=outcomes))
            else:
                console.out.print(label + " (linear: no model checks)")
    if as_json:
        console.print_json({"specs": report})
    if errors:
        raise typer.Exit(code=max(e.exit_code for e in errors))
    code = exit_code_of(all_outcomes)
    if code:
        raise typer.Exit(code=code)


def _validate(spec: Spec, plant: Plant | LinearModel) -> None:
    """Run the semantic validation `ctrlcheck verify` runs (`ctrlcheck.verify.semantics`)."""
    from ctrlcheck.pipeline import discover
    from ctrlcheck.verify.registry import CheckContext
    from ctrlcheck.verify.semantics import validate

    fams = discover()  # the check families say which verify: keys can match
    ctx = CheckContext(spec)
    ctx.__dict__["model"] = plant  # the cached_property, already derived
    validate(ctx, fams)
