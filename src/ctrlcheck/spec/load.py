"""Read a spec file: YAML -> line map -> pydantic -> names and physics -> `Spec`.

This is the only module that reads spec files. Every problem found is
collected and raised at once as one `SpecError`, each with its
``file:line:column`` and field path, mapped through a ``{key path: (line,
col)}`` table built from ``yaml.compose``.
"""

from __future__ import annotations

import hashlib
import logging
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import numpy as np
import sympy as sp
import yaml
from pydantic import ValidationError

from ctrlcheck.errors import ExprError, SpecError, SpecIssue
from ctrlcheck.spec import limits
from ctrlcheck.spec.document import RESERVED_NAMES, Spec, dot
from ctrlcheck.spec.expr import CONSTANTS, FUNCTIONS, parse_expr
from ctrlcheck.spec.files import InputFileError, decode_utf8, read_regular_file
from ctrlcheck.spec.schema import (
    Distribution,
    SpecModel,
    UncertainParameter,
    UrdfPlant,
)
from ctrlcheck.spec.urdf import UrdfProblem, UrdfProblems, UrdfSource, read_urdf
from ctrlcheck.spec.validate import SpecChecker, distribution_issues
from ctrlcheck.spec.yaml_lines import (
    Locations,
    Path_,
    check_yaml_graph,
    clean_loc,
    line_map,
    locate,
    nonfinite_values,
    pydantic_message,
)

log = logging.getLogger("ctrlcheck.spec")

__all__ = ["RESERVED_NAMES", "Spec", "dot", "iter_spec_files", "load_spec", "load_spec_text"]


def load_spec(path: str | Path) -> Spec:
    """Read and validate a spec file.

    Parameters
    ----------
    path
        A YAML spec file.

    Returns
    -------
    Spec

    Raises
    ------
    SpecError
        Every problem found, each located at ``file:line:column``.
    """
    p = Path(path)
    try:
        text = decode_utf8(read_regular_file(p, limit_name="MAX_FILE_BYTES", what="spec file"),
                           p, what="spec file")
    except FileNotFoundError:
        raise SpecError.single(str(p), (), "file not found") from None
    except InputFileError as exc:
        raise SpecError.single(str(p), (), exc.reason, line=exc.line or 1, column=1) from None
    return load_spec_text(text, path=p)


def load_spec_text(text: str, *, path: str | Path = "<string>") -> Spec:
    """Validate spec text (see `load_spec`); ``path`` names it in messages."""
    fname = str(path)
    if len(text) > limits.MAX_FILE_BYTES:
        raise SpecError.single(fname, (), f"the spec has {len(text)} characters "
                               f"({limits.named('MAX_FILE_BYTES')})", line=1, column=1)
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
        if node is not None:
            check_yaml_graph(node, fname)
            data = yaml.SafeLoader("").construct_document(node)
        else:
            data = None
    except RecursionError:
        raise SpecError.single(fname, (), f"the YAML is nested too deeply "
                               f"({limits.named('MAX_YAML_DEPTH')})", line=1, column=1) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        line = mark.line + 1 if mark else None
        col = mark.column + 1 if mark else None
        problem = getattr(exc, "problem", None) or str(exc)
        raise SpecError([SpecIssue(fname, (), line, col, f"malformed YAML: {problem}",
                                   "check indentation and quoting near that line")]) from None
    if node is None or not isinstance(data, dict):
        raise SpecError.single(fname, (), "a spec must be a YAML mapping with at least "
                               "`name:` and `plant:`", line=1, column=1)
    locations: dict[Path_, tuple[int, int]] = {}
    dups: list[tuple[Path_, str, tuple[int, int]]] = []
    line_map(node, (), locations, dups)
    issues = [SpecIssue(fname, p, lc[0], lc[1], m) for p, m, lc in dups]
    for p, m in nonfinite_values(data):
        line, col = locate(locations, p)
        issues.append(SpecIssue(fname, p, line, col, m))
    try:
        model = SpecModel.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors():
            loc = clean_loc(tuple(err["loc"]), data)
            line, col = locate(locations, loc)
            hint = None
            if err.get("type") == "extra_forbidden":
                hint = "check the spelling; the README lists every key of the spec format"
            issues.append(SpecIssue(fname, loc, line, col, pydantic_message(err), hint))
        # a union of alternatives reports each alternative: keep one message per path
        uniq: dict[Path_, SpecIssue] = {}
        for i in issues:
            uniq.setdefault(i.path, i)
        raise SpecError(list(uniq.values())) from None
    if issues:
        raise SpecError(issues)
    spec = _resolve_parameters(model, text, Path(path), locations)
    if isinstance(model.plant, UrdfPlant):
        try:
            src = read_urdf(Path(path), model.plant)
        except UrdfProblem as exc:
            items = exc.items if isinstance(exc, UrdfProblems) else [exc]
            raise SpecError([spec.issue(("plant", "file"), str(p), p.hint)
                             for p in items]) from None
        spec = replace(spec, urdf=src, model=_with_transmissions(spec.model, src))
    SpecChecker(spec).run()
    return spec


