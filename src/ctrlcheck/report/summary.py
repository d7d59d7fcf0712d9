"""What a run achieves, in words: counts, row wording, banner and the shortfalls it names.

One vocabulary for the HTML and Markdown reports, the index pages and the terminal output
of ``ctrlcheck verify``:

* `tally` is the one function that counts outcomes (`json_counts` maps it onto the five
  ``counts`` of the JSON document, where an expected inconclusive result is ``ok``);
* `result_text` words a row: ``1 <= 2 (limit), margin 1`` when it passes, ``fails: 1.664 >
  1 (limit)`` when it fails, ``undecided: <reason>`` when the method cannot decide;
* `row_verdict` labels an outcome: an expected failure is a failure (✗, amber,
  ``expected: spec line N``) and an expected inconclusive result is undecided, never a tick;
* `shortfalls` lists what the design does not achieve, grouped by controller and family,
  with the notes of the spec's ``verify:`` entries: unstable loops, certificates that hold
  for the linearized loop only (their boundary simulations diverge on the nonlinear plant),
  controllers that do not reach their target within the task, undecided conditions.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from ctrlcheck.verify.outcome import Outcome, Status, id_matches
from ctrlcheck.verify.result import CheckResult, Verdict
from ctrlcheck.verify.semantics import PER_CONTROLLER

#: categories of `tally`, in display order, with their words
LABELS = (("passed", "passed"), ("failed", "failed"), ("xfail", "documented failures"),
          ("xpass", "documented failures now passing"), ("inconclusive", "inconclusive"),
          ("xinconclusive", "inconclusive as documented"))
#: css class of a category (amber "xfail" for what is expected but not achieved)
CSS = {"passed": "pass", "failed": "fail", "xfail": "xfail", "xpass": "xpass",
       "inconclusive": "inconclusive", "xinconclusive": "xfail"}
#: families whose second id part names a controller (``roa.<c>.certified`` too)
_PER_CONTROLLER = PER_CONTROLLER | {"roa"}
#: (certificate, the simulation that tests it on the nonlinear plant), by check-id suffix
PAIRS = (("lyapunov", "saturated", "saturated_simulation"), ("roa", "certified", "simulated"))


def number(x: Any, digits: int = 6) -> str:
    """Format a number for a row: ``—`` for None/NaN, ``∞``, else ``digits`` significant."""
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    try:
        xf = float(x)
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(xf):
        return "—"
    if math.isinf(xf):
        return "∞" if xf > 0 else "−∞"
    return f"{xf:.{digits}g}"


# ----- counts ---------------------------------------------------------------------------------
def category(o: Outcome) -> str:
    """Return the `tally` category of an outcome (a key of `LABELS`)."""
    if o.status is Status.OK:
        return "xinconclusive" if o.result.verdict is Verdict.INCONCLUSIVE else "passed"
    return {Status.FAILED: "failed", Status.XFAIL: "xfail", Status.XPASS: "xpass",
            Status.INCONCLUSIVE: "inconclusive"}[o.status]


def tally(outcomes: Iterable[Outcome]) -> dict[str, int]:
    """Count outcomes per category of `LABELS` (every key present)."""
    out = {k: 0 for k, _ in LABELS}
    for o in outcomes:
        out[category(o)] += 1
    return out


def json_counts(t: Mapping[str, int]) -> dict[str, int]:
    """Return the JSON document's ``counts`` (``RunRecord.counts()``) from a `tally`."""
    return {"ok": t["passed"] + t["xinconclusive"], "failed": t["failed"], "xfail": t["xfail"],
            "xpass": t["xpass"], "inconclusive": t["inconclusive"]}


def count_text(t: Mapping[str, int], *, all_counts: bool = True) -> str:
    """``12 passed, 0 failed, ...`` (with ``all_counts=False`` only the non-zero ones)."""
    return ", ".join(f"{t.get(k, 0)} {w}" for k, w in LABELS
                     if all_counts or t.get(k, 0) or k == "passed")


