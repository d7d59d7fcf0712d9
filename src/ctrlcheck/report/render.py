"""RunRecord -> standalone HTML (inline SVG) and Markdown (+ SVG files). Pure: returns text.

A report opens with what a reviewer needs first: a verdict banner (with the exit
code), then every failed, unexpectedly passing and inconclusive check, each linked
to its row, then a table of contents. Matrices are labelled by state and input
names with their units; certificates are shown as formatted matrices with a
statement of what was proven, and the raw solver data is folded away. Output is
deterministic: no dates, no timings, fixed SVG hash salt (`ctrlcheck.report.plots`).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import jinja2
import numpy as np
import sympy as sp

from ctrlcheck.errors import PkgError
from ctrlcheck.model import Plant
from ctrlcheck.report import escape, plots, summary
from ctrlcheck.report.bibliography import cited
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import StateFeedback, UncertainParameter
from ctrlcheck.verify.outcome import TIMING_DETAILS, Outcome, RunRecord, Status
from ctrlcheck.verify.precision import result_precision, rounded, rounded_result
from ctrlcheck.verify.registry import CheckContext
from ctrlcheck.verify.result import Verdict

_TEMPLATES = Path(__file__).parent / "templates"
_MAX_EXPR = 600
_MAX_DETAIL = 300
#: detail keys that are wall-clock timings: left out so reports are byte-identical
_TIMING = re.compile(r"(_time|elapsed|_s)$")
#: details worth a line in a certificate's statement (the rest is folded away)
_HEADLINE = {"decay_rate": "decay rate (1/s)", "best_rate_bound": "best rate possible (1/s)",
             "worst_vertex_decay_rate": "worst vertex decay rate (1/s)",
             "tilt_deg": "largest certified tilt (deg)", "beta": "extent along the "
             "maximized direction", "gamma": "γ", "converged": "simulations converged",
             "diverged": "simulations diverged"}


@dataclass
class Rendered:
    """A rendered report: the main text and the files it refers to (Markdown images)."""

    text: str
    files: dict[str, str] = field(default_factory=dict)


def report_stem(spec_path: str | Path) -> str:
    """File name (without extension) of a spec's report: the spec file's stem.

    ``specs/arm.yaml`` -> ``arm`` (-> ``reports/arm.html``, ``reports/arm.md``).
    """
    return Path(spec_path).stem


#: a row's number (``—``, ``∞``, yes/no, else 6 significant digits)
_num = summary.number


def _expr(e: Any) -> str:
    if isinstance(e, sp.Basic) and e.is_number:
        try:
            return _num(float(e))
        except TypeError:
            pass
    s = str(sp.sstr(e))
    return s if len(s) <= _MAX_EXPR else s[:_MAX_EXPR] + f" … ({len(s)} characters)"


def _label(name: str, units: Mapping[str, str]) -> str:
    u = units.get(name, "")
    return f"{name} ({u})" if u else name


def _matrix(a: Any, rows: Sequence[str], cols: Sequence[str],
            units: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Format a matrix for the templates: rows and columns labelled ``name (unit)``."""
    arr = np.atleast_2d(np.asarray(a, dtype=float))
    units = units or {}
    scale = max(1.0, float(np.abs(arr).max())) if arr.size else 1.0
    return {"rows": [_label(r, units) for r in rows], "cols": [_label(c, units) for c in cols],
            "data": [[("0" if abs(v) < 1e-13 * scale else _num(v, 5)) for v in r] for r in arr]}


def _is_numeric_list(v: Any, depth: int) -> bool:
    try:
        arr = np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        return False
    return arr.ndim == depth and arr.size > 0


def _inline(v: Any) -> str:
    """Return a detail value as short readable text (never a Python repr)."""
    if v is None or isinstance(v, bool | int | float | np.generic):
        return _num(v)
    if isinstance(v, str):
        return v
    if isinstance(v, Mapping):
        return "; ".join(f"{k} = {_inline(x)}" for k, x in v.items())
    if isinstance(v, Sequence | np.ndarray):
        items = list(v)
        if items and all(isinstance(x, Mapping) for x in items):
            head = " | ".join(_inline(x) for x in items[:3])
            return head + (f" | … ({len(items)} in all)" if len(items) > 3 else "")
        if _is_numeric_list(items, 2):
            return "[" + "; ".join(", ".join(_num(x, 4) for x in r) for r in items) + "]"
        return ", ".join(_inline(x) for x in items)
    return str(v)


