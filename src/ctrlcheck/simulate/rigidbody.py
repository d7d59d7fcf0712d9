"""A `ChainData` packed into the float array the compiled rigid-body kernel reads (`_rigid`).

The simulator's chain route (`codegen.module_for` on a plant whose ``chain`` is a
`ChainData`) compiles one module per number of joints and inputs; everything particular
to a robot (its joints, bodies, rotor inertias, gravity, input map, friction and effort
limits) travels in the array built here, in the place of the parameter vector of a
symbolic plant. See `_rigid` for the layout.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.model.chain import PRISMATIC, REVOLUTE, ChainData

Array = NDArray[np.float64]

#: numbers per joint in the packed array (must match `_rigid.J_SIZE`)
J_SIZE = 54


def packed_size(n: int, m: int) -> int:
    """Length of the packed array of an n-joint chain with m inputs."""
    return n * J_SIZE + 3 + n * max(m, 1) + 3 * n + max(m, 1)


def spatial_inertia(mass: float, com: Array, inertia: Array) -> Array:
    """Return the 6×6 spatial inertia about a frame's origin, (ω; v) ordering.

    6×6 spatial inertia about a frame's origin, (ω; v) ordering, from the mass, the centre of
    mass c and the rotational inertia I_c about c (Featherstone 2008, eq. (2.63)): [[I_c + m
    [c]× [c]×ᵀ, m [c]×], [m [c]×ᵀ, m 1]].
    """
    c = np.asarray(com, float).reshape(3)
    cx = np.array([[0.0, -c[2], c[1]], [c[2], 0.0, -c[0]], [-c[1], c[0], 0.0]])
    out = np.zeros((6, 6))
    out[:3, :3] = np.asarray(inertia, float).reshape(3, 3) + mass * cx @ cx.T
    out[:3, 3:] = mass * cx
    out[3:, :3] = mass * cx.T
    out[3:, 3:] = mass * np.eye(3)
    return out


def pack(chain: ChainData, *, input_map: Array | None = None,
         friction: dict[str, Array] | None = None, limits: Array | None = None) -> Array:
    """Return the packed array of ``chain`` with the plant's input map, friction and limits.

    The packed array of ``chain`` with the plant's input map E (n × m), friction (viscous,
    Coulomb, static per joint; NaN static = none) and effort limits per input (NaN = none).

    Parameters
    ----------
    chain
        The kinematic tree.
    input_map
        E, generalized force per unit input (default: identity, one torque per joint).
    friction
        ``{"viscous", "coulomb", "static"}`` arrays (default: none).
    limits
        Effort limit per input (default: none).

    Returns
    -------
    numpy.ndarray
        The array `_rigid` reads (``packed_size(n, m)`` floats).
    """
    n = chain.n
    E = np.eye(n) if input_map is None else np.asarray(input_map, float).reshape(n, -1)
    m = E.shape[1]
    mu = max(m, 1)
    p = np.zeros(packed_size(n, m))
    for i in range(n):
        b = i * J_SIZE
        kind = chain.kinds[i]
        if kind not in (REVOLUTE, PRISMATIC):
            raise ValueError(f"joint {chain.names[i]!r}: unsupported kind {kind!r}")
        parent = int(chain.parents[i])
        if not -1 <= parent < i:
            raise ValueError(f"joint {chain.names[i]!r}: parent {parent} must come before it "
                             "(Pinocchio's kinematic order)")
        axis = np.asarray(chain.axes[i], float).reshape(3)
        norm = float(np.linalg.norm(axis))
        if not norm > 0:
            raise ValueError(f"joint {chain.names[i]!r}: zero axis")
        T = np.asarray(chain.placements[i], float).reshape(4, 4)
        p[b] = 0.0 if kind == REVOLUTE else 1.0
        p[b + 1] = parent
        p[b + 2:b + 5] = axis / norm
        p[b + 5:b + 14] = T[:3, :3].reshape(-1)
        p[b + 14:b + 17] = T[:3, 3]
        p[b + 17:b + 53] = spatial_inertia(float(chain.masses[i]), chain.coms[i],
                                           chain.inertias[i]).reshape(-1)
        p[b + 53] = float(chain.rotor_inertia[i])
    o = n * J_SIZE
    p[o:o + 3] = np.asarray(chain.gravity, float).reshape(3)
    o += 3
    Ep = np.zeros((n, mu))
    Ep[:, :m] = E
    p[o:o + n * mu] = Ep.reshape(-1)
    o += n * mu
    fr = friction or {}
    for key, default in (("viscous", 0.0), ("coulomb", 0.0), ("static", np.nan)):
        vals = np.asarray(fr.get(key, np.full(n, default)), float).reshape(-1)
        if vals.size != n:
            raise ValueError(f"friction {key}: expected {n} values, found {vals.size}")
        p[o:o + n] = vals
        o += n
    lim = np.full(mu, np.nan)
    if limits is not None:
        lv = np.asarray(limits, float).reshape(-1)
        lim[:lv.size] = lv
    p[o:o + mu] = lim
    return p


def pack_plant(plant: Any) -> Array:
    """Return the packed array of a plant with a ``chain``.

    The packed array of a plant with a ``chain`` (its input map, friction and limits).
    """
    chain = plant.chain
    return pack(chain, input_map=plant.input_map_full(), friction=plant.friction,
                limits=plant.input_limits)


def plant_chain(plant: Any) -> ChainData | None:
    """Return the plant's `ChainData` when it is a rigid-body tree, else None.

    The plant's `ChainData` when it is a rigid-body tree, else None (symbolic plants).
    """
    chain = getattr(plant, "chain", None)
    return chain if isinstance(chain, ChainData) else None


# ----- direct evaluations (tests, benchmarks, and anyone who wants M, C q̇, g, q̈) -----------
def _module(chain: ChainData) -> Any:
    from ctrlcheck.simulate import codegen

    return codegen.rigid_module(chain.n)


def mass_matrix(chain: ChainData, q: Array, *, packed: Array | None = None) -> Array:
    """M(q) with the rotor inertias, by the compiled CRBA (Featherstone 2008, Table 6.2)."""
    mod = _module(chain)
    p = pack(chain) if packed is None else packed
    M = np.zeros((chain.n, chain.n))
    mod.rb_mass(np.asarray(q, float), p, np.zeros(mod.RB_WORK), M)
    return M


def inverse_dynamics(chain: ChainData, q: Array, qd: Array, qdd: Array, *,
                     gravity: bool = True, packed: Array | None = None) -> Array:
    """Compute τ = M(q) q̈ + C(q, q̇) q̇ + g(q) by the compiled RNEA.

    τ = M(q) q̈ + C(q, q̇) q̇ + g(q) by the compiled RNEA (Featherstone 2008, Table 5.1);
    ``gravity=False`` leaves g out.
    """
    mod = _module(chain)
    p = pack(chain) if packed is None else packed
    tau = np.zeros(chain.n)
    mod.rb_inverse(np.asarray(q, float), np.asarray(qd, float), np.asarray(qdd, float), p,
                   gravity, np.zeros(mod.RB_WORK), tau)
    return tau


def forward_dynamics(chain: ChainData, q: Array, qd: Array, tau: Array, *,
                     packed: Array | None = None) -> Array:
    """q̈ = M⁻¹(τ − C q̇ − g) by the compiled ABA (Featherstone 2008, Table 7.1)."""
    mod = _module(chain)
    p = pack(chain) if packed is None else packed
    qdd = np.zeros(chain.n)
    mod.rb_forward(np.asarray(q, float), np.asarray(qd, float), np.asarray(tau, float), p,
                   np.zeros(mod.RB_WORK), qdd)
    return qdd
