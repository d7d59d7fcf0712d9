"""``ctrlcheck verify``: every check of every spec, for CI (exit code says pass/fail).

Output is made for CI logs (docs/ci.md): one line per spec the moment it is
done, in input order (with ``--jobs N`` the specs run in N worker processes and
a finished spec is printed as soon as every spec before it is printed), each
failed, unexpectedly passing or inconclusive check with its measured value,
bound, margin and equation, then the list of what failed and a summary.
"""

from __future__ import annotations

import os
import shlex
import sys
import time
from collections.abc import Generator
from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any

import typer

from ctrlcheck.cli import console
from ctrlcheck.cli.common import atomic_write, handles_errors, printable
from ctrlcheck.cli.verify_run import EXIT_INTERNAL, SpecRun, run_one
from ctrlcheck.errors import SpecError, UsageError
from ctrlcheck.spec.load import iter_spec_files


class Format(StrEnum):
    """How problems are printed."""

    TEXT = "text"
    GITHUB = "github"


PathsArg = Annotated[list[Path], typer.Argument(help="Spec files or folders of specs.")]
JsonOutOpt = Annotated[Path | None, typer.Option(
    "--json", help="Write the JSON document here ('-' for stdout).")]
JunitOpt = Annotated[Path | None, typer.Option("--junit", help="Write JUnit XML here.")]
ReportOpt = Annotated[Path | None, typer.Option(
    "--report", help="Also write an HTML and Markdown report per spec here.")]
OnlyOpt = Annotated[list[str] | None, typer.Option(
    "--only", help="Run only checks whose id matches this glob (repeatable), "
    "e.g. 'model.*' or 'closed_loop.lqr.*'; a pattern matching no check is an "
    "error (exit 2).")]
JobsOpt = Annotated[int | None, typer.Option(
    "--jobs", "-j", min=1, help="Specs run in this many processes (default: the "
    "number of cores); output order stays the input order.")]
VerboseOpt = Annotated[bool, typer.Option(
    "--verbose", "-v", help="Print the full table of every spec.")]
QuietOpt = Annotated[bool, typer.Option(
    "--quiet", "-q", help="Print only the final list of problems and the summary.")]
ExitfirstOpt = Annotated[bool, typer.Option(
    "--exitfirst", "-x", help="Stop after the first spec that fails the run.")]
FormatOpt = Annotated[Format, typer.Option(
    "--format", help="'github': also emit GitHub Actions annotations at the spec line "
    "of each problem.")]
NoTimingOpt = Annotated[bool, typer.Option(
    "--no-timing", help="Leave the wall-time `timing` blocks out of the JSON document, "
    "so that the same specs give a byte-identical file (make demo uses it).")]


def register(app: typer.Typer) -> None:
    """Add ``verify``.

    Parameters
    ----------
    app
        The root typer application.
    """

    @app.command("verify")
    @handles_errors
    def verify_command(
        paths: PathsArg,
        json_out: JsonOutOpt = None,
        junit_out: JunitOpt = None,
        report_dir: ReportOpt = None,
        only: OnlyOpt = None,
        jobs: JobsOpt = None,
        verbose: VerboseOpt = False,
        quiet: QuietOpt = False,
        exitfirst: ExitfirstOpt = False,
        fmt: FormatOpt = Format.TEXT,
        no_timing: NoTimingOpt = False,
    ) -> None:
        """Run every check each spec declares (and the default checks of its kind)."""
        t0 = time.perf_counter()
        missing = [p for p in paths if not p.exists()]
        files = [] if missing else list(iter_spec_files(paths))
        if missing or not files:
            raise SpecError.single(", ".join(map(str, missing or paths)), (),
                                   "no such file or folder" if missing else "no spec files found")
        if report_dir is not None:
            from ctrlcheck.cli.commands.report import check_report_names

            check_report_names(files, report_dir)  # before anything runs (exit 2)
        patterns = tuple(only or ())
        if patterns:
            _check_patterns(patterns)
        command = " ".join(shlex.quote(a) for a in ["ctrlcheck", *sys.argv[1:]])
        from ctrlcheck.cli.app import DEBUG

        log = _Log(verbose=verbose, quiet=quiet, github=fmt is Format.GITHUB, debug=DEBUG,
                   tables=not (json_out is not None and str(json_out) == "-"))
        n_jobs = min(jobs or os.cpu_count() or 1, len(files))
        runs: list[SpecRun] = []
        results = _run_all(files, patterns, command, report_dir, n_jobs)
        try:
            for r in results:
                runs.append(r)
                log.spec(r)
                if exitfirst and _code([r]) != 0:
                    break
        finally:  # -x: cancel the specs not started yet (the pool shuts down now)
            results.close()
        records = [r.record for r in runs if r.record is not None]
        errors = [r.error_dict() for r in runs if r.error is not None]
        unmatched = [p for p in patterns if records and not any(
            _matches_any(o.result.check_id, p) for rec in records for o in rec.outcomes)]
        if unmatched:
            errors += [{"spec": "--only", "error": f"--only {p!r} matches no check of any spec",
                        "kind": "usage", "exit_code": 2} for p in unmatched]
        _write_outputs(records, errors, command=command, json_out=json_out,
                       junit_out=junit_out, elapsed=time.perf_counter() - t0,
                       no_timing=no_timing)
        if report_dir is not None:
            from ctrlcheck.cli.commands.report import write_index

            write_index(records, report_dir, errors=errors)
        log.summary(runs, unmatched, not_run=len(files) - len(runs),
                    elapsed=time.perf_counter() - t0)
        code = _code(runs, usage=bool(unmatched))
        if code:
            raise typer.Exit(code=code)