# ----- rows -----------------------------------------------------------------------------------
def result_text(r: CheckResult, num: Any = number) -> str:
    """Word a row's result: what was measured against which limit, and the verdict."""
    m, b = num(r.measured), num(r.bound)
    if r.verdict is Verdict.PASS:
        return f"{m} {r.sense} {b} (limit), margin {num(r.margin)}"
    if r.verdict is Verdict.FAIL:
        return f"fails: {m} {'>' if r.sense == '<=' else '<'} {b} (limit)"
    reason = str(r.details.get("reason", "")).rstrip(".") or "the method cannot decide this case"
    if isinstance(r.measured, float) and math.isfinite(r.measured):
        return f"undecided: {reason} ({m} against {r.sense} {b} (limit))"
    return f"undecided: {reason}"


def expectation_lines(spec: Any, outcomes: Sequence[Outcome]) -> dict[str, int]:
    """Spec line of the ``verify:`` entry that documents each expected failure/inconclusive."""
    out: dict[str, int] = {}
    if spec is None:
        return out
    for o in outcomes:
        if o.expect == "pass":
            continue
        keys = [k for k, e in spec.model.verify.items()
                if e.expect != "pass" and id_matches(o.result.check_id, k)]
        if keys:
            line = spec.issue(("verify", keys[-1]), "").line
            if line:
                out[o.result.check_id] = int(line)
    return out


def refutations(outcomes: Sequence[Outcome], num: Any = number) -> dict[str, str]:
    """Certificates refuted on the nonlinear plant: certificate id -> what the simulation found.

    ``lyapunov.<c>.saturated`` is paired with ``lyapunov.<c>.saturated_simulation`` and
    ``roa.<c>.certified`` with ``roa.<c>.simulated``, by check id; a pair counts when the
    certificate passes and its simulation fails (a diverging run is a direct test).
    """
    by_id = {o.result.check_id: o.result for o in outcomes}
    out: dict[str, str] = {}
    for cid, r in by_id.items():
        parts = cid.split(".")
        for fam, cert, sim in PAIRS:
            if len(parts) != 3 or parts[0] != fam or parts[2] != sim:
                continue
            cert_id = f"{fam}.{parts[1]}.{cert}"
            c = by_id.get(cert_id)
            if c is None or c.verdict is not Verdict.PASS or r.verdict is not Verdict.FAIL:
                continue
            out[cert_id] = f"refuted by {cid}: {_diverged(r, num)}"
    return out


def _diverged(r: CheckResult, num: Any) -> str:
    """``6 of 8 simulated starts diverge`` from a simulation's details (read defensively)."""
    d = r.details
    bad = d.get("diverged", d.get("inside_diverged", r.measured))
    total: Any = d.get("inside")
    if total is None:
        parts = [d.get(k) for k in ("diverged", "converged", "undecided", "integration_failed")]
        nums = [p for p in parts if isinstance(p, int | float) and not isinstance(p, bool)]
        total = sum(nums) if nums else None
    if total is None and isinstance(d.get("runs"), Sequence):
        total = len(d["runs"])
    where = f" of {num(total)}" if total else ""
    worst = d.get("worst_start")
    tail = f", e.g. from {_vector(worst, num)}" if worst is not None else ""
    return f"{num(bad)}{where} simulated starts diverge on the nonlinear plant{tail}"


def _vector(v: Any, num: Any) -> str:
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{k} = {num(x, 4)}" for k, x in v.items()) + "}"
    if isinstance(v, Sequence) and not isinstance(v, str):
        return "[" + ", ".join(num(x, 4) for x in v) + "]"
    return str(v)


def linearized(check_id: str) -> bool:
    """Tell whether a check certifies the linearized loop (``lyapunov.*`` certificates)."""
    return check_id.startswith("lyapunov.") and not check_id.endswith("_simulation")


