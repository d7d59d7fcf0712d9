"""Typed check results (a contract: reports, JSON output and tests key on them).

A check never raises for a property that fails: it returns a `CheckResult`
whose verdict is derived from the measured number and the bound by
`CheckResult.from_bound` (or is `INCONCLUSIVE` with a stated reason from
`CheckResult.inconclusive`); no verdict is set by hand.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from contextvars import ContextVar
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any, Literal


class Verdict(StrEnum):
    """Outcome of a check."""

    PASS = "pass"
    FAIL = "fail"
    INCONCLUSIVE = "inconclusive"


Sense = Literal["<=", ">="]


#: Called with every `CheckResult` as it is created, or None (the default). The pipeline sets
#: it while a check family runs, to attribute each numerical warning to the check whose
#: computation raised it (the next result created after the warning).
RESULT_CREATED: ContextVar[Callable[[CheckResult], None] | None] = ContextVar(
    "ctrlcheck_result_created", default=None)


@dataclass(frozen=True, slots=True)
class CheckResult:
    """One verified property: the number measured, the bound, the margin, the source.

    Attributes
    ----------
    check_id
        Dotted, stable id (``model.skew_symmetry``, ``lqr.closed_loop_stable``).
    verdict
        Set only by `from_bound` or `inconclusive`.
    measured
        The number the check computed (e.g. ``max |Ṁ − 2C + (Ṁ − 2C)ᵀ|``).
    bound
        The bound it is compared with.
    sense
        ``"<="``: pass when measured <= bound; ``">="``: pass when measured >= bound.
    margin
        Signed; >= 0 means satisfied (``"<="``: bound − measured).
    equation
        Where the property comes from (``"Pérez Méndez 2022 property 2.7"``).
    details
        Anything a reader needs to reproduce it: configuration where it fails,
        tolerance, solver and status, matrices.
    """

    check_id: str
    verdict: Verdict
    measured: float
    bound: float
    sense: Sense
    margin: float
    equation: str
    details: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        """Report the new result to `RESULT_CREATED`, if a run is listening."""
        hook = RESULT_CREATED.get()
        if hook is not None:
            hook(self)

    @classmethod
    def from_bound(
        cls,
        check_id: str,
        *,
        measured: float,
        bound: float,
        sense: Sense,
        equation: str,
        tolerance: float = 0.0,
        details: Mapping[str, Any] | None = None,
    ) -> CheckResult:
        """Build a result whose verdict follows from the margin.

        The verdict is PASS when margin > tolerance, FAIL when margin < −tolerance,
        and INCONCLUSIVE when ``|margin| <= tolerance`` (too close to call at
        the stated numerical accuracy) or when the measurement is NaN.
        """
        m = float(measured)
        b = float(bound)
        margin = (b - m) if sense == "<=" else (m - b)
        if math.isnan(margin):
            verdict = Verdict.INCONCLUSIVE
        elif margin > tolerance or (tolerance == 0.0 and margin == 0.0):
            verdict = Verdict.PASS
        elif margin < -tolerance:
            verdict = Verdict.FAIL
        else:
            verdict = Verdict.INCONCLUSIVE
        d = dict(details or {})
        if tolerance:
            d.setdefault("tolerance", tolerance)
        return cls(check_id, verdict, m, b, sense, margin, equation, d)

    @classmethod
    def inconclusive(
        cls,
        check_id: str,
        *,
        reason: str,
        equation: str,
        measured: float = math.nan,
        bound: float = math.nan,
        sense: Sense = "<=",
        details: Mapping[str, Any] | None = None,
    ) -> CheckResult:
        """Return a result that cannot be decided (no candidate, bounds straddle, solver failed)."""
        d = dict(details or {})
        d["reason"] = reason
        margin = math.nan
        if not (math.isnan(measured) or math.isnan(bound)):
            margin = (bound - measured) if sense == "<=" else (measured - bound)
        return cls(check_id, Verdict.INCONCLUSIVE, float(measured), float(bound), sense,
                   margin, equation, d)

    @property
    def passed(self) -> bool:
        """True when the verdict is PASS."""
        return self.verdict is Verdict.PASS

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form: NaN becomes None, ±inf the strings "inf" / "-inf".

        Every number is written at the precision its computation guarantees
        (`ctrlcheck.verify.precision`); ``precision`` states the rule used: the relative
        precision ``rel``, the absolute tolerance ``abs`` and the grid ``step`` of
        measured and margin.
        """
        from ctrlcheck.verify.precision import rounded_fields

        f = rounded_fields(self)

        def num(x: float) -> float | str | None:
            if math.isnan(x):
                return None
            if math.isinf(x):
                return "inf" if x > 0 else "-inf"
            return x

        return {
            "check_id": self.check_id,
            "verdict": self.verdict.value,
            "measured": num(f["measured"]),
            "bound": num(f["bound"]),
            "sense": self.sense,
            "margin": num(f["margin"]),
            "equation": self.equation,
            "details": jsonable(f["details"]),
            "precision": f["precision"],
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> CheckResult:
        """Inverse of `to_dict` (None becomes NaN)."""

        def num(x: Any) -> float:
            return math.nan if x is None else float(x)

        return cls(d["check_id"], Verdict(d["verdict"]), num(d["measured"]), num(d["bound"]),
                   d["sense"], num(d["margin"]), d["equation"], dict(d.get("details", {})))


def jsonable(x: Any) -> Any:
    """``x`` with numpy values, NaN, infinities and complex numbers made JSON-safe.

    Parameters
    ----------
    x
        Nested mappings, sequences, numpy arrays and scalars.

    Returns
    -------
    Any
        The same structure of plain Python values: NaN becomes None, ``inf`` the string
        ``"inf"``, a complex number ``[re, im]``.
    """
    import numpy as np

    if isinstance(x, Mapping):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, np.generic):
        return jsonable(x.item())
    if isinstance(x, float) and math.isnan(x):
        return None
    if isinstance(x, float) and math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if isinstance(x, complex):
        return [x.real, x.imag]
    return x


def worst(results: list[CheckResult]) -> Verdict:
    """FAIL if any failed, else INCONCLUSIVE if any was, else PASS."""
    verdicts = {r.verdict for r in results}
    if Verdict.FAIL in verdicts:
        return Verdict.FAIL
    if Verdict.INCONCLUSIVE in verdicts:
        return Verdict.INCONCLUSIVE
    return Verdict.PASS
