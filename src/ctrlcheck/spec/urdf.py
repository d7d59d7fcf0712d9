"""Read the URDF file a ``kind: urdf`` spec points at (the only place URDF files are read).

1. The file is read only if it is a regular file within `limits.MAX_URDF_BYTES`
   (`ctrlcheck.spec.files`: no FIFO, device or directory is ever read from).
2. A streaming pre-pass with the standard library's expat parser
   (`ctrlcheck.spec.urdf_scan`) counts elements, depth, links and joints against their
   limits, refuses ``<!DOCTYPE>`` and entities, and records every element with its line.
3. The physics is validated (`ctrlcheck.spec.urdf_physics`): masses, inertias, axes,
   origins, limits, one tree, mimic joints, links that move without inertia.
4. Only then is the text parsed by Pinocchio (`pinocchio.buildModelFromXML`, kinematics
   and inertias only: mesh files are never opened) to learn the movable joints in
   Pinocchio's kinematic (depth-first) order, which is the order of the coordinates.

Every problem becomes a `SpecIssue` located at the spec's ``plant.file`` line whose
message names the URDF file, the line and the element.
"""

from __future__ import annotations

import math
import os
import re
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ctrlcheck.spec.files import InputFileError, decode_utf8, read_regular_file
from ctrlcheck.spec.urdf_physics import MOVABLE, Mimic, validate_tree
from ctrlcheck.spec.urdf_scan import JointRec, UrdfProblem, UrdfProblems, UrdfTree, scan_urdf

if TYPE_CHECKING:
    from ctrlcheck.spec.schema import UrdfPlant

__all__ = ["Transmission", "UrdfJoint", "UrdfProblem", "UrdfProblems", "UrdfSource",
           "build_pinocchio", "read_urdf"]


@dataclass(frozen=True)
class UrdfJoint:
    """A ``<joint>`` element as written."""

    name: str
    type: str
    line: int
    offset: int = -1        # byte offset of the start tag in the UTF-8 text
    has_limit: bool = False


@dataclass(frozen=True)
class Transmission:
    """A ``<transmission>``'s reduction G for one joint (joint torque = G · motor torque)."""

    reduction: float
    line: int


@dataclass(frozen=True)
class UrdfSource:
    """A URDF file read and checked by `read_urdf`.

    Attributes
    ----------
    path
        The file (resolved relative to the spec file).
    text
        Its content as given to Pinocchio (the model stage parses this, never the
        file): identical to the file except that ``continuous`` joints are rewritten
        as ``revolute`` ones without position limits (Pinocchio would otherwise give
        them two coordinates, cos q and sin q).
    robot
        The ``<robot name>``.
    movable
        Movable joints in Pinocchio's order (the candidate coordinates).
    kinds
        ``revolute`` or ``prismatic`` for each of `movable`.
    elements
        Every ``<joint>`` element with its line, by name.
    position_limits
        ``(lower, upper)`` of each revolute and prismatic joint with a ``<limit>``.
    mimic
        The ``<mimic>`` joints (none of them a coordinate, see `ctrlcheck.spec.urdf_physics`).
    transmissions
        The ``<mechanicalReduction>`` of each joint driven by a ``<transmission>``.
    """

    path: Path
    text: str
    robot: str
    movable: tuple[str, ...]
    kinds: tuple[str, ...]
    elements: dict[str, UrdfJoint]
    position_limits: dict[str, tuple[float, float]] = field(default_factory=dict)
    mimic: dict[str, Mimic] = field(default_factory=dict)
    transmissions: dict[str, Transmission] = field(default_factory=dict)

    def where(self, joint: str) -> str:
        """``file:line: <joint name=...>`` for messages."""
        el = self.elements.get(joint)
        if el is None:
            return f"{self.path}"
        return f"{self.path}:{el.line}: <joint name={el.name!r} type={el.type!r}>"


def _parser_messages(raw: str) -> list[str]:
    """Urdfdom's ``Error:`` lines (its ``at line N in file.cpp`` continuations dropped)."""
    out = []
    for line in raw.splitlines():
        line = line.strip()
        if line.startswith("Error:"):
            out.append(line[len("Error:"):].strip())
    return out


#: a movable joint's name becomes a coordinate (a symbol, a state name, part of check ids and
#: report labels): restricted to the identifiers a spec's own names use (`spec.schema.Ident`)
_IDENTIFIER = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_CONTINUOUS = re.compile(rb"""(type\s*=\s*)(["'])continuous\2""")


def _revolute_text(text: str, joints: dict[str, UrdfJoint]) -> str:
    """Return the URDF with every ``continuous`` joint written as a limit-free ``revolute`` one.

    A ``<limit>`` with effort and velocity 0 (meaning: none) is added where the
    joint has none, because urdfdom requires one on a revolute joint; its
    lower = upper = 0 means "no position limit" to `ctrlcheck.model.rigid`.
    """
    cont = sorted((j for j in joints.values() if j.type == "continuous"),
                  key=lambda j: j.offset, reverse=True)
    if not cont:
        return text
    data = text.encode("utf-8")
    for j in cont:
        end = data.index(b">", j.offset)
        tag = _CONTINUOUS.sub(rb"\1\2revolute\2", data[j.offset:end], count=1)
        extra = b"" if j.has_limit else b'<limit effort="0" velocity="0"/>'
        data = data[:j.offset] + tag + b">" + extra + data[end + 1:]
    return data.decode("utf-8")


