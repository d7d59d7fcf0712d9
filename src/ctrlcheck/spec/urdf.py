"""Read the URDF file a ``kind: urdf`` spec points at (the only place URDF files are read).

The text is scanned once with the standard library's expat parser to locate
every ``<joint>`` (line numbers for messages, kinds we do not support), then
parsed by Pinocchio (`pinocchio.buildModelFromXML`, kinematics and inertias
only: mesh files are never opened) to learn the movable joints in Pinocchio's
kinematic (depth-first) order, which is the order of the coordinates.

Every problem becomes a `SpecIssue` located at the spec's ``plant.file`` line
whose message names the URDF file, the element and its line.
"""

from __future__ import annotations

import os
import re
import sys
import tempfile
import xml.parsers.expat
from dataclasses import dataclass
from pathlib import Path
from typing import Any

#: URDF joint types accepted (``continuous`` = revolute without position limits).
SUPPORTED = {"revolute", "prismatic", "fixed", "continuous"}
#: A URDF file larger than this is refused (a robot description is tens of KB).
MAX_BYTES = 20_000_000


class UrdfProblem(Exception):
    """One problem in a URDF file (message already names the file and element)."""

    def __init__(self, message: str, hint: str | None = None):
        super().__init__(message)
        self.hint = hint


@dataclass(frozen=True)
class UrdfJoint:
    """A ``<joint>`` element as written."""

    name: str
    type: str
    line: int
    offset: int = -1        # byte offset of the start tag in the UTF-8 text
    has_limit: bool = False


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
    """

    path: Path
    text: str
    robot: str
    movable: tuple[str, ...]
    kinds: tuple[str, ...]
    elements: dict[str, UrdfJoint]

    def where(self, joint: str) -> str:
        """``file:line: <joint name=...>`` for messages."""
        el = self.elements.get(joint)
        if el is None:
            return f"{self.path}"
        return f"{self.path}:{el.line}: <joint name={el.name!r} type={el.type!r}>"


def _scan(path: Path, text: str) -> tuple[str, dict[str, UrdfJoint]]:
    """Locate ``<robot>`` and every ``<joint>`` with expat (raises `UrdfProblem`)."""
    parser = xml.parsers.expat.ParserCreate()
    joints: dict[str, UrdfJoint] = {}
    depth = [0]
    robot: list[str] = []
    current: list[str] = []

    def start(tag: str, attrs: dict[str, str]) -> None:
        depth[0] += 1
        line = parser.CurrentLineNumber
        if tag == "limit" and depth[0] == 3 and current:
            j = joints[current[0]]
            joints[j.name] = UrdfJoint(j.name, j.type, j.line, j.offset, True)
        if depth[0] == 1:
            if tag != "robot":
                raise UrdfProblem(f"{path}:{line}: the root element is <{tag}>; a URDF file "
                                  "has <robot name=...> at its root")
            robot.append(attrs.get("name", ""))
        if tag == "joint" and depth[0] == 2:
            name = attrs.get("name")
            typ = attrs.get("type")
            if not name or not typ:
                raise UrdfProblem(f"{path}:{line}: <joint> needs both `name` and `type` "
                                  f"attributes (found {dict(attrs)})")
            joints[name] = UrdfJoint(name, typ, line, parser.CurrentByteIndex)
            current[:] = [name]

    def end(tag: str) -> None:
        if tag == "joint" and depth[0] == 2:
            current.clear()
        depth[0] -= 1

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as exc:
        raise UrdfProblem(f"{path}:{exc.lineno}:{exc.offset + 1}: malformed XML: "
                          f"{xml.parsers.expat.ErrorString(exc.code)}",
                          "the URDF must be well-formed XML (check the tags near that line)"
                          ) from None
    if not robot:
        raise UrdfProblem(f"{path}: no <robot> element")
    return robot[0], joints


def _check_kinds(path: Path, joints: dict[str, UrdfJoint]) -> None:
    for j in joints.values():
        if j.type in SUPPORTED:
            continue
        where = f"{path}:{j.line}: <joint name={j.name!r} type={j.type!r}>"
        if j.type == "floating":
            raise UrdfProblem(f"{where}: a floating joint (a free-flying base) is not supported; "
                              "ctrlcheck models fixed-base robots",
                              "remove the floating joint so that the robot is fixed to the world")
        raise UrdfProblem(f"{where}: joint type {j.type!r} is not supported; expected one of "
                          "revolute, prismatic, fixed")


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


def read_urdf(spec_path: Path, file: str) -> UrdfSource:
    """Read and check the URDF ``file`` (relative to the spec file ``spec_path``).

    Raises
    ------
    UrdfProblem
        Missing or unreadable file, malformed XML, or an unsupported joint.
    """
    path = Path(file)
    if not path.is_absolute():
        path = spec_path.parent / path
    try:
        size = path.stat().st_size
    except FileNotFoundError:
        raise UrdfProblem(f"URDF file not found: {path}",
                          "`file:` is relative to the spec file's folder") from None
    except OSError as exc:
        raise UrdfProblem(f"cannot read the URDF file {path}: {exc}") from None
    if size > MAX_BYTES:
        raise UrdfProblem(f"{path}: {size} bytes is too large for a robot description "
                          f"(limit {MAX_BYTES})")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise UrdfProblem(f"cannot read the URDF file {path}: {exc}") from None
    robot, joints = _scan(path, text)
    _check_kinds(path, joints)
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
        raise UrdfProblem(f"{path}: the robot {robot!r} has no revolute or prismatic joint")
    return UrdfSource(path, text, robot, tuple(movable), tuple(kinds), joints)
