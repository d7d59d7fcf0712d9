"""Model constants (Pérez Méndez 2022, §2.6) of plants without a symbolic model (Pinocchio).

The branch and bound of `ctrlcheck.verify.bounds` encloses symbolic Hessians by
interval arithmetic; a chain plant evaluated by Pinocchio has no expressions to
enclose, so here every constant is **searched**: evaluated exactly at
reproducible random configurations inside the declared joint ranges (revolute
``limits.position``, else [−π, π]). M(q) does not depend on the coordinate of a
joint attached to the base (rotating or sliding the whole tree does not change
its kinetic energy), so that coordinate is fixed at 0 for the M constants.

The search value is a lower bound of a supremum (an upper bound of an infimum).
The other side comes from the closed-form bounds below where they apply, else it is
reported as unbounded (±inf) with the reason, so that everything built on these
constants is inconclusive rather than a false pass.

The lower side of λmin{M}: with drive-train (rotor) inertia, M(q) = M_rb(q) + diag(J)
with M_rb ⪰ 0 (kinetic energy of bodies with m ≥ 0 and inertia tensors ⪰ 0), so
λmin{M(q)} ≥ λmin{M_rb(q)} + min_i J_i ≥ min_i J_i for every q (Weyl's inequality);
when min_i J_i > 0 that is the guaranteed lower bound of ``lambda_min_M``. Without rotor
inertia, `ctrlcheck.verify.chain_lambda_min` encloses M(q) on boxes of configurations in
arb ball arithmetic and runs a branch and bound over q (the base joints' coordinates
fixed, a budget of `BB_BOXES` boxes); its bound is used when it is positive, otherwise
the constant stays unbounded and the reason says the bound reached and how wide the
boxes still are (for the 6- and 7-joint arms the boxes would have to shrink to about
0.01 rad in every searched coordinate, far beyond any budget).

Upper bounds of ``lambda_max_M`` (``k_M``, ``beta``), ``k_g`` (``k_g_elementwise``)
``k_prime`` and ``k_C1`` are certified from the geometry alone (`geometric_bounds`), crude but
valid for every q. With D(k, b) an upper bound of the distance from joint k's axis
point to body b's centre of mass (the norms of the fixed placements along the path,
plus the travel of prismatic joints: rotations preserve lengths):

- λmax{M} ≤ max_i J_i + Σ_b [λmax(I_c,b) · #revolute(path b) + m_b Σ_{k ∈ path b} w_kb],
  w_kb = D(k, b)² (revolute k) or 1 (prismatic), from λmax{Jᵀ diag(I_c, m) J} ≤
  λmax(I_c)‖J_ω‖_F² + m‖J_v‖_F²;
- |∂g_i/∂q_j| ≤ |g₀| Σ_{b ⪰ i, j} m_b e_ijb with e = D(deeper of i, j; b) when both are
  revolute (∂²p/∂q_i∂q_j = a_i × (a_j × (p − p_j))), 1 when the deeper one is prismatic
  and the other revolute, 0 otherwise; k_g ≤ ‖B‖₂ for that entrywise bound B
  (‖A‖₂ ≤ ‖B‖₂ when |A| ≤ B, Perron-Frobenius);
- |g_i| ≤ |g₀| Σ_{b ⪰ i} m_b D(i, b) (revolute i) or |g₀| Σ_{b ⪰ i} m_b (prismatic);
- k_C1 ≤ ‖c‖_F (Cauchy-Schwarz over the unit z, ‖A‖₂ ≤ ‖A‖_F), with
  |c_ijk| ≤ ½(T_kji + T_kij + T_ijk) and T_abi ≥ |∂M_ab/∂q_i| from M = Σ_β m_β J_vᵀJ_v
  + J_ωᵀ I_β J_ω: ‖∂J_v,a/∂q_i‖ ≤ D(a, β) if i ⪯ a, D(i, β) if a ≺ i (revolute
  a, i; 1 or 0 with prismatic ones), and |∂(a_aᵀ I a_b)/∂q_i| ≤ 4 λmax(I_c,β).

Memory is O(samples · n³) floats (a few MB for 7 joints).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ctrlcheck.model import Plant
from ctrlcheck.model.rigid import PinocchioDynamics
from ctrlcheck.verify._intervals import arb_description
from ctrlcheck.verify.bounds.results import ConstantBound
from ctrlcheck.verify.chain_lambda_min import lambda_min_lower_bound

#: Random configurations evaluated per constant.
SAMPLES = 400
#: Boxes of the arb branch and bound for λmin{M} of chains without rotor inertia.
BB_BOXES = 1000


def chain_domains(plant: Plant) -> list[tuple[float, float]]:
    """Per coordinate: its declared position range, else [−π, π] (revolute) / ±1 m.

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    list of tuple
        ``(lo, hi)`` per coordinate.
    """
    out = []
    for typ, lim in zip(plant.symbolic.joint_types, plant.symbolic.position_limits,
                        strict=True):
        if lim is not None:
            out.append((float(lim[0]), float(lim[1])))
        elif typ == "revolute":
            out.append((-math.pi, math.pi))
        else:
            out.append((-1.0, 1.0))
    return out


def _christoffel_tensor(dyn: PinocchioDynamics, q: np.ndarray) -> np.ndarray:
    """c[i, j, k] with (C(q, x) y)_k = Σ_ij c_ijk x_i y_j (Pérez Méndez 2022, eq. (2.17))."""
    D = dyn.dM(q)  # D[i, k, j] = ∂M_kj/∂q_i
    # c_ijk = ½(∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k)
    c: np.ndarray = 0.5 * (np.einsum("ikj->ijk", D) + np.einsum("jki->ijk", D)
                           - np.einsum("kij->ijk", D))
    return c


def rotor_lower_bound(plant: Plant) -> float:
    """min_i J_i, a certified lower bound of λmin{M(q)} (module docstring), or -inf if unusable.

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    float
        min_i J_i, or -inf.
    """
    ch = plant.chain
    if np.any(ch.masses < 0) or any(np.linalg.eigvalsh(0.5 * (I + I.T)).min() < 0
                                    for I in ch.inertias):
        return -math.inf  # M_rb ⪰ 0 is not guaranteed for non-physical bodies
    J = np.asarray(ch.rotor_inertia, dtype=float) + plant.actuator_inertia()
    lo = float(J.min(initial=math.inf))
    return lo if lo > 0 else -math.inf


def _distances(plant: Plant) -> tuple[np.ndarray, list[list[int]]] | None:
    """D[k, b] (see the module docstring) and the path (ancestors, root first) of each body."""
    ch = plant.chain
    n = ch.n
    doms = chain_domains(plant)
    travel = np.zeros(n)
    for j in range(n):
        if ch.kinds[j] == "prismatic":
            lim = plant.symbolic.position_limits[j]
            if lim is None:
                return None  # an unlimited prismatic joint: distances are unbounded
            travel[j] = max(abs(doms[j][0]), abs(doms[j][1]))
    paths = []
    for b in range(n):
        p, j = [], b
        while j >= 0:
            p.append(j)
            j = ch.parents[j]
        paths.append(p[::-1])
    D = np.zeros((n, n))
    for b in range(n):
        path = paths[b]
        com = float(np.linalg.norm(ch.coms[b]))
        for idx, k in enumerate(path):
            after = path[idx + 1:]
            d = com + sum(float(np.linalg.norm(ch.placements[j][:3, 3])) for j in after)
            d += sum(travel[j] for j in after)
            D[k, b] = d
    return D, paths


def dM_bound(plant: Plant) -> np.ndarray | None:
    """T[a, b, i] ≥ |∂M_ab/∂q_i| for every q (module docstring), or None when unbounded.

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    numpy.ndarray or None
        T (n × n × n), or None.
    """
    ch = plant.chain
    n = ch.n
    res = _distances(plant)
    if res is None or np.any(ch.masses < 0):
        return None
    D, paths = res
    rev = [k == "revolute" for k in ch.kinds]
    T = np.zeros((n, n, n))
    for beta in range(n):
        P = paths[beta]
        pos = {j: x for x, j in enumerate(P)}
        m = float(ch.masses[beta])
        lam = float(np.linalg.eigvalsh(0.5 * (ch.inertias[beta] + ch.inertias[beta].T)).max())
        jv = {a: (D[a, beta] if rev[a] else 1.0) for a in P}

        def djv(a: int, i: int, *, pos: dict[int, int] = pos, beta: int = beta) -> float:
            before = pos[a] < pos[i]  # a ≺ i
            if rev[a]:
                if rev[i]:
                    return float(D[i, beta] if before else D[a, beta])
                return 1.0 if before else 0.0
            return 1.0 if rev[i] and pos[i] < pos[a] else 0.0

        for a in P:
            for b in P:
                for i in P:
                    t = m * (djv(a, i) * jv[b] + jv[a] * djv(b, i))
                    if rev[a] and rev[b] and rev[i]:
                        t += 4.0 * lam
                    T[a, b, i] += t
    return T


def kc1_bound(plant: Plant) -> float:
    """Certified k_C1 ≤ ‖c‖_F with |c_ijk| ≤ ½(T_kji + T_kij + T_ijk) (module docstring).

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    float
        The bound (inf when the distances are unbounded).
    """
    T = dM_bound(plant)
    if T is None:
        return math.inf
    # c_ijk = ½(∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k); T[a, b, i] bounds |∂M_ab/∂q_i|
    c = 0.5 * (np.einsum("kji->ijk", T) + np.einsum("kij->ijk", T) + T)
    return float(np.linalg.norm(c)) * (1 + 1e-9)


def geometric_bounds(plant: Plant) -> dict[str, float]:
    """Certified upper bounds of λmax{M}, β, k_g, n·max|∂g_i/∂q_j| and k' (module docstring).

    Parameters
    ----------
    plant
        The plant.

    Returns
    -------
    dict
        Upper bound per constant (inf where none).
    """
    ch = plant.chain
    n = ch.n
    inf = {k: math.inf for k in ("lambda_max_M", "k_M", "beta", "k_g", "k_g_elementwise",
                                 "k_prime", "k_C1")}
    if np.any(ch.masses < 0):
        return inf
    res = _distances(plant)
    if res is None:
        return inf
    D, paths = res
    rev = [k == "revolute" for k in ch.kinds]
    J = np.asarray(ch.rotor_inertia, dtype=float) + plant.actuator_inertia()
    lam = float(J.max(initial=0.0))
    for b in range(n):
        Ic = 0.5 * (ch.inertias[b] + ch.inertias[b].T)
        lam += float(np.linalg.eigvalsh(Ic).max()) * sum(rev[k] for k in paths[b])
        lam += float(ch.masses[b]) * sum(D[k, b] ** 2 if rev[k] else 1.0 for k in paths[b])
    g0 = float(np.linalg.norm(ch.gravity))
    B = np.zeros((n, n))
    gv = np.zeros(n)
    for b in range(n):
        m = float(ch.masses[b])
        path = paths[b]
        for ii, i in enumerate(path):
            gv[i] += m * (D[i, b] if rev[i] else 1.0)
            for j in path[ii:]:  # j is i or deeper
                if rev[i] and rev[j]:
                    e = D[j, b]
                elif rev[i] and not rev[j]:
                    e = 1.0
                else:
                    e = 0.0  # a prismatic ancestor translates a_j and p − p_j rigidly
                B[i, j] += m * e
                if j != i:
                    B[j, i] += m * e
    B *= g0
    gv *= g0
    lam = lam * (1 + 1e-9)
    return {"lambda_max_M": lam, "k_M": lam, "beta": n * lam,
            "k_g": float(np.linalg.norm(B, 2)) * (1 + 1e-9),
            "k_g_elementwise": n * float(B.max(initial=0.0)) * (1 + 1e-9),
            "k_prime": float(np.linalg.norm(gv)) * (1 + 1e-9), "k_C1": kc1_bound(plant)}


def searched_constants(plant: Plant, names: Sequence[str], constants: dict[str, str],
                       *, seed: int = 0, gap: float = 1e-3) -> dict[str, Any]:
    """Search values of the constants ``names`` (see the module docstring).

    Parameters
    ----------
    plant
        A chain plant (``plant.chain`` set).
    names
        The constants wanted (keys of ``constants``).
    constants
        Each constant's equation text (`ctrlcheck.verify.bounds.CONSTANTS`).
    seed
        Seed of the random configurations.
    gap
        Relative gap below which a constant counts as converged.

    Returns
    -------
    dict
        ``{name: ConstantBound}`` for the names this module can search.
    """
    doms = chain_domains(plant)
    n = plant.n
    lo = np.array([d[0] for d in doms])
    hi = np.array([d[1] for d in doms])
    rng = np.random.default_rng(seed)
    Q = lo + (hi - lo) * rng.uniform(size=(SAMPLES, n))
    roots = [i for i, p in enumerate(plant.chain.parents) if p < 0]
    QM = Q.copy()
    QM[:, roots] = np.clip(0.0, lo[roots], hi[roots])
    reason = ("no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no "
              "symbolic model for the interval branch and bound; the value is the extreme "
              f"found over {SAMPLES} random configurations in the joint ranges (seed {seed})")
    cache: dict[str, Any] = {}
    out: dict[str, Any] = {}
    upper = geometric_bounds(plant)
    for name in names:
        found = _search_value(plant, name, Q, QM, rng, cache)
        if found is None:
            continue
        v, at_q = found
        where = {c: float(x) for c, x in zip(plant.coordinates, at_q, strict=True)}
        if name == "lambda_min_M":
            out[name] = _lambda_min_bound(plant, v, where, constants[name], reason, gap)
            continue
        ub = upper.get(name, math.inf)
        if math.isfinite(ub) and ub >= v:
            rel = (ub - v) / max(abs(ub), abs(v), 1e-300)
            out[name] = ConstantBound(name, v, ub, "sup", constants[name] + "; upper "
                                      "bound: geometric (chain_bounds)", rel, rel <= gap,
                                      SAMPLES, where, None)
            continue
        out[name] = ConstantBound(name, v, math.inf, "sup", constants[name], math.inf,
                                  False, SAMPLES, where, reason)
    return out


def _search_value(plant: Plant, name: str, Q: np.ndarray, QM: np.ndarray,
                  rng: np.random.Generator, cache: dict[str, Any]
                  ) -> tuple[float, np.ndarray] | None:
    """Return the extreme of constant ``name`` over the sample configurations, and where."""
    n = plant.n

    def best(values: np.ndarray, pts: np.ndarray, *, minimize: bool = False
             ) -> tuple[float, np.ndarray]:
        i = int(np.argmin(values) if minimize else np.argmax(values))
        return float(values[i]), pts[i]

    if name in ("lambda_min_M", "lambda_max_M", "k_M", "beta"):
        if "eig" not in cache:
            Ms = np.array([plant.M(q, with_actuators=True) for q in QM])
            cache["eig"] = np.linalg.eigvalsh(Ms)
            cache["Ms"] = Ms
        eig = cache["eig"]
        if name == "lambda_min_M":
            return best(eig[:, 0], QM, minimize=True)
        if name == "beta":
            return best(n * np.abs(cache["Ms"]).max(axis=(1, 2)), QM)
        return best(eig[:, -1], QM)
    if name in ("k_g", "k_g_elementwise"):
        J = np.array([plant.g_full_jacobian(q) for q in Q])
        vals = (np.linalg.norm(J, ord=2, axis=(1, 2)) if name == "k_g"
                else n * np.abs(J).max(axis=(1, 2)))
        return best(vals, Q)
    if name == "k_prime":
        return best(np.array([np.linalg.norm(plant.g(q)) for q in Q]), Q)
    if name == "k_C1":
        vals = []
        dyn = PinocchioDynamics(plant.chain)
        for q in QM[: max(20, SAMPLES // 10)]:
            c = _christoffel_tensor(dyn, q)
            z = rng.normal(size=(16, n))
            z /= np.linalg.norm(z, axis=1, keepdims=True)
            A = np.einsum("ijk,sk->sij", c, z)
            vals.append(float(np.linalg.norm(A, ord=2, axis=(1, 2)).max()))
        return best(np.array(vals), QM[: len(vals)])
    return None


def _lambda_min_bound(plant: Plant, v: float, where: dict[str, float], equation: str,
                      reason: str, gap: float) -> Any:
    """λmin{M}: searched value ``v``; lower bound from the rotor inertia or the arb search.

    The rotor bound (Weyl, module docstring) is used when it exists; otherwise the arb
    branch and bound of `ctrlcheck.verify.chain_lambda_min` runs on a budget of boxes and
    its bound is used when positive; when it is not, the result stays unbounded and says
    how far the refinement got.
    """
    cert = rotor_lower_bound(plant)
    if math.isfinite(cert) and cert <= v:
        cert = cert * (1 - 1e-9)  # rounding
        rel = (v - cert) / max(abs(v), abs(cert))
        return ConstantBound("lambda_min_M", cert, v, "inf", equation + "; lower "
                             "bound: min rotor inertia (Weyl)", rel, rel <= gap,
                             SAMPLES, where, None)
    bb = lambda_min_lower_bound(plant, chain_domains(plant), gap=gap, max_boxes=BB_BOXES)
    up = min(v, bb.upper)
    if bb.lower > 0:
        rel = (up - bb.lower) / max(abs(up), abs(bb.lower))
        at = where if v <= bb.upper else dict(zip(plant.coordinates, bb.at.tolist(),
                                                   strict=True))
        return ConstantBound("lambda_min_M", bb.lower, up, "inf", equation + "; lower "
                             f"bound: arb branch and bound over q ({bb.boxes} boxes, widest "
                             f"half-width left {bb.width:.3g})", rel, bb.converged,
                             SAMPLES + bb.boxes, at, None,
                             arb_description())
    why = (f"{reason}; the arb branch and bound over q (chain_lambda_min) reached only "
           f"{bb.lower:.6g} after {bb.boxes} boxes (widest box half-width left "
           f"{bb.width:.3g}), not a positive bound")
    return ConstantBound("lambda_min_M", -math.inf, v, "inf", equation, math.inf,
                         False, SAMPLES, where, why)