def _details(details: Mapping[str, Any], states: Sequence[str],
             units: Mapping[str, str]) -> list[dict[str, Any]]:
    """Solver data as rows: square matrices over the states are labelled tables, the rest text."""
    out: list[dict[str, Any]] = []
    n = len(states)
    for k, v in details.items():
        if k in ("reason", "P", "states") or k in TIMING_DETAILS or _TIMING.search(k):
            continue
        if _is_numeric_list(v, 2):
            arr = np.asarray(v, dtype=float)
            rows = list(states) if arr.shape[0] == n else [str(i + 1) for i in
                                                            range(arr.shape[0])]
            cols = list(states) if arr.shape[1] == n else [str(j + 1) for j in
                                                            range(arr.shape[1])]
            out.append({"key": k, "matrix": _matrix(arr, rows, cols, units)})
            continue
        text = _inline(v)
        if len(text) > _MAX_DETAIL:
            text = text[:_MAX_DETAIL] + f" … ({len(text)} characters)"
        out.append({"key": k, "text": text})
    return out


# ----- units ----------------------------------------------------------------------------------
_LINEAR_NAME = re.compile(r"^(x|y|z|d|s|p)(\d|_|$)")


def _coordinate_units(model: Any) -> dict[str, str]:
    """Return rad or m per coordinate.

    m for prismatic joints, and for Lagrangian coordinates named like a position (x, y, z,
    d1, ...) that no sine or cosine takes as argument.
    """
    if model is None or model.kind == "linear":
        return {}
    chain = getattr(model, "chain", None)
    if chain is not None:  # rigid-body plant (URDF / Pinocchio): the joint kinds say it
        return {c: ("m" if k == "prismatic" else "rad")
                for c, k in zip(model.coordinates, chain.kinds, strict=False)}
    sym = model.symbolic
    trig_args: set[sp.Symbol] = set()
    exprs = [*sym.M, *sym.g] + ([sym.potential] if sym.potential is not None else [])
    for e in exprs:
        if isinstance(e, sp.Basic):
            for f in e.atoms(sp.sin, sp.cos, sp.tan):
                trig_args |= f.free_symbols
    types = sym.joint_types or ("revolute",) * len(sym.coordinates)
    out = {}
    for c, s, typ in zip(sym.coordinates, sym.q, types, strict=False):
        linear = typ == "prismatic" or (sym.kind not in ("serial_dh",) and s not in trig_args
                                         and bool(_LINEAR_NAME.match(c)))
        out[c] = "m" if linear else "rad"
    return out


def _units(model: Any) -> dict[str, str]:
    """Return the unit of every coordinate, velocity and input name of a mechanical model."""
    cu = _coordinate_units(model)
    if not cu:
        return {}
    units = dict(cu)
    units.update({f"{c}_dot": f"{u}/s" for c, u in cu.items()})
    # PID certificate states: the position error and its integral (Pérez Méndez 2022, §3.4)
    units.update({f"e_{c}": u for c, u in cu.items()})
    units.update({f"int_e_{c}": f"{u} s" for c, u in cu.items()})
    for a in model.symbolic.actuators:
        units[a.name] = "V" if a.kind == "dc_motor" else (
            "N" if cu.get(a.coordinate) == "m" else "N m")
    return units


# ----- verdicts -------------------------------------------------------------------------------
def _banner(rec: RunRecord) -> dict[str, Any]:
    return summary.banner(rec.outcomes, rec.exit_code, _num)


def _anchor(prefix: str, check_id: str) -> str:
    return prefix + re.sub(r"[^A-Za-z0-9_-]+", "-", check_id)