def row_verdict(o: Outcome, *, line: int | None = None, refuted: str | None = None
                ) -> tuple[str, str]:
    """(text label, css class) of an outcome: the label says it, colour is a second cue.

    An expected failure is a failure (✗, amber, ``expected: spec line N``), an expected
    inconclusive result is undecided (?), a passing certificate of the linearized loop
    says so, and one that its simulation refutes is marked (!) instead of ticked.
    """
    cat = category(o)
    where = f"expected: spec line {line}" if line else "expected"
    if cat == "failed":
        return "✗ FAIL", "fail"
    if cat == "xpass":
        return "✗ UNEXPECTED PASS (documented failure now passes)", "xpass"
    if cat == "xfail":
        return f"✗ FAIL ({where})", "xfail"
    if cat == "inconclusive":
        return "? INCONCLUSIVE", "inconclusive"
    if cat == "xinconclusive":
        return f"? INCONCLUSIVE ({where})", "xfail"
    if refuted:
        return "! PASS for the linearized loop only (refuted on the nonlinear plant)", "xfail"
    if linearized(o.result.check_id):
        return "✓ PASS (linearized loop)", "pass"
    return "✓ PASS", "pass"


# ----- shortfalls -----------------------------------------------------------------------------
def controller_of(check_id: str) -> str | None:
    """Return the controller a check id names (``closed_loop.<c>.stable``), else None."""
    parts = check_id.split(".")
    return parts[1] if len(parts) >= 3 and parts[0] in _PER_CONTROLLER else None


def shortfalls(outcomes: Sequence[Outcome], num: Any = number) -> list[str]:
    """List what the design does not achieve, one sentence per controller and family.

    Every failed or undecided check (expected or not) belongs to one sentence: grouped
    by controller (`controller_of`) and family (the first id part), worded by family,
    with the note of the spec's ``verify:`` entry when it has one.
    """
    refuted = refutations(outcomes, num)
    groups: dict[tuple[str | None, str], list[Outcome]] = {}
    for o in outcomes:
        if o.result.verdict is Verdict.PASS and o.result.check_id not in refuted:
            continue
        cid = o.result.check_id
        groups.setdefault((controller_of(cid), cid.split(".", 1)[0]), []).append(o)
    first = {c: i for i, (c, _) in reversed(list(enumerate(groups)))}
    out: list[str] = []
    for (ctrl, fam), os_ in sorted(groups.items(), key=lambda kv: first[kv[0][0]]):
        who = f"{ctrl}: " if ctrl else ""
        fails = [o for o in os_ if o.result.verdict is Verdict.FAIL]
        undecided = [o for o in os_ if o.result.verdict is Verdict.INCONCLUSIVE]
        refuted_here = [o for o in os_ if o.result.check_id in refuted]
        sims = {f"{fam}.{ctrl}.{s}" for f_, _, s in PAIRS if f_ == fam}
        if refuted_here:  # one certificate per controller and family
            sim = [x for x in os_ if x.result.check_id in sims]
            claim = ("the saturated certificate holds for the linearized loop only"
                     if fam == "lyapunov" else "the certified region of attraction is refuted")
            found = "; ".join(f"{_diverged(x.result, num)} ({x.result.check_id}" for x in sim)
            out.append(f"{who}{claim}: {found}{_notes(sim)})")
        fails = [o for o in fails if o.result.check_id not in sims or not refuted_here]
        if fam == "simulate" and ctrl:
            target = [o for o in fails if _misses_target(o.result)]
            if target:
                out.append(_not_reached(ctrl, target, num))
            fails = [o for o in fails if o not in target]
        if fails:
            out.append(who + _phrase(fam, fails, failed=True))
        if undecided:
            out.append(who + _phrase(fam, undecided, failed=False))
    return out


_FAIL_WORDS = {"closed_loop": "the closed loop is unstable", "lyapunov": "no Lyapunov "
               "certificate", "pid": "the PID tuning conditions fail", "roa": "no region of "
               "attraction certified", "simulate": "simulation requirements missed",
               "model": "model properties fail", "audit": "the printed model differs from the "
               "derived one"}
_UNDECIDED_WORDS = {"closed_loop": "closed-loop stability undecided",
                    "pid": "PID conditions undecided", "lyapunov": "Lyapunov certificates "
                    "undecided", "roa": "region of attraction undecided"}


