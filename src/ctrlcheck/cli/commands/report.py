"""``ctrlcheck report``: the document a reviewer reads (HTML and/or Markdown)."""

from __future__ import annotations

import shlex
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Annotated

import typer

from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write, handles_errors, printable
from ctrlcheck.errors import UsageError
from ctrlcheck.pipeline import RunOptions, RunRecord, run
from ctrlcheck.report.pareto import saved_figures
from ctrlcheck.report.render import (
    build_view,
    render_html,
    render_index,
    render_markdown,
    report_stem,
)
from ctrlcheck.report.summary import count_text, shortfalls, tally
from ctrlcheck.spec import iter_spec_files


def check_report_names(files: Sequence[Path], out: Path) -> None:
    """Refuse (exit 2) specs whose reports would overwrite each other in ``out``.

    A report is named after its spec file (``specs/arm.yaml`` -> ``arm.html``), so two
    spec files with the same name in different folders, or a spec named ``index``, clash.
    """
    seen: dict[str, Path] = {}
    clashes = []
    for f in files:
        stem = report_stem(f)
        if stem == "index":
            clashes.append(f"{f} would overwrite the run's index ({out / 'index.html'})")
        elif stem in seen and seen[stem] != f:
            clashes.append(f"{seen[stem]} and {f} would both write {out / stem}.html")
        seen.setdefault(stem, f)
    if clashes:
        raise UsageError("reports are named after their spec files: " + "; ".join(clashes)
                         + ". Rename one of the specs, or report them into separate folders "
                         "(--report DIR per folder)")


def write_reports(rec: RunRecord, out: Path, *, formats: tuple[str, ...]) -> list[Path]:
    """Render and write a run's reports atomically; returns the paths written."""
    if rec.spec is not None and rec.context is not None:  # fronts of `tune --pareto` in out/
        figs = rec.context.artifacts.setdefault("figures", [])
        figs += [f for f in saved_figures(rec.spec, out) if f not in figs]
    view = build_view(rec)
    stem = report_stem(rec.spec_path)
    written = []
    if "html" in formats:
        path = out / f"{stem}.html"
        atomic_write(path, render_html(rec, view).text)
        written.append(path)
    if "md" in formats:
        md = render_markdown(rec, view)
        for name, svg in md.files.items():
            atomic_write(out / name, svg)
        path = out / f"{stem}.md"
        atomic_write(path, md.text)
        written.append(path)
    return written


def write_index(records: Sequence[RunRecord], out: Path, *,
                errors: Sequence[Mapping[str, str]] = (),
                formats: tuple[str, ...] = ("html", "md")) -> list[Path]:
    """Write ``index.html`` / ``index.md`` (those in ``formats``): one row per spec of the run."""
    html, md = render_index(records, errors=errors, formats=formats)
    written = []
    for fmt, text in (("html", html), ("md", md)):
        if fmt in formats:
            atomic_write(out / f"index.{fmt}", text)
            written.append(out / f"index.{fmt}")
    return written


def register(app: typer.Typer) -> None:
    """Add ``report``."""

    @app.command("report")
    @handles_errors
    def report_command(
        paths: Annotated[list[Path], typer.Argument(help="Spec files or folders.")],
        fmt: Annotated[str, typer.Option("--format", help="html, md or both.")] = "both",
        out: Annotated[Path, typer.Option("--out", help="Output folder.")] = Path("reports"),
    ) -> None:
        """Write a standalone HTML report (inline SVG plots) and/or a Markdown report per spec.

        Reports are named after the spec files (specs/arm.yaml -> reports/arm.html); with more
        than one spec an index.html / index.md lists them all.
        """
        formats = {"html": ("html",), "md": ("md",), "both": ("html", "md")}.get(fmt)
        if formats is None:
            raise UsageError(f"--format must be html, md or both; found {fmt!r}")
        command = " ".join(shlex.quote(a) for a in ["ctrlcheck", *sys.argv[1:]])
        files = list(iter_spec_files(paths))
        check_report_names(files, out)
        records = []
        for f in files:
            rec = run(f, RunOptions(command=command))
            records.append(rec)
            for p in write_reports(rec, out, formats=formats):
                print(p)
            console.err.print(printable(f"{f}: {count_text(tally(rec.outcomes))}"))
            for text in shortfalls(rec.outcomes):
                console.err.print(printable(f"  does not achieve: {text}"))
        if len(records) > 1:
            for p in write_index(records, out, formats=formats):
                print(p)
