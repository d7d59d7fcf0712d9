"""Physical and naming sanity of a parsed spec, beyond what the schema can say.

`SpecChecker` reads every expression, size, name and limit of a `Spec` (whose
parameters are already resolved) and raises one `SpecError` with every problem
found; `distribution_issues` checks a parameter's ``distribution:`` against its range.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from ctrlcheck.errors import ExprError, SpecError, SpecIssue
from ctrlcheck.spec import limits
from ctrlcheck.spec.document import RESERVED_NAMES, Spec, dot
from ctrlcheck.spec.expr import parse_expr
from ctrlcheck.spec.schema import (
    DCMotor,
    Distribution,
    LagrangianPlant,
    LinearPlant,
    MatricesPlant,
    SerialDHPlant,
    StateFeedback,
    UrdfPlant,
)
from ctrlcheck.spec.yaml_lines import Path_

__all__ = ["SpecChecker", "distribution_issues"]


def distribution_issues(d: Distribution, lo: float, hi: float, ppath: Path_, fname: str,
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


class SpecChecker:
    """Names, shapes and physical sanity of everything but the parameters."""

    def __init__(self, spec: Spec):
        self.spec = spec
        self.issues: list[SpecIssue] = []

    def fail(self, path: Path_, message: str, hint: str | None = None) -> None:
        """Record a problem at ``path``."""
        self.issues.append(self.spec.issue(path, message, hint))

    def parse(self, path: Path_, value: Any, extra: Mapping[str, sp.Expr] | None = None
              ) -> sp.Expr | None:
        """Parse the expression at ``path`` (None, and a recorded problem, if it is invalid)."""
        try:
            return self.spec.expr(path, value, extra)
        except SpecError as exc:
            self.issues.extend(exc.issues)
            return None

    def number(self, path: Path_, value: Any, *, positive: bool = False,
               nonnegative: bool = False) -> float | None:
        """Evaluate the number at ``path`` (None, and a recorded problem, if it is invalid)."""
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
        """Check the whole spec; raise one `SpecError` listing every problem found.

        Raises
        ------
        SpecError
            With one issue per problem, each located at its spec line.
        """
        m = self.spec.model
        plant = m.plant
        self._sizes(plant)
        coords, indep = self._plant(plant)
        self._unique(coords, ("plant", "coordinates"))
        clash = set(coords) & set(self.spec.parameter_exprs)
        for c in sorted(clash):
            self.fail(("plant",), f"coordinate {c!r} has the same name as a parameter")
        self._name_clashes(coords, plant)
        self._actuators(coords, plant)
        self._operating_points(indep)
        csyms = {c: sp.Symbol(c, real=True) for c in coords}
        for name, e in m.outputs.items():
            self.parse(("outputs", name), e, csyms)
        for name, ctrl in m.controllers.items():
            self._controller(name, ctrl)
        if m.task is not None:
            self._task(indep)
        self._options()
        if self.issues:
            raise SpecError(self.issues)

    def _plant(self, plant: Any) -> tuple[list[str], list[str]]:
        """Check the plant section of its kind; return (coordinates, independent ones)."""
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
        return coords, indep

    def _operating_points(self, indep: list[str]) -> None:
        for name, op in self.spec.model.operating_points.items():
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

    def _controller(self, name: str, ctrl: Any) -> None:
        m = self.spec.model
        base: Path_ = ("controllers", name)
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

    def _task(self, indep: list[str]) -> None:
        task = self.spec.model.task
        assert task is not None
        for section in ("initial", "target", "initial_velocity"):
            for c, v in (getattr(task, section) or {}).items():
                if c not in indep:
                    self.fail(("task", section, c), f"{c!r} is not an independent "
                              f"coordinate; expected one of {indep}")
                else:
                    extra = {"t": sp.Symbol("t", real=True)} if section == "target" else None
                    self.parse(("task", section, c), v, extra)
        T = self.number(("task", "duration"), task.duration, positive=True)
        if T is not None and T > limits.MAX_DURATION:
            self.fail(("task", "duration"), f"{T:g} s is longer than "
                      f"{limits.MAX_DURATION:g} s ({limits.named('MAX_DURATION')})")
        elif T is not None and T > 0:
            self._samples(T)
        for c, pair in (task.initial_range or {}).items():
            rpath: Path_ = ("task", "initial_range", c)
            if c not in indep and not (c.endswith("_dot") and c[:-4] in indep):
                self.fail(rpath, f"{c!r} is neither an independent coordinate nor its "
                          f"velocity; expected one of {indep} or {[dot(i) for i in indep]}")
                continue
            bounds = [self.number(rpath + (k,), v) for k, v in enumerate(pair)]
            if None not in bounds and not bounds[0] <= bounds[1]:  # type: ignore[operator]
                self.fail(rpath, f"expected [lo, hi] with lo <= hi; found "
                          f"[{bounds[0]:g}, {bounds[1]:g}]")

    def _sizes(self, plant: Any) -> None:
        """Check the counts that bound the derivation's cost; raise at once (nothing else)."""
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
        """Check that a name means one thing.

        ``q1_dot`` is the velocity of ``q1``, never a coordinate or a parameter; coordinates
        may not take reserved names; inputs may not reuse names.
        """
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
        """Check the sample times against `MIN_SAMPLE_TIME` and the task's length.

        The task is at most `MAX_SAMPLES` periods long (1 ms when a controller gives no
        period).
        """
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
        values: dict[str, float | None] = {}
        for name, v in plant.locked.items():
            if name not in movable:
                self.fail(("plant", "locked", name), f"{name!r} is not a movable joint of "
                          f"{src.path}; its movable joints are {movable}")
            elif name in keep:
                self.fail(("plant", "locked", name), f"{name!r} is kept in `joints:`; only "
                          "the joints left out are locked")
            else:
                values[name] = self.number(("plant", "locked", name), v)
        self._locked_in_limits(plant, src, [m for m in movable if m not in keep], values)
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

    def _locked_in_limits(self, plant: UrdfPlant, src: Any, locked: list[str],
                          values: dict[str, float | None]) -> None:
        """Locked positions within the URDF's limits, and consistent with its ``<mimic>``."""
        q: dict[str, float] = {}
        for name in locked:
            path: Path_ = ("plant", "locked", name) if name in plant.locked else ("plant",
                                                                                  "joints")
            given = "locked at" if name in plant.locked else "left out of `joints:`, locked at"
            v = values.get(name) if name in plant.locked else 0.0
            if v is None:
                continue
            q[name] = v
            lo, hi = src.position_limits.get(name, (-np.inf, np.inf))
            tol = 1e-12 * max(1.0, abs(lo), abs(hi))
            if lo < hi and not lo - tol <= v <= hi + tol:
                self.fail(path, f"joint {name!r} is {given} {v:g}, outside its limits "
                          f"[{lo:g}, {hi:g}] ({src.where(name)})",
                          "give a position within the limits in `plant.locked:`")
        for name, m in src.mimic.items():
            if name in q and m.master in q:
                want = m.multiplier * q[m.master] + m.offset
                if abs(q[name] - want) > 1e-9 * max(1.0, abs(want)):
                    path = ("plant", "locked", name) if name in plant.locked else (
                        "plant", "joints")
                    self.fail(path, f"joint {name!r} is locked at {q[name]:g} but mimics "
                              f"{m.master!r} ({src.path}:{m.line}): {m.multiplier:g} × "
                              f"{q[m.master]:g} + {m.offset:g} = {want:g}",
                              f"lock {name!r} at {want:g}")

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
