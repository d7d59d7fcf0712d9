"""Registry of check families: each family module registers its families with `register`.

A family is a function ``(ctx: CheckContext) -> Iterable[CheckResult]`` decorated with
`register` (it may return a list, or yield its results one by one so that a numerical
warning is recorded on the check it occurred in). The modules that register families are
listed in `ctrlcheck.pipeline.FAMILY_MODULES`, imported on demand (`ctrlcheck.pipeline.
discover`): a new family module must be added there (tests/test_structure.py checks it).

A family runs when it is a *default* family whose ``applies(spec)`` is true,
or when the spec's ``verify:`` section names one of its check ids. Families
get their spec-level options (thresholds, controller names) from
`CheckContext.entries`.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from functools import cached_property
from typing import TYPE_CHECKING, Any

from ctrlcheck.spec import Spec
from ctrlcheck.verify.result import CheckResult

if TYPE_CHECKING:
    from ctrlcheck.linearize import StateSpace
    from ctrlcheck.model import LinearModel, Plant


@dataclass
class CheckContext:
    """What a check family may use; derived things are computed once and shared."""

    spec: Spec
    entries: list[dict[str, Any]] = field(default_factory=list)
    #: things a report can show (trajectories, certificates, bounds), keyed by family
    artifacts: dict[str, Any] = field(default_factory=dict)
    _cache: dict[Any, Any] = field(default_factory=dict)

    @cached_property
    def model(self) -> Plant | LinearModel:
        """The derived model (cached on disk too)."""
        from ctrlcheck.model import derive_plant

        return derive_plant(self.spec)

    def linearization(self, point: str = "home", coordinates: str = "auto") -> StateSpace:
        """Linearization about ``point`` in the chosen coordinates (cached)."""
        key = ("lin", point, coordinates)
        if key not in self._cache:
            from ctrlcheck.linearize import linearize

            ss = linearize(self.model, self.spec, point=point)
            if coordinates == "outputs" or (coordinates == "auto" and ss.T is not None):
                ss = ss.in_output_coordinates()
            self._cache[key] = ss
        return self._cache[key]  # type: ignore[no-any-return]

    def memo(self, key: Any, fn: Callable[[], Any]) -> Any:
        """Compute ``fn()`` once per context under ``key`` (e.g. a simulation)."""
        if key not in self._cache:
            self._cache[key] = fn()
        return self._cache[key]


class CheckKind(StrEnum):
    """What a check asserts, which decides how far a spec may move its threshold.

    A *mathematical* check is a condition of a theorem or a property of the model
    (stability, a Lyapunov certificate, a region of attraction, the PID conditions, the
    model's identities, the accuracy of the simulation that judges): a ``verify:``
    threshold may make it stricter, never looser (`ctrlcheck.verify.semantics`). A
    *performance* check measures a requirement the user chooses (settling, L2, peak,
    overshoot, success rate): its threshold is free.
    """

    MATHEMATICAL = "mathematical"
    PERFORMANCE = "performance"


#: the kind of each family's checks, for families whose `register` call does not give one
FAMILY_KINDS: dict[str, CheckKind] = {
    "model": CheckKind.MATHEMATICAL, "linear": CheckKind.MATHEMATICAL,
    "closed_loop": CheckKind.MATHEMATICAL, "design": CheckKind.MATHEMATICAL,
    "pid": CheckKind.MATHEMATICAL, "lyapunov": CheckKind.MATHEMATICAL,
    "lyapunov_simulated": CheckKind.MATHEMATICAL, "roa": CheckKind.MATHEMATICAL,
    "roa_simulated": CheckKind.MATHEMATICAL, "audit": CheckKind.MATHEMATICAL,
    "simulate": CheckKind.PERFORMANCE, "montecarlo": CheckKind.PERFORMANCE,
}
#: check-id globs whose kind differs from their family's: whether the simulation that judges
#: the performance ran to the end and can be trusted is not a requirement to relax
CHECK_KINDS: dict[str, CheckKind] = {
    "simulate.*.completed": CheckKind.MATHEMATICAL,
    "simulate.*.integration_error": CheckKind.MATHEMATICAL,
    "simulate.*.constraint_residual": CheckKind.MATHEMATICAL,
}


#: a family returns its results, or yields them one by one (then a numerical warning is
#: attributed to the check it occurred in, see `ctrlcheck.pipeline`)
Family = Callable[[CheckContext], Iterable[CheckResult]]


@dataclass(frozen=True)
class FamilyInfo:
    """A registered family."""

    name: str
    fn: Family
    prefixes: tuple[str, ...]
    applies: Callable[[Spec], bool]
    default: bool
    order: int
    description: str
    #: check id -> the id of an earlier family's result it is listed after (None: at the end)
    after: Callable[[str], str | None] | None = None
    #: what its checks assert (`CheckKind`; None: from `FAMILY_KINDS`)
    kind: CheckKind | None = None
    #: check-id globs of this family whose kind differs from ``kind``
    check_kinds: Mapping[str, CheckKind] = field(default_factory=dict)

    @property
    def check_kind(self) -> CheckKind | None:
        """The kind of the family's checks (None: unclassified, a test refuses that)."""
        return self.kind or FAMILY_KINDS.get(self.name)


_FAMILIES: dict[str, FamilyInfo] = {}


def register(
    name: str,
    *,
    prefixes: tuple[str, ...] = (),
    applies: Callable[[Spec], bool] = lambda spec: True,
    default: bool = True,
    order: int = 100,
    after: Callable[[str], str | None] | None = None,
    kind: CheckKind | None = None,
    check_kinds: Mapping[str, CheckKind] | None = None,
) -> Callable[[Family], Family]:
    """Register a check family.

    Parameters
    ----------
    name
        Family name (``model``, ``linear``, ``closed_loop``, ``pid``, ``lyapunov``, ...).
    prefixes
        Check-id prefixes the family produces (default: ``name + "."``), used to
        match ``verify:`` entries and ``--only`` patterns to families.
    applies
        Whether the family makes sense for a spec (e.g. mechanical plants only).
    default
        Run it for every spec it applies to, even when ``verify:`` does not name it.
    order
        Families run in increasing order (cheap checks first).
    after
        For a family that completes an earlier one (e.g. simulations of its certificates):
        maps a result's check id to the id it is listed right after in the output, so the
        output order is that of one family (None, or an id not produced: at the end).
    kind
        Mathematical or performance (`CheckKind`); default: `FAMILY_KINDS` [name].
    check_kinds
        Check-id globs of the family with the other kind.
    """

    def deco(fn: Family) -> Family:
        _FAMILIES[name] = FamilyInfo(name, fn, prefixes or (name + ".",), applies, default,
                                     order, (fn.__doc__ or "").strip().splitlines()[0]
                                     if fn.__doc__ else "", after, kind,
                                     dict(check_kinds or {}))
        return fn

    return deco


def families() -> list[FamilyInfo]:
    """Every registered family, in run order."""
    return sorted(_FAMILIES.values(), key=lambda f: (f.order, f.name))


def check_kind(check_id: str) -> CheckKind | None:
    """Return the kind of check ``check_id`` (None when no registered family produces it).

    Parameters
    ----------
    check_id
        A dotted check id, e.g. ``closed_loop.lqr.stable``.

    Returns
    -------
    CheckKind or None
        A glob of `CHECK_KINDS` or of the family's ``check_kinds`` first, else the kind
        of the family whose prefix the id starts with.
    """
    for f in families():
        if not any(check_id.startswith(p) for p in f.prefixes):
            continue
        for pat, k in {**CHECK_KINDS, **f.check_kinds}.items():
            if fnmatch.fnmatchcase(check_id, pat):
                return k
        return f.check_kind
    return None
