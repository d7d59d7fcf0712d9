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

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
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


_FAMILIES: dict[str, FamilyInfo] = {}


def register(
    name: str,
    *,
    prefixes: tuple[str, ...] = (),
    applies: Callable[[Spec], bool] = lambda spec: True,
    default: bool = True,
    order: int = 100,
    after: Callable[[str], str | None] | None = None,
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
    """

    def deco(fn: Family) -> Family:
        _FAMILIES[name] = FamilyInfo(name, fn, prefixes or (name + ".",), applies, default,
                                     order, (fn.__doc__ or "").strip().splitlines()[0]
                                     if fn.__doc__ else "", after)
        return fn

    return deco


def families() -> list[FamilyInfo]:
    """Every registered family, in run order."""
    return sorted(_FAMILIES.values(), key=lambda f: (f.order, f.name))
