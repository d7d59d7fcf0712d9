"""The one module that calls every stage: spec -> model -> ... -> list of outcomes.

`run(spec_path, opts)` loads the spec, runs every registered check family that
applies (and those its ``verify:`` section names), applies the spec's
thresholds and expectations, and returns a `RunRecord` with everything a
report or a CI system needs: spec hash, tool and dependency versions, every
result with its expected and actual outcome.
"""

from __future__ import annotations

import dataclasses
import importlib
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ctrlcheck.errors import (
    LinearizationError,
    ModelError,
    PkgError,
    SolverError,
    SpecError,
    WallClockLimit,
)
from ctrlcheck.spec import Spec, load_spec
from ctrlcheck.verify.outcome import (
    Outcome,
    RunRecord,
    Status,
    apply_entries,
    apply_expectations,
    exit_code_of,
    id_matches,
    prefix_may_match,
    versions,
)
from ctrlcheck.verify.registry import CheckContext, FamilyInfo, families
from ctrlcheck.verify.result import RESULT_CREATED, CheckResult
from ctrlcheck.verify.semantics import loosened_thresholds, unmatched_keys, validate

__all__ = ["FAMILY_MODULES", "Outcome", "RunOptions", "RunRecord", "Status", "apply_expectations",
           "discover",
           "exit_code_of", "run", "versions"]

#: Every module that registers check families (`ctrlcheck.verify.registry.register`),
#: imported in this order by `discover`. The run order of the families is their
#: ``order`` (then name), not this order. A module with ``@register`` must be listed here
#: (tests/test_structure.py checks it); nothing else is imported to find families.
FAMILY_MODULES: tuple[str, ...] = (
    "ctrlcheck.verify.model_checks",     # model      (order 10)
    "ctrlcheck.verify.controllability",  # linear     (20)
    "ctrlcheck.verify.closed_loop",      # closed_loop (30)
    "ctrlcheck.verify.design_checks",    # design     (35)
    "ctrlcheck.verify.pid_conditions",   # pid        (40)
    "ctrlcheck.verify.lyapunov.family",  # lyapunov   (60)
    "ctrlcheck.verify.roa",              # roa        (70)
    "ctrlcheck.simulate.ellipsoid_checks",  # lyapunov_simulated (61)
    "ctrlcheck.simulate.checks",         # simulate   (80)
    "ctrlcheck.simulate.roa_checks",     # roa_simulated (85)
    "ctrlcheck.sweep.family",            # montecarlo (90)
    "ctrlcheck.verify.audit",            # audit      (90)
)


def discover() -> list[FamilyInfo]:
    """Import the modules of `FAMILY_MODULES` (once), so their check families register.

    Returns
    -------
    list[FamilyInfo]
        Every registered family, in run order (`ctrlcheck.verify.registry.families`).
    """
    for name in FAMILY_MODULES:
        importlib.import_module(name)
    return families()


@dataclass(frozen=True)
class RunOptions:
    """What to run."""

    only: tuple[str, ...] = ()
    command: str = ""
    progress: Callable[[str, int, int], None] | None = None



def _family_wanted(fam: FamilyInfo, spec: Spec, only: tuple[str, ...]) -> bool:
    if not fam.applies(spec):
        return False
    named = any(any(prefix_may_match(p, k) for p in fam.prefixes) for k in spec.model.verify)
    if only and not any(any(prefix_may_match(p, pat) for p in fam.prefixes) for pat in only):
        return False
    return fam.default or named


def run(spec_path: str | Path, opts: RunOptions | None = None, *,
        spec: Spec | None = None) -> RunRecord:
    """Run every applicable check family on one spec.

    ``spec``, when given, is used instead of loading ``spec_path`` (``tune`` verifies the
    text it is about to write, `ctrlcheck.cli.tune_verify`).

    Raises
    ------
    SpecError
        The spec is malformed (exit code 2); checks that merely fail never raise.
    """
    opts = opts or RunOptions()
    discover()
    t0 = time.perf_counter()
    spec = load_spec(spec_path) if spec is None else spec
    entries_by_family: dict[str, list[dict[str, Any]]] = {}
    fams = [f for f in families() if _family_wanted(f, spec, opts.only)]
    for f in fams:
        entries_by_family[f.name] = [
            {"key": k, **e.model_dump()} for k, e in spec.model.verify.items()
            if any(prefix_may_match(p, k) for p in f.prefixes)]
    ctx = CheckContext(spec)
    rec = RunRecord(str(spec_path), spec.sha256, spec.name, versions(), opts.command,
                    spec=spec, context=ctx, spec_title=spec.model.title or spec.name)
    produced: list[str] = []
    raw: list[CheckResult] = []
    with warnings.catch_warnings(record=True) as caught:
        # numerical warnings become part of the check they occur in (see `_run_family`)
        warnings.simplefilter("always")
        log = _Warnings(caught)
        validate(ctx, families())  # strict: every semantic problem before computing
        for i, f in enumerate(fams):
            if opts.progress:
                opts.progress(f"{spec.name}: {f.name}", i, len(fams))
            ctx.entries = entries_by_family[f.name]
            for r in _run_family(f, ctx, rec, log):
                produced.append(r.check_id)
                raw.append(r)
                if opts.only and not any(id_matches(r.check_id, p) for p in opts.only):
                    continue
                place_outcome(rec.outcomes, apply_entries(spec, r), f.after)
    unmatched = unmatched_keys(spec, produced,
                               [f for f in fams if f.name not in rec.family_errors])
    unmatched += loosened_thresholds(spec, raw)  # mathematics only tightens
    if unmatched:
        raise SpecError(unmatched)
    if opts.progress:
        opts.progress(f"{spec.name}: done", len(fams), len(fams))
    rec.duration_s = time.perf_counter() - t0
    return rec