def _cert_states(o: Any, outcomes: Sequence[Any]) -> list[str]:
    """Return the state names of a certificate.

    Its own, else those of its controller's other certificates (e.g. the simulation
    re-check of ``lyapunov.<controller>.saturated``).
    """
    own = o.result.details.get("states")
    if own:
        return [str(s) for s in own]
    prefix = o.result.check_id.rsplit(".", 1)[0] + "."
    for other in outcomes:
        d = other.result.details
        if other.result.check_id.startswith(prefix) and d.get("states"):
            return [str(s) for s in d["states"]]
    return []


def _result_row(o: Any, *, units: Mapping[str, str] | None = None,
                with_details: bool = False, states: Sequence[str] | None = None,
                lines: Mapping[str, int] | None = None,
                refuted: Mapping[str, str] | None = None) -> dict[str, Any]:
    r = rounded_result(o.result)  # numbers at the precision their computation guarantees
    why = (refuted or {}).get(r.check_id)
    label, css = summary.row_verdict(o, line=(lines or {}).get(r.check_id), refuted=why)
    row: dict[str, Any] = {
        "id": r.check_id, "anchor": _anchor("check-", r.check_id),
        "cert": _anchor("cert-", r.check_id), "verdict": label, "css": css,
        "cat": summary.category(o), "result": summary.result_text(r, _num),
        "refuted": why or "", "linearized": summary.linearized(r.check_id),
        "measured": _num(r.measured), "bound": f"{r.sense} {_num(r.bound)}",
        "margin": _num(r.margin), "equation": r.equation, "note": o.note or "",
        "reason": str(r.details.get("reason", "")), "status": o.status.value}
    if with_details:
        states = list(states) if states is not None else [
            str(s) for s in r.details.get("states", [])]
        units = units or {}
        row["details"] = _details(r.details, states, units)
        row["statement"] = _statement(o, why)
        row["headline"] = [{"key": label_, "value": _inline(r.details[k])}
                           for k, label_ in _HEADLINE.items() if k in r.details]
        P = r.details.get("P")
        if P is not None and _is_numeric_list(P, 2):
            n = len(P)
            names = states if len(states) == n else [str(i + 1) for i in range(n)]
            row["P"] = _matrix(P, names, names, units)
            # of the certified P itself (a rounded copy can have a negative eigenvalue)
            w = rounded(np.linalg.eigvalsh(np.asarray(o.result.details["P"], dtype=float)),
                        result_precision(o.result.details)[0])
            row["P_summary"] = f"{n}×{n}, eigenvalues in [{_num(w[0], 4)}, {_num(w[-1], 4)}]"
            row["P_folded"] = n > 4  # large certificates stay one click away
    return row


def _statement(o: Any, refuted: str | None = None) -> str:
    """One sentence: what the certificate proves (or why it does not)."""
    r = rounded_result(o.result)
    claim = r.equation.rstrip(".")
    scope = " for the linearized loop" if summary.linearized(r.check_id) else ""
    nums = summary.result_text(r, _num)
    if r.verdict is Verdict.PASS:
        text = f"Proven{scope}: {claim}; re-checked in floating point: {nums}."
        return text + (f" But {refuted}." if refuted else "")
    if r.verdict is Verdict.FAIL:
        return f"Fails a direct test: {claim}; {nums}."
    return f"Not decided: {claim}; {nums}."


