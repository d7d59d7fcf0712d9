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
import pkgutil
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import ctrlcheck
from ctrlcheck.errors import LinearizationError, ModelError, PkgError, SolverError, SpecError
from ctrlcheck.spec import Spec, load_spec
from ctrlcheck.verify.outcome import (
    Outcome,
    RunRecord,
    Status,
    _apply_entries,
    _matches,
    _prefix_may_match,
    apply_expectations,
    exit_code_of,
    versions,
)
from ctrlcheck.verify.registry import CheckContext, FamilyInfo, families
from ctrlcheck.verify.result import CheckResult
from ctrlcheck.verify.semantics import unmatched_keys, validate

__all__ = ["Outcome", "RunOptions", "RunRecord", "Status", "apply_expectations", "discover",
           "exit_code_of", "run", "versions"]

_DISCOVERED = False


def discover() -> None:
    """Import every module of the package once, so all check families register."""
    global _DISCOVERED
    if _DISCOVERED:
        return
    for mod in pkgutil.walk_packages(ctrlcheck.__path__, prefix="ctrlcheck."):
        if mod.name.startswith("ctrlcheck.cli") or mod.name.endswith("__main__"):
            continue
        importlib.import_module(mod.name)
    _DISCOVERED = True


@dataclass(frozen=True)
class RunOptions:
    """What to run."""

    only: tuple[str, ...] = ()
    command: str = ""
    progress: Callable[[str, int, int], None] | None = None



def _family_wanted(fam: FamilyInfo, spec: Spec, only: tuple[str, ...]) -> bool:
    if not fam.applies(spec):
        return False
    named = any(any(_prefix_may_match(p, k) for p in fam.prefixes) for k in spec.model.verify)
    if only and not any(any(_prefix_may_match(p, pat) for p in fam.prefixes) for pat in only):
        return False
    return fam.default or named


def run(spec_path: str | Path, opts: RunOptions | None = None) -> RunRecord:
    """Run every applicable check family on one spec.

    Raises
    ------
    SpecError
        The spec is malformed (exit code 2); checks that merely fail never raise.
    """
    opts = opts or RunOptions()
    discover()
    t0 = time.perf_counter()
    spec = load_spec(spec_path)
    entries_by_family: dict[str, list[dict[str, Any]]] = {}
    fams = [f for f in families() if _family_wanted(f, spec, opts.only)]
    for f in fams:
        entries_by_family[f.name] = [
            {"key": k, **e.model_dump()} for k, e in spec.model.verify.items()
            if any(_prefix_may_match(p, k) for p in f.prefixes)]
    ctx = CheckContext(spec)
    rec = RunRecord(str(spec_path), spec.sha256, spec.name, versions(), opts.command,
                    spec=spec, context=ctx)
    produced: list[str] = []
    with warnings.catch_warnings(record=True) as caught:
        # numerical warnings become part of the results of the family they occur in
        warnings.simplefilter("always")
        validate(ctx, families())  # strict: every semantic problem before computing
        seen = 0
        for i, f in enumerate(fams):
            if opts.progress:
                opts.progress(f"{spec.name}: {f.name}", i, len(fams))
            ctx.entries = entries_by_family[f.name]
            try:
                results = f.fn(ctx)
            except SpecError:
                raise
            except (LinearizationError, ModelError, SolverError, PkgError) as exc:
                rec.family_errors[f.name] = str(exc)
                results = [CheckResult.inconclusive(
                    f"{f.name}.error", reason=f"{type(exc).__name__}: {exc}",
                    equation=f"family {f.name!r} could not run")]
            if len(caught) > seen:
                results = _with_warnings(results, caught[seen:])
                seen = len(caught)
            for r in results:
                produced.append(r.check_id)
                if opts.only and not any(_matches(r.check_id, p) for p in opts.only):
                    continue
                place_outcome(rec.outcomes, _apply_entries(spec, r), f.after)
    unmatched = unmatched_keys(spec, produced,
                               [f for f in fams if f.name not in rec.family_errors])
    if unmatched:
        raise SpecError(unmatched)
    if opts.progress:
        opts.progress(f"{spec.name}: done", len(fams), len(fams))
    rec.duration_s = time.perf_counter() - t0
    return rec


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
    """Record the warnings a family raised in the details of its results."""
    text = "; ".join(sorted({f"{w.category.__name__}: {w.message} ({Path(w.filename).name}:"
                             f"{w.lineno})" for w in caught}))
    return [dataclasses.replace(r, details={**r.details, "warnings": text}) for r in results]
