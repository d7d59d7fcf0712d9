"""Streaming pre-pass over a URDF file: sizes, XML safety and a line map, before any parser.

The standard library's expat parser reads the text once, and aborts as soon as a count
exceeds its limit (`ctrlcheck.spec.limits`: elements, nesting depth, links, joints), so a
60,000-joint file is refused after its 1,001st ``<joint>`` in milliseconds, and a
5,000-joint chain never reaches Pinocchio (whose URDF parser recurses once per joint and
overflows the C stack there). A ``<!DOCTYPE>`` (and with it every entity declaration,
"billion laughs" included) is refused outright: URDF files do not use them.

What it records is what `ctrlcheck.spec.urdf_physics` validates and what messages cite:
every ``<link>``, ``<joint>`` and ``<transmission>`` with the line of each element that
matters (``<inertial>``, ``<mass>``, ``<inertia>``, ``<origin>``, ``<axis>``, ``<limit>``,
``<dynamics>``, ``<mimic>``, ``<mechanicalReduction>``), attributes as written.
"""

from __future__ import annotations

import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path

from ctrlcheck.spec import limits


class UrdfProblem(Exception):
    """One problem in a URDF file (message already names the file, line and element)."""

    def __init__(self, message: str, hint: str | None = None):
        super().__init__(message)
        self.hint = hint


class UrdfProblems(UrdfProblem):
    """Several problems found at once (``items``), e.g. every bad inertia of a file."""

    def __init__(self, items: list[UrdfProblem]):
        super().__init__("\n".join(str(p) for p in items), items[0].hint if items else None)
        self.items = items


@dataclass
class Tag:
    """An element as written: its line and attributes."""

    line: int
    attrs: dict[str, str]


@dataclass
class LinkRec:
    """A ``<link>``: its line and, when given, its ``<inertial>`` parts."""

    name: str
    line: int
    inertial: Tag | None = None
    mass: Tag | None = None
    inertia: Tag | None = None
    origin: Tag | None = None      # of the <inertial>

    def where(self, path: Path, tag: Tag | None = None) -> str:
        """``file:line: <link name=...>`` (the line of ``tag`` when given)."""
        return f"{path}:{(tag or Tag(self.line, {})).line}: <link name={self.name!r}>"


@dataclass
class JointRec:
    """A ``<joint>`` with the elements under it."""

    name: str
    type: str
    line: int
    offset: int                    # byte offset of the start tag in the UTF-8 text
    parts: dict[str, Tag] = field(default_factory=dict)   # parent, child, origin, axis, ...

    def where(self, path: Path, tag: Tag | None = None) -> str:
        """``file:line: <joint name=... type=...>`` (the line of ``tag`` when given)."""
        line = (tag or Tag(self.line, {})).line
        return f"{path}:{line}: <joint name={self.name!r} type={self.type!r}>"


@dataclass
class TransmissionRec:
    """A ``<transmission>``: the joints it drives and its mechanical reduction."""

    name: str
    line: int
    joints: list[str] = field(default_factory=list)
    reduction: str | None = None
    reduction_line: int = 0


@dataclass
class UrdfTree:
    """Everything the pre-pass records (see the module docstring)."""

    robot: str
    links: dict[str, LinkRec]
    joints: dict[str, JointRec]
    transmissions: list[TransmissionRec]
    duplicates: list[UrdfProblem]  # a second <link> or <joint> of the same name
    robot_line: int = 1


_JOINT_PARTS = {"parent", "child", "origin", "axis", "limit", "dynamics", "mimic",
                "safety_controller", "calibration"}


