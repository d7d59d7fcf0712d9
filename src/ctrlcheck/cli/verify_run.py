"""Running one spec for ``ctrlcheck verify``, in this process or in a worker process.

`run_one` never raises: whatever happens inside a spec becomes that spec's
`SpecRun` (a `PkgError` is a bad spec or a solver error with its own exit code,
anything else an internal error, exit 4, with its traceback), so one spec's
crash never loses the run. A `SpecRun` is small and picklable: the run record
without its spec and context, the spec line of every check (for GitHub
annotations) and, for an error, its located issues.
"""

from __future__ import annotations

import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

#: exit code of an internal error (an unexpected exception: a bug), see docs/ci.md
EXIT_INTERNAL = 4

@dataclass
class SpecRun:
    """The outcome of one spec: a record, or an error with its kind and exit code."""

    index: int
    path: str
    record: Any = None  # ctrlcheck.verify.outcome.RunRecord without spec/context
    error: str | None = None
    kind: str | None = None  # "spec" (PkgError) or "internal" (anything else)
    exit_code: int = 0
    traceback: str | None = None
    #: (file, line, message) of every issue of a spec error
    issues: list[tuple[str, int | None, str]] = field(default_factory=list)
    #: spec line of each check id (the verify: entry, else its controller, else the plant)
    lines: dict[str, int] = field(default_factory=dict)
    duration_s: float = 0.0
    reports: list[str] = field(default_factory=list)

    def error_dict(self) -> dict[str, Any]:
        """Return the JSON / JUnit form of an error."""
        d: dict[str, Any] = {"spec": self.path, "error": self.error or "", "kind": self.kind,
                             "exit_code": self.exit_code}
        if self.traceback:
            d["traceback"] = self.traceback
        return d


def run_one(index: int, path: str, only: tuple[str, ...], command: str,
            report_dir: str | None = None) -> SpecRun:
    """Run every check of one spec; never raises (see the module docstring)."""
    t0 = time.perf_counter()
    out = SpecRun(index, path)
    try:
        from ctrlcheck.errors import PkgError, SpecError
        from ctrlcheck.pipeline import RunOptions, run

        try:
            rec = run(path, RunOptions(only=only, command=command))
            out.lines = _lines(rec)
            if report_dir is not None:
                from ctrlcheck.cli.commands.report import write_reports

                out.reports = [str(p) for p in write_reports(rec, Path(report_dir),
                                                             formats=("html", "md"))]
            rec.spec = None  # neither is needed (nor picklable) in the parent process
            rec.context = None
            out.record = rec
        except PkgError as exc:
            out.error, out.kind, out.exit_code = str(exc), "spec", exc.exit_code
            if isinstance(exc, SpecError):
                out.issues = [(i.file, i.line, str(i)) for i in exc.issues]
    except Exception as exc:  # a bug: this spec's error, the other specs still run
        out.error = f"internal error: {type(exc).__name__}: {exc}"
        out.kind, out.exit_code = "internal", EXIT_INTERNAL
        out.traceback = "".join(traceback.format_exception(exc))
    out.duration_s = time.perf_counter() - t0
    return out


def _lines(rec: Any) -> dict[str, int]:
    """Spec line of each check: its ``verify:`` entry, else its controller, else the plant."""
    from ctrlcheck.verify.semantics import PER_CONTROLLER, id_matches

    spec = rec.spec
    out: dict[str, int] = {}
    for o in rec.outcomes:
        cid = o.result.check_id
        path: tuple[Any, ...] = ("plant",)
        keys = [k for k in spec.model.verify if id_matches(cid, k)]
        parts = cid.split(".")
        if keys:
            path = ("verify", keys[-1])
        elif len(parts) > 2 and parts[0] in PER_CONTROLLER and \
                parts[1] in spec.model.controllers:
            path = ("controllers", parts[1])
        line = spec.issue(path, "").line
        out[cid] = line or 1
    return out
