"""``ctrlcheck roa``: the certified region of attraction of one controller's nonlinear loop.

With ``--json`` prints the contract ``{"states", "candidate", "P", "level",
"certified_extent", "verdict", "arithmetic", "boxes", "time_s", ...}`` (see
``docs/roa.md``); otherwise a short summary on stdout. Exit codes: 0 the level
is certified, 1 refuted (unstable linearization or a counterexample next to
x*), 2 bad spec or usage, 3 inconclusive (work budget spent, or not applicable)
or the wall-clock limit ``--time-budget`` reached (an error naming it, no verdict).

The result depends on the work budget (``--max-boxes``, else the spec's
``max_boxes``, else `ctrlcheck.verify.roa_options.default_max_boxes`) only, never on the
machine's speed or load: ``--json --no-timing`` is byte-identical between runs.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any

import typer

from ctrlcheck.cli import console
from ctrlcheck.cli.common import handles_errors
from ctrlcheck.errors import UsageError
from ctrlcheck.spec import load_spec
from ctrlcheck.verify.result import Verdict


def register(app: typer.Typer) -> None:
    """Add ``roa``."""

    @app.command("roa")
    @handles_errors
    def roa_command(
        spec_path: Annotated[Path, typer.Argument(help="A plant spec (YAML).",
                                                  show_default=False)],
        controller: Annotated[str, typer.Option("--controller", help="Controller name.")],
        max_boxes: Annotated[int | None, typer.Option(
            "--max-boxes", help="Work budget: boxes the search evaluates over all levels "
            "(default: the spec's max_boxes option, else 2000000 up to 4 states and "
            "2000000·(4/n)⁴ for n states beyond). The result depends on this budget only, "
            "never on the machine's speed.")] = None,
        time_budget: Annotated[float | None, typer.Option(
            "--time-budget", help="Wall-clock limit in seconds for the whole command "
            "(loading the model included; default: the spec's time_budget option, else "
            "none). Reaching it ends the command with exit 3 and an error naming it, never "
            "with a different verdict.")] = None,
        json_out: Annotated[bool, typer.Option("--json", help="Print the certificate as "
                                               "JSON on stdout.")] = False,
        no_timing: Annotated[bool, typer.Option(
            "--no-timing", help="Leave the wall times (time_s, proof.search_s, "
            "proof.levels_tried[].s) out of the JSON, so it is byte-identical between "
            "runs.")] = False,
    ) -> None:
        """Certified region of attraction (V̇ < 0 on {V ≤ ρ}, proved rigorously) of a loop."""
        from ctrlcheck.verify.wallclock import WallClock

        clock = None if time_budget is None else \
            WallClock(_seconds(time_budget), what=f"--time-budget {time_budget:g} s")
        if max_boxes is not None:
            _boxes(max_boxes)
        spec = load_spec(spec_path)
        if controller not in spec.model.controllers:
            raise UsageError(f"--controller: {spec_path} has no controller {controller!r}; "
                             f"it has {sorted(spec.model.controllers) or 'none'}")
        code = _certify(spec, spec_path, controller, clock=clock, max_boxes=max_boxes,
                        json_out=json_out, no_timing=no_timing)
        raise typer.Exit(code=code)


def _seconds(v: float) -> float:
    """Validate ``--time-budget`` (a number of seconds > 0)."""
    if not (math.isfinite(v) and v > 0):
        raise UsageError(f"--time-budget: expected a number of seconds > 0 (got {v:g}); it is "
                         "a wall-clock limit (reaching it is an error, exit 3), leave it out "
                         "for none")
    return v


def _boxes(v: int) -> None:
    """Validate ``--max-boxes`` (a whole number from 1 to `MAX_BOXES_LIMIT`)."""
    from ctrlcheck.verify.roa_options import MAX_BOXES_LIMIT

    if not 1 <= v <= MAX_BOXES_LIMIT:
        raise UsageError(f"--max-boxes: expected a whole number of boxes from 1 to "
                         f"{MAX_BOXES_LIMIT} (got {v}); it is the work budget of the search")


def _certify(spec: Any, spec_path: Path, controller: str, *, clock: Any, max_boxes: int | None,
             json_out: bool, no_timing: bool) -> int:
    """Run the certificate, print it, and return the exit code."""
    from ctrlcheck.verify.registry import CheckContext
    from ctrlcheck.verify.roa import (
        NotApplicable,
        certificate_for,
        min_extent_of,
        options_for,
        result_of,
        spec_clock,
        without_timing,
    )

    ctx = CheckContext(spec, entries=[{"key": k, **e.model_dump()}
                                      for k, e in spec.model.verify.items()
                                      if k.startswith("roa")])
    opts = options_for(ctx, controller)
    if clock is None:
        clock = spec_clock(ctx, controller)
    if max_boxes is not None:
        opts["max_boxes"] = max_boxes
    try:
        cert = certificate_for(ctx, controller, opts, clock=clock)
    except NotApplicable as exc:
        if json_out:
            na: dict[str, Any] = {"states": [], "candidate": "quadratic", "P": [],
                                  "level": None, "certified_extent": {},
                                  "verdict": "inconclusive", "arithmetic": None, "boxes": 0,
                                  "time_s": 0.0, "reason": f"not applicable: {exc}"}
            console.print_json(without_timing(na)[0] if no_timing else na)
        else:
            console.err.print(f"roa.{controller}: not applicable: {exc}")
        return 3
    d = cert.to_dict()
    # with the spec's min_extent, reaching it is the verdict (as in `verify`)
    me = min_extent_of(ctx, controller, opts)
    verdict = result_of(cert, f"roa.{controller}.certified", me).verdict
    if me is not None:
        d["min_extent"] = me
        d["min_extent_met"] = verdict is Verdict.PASS
    if json_out:
        console.print_json(without_timing(d)[0] if no_timing else d)
    else:
        _summary(spec_path, controller, d)
    return {Verdict.PASS: 0, Verdict.FAIL: 1, Verdict.INCONCLUSIVE: 3}[verdict]


def _summary(spec_path: Path, controller: str, d: dict[str, Any]) -> None:
    """Print the human summary (stdout) and the reason (stderr)."""
    out = console.out
    out.print(f"{spec_path}: roa.{controller}.certified: {d['verdict']}")
    out.print(f"  level ρ = {d['level']:.6g} (refuted at "
              f"{d['level_refuted'] if d['level_refuted'] is not None else '—'})")
    for s, v in d["certified_extent"].items():
        deg = d["certified_extent_deg"].get(s)
        extra = f" ({deg:.3f} deg)" if deg is not None else ""
        out.print(f"  {s}: ±{v:.6g} {d['units'][s]}{extra}")
    out.print(f"  boxes {d['boxes']} (budget {d['proof'].get('max_boxes', '—')}), "
              f"{d['time_s']:.1f} s; {d['arithmetic']}")
    console.err.print(f"roa.{controller}: {d['reason']}")