class _Scanner:
    """expat handlers building a `UrdfTree` (one instance per file)."""

    def __init__(self, path: Path):
        self.path = path
        self.parser = xml.parsers.expat.ParserCreate()
        self.stack: list[str] = []
        self.elements = 0
        self.robot: str | None = None
        self.robot_line = 1
        self.links: dict[str, LinkRec] = {}
        self.joints: dict[str, JointRec] = {}
        self.trans: list[TransmissionRec] = []
        self.dups: list[UrdfProblem] = []
        self.link: LinkRec | None = None
        self.joint: JointRec | None = None
        self.tr: TransmissionRec | None = None
        self.text: list[str] | None = None

    def limit(self, line: int, what: str, name: str) -> UrdfProblem:
        return UrdfProblem(f"{self.path}:{line}: more than {getattr(limits, name):,} {what} "
                           f"({limits.named(name)})",
                           "ctrlcheck models one robot arm; remove what the model does not "
                           "need, or split the description")

    def start(self, tag: str, attrs: dict[str, str]) -> None:
        line = self.parser.CurrentLineNumber
        self.elements += 1
        self.stack.append(tag)
        depth = len(self.stack)
        if self.elements > limits.MAX_URDF_ELEMENTS:
            raise self.limit(line, "XML elements", "MAX_URDF_ELEMENTS")
        if depth > limits.MAX_URDF_DEPTH:
            raise self.limit(line, "levels of nested elements", "MAX_URDF_DEPTH")
        if depth == 1:
            if tag != "robot":
                raise UrdfProblem(f"{self.path}:{line}: the root element is <{tag}>; a URDF "
                                  "file has <robot name=...> at its root")
            self.robot, self.robot_line = attrs.get("name", ""), line
            if not self.robot:  # urdfdom refuses it, without a line
                raise UrdfProblem(f"{self.path}:{line}: <robot> needs a `name` attribute")
        elif depth == 2:
            self.top(tag, attrs, line)
        elif depth == 3:
            self.child(tag, attrs, line)
        elif depth == 4:
            self.grandchild(tag, attrs, line)

    def top(self, tag: str, attrs: dict[str, str], line: int) -> None:
        self.link = self.joint = self.tr = None
        if tag == "link":
            if len(self.links) >= limits.MAX_URDF_LINKS:
                raise self.limit(line, "<link> elements", "MAX_URDF_LINKS")
            name = attrs.get("name")
            if not name:
                raise UrdfProblem(f"{self.path}:{line}: <link> needs a `name` attribute")
            self.link = LinkRec(name, line)
            if name in self.links:
                self.dups.append(UrdfProblem(
                    f"{self.link.where(self.path)}: a second link named {name!r} (the first "
                    f"is at line {self.links[name].line}); link names must be unique"))
            else:
                self.links[name] = self.link
        elif tag == "joint":
            if len(self.joints) >= limits.MAX_URDF_JOINTS:
                raise self.limit(line, "<joint> elements", "MAX_URDF_JOINTS")
            name, typ = attrs.get("name"), attrs.get("type")
            if not name or not typ:
                raise UrdfProblem(f"{self.path}:{line}: <joint> needs both `name` and `type` "
                                  f"attributes (found {dict(attrs)})")
            self.joint = JointRec(name, typ, line, self.parser.CurrentByteIndex)
            if name in self.joints:
                self.dups.append(UrdfProblem(
                    f"{self.joint.where(self.path)}: a second joint named {name!r} (the first "
                    f"is at line {self.joints[name].line}); joint names must be unique"))
            else:
                self.joints[name] = self.joint
        elif tag == "transmission":
            self.tr = TransmissionRec(attrs.get("name", ""), line)
            self.trans.append(self.tr)

    def child(self, tag: str, attrs: dict[str, str], line: int) -> None:
        if self.link is not None and tag == "inertial" and self.link.inertial is None:
            self.link.inertial = Tag(line, attrs)
        elif self.joint is not None and tag in _JOINT_PARTS:
            self.joint.parts.setdefault(tag, Tag(line, attrs))
        elif self.tr is not None and tag == "joint":
            self.tr.joints.append(attrs.get("name", ""))
        elif self.tr is not None and tag == "mechanicalReduction":  # the old format
            self.text, self.tr.reduction_line = [], line

    def grandchild(self, tag: str, attrs: dict[str, str], line: int) -> None:
        if self.link is not None and self.stack[2] == "inertial":
            if tag in ("mass", "inertia", "origin") and getattr(self.link, tag) is None:
                setattr(self.link, tag, Tag(line, attrs))
        elif (self.tr is not None and tag == "mechanicalReduction"
              and self.stack[2] == "actuator"):
            self.text, self.tr.reduction_line = [], line

    def chars(self, data: str) -> None:
        if self.text is not None:
            self.text.append(data)

    def end(self, tag: str) -> None:
        if tag == "mechanicalReduction" and self.text is not None and self.tr is not None:
            if self.tr.reduction is None:
                self.tr.reduction = "".join(self.text).strip()
            self.text = None
        self.stack.pop()

    def doctype(self, *_: object) -> None:
        raise UrdfProblem(f"{self.path}:{self.parser.CurrentLineNumber}: a <!DOCTYPE> "
                          "declaration (entities, external references) is not accepted in "
                          "a URDF file", "delete the <!DOCTYPE ...> declaration")

    def run(self, data: bytes) -> UrdfTree:
        p = self.parser
        p.StartElementHandler = self.start
        p.EndElementHandler = self.end
        p.CharacterDataHandler = self.chars
        p.StartDoctypeDeclHandler = self.doctype
        p.EntityDeclHandler = self.doctype
        p.SetParamEntityParsing(xml.parsers.expat.XML_PARAM_ENTITY_PARSING_NEVER)
        try:
            p.Parse(data, True)
        except xml.parsers.expat.ExpatError as exc:
            raise UrdfProblem(f"{self.path}:{exc.lineno}:{exc.offset + 1}: malformed XML: "
                              f"{xml.parsers.expat.ErrorString(exc.code)}",
                              "the URDF must be well-formed XML (check the tags near that "
                              "line)") from None
        if self.robot is None:
            raise UrdfProblem(f"{self.path}: no <robot> element")
        return UrdfTree(self.robot, self.links, self.joints, self.trans, self.dups,
                        self.robot_line)


def scan_urdf(path: Path, data: bytes) -> UrdfTree:
    """Run the pre-pass on the UTF-8 bytes ``data`` of ``path`` (raises `UrdfProblem`)."""
    return _Scanner(path).run(data)
