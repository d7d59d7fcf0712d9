"""RunRecord -> standalone HTML (inline SVG) and Markdown (+ SVG files). Pure: returns text."""

from __future__ import annotations

import datetime as _dt
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import jinja2
import numpy as np
import sympy as sp

from ctrlcheck.errors import PkgError
from ctrlcheck.report import plots
from ctrlcheck.spec.schema import StateFeedback, UncertainParameter
from ctrlcheck.verify.outcome import TIMING_DETAILS, RunRecord, Status

_TEMPLATES = Path(__file__).parent / "templates"
_MAX_EXPR = 600


@dataclass
class Rendered:
    """A rendered report: the main text and the files it refers to (Markdown images)."""

    text: str
    files: dict[str, str] = field(default_factory=dict)


def _num(x: Any, digits: int = 6) -> str:
    if x is None:
        return "—"
    try:
        xf = float(x)
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(xf):
        return "—"
    if math.isinf(xf):
        return "∞" if xf > 0 else "−∞"
    return f"{xf:.{digits}g}"


def _expr(e: Any) -> str:
    if isinstance(e, sp.Basic) and e.is_number:
        try:
            return _num(float(e))
        except TypeError:
            pass
    s = sp.sstr(e)
    return s if len(s) <= _MAX_EXPR else s[:_MAX_EXPR] + f" … ({len(s)} characters)"


def _matrix(a: Any, rows: Any, cols: Any) -> dict[str, Any]:
    arr = np.atleast_2d(np.asarray(a, dtype=float))
    scale = max(1.0, float(np.abs(arr).max())) if arr.size else 1.0
    return {"rows": list(rows), "cols": list(cols),
            "data": [[("0" if abs(v) < 1e-13 * scale else _num(v, 5)) for v in r] for r in arr]}


