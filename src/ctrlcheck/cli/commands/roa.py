"""``ctrlcheck roa``: the certified region of attraction of one controller's nonlinear loop.

With ``--json`` prints the contract ``{"states", "candidate", "P", "level",
"certified_extent", "verdict", "arithmetic", "boxes", "time_s", ...}`` (see
``docs/roa.md``); otherwise a short summary on stdout. Exit codes: 0 the level
is certified, 1 refuted (unstable linearization or a counterexample next to
x*), 2 bad spec or usage, 3 inconclusive (budget, or not applicable).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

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
        time_budget: Annotated[float | None, typer.Option(
            "--time-budget", help="Seconds for the whole command: loading the model, "
            "search and proof (default: the spec's option, else 60).")] = None,
        json_out: Annotated[bool, typer.Option("--json", help="Print the certificate as "
                                               "JSON on stdout.")] = False,
    ) -> None:
        """Certified region of attraction (V̇ < 0 on {V ≤ ρ}, proved rigorously) of a loop."""
        import time

        from ctrlcheck.verify.registry import CheckContext
        from ctrlcheck.verify.roa import (
            TIME_BUDGET,
            NotApplicable,
            certificate_for,
            min_extent_of,
            options_for,
            result_of,
        )

        started = time.monotonic()

        spec = load_spec(spec_path)
        if controller not in spec.model.controllers:
            raise UsageError(f"--controller: {spec_path} has no controller {controller!r}; "
                             f"it has {sorted(spec.model.controllers) or 'none'}")
        ctx = CheckContext(spec, entries=[{"key": k, **e.model_dump()}
                                          for k, e in spec.model.verify.items()
                                          if k.startswith("roa")])
        opts = options_for(ctx, controller)
        budget = time_budget if time_budget is not None else \
            float(opts.get("time_budget", TIME_BUDGET))
        # the budget covers the whole command: what loading the spec took is spent
        opts["time_budget"] = max(1.0, budget - (time.monotonic() - started))
        try:
            cert = certificate_for(ctx, controller, opts)
        except NotApplicable as exc:
            if json_out:
                console.print_json({"states": [], "candidate": "quadratic", "P": [],
                                    "level": None, "certified_extent": {},
                                    "verdict": "inconclusive", "arithmetic": None,
                                    "boxes": 0, "time_s": 0.0,
                                    "reason": f"not applicable: {exc}"})
            else:
                console.err.print(f"roa.{controller}: not applicable: {exc}")
            raise typer.Exit(code=3) from None
        d = cert.to_dict()
        # with the spec's min_extent, reaching it is the verdict (as in `verify`)
        me = min_extent_of(ctx, controller, opts)
        verdict = result_of(cert, f"roa.{controller}.certified", me).verdict
        if me is not None:
            d["min_extent"] = me
            d["min_extent_met"] = verdict is Verdict.PASS
        if json_out:
            console.print_json(d)
        else:
            out = console.out
            out.print(f"{spec_path}: roa.{controller}.certified: {d['verdict']}")
            out.print(f"  level ρ = {d['level']:.6g} (refuted at "
                      f"{d['level_refuted'] if d['level_refuted'] is not None else '—'})")
            for s, v in d["certified_extent"].items():
                deg = d["certified_extent_deg"].get(s)
                extra = f" ({deg:.3f} deg)" if deg is not None else ""
                out.print(f"  {s}: ±{v:.6g} {d['units'][s]}{extra}")
            out.print(f"  boxes {d['boxes']}, {d['time_s']:.1f} s; {d['arithmetic']}")
            console.err.print(f"roa.{controller}: {d['reason']}")
        raise typer.Exit(code={Verdict.PASS: 0, Verdict.FAIL: 1,
                               Verdict.INCONCLUSIVE: 3}[verdict])
