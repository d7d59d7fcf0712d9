"""Exception hierarchy of ctrlcheck (imports nothing from ctrlcheck).

`PkgError` is the one base the CLI catches; everything a user can cause
(bad spec, singular configuration, solver failure) is one of its subclasses.
Checks never raise: they return `CheckResult` (see `ctrlcheck.verify.result`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass


class PkgError(Exception):
    """Base class of every error ctrlcheck reports to a user."""

    exit_code: int = 2


@dataclass(frozen=True)
class SpecIssue:
    """One problem in a spec file, with its location.

    Prints as ``specs/cartpole.yaml:14:7: plant.params.m: must be > 0 (got -0.5)``
    followed by ``hint: ...`` when there is one.
    """

    file: str
    path: tuple[str | int, ...]
    line: int | None
    column: int | None
    message: str
    hint: str | None = None

    def __str__(self) -> str:
        """Format as ``file:line:column: field: message`` (+ ``hint:`` line)."""
        loc = self.file
        if self.line is not None:
            loc += f":{self.line}"
            if self.column is not None:
                loc += f":{self.column}"
        field = ".".join(str(p) for p in self.path) or "<root>"
        text = f"{loc}: {field}: {self.message}"
        if self.hint:
            text += f"\n  hint: {self.hint}"
        return text


class SpecError(PkgError):
    """A spec file is malformed or describes a non-physical plant.

    Carries every problem found (they are reported at once), each with a
    ``file:line:column`` location and the field path.
    """

    def __init__(self, issues: Sequence[SpecIssue]):
        self.issues = tuple(issues)
        super().__init__("\n".join(str(i) for i in self.issues))

    @classmethod
    def single(
        cls,
        file: str,
        path: tuple[str | int, ...],
        message: str,
        *,
        line: int | None = None,
        column: int | None = None,
        hint: str | None = None,
    ) -> SpecError:
        """Build a `SpecError` holding one issue."""
        return cls([SpecIssue(file, path, line, column, message, hint)])


class ExprError(PkgError):
    """An expression in a spec uses something outside the whitelist."""

    def __init__(self, message: str, *, column: int | None = None):
        self.column = column
        super().__init__(message)


class ModelError(PkgError):
    """The model cannot be evaluated where asked (e.g. a singular configuration)."""


class LinearizationError(PkgError):
    """The requested operating point is not an equilibrium, or linearization failed."""


class SynthesisError(PkgError):
    """A controller could not be designed (e.g. the pair is not stabilizable)."""


class SolverError(PkgError):
    """A numerical solver failed in a way that leaves no candidate to re-check."""

    exit_code = 3


class WallClockLimit(PkgError):
    """A wall-clock limit the user asked for (e.g. ``--time-budget``) was reached: no verdict.

    Results depend on work budgets only (boxes, bisection steps, samples); a limit in
    seconds can stop a run, never change its verdict, so reaching one is an error
    (exit 3) that names it.
    """

    exit_code = 3


class UsageError(PkgError):
    """A command-line argument is malformed (e.g. ``--at q1=abc``)."""


class SimulationError(PkgError):
    """A simulation cannot be set up or run as asked (an unknown controller, a bad horizon)."""


class SweepError(PkgError):
    """A Monte Carlo sweep cannot be set up as asked.

    Nothing to sample, a bad sample count, chunk size or scheduler, a plant the batch
    simulator cannot run.
    """
