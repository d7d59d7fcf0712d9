"""``ctrlcheck simulate``: the nonlinear closed loop of a spec's controller on its task."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write, default_controller, handles_errors, parse_assignments
from ctrlcheck.errors import UsageError
from ctrlcheck.model import LinearModel, derive_plant
from ctrlcheck.spec import load_spec

SpecArg = Annotated[Path, typer.Argument(help="A plant spec (YAML).", show_default=False)]


def _counts(text: str | None) -> tuple[float, ...] | None:
    if not text:
        return None
    try:
        return tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise UsageError(f"--encoder-counts: expected numbers separated by commas (counts per "
                         f"revolution), found {text!r}") from None


def _choice(value: str, allowed: tuple[str, ...], option: str) -> str:
    if value not in allowed:
        raise UsageError(f"{option} must be one of {', '.join(allowed)}; found {value!r}")
    return value


def _fmt(x: float | None, digits: int = 4) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{x:.{digits}g}"


def register(app: typer.Typer) -> None:
    """Add ``simulate`` to ``app``."""

    @app.command("simulate")
    @handles_errors
    def simulate_command(
        spec_path: SpecArg,
        controller: Annotated[str | None, typer.Option(
            "--controller", help="Controller name (default: the spec's only one).")] = None,
        duration: Annotated[float | None, typer.Option(
            "--duration", help="Seconds (default: the task's duration, else 10).")] = None,
        initial: Annotated[str | None, typer.Option(
            "--initial", help="Initial coordinates, e.g. 'delta=5 deg' (default: the task).")
        ] = None,
        target: Annotated[str | None, typer.Option(
            "--target", help="Constant targets, e.g. 'q1=45 deg,q2=pi/2'.")] = None,
        sample_time: Annotated[float | None, typer.Option(
            "--sample-time", help="Controller period in s (default: the controller's).")
        ] = None,
        friction: Annotated[str, typer.Option(
            "--friction", help="full (viscous, Coulomb, stiction), viscous or none.")] = "full",
        velocity: Annotated[str, typer.Option(
            "--velocity", help="Velocity the controller sees: true, difference or filtered "
            "(difference through a 2nd-order low-pass).")] = "true",
        cutoff_hz: Annotated[float, typer.Option(
            "--cutoff-hz", help="Cutoff of the velocity filter.")] = 50.0,
        encoder_counts: Annotated[str | None, typer.Option(
            "--encoder-counts", help="Counts per revolution, one or one per coordinate "
            "(Pérez Méndez 2022, Tabla 4.1: '1024000,1024000,655360').")] = None,
        delay: Annotated[bool, typer.Option(
            "--delay", help="Apply each command one sample late.")] = False,
        tol: Annotated[float, typer.Option(
            "--tol", help="Position accuracy for the step-halving search (rad or m).")
        ] = 1e-6,
        substeps: Annotated[int | None, typer.Option(
            "--substeps", help="Fixed RK4 substeps per sample (skips the search).")] = None,
        batch: Annotated[int | None, typer.Option(
            "--batch", help="Run N simulations with parameters sampled over the spec's "
            "ranges and print the spread of the indices.")] = None,
        seed: Annotated[int, typer.Option("--seed", help="Seed of --batch sampling.")] = 0,
        csv: Annotated[Path | None, typer.Option("--csv", help="Write the samples as CSV.")
                       ] = None,
        plot: Annotated[Path | None, typer.Option(
            "--plot", help="Write q̃(t), q̇(t), u(t) as SVG.")] = None,
        as_json: Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")] = False,
    ) -> None:
        """Simulate the nonlinear plant with a sampled controller; print the indices."""
        from ctrlcheck.simulate import Measurement, simulate, simulate_batch

        spec = load_spec(spec_path)
        model = derive_plant(spec)
        name = controller or default_controller(spec)
        meas = Measurement(encoder_counts=_counts(encoder_counts),
                           velocity=_choice(velocity, ("true", "difference", "filtered"),
                                            "--velocity"),  # type: ignore[arg-type]
                           cutoff_hz=cutoff_hz, delay=delay)
        fr = _choice(friction, ("full", "viscous", "none"), "--friction")
        coords = (model.states if isinstance(model, LinearModel) else model.coordinates)
        init = parse_assignments(initial, coords, option="--initial") if initial else None
        tgt = parse_assignments(target, coords, option="--target") if target else None
        if batch is not None:
            if isinstance(model, LinearModel):
                raise UsageError("--batch needs a mechanical plant")
            if batch < 1:
                raise UsageError(f"--batch must be >= 1; found {batch}")
            res = simulate_batch(model, spec, name, count=batch, seed=seed, duration=duration,
                                 initial=init, target=tgt, sample_time=sample_time,
                                 substeps=substeps, tol=tol, friction=fr,  # type: ignore[arg-type]
                                 measurement=meas)
            summary = res.summary()
            if as_json:
                console.print_json(summary)
                return
            t = Table(title=f"{spec.name}: {name}, {res.count} runs over "
                      f"{', '.join(res.parameters)} ({res.simulate_s:.3g} s)")
            for col in ("index", "min", "median", "max", "not finite"):
                t.add_column(col, justify="right" if col != "index" else "left")
            rows: list[tuple[str, dict[str, Any]]] = [("L2 (rad)", summary["l2_rad"])]
            rows += [(f"settling {c} (s)", v) for c, v in summary["settling_time"].items()]
            rows += [(f"overshoot {c} (%)", v) for c, v in summary["overshoot"].items()]
            rows += [(f"peak {u}", v) for u, v in summary["peak_effort"].items()]
            if "peak_tilt_deg" in summary:
                rows.append(("peak tilt (deg)", summary["peak_tilt_deg"]))
            for label, st in rows:
                t.add_row(label, _fmt(st["min"]), _fmt(st["median"]), _fmt(st["max"]),
                          str(st["not_finite"]))
            console.out.print(t)
            console.out.print(f"{summary['ok']}/{res.count} runs completed"
                              + (f"; stayed up: {summary['stayed_up']}/{res.count}"
                                 if "stayed_up" in summary else ""))
            return
        traj = simulate(model, spec, name, duration=duration, initial=init, target=tgt,
                        sample_time=sample_time, substeps=substeps, tol=tol,
                        friction=fr, measurement=meas)  # type: ignore[arg-type]
        if csv is not None:
            atomic_write(csv, traj.to_csv())
        if plot is not None:
            from ctrlcheck.simulate.plot import plot_svg

            atomic_write(plot, plot_svg(traj))
        if as_json:
            console.print_json(traj.to_dict())
        else:
            _print(traj)
        if traj.status.value == "diverged":
            raise typer.Exit(code=1)
        if traj.status.value in ("singular", "inaccurate"):
            # an inaccurate run (error estimate above its tolerance) decides nothing
            raise typer.Exit(code=3)


def _print(traj: Any) -> None:
    o = console.out
    m = traj.metrics
    o.print(f"{traj.spec_name}: {traj.controller} — {traj.law}")
    o.print(f"  {traj.method}; error estimate {_fmt(traj.error_estimate, 3)} "
            f"(tolerance {traj.tolerance:g}); {traj.simulate_s * 1e3:.3g} ms; "
            f"status {traj.status.value}")
    for note in traj.notes:
        o.print(f"  note: {note}")
    deg = m.l2_deg is not None
    t = Table(title="per coordinate")
    for col in ("coordinate", "settling time (s)", "overshoot (%)",
                "steady-state error" + (" (deg)" if deg else ""), "final q̇"):
        t.add_column(col, justify="right" if col != "coordinate" else "left")
    for i, c in enumerate(traj.coordinates):
        sse = m.steady_state_error[i] * (180 / math.pi if deg else 1.0)
        t.add_row(c, _fmt(m.settling_time[i]), _fmt(m.overshoot[i]), _fmt(sse),
                  _fmt(float(traj.qd[-1, i])))
    o.print(t)
    if traj.inputs:
        t = Table(title="per input")
        for col in ("input", "peak", "RMS", "time in saturation (s)", "limit"):
            t.add_column(col, justify="right" if col != "input" else "left")
        for j, u in enumerate(traj.inputs):
            lim = float(traj.limits[j]) if j < len(traj.limits) else math.nan
            t.add_row(u, _fmt(m.peak_effort[j]), _fmt(m.rms_effort[j]),
                      _fmt(m.time_in_saturation[j]), _fmt(lim))
        o.print(t)
    line = f"L2 (Pérez Méndez 2022, eq. (4.2)) = {_fmt(m.l2_rad, 5)} rad"
    if deg:
        line += f" = {_fmt(m.l2_deg, 5)} deg"
    o.print(line + f" over T = {m.duration:g} s")
    if m.peak_tilt_deg is not None:
        o.print(f"peak tilt {_fmt(m.peak_tilt_deg)} deg, final {_fmt(m.final_tilt_deg)} deg: "
                f"{'stayed up' if m.stayed_up else 'FELL'}")
    if traj.constraint_residual:
        o.print(f"constraint residual max |γ| = {traj.constraint_residual:.3g}")