# ----- the view -------------------------------------------------------------------------------
def build_view(rec: RunRecord) -> dict[str, Any]:
    """Everything the templates show, as plain data.

    Parameters
    ----------
    rec
        A run record that still holds its spec and check context (not one that crossed
        a process boundary).

    Returns
    -------
    dict[str, Any]
        The view: spec, model, linearization, controllers, results, figures, bibliography.
    """
    spec = rec.spec
    ctx = rec.context
    assert spec is not None and ctx is not None
    m = spec.model
    view: dict[str, Any] = {
        "name": spec.name, "stem": report_stem(rec.spec_path), "title": m.title or spec.name,
        "source": m.source, "references": m.references, "path": rec.spec_path,
        "sha256": rec.spec_sha256, "versions": rec.versions,
        "command": rec.command or f"ctrlcheck report {rec.spec_path}",
        "counts": summary.tally(rec.outcomes), "exit_code": rec.exit_code,
        "banner": _banner(rec),
        "plots": {},
    }
    view["parameters"] = _parameters_view(spec)
    view["kind"] = m.plant.kind
    try:
        model = ctx.model
    except PkgError as exc:
        model = None
        view["model_error"] = str(exc)
    units = _units(model)
    view["units"] = units
    if isinstance(model, Plant) and model.symbolic.M is not None:
        view["model"] = _model_view(model, units)
    lin = _linearization_view(ctx, view, units)
    outcomes = rec.outcomes
    _controllability_view(outcomes, view)
    _controllers_view(spec, lin, outcomes, units, view)
    _results_view(outcomes, units, view, spec)
    view["simulations"] = _simulations(ctx, units, view["plots"])
    _figures_view(ctx, outcomes, units, view)
    view["constants"] = _constants(ctx, model)
    texts = [str(view[k]) for k in ("source", "references", "results", "lyapunov", "bounds",
                                    "constants", "model")  if k in view]
    view["bibliography"] = [{"short": s, "entry": e}
                            for s, e in cited(texts, listed=m.references)]
    view["toc"] = _toc(view)
    # ids unique across the page: every figure numbers its groups from 1
    view["plots"] = {k: plots.scoped(svg, f"fig-{k}") for k, svg in view["plots"].items()}
    return view


def _parameters_view(spec: Spec) -> list[dict[str, Any]]:
    m = spec.model
    params = []
    for name, raw in m.parameters.items():
        expr = spec.parameter_exprs.get(name)
        derived = expr is not None and name not in spec.symbols
        rng = spec.ranges.get(name)
        unit = raw.unit if isinstance(raw, UncertainParameter) and raw.unit else ""
        params.append({"name": name, "value": _num(spec.nominal.get(name)), "unit": unit,
                       "expression": _expr(expr) if derived else "",
                       "range": f"[{_num(rng[0])}, {_num(rng[1])}]" if rng else "",
                       "uncertain": isinstance(raw, UncertainParameter)})
    return params


def _model_view(model: Plant, units: Any) -> dict[str, Any]:
    sym = model.symbolic
    coords = list(sym.coordinates)
    return {
        "coordinates": coords, "labels": [_label(c, units) for c in coords],
        "independent": list(sym.independent),
        "inputs": [_label(u, units) for u in model.inputs],
        "M": [[_expr(sym.M[i, j]) for j in range(sym.M.cols)] for i in range(sym.M.rows)],
        "C": [[_expr(sym.C[i, j]) for j in range(sym.C.cols)] for i in range(sym.C.rows)],
        "g": [_expr(sym.g[i]) for i in range(sym.g.rows)],
        "constraints": [_expr(c) for c in sym.constraints],
        "actuators": [{"input": _label(a.name, units), "coordinate": a.coordinate,
                       "kind": a.kind, "gain": _expr(a.gain), "inertia": _expr(a.inertia),
                       "limit": _expr(a.limit) if a.limit is not None else "—"}
                      for a in sym.actuators],
        "C_is_christoffel": sym.C_is_christoffel,
    }


def _linearization_view(ctx: CheckContext, view: dict[str, Any], units: Any) -> Any:
    """Put the linearization about ``home`` into ``view``; return it (None if it failed)."""
    lin = None
    try:
        lin = ctx.linearization("home")
    except PkgError as exc:
        view["linearization_error"] = str(exc)
    if lin is not None:
        from ctrlcheck.linearize import decouple

        eig = np.linalg.eigvals(lin.A)
        view["linearization"] = {
            "point": lin.point, "method": lin.method,
            "A": _matrix(lin.A, lin.states, lin.states, units),
            "B": _matrix(lin.B, lin.states, lin.inputs, units),
            "eigenvalues": [_complex(z) for z in eig],
            "blocks": [{"states": list(b.states), "inputs": list(b.inputs)}
                       for b in decouple(lin)],
        }
    return lin


