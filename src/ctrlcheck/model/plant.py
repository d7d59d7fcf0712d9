"""Numeric plant: the symbolic model compiled once with `lambdify` (numpy).

For a constrained ``lagrangian`` spec the model is reduced to the independent
coordinates q as in Alvarado, Campa & Ollervides, eqs. (6)-(7):

    ρ̇ = R(ρ) q̇,   R = [I; −D_d⁻¹ D_i]  (implicit function theorem, D = ∂γ/∂ρ)
    M̄ = Rᵀ M R,   C̄ = Rᵀ M Ṙ + Rᵀ C R,   ḡ = Rᵀ g,   τ_q = Rᵀ τ_ρ

with Ṙ from differentiating D R = 0: D Ṙ = −Ḋ R (top block of Ṙ is zero),
and Ḋ = Σ_k ∂D/∂ρ_k ρ̇_k from the compiled symbolic Hessian of γ, so nothing
is differenced numerically. The dependent coordinates are solved from γ = 0 by
Newton's method from ``home``; a configuration where ∂γ/∂ρ_dependent is
singular raises `ModelError` (never a NaN).

Alvarado, Campa & Ollervides prints R(ρ) in eq. (6) (see
tests/regression/test_alvarado_campa_ollervides_fivebar.py
for which printed entries agree with the derived one).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError
from ctrlcheck.model.derive import SymbolicLinear, SymbolicModel, christoffel
from ctrlcheck.spec.expr import as_expr

Array = NDArray[np.float64]
_NEWTON_TOL = 1e-12
_SINGULAR_COND = 1e10


def lambdify_numpy(args: Sequence[Any], expr: Any) -> Callable[..., Any]:
    """Compile a sympy expression to a numpy function of ``args`` (common subexpressions shared).

    Parameters
    ----------
    args
        The argument structure (symbols or lists of symbols), as `sympy.lambdify` takes it.
    expr
        A sympy expression, matrix or (nested) list of them.

    Returns
    -------
    Callable
        The numpy function.
    """
    return sp.lambdify(args, expr, modules="numpy", cse=True)  # type: ignore[no-any-return]


@dataclass(frozen=True)
class CompiledModel:
    """The numpy functions of a model, each of ``(ρ[, ρ̇], p)`` (see `compile_model`).

    ``dD`` returns the list over k of ∂D/∂ρ_k; ``consts`` maps p to (gains, inertias,
    limits, viscous, coulomb, static); ``Mdot`` is Σ_k ∂M/∂ρ_k ρ̇_k, exact; ``gradU``
    is ∂U/∂ρ compiled from the potential; ``C_christoffel`` is the Christoffel C of M.
    """

    M: Callable[..., Any]
    C: Callable[..., Any]
    g: Callable[..., Any]
    dg: Callable[..., Any]
    U: Callable[..., Any] | None
    gamma: Callable[..., Any] | None
    D: Callable[..., Any] | None
    dD: Callable[..., Any] | None  # returns list over k of ∂D/∂ρ_k
    consts: Callable[..., Any]  # p -> (gains, inertias, limits, viscous, coulomb, static)
    home: Callable[..., Any]
    h: Callable[..., Any] | None
    dh: Callable[..., Any] | None
    Mdot: Callable[..., Any]  # (ρ, ρ̇) -> Σ_k ∂M/∂ρ_k ρ̇_k, exact
    gradU: Callable[..., Any] | None  # ∂U/∂ρ compiled from the potential
    C_christoffel: Callable[..., Any]  # Christoffel C of M (differs from C only for matrices)


def compile_model(sym: SymbolicModel) -> CompiledModel:
    """Lambdify every piece of a `SymbolicModel` once."""
    rho = sp.Matrix(sym.q)
    P = list(sym.params)
    q, qd = list(sym.q), list(sym.qd)
    gamma = sp.Matrix(sym.constraints) if sym.constraints else None
    D = gamma.jacobian(rho) if gamma is not None else None
    dD = [D.diff(s) for s in sym.q] if D is not None else None
    nan = sp.nan
    consts = [
        [a.gain for a in sym.actuators],
        [a.inertia for a in sym.actuators],
        [a.limit if a.limit is not None else nan for a in sym.actuators],
        list(sym.viscous),
        list(sym.coulomb),
        [s if s is not None else nan for s in sym.static],
    ]
    outs = list(sym.outputs.values())
    h = sp.Matrix(outs) if outs else None
    return CompiledModel(
        M=lambdify_numpy([q, P], sym.M),
        C=lambdify_numpy([q, qd, P], sym.C),
        g=lambdify_numpy([q, P], sym.g),
        dg=lambdify_numpy([q, P], sym.g.jacobian(rho)),
        U=lambdify_numpy([q, P], sym.potential) if sym.potential is not None else None,
        gamma=lambdify_numpy([q, P], gamma) if gamma is not None else None,
        D=lambdify_numpy([q, P], D) if D is not None else None,
        dD=lambdify_numpy([q, P], dD) if dD is not None else None,
        consts=lambdify_numpy([P], consts),
        home=lambdify_numpy([P], list(sym.home)),
        h=lambdify_numpy([q, P], h) if h is not None else None,
        dh=lambdify_numpy([q, P], h.jacobian(rho)) if h is not None else None,
        Mdot=lambdify_numpy([q, qd, P], sum((sym.M.diff(s) * v for s, v in zip(q, qd, strict=True)),
                                      sp.zeros(len(q), len(q)))),
        gradU=(lambdify_numpy([q, P], sp.Matrix([sp.diff(sym.potential, s) for s in q]))
               if sym.potential is not None else None),
        C_christoffel=(lambdify_numpy([q, qd, P], christoffel(sym.M, sym.q, sym.qd))
                       if not sym.C_is_christoffel else lambdify_numpy([q, qd, P], sym.C)),
    )


def _arr(x: Any, shape: tuple[int, ...]) -> Array:
    """Lambdify output as a float array of ``shape`` (a constant entry comes back as a scalar)."""
    a = np.asarray(x, dtype=float)
    if a.shape != shape:
        a = np.broadcast_to(a, shape) if a.size == 1 else a.reshape(shape)
    return np.array(a, dtype=float)


@dataclass(frozen=True)
class Plant:
    """A mechanical plant with numeric M(q), C(q, q̇), g(q) in its independent coordinates.

    Attributes
    ----------
    name
        The spec's name.
    kind
        ``serial_dh``, ``lagrangian`` or ``matrices``.
    coordinates
        Independent coordinates, the order of q.
    all_coordinates
        Every coordinate ρ in spec order (equal to ``coordinates`` when unconstrained).
    inputs
        Input names, the order of u.
    params
        Nominal value of every parameter.
    symbolic
        The `SymbolicModel` (in all coordinates, before reduction). For plants
        evaluated by the numeric rigid-body backend (`ctrlcheck.model.rigid`) its
        ``M``, ``C`` and ``g`` are None: only the coordinates, inputs, friction and
        limits are there.
    chain
        The rigid-body tree (`ChainData`) of ``urdf`` and Pinocchio-backed
        ``serial_dh`` plants, else None.
    chain_extras
        Friction and limits per joint of a chain plant (`ChainExtras`), else None.
    """

    name: str
    kind: str
    coordinates: tuple[str, ...]
    all_coordinates: tuple[str, ...]
    inputs: tuple[str, ...]
    params: dict[str, float]
    symbolic: SymbolicModel
    _fn: CompiledModel = field(repr=False)
    _p: Array = field(repr=False)
    _indep_idx: tuple[int, ...] = field(repr=False)
    _dep_idx: tuple[int, ...] = field(repr=False)
    chain: Any = None  # ChainData | None (typed loosely: chain.py stays import-free)
    chain_extras: Any = None
    _rebuild: Callable[[Mapping[str, float]], Plant] | None = field(default=None, repr=False)

    # ----- construction -------------------------------------------------------------------
    @classmethod
    def from_symbolic(cls, name: str, sym: SymbolicModel, params: Mapping[str, float],
                      compiled: CompiledModel | None = None) -> Plant:
        """Compile a `SymbolicModel` (or reuse ``compiled``) at the given parameter values."""
        fn = compiled or compile_model(sym)
        p = np.array([params[str(s)] for s in sym.params], dtype=float)
        idx = {c: i for i, c in enumerate(sym.coordinates)}
        indep = tuple(idx[c] for c in sym.independent)
        dep = tuple(i for i in range(len(sym.coordinates)) if i not in indep)
        return cls(name, sym.kind, sym.independent, sym.coordinates,
                   tuple(a.name for a in sym.actuators), dict(params), sym, fn, p, indep, dep)

    def with_params(self, **values: float) -> Plant:
        """Return the plant at other values of its base parameters (compiled code is shared)."""
        unknown = set(values) - {str(s) for s in self.symbolic.params}
        if unknown:
            raise ModelError(f"{self.name}: not a base parameter: {sorted(unknown)}")
        params = dict(self.params)
        params.update(values)
        if self._rebuild is not None:  # a chain plant: rebuild the chain at the new values
            return self._rebuild(params)
        p = np.array([params[str(s)] for s in self.symbolic.params], dtype=float)
        return replace(self, params=params, _p=p)

    # ----- sizes and constants ------------------------------------------------------------
    @property
    def n(self) -> int:
        """Number of independent coordinates."""
        return len(self.coordinates)

    @property
    def m(self) -> int:
        """Number of inputs."""
        return len(self.inputs)

    @property
    def constrained(self) -> bool:
        """True when the model is reduced through holonomic constraints."""
        return bool(self._dep_idx)

    @property
    def independent_indices(self) -> tuple[int, ...]:
        """Positions of the independent coordinates q in the full coordinates ρ."""
        return self._indep_idx

    @property
    def compiled(self) -> CompiledModel:
        """The compiled numpy functions of the model, of the full coordinates ρ."""
        return self._fn

    @property
    def parameter_vector(self) -> Array:
        """Values of the base parameters in `symbolic.params` order."""
        return self._p.copy()

    def _consts(self) -> list[Array]:
        return [np.asarray(c, dtype=float).reshape(-1) for c in self._fn.consts(self._p)]

    @property
    def input_limits(self) -> Array:
        """Effort (or voltage) limit per input; NaN where none is declared."""
        return self._consts()[2]

    @property
    def friction(self) -> dict[str, Array]:
        """Viscous, Coulomb and static friction per coordinate (all coordinates)."""
        c = self._consts()
        return {"viscous": c[3], "coulomb": c[4], "static": c[5]}

    # ----- configuration ----------------------------------------------------------------
    def home(self) -> Array:
        """Return the spec's ``home`` configuration of all coordinates (zeros if none)."""
        return np.asarray(self._fn.home(self._p), dtype=float).reshape(-1)

    def solve_configuration(self, q: Sequence[float] | Array,
                            guess: Sequence[float] | Array | None = None) -> Array:
        """All coordinates ρ for independent coordinates q (Newton on γ(ρ) = 0 from home)."""
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (self.n,):
            raise ModelError(f"{self.name}: expected {self.n} coordinates "
                             f"{list(self.coordinates)}, got {q.size}")
        if not self.constrained:
            return q.copy()
        rho0 = np.asarray(guess, dtype=float).copy() if guess is not None else self.home()
        start = rho0[list(self._indep_idx)].copy()
        try:
            return self._newton(q, rho0)
        except ModelError as first:
            # continuation from the guess's independent coordinates to q
            rho = rho0
            for s in np.linspace(0.0, 1.0, 21)[1:]:
                try:
                    rho = self._newton(start + s * (q - start), rho)
                except ModelError:
                    raise first from None
            return rho

    def _newton(self, q: Array, rho0: Array) -> Array:
        assert self._fn.gamma is not None and self._fn.D is not None
        rho = rho0.copy()
        ind, dep = list(self._indep_idx), list(self._dep_idx)
        rho[ind] = q
        for _ in range(60):
            res = np.asarray(self._fn.gamma(rho, self._p), dtype=float).reshape(-1)
            Dd = np.asarray(self._fn.D(rho, self._p), dtype=float)[:, dep]
            if np.linalg.norm(res, np.inf) < _NEWTON_TOL:
                self._check_regular(Dd, rho)
                return rho
            self._check_regular(Dd, rho)
            step = np.linalg.solve(Dd, -res)
            rho[dep] += step
        res = np.asarray(self._fn.gamma(rho, self._p), dtype=float).reshape(-1)
        if np.linalg.norm(res, np.inf) < 1e-9:
            return rho
        raise ModelError(f"{self.name}: the constraints have no solution near home for "
                         f"{dict(zip(self.coordinates, q.round(6), strict=True))} "
                         f"(residual {np.linalg.norm(res, np.inf):.3g} after 60 Newton steps)")

    def _check_regular(self, Dd: Array, rho: Array) -> None:
        cond = np.linalg.cond(Dd)
        if not np.isfinite(cond) or cond > _SINGULAR_COND:
            where = dict(zip(self.all_coordinates, np.round(rho, 6), strict=True))
            raise ModelError(
                f"{self.name}: singular configuration: ∂γ/∂ρ_dependent has condition number "
                f"{cond:.3g} at {where}; the mechanism is at a singularity (e.g. links aligned) "
                "and the dependent coordinates are not determined there")

    def constraint_jacobian(self, rho: Sequence[float] | Array) -> Array:
        """D(ρ) = ∂γ/∂ρ (k × N), Alvarado, Campa & Ollervides, eq. (5)."""
        if self._fn.D is None:
            return np.zeros((0, len(self.all_coordinates)))
        return np.asarray(self._fn.D(np.asarray(rho, float), self._p), dtype=float)

    def velocity_map(self, rho: Sequence[float] | Array) -> Array:
        """R(ρ) with ρ̇ = R q̇ (N × n), Alvarado, Campa & Ollervides, eq. (6)."""
        rho = np.asarray(rho, dtype=float)
        N = len(self.all_coordinates)
        R = np.zeros((N, self.n))
        R[list(self._indep_idx), :] = np.eye(self.n)
        if self.constrained:
            D = self.constraint_jacobian(rho)
            dep, ind = list(self._dep_idx), list(self._indep_idx)
            self._check_regular(D[:, dep], rho)
            R[dep, :] = -np.linalg.solve(D[:, dep], D[:, ind])
        return R

    def velocity_map_rate(self, rho: Array, rhod: Array, R: Array) -> Array:
        """Ṙ from D Ṙ = −Ḋ R with Ḋ = Σ_k ∂D/∂ρ_k ρ̇_k (exact, no differencing)."""
        N = len(self.all_coordinates)
        Rd = np.zeros((N, self.n))
        if not self.constrained:
            return Rd
        assert self._fn.dD is not None
        dD = np.asarray(self._fn.dD(rho, self._p), dtype=float)  # (N, k, N)
        Ddot = np.tensordot(rhod, dD, axes=(0, 0))
        D = self.constraint_jacobian(rho)
        dep = list(self._dep_idx)
        Rd[dep, :] = -np.linalg.solve(D[:, dep], Ddot @ R)
        return Rd

    def _state(self, q: Any) -> tuple[Array, Array]:
        rho = self.solve_configuration(q)
        return rho, self.velocity_map(rho)

    # ----- full (unreduced) model -------------------------------------------------------
    def M_full(self, rho: Sequence[float] | Array, *, with_actuators: bool = False) -> Array:
        """Inertia matrix in all coordinates ρ (before reduction)."""
        N = len(self.all_coordinates)
        M = _arr(self._fn.M(np.asarray(rho, float), self._p), (N, N))
        if with_actuators:
            M = M + np.diag(self.actuator_inertia())
        return M

    def C_full(self, rho: Any, rhod: Any) -> Array:
        """Coriolis matrix in all coordinates."""
        N = len(self.all_coordinates)
        return _arr(self._fn.C(np.asarray(rho, float), np.asarray(rhod, float), self._p), (N, N))

    def g_full(self, rho: Any) -> Array:
        """Gravity vector in all coordinates."""
        N = len(self.all_coordinates)
        return _arr(self._fn.g(np.asarray(rho, float), self._p), (N, 1)).reshape(-1)

    def g_full_jacobian(self, rho: Any) -> Array:
        """∂g/∂ρ in all coordinates (exact)."""
        N = len(self.all_coordinates)
        return _arr(self._fn.dg(np.asarray(rho, float), self._p), (N, N))

    def actuator_inertia(self) -> Array:
        """Reflected actuator inertia r² Jm per coordinate (added to M's diagonal).

        Returns
        -------
        numpy.ndarray
            One value per coordinate (0 where no actuator declares an inertia).
        """
        N = len(self.all_coordinates)
        J = np.zeros(N)
        inertia = self._consts()[1]
        for a, val in zip(self.symbolic.actuators, inertia, strict=True):
            J[self.all_coordinates.index(a.coordinate)] += val
        return J

    def input_map_full(self) -> Array:
        """E (N × m): generalized force on ρ per unit input (motor gain r Ka / Ra included)."""
        N = len(self.all_coordinates)
        E = np.zeros((N, self.m))
        for j, (a, gain) in enumerate(zip(self.symbolic.actuators, self._consts()[0],
                                           strict=True)):
            E[self.all_coordinates.index(a.coordinate), j] = gain
        return E

    # ----- reduced model in q -----------------------------------------------------------
    def M(self, q: Any, *, with_actuators: bool = False) -> Array:
        """Inertia matrix M̄(q) = Rᵀ M R (Alvarado, Campa & Ollervides, eq. (7)).

        With ``with_actuators``, + r²Jm (eq. (10)).
        """
        rho, R = self._state(q)
        return R.T @ self.M_full(rho, with_actuators=with_actuators) @ R

    def C(self, q: Any, qd: Any) -> Array:
        """Coriolis matrix C̄ = Rᵀ M Ṙ + Rᵀ C(ρ, ρ̇) R (Alvarado, Campa & Ollervides, eq. (7)).

        Christoffel form.
        """
        qd = np.asarray(qd, dtype=float).reshape(-1)
        rho, R = self._state(q)
        rhod = R @ qd
        Rd = self.velocity_map_rate(rho, rhod, R)
        return R.T @ self.M_full(rho) @ Rd + R.T @ self.C_full(rho, rhod) @ R

    def g(self, q: Any) -> Array:
        """Gravity vector ḡ = Rᵀ g(ρ)."""
        rho, R = self._state(q)
        return R.T @ self.g_full(rho)

    def potential(self, q: Any) -> float:
        """Potential energy U(q), or NaN when the spec gives none."""
        if self._fn.U is None:
            return float("nan")
        return float(self._fn.U(self.solve_configuration(q), self._p))

    def input_matrix(self, q: Any) -> Array:
        """Rᵀ E (n × m): generalized force in q per unit input."""
        _, R = self._state(q)
        return R.T @ self.input_map_full()

    def viscous_matrix(self, q: Any) -> Array:
        """Rᵀ diag(b) R: viscous friction in q (Pérez Méndez 2022, eq. (2.127), term B q̇)."""
        _, R = self._state(q)
        return R.T @ np.diag(self.friction["viscous"]) @ R

    def forward_dynamics(self, q: Any, qd: Any, u: Any) -> Array:
        """q̈ from (M̄ + J) q̈ = Rᵀ E u − C̄ q̇ − ḡ − Rᵀ(B ρ̇ + Fc sign ρ̇)."""
        qd = np.asarray(qd, dtype=float).reshape(-1)
        u = np.asarray(u, dtype=float).reshape(-1)
        rho, R = self._state(q)
        rhod = R @ qd
        Rd = self.velocity_map_rate(rho, rhod, R)
        Mf = self.M_full(rho, with_actuators=True)
        fr = self.friction
        rhs = R.T @ (self.input_map_full() @ u - self.g_full(rho)
                     - fr["viscous"] * rhod - fr["coulomb"] * np.sign(rhod)) \
            - (R.T @ Mf @ Rd + R.T @ self.C_full(rho, rhod) @ R) @ qd
        return np.linalg.solve(R.T @ Mf @ R, rhs)

    def M_dot(self, q: Any, qd: Any) -> Array:
        """Exact dM̄/dt along q̇: Ṙᵀ M R + Rᵀ Ṁ R + Rᵀ M Ṙ, with Ṁ = Σ ∂M/∂ρ_k ρ̇_k."""
        qd = np.asarray(qd, dtype=float).reshape(-1)
        rho, R = self._state(q)
        rhod = R @ qd
        Rd = self.velocity_map_rate(rho, rhod, R)
        N = len(self.all_coordinates)
        Mf = self.M_full(rho)
        Md = _arr(self._fn.Mdot(rho, rhod, self._p), (N, N))
        return Rd.T @ Mf @ R + R.T @ Md @ R + R.T @ Mf @ Rd

    def gravity_from_potential(self, q: Any) -> Array | None:
        """Rᵀ ∂U/∂ρ from the potential, or None when no potential is known."""
        if self._fn.gradU is None:
            return None
        rho, R = self._state(q)
        N = len(self.all_coordinates)
        return R.T @ _arr(self._fn.gradU(rho, self._p), (N, 1)).reshape(-1)

    def C_christoffel(self, q: Any, qd: Any) -> Array:
        """Christoffel-form C computed from M (equals `C` except for printed ``matrices``)."""
        if self.constrained or self.symbolic.C_is_christoffel:
            return self.C(q, qd)
        N = len(self.all_coordinates)
        return _arr(self._fn.C_christoffel(np.asarray(q, float), np.asarray(qd, float), self._p),
                    (N, N))

    def sample_configurations(self, count: int, *, seed: int = 0,
                              spread: float = 0.6) -> Array:
        """Random configurations q over the configuration space (reproducible).

        Revolute coordinates are periodic: uniform on [−π, π]. Prismatic ones use
        their declared position range (else ±1 m around 0). Constrained plants are
        sampled within ``spread`` rad of home, where the mechanism assembles.
        """
        rng = np.random.default_rng(seed)
        if self.constrained:
            h = self.home()[list(self._indep_idx)]
            return h + rng.uniform(-spread, spread, size=(count, self.n))
        out = rng.uniform(-np.pi, np.pi, size=(count, self.n))
        subs = dict(zip(self.symbolic.params, self._p, strict=True))
        for i, (typ, lim) in enumerate(zip(self.symbolic.joint_types,
                                           self.symbolic.position_limits, strict=True)):
            if lim is not None:
                lo, hi = (float(as_expr(b).subs(subs)) for b in lim)
                out[:, i] = rng.uniform(lo, hi, size=count)
            elif typ == "prismatic":
                out[:, i] = rng.uniform(-1.0, 1.0, size=count)
        return out

    def outputs(self, q: Any) -> Array:
        """Values of the spec's ``outputs:`` expressions at q."""
        if self._fn.h is None:
            return np.zeros(0)
        rho = self.solve_configuration(q)
        return np.asarray(self._fn.h(rho, self._p), dtype=float).reshape(-1)

    def output_jacobian(self, q: Any) -> Array:
        """∂h/∂q = ∂h/∂ρ R (exact)."""
        if self._fn.dh is None:
            return np.zeros((0, self.n))
        rho, R = self._state(q)
        k = len(self.symbolic.outputs)
        return _arr(self._fn.dh(rho, self._p), (k, len(self.all_coordinates))) @ R

    def generalized_force_jacobian(self, q: Any, u: Any) -> Array:
        """∂/∂q of Rᵀ(ρ(q)) (E u − g(ρ(q))), exact (used for linearization).

        ∂R/∂ρ_k has a zero top block and dependent rows −D_d⁻¹ (∂D/∂ρ_k) R,
        from differentiating D(ρ) R(ρ) = 0 in ρ_k.
        """
        rho, R = self._state(q)
        w = self.input_map_full() @ np.asarray(u, float).reshape(-1) - self.g_full(rho)
        J = R.T @ (-self.g_full_jacobian(rho)) @ R
        if self.constrained:
            assert self._fn.dD is not None
            dD = np.asarray(self._fn.dD(rho, self._p), dtype=float)
            D = self.constraint_jacobian(rho)
            dep = list(self._dep_idx)
            N = len(self.all_coordinates)
            dRT_w = np.zeros((self.n, N))  # column k: (∂R/∂ρ_k)ᵀ w
            for k in range(N):
                dR = np.zeros((N, self.n))
                dR[dep, :] = -np.linalg.solve(D[:, dep], dD[k] @ R)
                dRT_w[:, k] = dR.T @ w
            J = J + dRT_w @ R
        return J


