"""``ctrlcheck tune --method pd|pid|pid_tanh --objective ...``: performance tuning.

The ``tune`` command itself is defined in `ctrlcheck.cli.commands.design`; this module
holds the body of its performance-tuning branch and has no command of its own.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

import ctrlcheck
from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write
from ctrlcheck.cli.spec_edit import controller_diff, write_controller
from ctrlcheck.errors import UsageError
from ctrlcheck.model import Plant, derive_plant
from ctrlcheck.spec import load_spec
from ctrlcheck.tune import parse_objective, tune_performance
from ctrlcheck.tune.objective import INDICES
from ctrlcheck.tune.pareto import pareto_front, pareto_svg
from ctrlcheck.tune.pid import Evaluation, PerformanceDesign, applicable, gains_fields, summary
from ctrlcheck.verify.pid_conditions import actuation_problem
from ctrlcheck.verify.result import Verdict

RAD2DEG = 180.0 / math.pi
DEFAULT_OBJECTIVE = "settling+0.1*effort"


def _progress_bar() -> Progress:
    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                    TimeElapsedColumn(), console=console.err, transient=True,
                    disable=not console.err.is_terminal)


def _row_values(e: Evaluation | None, key: str, i: int, scale: float = 1.0) -> str:
    if e is None:
        return "—"
    return console.fmt(e.per_coordinate[key][i] * scale, 4)


def provenance(d: PerformanceDesign) -> dict[str, Any]:
    """The ``design:`` entry recording how the gains were made."""
    return {"method": "performance", "objective": d.objective.text,
            "constraints": d.constraints, "robust": d.robust, "seed": d.seed,
            "ctrlcheck": ctrlcheck.__version__}


def run_tune_performance(spec_path: Path, *, kind: str, controller: str | None,
                         objective: str | None, constraints: str, robust: bool, seed: int,
                         maxiter: int, popsize: int, pareto: int | None, plot: Path | None,
                         write: bool, dry_run: bool, as_json: bool) -> None:
    """Body of ``ctrlcheck tune --method pd|pid|pid_tanh`` (performance tuning).

    Exit code 1 when no gain set satisfies every constraint, 0 otherwise.
    """
    if kind not in {"pd", "pid", "pid_tanh"}:
        raise UsageError(f"--method must be pd, pid or pid_tanh here; found {kind!r}")
    if constraints not in {"certified", "local"}:
        raise UsageError(f"--constraints must be certified or local; found {constraints!r}")
    if maxiter < 1 or popsize < 2:
        raise UsageError("--maxiter must be >= 1 and --popsize >= 2")
    obj = parse_objective(objective or DEFAULT_OBJECTIVE)
    spec = load_spec(spec_path)
    plant = derive_plant(spec)
    if not isinstance(plant, Plant):
        raise UsageError(f"{spec.path}: {spec.name} is a linear model; PD/PID tuning needs a "
                         "mechanical plant")
    bad = actuation_problem(plant)
    if bad:
        raise UsageError(f"{spec.path}: {bad}")
    name = controller or kind
    existing = spec.model.controllers.get(name)
    if controller is not None and existing is None and not (write or dry_run):
        raise UsageError(f"the spec has no controller {controller!r}; its controllers are "
                         f"{sorted(spec.model.controllers)} (add --write to create it as a "
                         f"{kind})")
    if existing is not None and existing.kind != kind:
        raise UsageError(f"controller {name!r} is a {existing.kind}, not a {kind}; pick another "
                         "--controller or --method")
    with _progress_bar() as prog:
        task = prog.add_task(f"tuning {name} ({kind})", total=maxiter + 1)
        d = tune_performance(spec, plant, kind=kind, objective=obj,  # type: ignore[arg-type]
                             controller=name, constraints=constraints,  # type: ignore[arg-type]
                             robust=robust, seed=seed, maxiter=maxiter, popsize=popsize,
                             progress=lambda done, total: prog.update(task, completed=done,
                                                                      total=total))
    data = summary(d)
    front = None
    if pareto is not None:
        if pareto < 2:
            raise UsageError(f"--pareto needs at least 2 points; found {pareto}")
        with _progress_bar() as prog:
            task = prog.add_task("Pareto front", total=pareto)
            front = pareto_front(spec, plant, kind=kind, controller=name,  # type: ignore[arg-type]
                                 constraints=constraints, robust=robust,  # type: ignore[arg-type]
                                 seed=seed, points=pareto, maxiter=max(5, maxiter // 3),
                                 popsize=popsize, archive=d.archive,
                                 progress=lambda k: prog.update(task, completed=k))
        svg = pareto_svg(front, tuned=d.best, baseline=d.baseline, title=f"{spec.name}: {name}")
        out_path = plot or Path(f"{spec.name}-{name}-pareto.svg")
        atomic_write(out_path, svg)
        data["pareto"] = {"plot": str(out_path), "points": front.points,
                          "x": front.x, "y": front.y}
    fields = {**({"kind": kind} if existing is None else {}), **gains_fields(d.best.gains),
              "design": provenance(d)}
    diff = None
    if dry_run:
        diff = controller_diff(spec, name, fields)
    elif write and d.best.feasible:
        write_controller(spec, name, fields)
        data["written"] = {"spec": str(spec.path), "controller": name}
    if as_json:
        if diff is not None:
            data["diff"] = diff
        console.print_json(data)
    else:
        _print(d, plant, data)
        if diff is not None:
            console.out.print(diff or "(no change)", end="" if diff else "\n")
        if front is not None:
            console.out.print(f"Pareto front ({len(front.points)} points, {front.x} vs "
                              f"{front.y}) written to {data['pareto']['plot']}")
        if "written" in data:
            console.out.print(f"wrote controllers.{name} (gains and design:) to {spec.path}")
    if not d.best.feasible:
        if not as_json:
            console.err.print("no gain set satisfies every constraint (the least infeasible "
                              "one is shown" + ("; nothing written" if write else "")
                              + "); try a larger --maxiter or --constraints local")
        raise typer.Exit(code=1)


def _print(d: PerformanceDesign, plant: Plant, data: dict[str, Any]) -> None:
    o = console.out
    b, base = d.best, d.baseline
    o.print(f"{d.controller} ({d.kind}): minimize {d.objective.text} on the nonlinear sampled "
            f"simulation (h = {d.sample_time:g} s, {d.duration:g} s, {d.substeps} RK4 substeps"
            + (f", worst of {len(d.vertices)} parameter vertices" if d.robust else "")
            + (", worst of Coulomb/static friction × "
               + ", ".join(f"{f:g}" for f in d.friction_scale)
               if len(d.friction_scale) > 1 else "") + ")")
    what = ("certified conditions that apply" if d.constraints == "certified"
            else "local stability (linearization at q_d)")
    o.print(f"constraints: {what}, peak command <= effort limit, diagonal gains > 0; "
            f"differential evolution (seed {d.seed}) + Nelder-Mead: {d.evaluations} "
            f"simulations of the task in {d.wall_s:.1f} s ({d.simulate_s:.1f} s simulating)")
    t = Table(title="gains")
    t.add_column("gain")
    for c in plant.coordinates:
        t.add_column(f"{c} (spec)" if base else c, justify="right")
        if base:
            t.add_column(f"{c} (tuned)", justify="right")
    tuned = gains_fields(b.gains)
    old = gains_fields(base.gains) if base else None
    for key in ("Kp", "Kv", "Ki", "alpha"):
        if key not in tuned:
            continue
        row = []
        vals = tuned[key] if isinstance(tuned[key], list) else [tuned[key]] * plant.n
        ovals = (old[key] if isinstance(old[key], list) else [old[key]] * plant.n) \
            if old and key in old else None
        for i in range(plant.n):
            if base:
                row.append(console.fmt(ovals[i], 6) if ovals else "—")
            row.append(console.fmt(vals[i], 6))
        t.add_row(key, *row)
    o.print(t)
    t = Table(title="objective terms (worst over the vertices)")
    for col in ("index", "unit", "weight", *(["spec"] if base else []), "tuned"):
        t.add_column(col, justify="right" if col not in ("index", "unit") else "left")
    for w, n in d.objective.terms:
        t.add_row(n, INDICES[n][0], f"{w:g}", *([console.fmt(base.indices[n], 5)] if base else []),
                  console.fmt(b.indices[n], 5))
    t.add_row("objective", "", "", *([console.fmt(base.objective, 5)] if base else []),
              console.fmt(b.objective, 5))
    o.print(t)
    t = Table(title="step response per coordinate (spec → tuned)")
    for col in ("coordinate", "settling 2 % (s)", "overshoot (%)", "|q̃(T)| (deg)",
                "peak command", "limit"):
        t.add_column(col, justify="right" if col != "coordinate" else "left")
    lim = plant.input_limits
    for i, c in enumerate(plant.coordinates):
        def pair(key: str, scale: float = 1.0, i: int = i) -> str:
            s = _row_values(b, key, i, scale)
            return f"{_row_values(base, key, i, scale)} → {s}" if base else s

        settled = [e is not None and e.per_coordinate["settling"][i] <= d.duration
                   for e in (base, b)]
        st = pair("settling")
        if base and not settled[0]:
            st = st.replace(_row_values(base, "settling", i), "not settled", 1)
        if not settled[1]:
            st = st.rsplit(_row_values(b, "settling", i), 1)[0] + "not settled"
        t.add_row(c, st, pair("overshoot"), pair("sse", RAD2DEG), pair("peak_command"),
                  console.fmt(float(lim[i]), 4) if i < len(lim) else "—")
    o.print(t)
    conds = list(b.conditions)
    o.print(console.results_table(conds, title="conditions of the tuned gains (margin >= 0 "
                                  "holds)"))
    skipped = [r.check_id for r in conds if not applicable(d, r)]
    if skipped:
        o.print("not constraints here: " + ", ".join(skipped)
                + (" (no proof for this law, or independent of the gains)"))
    if base is not None:
        worse = [r.check_id for r in base.conditions if applicable(d, r)
                 and r.verdict is not Verdict.PASS]
        if worse:
            o.print("the spec's gains do not satisfy: " + ", ".join(worse))


__all__ = ["DEFAULT_OBJECTIVE", "provenance", "run_tune_performance"]
