"""Read a spec file: YAML -> line map -> pydantic -> names and physics -> `Spec`.

This is the only module that reads spec files. Every problem found is
collected and raised at once as one `SpecError`, each with its
``file:line:column`` and field path, mapped through a ``{key path: (line,
col)}`` table built from ``yaml.compose``.
"""

from __future__ import annotations

import hashlib
import keyword
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp
import yaml
from pydantic import ValidationError

from ctrlcheck.errors import ExprError, SpecError, SpecIssue
from ctrlcheck.spec import limits
from ctrlcheck.spec.expr import CONSTANTS, FUNCTIONS, parse_expr
from ctrlcheck.spec.schema import (
    DCMotor,
    Distribution,
    LagrangianPlant,
    LinearPlant,
    MatricesPlant,
    SerialDHPlant,
    SpecModel,
    StateFeedback,
    UncertainParameter,
    UrdfPlant,
)
from ctrlcheck.spec.urdf import UrdfProblem, UrdfSource, read_urdf

Path_ = tuple[str | int, ...]
Locations = Mapping[Path_, tuple[int, int]]


#: names a parameter or coordinate may not take: the functions and constants of expressions,
#: time, and Python's keywords and module names (they would clash in generated code)
RESERVED_NAMES = frozenset({*FUNCTIONS, *CONSTANTS, "t", "oo", "nan", "zoo", "math", "np",
                            "numpy", "numba", *keyword.kwlist})


def dot(name: str) -> str:
    """Name of the velocity of coordinate ``name`` as written in specs (``q1_dot``)."""
    return f"{name}_dot"


@dataclass(frozen=True)
class Spec:
    """A validated spec: the pydantic model plus what later stages need.

    Attributes
    ----------
    path, text, sha256
        Where it came from and its exact content (reports cite the hash).
    model
        The validated `SpecModel`.
    locations
        ``{key path: (line, column)}`` for every node, 1-based.
    symbols
        Base parameters (those given as numbers or ranges) as sympy symbols;
        they stay symbolic through derivation so robustness sweeps can vary them.
    nominal
        Nominal value of every parameter, base and derived.
    parameter_exprs
        Every parameter as a sympy expression of the base symbols.
    ranges
        Uncertainty ranges of the parameters that declare one.
    urdf
        For ``kind: urdf``: the URDF file read and checked (`UrdfSource`), else None.
    """

    path: Path
    text: str
    sha256: str
    model: SpecModel
    locations: Locations
    symbols: dict[str, sp.Symbol]
    nominal: dict[str, float]
    parameter_exprs: dict[str, sp.Expr]
    ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    urdf: UrdfSource | None = None

    @property
    def name(self) -> str:
        """The spec's ``name:``."""
        return self.model.name

    def issue(self, path: Path_, message: str, hint: str | None = None) -> SpecIssue:
        """A `SpecIssue` located at ``path`` (or its nearest located ancestor)."""
        line, col = _locate(self.locations, path)
        return SpecIssue(str(self.path), path, line, col, message, hint)

    def error(self, path: Path_, message: str, hint: str | None = None) -> SpecError:
        """A `SpecError` for one problem at ``path``."""
        return SpecError([self.issue(path, message, hint)])

    def expr(
        self, path: Path_, value: Any, extra: Mapping[str, sp.Expr] | None = None
    ) -> sp.Expr:
        """Parse the expression at ``path`` with parameters (and ``extra`` names) in scope."""
        names: dict[str, sp.Expr] = dict(self.parameter_exprs)
        if extra:
            names.update(extra)
        try:
            return parse_expr(value, names)
        except ExprError as exc:
            raise self.error(path, str(exc)) from None

    def value(self, path: Path_, value: Any) -> float:
        """Evaluate a parameter-only expression at the nominal parameter values."""
        e = self.expr(path, value).subs(self.symbols_to_nominal())
        try:
            return float(e)
        except TypeError:
            raise self.error(path, f"expected a number, found {value!r}") from None

    def matrix(self, path: Path_, rows: Any) -> np.ndarray:
        """Evaluate a matrix (list of rows) of parameter expressions at the nominal values."""
        return np.array([[self.value(path + (i, j), v) for j, v in enumerate(r)]
                         for i, r in enumerate(rows)], dtype=float)

    def gain_matrix(self, path: Path_, value: Any, n: int) -> np.ndarray:
        """The n×n gain at ``path`` (a list is the diagonal); see `ctrlcheck.spec.gains`.

        Parameters
        ----------
        path
            Key path of the gain, e.g. ``("controllers", "pid", "Kp")``.
        value
            The gain as written in the spec.
        n
            Number of coordinates.

        Returns
        -------
        ndarray
            The n×n float64 matrix; a `SpecError` naming the field for any other shape.
        """
        from ctrlcheck.spec.gains import gain_matrix

        return gain_matrix(self, path, value, n)

    def symbols_to_nominal(self) -> dict[sp.Symbol, float]:
        """Substitution dict: base symbol -> nominal value."""
        return {s: self.nominal[n] for n, s in self.symbols.items()}


def _locate(locations: Locations, path: Path_) -> tuple[int | None, int | None]:
    p = tuple(path)
    while p:
        if p in locations:
            return locations[p]
        p = p[:-1]
    return locations.get((), (None, None))  # type: ignore[return-value]