def _with_transmissions(model: SpecModel, src: UrdfSource) -> SpecModel:
    """Read each kept joint's ``<transmission>`` reduction G into ``plant.motors``.

    A joint with ``plant.motors.<joint>`` but no ``ratio:`` takes G as its ratio (the rotor
    inertia G²·Jm and the reflected motor friction follow); an explicit ``ratio:`` wins. A
    reduction other than 1 on a joint without ``motors:`` changes nothing in the joint-side
    model (the URDF gives no rotor inertia): it is reported in one warning line.
    """
    plant = model.plant
    assert isinstance(plant, UrdfPlant)
    keep = set(plant.joints) if plant.joints is not None else set(src.movable)
    motors = dict(plant.motors)
    for name, tr in src.transmissions.items():
        if name not in keep:
            continue
        where = f"{src.path}:{tr.line}: <transmission> of joint {name!r}"
        mot = motors.get(name)
        if mot is None:
            if tr.reduction != 1:
                log.warning("warning: %s: mechanicalReduction %g is not used: the URDF gives "
                            "no rotor inertia, so the joint-side model does not depend on it; "
                            "give `plant.motors.%s: {inertia: Jm}` to add G²·Jm to M",
                            where, tr.reduction, name)
        elif "ratio" not in mot.model_fields_set:
            motors[name] = mot.model_copy(update={"ratio": tr.reduction})
        elif mot.ratio != tr.reduction:
            log.warning("warning: %s: plant.motors.%s.ratio = %s overrides the "
                        "mechanicalReduction %g", where, name, mot.ratio, tr.reduction)
    if motors == plant.motors:
        return model
    return model.model_copy(update={"plant": plant.model_copy(update={"motors": motors})})


def _resolve_parameters(model: SpecModel, text: str, path: Path, locations: Locations) -> Spec:
    issues: list[SpecIssue] = []
    symbols: dict[str, sp.Symbol] = {}
    exprs: dict[str, sp.Expr] = {}
    nominal: dict[str, float] = {}
    ranges: dict[str, tuple[float, float]] = {}
    reserved = RESERVED_NAMES

    def loc(p: Path_) -> tuple[int | None, int | None]:
        return locate(locations, p)

    for name, raw in model.parameters.items():
        ppath: Path_ = ("parameters", name)
        if name in reserved:
            line, col = loc(ppath)
            what = ("a function of the expression language" if name in FUNCTIONS else
                    "a constant" if name in CONSTANTS else "reserved")
            issues.append(SpecIssue(str(path), ppath, line, col,
                                    f"{name!r} is {what}; choose another parameter name"))
            continue
        value_raw = raw.value if isinstance(raw, UncertainParameter) else raw
        vpath = ppath + (("value",) if isinstance(raw, UncertainParameter) else ())
        try:
            e = parse_expr(value_raw, exprs)
        except ExprError as exc:
            line, col = loc(vpath)
            issues.append(SpecIssue(str(path), vpath, line, col, str(exc),
                                    "a parameter may use only parameters defined above it"
                                    if str(exc).startswith("undefined name") else None))
            continue
        try:
            val = float(e.subs({symbols[n]: nominal[n] for n in symbols}))
        except (TypeError, ValueError):
            line, col = loc(vpath)
            issues.append(SpecIssue(str(path), vpath, line, col,
                                    f"does not evaluate to a real number: {value_raw!r}"))
            continue
        if not np.isfinite(val):
            line, col = loc(vpath)
            issues.append(SpecIssue(str(path), vpath, line, col, f"is not finite ({val})"))
            continue
        nominal[name] = val
        if e.free_symbols and not isinstance(raw, UncertainParameter):
            exprs[name] = e  # derived parameter: stays an expression of base symbols
            continue
        sym = sp.Symbol(name, real=True)
        symbols[name] = sym
        exprs[name] = sym
        if isinstance(raw, UncertainParameter):
            bounds = []
            for k, b in enumerate(raw.range):
                try:
                    bounds.append(float(parse_expr(b, {}).evalf()))
                except (ExprError, TypeError) as exc:
                    line, col = loc(ppath + ("range", k))
                    issues.append(SpecIssue(str(path), ppath + ("range", k), line, col,
                                            f"range bounds must be numbers: {exc}"))
            if len(bounds) == 2:
                lo, hi = bounds
                if not lo <= val <= hi:
                    line, col = loc(ppath + ("range",))
                    issues.append(SpecIssue(str(path), ppath + ("range",), line, col,
                                            f"the nominal value {val} is outside [{lo}, {hi}]"))
                ranges[name] = (lo, hi)
                if isinstance(raw.distribution, Distribution):
                    issues += distribution_issues(raw.distribution, lo, hi, ppath,
                                                   str(path), loc)
    if issues:
        raise SpecError(issues)
    sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return Spec(path, text, sha, model, locations, symbols, nominal, exprs, ranges)


def iter_spec_files(paths: list[Path]) -> Iterator[Path]:
    """Expand directories into their ``*.yaml`` / ``*.yml`` files, sorted."""
    for p in paths:
        if p.is_dir():
            yield from sorted(q for q in p.rglob("*") if q.suffix in {".yaml", ".yml"})
        else:
            yield p