def build_view(rec: RunRecord) -> dict[str, Any]:
    """Everything the templates show, as plain data."""
    spec = rec.spec
    ctx = rec.context
    assert spec is not None and ctx is not None
    m = spec.model
    view: dict[str, Any] = {
        "name": spec.name, "title": m.title or spec.name, "source": m.source,
        "references": m.references, "path": rec.spec_path, "sha256": rec.spec_sha256,
        "versions": rec.versions, "command": rec.command or f"ctrlcheck report {rec.spec_path}",
        "generated": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "counts": rec.counts(), "exit_code": rec.exit_code, "duration": f"{rec.duration_s:.2f}",
        "plots": {},
    }
    params = []
    for name, raw in m.parameters.items():
        expr = spec.parameter_exprs.get(name)
        derived = expr is not None and name not in spec.symbols
        rng = spec.ranges.get(name)
        params.append({"name": name, "value": _num(spec.nominal.get(name)),
                       "expression": _expr(expr) if derived else "",
                       "range": f"[{_num(rng[0])}, {_num(rng[1])}]" if rng else "",
                       "uncertain": isinstance(raw, UncertainParameter)})
    view["parameters"] = params
    view["kind"] = m.plant.kind
    # derived model
    try:
        model = ctx.model
    except PkgError as exc:
        model = None
        view["model_error"] = str(exc)
    if model is not None and model.kind != "linear":
        sym = model.symbolic  # type: ignore[union-attr]
        coords = list(sym.coordinates)
        view["model"] = {
            "coordinates": coords, "independent": list(sym.independent),
            "inputs": list(model.inputs),
            "M": [[_expr(sym.M[i, j]) for j in range(sym.M.cols)] for i in range(sym.M.rows)],
            "C": [[_expr(sym.C[i, j]) for j in range(sym.C.cols)] for i in range(sym.C.rows)],
            "g": [_expr(sym.g[i]) for i in range(sym.g.rows)],
            "constraints": [_expr(c) for c in sym.constraints],
            "actuators": [{"input": a.name, "coordinate": a.coordinate, "kind": a.kind,
                           "gain": _expr(a.gain), "inertia": _expr(a.inertia),
                           "limit": _expr(a.limit) if a.limit is not None else "—"}
                          for a in sym.actuators],
            "C_is_christoffel": sym.C_is_christoffel,
        }
    # linearization
    lin = None
    try:
        lin = ctx.linearization("home")
    except PkgError as exc:
        view["linearization_error"] = str(exc)
    if lin is not None:
        from ctrlcheck.linearize import decouple

        eig = np.linalg.eigvals(lin.A)
        view["linearization"] = {
            "point": lin.point, "method": lin.method, "A": _matrix(lin.A, lin.states, lin.states),
            "B": _matrix(lin.B, lin.states, lin.inputs),
            "eigenvalues": [f"{z.real:.6g}{z.imag:+.6g}j" for z in eig],
            "blocks": [{"states": list(b.states), "inputs": list(b.inputs)}
                       for b in decouple(lin)],
        }
    outcomes = rec.outcomes
    ctrl = next((o.result for o in outcomes if o.result.check_id == "linear.controllable"), None)
    if ctrl is not None:
        view["controllability"] = {
            "rank": ctrl.details.get("rank"), "n": ctrl.details.get("n"),
            "condition": _num(ctrl.details.get("condition_number"), 4),
            "modes": [{"eigenvalue": f"{p['eigenvalue'][0]:.6g}{p['eigenvalue'][1]:+.6g}j",
                       "pbh": _num(p["pbh"], 3), "status": p["status"],
                       "states": ", ".join(p["states"])}
                      for p in ctrl.details.get("pbh", [])]}
    # controllers and poles
    ctrls, poles = [], {}
    for name, c in m.controllers.items():
        entry: dict[str, Any] = {"name": name, "kind": c.kind, "note": c.note}
        if isinstance(c, StateFeedback) and c.K is not None:
            states = c.states or (list(lin.states) if lin is not None else [])
            entry["K"] = _matrix([[spec.value(("controllers", name, "K", i, j), v)
                                   for j, v in enumerate(r)] for i, r in enumerate(c.K)],
                                 list(lin.inputs) if lin is not None else
                                 [f"u{i + 1}" for i in range(len(c.K))], states)
        elif not isinstance(c, StateFeedback):
            entry["gains"] = {g: getattr(c, g) for g in ("Kp", "Kv", "Ki", "alpha")
                              if getattr(c, g, None) is not None}
        res = next((o.result for o in outcomes
                    if o.result.check_id == f"closed_loop.{name}.stable"), None)
        if res is not None:
            eig = res.details.get("eigenvalues", [])
            entry["poles"] = [f"{p[0]:.5g}{p[1]:+.5g}j" for p in eig]
            poles[name] = eig
        ctrls.append(entry)
    view["controllers"] = ctrls
    if poles:
        view["plots"]["poles"] = plots.pole_map(poles)
    # verification table
    view["results"] = [_result_row(o) for o in outcomes]
    view["lyapunov"] = [_result_row(o, with_details=True) for o in outcomes
                        if o.result.check_id.startswith("lyapunov.")]
    view["robustness"] = [r for r in view["lyapunov"] if "robust" in r["id"]]
    view["bounds"] = [_result_row(o, with_details=True) for o in outcomes
                      if o.result.check_id.startswith("bounds.")]
    view["simulations"] = []
    sims = ctx.artifacts.get("simulate") or []
    for k, sim in enumerate(sims if isinstance(sims, list) else []):
        try:
            svg = plots.time_series(sim["t"], sim["signals"], sim["labels"],
                                    title=sim.get("title", f"simulation {k + 1}"))
        except (KeyError, ValueError, TypeError):
            continue
        key = f"sim{k + 1}"
        view["plots"][key] = svg
        view["simulations"].append({"key": key, "title": sim.get("title", key),
                                    "metrics": sim.get("metrics", {})})
    ell = ctx.artifacts.get("ellipsoid") or _ellipsoid_slice(outcomes)
    if isinstance(ell, dict) and "P" in ell:
        try:
            view["plots"]["ellipsoid"] = plots.ellipse(ell["P"], labels=tuple(ell["labels"]),
                                                       title=ell.get("title", "invariant "
                                                                     "ellipsoid (slice)"),
                                                       points=ell.get("points"))
        except (KeyError, ValueError, TypeError, np.linalg.LinAlgError):
            pass
    view["constants"] = _constants(ctx, model)
    return view


