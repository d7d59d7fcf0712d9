"""``ctrlcheck verify``: every check of every spec, for CI (exit code says pass/fail)."""

from __future__ import annotations

import json
import shlex
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write, handles_errors
from ctrlcheck.errors import PkgError, SpecError
from ctrlcheck.pipeline import RunOptions, RunRecord, Status, run
from ctrlcheck.report.documents import json_document, junit_xml, overall_exit_code
from ctrlcheck.spec import iter_spec_files


def register(app: typer.Typer) -> None:
    """Add ``verify``."""

    @app.command("verify")
    @handles_errors
    def verify_command(
        paths: Annotated[list[Path], typer.Argument(help="Spec files or folders of specs.")],
        json_out: Annotated[Path | None, typer.Option(
            "--json", help="Write the JSON document here ('-' for stdout).")] = None,
        junit_out: Annotated[Path | None, typer.Option(
            "--junit", help="Write JUnit XML here.")] = None,
        report_dir: Annotated[Path | None, typer.Option(
            "--report", help="Also write an HTML and Markdown report per spec here.")] = None,
        only: Annotated[list[str] | None, typer.Option(
            "--only", help="Run only checks whose id matches this glob (repeatable), "
            "e.g. 'model.*' or 'closed_loop.lqr.*'.")] = None,
    ) -> None:
        """Run every check each spec declares (and the default checks of its kind)."""
        files = list(iter_spec_files(paths))
        missing = [p for p in paths if not p.exists()]
        if missing or not files:
            raise SpecError.single(", ".join(map(str, missing or paths)), (),
                                   "no such file or folder" if missing else "no spec files found")
        if report_dir is not None:
            from ctrlcheck.cli.commands.report import check_report_names

            check_report_names(files, report_dir)  # before anything runs (exit 2)
        command = " ".join(shlex.quote(a) for a in ["ctrlcheck", *sys.argv[1:]])
        records: list[RunRecord] = []
        errors: list[dict[str, str]] = []
        with Progress(TextColumn("{task.description}"), BarColumn(), TimeElapsedColumn(),
                      console=console.err, transient=True,
                      disable=not console.err.is_terminal) as progress:
            task = progress.add_task("verifying", total=len(files))

            def tick(text: str, i: int, n: int) -> None:
                progress.update(task, description=text)

            for f in files:
                try:
                    rec = run(f, RunOptions(only=tuple(only or ()), command=command,
                                            progress=tick))
                except PkgError as exc:
                    console.err.print(f"error: {exc}".replace("\n", "\n       "))
                    errors.append({"spec": str(f), "error": str(exc)})
                    progress.advance(task)
                    continue
                records.append(rec)
                progress.advance(task)
        doc = json_document(records, command=command, errors=errors)
        to_stdout_json = json_out is not None and str(json_out) == "-"
        if not to_stdout_json:
            for rec in records:
                title = (f"{rec.spec_path} ({rec.spec_name}, sha256 {rec.spec_sha256[:12]}, "
                         f"{rec.duration_s:.2f} s)")
                console.out.print(console.results_table([o.result for o in rec.outcomes],
                                                        title=title,
                                                        statuses=[o for o in rec.outcomes]))
                for o in rec.outcomes:
                    if o.status is Status.XPASS:
                        console.err.print(f"{rec.spec_path}: {o.result.check_id} was expected "
                                          "to fail and now passes: remove `expect: fail` from "
                                          "its verify: entry")
                    elif o.status is Status.FAILED:
                        console.err.print(f"{rec.spec_path}: FAILED {o.result.check_id}: "
                                          f"measured {console.fmt(o.result.measured)} "
                                          f"{o.result.sense} {console.fmt(o.result.bound)} "
                                          f"[{o.result.equation}]")
            c = {s: sum(r.counts()[s] for r in records) for s in records[0].counts()} \
                if records else {}
            console.err.print(
                f"{len(records)} spec(s), {sum(c.values())} checks: {c.get('ok', 0)} ok, "
                f"{c.get('failed', 0)} failed, {c.get('xfail', 0)} documented failures, "
                f"{c.get('xpass', 0)} documented failures now passing, "
                f"{c.get('inconclusive', 0)} inconclusive; {len(errors)} bad spec(s)")
        if json_out is not None:
            from ctrlcheck.verify.result import _jsonable

            text = json.dumps(_jsonable(doc), indent=2, allow_nan=False, default=_default)
            if to_stdout_json:
                print(text)
            else:
                atomic_write(json_out, text + "\n")
        if junit_out is not None:
            atomic_write(junit_out, junit_xml(records, errors))
        if report_dir is not None:
            from ctrlcheck.cli.commands.report import write_index, write_reports

            for rec in records:
                write_reports(rec, report_dir, formats=("html", "md"))
            write_index(records, report_dir, errors=errors)
        code = overall_exit_code(records, errors)
        if code:
            raise typer.Exit(code=code)


def _default(o: object) -> object:
    import numpy as np

    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(type(o).__name__)
