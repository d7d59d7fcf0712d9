"""Read a spec file: YAML -> line map -> pydantic -> names and physics -> `Spec`.

This is the only module that reads spec files. Every problem found is
collected and raised at once as one `SpecError`, each with its
``file:line:column`` and field path, mapped through a ``{key path: (line,
col)}`` table built from ``yaml.compose``.
"""

from __future__ import annotations

import hashlib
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
from ctrlcheck.spec.schema import (
    Distribution,
    SpecModel,
    UncertainParameter,
    UrdfPlant,
)
from ctrlcheck.spec.urdf import UrdfProblem, read_urdf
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
        text = _read_bounded(p)
    except FileNotFoundError:
        raise SpecError.single(str(p), (), "file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError.single(str(p), (), f"cannot read the file: {exc}") from None
    return load_spec_text(text, path=p)


def _read_bounded(p: Path) -> str:
    """Read a regular file of at most `limits.MAX_FILE_BYTES` bytes (symlinks followed)."""
    import os
    import stat

    fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))  # a FIFO must not block
    with os.fdopen(fd, "rb") as fh:
        st = os.fstat(fh.fileno())
        if not stat.S_ISREG(st.st_mode):
            raise SpecError.single(str(p), (), "not a regular file (a device, FIFO or "
                                   "directory); give a YAML spec file", line=1, column=1)
        if st.st_size > limits.MAX_FILE_BYTES:
            raise SpecError.single(str(p), (), f"the file has {st.st_size} bytes "
                                   f"({limits.named('MAX_FILE_BYTES')})", line=1, column=1)
        raw = fh.read(limits.MAX_FILE_BYTES + 1)
    if len(raw) > limits.MAX_FILE_BYTES:
        raise SpecError.single(str(p), (), f"the file has more than {limits.MAX_FILE_BYTES} "
                               f"bytes ({limits.named('MAX_FILE_BYTES')})", line=1, column=1)
    return raw.decode("utf-8")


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
            spec = replace(spec, urdf=read_urdf(Path(path), model.plant.file))
        except UrdfProblem as exc:
            raise spec.error(("plant", "file"), str(exc), exc.hint) from None
    SpecChecker(spec).run()
    return spec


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