def build_pinocchio(text: str, path: Path) -> Any:
    """Pinocchio model of the URDF text (no geometry); raises `UrdfProblem` on failure.

    urdfdom (the C++ URDF parser inside Pinocchio) reports problems on the process's
    standard error and sometimes still returns a model (e.g. an ``<inertial>`` with
    an unreadable mass is dropped). Its output is captured at the file-descriptor
    level and any ``Error:`` it reports is a `UrdfProblem`.
    """
    import pinocchio as pin

    model, failure = None, None
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            model = pin.buildModelFromXML(text)
        except (ValueError, RuntimeError, IndexError) as exc:
            failure = str(exc)
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        tmp.seek(0)
        raw = tmp.read(1_000_000).decode("utf-8", errors="replace")
    errors = _parser_messages(raw)
    if errors or failure is not None or model is None:
        detail = "; ".join(errors) or failure or "no model"
        raise UrdfProblem(f"{path}: the URDF parser (urdfdom, in Pinocchio) reports: {detail}",
                          "fix the element it names; every movable joint needs <limit> and "
                          "every inertial value must be a number")
    return model


def read_urdf(spec_path: Path, plant: UrdfPlant) -> UrdfSource:
    """Read and check the URDF ``plant.file`` (relative to the spec file ``spec_path``).

    ``plant.joints`` (the coordinates kept) and ``plant.lumped_inertia`` shape the checks
    of `ctrlcheck.spec.urdf_physics`.

    Raises
    ------
    UrdfProblem
        Missing, unreadable or oversized file, malformed XML, a limit exceeded, an
        unsupported joint, impossible physics (`UrdfProblems`: every one found).
    """
    path = Path(plant.file)
    if not path.is_absolute():
        path = spec_path.parent / path
    try:
        raw = read_regular_file(path, limit_name="MAX_URDF_BYTES", what="URDF file")
        text = decode_utf8(raw, path, what="URDF file")
    except FileNotFoundError:
        raise UrdfProblem(f"URDF file not found: {path}",
                          "`file:` is relative to the spec file's folder") from None
    except InputFileError as exc:
        raise UrdfProblem(str(exc)) from None
    tree = scan_urdf(path, raw)
    mimic = validate_tree(tree, path, keep=plant.joints,
                          lumped_inertia=bool(getattr(plant, "lumped_inertia", False)))
    joints = {n: UrdfJoint(n, j.type, j.line, j.offset, "limit" in j.parts)
              for n, j in tree.joints.items()}
    text = _revolute_text(text, joints)
    model = build_pinocchio(text, path)
    movable, kinds = [], []
    for jid in range(1, model.njoints):
        name = str(model.names[jid])
        jm = model.joints[jid]
        if jm.nq != 1 or jm.nv != 1:
            el = joints.get(name)
            where = f"{path}:{el.line}: <joint name={name!r}>" if el else f"{path}: {name!r}"
            raise UrdfProblem(f"{where}: has {jm.nq} position coordinates; only 1-DOF revolute "
                              "and prismatic joints are supported")
        if not _IDENTIFIER.match(name):
            el = joints.get(name)
            where = f"{path}:{el.line}: <joint name={name!r}>" if el else f"{path}: {name!r}"
            suggestion = re.sub(r"\W", "_", name)
            suggestion = suggestion if suggestion[:1].isalpha() else "j_" + suggestion
            raise UrdfProblem(f"{where}: a movable joint's name is a coordinate of the model and "
                              "must be an identifier (a letter, then letters, digits or _)",
                              f"rename the joint in the URDF, e.g. {suggestion!r} (fixed joints "
                              "and links may keep any name)")
        movable.append(name)
        kinds.append("prismatic" if "Prismatic" in jm.shortname()
                     or jm.shortname().startswith("JointModelP") else "revolute")
    if not movable:
        raise UrdfProblem(f"{path}: the robot {tree.robot!r} has no revolute or prismatic joint")
    return UrdfSource(path, text, tree.robot, tuple(movable), tuple(kinds), joints,
                      _position_limits(tree), mimic, _transmissions(tree, path))


def _position_limits(tree: UrdfTree) -> dict[str, tuple[float, float]]:
    out = {}
    for n, j in tree.joints.items():
        lim = j.parts.get("limit")
        if j.type in ("revolute", "prismatic") and lim is not None:
            out[n] = (float(lim.attrs.get("lower", "0")), float(lim.attrs.get("upper", "0")))
    return out


def _transmissions(tree: UrdfTree, path: Path) -> dict[str, Transmission]:
    """Reduction G of each movable joint named by a ``<transmission>`` (1 when none given)."""
    out: dict[str, Transmission] = {}
    problems = []
    for tr in tree.transmissions:
        if tr.reduction is None:
            continue
        try:
            g = float(tr.reduction)
        except ValueError:
            g = math.nan
        if not (math.isfinite(g) and g != 0):
            problems.append(UrdfProblem(
                f"{path}:{tr.reduction_line}: <transmission name={tr.name!r}> "
                f"<mechanicalReduction>: expected a finite nonzero number, found "
                f"{tr.reduction!r}"))
            continue
        for name in tr.joints:
            j: JointRec | None = tree.joints.get(name)
            if j is not None and j.type in MOVABLE:
                out[name] = Transmission(g, tr.reduction_line)
    if problems:
        raise UrdfProblems(problems)
    return out