def _matches_any(check_id: str, pattern: str) -> bool:
    from ctrlcheck.verify.semantics import id_matches

    return id_matches(check_id, pattern)


def _check_patterns(patterns: tuple[str, ...]) -> None:
    """Reject (before running) an ``--only`` pattern that no check family can produce."""
    from ctrlcheck.pipeline import discover
    from ctrlcheck.verify.semantics import key_families

    fams = discover()
    bad = [p for p in patterns if not key_families(p, fams)]
    if bad:
        raise UsageError(f"--only {printable(bad[0])!r} matches no check: check ids start "
                         f"with {', '.join(f.name + '.' for f in fams)}")


def _run_all(files: list[Path], only: tuple[str, ...], command: str,
             report_dir: Path | None, jobs: int) -> Generator[SpecRun, None, None]:
    """Yield each spec's `SpecRun` in input order, as soon as it and all before it are done."""
    rdir = None if report_dir is None else str(report_dir)
    if jobs <= 1:
        for i, f in enumerate(files):
            yield run_one(i, str(f), only, command, rdir)
        return
    import multiprocessing
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    # one thread per worker: N workers already fill N cores, and BLAS / numba thread pools
    # on top only contend (measured: 63 s -> 49 s for specs/ with --jobs 2 on 2 cores);
    # the user's own settings win
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS",
                "NUMBA_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    ctxt = multiprocessing.get_context("forkserver")
    # the forkserver imports the pipeline once; each worker forks from it (copy-on-write)
    ctxt.set_forkserver_preload(["ctrlcheck.cli._preload"])
    done: dict[int, SpecRun] = {}
    nxt = 0
    with ProcessPoolExecutor(max_workers=jobs, mp_context=ctxt) as pool:
        futures = {pool.submit(run_one, i, str(f), only, command, rdir): i
                   for i, f in enumerate(files)}
        pending = set(futures)
        try:
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    i = futures[fut]
                    try:
                        done[i] = fut.result()
                    except BrokenProcessPool as exc:  # the worker died (killed, segfault)
                        done[i] = SpecRun(i, str(files[i]), kind="internal",
                                          exit_code=EXIT_INTERNAL,
                                          error=f"internal error: the worker process running "
                                          f"this spec died ({exc})")
                while nxt in done:
                    yield done.pop(nxt)
                    nxt += 1
        finally:  # -x stops early: do not wait for the rest
            pool.shutdown(wait=True, cancel_futures=True)


def _code(runs: list[SpecRun], *, usage: bool = False) -> int:
    """4 internal error, else 2 bad spec/usage, else 1 a check failed, else 3, else 0."""
    codes = {r.exit_code for r in runs if r.error is not None}
    codes |= {r.record.exit_code for r in runs if r.record is not None}
    if usage:
        codes.add(2)
    for c in (EXIT_INTERNAL, 2, 1, 3):
        if c in codes:
            return c
    return max(codes, default=0)


def _write_outputs(records: list[Any], errors: list[dict[str, Any]], *, command: str,
                   json_out: Path | None, junit_out: Path | None, elapsed: float,
                   no_timing: bool = False) -> None:
    """Write the JSON document and JUnit XML, always (atomically), whatever failed."""
    from ctrlcheck.report.documents import json_document, junit_xml

    if json_out is not None:
        doc = json_document(records, command=command, errors=errors)
        doc["timing"] = {"elapsed_s": round(elapsed, 3)}
        if no_timing:
            doc = _without_timing(doc)
        text = console.json_text(doc)
        if str(json_out) == "-":
            print(text)
        else:
            atomic_write(json_out, text + "\n")
    if junit_out is not None:
        atomic_write(junit_out, junit_xml(records, errors))


def _without_timing(doc: Any) -> Any:
    """``doc`` without its ``timing`` blocks (at every level)."""
    if isinstance(doc, dict):
        return {k: _without_timing(v) for k, v in doc.items() if k != "timing"}
    if isinstance(doc, list):
        return [_without_timing(v) for v in doc]
    return doc


def _gh(text: str, *, prop: bool = False) -> str:
    """Escape data (and property values) of a GitHub Actions workflow command."""
    text = text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
    if prop:
        text = text.replace(":", "%3A").replace(",", "%2C")
    return text


