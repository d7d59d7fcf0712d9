"""``ctrlcheck simulate``: the nonlinear closed loop of a spec's controller on its task."""

from __future__ import annotations

import math
from dataclasses import dataclass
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


ControllerOpt = Annotated[str | None, typer.Option(
    "--controller", help="Controller name (default: the spec's only one).")]
DurationOpt = Annotated[float | None, typer.Option(
    "--duration", help="Seconds (default: the task's duration, else 10).")]
InitialOpt = Annotated[str | None, typer.Option(
    "--initial", help="Initial coordinates, e.g. 'delta=5 deg' (default: the task).")]
TargetOpt = Annotated[str | None, typer.Option(
    "--target", help="Constant targets, e.g. 'q1=45 deg,q2=pi/2'.")]
SampleTimeOpt = Annotated[float | None, typer.Option(
    "--sample-time", help="Controller period in s (default: the controller's).")]
FrictionOpt = Annotated[str, typer.Option(
    "--friction", help="full (viscous, Coulomb, stiction), viscous or none.")]
VelocityOpt = Annotated[str, typer.Option(
    "--velocity", help="Velocity the controller sees: true, difference or filtered "
    "(difference through a 2nd-order low-pass).")]
CutoffOpt = Annotated[float, typer.Option(
    "--cutoff-hz", help="Cutoff of the velocity filter.")]
EncoderOpt = Annotated[str | None, typer.Option(
    "--encoder-counts", help="Counts per revolution, one or one per coordinate "
    "(Pérez Méndez 2022, Tabla 4.1: '1024000,1024000,655360').")]
DelayOpt = Annotated[bool, typer.Option(
    "--delay", help="Apply each command one sample late.")]
TolOpt = Annotated[float, typer.Option(
    "--tol", help="Position accuracy for the step-halving search (rad or m).")]
SubstepsOpt = Annotated[int | None, typer.Option(
    "--substeps", help="Fixed RK4 substeps per sample (skips the search).")]
BatchOpt = Annotated[int | None, typer.Option(
    "--batch", help="Run N simulations with parameters sampled over the spec's "
    "ranges and print the spread of the indices.")]
SeedOpt = Annotated[int, typer.Option("--seed", help="Seed of --batch sampling.")]
CsvOpt = Annotated[Path | None, typer.Option("--csv", help="Write the samples as CSV.")]
PlotOpt = Annotated[Path | None, typer.Option(
    "--plot", help="Write q̃(t), q̇(t), u(t) as SVG.")]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print JSON to stdout.")]


@dataclass(frozen=True)
class SimulateOptions:
    """The options of ``ctrlcheck simulate`` (see its ``--help``; names as in the command)."""

    controller: str | None = None
    duration: float | None = None
    initial: str | None = None
    target: str | None = None
    sample_time: float | None = None
    friction: str = "full"
    velocity: str = "true"
    cutoff_hz: float = 50.0
    encoder_counts: str | None = None
    delay: bool = False
    tol: float = 1e-6
    substeps: int | None = None
    batch: int | None = None
    seed: int = 0
    csv: Path | None = None
    plot: Path | None = None
    as_json: bool = False


def register(app: typer.Typer) -> None:
    """Add ``simulate`` to ``app``.

    Parameters
    ----------
    app
        The root typer application.
    """

    @app.command("simulate")
    @handles_errors
    def simulate_command(
        spec_path: SpecArg,
        controller: ControllerOpt = None,
        duration: DurationOpt = None,
        initial: InitialOpt = None,
        target: TargetOpt = None,
        sample_time: SampleTimeOpt = None,
        friction: FrictionOpt = "full",
        velocity: VelocityOpt = "true",
        cutoff_hz: CutoffOpt = 50.0,
        encoder_counts: EncoderOpt = None,
        delay: DelayOpt = False,
        tol: TolOpt = 1e-6,
        substeps: SubstepsOpt = None,
        batch: BatchOpt = None,
        seed: SeedOpt = 0,
        csv: CsvOpt = None,
        plot: PlotOpt = None,
        as_json: JsonOpt = False,
    ) -> None:
        """Simulate the nonlinear plant with a sampled controller; print the indices."""
        run_simulate(spec_path, SimulateOptions(
            controller=controller, duration=duration, initial=initial, target=target,
            sample_time=sample_time, friction=friction, velocity=velocity, cutoff_hz=cutoff_hz,
            encoder_counts=encoder_counts, delay=delay, tol=tol, substeps=substeps,
            batch=batch, seed=seed, csv=csv, plot=plot, as_json=as_json))


def run_simulate(spec_path: Path, opts: SimulateOptions) -> None:
    """Run ``ctrlcheck simulate``: one simulation of the task, or ``--batch`` of them.

    Parameters
    ----------
    spec_path
        The spec file.
    opts
        The command's options.

    Raises
    ------
    typer.Exit
        Code 1 when the run diverged, 3 when it is singular or inaccurate.
    """
    from ctrlcheck.simulate import Measurement, simulate

    spec = load_spec(spec_path)
    model = derive_plant(spec)
    name = opts.controller or default_controller(spec)
    meas = Measurement(encoder_counts=_counts(opts.encoder_counts),
                       velocity=_choice(opts.velocity, ("true", "difference", "filtered"),
                                        "--velocity"),  # type: ignore[arg-type]
                       cutoff_hz=opts.cutoff_hz, delay=opts.delay)
    fr = _choice(opts.friction, ("full", "viscous", "none"), "--friction")
    coords = (model.states if isinstance(model, LinearModel) else model.coordinates)
    init = parse_assignments(opts.initial, coords, option="--initial") if opts.initial else None
    tgt = parse_assignments(opts.target, coords, option="--target") if opts.target else None
    if opts.batch is not None:
        if isinstance(model, LinearModel):
            raise UsageError("--batch needs a mechanical plant")
        _run_batch(spec, model, name, opts, init=init, tgt=tgt, fr=fr, meas=meas)
        return
    traj = simulate(model, spec, name, duration=opts.duration, initial=init, target=tgt,
                    sample_time=opts.sample_time, substeps=opts.substeps, tol=opts.tol,
                    friction=fr, measurement=meas)  # type: ignore[arg-type]
    if opts.csv is not None:
        atomic_write(opts.csv, traj.to_csv())
    if opts.plot is not None:
        from ctrlcheck.simulate.plot import plot_svg

        atomic_write(opts.plot, plot_svg(traj))
    if opts.as_json:
        console.print_json(traj.to_dict())
    else:
        _print(traj)
    if traj.status.value == "diverged":
        raise typer.Exit(code=1)
    if traj.status.value in ("singular", "inaccurate"):
        # an inaccurate run (error estimate above its tolerance) decides nothing
        raise typer.Exit(code=3)


def _run_batch(spec: Any, model: Any, name: str, opts: SimulateOptions, *,
               init: Any, tgt: Any, fr: str, meas: Any) -> None:
    """``--batch N``: N runs over the parameters' ranges, the spread of each index."""
    from ctrlcheck.simulate import simulate_batch

    batch = opts.batch
    assert batch is not None
    if batch < 1:
        raise UsageError(f"--batch must be >= 1; found {batch}")
    res = simulate_batch(model, spec, name, count=batch, seed=opts.seed,
                         duration=opts.duration, initial=init, target=tgt,
                         sample_time=opts.sample_time, substeps=opts.substeps, tol=opts.tol,
                         friction=fr,  # type: ignore[arg-type]
                         measurement=meas)
    summary = res.summary()
    if opts.as_json:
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
