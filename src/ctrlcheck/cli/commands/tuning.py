"""``ctrlcheck tune --method pd|pid|pid_tanh --objective ...``: performance tuning.

The ``tune`` command itself is defined in `ctrlcheck.cli.commands.design`; this module
holds the body of its performance-tuning branch and has no command of its own.
"""

from __future__ import annotations

import math
import shlex
import sys
from pathlib import Path
from typing import Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

import ctrlcheck
from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write
from ctrlcheck.cli.spec_edit import spec_diff, update_controller, write_spec_text
from ctrlcheck.cli.tune_verify import failing, print_failures, verify_candidate
from ctrlcheck.cli.verify_edit import StaleEntry, narrow_expectations, stale_expectations
from ctrlcheck.errors import UsageError
from ctrlcheck.model import Plant, derive_plant
from ctrlcheck.report.pareto import pareto_page
from ctrlcheck.spec import Spec, load_spec
from ctrlcheck.tune import parse_objective, tune_performance
from ctrlcheck.tune.objective import INDICES
from ctrlcheck.tune.pareto import ParetoFront, pareto_front
from ctrlcheck.tune.results import (
    Evaluation,
    PerformanceDesign,
    applicable,
    gains_fields,
    summary,
)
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
    """Return the ``design:`` entry recording how the gains were made.

    Parameters
    ----------
    d
        The finished design.

    Returns
    -------
    dict
        method, objective, constraints, robust, seed and the ctrlcheck version.
    """
    return {"method": "performance", "objective": d.objective.text,
            "constraints": d.constraints, "robust": d.robust, "seed": d.seed,
            "ctrlcheck": ctrlcheck.__version__}


def run_tune_performance(spec_path: Path, *, kind: str, controller: str | None,
                         objective: str | None, constraints: str, robust: bool, seed: int,
                         maxiter: int, popsize: int, pareto: int | None, plot: Path | None,
                         write: bool, dry_run: bool, as_json: bool, force: bool = False
                         ) -> None:
    """Body of ``ctrlcheck tune --method pd|pid|pid_tanh`` (performance tuning).

    Exit code 1 when no gain set satisfies every constraint, or when ``--write`` is refused
    because a check ``verify`` runs on the written spec fails (`ctrlcheck.cli.tune_verify`;
    ``force`` writes anyway), 0 otherwise.

    Parameters
    ----------
    spec_path
        The spec file.
    kind, controller, objective, constraints, robust, seed, maxiter, popsize
        As `ctrlcheck.tune.tune_performance` (``objective`` as text).
    pareto, plot
        Number of ε-constraint runs of the front (None: none) and where its SVG goes.
    write, dry_run, as_json, force
        Write the spec; print the diff instead; print JSON; write even when verify fails.
    """
    _check_options(kind, constraints, maxiter, popsize, pareto)
    obj = parse_objective(objective or DEFAULT_OBJECTIVE)
    spec = load_spec(spec_path)
    plant = _plant(spec)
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
    front = (_pareto(spec, plant, d, pareto, plot, data, maxiter=maxiter, popsize=popsize)
             if pareto is not None else None)
    fields = {**({"kind": kind} if existing is None else {}), **gains_fields(d.best.gains),
              "design": provenance(d)}
    diff: str | None = None
    stale: list[StaleEntry] = []
    text, stale = _new_text(spec, name, fields)
    outcomes = verify_candidate(spec, name, text)  # tune = verify
    bad = failing(outcomes)
    data["verify"] = {"results": [o.to_dict() for o in outcomes],
                      "failing": [o.result.check_id for o in bad]}
    refuse = bool(write and not dry_run and d.best.feasible and bad and not force)
    if dry_run or (write and d.best.feasible and not refuse):
        data["expectations"] = [{"key": s.key, "now_passing": list(s.passing),
                                 "replaced_by": list(s.replacement)} for s in stale]
        if dry_run:
            diff = spec_diff(spec, text)
        else:
            write_spec_text(spec, text)
            data["written"] = {"spec": str(spec.path), "controller": name}
    if as_json:
        if diff is not None:
            data["diff"] = diff
        console.print_json(data)
    else:
        _print(d, plant, data)
        _print_outcome(data, diff, stale, front is not None, name)
        print_failures(bad, refused=refuse)
    if refuse:
        raise typer.Exit(code=1)
    if not d.best.feasible:
        if not as_json:
            console.err.print("no gain set satisfies every constraint (the least infeasible "
                              "one is shown" + ("; nothing written" if write else "")
                              + "); try a larger --maxiter or --constraints local")
        raise typer.Exit(code=1)


