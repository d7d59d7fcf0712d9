"""Rigid-body kinematic trees as plain data.

The interface between the model stage's Pinocchio backend and the simulator's compiled
rigid-body kernel.

A `ChainData` describes a tree of 1-DOF joints (revolute or prismatic) in
Pinocchio's conventions [1]_: joint i has a parent (``-1`` = the base), a fixed
placement ``placements[i]`` = the homogeneous transform from the parent's joint
frame to joint i's frame at q_i = 0, and moves about (revolute) or along
(prismatic) the unit vector ``axes[i]`` expressed in its own frame. Body i is
rigidly attached to joint i's frame: mass ``masses[i]``, centre of mass
``coms[i]`` and rotational inertia about the centre of mass ``inertias[i]``,
both in joint i's frame. ``rotor_inertia[i]`` is the reflected drive-train
inertia G²·Jm added to M's diagonal (Pinocchio's ``armature``). ``gravity`` is
the gravitational acceleration in the base frame (e.g. ``[0, 0, -9.81]``).

Joints are numbered in Pinocchio's (depth-first, kinematic) order, so parents
always come before their children. Everything is SI.

References
----------
.. [1] J. Carpentier et al., "The Pinocchio C++ library: a fast and flexible
   implementation of rigid body dynamics algorithms and their analytical
   derivatives", IEEE/SICE SII, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

REVOLUTE = "revolute"
PRISMATIC = "prismatic"


@dataclass(frozen=True, eq=False)
class ChainData:
    """A tree of 1-DOF joints with rigid bodies, as arrays (see the module docstring)."""

    names: tuple[str, ...]
    kinds: tuple[str, ...]          # "revolute" | "prismatic"
    parents: tuple[int, ...]        # -1 for a joint attached to the base
    axes: Array                     # (n, 3) unit vectors, joint frame
    placements: Array               # (n, 4, 4) parent joint frame -> joint frame at q = 0
    masses: Array                   # (n,)
    coms: Array                     # (n, 3) centre of mass, joint frame
    inertias: Array                 # (n, 3, 3) about the centre of mass, joint frame
    rotor_inertia: Array            # (n,) G² Jm, added to M's diagonal
    gravity: Array                  # (3,) base frame

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.names)

    # ----- Pinocchio ------------------------------------------------------------------------
    def to_pinocchio(self) -> Any:
        """Return a `pinocchio.Model` with the same joints, bodies, armature and gravity."""
        import pinocchio as pin

        model = pin.Model()
        ids: list[int] = []
        for i in range(self.n):
            parent = 0 if self.parents[i] < 0 else ids[self.parents[i]]
            axis = np.asarray(self.axes[i], dtype=float)
            if self.kinds[i] == REVOLUTE:
                joint = pin.JointModelRevoluteUnaligned(axis)
            else:
                joint = pin.JointModelPrismaticUnaligned(axis)
            T = self.placements[i]
            placement = pin.SE3(np.asarray(T[:3, :3], dtype=float),
                                np.asarray(T[:3, 3], dtype=float))
            jid = model.addJoint(parent, joint, placement, self.names[i])
            model.appendBodyToJoint(
                jid, pin.Inertia(float(self.masses[i]), np.asarray(self.coms[i], dtype=float),
                                 np.asarray(self.inertias[i], dtype=float)), pin.SE3.Identity())
            ids.append(jid)
        model.armature = np.asarray(self.rotor_inertia, dtype=float).copy()
        model.gravity.linear = np.asarray(self.gravity, dtype=float)
        return model

    @classmethod
    def from_pinocchio(cls, model: Any) -> ChainData:
        """Read a `pinocchio.Model` whose joints are all 1-DOF revolute or prismatic.

        Raises
        ------
        ValueError
            If a joint has more than one degree of freedom or is of another kind
            (the caller turns this into a `SpecError` naming the URDF element).
        """
        names, kinds, parents, axes, placements = [], [], [], [], []
        masses, coms, inertias = [], [], []
        for jid in range(1, model.njoints):
            jm = model.joints[jid]
            short = jm.shortname()
            if jm.nq != 1 or jm.nv != 1:
                raise ValueError(f"joint {model.names[jid]!r} ({short}) has "
                                 f"{jm.nq} position coordinates; only 1-DOF joints are supported")
            if "Revolute" in short or short in {"JointModelRX", "JointModelRY", "JointModelRZ"}:
                kind = REVOLUTE
            elif "Prismatic" in short or short in {"JointModelPX", "JointModelPY",
                                                    "JointModelPZ"}:
                kind = PRISMATIC
            else:
                raise ValueError(f"joint {model.names[jid]!r} is a {short}; only revolute and "
                                 "prismatic joints are supported")
            if "Unbounded" in short:
                raise ValueError(f"joint {model.names[jid]!r} is continuous (unbounded, "
                                 "nq = 2); declare it revolute")
            axis = _joint_axis(jm, short)
            names.append(model.names[jid])
            kinds.append(kind)
            parents.append(int(model.parents[jid]) - 1)
            axes.append(axis)
            placements.append(np.asarray(model.jointPlacements[jid].homogeneous, dtype=float))
            Y = model.inertias[jid]
            masses.append(float(Y.mass))
            coms.append(np.asarray(Y.lever, dtype=float).copy())
            inertias.append(np.asarray(Y.inertia, dtype=float).copy())
        n = len(names)
        return cls(
            names=tuple(names), kinds=tuple(kinds), parents=tuple(parents),
            axes=np.array(axes, dtype=float).reshape(n, 3),
            placements=np.array(placements, dtype=float).reshape(n, 4, 4),
            masses=np.array(masses, dtype=float),
            coms=np.array(coms, dtype=float).reshape(n, 3),
            inertias=np.array(inertias, dtype=float).reshape(n, 3, 3),
            rotor_inertia=np.asarray(model.armature, dtype=float).reshape(n).copy(),
            gravity=np.asarray(model.gravity.linear, dtype=float).copy(),
        )


def _joint_axis(jm: Any, short: str) -> Array:
    """Return the unit motion axis of a 1-DOF Pinocchio joint, in its own frame."""
    for suffix, axis in (("X", (1.0, 0.0, 0.0)), ("Y", (0.0, 1.0, 0.0)), ("Z", (0.0, 0.0, 1.0))):
        if short.endswith(suffix) and "Unaligned" not in short:
            return np.array(axis)
    # the generic JointModel wrapper of Pinocchio 3 has no `axis`; the concrete model has
    axis_of = jm.axis if hasattr(jm, "axis") else jm.extract().axis
    a = np.asarray(axis_of, dtype=float).reshape(3)
    out: Array = a / np.linalg.norm(a)
    return out
