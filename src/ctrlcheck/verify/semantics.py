"""Semantic validation of a spec, run before any check computes anything.

`ctrlcheck verify` and `ctrlcheck check-spec` share these checks, so a spec
that `check-spec` calls valid is never rejected by `verify` for a reason
visible in the spec alone. They are strict in the way pytest's
``--strict-markers`` is: a ``verify:`` key that can match no check of the spec
(a misspelled family, a controller that does not exist, a ``simulate.*``
threshold on a spec without ``task:``) is an error, not silently ignored.

Two passes:

- `validate` (before computing): ``verify:`` keys against the check families
  that apply to the spec and against its controller names; ``controller:`` and
  ``point:`` of each entry; every controller's gains (a state-feedback ``K``
  over its ``states:``, the ``Kp``/``Kv``/``Ki`` sizes of a PD/PID law); the
  task's coordinates.
- `unmatched_keys` (after the checks ran): keys that matched no produced check
  id, e.g. ``closed_loop.lqr.stabel``.

Mathematics only tightens: a ``min``/``max`` on a *mathematical* check
(`ctrlcheck.verify.registry.CheckKind`) may be stricter than its default bound, never
looser nor of the other sense; a looser one is a bad spec whose hint names ``expect:
fail`` with a ``note:`` as the way to document a known failure. `validate` rejects it
for the checks whose default bound is known before computing (`STATIC_BOUNDS`, so
``check-spec`` does too); `loosened_thresholds` judges every other one against the
bound its result carries.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import Literal

from ctrlcheck.errors import LinearizationError, ModelError, PkgError, SpecError, SpecIssue
from ctrlcheck.spec import Spec
from ctrlcheck.verify.outcome import id_matches, prefix_may_match
from ctrlcheck.verify.registry import CheckContext, CheckKind, FamilyInfo, check_kind
from ctrlcheck.verify.result import CheckResult

__all__ = ["PER_CONTROLLER", "STATIC_BOUNDS", "id_matches", "key_families",
           "loosened_thresholds", "prefix_may_match", "threshold_issue", "unmatched_keys",
           "validate"]

Sense = Literal["<=", ">="]
#: (sense, default bound) of mathematical checks whose bound is a constant, by check-id
#: glob with ``*`` the controller: a looser spec threshold on them is refused before
#: computing (tests compare these with the results' bounds)
STATIC_BOUNDS: dict[str, tuple[Sense, float]] = {
    "closed_loop.*.stable": ("<=", 0.0),
    "closed_loop.*.discrete_stable": ("<=", 1.0),
    "lyapunov.*.saturated_simulation": ("<=", 0.5),
    "roa.*.simulated": ("<=", 0.0),
}

#: families whose check ids read ``<family>.<controller>.<check>``
PER_CONTROLLER = frozenset({"closed_loop", "lyapunov", "lyapunov_simulated", "pid", "simulate"})

_GLOB = frozenset("*?[")


def key_families(key: str, fams: Iterable[FamilyInfo]) -> list[FamilyInfo]:
    """Return the families among ``fams`` whose check ids ``key`` may match."""
    return [f for f in fams if any(prefix_may_match(p, key) for p in f.prefixes)]


def validate(ctx: CheckContext, fams: Sequence[FamilyInfo], *, deep: bool = True) -> None:
    """Raise one `SpecError` listing every semantic problem of ``ctx.spec``.

    Parameters
    ----------
    ctx
        The check context (its model and linearizations are computed once and shared
        with the checks that run afterwards).
    fams
        Every registered family (those that do not apply to the spec are used for hints).
    deep
        Also read every controller's gains against the model (derives the model).

    Raises
    ------
    SpecError
        With one issue per problem, each located at its spec line.
    """
    spec = ctx.spec
    issues: list[SpecIssue] = []
    applicable = [f for f in fams if f.applies(spec)]
    controllers = list(spec.model.controllers)
    for key, entry in spec.model.verify.items():
        base = ("verify", key)
        hit = key_families(key, applicable)
        if not hit:
            others = key_families(key, fams)
            why = (f"check family {others[0].name!r} does not apply to this spec"
                   + (" (it has no `task:`)" if others[0].name == "simulate"
                      and spec.model.task is None else "")) if others else \
                "no check family has ids starting like this"
            issues.append(spec.issue(base, f"matches no check of this spec: {why}",
                                     hint="families that apply: " + ", ".join(
                                         f.name + ".*" for f in applicable)))
            continue
        parts = key.split(".")
        if (len(parts) > 1 and all(f.name in PER_CONTROLLER for f in hit)
                and not _GLOB & set(parts[1]) and parts[1] not in controllers):
            issues.append(spec.issue(base, f"matches no check of this spec: there is no "
                                     f"controller {parts[1]!r}",
                                     hint=f"controllers: {controllers or 'none'}"))
        if entry.controller is not None and entry.controller not in controllers:
            issues.append(spec.issue(base + ("controller",), f"no controller "
                                     f"{entry.controller!r}; the spec has {controllers}"))
        points = ["home", *spec.model.operating_points]
        if entry.point is not None and entry.point not in points:
            issues.append(spec.issue(base + ("point",), f"no operating point {entry.point!r}; "
                                     f"the spec has {points}"))
        issues += _static_threshold_issues(spec, key, controllers)
    if deep:
        issues += _model_issues(ctx)
    if issues:
        raise SpecError(issues)


def threshold_issue(spec: Spec, key: str, check_id: str, sense: str, bound: float
                    ) -> SpecIssue | None:
    """Return the issue of ``verify.<key>`` if its min/max relaxes the check ``check_id``.

    Parameters
    ----------
    spec
        The spec.
    key
        A ``verify:`` key matching ``check_id``.
    check_id
        A mathematical check (`ctrlcheck.verify.registry.CheckKind`).
    sense, bound
        The check's own condition: pass when measured ``sense`` ``bound``.

    Returns
    -------
    SpecIssue or None
        None when the entry gives no threshold or a stricter (or equal) one of the same
        sense.
    """
    e = spec.model.verify[key]
    if e.min is None and e.max is None:
        return None
    field = "min" if e.min is not None else "max"
    base = ("verify", key, field)
    value = spec.value(base, e.min if e.min is not None else e.max)
    own = "<=" if field == "max" else ">="
    if own == sense and (value <= bound if sense == "<=" else value >= bound):
        return None
    why = (f"`{field}:` turns the condition around" if own != sense else
           f"{field}: {value:g} is looser than the check's own bound {bound:g}")
    return spec.issue(
        ("verify", key),
        f"relaxes the mathematical condition {check_id} (it holds when measured {sense} "
        f"{bound:g}; {why}): a spec may make a mathematical check stricter, never looser",
        hint=f"to document a known failure, drop the `{field}:` and write `{key}: "
             "{expect: fail, note: \"why it fails\"}`; thresholds are free on performance "
             "checks (simulate.*, montecarlo.*)")


def _static_threshold_issues(spec: Spec, key: str, controllers: list[str]) -> list[SpecIssue]:
    """`threshold_issue` for a key that names a check of `STATIC_BOUNDS` exactly."""
    e = spec.model.verify[key]
    if e.min is None and e.max is None:
        return []
    for pat, (sense, bound) in STATIC_BOUNDS.items():
        for c in controllers:
            cid = pat.replace("*", c)
            if key == cid:  # a glob may cover checks this spec does not produce: at run time
                issue = threshold_issue(spec, key, cid, sense, bound)
                if issue is not None:
                    return [issue]
    return []


def loosened_thresholds(spec: Spec, results: Iterable[CheckResult]) -> list[SpecIssue]:
    """``verify:`` thresholds that relax a mathematical check, judged on its results.

    Parameters
    ----------
    spec
        The spec.
    results
        The results as the families computed them (their own bound and sense).

    Returns
    -------
    list of SpecIssue
        One per offending key (the first check it relaxes).
    """
    out: dict[str, SpecIssue] = {}
    for r in results:
        if check_kind(r.check_id) is not CheckKind.MATHEMATICAL or not math.isfinite(r.bound):
            continue
        for key in spec.model.verify:
            if key in out or not id_matches(r.check_id, key):
                continue
            issue = threshold_issue(spec, key, r.check_id, r.sense, float(r.bound))
            if issue is not None:
                out[key] = issue
    return list(out.values())


def _model_issues(ctx: CheckContext) -> list[SpecIssue]:
    """Read controllers and task against the derived model (what the checks would reject)."""
    from ctrlcheck.linearize import controller_gain
    from ctrlcheck.model import LinearModel
    from ctrlcheck.spec.schema import PD, PID, PIDTanh, StateFeedback
    from ctrlcheck.verify.pid_conditions import controller_gains

    spec = ctx.spec
    issues: list[SpecIssue] = []
    try:
        model = ctx.model
    except SpecError as exc:
        return list(exc.issues)
    except PkgError:  # a singular home, ...: the model checks report it
        return issues
    coords: list[str] = [] if isinstance(model, LinearModel) else list(model.coordinates)
    task = spec.model.task
    if task is not None and coords:
        for part in ("initial", "target", "initial_velocity"):
            for c in getattr(task, part) or {}:
                if c not in coords:
                    issues.append(spec.issue(("task", part, c), f"{c!r} is not a coordinate; "
                                             f"the plant's coordinates are {coords}"))
    for name, c in spec.model.controllers.items():
        try:
            if isinstance(c, StateFeedback) and c.K is not None:
                controller_gain(spec, ctx.linearization(c.point or "home"), name)
            elif isinstance(c, PD | PID | PIDTanh) and coords:
                controller_gains(spec, name, len(coords))
        except SpecError as exc:
            issues += exc.issues
        except (LinearizationError, ModelError, PkgError):
            # not an equilibrium, a singular point, ...: the checks report it as inconclusive
            continue
    return issues


def unmatched_keys(spec: Spec, check_ids: Iterable[str],
                   considered: Sequence[FamilyInfo]) -> list[SpecIssue]:
    """``verify:`` keys that matched none of ``check_ids`` although a family they name ran.

    Parameters
    ----------
    spec
        The spec.
    check_ids
        Every check id the families produced (before ``--only`` filtering).
    considered
        The families that ran to completion; keys of other families are not judged.
    """
    ids = list(check_ids)
    out = []
    for key in spec.model.verify:
        if not key_families(key, considered):
            continue
        if not any(id_matches(i, key) for i in ids):
            near = sorted({i for i in ids if i.split(".")[0] == key.split(".")[0]})[:8]
            out.append(spec.issue(("verify", key), "matches no check id of this spec",
                                  hint=("ids of that family: " + ", ".join(near))
                                  if near else None))
    return out

