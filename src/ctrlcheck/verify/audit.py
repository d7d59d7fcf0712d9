"""Audit a printed linear model against the derived linearization, entry by entry."""

from __future__ import annotations

import numpy as np

from ctrlcheck.linearize import StateSpace
from ctrlcheck.verify.result import CheckResult


def audit_linear(derived: StateSpace, printed: StateSpace, *, rtol: float = 0.01,
                 equation: str = "printed model",
                 printed_text: dict[str, list[list[str]]] | None = None) -> list[CheckResult]:
    """One result per entry of A and B where either model is nonzero.

    States and inputs are matched by name (the printed model's order may differ).
    ``measured`` is |printed − derived| / max(|printed|, |derived|), bound ``rtol``;
    the details carry both values so a reader sees what is printed and what is right,
    and ``printed_text`` (the spec's entry as written, e.g. ``b`` of Alvarado, Campa &
    Ollervides, eq. (12))
    names the printed symbol in the result's equation.
    """
    missing = sorted(set(printed.states) - set(derived.states)) + \
        sorted(set(printed.inputs) - set(derived.inputs))
    out: list[CheckResult] = []
    if missing:
        out.append(CheckResult.inconclusive(
            "audit.names", reason=f"the printed model names {missing}, which the derived "
            f"linearization (states {list(derived.states)}, inputs {list(derived.inputs)}) "
            "does not have", equation=equation))
        return out
    si = [derived.states.index(s) for s in printed.states]
    ui = [derived.inputs.index(u) for u in printed.inputs]
    Ad = derived.A[np.ix_(si, si)]
    Bd = derived.B[np.ix_(si, ui)]
    for key, P, D, cols in (("A", printed.A, Ad, printed.states),
                            ("B", printed.B, Bd, printed.inputs)):
        scale = max(float(np.abs(P).max()), float(np.abs(D).max()), 1e-300)
        for i, row in enumerate(printed.states):
            for j, col in enumerate(cols):
                p, d = float(P[i, j]), float(D[i, j])
                if abs(p) < 1e-12 * scale and abs(d) < 1e-12 * scale:
                    continue
                rel = abs(p - d) / max(abs(p), abs(d))
                text = (printed_text or {}).get(key)
                raw = str(text[i][j]) if text is not None else ""
                out.append(CheckResult.from_bound(
                    f"audit.{key}.{row}.{col}", measured=rel, bound=rtol, sense="<=",
                    equation=f"{equation}: printed entry {raw!s}" if raw else equation,
                    details={"printed": p, "derived": d, "printed_entry": raw,
                             "meaning": f"∂({row})'/∂{col}"}))
    return out


def printed_entries(paper: object) -> dict[str, list[list[str]]]:
    """Return the A and B entries of a ``linear`` spec as written (for naming printed symbols)."""
    from ctrlcheck.spec import Spec
    from ctrlcheck.spec.schema import LinearPlant

    assert isinstance(paper, Spec)
    plant = paper.model.plant
    if not isinstance(plant, LinearPlant):
        return {}
    return {"A": [[str(v) for v in r] for r in plant.A],
            "B": [[str(v) for v in r] for r in plant.B]}


from ctrlcheck.verify.registry import CheckContext, register  # noqa: E402


@register("audit", default=False, order=90)
def audit_family(ctx: CheckContext) -> list[CheckResult]:
    """Entry-by-entry audit of a printed linear model (``options: {against: FILE}``)."""
    from pathlib import Path

    from ctrlcheck.linearize import linearize
    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec import load_spec

    out: list[CheckResult] = []
    for e in ctx.entries:
        against = (e.get("options") or {}).get("against")
        if not against:
            continue
        path = Path(against)
        if not path.is_absolute():
            path = ctx.spec.path.parent / path
        paper = load_spec(path)
        printed = linearize(derive_plant(paper), paper)
        rtol = float((e.get("options") or {}).get("rtol", 0.01))
        out += audit_linear(ctx.linearization(e.get("point") or "home"), printed, rtol=rtol,
                            equation=paper.model.source or paper.model.title or paper.name,
                            printed_text=printed_entries(paper))
    return out