def _controllability_view(outcomes: list[Outcome], view: dict[str, Any]) -> None:
    ctrl = next((o.result for o in outcomes if o.result.check_id == "linear.controllable"), None)
    if ctrl is not None:
        view["controllability"] = {
            "rank": ctrl.details.get("rank"), "n": ctrl.details.get("n"),
            "condition": _num(ctrl.details.get("condition_number"), 4),
            "modes": [{"eigenvalue": _complex(complex(*p["eigenvalue"])),
                       "pbh": _num(p["pbh"], 3), "status": p["status"],
                       "states": ", ".join(p["states"])}
                      for p in ctrl.details.get("pbh", [])]}


def _controllers_view(spec: Spec, lin: Any, outcomes: list[Outcome], units: Any,
                      view: dict[str, Any]) -> None:
    m = spec.model
    ctrls, poles = [], {}
    for name, c in m.controllers.items():
        entry: dict[str, Any] = {"name": name, "kind": c.kind, "note": c.note}
        if isinstance(c, StateFeedback) and c.K is not None:
            states = c.states or (list(lin.states) if lin is not None else [])
            entry["K"] = _matrix([[spec.value(("controllers", name, "K", i, j), v)
                                   for j, v in enumerate(r)] for i, r in enumerate(c.K)],
                                 list(lin.inputs) if lin is not None else
                                 [f"u{i + 1}" for i in range(len(c.K))], states, units)
        elif not isinstance(c, StateFeedback):
            entry["gains"] = {g: _inline(getattr(c, g)) for g in ("Kp", "Kv", "Ki", "alpha")
                              if getattr(c, g, None) is not None}
        res = next((o.result for o in outcomes
                    if o.result.check_id == f"closed_loop.{name}.stable"), None)
        if res is not None:
            eig = res.details.get("eigenvalues", [])
            entry["poles"] = [_complex(complex(p[0], p[1]), 5) for p in eig]
            poles[name] = eig
        ctrls.append(entry)
    view["controllers"] = ctrls
    if poles:
        view["plots"]["poles"] = plots.pole_map(poles)


def _results_view(outcomes: list[Outcome], units: Any, view: dict[str, Any],
                  spec: Spec | None = None) -> None:
    lines = summary.expectation_lines(spec, outcomes)
    refuted = summary.refutations(outcomes, _num)
    view["results"] = [_result_row(o, lines=lines, refuted=refuted) for o in outcomes]
    view["families"] = summary.families(view["results"])
    order = {Status.FAILED: 0, Status.XPASS: 1, Status.INCONCLUSIVE: 2}
    view["attention"] = sorted((r for r in view["results"] if r["status"] in
                                {s.value for s in order}),
                               key=lambda r: order[Status(r["status"])])
    view["lyapunov"] = [_result_row(o, units=units, with_details=True, lines=lines,
                                    refuted=refuted, states=_cert_states(o, outcomes))
                        for o in outcomes if o.result.check_id.startswith("lyapunov.")]
    cert_ids = {r["id"] for r in view["lyapunov"]}
    for r in view["results"]:
        r["has_cert"] = r["id"] in cert_ids
    view["robustness"] = [r for r in view["lyapunov"] if "robust" in r["id"]]
    view["bounds"] = [_result_row(o, units=units, with_details=True) for o in outcomes
                      if o.result.check_id.startswith("bounds.")]


def _figures_view(ctx: CheckContext, outcomes: list[Outcome], units: Any,
                  view: dict[str, Any]) -> None:
    # figures a check family made itself (e.g. the Monte Carlo sweep's histograms):
    # {"key", "title", "caption", "svg"} each, shown under "Figures"
    view["figures"] = []
    for fig in ctx.artifacts.get("figures") or []:
        if isinstance(fig, dict) and isinstance(fig.get("svg"), str) and fig.get("key"):
            view["plots"][str(fig["key"])] = fig["svg"]
            view["figures"].append({"key": str(fig["key"]), "title": str(fig.get("title", "")),
                                    "caption": str(fig.get("caption", ""))})
    ell = ctx.artifacts.get("ellipsoid") or _ellipsoid_slice(outcomes)
    if isinstance(ell, dict) and "P" in ell:
        try:
            view["plots"]["ellipsoid"] = plots.ellipse(
                ell["P"], labels=(_label(ell["labels"][0], units), _label(ell["labels"][1], units)),
                title=ell.get("title", "invariant ellipsoid (slice)"), points=ell.get("points"))
        except (KeyError, ValueError, TypeError, np.linalg.LinAlgError):
            pass
    for cname, sim in sorted((ctx.artifacts.get("roa_slices") or {}).items()):
        try:  # certified region of attraction, slice with simulated starts (roa.<c>.simulated)
            view["plots"][f"roa-{cname}"] = plots.roa_slice(
                sim, title=f"{cname}: certified region of attraction (slice)")
        except (KeyError, ValueError, TypeError, np.linalg.LinAlgError):
            pass
    view["roa_plots"] = [k for k in view["plots"] if k.startswith("roa-")]


