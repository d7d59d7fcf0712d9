"""Outcomes of a run: check results with the spec's expectations applied, and the run record.

Kept below `ctrlcheck.report` in the layering so that reports can render a `RunRecord`
without importing the pipeline that produced it.
"""

from __future__ import annotations

import fnmatch
import platform
from dataclasses import dataclass, field
from enum import StrEnum
from importlib import metadata
from typing import Any, Literal

import ctrlcheck
from ctrlcheck.spec import Spec
from ctrlcheck.verify.aliases import expand
from ctrlcheck.verify.registry import CheckContext
from ctrlcheck.verify.result import CheckResult, Verdict

#: detail keys holding wall times [s]: reported in a ``timing`` block, apart from the results
TIMING_DETAILS = frozenset({"construction_time", "elapsed", "linearization_time", "simulate_s",
                            "solve_time", "total_time"})


class Status(StrEnum):
    """Outcome of a result once the spec's expectation is applied."""

    OK = "ok"  # passed as expected (or failed/inconclusive as documented)
    FAILED = "failed"  # failed and was expected to pass
    XFAIL = "xfail"  # failed as documented by `expect: fail`
    XPASS = "xpass"  # documented failure that now passes: the spec must be updated
    INCONCLUSIVE = "inconclusive"


@dataclass(frozen=True)
class Outcome:
    """A check result with the spec's expectation applied."""

    result: CheckResult
    expect: str
    status: Status
    note: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON form: the result's fields plus ``expect``, ``status`` and ``note``.

        Wall times found in the details (`TIMING_DETAILS`) move to a ``timing`` block, so
        that everything outside ``timing`` is byte-identical for the same spec and versions.
        """
        d = self.result.to_dict()
        details = d.get("details") or {}
        timing = {k: details.pop(k) for k in list(details) if k in TIMING_DETAILS}
        d.update({"expect": self.expect, "status": self.status.value})
        if self.note:
            d["note"] = self.note
        if timing:
            d["timing"] = timing
        return d


@dataclass
class RunRecord:
    """Everything one run of one spec produced.

    ``spec`` and ``context`` are None in records that crossed a process boundary
    (``verify --jobs N``); everything a report index needs is in the other fields.
    """

    spec_path: str
    spec_sha256: str
    spec_name: str
    versions: dict[str, str]
    command: str
    outcomes: list[Outcome] = field(default_factory=list)
    duration_s: float = 0.0
    spec: Spec | None = None
    context: CheckContext | None = None
    family_errors: dict[str, str] = field(default_factory=dict)
    #: the spec's ``title:`` (else its name); kept when ``spec`` is dropped to cross processes
    spec_title: str = ""

    @property
    def exit_code(self) -> int:
        """1 if a check failed (or a documented failure passes), 3 if inconclusive, else 0."""
        return exit_code_of(self.outcomes)

    def counts(self) -> dict[str, int]:
        """Return the number of outcomes per status."""
        out = {s.value: 0 for s in Status}
        for o in self.outcomes:
            out[o.status.value] += 1
        return out

    def to_dict(self) -> dict[str, Any]:
        """JSON form of the run."""
        return {"spec": self.spec_path, "name": self.spec_name, "sha256": self.spec_sha256,
                "counts": self.counts(), "exit_code": self.exit_code,
                "results": [o.to_dict() for o in self.outcomes],
                "timing": {"duration_s": round(self.duration_s, 4)}}


def versions() -> dict[str, str]:
    """Versions of ctrlcheck, Python and the numerical dependencies."""
    out = {"ctrlcheck": ctrlcheck.__version__, "python": platform.python_version()}
    for dist in ("numpy", "scipy", "sympy", "control", "cvxpy", "clarabel", "numba"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            continue
    return out


def id_matches(check_id: str, pattern: str) -> bool:
    """Tell whether ``check_id`` matches a ``verify:`` key or ``--only`` pattern.

    Parameters
    ----------
    check_id
        A dotted check id, e.g. ``closed_loop.lqr.stable``.
    pattern
        A glob (``closed_loop.*``), a full id or an id prefix (``closed_loop.lqr``).

    Returns
    -------
    bool
        True when the glob matches, the id is the pattern or starts with ``pattern.``
        (a pattern naming a renamed check id also matches its new id,
        `ctrlcheck.verify.aliases`).
    """
    return any(fnmatch.fnmatchcase(check_id, p) or check_id == p or
               check_id.startswith(p.rstrip("*").rstrip(".") + ".") for p in expand(pattern))


def prefix_may_match(prefix: str, pattern: str) -> bool:
    """Tell whether a check id starting with ``prefix`` (``closed_loop.``) may match ``pattern``.

    Parameters
    ----------
    prefix
        A family's check-id prefix, ending in a dot.
    pattern
        A ``verify:`` key or ``--only`` pattern.

    Returns
    -------
    bool
        True when the pattern's first component may match the prefix's family name.
    """
    head = prefix.rstrip(".")
    return any(fnmatch.fnmatchcase(head, p.split(".")[0]) or p.startswith(prefix) or p == head
               for p in expand(pattern))


def apply_expectations(spec: Spec, results: list[CheckResult]) -> list[Outcome]:
    """Return the spec's ``verify:`` thresholds and expectations applied to results."""
    return [apply_entries(spec, r) for r in results]