def _line_map(node: yaml.Node, path: Path_, out: dict[Path_, tuple[int, int]],
              issues: list[tuple[Path_, str, tuple[int, int]]]) -> None:
    out[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
    if isinstance(node, yaml.MappingNode):
        seen: set[str] = set()
        for k, v in node.value:
            key = k.value if isinstance(k, yaml.ScalarNode) else str(k)
            if key in seen:
                issues.append((path + (key,), "duplicate key (YAML keeps only the last one)",
                               (k.start_mark.line + 1, k.start_mark.column + 1)))
            seen.add(key)
            out[path + (key,)] = (k.start_mark.line + 1, k.start_mark.column + 1)
            _line_map(v, path + (key,), out, issues)
            # keep the key's own position (more useful than the value's) for the path
            out[path + (key,)] = (k.start_mark.line + 1, k.start_mark.column + 1)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            _line_map(v, path + (i,), out, issues)


_INT_TAG = "tag:yaml.org,2002:int"


def _check_yaml_graph(root: yaml.Node, fname: str) -> None:
    """Bound the document before anything walks it: no recursive alias, at most
    `limits.MAX_YAML_NODES` nodes once aliases are expanded, at most `limits.MAX_YAML_DEPTH`
    levels, integers of at most `limits.MAX_INT_DIGITS` digits. Iterative (no recursion)."""

    def err(node: yaml.Node, message: str) -> SpecError:
        return SpecError.single(fname, (), message, line=node.start_mark.line + 1,
                                column=node.start_mark.column + 1)

    def children(node: yaml.Node) -> list[yaml.Node]:
        if isinstance(node, yaml.MappingNode):
            return [x for kv in node.value for x in kv]
        if isinstance(node, yaml.SequenceNode):
            return list(node.value)
        return []

    size: dict[int, int] = {}  # id(node) -> expanded size
    on_path: set[int] = set()
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, done = stack.pop()
        key = id(node)
        if done:
            on_path.discard(key)
            total = 1 + sum(size[id(c)] for c in children(node))
            if total > limits.MAX_YAML_NODES:
                raise err(node, f"the YAML expands to more than {limits.MAX_YAML_NODES} nodes "
                          f"(aliases re-use what an anchor names; "
                          f"{limits.named('MAX_YAML_NODES')})")
            size[key] = total
            continue
        if key in on_path:
            raise err(node, "recursive YAML alias (an anchor used inside itself)")
        if key in size:
            continue
        if depth > limits.MAX_YAML_DEPTH:
            raise err(node, f"the YAML is nested more than {limits.MAX_YAML_DEPTH} levels "
                      f"deep ({limits.named('MAX_YAML_DEPTH')})")
        if isinstance(node, yaml.ScalarNode):
            if node.tag == _INT_TAG and len(node.value) > limits.MAX_INT_DIGITS:
                raise err(node, f"an integer with {len(node.value)} digits "
                          f"({limits.named('MAX_INT_DIGITS')})")
            size[key] = 1
            continue
        on_path.add(key)
        stack.append((node, depth, True))
        stack.extend((c, depth + 1, False) for c in children(node))


def _nonfinite(data: Any) -> list[tuple[Path_, str]]:
    """Paths of non-finite floats (``.inf``, ``1e999``) anywhere in the document."""
    out: list[tuple[Path_, str]] = []
    stack: list[tuple[Any, Path_]] = [(data, ())]
    seen: set[int] = set()
    while stack:
        cur, path = stack.pop()
        if isinstance(cur, float) and not np.isfinite(cur):
            out.append((path, f"every number must be finite (found {cur})"))
        elif isinstance(cur, dict | list) and id(cur) not in seen:
            seen.add(id(cur))
            items = cur.items() if isinstance(cur, dict) else enumerate(cur)
            stack.extend((v, path + (k,)) for k, v in items if isinstance(k, str | int))
    return sorted(out)


def _clean_loc(loc: tuple[Any, ...], data: Any) -> Path_:
    """Drop pydantic's union tags from an error location so it is a key path."""
    out: list[str | int] = []
    cur = data
    for part in loc:
        if isinstance(cur, Mapping) and part in cur:
            out.append(part)
            cur = cur[part]
        elif isinstance(cur, list) and isinstance(part, int) and part < len(cur):
            out.append(part)
            cur = cur[part]
        elif isinstance(cur, Mapping) and isinstance(part, str) and part not in cur and (
            part in {"serial_dh", "lagrangian", "matrices", "linear", "urdf", "torque", "dc_motor",
                     "state_feedback", "pd", "pid", "pid_tanh"}
            or part.startswith(("list[", "str", "int", "float", "function-", "UncertainParameter",
                                "literal[", "Distribution"))
        ):
            continue  # union member tag
        elif isinstance(part, str) and part.startswith(("list[", "str", "int", "float",
                                                         "UncertainParameter", "function-",
                                                         "literal[", "Distribution")):
            continue
        else:
            out.append(part)
            cur = None
    return tuple(out)


def _pydantic_message(err: Mapping[str, Any]) -> str:
    typ = err.get("type", "")
    if typ == "extra_forbidden":
        return "unknown key"
    if typ == "missing":
        return "required field is missing"
    if typ == "union_tag_invalid":
        ctx = err.get("ctx", {})
        return f"unknown kind {ctx.get('tag')!r}; expected one of {ctx.get('expected_tags')}"
    if typ == "literal_error":
        ctx = err.get("ctx", {})
        return f"expected one of {ctx.get('expected')}, found {err.get('input')!r}"
    if typ == "string_pattern_mismatch":
        return f"{err.get('input')!r} does not match the pattern {err['ctx']['pattern']}"
    return f"{err.get('msg', 'invalid')} (found {err.get('input')!r})"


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
    """The text of a regular file of at most `limits.MAX_FILE_BYTES` bytes (symlinks followed)."""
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
            _check_yaml_graph(node, fname)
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
    _line_map(node, (), locations, dups)
    issues = [SpecIssue(fname, p, lc[0], lc[1], m) for p, m, lc in dups]
    for p, m in _nonfinite(data):
        line, col = _locate(locations, p)
        issues.append(SpecIssue(fname, p, line, col, m))
    try:
        model = SpecModel.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors():
            loc = _clean_loc(tuple(err["loc"]), data)
            line, col = _locate(locations, loc)
            hint = None
            if err.get("type") == "extra_forbidden":
                hint = "check the spelling; the README lists every key of the spec format"
            issues.append(SpecIssue(fname, loc, line, col, _pydantic_message(err), hint))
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
    _Checker(spec).run()
    return spec


def _resolve_parameters(model: SpecModel, text: str, path: Path, locations: Locations) -> Spec:
    issues: list[SpecIssue] = []
    symbols: dict[str, sp.Symbol] = {}
    exprs: dict[str, sp.Expr] = {}
    nominal: dict[str, float] = {}
    ranges: dict[str, tuple[float, float]] = {}
    reserved = RESERVED_NAMES

    def loc(p: Path_) -> tuple[int | None, int | None]:
        return _locate(locations, p)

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
                    issues += _distribution_issues(raw.distribution, lo, hi, ppath,
                                                   str(path), loc)
    if issues:
        raise SpecError(issues)
    sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return Spec(path, text, sha, model, locations, symbols, nominal, exprs, ranges)


def _distribution_issues(d: Distribution, lo: float, hi: float, ppath: Path_, fname: str,
                         loc: Any) -> list[SpecIssue]:
    """Problems of a parameter's ``distribution:`` (numbers, positive spreads, support)."""
    out: list[SpecIssue] = []
    base = ppath + ("distribution",)

    def issue(p: Path_, msg: str, hint: str | None = None) -> None:
        line, col = loc(p)
        out.append(SpecIssue(fname, p, line, col, msg, hint))

    given = [k for k in ("normal", "lognormal") if getattr(d, k) is not None]
    if len(given) != 1:
        issue(base, f"give exactly one of normal: [mean, std] or lognormal: [mu, sigma]; found "
              f"{given or 'neither'}", "or write `distribution: uniform`")
        return out
    kind = given[0]
    vals: list[float] = []
    for k, b in enumerate(getattr(d, kind)):
        try:
            v = float(parse_expr(b, {}).evalf())
        except (ExprError, TypeError) as exc:
            issue(base + (kind, k), f"{kind} parameters must be numbers: {exc}")
            continue
        if not np.isfinite(v):
            issue(base + (kind, k), f"must be finite (got {v})")
            continue
        vals.append(v)
    if len(vals) != 2:
        return out
    spread = "std" if kind == "normal" else "sigma"
    if not vals[1] > 0:
        issue(base + (kind, 1), f"the {spread} must be > 0 (got {vals[1]:g})")
    if kind == "lognormal" and not lo > 0:
        issue(ppath + ("range",), f"a lognormal parameter needs a positive range; found "
              f"[{lo:g}, {hi:g}]", "use normal: [mean, std] for a parameter that may be <= 0")
    if not lo < hi:
        issue(ppath + ("range",), f"a distribution needs lo < hi; found [{lo:g}, {hi:g}]")
    return out


class _Checker:
    """Names, shapes and physical sanity of everything but the parameters."""

    def __init__(self, spec: Spec):
        self.spec = spec
        self.issues: list[SpecIssue] = []

    def fail(self, path: Path_, message: str, hint: str | None = None) -> None:
        self.issues.append(self.spec.issue(path, message, hint))

    def parse(self, path: Path_, value: Any, extra: Mapping[str, sp.Expr] | None = None
              ) -> sp.Expr | None:
        try:
            return self.spec.expr(path, value, extra)
        except SpecError as exc:
            self.issues.extend(exc.issues)
            return None

    def number(self, path: Path_, value: Any, *, positive: bool = False,
               nonnegative: bool = False) -> float | None:
        e = self.parse(path, value)
        if e is None:
            return None
        try:
            v = float(e.subs(self.spec.symbols_to_nominal()))
        except TypeError:
            self.fail(path, f"expected a number or a parameter expression, found {value!r}")
            return None
        if not np.isfinite(v):
            self.fail(path, f"every number must be finite (found {v} from {value!r})")
            return None
        if positive and not v > 0:
            self.fail(path, f"must be > 0 (got {v:g})")
        if nonnegative and not v >= 0:
            self.fail(path, f"must be >= 0 (got {v:g})")
        return v

    def run(self) -> None:
        m = self.spec.model
        plant = m.plant
        self._sizes(plant)
        coords: list[str] = []
        indep: list[str] = []
        if isinstance(plant, SerialDHPlant):
            coords = [j.name for j in plant.joints]
            indep = coords
            self._serial(plant)
        elif isinstance(plant, LagrangianPlant):
            coords = list(plant.coordinates)
            indep = self._lagrangian(plant)
        elif isinstance(plant, MatricesPlant):
            coords = list(plant.coordinates)
            indep = coords
            self._matrices(plant)
        elif isinstance(plant, LinearPlant):
            coords = list(plant.states)
            indep = coords
            self._linear(plant)
        elif isinstance(plant, UrdfPlant):
            coords = self._urdf(plant)
            indep = coords
        self._unique(coords, ("plant", "coordinates"))
        clash = set(coords) & set(self.spec.parameter_exprs)
        for c in sorted(clash):
            self.fail(("plant",), f"coordinate {c!r} has the same name as a parameter")
        self._name_clashes(coords, plant)
        self._actuators(coords, plant)
        csyms = {c: sp.Symbol(c, real=True) for c in coords}
        for name, op in m.operating_points.items():
            base: Path_ = ("operating_points", name)
            for c, v in op.coordinates.items():
                if c not in indep:
                    self.fail(base + ("coordinates", c), f"{c!r} is not an independent "
                              f"coordinate; expected one of {indep}")
                else:
                    self.number(base + ("coordinates", c), v)
            for c, v in (op.velocities or {}).items():
                if c not in indep:
                    self.fail(base + ("velocities", c), f"{c!r} is not an independent coordinate")
                else:
                    self.number(base + ("velocities", c), v)
            for u, v in (op.inputs or {}).items():
                self.number(base + ("inputs", u), v)
        for name, e in m.outputs.items():
            self.parse(("outputs", name), e, csyms)
        for name, ctrl in m.controllers.items():
            base = ("controllers", name)
            if isinstance(ctrl, StateFeedback):
                if ctrl.K is None and ctrl.design is None:
                    self.fail(base, "a state_feedback controller needs `K:` or `design:`")
                rows = {len(r) for r in ctrl.K or [[0]]}
                if len(rows) > 1 or ctrl.K == []:
                    self.fail(base + ("K",), "K must be a non-empty rectangular matrix")
                for i, r in enumerate(ctrl.K or []):
                    for j, v in enumerate(r):
                        self.number(base + ("K", i, j), v)
                if ctrl.sample_time is not None:
                    self.number(base + ("sample_time",), ctrl.sample_time, positive=True)
                if ctrl.point is not None and ctrl.point not in m.operating_points:
                    self.fail(base + ("point",), f"unknown operating point {ctrl.point!r}")
            else:
                for gain in ("Kp", "Kv", "Ki"):
                    val = getattr(ctrl, gain, None)
                    if val is None:
                        continue
                    flat = [(i, v) for i, v in enumerate(val)] if val and not isinstance(
                        val[0], list) else [((i, j), v) for i, r in enumerate(val)
                                            for j, v in enumerate(r)]
                    for idx, v in flat:
                        sub = idx if isinstance(idx, tuple) else (idx,)
                        self.number(base + (gain, *sub), v)
                if ctrl.sample_time is not None:
                    self.number(base + ("sample_time",), ctrl.sample_time, positive=True)
        if m.task is not None:
            for section in ("initial", "target", "initial_velocity"):
                for c, v in (getattr(m.task, section) or {}).items():
                    if c not in indep:
                        self.fail(("task", section, c), f"{c!r} is not an independent "
                                  f"coordinate; expected one of {indep}")
                    else:
                        extra = {"t": sp.Symbol("t", real=True)} if section == "target" else None
                        self.parse(("task", section, c), v, extra)
            T = self.number(("task", "duration"), m.task.duration, positive=True)
            if T is not None and T > limits.MAX_DURATION:
                self.fail(("task", "duration"), f"{T:g} s is longer than "
                          f"{limits.MAX_DURATION:g} s ({limits.named('MAX_DURATION')})")
            elif T is not None and T > 0:
                self._samples(T)
            for c, pair in (m.task.initial_range or {}).items():
                rpath: Path_ = ("task", "initial_range", c)
                if c not in indep and not (c.endswith("_dot") and c[:-4] in indep):
                    self.fail(rpath, f"{c!r} is neither an independent coordinate nor its "
                              f"velocity; expected one of {indep} or {[dot(i) for i in indep]}")
                    continue
                bounds = [self.number(rpath + (k,), v) for k, v in enumerate(pair)]
                if None not in bounds and not bounds[0] <= bounds[1]:  # type: ignore[operator]
                    self.fail(rpath, f"expected [lo, hi] with lo <= hi; found "
                              f"[{bounds[0]:g}, {bounds[1]:g}]")
        self._options()
        if self.issues:
            raise SpecError(self.issues)

    def _sizes(self, plant: Any) -> None:
        """Counts that bound the derivation's cost; raised at once (nothing else is checked)."""
        if isinstance(plant, SerialDHPlant) and plant.backend == "sympy" and len(
                plant.joints) > limits.MAX_SERIAL_JOINTS:
            self.fail(("plant", "joints"), f"{len(plant.joints)} joints; symbolic derivation "
                      f"is limited to {limits.MAX_SERIAL_JOINTS} "
                      f"({limits.named('MAX_SERIAL_JOINTS')})",
                      "its cost grows about eightfold per joint; remove `backend: sympy` to "
                      "evaluate the chain numerically (Pinocchio)")
        elif isinstance(plant, SerialDHPlant) and len(plant.joints) > limits.MAX_CHAIN_JOINTS:
            self.fail(("plant", "joints"), f"{len(plant.joints)} joints; a chain is limited to "
                      f"{limits.MAX_CHAIN_JOINTS} ({limits.named('MAX_CHAIN_JOINTS')})")
        elif isinstance(plant, LagrangianPlant | MatricesPlant) and len(
                plant.coordinates) > limits.MAX_COORDINATES:
            self.fail(("plant", "coordinates"), f"{len(plant.coordinates)} coordinates "
                      f"({limits.named('MAX_COORDINATES')})")
        elif isinstance(plant, LinearPlant):
            for key in ("states", "inputs"):
                if len(getattr(plant, key)) > limits.MAX_STATES:
                    self.fail(("plant", key), f"{len(getattr(plant, key))} {key} "
                              f"({limits.named('MAX_STATES')})")
        if self.issues:
            raise SpecError(self.issues)

    def _name_clashes(self, coords: list[str], plant: Any) -> None:
        """A name must mean one thing: ``q1_dot`` is the velocity of ``q1``, never a coordinate
        or a parameter; coordinates may not take reserved names; inputs may not reuse names."""
        velocities = {dot(c): c for c in coords}
        key = "states" if isinstance(plant, LinearPlant) else (
            "joints" if isinstance(plant, SerialDHPlant) else "coordinates")
        for i, c in enumerate(coords):
            path: Path_ = ("plant", key, i) + (("name",) if key == "joints" else ())
            if c in velocities and not isinstance(plant, LinearPlant):
                self.fail(path, f"coordinate {c!r} has the name of the velocity of coordinate "
                          f"{velocities[c]!r} (written {c} in expressions)",
                          "rename it; a name ending in _dot is read as a velocity")
            if c in RESERVED_NAMES:
                self.fail(path, f"{c!r} is a reserved name (a function, constant or keyword); "
                          "choose another coordinate name")
        if not isinstance(plant, LinearPlant):
            for name in self.spec.parameter_exprs:
                if name in velocities:
                    self.fail(("parameters", name), f"parameter {name!r} has the name of the "
                              f"velocity of coordinate {velocities[name]!r}")
        inputs = list(getattr(plant, "inputs", {}).values()) if isinstance(
            getattr(plant, "inputs", None), dict) else list(getattr(plant, "inputs", []))
        inputs += [a.input for a in self.spec.model.actuators.values() if a.input]
        taken = set(coords) | set(self.spec.parameter_exprs) | set(velocities)
        for u in inputs:
            if u in taken or u in RESERVED_NAMES:
                self.fail(("plant", "inputs"), f"input name {u!r} is already the name of a "
                          "coordinate, velocity or parameter, or is reserved")

    def _sample_times(self) -> list[tuple[Path_, float]]:
        out = []
        for name, ctrl in self.spec.model.controllers.items():
            if ctrl.sample_time is not None:
                path: Path_ = ("controllers", name, "sample_time")
                try:
                    h = self.spec.value(path, ctrl.sample_time)
                except SpecError:
                    continue
                out.append((path, h))
        return out

    def _samples(self, T: float) -> None:
        """Every controller period is at least `MIN_SAMPLE_TIME` and the task at most
        `MAX_SAMPLES` periods long (1 ms when a controller gives no period)."""
        periods = self._sample_times()
        for path, h in periods:
            if 0 < h < limits.MIN_SAMPLE_TIME:
                self.fail(path, f"{h:g} s is shorter than {limits.MIN_SAMPLE_TIME:g} s "
                          f"({limits.named('MIN_SAMPLE_TIME')})")
            elif h > 0 and T / h > limits.MAX_SAMPLES:
                self.fail(path, f"the task's {T:g} s are {T / h:.3g} samples of {h:g} s "
                          f"({limits.named('MAX_SAMPLES')})")
        if len(periods) < len(self.spec.model.controllers) and T / 1e-3 > limits.MAX_SAMPLES:
            self.fail(("task", "duration"), f"{T:g} s are {T / 1e-3:.3g} samples of the "
                      f"default 1 ms period ({limits.named('MAX_SAMPLES')})")

    def _options(self) -> None:
        """Bound the numeric ``verify:`` options that set how much work a check does."""
        caps: dict[str, tuple[str, float, str]] = {
            "simulations": ("MAX_SIMULATIONS", limits.MAX_SIMULATIONS, "<="),
            "samples": ("MAX_OPTION_SAMPLES", limits.MAX_OPTION_SAMPLES, "<="),
            "duration": ("MAX_DURATION", limits.MAX_DURATION, "<="),
            "horizon": ("MAX_DURATION", limits.MAX_DURATION, "<="),
            "substeps": ("MAX_SUBSTEPS", limits.MAX_SUBSTEPS, "<="),
            "sample_time": ("MIN_SAMPLE_TIME", limits.MIN_SAMPLE_TIME, ">="),
        }
        for key, entry in self.spec.model.verify.items():
            opts = entry.options
            for k, v in opts.items():
                path: Path_ = ("verify", key, "options", k)
                if isinstance(v, list) and len(v) > limits.MAX_OPTION_LIST:
                    self.fail(path, f"{len(v)} entries ({limits.named('MAX_OPTION_LIST')})")
                if k not in caps or isinstance(v, bool) or not isinstance(v, int | float):
                    continue
                name, cap, sense = caps[k]
                if (sense == "<=" and v > cap) or (sense == ">=" and 0 < v < cap):
                    self.fail(path, f"{v:g} is {'above' if sense == '<=' else 'below'} "
                              f"{cap:g} ({limits.named(name)})")
            T, h = opts.get("duration"), opts.get("sample_time")
            if (isinstance(T, int | float) and isinstance(h, int | float) and h > 0
                    and T / h > limits.MAX_SAMPLES):
                self.fail(("verify", key, "options"), f"duration / sample_time = {T / h:.3g} "
                          f"samples ({limits.named('MAX_SAMPLES')})")

    def _unique(self, names: list[str], path: Path_) -> None:
        seen: set[str] = set()
        for i, n in enumerate(names):
            if n in seen:
                self.fail(path + (i,), f"duplicate name {n!r}")
            seen.add(n)

    def _serial(self, plant: SerialDHPlant) -> None:
        for k, gv in enumerate(plant.gravity):
            self.number(("plant", "gravity", k), gv)
        for i, j in enumerate(plant.joints):
            base: Path_ = ("plant", "joints", i)
            mass = self.number(base + ("mass",), j.mass)
            if mass is not None and not mass >= 0:
                self.fail(base + ("mass",), f"must be > 0, or 0 for a massless link "
                          f"(got {mass:g})")
            if j.motor is not None:
                self._motor(j.motor, base + ("motor",))
            for k, c in enumerate(j.com):
                self.number(base + ("com", k), c)
            vals = [self.number(base + ("inertia", k), v) for k, v in enumerate(j.inertia)]
            if all(v is not None for v in vals):
                ixx, iyy, izz, ixy, iyz, ixz = (float(v) for v in vals)  # type: ignore[arg-type]
                tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
                lams = np.linalg.eigvalsh(tensor)
                tol = 1e-9 * max(1e-12, float(abs(tensor).max()))
                hint = "order is [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] about the centre of mass"
                if lams[0] < -tol:
                    self.fail(base + ("inertia",), f"the inertia tensor must be positive "
                              f"semidefinite (smallest eigenvalue {lams[0]:g})", hint)
                elif lams[0] + lams[1] < lams[2] - tol and not plant.lumped_inertia:
                    # principal moments of a rigid body: I1 + I2 >= I3 (each is a sum of
                    # two non-negative second moments of the mass distribution)
                    self.fail(base + ("inertia",), f"the principal moments "
                              f"{', '.join(f'{v:.6g}' for v in lams)} violate the triangle "
                              f"inequality ({lams[0]:.6g} + {lams[1]:.6g} < {lams[2]:.6g}); no "
                              "rigid body has this inertia", hint + "; for published data with "
                              "lumped link inertias set `plant.lumped_inertia: true`")
            dh = j.dh
            if j.type == "revolute" and dh.theta is not None:
                self.fail(base + ("dh", "theta"), "a revolute joint's theta is the joint "
                          "variable; use `offset` for a constant angle")
            if j.type == "prismatic" and dh.d is not None:
                self.fail(base + ("dh", "d"), "a prismatic joint's d is the joint variable; "
                          "use `offset` for a constant length")
            for key in ("a", "alpha", "d", "theta", "offset"):
                v = getattr(dh, key)
                if v is not None:
                    self.number(base + ("dh", key), v)
            if j.friction:
                for key in ("viscous", "coulomb", "static"):
                    v = getattr(j.friction, key)
                    if v is not None:
                        self.number(base + ("friction", key), v, nonnegative=True)
            if j.limits:
                self._limits(j.limits, base + ("limits",))
        self._base_tool(plant.base, plant.tool)
        extended = (plant.dh_convention != "standard" or plant.base is not None
                    or plant.tool is not None or any(j.motor for j in plant.joints))
        if plant.backend == "sympy" and extended:
            self.fail(("plant", "backend"), "the sympy backend supports standard DH rows only; "
                      "dh_convention: modified, motor:, base: and tool: need the Pinocchio "
                      "backend", "use `backend: auto` or `backend: pinocchio`")

    def _motor(self, motor: Any, base: Path_) -> None:
        self.number(base + ("inertia",), motor.inertia, nonnegative=True)
        ratio = self.number(base + ("ratio",), motor.ratio)
        if ratio is not None and ratio == 0:
            self.fail(base + ("ratio",), "the gear ratio must be nonzero (negative values "
                      "reverse the motor's direction)")
        if motor.friction is not None:
            for key in ("viscous", "coulomb"):
                self.number(base + ("friction", key), getattr(motor.friction, key),
                            nonnegative=True)

    def _base_tool(self, base: Any, tool: Any) -> None:
        if base is not None:
            for key in ("xyz", "rpy"):
                for k, v in enumerate(getattr(base, key)):
                    self.number(("plant", "base", key, k), v)
        if tool is not None:
            self.number(("plant", "tool", "mass"), tool.mass, nonnegative=True)
            for k, v in enumerate(tool.com):
                self.number(("plant", "tool", "com", k), v)
            vals = [self.number(("plant", "tool", "inertia", k), v)
                    for k, v in enumerate(tool.inertia)]
            if all(v is not None for v in vals):
                ixx, iyy, izz, ixy, iyz, ixz = (float(v) for v in vals)  # type: ignore[arg-type]
                tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
                if np.linalg.eigvalsh(tensor).min() < -1e-12 * max(1.0, abs(tensor).max()):
                    self.fail(("plant", "tool", "inertia"), "the inertia tensor must be "
                              "positive semidefinite",
                              "order is [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] about the centre of mass")

    def _urdf(self, plant: UrdfPlant) -> list[str]:
        """Coordinates of a URDF plant: its movable joints (or the `joints:` subset)."""
        src = self.spec.urdf
        assert src is not None
        movable = list(src.movable)
        keep = movable
        if plant.joints is not None:
            keep = []
            for i, name in enumerate(plant.joints):
                if name not in movable:
                    self.fail(("plant", "joints", i), f"{name!r} is not a movable joint of "
                              f"{src.path}; its movable joints are {movable}")
                else:
                    keep.append(name)
            self._unique(list(plant.joints), ("plant", "joints"))
            keep = [m for m in movable if m in keep]  # Pinocchio's order
            if not keep:
                self.fail(("plant", "joints"), "keep at least one joint")
        for name, v in plant.locked.items():
            if name not in movable:
                self.fail(("plant", "locked", name), f"{name!r} is not a movable joint of "
                          f"{src.path}; its movable joints are {movable}")
            elif name in keep:
                self.fail(("plant", "locked", name), f"{name!r} is kept in `joints:`; only "
                          "the joints left out are locked")
            else:
                self.number(("plant", "locked", name), v)
        if plant.gravity is not None:
            for k, gv in enumerate(plant.gravity):
                self.number(("plant", "gravity", k), gv)
        self._base_tool(plant.base, plant.tool)
        for section in ("friction", "limits", "motors"):
            for c in getattr(plant, section):
                if c not in keep:
                    self.fail(("plant", section, c), f"{c!r} is not a coordinate (a kept "
                              f"movable joint of the URDF); expected one of {keep}")
        for c, fr in plant.friction.items():
            for key in ("viscous", "coulomb", "static"):
                v = getattr(fr, key)
                if v is not None:
                    self.number(("plant", "friction", c, key), v, nonnegative=True)
        for c, lim in plant.limits.items():
            self._limits(lim, ("plant", "limits", c))
        for c, mot in plant.motors.items():
            self._motor(mot, ("plant", "motors", c))
        return keep

    def _limits(self, lim: Any, base: Path_) -> None:
        if lim.effort is not None:
            self.number(base + ("effort",), lim.effort, positive=True)
        if lim.velocity is not None:
            self.number(base + ("velocity",), lim.velocity, positive=True)
        if lim.position is not None:
            lo = self.number(base + ("position", 0), lim.position[0])
            hi = self.number(base + ("position", 1), lim.position[1])
            if lo is not None and hi is not None and not lo < hi:
                self.fail(base + ("position",), f"lower limit {lo} must be below upper {hi}")

    def _names(self, coords: list[str], *, velocities: bool) -> dict[str, sp.Expr]:
        names: dict[str, sp.Expr] = {c: sp.Symbol(c, real=True) for c in coords}
        if velocities:
            names.update({dot(c): sp.Symbol(dot(c), real=True) for c in coords})
        return names

    def _lagrangian(self, plant: LagrangianPlant) -> list[str]:
        coords = list(plant.coordinates)
        self.parse(("plant", "kinetic"), plant.kinetic, self._names(coords, velocities=True))
        self.parse(("plant", "potential"), plant.potential, self._names(coords, velocities=False))
        for i, c in enumerate(plant.constraints):
            self.parse(("plant", "constraints", i), c, self._names(coords, velocities=False))
        indep = list(plant.independent) if plant.independent is not None else coords
        if plant.constraints:
            if plant.independent is None:
                self.fail(("plant", "constraints"), "constraints need `independent:` (the "
                          "coordinates the model is reduced to)")
                indep = coords
            elif len(indep) != len(coords) - len(plant.constraints):
                self.fail(("plant", "independent"), f"{len(coords)} coordinates with "
                          f"{len(plant.constraints)} constraints leave "
                          f"{len(coords) - len(plant.constraints)} independent ones; "
                          f"found {len(indep)}")
            if plant.home is None:
                self.fail(("plant", "constraints"), "constraints need `home:` (a configuration "
                          "of every coordinate that selects the assembly mode)")
        elif plant.independent is not None and sorted(indep) != sorted(coords):
            self.fail(("plant", "independent"), "without constraints every coordinate is "
                      "independent")
        for i, c in enumerate(indep):
            if c not in coords:
                self.fail(("plant", "independent", i), f"{c!r} is not a coordinate")
        self._unique(indep, ("plant", "independent"))
        for c, v in (plant.home or {}).items():
            if c not in coords:
                self.fail(("plant", "home", c), f"{c!r} is not a coordinate")
            else:
                self.number(("plant", "home", c), v)
        if plant.home is not None:
            missing = [c for c in coords if c not in plant.home]
            if missing:
                self.fail(("plant", "home"), f"home must give every coordinate; missing {missing}")
        self._inputs(plant.inputs, coords)
        for c, fr in plant.friction.items():
            if c not in coords:
                self.fail(("plant", "friction", c), f"{c!r} is not a coordinate")
            for key in ("viscous", "coulomb", "static"):
                v = getattr(fr, key)
                if v is not None:
                    self.number(("plant", "friction", c, key), v, nonnegative=True)
        for c, lim in plant.limits.items():
            if c not in coords:
                self.fail(("plant", "limits", c), f"{c!r} is not a coordinate")
            self._limits(lim, ("plant", "limits", c))
        return indep

    def _inputs(self, inputs: Mapping[str, str], coords: list[str]) -> None:
        for c in inputs:
            if c not in coords:
                self.fail(("plant", "inputs", c), f"{c!r} is not a coordinate; inputs map an "
                          f"actuated coordinate to the input's name")
        self._unique(list(inputs.values()), ("plant", "inputs"))

    def _matrices(self, plant: MatricesPlant) -> None:
        coords = list(plant.coordinates)
        n = len(coords)
        pos = self._names(coords, velocities=False)
        vel = self._names(coords, velocities=True)

        def square(key: str, rows: list[list[Any]] | None, names: dict[str, sp.Expr]
                   ) -> sp.Matrix | None:
            if rows is None:
                return None
            shape_ok = len(rows) == n and all(len(r) == n for r in rows)
            if not shape_ok:
                found = f"{len(rows)}x{','.join(str(len(r)) for r in rows)}"
                self.fail(("plant", key), f"{key} must be {n}x{n} (one row and column per "
                          f"coordinate); found {found}")
                return None
            parsed = [[self.parse(("plant", key, i, j), v, names) for j, v in enumerate(r)]
                      for i, r in enumerate(rows)]
            if any(e is None for r in parsed for e in r):
                return None
            return sp.Matrix(parsed)

        M = square("M", plant.M, pos)
        square("C", plant.C, vel)
        if plant.g is not None:
            if len(plant.g) != n:
                self.fail(("plant", "g"), f"g must have {n} entries; found {len(plant.g)}")
            for i, v in enumerate(plant.g):
                self.parse(("plant", "g", i), v, pos)
        if plant.potential is not None:
            self.parse(("plant", "potential"), plant.potential, pos)
        if M is not None:
            for i in range(n):
                for j in range(i + 1, n):
                    if sp.simplify(M[i, j] - M[j, i]) != 0:
                        self.fail(("plant", "M", i, j), f"M must be symmetric: M[{i}][{j}] = "
                                  f"{M[i, j]} but M[{j}][{i}] = {M[j, i]}")
        self._inputs(plant.inputs, coords)

    def _linear(self, plant: LinearPlant) -> None:
        n, m = len(plant.states), len(plant.inputs)

        def matrix(key: str, rows: list[list[Any]] | None, r: int, c: int) -> None:
            if rows is None:
                return
            if len(rows) != r or any(len(row) != c for row in rows):
                self.fail(("plant", key), f"{key} must be {r}x{c}; found "
                          f"{len(rows)} rows of lengths {[len(row) for row in rows]}")
                return
            for i, row in enumerate(rows):
                for j, v in enumerate(row):
                    self.number(("plant", key, i, j), v)

        matrix("A", plant.A, n, n)
        matrix("B", plant.B, n, m)
        p = len(plant.C) if plant.C else (len(plant.outputs) if plant.outputs else 0)
        matrix("C", plant.C, p, n)
        matrix("D", plant.D, p, m)
        if plant.outputs is not None and plant.C is not None and len(plant.outputs) != p:
            self.fail(("plant", "outputs"), f"{len(plant.outputs)} output names for {p} rows of C")
        self._unique(list(plant.inputs), ("plant", "inputs"))

    def _actuators(self, coords: list[str], plant: Any) -> None:
        if isinstance(plant, LinearPlant):
            if self.spec.model.actuators:
                self.fail(("actuators",), "a linear spec has no mechanical coordinates to actuate")
            return
        for c, act in self.spec.model.actuators.items():
            base: Path_ = ("actuators", c)
            if c not in coords:
                self.fail(base, f"{c!r} is not a coordinate; expected one of {coords}")
            if isinstance(act, DCMotor):
                for key in ("Ka", "Ra", "r"):
                    self.number(base + (key,), getattr(act, key), positive=True)
                self.number(base + ("Jm",), act.Jm, nonnegative=True)
                if act.v_max is not None:
                    self.number(base + ("v_max",), act.v_max, positive=True)
            elif act.effort is not None:
                self.number(base + ("effort",), act.effort, positive=True)


def iter_spec_files(paths: list[Path]) -> Iterator[Path]:
    """Expand directories into their ``*.yaml`` / ``*.yml`` files, sorted."""
    for p in paths:
        if p.is_dir():
            yield from sorted(q for q in p.rglob("*") if q.suffix in {".yaml", ".yml"})
        else:
            yield p
