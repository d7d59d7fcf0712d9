"""``ctrlcheck sweep``: Monte Carlo robustness of a controller over the spec's uncertainty."""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write, handles_errors
from ctrlcheck.errors import UsageError

SpecArg = Annotated[Path, typer.Argument(help="A plant spec (YAML) with a `task:`.",
                                         show_default=False)]


class _Bar:
    """Rich progress bar on stderr (only on a terminal): running success rate, time left."""

    def __init__(self, enabled: bool):
        self.progress: Any = None
        self.task: Any = None
        if not enabled:
            return
        from rich.console import Console
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        self.progress = Progress(TextColumn("sweep"), BarColumn(), MofNCompleteColumn(),
                                 TextColumn("{task.fields[rate]}"), TimeElapsedColumn(),
                                 TextColumn("left"), TimeRemainingColumn(),
                                 console=Console(stderr=True), transient=True)

    def __enter__(self) -> _Bar:
        if self.progress is not None:
            self.progress.start()
            self.task = self.progress.add_task("sweep", total=None, rate="")
        return self

    def __exit__(self, *exc: object) -> None:
        if self.progress is not None:
            self.progress.stop()

    def __call__(self, done: int, total: int, passed: int) -> None:
        if self.progress is not None:
            self.progress.update(self.task, completed=done, total=total,
                                 rate=f"success {passed / max(done, 1):.2%}")


def _ranges(text: str | None, spec: Any) -> dict[str, tuple[float, float]] | None:
    """``--spread 10%``: every ranged parameter ±that fraction of its nominal value."""
    if not text:
        return None
    t = text.strip().rstrip("%")
    try:
        frac = float(t) / (100.0 if text.strip().endswith("%") else 1.0)
    except ValueError:
        raise UsageError(f"--spread: expected a fraction or a percentage such as 10%; found "
                         f"{text!r}") from None
    if not 0 <= frac < 1:
        raise UsageError(f"--spread must be in [0, 100 %); found {text!r}")
    out = {}
    for name in spec.ranges:
        v = spec.nominal[name]
        lo, hi = sorted((v * (1 - frac), v * (1 + frac)))
        out[name] = (lo, hi)
    return out


def register(app: typer.Typer) -> None:
    """Add ``sweep`` to ``app``."""

    @app.command("sweep")
    @handles_errors
    def sweep_command(
        spec_path: SpecArg,
        controller: Annotated[str | None, typer.Option(
            "--controller", help="Controller name (default: the spec's only one).")] = None,
        samples: Annotated[int, typer.Option("--samples", help="Number of samples.")] = 1000,
        seed: Annotated[int, typer.Option("--seed", help="Seed of the per-sample random "
                                          "streams (SeedSequence(seed).spawn).")] = 0,
        scheduler: Annotated[str, typer.Option(
            "--scheduler", help="threads, processes (a LocalCluster on 127.0.0.1), a Dask "
            "scheduler address tcp://host:8786, or auto (threads below 20000 samples).")
        ] = "auto",
        connect_timeout: Annotated[float, typer.Option(
            "--connect-timeout", help="Seconds to wait for a Dask scheduler to answer "
            "(then exit 2).")] = 10.0,
        worker_timeout: Annotated[float, typer.Option(
            "--worker-timeout", help="Seconds a Dask scheduler may have no worker, at the "
            "start or after all left (then exit 2).")] = 60.0,
        chunk: Annotated[int | None, typer.Option(
            "--chunk", help="Samples per task (default: up to 2000).")] = None,
        workers: Annotated[int | None, typer.Option(
            "--workers", help="Threads or local worker processes (default: CPUs).")] = None,
        duration: Annotated[float | None, typer.Option(
            "--duration", help="Seconds (default: the task's duration).")] = None,
        spread: Annotated[str | None, typer.Option(
            "--spread", help="Replace the spec's ranges by ±this around nominal, e.g. 10%.")
        ] = None,
        linear: Annotated[bool, typer.Option(
            "--linear/--no-linear", help="Check the linear certificate (closed-loop "
            "eigenvalues at the sample's parameters) of a state feedback.")] = True,
        out: Annotated[Path | None, typer.Option(
            "--out", help="Write <spec>-<controller>-sweep.csv, .json and SVG figures here.")
        ] = None,
        as_json: Annotated[bool, typer.Option("--json", help="Print the JSON summary.")
                           ] = False,
    ) -> None:
        """Monte Carlo sweep: success rate (Wilson 95 % interval), worst samples, influence."""
        from ctrlcheck.model import derive_plant
        from ctrlcheck.spec import load_spec
        from ctrlcheck.sweep import run_sweep
        from ctrlcheck.sweep.engine import check_scheduler

        # a malformed address or timeout is reported before the model is derived
        check_scheduler(scheduler, connect_timeout=connect_timeout,
                        worker_timeout=worker_timeout)
        spec = load_spec(spec_path)
        plant = derive_plant(spec)
        if controller is None:
            from ctrlcheck.cli.common import default_controller

            controller = default_controller(spec)
        bar = _Bar(sys.stderr.isatty())
        with bar:
            res = run_sweep(spec, plant, controller, samples=samples, seed=seed,
                            scheduler=scheduler, chunk=chunk, workers=workers,
                            ranges=_ranges(spread, spec), duration=duration, linear=linear,
                            progress=bar, connect_timeout=connect_timeout,
                            worker_timeout=worker_timeout)
        summary = res.summary()
        if out is not None:
            t0 = time.perf_counter()
            from ctrlcheck.sweep.plots import histograms, scatter

            stem = f"{spec.name}-{controller}-sweep"
            atomic_write(out / f"{stem}.csv", res.to_csv())
            atomic_write(out / f"{stem}-histograms.svg", histograms(res))
            atomic_write(out / f"{stem}-scatter.svg", scatter(res))
            summary["timing"]["write_s"] = round(time.perf_counter() - t0, 4)
            atomic_write(out / f"{stem}.json", json.dumps(
                summary, indent=2, allow_nan=False, ensure_ascii=False) + "\n")
        if as_json:
            console.print_json(summary)
        else:
            _print(summary)
        raise typer.Exit(code=_exit_code(summary))