def _check_options(kind: str, constraints: str, maxiter: int, popsize: int,
                   pareto: int | None) -> None:
    if kind not in {"pd", "pid", "pid_tanh"}:
        raise UsageError(f"--method must be pd, pid or pid_tanh here; found {kind!r}")
    if constraints not in {"certified", "local"}:
        raise UsageError(f"--constraints must be certified or local; found {constraints!r}")
    if maxiter < 1 or popsize < 2:
        raise UsageError("--maxiter must be >= 1 and --popsize >= 2")
    if pareto is not None and pareto < 2:
        raise UsageError(f"--pareto needs at least 2 points; found {pareto}")


def _plant(spec: Spec) -> Plant:
    plant = derive_plant(spec)
    if not isinstance(plant, Plant):
        raise UsageError(f"{spec.path}: {spec.name} is a linear model; PD/PID tuning needs a "
                         "mechanical plant")
    bad = actuation_problem(plant)
    if bad:
        raise UsageError(f"{spec.path}: {bad}")
    return plant


def _new_text(spec: Spec, name: str, fields: dict[str, Any]) -> tuple[str, list[StaleEntry]]:
    """Write the gains into the spec text and narrow the stale ``expect: fail`` entries.

    The documented failures of the old gains (``verify:`` entries with ``expect: fail``)
    that the new gains no longer fail would be XPASS in ``verify`` (exit 1): the check
    families they name are run on the edited text and each such entry is replaced by
    entries for the controllers (or checks) that still fail, or removed.
    """
    text = update_controller(spec, name, fields)
    stale = stale_expectations(spec, text)
    return (narrow_expectations(text, stale) if stale else text), stale


def _pareto(spec: Spec, plant: Plant, d: PerformanceDesign, points: int, plot: Path | None,
            data: dict[str, Any], *, maxiter: int, popsize: int) -> ParetoFront:
    """Sample the front, write its SVG and the report page next to it (Markdown, HTML)."""
    with _progress_bar() as prog:
        task = prog.add_task("Pareto front", total=points)
        front = pareto_front(spec, plant, kind=d.kind, controller=d.controller,
                             constraints=d.constraints, robust=d.robust, seed=d.seed,
                             points=points, maxiter=max(5, maxiter // 3), popsize=popsize,
                             archive=d.archive, start=[d.best] if d.best.feasible else [],
                             progress=lambda k: prog.update(task, completed=k))
    stem = Path(str(spec.path)).stem
    out_path = plot or Path("reports") / f"{stem}-{d.controller}-pareto.svg"
    command = " ".join(shlex.quote(a) for a in ["ctrlcheck", *sys.argv[1:]])
    page = pareto_page(front, title=f"{spec.name}: {d.controller}", command=command,
                       svg_name=out_path.name, tuned=d.best, baseline=d.baseline)
    base = out_path.with_suffix("")
    pages = {out_path: page.svg, base.with_name(base.name + ".md"): page.markdown,
             base.with_name(base.name + ".html"): page.html}
    for path, text in pages.items():
        out_path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(path, text)
    data["pareto"] = {"plot": str(out_path), "pages": [str(p) for p in list(pages)[1:]],
                      "points": front.points, "x": front.x, "y": front.y}
    return front


def _print_outcome(data: dict[str, Any], diff: str | None, stale: list[StaleEntry],
                   pareto: bool, name: str) -> None:
    o = console.out
    for s in stale:
        repl = ", ".join(s.replacement) or "removed"
        o.print(f"verify: {s.key!r} (expect: fail) no longer holds for "
                f"{', '.join(s.passing)}: {repl}")
    if diff is not None:
        o.print(diff or "(no change)", end="" if diff else "\n")
    if pareto:
        p = data["pareto"]
        o.print(f"Pareto front ({len(p['points'])} points, {p['x']} vs {p['y']}) written to "
                f"{p['plot']} (report: {', '.join(p['pages'])})")
    if "written" in data:
        o.print(f"wrote controllers.{name} (gains and design:) to {data['written']['spec']}")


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
