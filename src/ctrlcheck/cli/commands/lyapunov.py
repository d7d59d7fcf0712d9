"""``ctrlcheck lyapunov``: the Lyapunov certificates of one controller, alone.

Prints the results as a table, or with ``--json`` as
``{"results": [CheckResult.to_dict(), ...]}``; each result's ``details`` carry
``P``, ``A_cl``, ``decay_rate``, ``solver``, ``status`` and ``recheck`` so that
the certificate can be re-checked with numpy alone. Exit codes: 0 every
certificate passes, 1 one failed (a direct test: an unstable eigenvalue, a
diverging simulation), 2 bad spec or usage, 3 inconclusive.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ctrlcheck.cli import console
from ctrlcheck.cli.common import handles_errors
from ctrlcheck.errors import UsageError
from ctrlcheck.spec import load_spec
from ctrlcheck.verify.result import Verdict, worst


def register(app: typer.Typer) -> None:
    """Add ``lyapunov``."""

    @app.command("lyapunov")
    @handles_errors
    def lyapunov_command(
        spec_path: Annotated[Path, typer.Argument(help="A plant spec (YAML).",
                                                  show_default=False)],
        controller: Annotated[str | None, typer.Option(
            "--controller", help="Controller name (default: every controller with a closed "
            "loop).")] = None,
        json_out: Annotated[bool, typer.Option(
            "--json", help="Print {\"results\": [...]} as JSON on stdout.")] = False,
    ) -> None:
        """Lyapunov certificates (SDP + numpy re-check) of a controller's closed loop."""
        from ctrlcheck.simulate.ellipsoid_checks import ellipsoid_simulations
        from ctrlcheck.spec.schema import StateFeedback
        from ctrlcheck.verify.lyapunov import check_lyapunov
        from ctrlcheck.verify.registry import CheckContext

        spec = load_spec(spec_path)
        ctrls = spec.model.controllers
        if controller is not None and controller not in ctrls:
            raise UsageError(f"--controller: {spec_path} has no controller {controller!r}; "
                             f"it has {sorted(ctrls) or 'none'}")
        names = [controller] if controller else [
            n for n, c in ctrls.items()
            if not (isinstance(c, StateFeedback) and c.K is None)
            and (isinstance(c, StateFeedback) or spec.model.plant.kind != "linear")]
        if not names:
            raise UsageError(f"{spec_path} has no controller with a closed loop (a "
                             "state_feedback with K, or a pd/pid/pid_tanh on a mechanical "
                             "plant); add one or run `ctrlcheck tune`")
        c = ctrls[names[0]]
        if controller and isinstance(c, StateFeedback) and c.K is None:
            raise UsageError(f"--controller {controller}: the controller has no gain K yet; "
                             "run `ctrlcheck tune` first")
        ctx = CheckContext(spec, entries=[{"key": k, **e.model_dump()}
                                          for k, e in spec.model.verify.items()
                                          if k.startswith("lyapunov")])
        results = []
        for name in names:
            results += check_lyapunov(ctx, name) + ellipsoid_simulations(ctx, name)
        if json_out:
            console.print_json({"results": [r.to_dict() for r in results]})
        else:
            console.out.print(console.results_table(
                results, title=f"{spec_path}: Lyapunov certificates"))
            for r in results:
                d = r.details
                extra = []
                if "solver" in d:
                    extra.append(f"solver {d['solver']} ({d.get('status')}, "
                                 f"{1e3 * float(d.get('solve_time') or 0):.1f} ms)")
                if "binding_vertex" in d:
                    extra.append(f"binding vertex {d['binding_vertex']}")
                if d.get("worst_sampled_decay_rate") is not None:
                    extra.append(f"worst sampled decay rate {d['worst_sampled_decay_rate']:.4g}")
                if "certified_error_deg" in d:
                    errs = d["certified_error_deg"]
                    text = ", ".join(f"{k} {v:.3g}" for k, v in errs.items()) \
                        if isinstance(errs, dict) else str(errs)
                    extra.append(f"certified |q̃| (deg, linearized loop): {text}")
                elif "tilt_deg" in d:
                    extra.append(f"certified tilt {d['tilt_deg']:.3g} deg")
                if "diverged" in d:
                    extra.append(f"{d['diverged']} of {d.get('samples', 0) + len(d['runs'])} "
                                 "runs diverged")
                if "reason" in d:
                    extra.append(str(d["reason"]))
                if extra:
                    console.err.print(f"{r.check_id}: " + "; ".join(extra))
        v = worst(results)
        raise typer.Exit(code={Verdict.PASS: 0, Verdict.FAIL: 1, Verdict.INCONCLUSIVE: 3}[v])
