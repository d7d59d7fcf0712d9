"""Physical validation of a URDF (pre-pass of `ctrlcheck.spec.urdf_scan`), before Pinocchio.

The same rules as for the links of a DH spec (`ctrlcheck.spec.validate`), each problem
named with the URDF file, the line of the element and the link or joint:

- every number is a finite decimal number; masses 0 <= m <= `MAX_LINK_MASS`; inertia
  tensors positive semidefinite, with principal moments obeying the triangle inequality
  I1 + I2 >= I3 (each moment is a sum of two non-negative second moments of the mass
  distribution) unless the spec sets ``lumped_inertia: true``, and at most
  `MAX_LINK_INERTIA`; origins finite and within `MAX_URDF_LENGTH`;
- each joint's ``<axis>`` finite and of length at least `AXIS_MIN_NORM` (Pinocchio
  normalizes it); position limits with lower <= upper;
- the links form one tree: unique names, every ``<parent>``/``<child>`` naming a link, no
  link the child of two joints, one root, no part detached from the root (a loop of
  joints is such a part: its links have parents but no path to the root);
- a ``<mimic>`` joint is not a coordinate and does not mimic one (ctrlcheck does not model
  the constraint), and a kept movable joint whose child link has no ``<inertial>`` moves
  some mass (a link left without ``<inertial>`` has none: a visual-only description).

A zero mass written as such is accepted (a massless frame or a light finger), as for DH
links; if it makes M singular, ``model.M_positive_definite`` fails and names the joint.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ctrlcheck.spec import limits
from ctrlcheck.spec.urdf_scan import JointRec, LinkRec, Tag, UrdfProblem, UrdfTree

#: URDF joint types accepted (``continuous`` = revolute without position limits).
SUPPORTED = {"revolute", "prismatic", "fixed", "continuous"}
MOVABLE = {"revolute", "prismatic", "continuous"}
#: shortest accepted ``<axis xyz>`` (it is normalized; a shorter one is a typo or zero)
AXIS_MIN_NORM = 1e-6
_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
_NONFINITE = re.compile(r"[+-]?(nan|inf|infinity)", re.IGNORECASE)
_INERTIA_HINT = "<inertia> holds the tensor about the centre of mass, in the <inertial> frame"


@dataclass(frozen=True)
class Mimic:
    """A ``<mimic>``: q_joint = multiplier · q_master + offset."""

    master: str
    multiplier: float
    offset: float
    line: int


class _Checker:
    def __init__(self, tree: UrdfTree, path: Path, keep: set[str], lumped: bool):
        self.tree, self.path, self.keep, self.lumped = tree, path, keep, lumped
        self.problems: list[UrdfProblem] = list(tree.duplicates)
        self.mimic: dict[str, Mimic] = {}

    def fail(self, message: str, hint: str | None = None) -> None:
        self.problems.append(UrdfProblem(message, hint))

    def numbers(self, where: str, tag: Tag, attr: str, count: int,
                default: str | None = None) -> list[float] | None:
        """Parse ``count`` numbers from attribute ``attr`` (None after reporting a problem)."""
        raw = tag.attrs.get(attr, default)
        elem = f"{where}: {attr}={raw!r}"
        if raw is None:
            self.fail(f"{where}: the `{attr}` attribute is missing")
            return None
        parts = raw.split()
        if len(parts) != count:
            self.fail(f"{elem}: expected {count} number{'s' if count > 1 else ''}, "
                      f"found {len(parts)}")
            return None
        out = []
        for t in parts:
            if _NONFINITE.fullmatch(t) or (_NUMBER.fullmatch(t) and not math.isfinite(float(t))):
                self.fail(f"{elem}: {t} is not a finite number")
                return None
            if not _NUMBER.fullmatch(t):
                self.fail(f"{elem}: {t!r} is not a number")
                return None
            out.append(float(t))
        return out

    def origin(self, where: str, tag: Tag | None) -> None:
        if tag is None:
            return
        xyz = self.numbers(where, tag, "xyz", 3, "0 0 0")
        self.numbers(where, tag, "rpy", 3, "0 0 0")
        if xyz is not None and max(abs(v) for v in xyz) > limits.MAX_URDF_LENGTH:
            self.fail(f"{where}: xyz={tag.attrs.get('xyz')!r} is farther than "
                      f"{limits.MAX_URDF_LENGTH:g} m ({limits.named('MAX_URDF_LENGTH')})",
                      "URDF lengths are in metres")

    # ----- links ------------------------------------------------------------------------
    def link(self, lk: LinkRec, moved: bool) -> float:
        """Check one link's <inertial>; return its mass (0 when none or invalid).

        The inertia's physics (positive semidefinite, triangle inequality) is checked where
        it enters M, C and g: on links ``moved`` by a coordinate. A link fixed to the world
        (a mobile base's antenna) needs only finite numbers within the limits.
        """
        if lk.inertial is None:
            return 0.0
        self.origin(lk.where(self.path, lk.origin) + " <inertial><origin>", lk.origin)
        mass = 0.0
        if lk.mass is None:
            self.fail(f"{lk.where(self.path, lk.inertial)}: <inertial> has no <mass value=...>")
        else:
            where = lk.where(self.path, lk.mass) + " <mass>"
            v = self.numbers(where, lk.mass, "value", 1)
            if v is not None and not 0 <= v[0] <= limits.MAX_LINK_MASS:
                self.fail(f"{where}: the mass must be >= 0 kg (0 for a massless link) and at "
                          f"most {limits.MAX_LINK_MASS:g} kg; found {v[0]:g} "
                          f"({limits.named('MAX_LINK_MASS')})")
            elif v is not None:
                mass = v[0]
        if lk.inertia is None:
            self.fail(f"{lk.where(self.path, lk.inertial)}: <inertial> has no <inertia "
                      "ixx=... ixy=... ixz=... iyy=... iyz=... izz=...>")
        else:
            self.inertia(lk, lk.inertia, moved)
        return mass

    def inertia(self, lk: LinkRec, tag: Tag, moved: bool) -> None:
        where = lk.where(self.path, tag) + " <inertia>"
        vals = [self.numbers(where, tag, k, 1) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]
        if any(v is None for v in vals):
            return
        ixx, ixy, ixz, iyy, iyz, izz = (v[0] for v in vals if v is not None)
        tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        lams = np.linalg.eigvalsh(tensor)
        tol = 1e-9 * max(1e-12, float(abs(tensor).max()))
        moments = ", ".join(f"{v:.6g}" for v in lams)
        if not moved:
            pass
        elif lams[0] < -tol:
            self.fail(f"{where}: the inertia tensor must be positive semidefinite; its "
                      f"principal moments are {moments}", _INERTIA_HINT)
        elif lams[0] + lams[1] < lams[2] - tol and not self.lumped:
            self.fail(f"{where}: the principal moments {moments} violate the triangle "
                      f"inequality ({lams[0]:.6g} + {lams[1]:.6g} < {lams[2]:.6g}); no rigid "
                      "body has this inertia", _INERTIA_HINT + "; for published data with "
                      "lumped link inertias set `plant.lumped_inertia: true` in the spec")
        if abs(lams).max() > limits.MAX_LINK_INERTIA:
            self.fail(f"{where}: the principal moment {abs(lams).max():g} kg m² exceeds "
                      f"{limits.named('MAX_LINK_INERTIA')}")

    # ----- joints -----------------------------------------------------------------------
    def joint(self, j: JointRec) -> None:
        where = j.where(self.path)
        if j.type not in SUPPORTED:
            if j.type == "floating":
                self.fail(f"{where}: a floating joint (a free-flying base) is not supported; "
                          "ctrlcheck models fixed-base robots",
                          "remove the floating joint so that the robot is fixed to the world")
            else:
                self.fail(f"{where}: joint type {j.type!r} is not supported; expected one "
                          "of revolute, continuous, prismatic, fixed")
            return
        for part in ("parent", "child"):
            tag = j.parts.get(part)
            link = tag.attrs.get("link") if tag else None
            if tag is None or not link:
                self.fail(f"{where}: needs <{part} link=...>")
            elif link not in self.tree.links:
                self.fail(f"{j.where(self.path, tag)}: <{part} link={link!r}> names no link "
                          "of the file")
        self.origin(j.where(self.path, j.parts.get("origin")) + " <origin>", j.parts.get("origin"))
        if j.type in MOVABLE:
            self.movable(j)

    def movable(self, j: JointRec) -> None:
        axis = j.parts.get("axis")
        if axis is not None:
            where = j.where(self.path, axis) + " <axis>"
            a = self.numbers(where, axis, "xyz", 3, "1 0 0")
            if a is not None and not float(np.linalg.norm(a)) >= AXIS_MIN_NORM:
                self.fail(f"{where}: the axis xyz={axis.attrs.get('xyz')!r} has length "
                          f"{float(np.linalg.norm(a)):g}; a joint needs a direction "
                          f"(length >= {AXIS_MIN_NORM:g}, normalized)",
                          "e.g. <axis xyz=\"0 0 1\"/> for the joint frame's z axis")
        lim = j.parts.get("limit")
        if lim is None and j.type != "continuous":
            self.fail(f"{j.where(self.path)}: a {j.type} joint needs <limit lower=... "
                      "upper=... effort=... velocity=...> (urdfdom refuses it otherwise)",
                      "a joint without position limits is `type=\"continuous\"`")
        elif lim is not None:
            where = j.where(self.path, lim) + " <limit>"
            # urdfdom requires effort and velocity; lower and upper default to 0
            vals = {k: self.numbers(where, lim, k, 1, "0" if k in ("lower", "upper") else None)
                    for k in ("lower", "upper", "effort", "velocity")}
            lo, hi = vals["lower"], vals["upper"]
            if j.type != "continuous" and lo and hi and lo[0] > hi[0]:
                self.fail(f"{where}: lower={lo[0]:g} is above upper={hi[0]:g}")
            for k in ("effort", "velocity"):
                v = vals[k]
                if v is not None and v[0] < 0:
                    self.fail(f"{where}: {k}={v[0]:g} must be >= 0")
        dyn = j.parts.get("dynamics")
        if dyn is not None:
            where = j.where(self.path, dyn) + " <dynamics>"
            for k in ("damping", "friction"):
                v = self.numbers(where, dyn, k, 1, "0")
                if v is not None and v[0] < 0:
                    self.fail(f"{where}: {k}={v[0]:g} must be >= 0")
        self.mimic_of(j)

    def mimic_of(self, j: JointRec) -> None:
        tag = j.parts.get("mimic")
        if tag is None:
            return
        where = j.where(self.path, tag) + " <mimic>"
        master = tag.attrs.get("joint", "")
        if master not in self.tree.joints or self.tree.joints[master].type not in MOVABLE:
            self.fail(f"{where}: joint={master!r} names no movable joint of the file")
            return
        mult = self.numbers(where, tag, "multiplier", 1, "1")
        off = self.numbers(where, tag, "offset", 1, "0")
        if mult is None or off is None:
            return
        self.mimic[j.name] = Mimic(master, mult[0], off[0], tag.line)
        if j.name in self.keep or master in self.keep:
            self.fail(f"{where}: {j.name!r} mimics {master!r} (q = {mult[0]:g} q_{master} + "
                      f"{off[0]:g}); ctrlcheck does not model mimic constraints, so neither "
                      "joint may be a coordinate",
                      f"leave both {j.name!r} and {master!r} out of `plant.joints:` (they "
                      "are then locked; give consistent `plant.locked:` values)")

    # ----- the tree ---------------------------------------------------------------------
    def tree_shape(self) -> tuple[str, dict[str, list[JointRec]]] | None:
        """Check that the links form one tree; return its root and children (None if not)."""
        links, joints = self.tree.links, self.tree.joints
        parent_of: dict[str, JointRec] = {}
        children: dict[str, list[JointRec]] = {n: [] for n in links}
        for j in joints.values():
            p, c = (j.parts.get(k) for k in ("parent", "child"))
            pl, cl = (t.attrs.get("link") if t else None for t in (p, c))
            if pl not in links or cl not in links or j.type not in SUPPORTED:
                continue  # reported by `joint`
            if cl in parent_of:
                self.fail(f"{j.where(self.path, c)}: link {cl!r} is already the child of "
                          f"joint {parent_of[cl].name!r} (line {parent_of[cl].line}); a URDF "
                          "is a tree (closed loops are not supported)")
                continue
            parent_of[cl] = j
            children[pl].append(j)
        roots = [lk for n, lk in links.items() if n not in parent_of]
        if len(roots) != 1:
            self.roots(roots)
            return None
        reached = self.reach(roots[0].name, children)
        lost = [lk for n, lk in links.items() if n not in reached]
        if lost:
            names = ", ".join(f"{lk.name!r} (line {lk.line})" for lk in lost[:5])
            self.fail(f"{self.path}:{lost[0].line}: {len(lost)} link(s) are not connected to "
                      f"the root link {roots[0].name!r}: {names}; their joints form a loop "
                      "detached from the robot (Pinocchio would drop them silently)",
                      "connect them to the robot or delete them")
            return None
        return roots[0].name, children

    def roots(self, roots: list[LinkRec]) -> None:
        if not self.tree.links:
            self.fail(f"{self.path}:{self.tree.robot_line}: <robot name={self.tree.robot!r}> "
                      "has no <link>")
        elif not roots:
            self.fail(f"{self.path}: every link is the child of a joint (the joints form a "
                      "loop); a URDF needs one root link")
        else:
            self.several_roots(roots)

    def several_roots(self, roots: list[LinkRec]) -> None:
        names = ", ".join(f"{lk.name!r} (line {lk.line})" for lk in roots[:5])
        self.fail(f"{self.path}:{roots[1].line}: {len(roots)} links are the child of no "
                  f"joint: {names}; a URDF is one tree with one root link, so all but one "
                  "are detached from the robot", "connect them with joints or delete them")

    @staticmethod
    def reach(root: str, children: dict[str, list[JointRec]]) -> list[str]:
        """Links reachable from ``root``, parents before children (no recursion)."""
        order, stack = [], [root]
        while stack:
            n = stack.pop()
            order.append(n)
            stack.extend(j.parts["child"].attrs["link"] for j in children[n])
        return order

    def moved_links(self, root: str, children: dict[str, list[JointRec]]) -> set[str]:
        """Links with a kept movable joint among their ancestors (they enter M, C, g)."""
        out: set[str] = set()
        stack = [(root, False)]
        while stack:
            n, moving = stack.pop()
            if moving:
                out.add(n)
            stack.extend((j.parts["child"].attrs["link"], moving or j.name in self.keep)
                         for j in children[n])
        return out

    def moving_mass(self, root: str, children: dict[str, list[JointRec]],
                    masses: dict[str, float]) -> None:
        """Refuse a kept joint whose child link has no <inertial> and no mass below it."""
        subtree = dict(masses)
        for n in reversed(self.reach(root, children)):
            subtree[n] = masses.get(n, 0.0) + sum(subtree[j.parts["child"].attrs["link"]]
                                                  for j in children[n])
        for js in children.values():
            for j in js:
                child = self.tree.links[j.parts["child"].attrs["link"]]
                if (j.name in self.keep and child.inertial is None
                        and subtree[child.name] == 0.0):
                    self.fail(f"{child.where(self.path)}: has no <inertial>, and joint "
                              f"{j.name!r} (line {j.line}) moves it and nothing with mass: "
                              "the coordinate would move no inertia (M singular)",
                              "give the link its <inertial> (an explicit <mass value=\"0\"/> "
                              "if it is really massless), or leave the joint out of "
                              "`plant.joints:`")


def validate_tree(tree: UrdfTree, path: Path, *, keep: Iterable[str] | None,
                  lumped_inertia: bool) -> dict[str, Mimic]:
    """Check ``tree`` (see the module docstring); return its mimic joints.

    Parameters
    ----------
    tree
        The pre-pass result.
    path
        The URDF file, for messages.
    keep
        The joints kept as coordinates (None: every movable joint).
    lumped_inertia
        Do not enforce the triangle inequality (the spec's ``lumped_inertia: true``).

    Raises
    ------
    UrdfProblem
        `UrdfProblems` with every problem found.
    """
    from ctrlcheck.spec.urdf_scan import UrdfProblems

    movable = [j.name for j in tree.joints.values() if j.type in MOVABLE]
    kept = set(movable) if keep is None else set(keep) & set(movable)
    if len(kept) > limits.MAX_CHAIN_JOINTS:
        raise UrdfProblem(f"{path}: {len(kept)} movable joints are coordinates; a chain is "
                          f"limited to {limits.MAX_CHAIN_JOINTS} "
                          f"({limits.named('MAX_CHAIN_JOINTS')})",
                          "keep a subset with `plant.joints:` (the others are locked)")
    ck = _Checker(tree, path, kept, lumped_inertia)
    for j in tree.joints.values():
        ck.joint(j)
    shape = ck.tree_shape()
    moved = set(tree.links) if shape is None else ck.moved_links(*shape)
    masses = {lk.name: ck.link(lk, lk.name in moved) for lk in tree.links.values()}
    if shape is not None:
        ck.moving_mass(shape[0], shape[1], masses)
    if ck.problems:
        raise UrdfProblems(ck.problems)
    return ck.mimic