@dataclass
class _Warnings:
    """The list `warnings.catch_warnings` records into, and how far it has been attributed."""

    caught: list[warnings.WarningMessage]
    seen: int = 0

    def new(self) -> list[warnings.WarningMessage]:
        """Warnings recorded since the last call."""
        out = self.caught[self.seen:]
        self.seen = len(self.caught)
        return out


def _run_family(f: FamilyInfo, ctx: CheckContext, rec: RunRecord,
                log: _Warnings) -> list[CheckResult]:
    """Run one family; its `PkgError` becomes an ``<family>.error`` result.

    Numerical warnings become part of the check they occur in: while the family runs,
    every `CheckResult` created is noted with the number of warnings recorded so far
    (`ctrlcheck.verify.result.RESULT_CREATED`), and a warning goes into the ``warnings``
    detail of the first of the family's results created after it, i.e. the check whose
    computation raised it. This holds whether the family returns a list or yields its
    results. Warnings after the last result go on the last one; warnings of the semantic
    validation before the first family go to that family's first result.

    Parameters
    ----------
    f
        The family.
    ctx
        The shared check context (``ctx.entries`` already set for ``f``).
    rec
        The run record; a family error is recorded in its ``family_errors``.
    log
        The warnings recorded so far, with what has been attributed.

    Returns
    -------
    list[CheckResult]
        The family's results, with their warnings.
    """
    out: list[CheckResult] = []
    created: list[tuple[CheckResult, int]] = []  # keeps the results alive: ids stay unique
    token = RESULT_CREATED.set(lambda r: created.append((r, len(log.caught))))
    try:
        for r in f.fn(ctx):
            out.append(r)
    except (SpecError, WallClockLimit):
        raise  # a bad spec, or a wall-clock limit the user set: the run ends (no verdict)
    except (LinearizationError, ModelError, SolverError, PkgError) as exc:
        rec.family_errors[f.name] = str(exc)
        out.append(CheckResult.inconclusive(
            f"{f.name}.error", reason=f"{type(exc).__name__}: {exc}",
            equation=f"family {f.name!r} could not run"))
    finally:
        RESULT_CREATED.reset(token)
    return _attribute_warnings(out, created, log)


def _attribute_warnings(out: list[CheckResult], created: list[tuple[CheckResult, int]],
                        log: _Warnings) -> list[CheckResult]:
    """Give each result the warnings recorded before it was created (see `_run_family`)."""
    marks: dict[int, int] = {}
    for r, count in created:
        marks.setdefault(id(r), count)
    res: list[CheckResult] = []
    for r in out:
        m = marks.get(id(r), -1)
        if m <= log.seen:
            res.append(r)
            continue
        new = log.caught[log.seen:m]
        log.seen = m
        res.append(_with_warnings([r], new)[0])
    rest = log.new()
    if rest and res:
        res[-1] = _with_warnings(res[-1:], rest)[0]
    return res


def place_outcome(outcomes: list[Outcome], o: Outcome,
                  after: Callable[[str], str | None] | None) -> None:
    """Append ``o``, or insert it right after the outcome its family names (`register`).

    Parameters
    ----------
    outcomes
        The outcomes so far (changed in place).
    o
        The new outcome.
    after
        Its family's ``after`` (check id -> the id it follows), or None.
    """
    anchor = after(o.result.check_id) if after is not None else None
    if anchor is not None:
        for i in range(len(outcomes) - 1, -1, -1):
            if outcomes[i].result.check_id == anchor:
                outcomes.insert(i + 1, o)
                return
    outcomes.append(o)


def _with_warnings(results: list[CheckResult],
                   caught: list[warnings.WarningMessage]) -> list[CheckResult]:
    """Return the results with the warnings (deduplicated, sorted) in their ``warnings`` detail."""
    text = "; ".join(sorted({f"{w.category.__name__}: {w.message} ({Path(w.filename).name}:"
                             f"{w.lineno})" for w in caught}))
    return [dataclasses.replace(r, details={**r.details, "warnings": text}) for r in results]