def _complex(z: complex, digits: int = 6) -> str:
    # round-off parts (|part| < 1e-12 |z|) print as 0, e.g. 5.55e-17 + 4.57j -> 4.57j
    tiny = 1e-12 * abs(z)
    z = complex(0.0 if abs(z.real) < tiny else z.real, 0.0 if abs(z.imag) < tiny else z.imag)
    if z.real == 0 and z.imag != 0:
        return f"{'-' if z.imag < 0 else ''}{_num(abs(z.imag), digits)}j"
    re_, im = _num(z.real, digits), abs(z.imag)
    if im == 0:
        return re_
    return f"{re_} {'+' if z.imag > 0 else '-'} {_num(im, digits)}j"


def _toc(view: Mapping[str, Any]) -> list[dict[str, str]]:
    n = len(view["attention"])
    items = [("attention", f"Needs attention ({n})") if n else None,
             ("verification", "Verification"), ("plant", "Plant and parameters"),
             ("model", "Derived model"), ("linearization", "Linearization and controllability"),
             ("controllers", "Designed gains and poles"), ("lyapunov", "Lyapunov certificates"),
             ("constants", "Model constants"), ("simulations", "Simulations"),
             ("robustness", "Robustness"), ("references", "References")]
    # the Markdown links use the heading slugs GitHub and markdown-it's anchors generate
    return [{"id": i[0], "title": i[1], "slug": _slug(i[1])} for i in items if i is not None]


def _slug(title: str) -> str:
    return re.sub(r"[^\w\- ]", "", title.lower()).replace(" ", "-")


def _simulations(ctx: Any, units: Mapping[str, str], out_plots: dict[str, str]
                 ) -> list[dict[str, Any]]:
    out = []
    sims = ctx.artifacts.get("simulate") or []
    for k, sim in enumerate(sims if isinstance(sims, list) else []):
        key = f"sim{k + 1}"
        traj = sim.get("trajectory")
        try:
            if traj is not None:
                title = f"{traj.controller}: {traj.law}"
                short = f"{traj.controller}: simulated closed loop"
                cu = [units.get(c, "rad") for c in traj.coordinates]
                iu = [units.get(u, "") or "N m" for u in traj.inputs]
                step = max(1, len(traj.t) // 1000)
                lim = np.asarray(traj.limits, dtype=float)
                svg = plots.trajectory(
                    traj.t[::step], coordinates=traj.coordinates, units=cu,
                    q=traj.q[::step], qd=traj.qd[::step], q_ref=traj.q_ref[::step],
                    inputs=traj.inputs, input_units=iu, u=traj.u[::step],
                    limits=[float(x) for x in lim] if lim.size else [math.nan] * len(
                        traj.inputs), title=short)
                method = traj.method
            else:
                title = sim.get("title", key)
                svg = plots.time_series(sim["t"], sim["signals"], sim["labels"], title=title)
                method = ""
        except (KeyError, ValueError, TypeError, AttributeError):
            continue
        out_plots[key] = svg
        metrics = {k2: v for k2, v in sim.get("metrics", {}).items() if not _TIMING.search(k2)}
        out.append({"key": key, "title": title, "method": method, "metrics": metrics})
    return out


def _ellipsoid_slice(outcomes: list[Any]) -> dict[str, Any] | None:
    """2-D slice of the first certified invariant ellipsoid {xᵀPx ≤ 1} (other states 0).

    The plane is the first direction the certificate maximized (e.g. the pendulum tilt)
    and its rate when the state has one, else the first two states.
    """
    for o in outcomes:
        r = o.result  # the full P: rounding its entries can make a thin slice indefinite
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
                "title": f"{r.check_id}: slice of xᵀPx ≤ 1 ({r.verdict.value})"}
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