class _Log:
    """What ``verify`` prints: per-spec lines, problems, the final list and the summary."""

    def __init__(self, *, verbose: bool, quiet: bool, github: bool, debug: bool, tables: bool):
        self.verbose, self.quiet, self.github, self.debug = verbose, quiet, github, debug
        self.tables = tables
        self.problems: list[str] = []

    def _err(self, text: str) -> None:
        console.err.print(printable(text), soft_wrap=True)
        sys.stderr.flush()

    def _annotate(self, level: str, file: str, line: int | None, title: str, msg: str) -> None:
        if not self.github:
            return
        props = ([f"file={_gh(file, prop=True)}"] if file else []) + \
            ([f"line={line}"] if file and line else []) + \
            [f"title={_gh(printable(title), prop=True)}"]
        # workflow commands are read from stdout (stderr when stdout carries the JSON)
        print(f"::{level} {','.join(props)}::{_gh(printable(msg))}", flush=True,
              file=sys.stdout if self.tables else sys.stderr)

    def spec(self, r: SpecRun) -> None:
        """Everything about one finished spec."""
        if r.error is not None:
            label = "INTERNAL ERROR" if r.kind == "internal" else "ERROR"
            self.problems.append(f"{r.path}: {label}: {r.error.splitlines()[0]}")
            if not self.quiet:
                self._err(f"{label:<6} {r.path} ({r.duration_s:.1f} s)")
                self._err("  " + r.error.replace("\n", "\n  "))
                if r.traceback:
                    self._err("  " + (r.traceback.rstrip().replace("\n", "\n  ") if self.debug
                                      else "(run with --debug for the traceback)"))
            for file, line, msg in r.issues or [(r.path, None, r.error)]:
                self._annotate("error", file, line, f"ctrlcheck: {label.lower()}", msg)
            return
        from ctrlcheck.report.summary import result_text, shortfalls

        rec = r.record
        c = _counts(rec)
        verdict = {0: "ok", 1: "FAILED", 3: "INCONCLUSIVE"}.get(rec.exit_code, "FAILED")
        if not self.quiet:
            self._err(f"{verdict:<6} {r.path}: {_count_text(c, all_counts=False)} "
                      f"({rec.duration_s:.1f} s)")
            for text in shortfalls(rec.outcomes):
                self._err(f"  does not achieve: {text}")
        if self.verbose and self.tables:
            title = (f"{rec.spec_path} ({rec.spec_name}, sha256 {rec.spec_sha256[:12]}, "
                     f"{rec.duration_s:.2f} s)")
            console.out.print(console.results_table([o.result for o in rec.outcomes],
                                                    title=printable(title),
                                                    statuses=list(rec.outcomes)))
        for o in rec.outcomes:
            st = o.status.value
            if st not in ("failed", "xpass", "inconclusive"):
                continue
            res = o.result
            what = {"failed": "FAILED", "xpass": "XPASS", "inconclusive": "INCONCLUSIVE"}[st]
            msg = f"{result_text(res)} [{res.equation}]"
            if st == "xpass":
                msg += ("; was expected to fail and now passes: remove `expect: fail` from its "
                        "verify: entry")
            if "warnings" in res.details:
                msg += f"; warnings: {res.details['warnings']}"
            text = f"{what} {res.check_id}: {msg}"
            if st != "inconclusive":
                self.problems.append(f"{rec.spec_path}: {text}")
            if not self.quiet:
                self._err("  " + text)
            self._annotate("warning" if st == "inconclusive" else "error", rec.spec_path,
                           r.lines.get(res.check_id), f"{what} {res.check_id}", msg)

    def summary(self, runs: list[SpecRun], unmatched: list[str], *, not_run: int,
                elapsed: float) -> None:
        """Print the final list of problems and one summary line."""
        for p in unmatched:
            self.problems.append(f"--only {p!r} matches no check of any spec")
        if self.problems:
            self._err(f"{len(self.problems)} problem(s):")
            for p in self.problems:
                self._err("  " + p)
        total: dict[str, int] = {}
        for r in runs:
            if r.record is not None:
                for k, v in _counts(r.record).items():
                    total[k] = total.get(k, 0) + v
        errors = sum(r.kind != "internal" and r.error is not None for r in runs)
        internal = sum(r.kind == "internal" for r in runs)
        text = (f"{len(runs)} spec(s), {sum(total.values())} checks: {_count_text(total)}; "
                f"{errors} bad spec(s)")
        if internal:
            text += f", {internal} internal error(s)"
        if not_run:
            text += f"; {not_run} spec(s) not run (--exitfirst)"
        self._err(f"{text}; {elapsed:.1f} s")
        if self.github:
            self._annotate("notice", "", None, "ctrlcheck", text)


def _counts(rec: Any) -> dict[str, int]:
    """Per status, with passes and expected-inconclusive results apart (`summary.tally`)."""
    from ctrlcheck.report.summary import tally

    return tally(rec.outcomes)


def _count_text(c: dict[str, int], *, all_counts: bool = True) -> str:
    """``12 passed, 0 failed, ...`` (with ``all_counts=False`` only the non-zero ones)."""
    from ctrlcheck.report.summary import count_text

    return count_text(c, all_counts=all_counts)