@dataclass(frozen=True)
class LinearModel:
    """A ``linear`` spec evaluated at its nominal parameters."""

    name: str
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    params: dict[str, float]
    symbolic: SymbolicLinear
    A: Array
    B: Array
    C: Array
    D: Array

    kind: str = "linear"

    @classmethod
    def from_symbolic(cls, name: str, sym: SymbolicLinear, params: Mapping[str, float]
                      ) -> LinearModel:
        """Evaluate the matrices at ``params``."""
        subs = {s: params[str(s)] for s in sym.params}

        def num(Mx: sp.Matrix | None, shape: tuple[int, int]) -> Array:
            if Mx is None:
                return np.zeros(shape)
            return np.array(Mx.subs(subs).evalf(), dtype=float).reshape(shape)

        n, m = len(sym.states), len(sym.inputs)
        p = sym.C.rows if sym.C is not None else 0
        return cls(name, sym.states, sym.inputs, sym.outputs, dict(params), sym,
                   num(sym.A, (n, n)), num(sym.B, (n, m)), num(sym.C, (p, n)),
                   num(sym.D, (p, m)) if sym.D is not None else np.zeros((p, m)))

    def with_params(self, **values: float) -> LinearModel:
        """Return the same model at other parameter values."""
        params = dict(self.params)
        params.update(values)
        return LinearModel.from_symbolic(self.name, self.symbolic, params)