# ----- rendering ------------------------------------------------------------------------------
def _env() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(_TEMPLATES)),
                             # "report.html.j2": escape every template with .html in its name
                             autoescape=lambda name: name is not None and ".html" in name,
                             undefined=jinja2.StrictUndefined, trim_blocks=True,
                             lstrip_blocks=True, keep_trailing_newline=True)
    # every user string in Markdown: inert inline text, a table cell, a code span
    env.filters["md"] = escape.md_text
    env.filters["code"] = escape.md_code
    env.filters["codecell"] = lambda s: escape.md_code(s, cell=True)
    env.filters["url"] = escape.md_url
    return env


def _squeeze(text: str) -> str:
    """At most one blank line in a row (templates leave runs of them)."""
    return re.sub(r"\n{3,}", "\n\n", text).strip("\n") + "\n"


def render_html(rec: RunRecord, view: dict[str, Any] | None = None) -> Rendered:
    """One standalone HTML file: inline CSS and SVG, no network access needed."""
    view = view or build_view(rec)
    text = _env().get_template("report.html.j2").render(v=view)
    return Rendered(text)


def render_markdown(rec: RunRecord, view: dict[str, Any] | None = None) -> Rendered:
    """Markdown text (CommonMark) plus the SVG files it links (``<stem>-<plot>.svg``)."""
    view = view or build_view(rec)
    files = {f"{view['stem']}-{k}.svg": svg for k, svg in view["plots"].items()}
    text = _squeeze(_env().get_template("report.md.j2").render(v=view))
    return Rendered(text, files)


def index_view(records: Sequence[RunRecord], *, errors: Sequence[Mapping[str, str]] = ()
               ) -> dict[str, Any]:
    """One row per spec of a run (verdict, counts, link to its report), plus the overall verdict."""
    rows = []
    for rec in records:
        b = _banner(rec)
        title = rec.spec_title or rec.spec_name  # rec.spec is None after --jobs N
        rows.append({"path": rec.spec_path, "stem": report_stem(rec.spec_path), "title": title,
                     "name": rec.spec_name, "word": b["word"], "css": b["css"],
                     "exit_code": rec.exit_code, "counts": b["tally"],
                     "shortfalls": b["shortfalls"],
                     "symbol": {"pass": "✓", "inconclusive": "?", "xfail": "!"}.get(b["css"],
                                                                                   "✗"),
                     "attention": [{"id": o.result.check_id,
                                    "anchor": _anchor("check-", o.result.check_id)}
                                   for o in rec.outcomes
                                   if o.status in (Status.FAILED, Status.XPASS,
                                                   Status.INCONCLUSIVE)]})
    codes = {r["exit_code"] for r in rows}
    code = 2 if errors else next((c for c in (1, 3) if c in codes), 0)
    word, css = {0: ("PASS", "pass"), 1: ("FAIL", "fail"), 2: ("ERROR", "fail"),
                 3: ("INCONCLUSIVE", "inconclusive")}[code]
    totals = {k: sum(r["counts"][k] for r in rows) for k, _ in summary.LABELS}
    if code == 0 and any(r["shortfalls"] for r in rows):
        css = "xfail"  # every check as documented, but some design does not achieve all
    return {"rows": rows, "errors": list(errors), "word": word, "css": css, "exit_code": code,
            "totals": totals, "totals_text": summary.count_text(totals)}


def render_index(records: Sequence[RunRecord], *, errors: Sequence[Mapping[str, str]] = (),
                 formats: Sequence[str] = ("html", "md")) -> tuple[str, str]:
    """(index.html, index.md) across the specs of a run; rows link the reports in ``formats``."""
    v = index_view(records, errors=errors)
    v["formats"] = list(formats)
    env = _env()
    return (env.get_template("index.html.j2").render(v=v),
            _squeeze(env.get_template("index.md.j2").render(v=v)))
