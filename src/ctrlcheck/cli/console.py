"""Terminal output: one rich Console for data (stdout), one for diagnostics (stderr).

Both use ``markup=False, highlight=False`` so user text is never read as markup;
rich honours ``NO_COLOR`` and turns styling off when the stream is not a TTY.
"""

from __future__ import annotations

import json
import math
import os
import sys
from typing import Any

from rich.console import Console
from rich.table import Table

from ctrlcheck.verify.result import CheckResult, Verdict


def _width(stream: object) -> int | None:
    """Terminal width on a TTY; 160 columns (or $COLUMNS) when piped, so tables stay legible."""
    isatty = getattr(stream, "isatty", None)
    if callable(isatty) and isatty():
        return None
    return int(os.environ.get("COLUMNS", "160"))


def _make(stderr: bool) -> Console:
    return Console(stderr=stderr, markup=False, highlight=False, soft_wrap=True,
                   width=_width(sys.stderr if stderr else sys.stdout))


out = _make(False)
err = _make(True)

_STYLE = {Verdict.PASS: "green", Verdict.FAIL: "bold red", Verdict.INCONCLUSIVE: "yellow"}


def reset_consoles() -> None:
    """Re-create the consoles (so tests capturing sys.stdout/sys.stderr see the output)."""
    global out, err
    out = _make(False)
    err = _make(True)


def fmt(x: float, digits: int = 6) -> str:
    """Format a number for a table: NaN shows as '—'."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    return f"{x:.{digits}g}"


def results_table(results: list[CheckResult], title: str | None = None,
                  statuses: list[Any] | None = None) -> Table:
    """Rich table of check results: id, verdict, measured, bound, margin, equation.

    With ``statuses`` (pipeline outcomes), a documented failure shows as ``FAIL
    (expected)``, a documented inconclusive result as ``INCONCLUSIVE (expected)`` (the
    words of the reports, `ctrlcheck.report.summary`) and a documented failure that now
    passes as XPASS.
    """
    t = Table(title=title, show_lines=False)
    for col in ("check", "verdict", "measured", "bound", "margin", "equation"):
        t.add_column(col, overflow="fold", no_wrap=col != "equation")
    for i, r in enumerate(results):
        label, style = r.verdict.value.upper(), _STYLE[r.verdict]
        if statuses is not None:
            st = statuses[i].status.value
            if st == "xfail":
                label, style = "FAIL (expected)", "yellow"
            elif st == "ok" and r.verdict is Verdict.INCONCLUSIVE:
                label = "INCONCLUSIVE (expected)"
            elif st == "xpass":
                label, style = "XPASS", "bold red"
        t.add_row(r.check_id, label, fmt(r.measured), f"{r.sense} {fmt(r.bound)}",
                  fmt(r.margin), r.equation, style=style)
    return t


def print_json(data: Any) -> None:
    """Write JSON data to stdout (plain print, not rich, so it stays parseable)."""
    print(json_text(data))


def json_text(data: Any) -> str:
    """JSON text of ``data`` (NaN as null, numpy values as numbers), indented, stable."""
    from ctrlcheck.verify.result import jsonable

    return json.dumps(jsonable(data), indent=2, allow_nan=False, default=_default)


def _default(o: Any) -> Any:
    import numpy as np

    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(f"not JSON serializable: {type(o).__name__}")