def _phrase(fam: str, os_: Sequence[Outcome], *, failed: bool) -> str:
    n = len(os_)
    checks = f"{n} check{'s' if n != 1 else ''}"
    if failed:
        head = f"{_FAIL_WORDS.get(fam, fam + ' checks fail')} ({checks}"
    else:
        head = f"{_UNDECIDED_WORDS.get(fam, fam + ' checks undecided')} ({checks}"
    return head + _notes(os_) + ")"


def _notes(os_: Sequence[Outcome]) -> str:
    notes = list(dict.fromkeys(o.note for o in os_ if o.note))
    expected = all(o.expect != "pass" for o in os_)
    if not notes:
        return ", expected" if expected else ""
    return ("; expected: " if expected else "; ") + "; ".join(notes)


def _misses_target(r: CheckResult) -> bool:
    """Tell whether a failed simulate check means the target is not reached within the task.

    The run did not complete, the final error is outside the settling band, or the
    step never settled (``details.settled`` false; a late but settled step is not this).
    """
    kind = r.check_id.split(".")[2] if r.check_id.count(".") >= 2 else ""
    return kind in ("completed", "steady_state_error") or (
        kind == "settling_time" and r.details.get("settled") is False)


def _not_reached(ctrl: str, os_: Sequence[Outcome], num: Any) -> str:
    """``pd does not reach its target within the task (q1: final error 0.239 > 0.0157 ...)``."""
    parts: dict[str, str] = {}
    for r in (o.result for o in os_):
        kind, _, coord = r.check_id.split(".", 2)[2].partition(".")
        if kind == "completed":
            parts[""] = "the run did not complete"
        elif kind == "steady_state_error":
            parts[coord] = f"{coord}: final error {num(r.measured, 3)} > {num(r.bound, 3)}"
        else:
            parts.setdefault(coord, f"{coord}: not settled")
    return (f"{ctrl} does not reach its target within the task ({'; '.join(parts.values())}"
            + _notes(os_) + ")")


# ----- banner and families --------------------------------------------------------------------
def banner(outcomes: Sequence[Outcome], exit_code: int, num: Any = number) -> dict[str, Any]:
    """Return the verdict banner: word, css, headline, what the design does not achieve, counts.

    Exit code 0 with shortfalls (documented failures, undecided conditions, refuted
    certificates) is amber, not green: every check is as documented, but the design does
    not achieve everything its checks ask.
    """
    t = tally(outcomes)
    short = shortfalls(outcomes, num)
    word, css = {0: ("PASS", "pass"), 1: ("FAIL", "fail"), 3: ("INCONCLUSIVE", "inconclusive")
                 }.get(exit_code, ("ERROR", "fail"))
    n = len(outcomes)
    if exit_code == 0 and short:
        css = "xfail"
        headline = f"all {n} checks as documented, but the design does not achieve everything"
    elif exit_code == 0:
        headline = f"all {n} checks pass"
    elif exit_code == 1:
        k = t["failed"] + t["xpass"]
        headline = f"{k} check{'s' if k != 1 else ''} failed"
    else:
        k = t["inconclusive"]
        headline = f"{k} check{'s' if k != 1 else ''} could not be decided"
    return {"word": word, "css": css, "exit_code": exit_code, "headline": headline,
            "shortfalls": short, "tally": t, "counts": count_text(t)}


def families(rows: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Group result rows (each with ``id``, ``cat`` and ``css``) by family, in run order.

    The badge counts the `tally` categories with the banner's words. A family is shown
    folded when none of its checks needs attention (failed, now passing, inconclusive).
    """
    groups: dict[str, list[Mapping[str, Any]]] = {}
    for r in rows:
        groups.setdefault(str(r["id"]).split(".", 1)[0], []).append(r)
    out = []
    for name, rs in groups.items():
        counts = {k: sum(r["cat"] == k for r in rs) for k, _ in LABELS}
        needs = bool(counts["failed"] or counts["xpass"] or counts["inconclusive"])
        css = ("fail" if counts["failed"] or counts["xpass"] else "inconclusive"
               if counts["inconclusive"] else "xfail" if any(r["css"] == "xfail" for r in rs)
               else "pass")
        out.append({"name": name, "rows": list(rs), "open": needs, "counts": counts, "css": css,
                    "summary": count_text(counts, all_counts=False)})
    return out