def exit_code_of(outcomes: list[Outcome]) -> int:
    """1 if a check failed (or a documented failure passes), 3 if inconclusive, else 0."""
    statuses = {o.status for o in outcomes}
    if statuses & {Status.FAILED, Status.XPASS}:
        return 1
    if Status.INCONCLUSIVE in statuses:
        return 3
    return 0


def apply_entries(spec: Spec, r: CheckResult) -> Outcome:
    """Apply the spec's ``verify:`` entries that match ``r`` (threshold, expectation, note).

    Parameters
    ----------
    spec
        The spec whose ``verify:`` section is applied.
    r
        One check result, as its family computed it.

    Returns
    -------
    Outcome
        The result (re-judged against a spec threshold when an entry gives one) with
        its expected and actual status.
    """
    entries = [(k, e) for k, e in spec.model.verify.items() if id_matches(r.check_id, k)]
    expect, note = "pass", None
    for key, e in entries:
        base = ("verify", key)
        if e.min is not None or e.max is not None:
            sense: Literal["<=", ">="] = ">=" if e.min is not None else "<="
            bound = spec.value(base + (("min",) if e.min is not None else ("max",)),
                               e.min if e.min is not None else e.max)
            details = dict(r.details)
            details["default_bound"] = r.bound
            details["threshold_from"] = f"{spec.path}: verify.{key}"
            original = r.verdict
            r = CheckResult.from_bound(r.check_id, measured=r.measured, bound=bound,
                                       sense=sense, equation=r.equation + " (threshold from spec)",
                                       details=details)
            if "recheck" in details and r.verdict is Verdict.FAIL and original is not Verdict.FAIL:
                # a certificate's number is a guaranteed bound, not the true value: missing a
                # threshold does not prove the property false (fail needs a direct test)
                r = CheckResult.inconclusive(
                    r.check_id, reason="the certified bound misses the spec's threshold; the "
                    "true value may still meet it", equation=r.equation, measured=r.measured,
                    bound=r.bound, sense=r.sense, details=details)
        if e.expect != "pass":
            expect = e.expect
        note = e.note or note
    v = r.verdict
    if expect == "fail":
        status = {Verdict.FAIL: Status.XFAIL, Verdict.PASS: Status.XPASS,
                  Verdict.INCONCLUSIVE: Status.INCONCLUSIVE}[v]
    elif expect == "inconclusive":
        status = Status.FAILED if v is Verdict.FAIL else Status.OK
    else:
        status = {Verdict.PASS: Status.OK, Verdict.FAIL: Status.FAILED,
                  Verdict.INCONCLUSIVE: Status.INCONCLUSIVE}[v]
    return Outcome(r, expect, status, note)