def _exit_code(summary: dict[str, Any]) -> int:
    """0 every sample passed; 1 a sample that ran failed; 3 only missing samples kept a pass."""
    if summary["passed"] == summary["samples"]:
        return 0
    missing = summary["samples"] - summary["completed"]
    if missing:
        console.err.print(f"{summary['spec']}: {missing} of {summary['requested']} sample(s) "
                          "did not run (their Dask workers were lost beyond the retries): "
                          + "; ".join(f"{m['start']}..{m['stop'] - 1}: {m['reason']}"
                                      for m in summary["missing"][:5])
                          + "; they count as failing, and the sweep is not a pass")
    return 1 if summary["passed"] < summary["completed"] else 3


def _f(x: float | None, d: int = 4) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{x:.{d}g}"


def _print(s: dict[str, Any]) -> None:
    o = console.out
    lo, hi = s["ci95"]
    o.print(f"{s['spec']}: {s['controller']}, {s['samples']} samples (seed {s['seed']}): "
            f"{s['passed']} meet every requirement, success rate {s['success_rate']:.4%} "
            f"(Wilson 95 %: [{lo:.4%}, {hi:.4%}])")
    t = Table(title="per requirement")
    for col in ("requirement", "bound", "passed", "rate", "95 % interval"):
        t.add_column(col, justify="left" if col == "requirement" else "right")
    for cid, r in s["requirements"].items():
        t.add_row(cid, f"{r['sense']} {_f(r['bound'])}" if r["bound"] is not None
                  else "default", str(r["passed"]), f"{r['success_rate']:.4%}",
                  f"[{r['ci95'][0]:.4%}, {r['ci95'][1]:.4%}]")
    o.print(t)
    t = Table(title="worst samples")
    for col in ("sample", "requirement", "margin", "values"):
        t.add_column(col, overflow="fold")
    for w in s["worst"][:5]:
        t.add_row(str(w["sample"]), w["check_id"], _f(w["margin"]),
                  ", ".join(f"{k}={v:.4g}" for k, v in w["parameters"].items()))
    o.print(t)
    inf = s["influence"]
    o.print("influence (Spearman ρ with the worst margin): "
            + ", ".join(f"{k} {v:+.3f}" for k, v in sorted(inf.items(),
                                                           key=lambda kv: -abs(kv[1]))))
    tm = s["timing"]
    o.print(f"{tm['scheduler']}, {tm['workers']} worker(s), {tm['chunks']} chunk(s) of "
            f"≤ {tm['chunk_size']}: {tm['wall_s']:.3g} s ({_f(tm['samples_per_s'])} samples/s; "
            f"startup {tm['startup_s']:.3g} s, scheduling overhead "
            f"{tm['scheduling_overhead_s']:.3g} s)")