def _ellipsoid_slice(outcomes: list[Any]) -> dict[str, Any] | None:
    """2-D slice of the first certified invariant ellipsoid {xᵀPx ≤ 1} (other states 0).

    The plane is the first direction the certificate maximized (e.g. the pendulum tilt)
    and its rate when the state has one, else the first two states.
    """
    for o in outcomes:
        r = o.result
        d = r.details
        if not r.check_id.endswith(".saturated") or "P" not in d or "states" not in d:
            continue
        states = list(d["states"])
        P = np.asarray(d["P"], dtype=float)
        raw = d.get("directions")
        dirs = np.atleast_2d(np.asarray(raw if raw is not None else [], dtype=float))
        i = int(np.argmax(np.abs(dirs[0]))) if dirs.size else 0
        rate = f"{states[i]}_dot"
        j = states.index(rate) if rate in states else (1 if i != 1 else 0)
        idx = [i, j]
        return {"P": P[np.ix_(idx, idx)].tolist(), "labels": (states[i], states[j]),
                "title": f"{r.check_id}: slice of xᵀPx ≤ 1 (other states 0), {r.verdict.value}"}
    return None


def _constants(ctx: Any, model: Any) -> list[dict[str, str]]:
    """Certified model constants of Pérez Méndez 2022, §2.6 for unconstrained mechanical plants."""
    if model is None or model.kind == "linear" or getattr(model, "constrained", False):
        return []
    try:
        from ctrlcheck.verify.bounds import certified_bounds

        b = ctx.memo(("report.bounds", 1e-3),
                     lambda: certified_bounds(model, gap=1e-3, max_nodes=100_000))  # work, not s
    except (PkgError, ValueError, ImportError):
        return []
    return [{"name": k, "lower": _num(c.lower), "upper": _num(c.upper), "equation": c.equation,
             "gap": _num(c.gap, 3), "converged": "yes" if c.converged else "no",
             "note": c.unbounded or ""} for k, c in b.constants.items()]


def _result_row(o: Any, *, with_details: bool = False) -> dict[str, Any]:
    r = o.result
    label = r.verdict.value
    if o.status is Status.XFAIL:
        label = "fail (documented)"
    elif o.status is Status.XPASS:
        label = "pass (documented failure now passes)"
    row = {"id": r.check_id, "verdict": label, "css": o.status.value if o.status in (
        Status.XFAIL, Status.XPASS) else r.verdict.value,
        "measured": _num(r.measured), "bound": f"{r.sense} {_num(r.bound)}",
        "margin": _num(r.margin), "equation": r.equation, "note": o.note or "",
        "reason": str(r.details.get("reason", ""))}
    if with_details:
        row["details"] = {k: v for k, v in r.details.items()  # wall times are not shown:
                          if k not in ("reason",) and k not in TIMING_DETAILS  # reproducible
                          and not isinstance(v, list | dict)}
        P = r.details.get("P")
        if P is not None:
            row["P"] = _matrix(P, range(len(P)), range(len(P)))
    return row


def _env() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(_TEMPLATES)),
                             autoescape=jinja2.select_autoescape(["html"]),
                             undefined=jinja2.StrictUndefined, trim_blocks=True,
                             lstrip_blocks=True)
    # a Markdown table cell may not contain a bare "|" or a newline
    env.filters["md"] = lambda s: str(s).replace("|", "\\|").replace("\n", " ")
    return env


def render_html(rec: RunRecord, view: dict[str, Any] | None = None) -> Rendered:
    """One standalone HTML file: inline CSS and SVG, no network access needed."""
    view = view or build_view(rec)
    text = _env().get_template("report.html.j2").render(v=view)
    return Rendered(text)


def render_markdown(rec: RunRecord, view: dict[str, Any] | None = None) -> Rendered:
    """Markdown text plus the SVG files it links (``<name>-<plot>.svg``)."""
    view = view or build_view(rec)
    files = {f"{view['name']}-{k}.svg": svg for k, svg in view["plots"].items()}
    text = _env().get_template("report.md.j2").render(v=view)
    return Rendered(text, files)
