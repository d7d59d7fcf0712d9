"""Options of the ``roa.<c>.*`` checks (``verify: {roa.<c>.certified: {options: {...}}}``).

Validated where they are read (`options_for`): an unknown option or a bad value is a
`ctrlcheck.errors.SpecError` naming the spec's file, line and field (exit 2). The
budgets: ``max_boxes`` counts work (boxes evaluated by the search over all levels) and
is the only one that can change a result; ``time_budget`` is a wall-clock limit that
can only end the run with `ctrlcheck.errors.WallClockLimit` (exit 3, no verdict), see
`spec_clock`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from ctrlcheck.verify.registry import CheckContext
from ctrlcheck.verify.wallclock import WallClock

__all__ = ["GAP", "MAX_BOXES", "MAX_BOXES_LIMIT", "OPTIONS", "default_max_boxes",
           "min_extent_of", "options_for", "spec_clock"]

#: Default work budget of the search: boxes evaluated over all levels, the search's only
#: budget, so results do not depend on time. Chosen so that a run that spends it takes
#: about the 60 s the former time budget allowed on this machine (4-D loops: ~30 µs of
#: wall time a box quiet, 36 µs of CPU under load; docs/roa.md).
MAX_BOXES = 2_000_000


def default_max_boxes(nx: int) -> int:
    """Return the default work budget of a loop with ``nx`` states.

    `MAX_BOXES` up to 4 states; beyond, MAX_BOXES·(4/nx)⁴ rounded to thousands (6
    states: 395 000, 8: 125 000), because a box costs about nx⁴ (measured on this
    machine: ~36 µs of CPU a box at 4 states, ~150 µs at 6), so a run that spends
    the budget takes about the same time whatever the dimension. A function of the
    dimension only: the budget, like the result, does not depend on the machine.

    Parameters
    ----------
    nx
        Number of states of the loop.

    Returns
    -------
    int
        Boxes.
    """
    if nx <= 4:
        return MAX_BOXES
    return max(1000, int(round(MAX_BOXES * (4 / nx) ** 4, -3)))

#: Largest ``max_boxes`` a spec or the CLI may ask for (bounded time and memory: the tree
#: keeps every box, ~100 bytes each in 4-D).
MAX_BOXES_LIMIT = 100_000_000
#: Requested relative gap between the proved level and the refuted one.
GAP = 0.02

#: Options accepted under ``verify: {roa.<c>.certified: {options: {...}}}``.
OPTIONS: dict[str, type | tuple[type, ...]] = {
    "candidate": str, "time_budget": (int, float), "max_boxes": int, "gap": (int, float),
    "search_box": dict, "lyapunov_q": str, "min_extent": dict, "coulomb": str,
}


def options_for(ctx: CheckContext, name: str) -> dict[str, Any]:
    """Options of ``roa.<name>.*`` entries of the spec's ``verify:`` (validated).

    Parameters
    ----------
    ctx
        The check context.
    name
        The controller.

    Returns
    -------
    dict
        Option name to value (``roa.*`` entries apply to every controller).
    """
    return {k: v for k, (v, _) in _located_options(ctx, name).items()}


def _located_options(ctx: CheckContext, name: str) -> dict[str, tuple[Any, tuple[str, ...]]]:
    """Return option name to (value, spec path of the entry that gives it), validated."""
    out: dict[str, tuple[Any, tuple[str, ...]]] = {}
    for e in ctx.entries:
        key = str(e.get("key", ""))
        if not key.startswith("roa"):
            continue
        parts = key.split(".")
        if len(parts) > 1 and parts[1] not in ("*", name):
            continue
        for k, v in (e.get("options") or {}).items():
            path = ("verify", key, "options", k)
            _check_option(ctx, path, k, v)
            out[k] = (v, path)
    return out


#: Hints for the options whose values are bounded (`_check_option`).
_BUDGET_HINTS = {
    "max_boxes": f"max_boxes is the work budget of the search: boxes evaluated over all "
                 f"levels (default {MAX_BOXES} up to 4 states, {MAX_BOXES}·(4/n)⁴ for n "
                 "states beyond); the result depends on it, never on time",
    "time_budget": "time_budget is a wall-clock limit in seconds: reaching it ends the run "
                   "with an error (exit 3) and no verdict, it never changes a verdict; leave "
                   "it out for no limit (max_boxes is the budget that bounds the work)",
    "gap": f"gap is the relative gap between the proved and the refuted level at which the "
           f"search stops (default {GAP})",
}


def _check_option(ctx: CheckContext, path: tuple[str, ...], k: str, v: Any) -> None:
    """Raise a located `SpecError` (exit 2) for an unknown option or a bad value."""
    if k not in OPTIONS:
        raise ctx.spec.error(path, f"unknown option {k!r} for the roa checks; known: "
                             f"{sorted(OPTIONS)}")
    typ = OPTIONS[k]
    if not isinstance(v, typ) or isinstance(v, bool):
        kind = {int: "a whole number", str: "a string", dict: "a mapping"}.get(
            typ, "a number") if not isinstance(typ, tuple) else "a number"
        raise ctx.spec.error(path, f"option {k!r}: expected {kind}, found {v!r}",
                             hint=_BUDGET_HINTS.get(k))
    bad = {"max_boxes": lambda x: not 1 <= x <= MAX_BOXES_LIMIT,
           "time_budget": lambda x: not (math.isfinite(x) and x > 0),
           "gap": lambda x: not 0 < x < 1}.get(k)
    if bad is not None and bad(v):
        want = {"max_boxes": f"a whole number of boxes from 1 to {MAX_BOXES_LIMIT}",
                "time_budget": "a number of seconds > 0", "gap": "a number in (0, 1)"}[k]
        raise ctx.spec.error(path, f"option {k!r}: expected {want}, found {v!r}",
                             hint=_BUDGET_HINTS[k])


def spec_clock(ctx: CheckContext, name: str) -> WallClock | None:
    """Return the wall-clock limit of the spec's ``time_budget`` option (None without one).

    Parameters
    ----------
    ctx
        The check context.
    name
        The controller.

    Returns
    -------
    WallClock or None
        The limit, started now, its message naming the spec line.
    """
    given = _located_options(ctx, name).get("time_budget")
    if given is None:
        return None
    v, path = given
    iss = ctx.spec.issue(path, "")
    loc = f"{iss.file}:{iss.line}" if iss.line is not None else iss.file
    return WallClock(float(v), what=f"time_budget = {float(v):g} s ({loc}: "
                     f"{'.'.join(path)})")


def min_extent_of(ctx: CheckContext, name: str, opts: Mapping[str, Any]
                  ) -> dict[str, float] | None:
    """Return the ``min_extent`` option in SI units (None when not given).

    Parameters
    ----------
    ctx
        The check context (the spec converts units).
    name
        The controller.
    opts
        The roa options (`options_for`).

    Returns
    -------
    dict or None
        Extent per state.
    """
    me = opts.get("min_extent")
    if me is None:
        return None
    return {k: float(ctx.spec.value(("verify", f"roa.{name}.certified", "options",
                                     "min_extent", k), v)) for k, v in me.items()}
