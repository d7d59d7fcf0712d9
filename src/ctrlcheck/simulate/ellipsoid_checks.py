"""Check ``lyapunov.<c>.saturated_simulation``: the certified ellipsoid against the nonlinear loop.

``lyapunov.<c>.saturated`` (`ctrlcheck.verify.lyapunov`) certifies an invariant
ellipsoid {xᵀPx ≤ 1} of the *linearized* loop with saturated input. This stage
reads that certificate from the run's context
(`ctrlcheck.verify.lyapunov.saturated_certificate`, computed once) and simulates
the *nonlinear* saturated loop from points on the ellipsoid's boundary: pass when
all runs converge, fail when one diverges (a direct test), inconclusive otherwise.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import PkgError, SpecError
from ctrlcheck.simulate.boundary_search import (
    SIM_SUBSTEPS,
    V_CONVERGED,
    V_DIVERGE,
    BoundaryBatch,
    extend_undecided,
    sample_and_search,
    sampling_details,
    whitening,
)
from ctrlcheck.verify.lyapunov import (
    ClosedLoop,
    SaturatedCertificate,
    has_closed_loop,
    lyapunov_controllers,
    saturated_certificate,
    with_details,
)
from ctrlcheck.verify.registry import CheckContext, register
from ctrlcheck.verify.result import CheckResult
from ctrlcheck.verify.sdp_cache import memoize_value

Array = NDArray[np.float64]

#: Longest default horizon [s] of the PD/PID boundary simulations (10/σ* otherwise).
PID_MAX_HORIZON = 120.0
EQ_SIMULATION = ("simulations of the nonlinear saturated closed loop from the boundary of the "
                 "ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / "
                 "ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start "
                 "(direct test: a diverging run fails)")


def _verdict(check_id: str, outcomes: list[str], details: dict[str, Any]) -> CheckResult:
    """FAIL when a run diverged, PASS when all converged, else INCONCLUSIVE."""
    diverged = outcomes.count("diverged")
    if diverged or all(o == "converged" for o in outcomes):
        # measured = number of diverging runs; the bound 0.5 means "none"
        return CheckResult.from_bound(check_id, measured=float(diverged), bound=0.5, sense="<=",
                                      equation=EQ_SIMULATION, details=details)
    return CheckResult.inconclusive(check_id, reason="no run diverged, but not every run "
                                    "converged within the horizon", equation=EQ_SIMULATION,
                                    measured=float(diverged), bound=0.5, details=details)


def pid_boundary_points(P: Array, z0: Array, nq: int, count: int, seed: int, *,
                        directions: Array | None = None) -> list[Array]:
    """Points x = (z0, y) with xᵀPx = 1: y = t·(±q̃ᵢ direction) and random, t > 0 solved.

    The simulator starts the integral at ζ = 0, i.e. ζ̃ = z0 = −ζ* (zero with gravity
    compensation; PD: no integral, z0 empty). Along y, V(z0 + ty) = at² + 2bt + c with
    a = yᵀP₂₂y, b = yᵀP₂₁z0, c = z0ᵀP₁₁z0 < 1, so t = (−b + √(b² + a(1 − c)))/a.

    Parameters
    ----------
    P
        The ellipsoid's matrix, states (ζ̃, q̃, q̇).
    z0
        The integral part of every point (empty for a PD).
    nq
        Number of joints.
    count
        Number of points (at least 2·nq: ± each q̃ᵢ, q̇ᵢ direction come first).
    seed
        Seed of the random directions.
    directions
        Given directions y (rows) instead: one point along each, nothing else.

    Returns
    -------
    list of ndarray
        The points, each with xᵀPx = 1.
    """
    rng = np.random.default_rng(seed)
    k = len(z0)
    P11, P21, P22 = P[:k, :k], P[k:, :k], P[k:, k:]
    c = float(z0 @ P11 @ z0) if k else 0.0
    dirs: list[Array] = []
    if directions is not None:
        dirs = list(np.atleast_2d(np.asarray(directions, float)))
        count = len(dirs)
    else:
        for i in range(nq):
            e = np.zeros(2 * nq)
            e[i] = 1.0
            dirs += [e, -e]
        count = max(count, 2 * nq)
    while len(dirs) < count:
        dirs.append(rng.normal(size=2 * nq))
    pts = []
    for y in dirs[:count]:
        a = float(y @ P22 @ y)
        b = float(y @ P21 @ z0) if k else 0.0
        t = (-b + math.sqrt(b * b + a * (1 - c))) / a
        pts.append(np.concatenate([z0, t * y]))
    return pts


def _pid_lyapunov_values(tr: Any, P: Array, z0: Array, q_star: Array, ta: float | None,
                         c: float) -> list[float]:
    """V = xᵀPx at every sample of a PD/PID run, x = (ζ̃, q* − q, q̇).

    ζ̃ is rebuilt by the controller's forward Euler ζ̃_{j+1} = ζ̃_j + h s(q̃_j) (s = identity,
    pid_tanh: tanh(α q̃/2)/(α/2)); the running sum is ``np.add.accumulate``, which adds in
    the same order as the sample-by-sample loop, and each V is the same ``x @ P @ x``.
    """
    q = np.asarray(tr.q, float)
    k = len(z0)
    n_t = len(tr.t)
    Z = np.empty((n_t, k))
    if k:
        e = np.asarray(tr.q_ref, float) - q
        if ta is not None:
            S = np.array([np.tanh(ta * e[j] / 2) / c for j in range(n_t)]).reshape(n_t, k)
        else:
            S = e
        steps = np.vstack([z0[None, :], tr.sample_time * S[:-1]])
        Z = np.add.accumulate(steps, axis=0)
    X = np.ascontiguousarray(np.hstack([Z, q_star[None, :] - q, np.asarray(tr.qd, float)]))
    return [float(x @ P @ x) for x in X]


def _pid_run(ctx: Any, cl: ClosedLoop, P: Array, x0: Array, z0: Array, T: float
             ) -> dict[str, Any]:
    """One boundary run of the PD/PID loop, V along it and its outcome."""
    from ctrlcheck.simulate import simulate as run_simulation

    plant = ctx.model
    nq = plant.n
    k = len(cl.states) - 2 * nq
    info = cl.info
    q_star, q_d = np.asarray(info["q_star"], float), np.asarray(info["q_d"], float)
    c = float(info["gain_scale"])
    ta = 2 * c if cl.kind == "pid_tanh" else None
    run: dict[str, Any] = {"x0": x0, "V0": float(x0 @ P @ x0)}
    e0, qd0 = x0[k:k + nq], x0[k + nq:]
    q0 = q_star - e0
    try:
        tr = run_simulation(plant, ctx.spec, cl.name, duration=T,
                            initial=dict(zip(plant.coordinates, q0.tolist(), strict=True)),
                            initial_velocity=dict(zip(plant.coordinates, qd0.tolist(),
                                                      strict=True)),
                            target=dict(zip(plant.coordinates, q_d.tolist(), strict=True)),
                            substeps=SIM_SUBSTEPS, estimate_error=False,
                            friction="viscous")
        Vt = _pid_lyapunov_values(tr, P, z0, q_star, ta, c)
        status = str(tr.status.value)
        run.update({"max_V": max(Vt), "final_V": Vt[-1], "t_end": float(tr.t[-1]),
                    "status": status, "simulator": "ctrlcheck.simulate (friction=viscous)",
                    "max_abs_u_over_limit": float(np.max(np.abs(tr.u) / cl.limits))
                    if cl.limits is not None else None})
        if status == "diverged" or max(Vt) >= V_DIVERGE:
            run["outcome"] = "diverged"
        elif status == "singular":
            run["outcome"] = "integration_failed"
        elif Vt[-1] < V_CONVERGED:
            run["outcome"] = "converged"
        else:
            run["outcome"] = "undecided"
    except Exception as exc:  # the simulator refused: not a divergence by itself
        run.update({"outcome": "integration_failed",
                    "error": f"{type(exc).__name__}: {exc}"})
    return run


def simulate_pid_ellipsoid(ctx: Any, cl: ClosedLoop, cert: Mapping[str, Any], *,
                           check_id: str, count: int | None = None,
                           horizon: float | None = None,
                           seed: int = 0, rate: float = 1.0) -> CheckResult:
    """Simulate the nonlinear saturated PD/PID loop from the ellipsoid's boundary (direct test).

    `ctrlcheck.simulate.simulate` runs the spec's controller (sampled, saturated at the
    effort limits, integral from ζ = 0) from q = q* − q̃, q̇ for the points of
    `pid_boundary_points` (ζ̃ = −ζ*, zero with gravity compensation), with viscous
    friction only, as in the certified model. V = xᵀPx along the run uses the integral
    rebuilt from the sampled errors by the simulator's forward Euler, ζ_{k+1} = ζ_k +
    h s(q̃_k) (s = identity; pid_tanh: tanh(αq̃/2), divided by α/2 into the model's ζ;
    exact for ``anti_windup: none``). Diverged (V > `V_DIVERGE`, or the simulator says
    so): FAIL; all with V(T) < `V_CONVERGED`: PASS; else INCONCLUSIVE.

    Parameters
    ----------
    ctx
        The run's `ctrlcheck.verify.registry.CheckContext`.
    cl
        The linearized PD/PID loop the certificate is about.
    cert
        ``{"P": ...}``, the certified ellipsoid {xᵀPx ≤ 1}.
    check_id
        Id of the result.
    count
        Number of seeded boundary samples (default `sample_count`: 688; with an integral
        state ⌊`INTEGRAL_SIM_BUDGET` / T⌋, the weaker guarantee stated), run as batches
        after one run along ±q̃ᵢ, q̇ᵢ each; then `pattern_search` for the worst start (run
        again over 2T, 4T while undecided).
    horizon
        Duration of each run [s] (default 10/``rate`` within [5, `PID_MAX_HORIZON`]).
    seed
        Seed of the random boundary points.
    rate
        σ* = −max Re λ(A_cl) [1/s].

    Returns
    -------
    CheckResult
        measured = number of diverging runs, bound 0.5.
    """
    plant = ctx.model
    P = np.asarray(cert["P"], dtype=float)
    nq = plant.n
    k = len(cl.states) - 2 * nq
    z_eq = cl.info.get("integrator_equilibrium")
    z0 = -np.asarray(z_eq, float) if (k and z_eq is not None) else np.zeros(k)
    # the compiled simulator runs a 100 s arm run in well under a second: allow slow
    # integral modes (small Ki) a longer default horizon than the state-feedback case
    T = float(horizon) if horizon else float(np.clip(10.0 / max(rate, 1e-9), 5.0,
                                                     PID_MAX_HORIZON))
    if k and float(z0 @ P[:k, :k] @ z0) >= 1:
        return CheckResult.inconclusive(
            check_id, reason="the simulator starts the integral at 0, which lies outside the "
            "certified ellipsoid (ζ* = Ki⁻¹g(q*) without gravity compensation)",
            equation=EQ_SIMULATION, details={"P": P, "integrator_equilibrium": z_eq})
    t_start = time.perf_counter()
    runs = [_pid_run(ctx, cl, P, x0, z0, T)
            for x0 in pid_boundary_points(P, z0, nq, 2 * nq, seed)]
    batch = BoundaryBatch(ctx, cl, P, T, lambda x0: _pid_run(ctx, cl, P, x0, z0, T), z0)
    M22 = whitening(P[k:, k:])

    def to_points(W: Array) -> Array:
        return np.array(pid_boundary_points(P, z0, nq, 0, seed, directions=W @ M22.T))

    found = sample_and_search(batch, to_points, 2 * nq, count, seed)
    worst = extend_undecided(lambda x0, t: _pid_run(ctx, cl, P, x0, z0, t), found["worst"], T,
                             _pid_run(ctx, cl, P, found["worst"], z0, T))
    outcomes, details = _run_details(runs, found, worst, batch, t_start)
    details.update({"P": P, "initial_integral": z0})
    if k:  # a PD has no integral state to start anywhere
        details["note"] = ("starts at integral state 0 (the simulator cannot set it): ζ̃(0) = "
                           "−ζ*; the batched samples judge V(T) of the final (q̃, q̇) (P₂₂ "
                           "block)")
    return _verdict(check_id, outcomes, details)


def _run_details(runs: list[dict[str, Any]], found: dict[str, Any], worst: dict[str, Any],
                 batch: BoundaryBatch, t_start: float) -> tuple[list[str], dict[str, Any]]:
    """Outcomes of the single runs, the samples and the worst start, and their details."""
    outcomes = [r["outcome"] for r in runs] + list(found["sampled"].outcome) + \
        [worst["outcome"]]
    runs.append({**worst, "where": "worst start of the search"})
    return outcomes, {
        "runs": runs, "horizon": batch.T, "diverged": outcomes.count("diverged"),
        "converged": outcomes.count("converged"), "undecided": outcomes.count("undecided"),
        "integration_failed": outcomes.count("integration_failed"),
        **sampling_details(found, worst, batch),
        "certifies": "the linearized saturated loop (this check tests the nonlinear one)",
        "elapsed": time.perf_counter() - t_start}


def boundary_points(P: Array, directions: Array, beta: float, count: int, seed: int
                    ) -> list[Array]:
    """±β dⱼ (on the boundary along the directions) and random points with xᵀPx = 1.

    Parameters
    ----------
    P
        The ellipsoid's matrix.
    directions
        Unit directions dⱼ (rows).
    beta
        β with β²dⱼᵀPdⱼ ≤ 1.
    count
        Number of points (at least 2 per direction).
    seed
        Seed of the random points.

    Returns
    -------
    list of ndarray
        The points.
    """
    rng = np.random.default_rng(seed)
    pts = []
    for d in np.atleast_2d(directions):
        pts += [beta * d, -beta * d]
    n = P.shape[0]
    while len(pts) < count:
        z = rng.normal(size=n)
        pts.append(z / math.sqrt(float(z @ P @ z)))
    return pts[:max(count, 2 * len(np.atleast_2d(directions)))]


@memoize_value
def linear_saturated_max_v(A: Array, B: Array, K: Array, u_eq: Array, umax: Array, P: Array,
                           x0: Array, T: float) -> float:
    """Largest V = eᵀPe along the *linearized* saturated loop from e(0) = x0 (scipy RK45).

    ė = Ae + B(clip(u* − Ke, ±u_max) − u*), what the certificate is about (it must stay ≤ 1
    from the boundary). Deterministic numpy/scipy, memoized on disk
    (`ctrlcheck.verify.sdp_cache.memoize_value`).

    Parameters
    ----------
    A, B, K
        Open loop and gain (u = u* − Ke).
    u_eq, umax
        Equilibrium input u* and the input limits.
    P
        The ellipsoid's matrix.
    x0
        Start (relative to the equilibrium).
    T
        Horizon [s].

    Returns
    -------
    float
        max over the solver's steps of eᵀPe.
    """
    from scipy.integrate import solve_ivp

    neg_umax = -umax

    def rhs_lin(_t: float, e: Array) -> Array:
        # minimum(maximum(.)) is what np.clip computes, without its dispatch overhead (this
        # right-hand side runs ~10⁵ times per check)
        u = np.minimum(np.maximum(u_eq - K @ e, neg_umax), umax) - u_eq
        out: Array = A @ e + B @ u
        return out

    lin = solve_ivp(rhs_lin, (0.0, T), x0, rtol=1e-8, atol=1e-10)
    return max(float(lin.y[:, k] @ P @ lin.y[:, k]) for k in range(lin.y.shape[1]))


class _StateFeedbackRuns:
    """The nonlinear and linearized saturated state-feedback loop from one start each."""

    def __init__(self, ctx: Any, cl: ClosedLoop, P: Array, T: float):
        assert cl.K is not None and cl.x0 is not None and cl.u0 is not None
        assert cl.A is not None and cl.B is not None and cl.limits is not None
        self.ctx, self.cl, self.P, self.T = ctx, cl, P, T
        self.plant = ctx.model
        self.nq = self.plant.n
        self.K, self.x_eq, self.u_eq, self.umax = cl.K, cl.x0, cl.u0, cl.limits
        self.A, self.B = cl.A, cl.B

    def V(self, x: Array) -> float:
        e = x - self.x_eq
        return float(e @ self.P @ e)

    def rhs(self, _t: float, x: Array) -> Array:
        u = np.clip(self.u_eq - self.K @ (x - self.x_eq), -self.umax, self.umax)
        qdd = self.plant.forward_dynamics(x[:self.nq], x[self.nq:], u)
        return np.concatenate([x[self.nq:], qdd])

    def with_simulate(self, x0: Array) -> dict[str, Any]:
        from ctrlcheck.simulate import simulate as run_simulation

        plant, nq = self.plant, self.nq
        xs = self.x_eq + x0
        tr = run_simulation(plant, self.ctx.spec, self.cl.name, duration=self.T,
                            initial=dict(zip(plant.coordinates, xs[:nq].tolist(), strict=True)),
                            initial_velocity=dict(zip(plant.coordinates, xs[nq:].tolist(),
                                                      strict=True)),
                            substeps=SIM_SUBSTEPS, estimate_error=False)
        E = np.ascontiguousarray(np.hstack([np.asarray(tr.q, float), np.asarray(tr.qd, float)])
                                 - self.x_eq[None, :])
        Vt = [float(e @ self.P @ e) for e in E]
        status = str(tr.status.value)
        return {"max_V": max(Vt), "final_V": Vt[-1], "t_end": float(tr.t[-1]),
                "status": status, "simulator": "ctrlcheck.simulate",
                "escaped": status == "diverged" or max(Vt) >= V_DIVERGE,
                "failed": status == "singular"}

    def with_solve_ivp(self, x0: Array, note: str) -> dict[str, Any]:
        from scipy.integrate import solve_ivp

        def escape(_t: float, x: Array) -> float:
            return self.V(x) - V_DIVERGE

        escape.terminal = True  # type: ignore[attr-defined]
        sol = solve_ivp(self.rhs, (0.0, self.T), self.x_eq + x0, rtol=1e-7, atol=1e-9,
                        events=escape)
        Vt = [self.V(sol.y[:, k]) for k in range(sol.y.shape[1])]
        return {"max_V": max(Vt), "final_V": Vt[-1], "t_end": float(sol.t[-1]),
                "status": int(sol.status), "simulator": "scipy solve_ivp (RK45), " + note,
                "escaped": sol.status == 1 or max(Vt) >= V_DIVERGE,  # 1: the event fired
                "failed": not sol.success}

    def run(self, x0: Array) -> dict[str, Any]:
        run = self.run_nonlinear(x0)
        run["linear_max_V"] = linear_saturated_max_v(self.A, self.B, self.K, self.u_eq,
                                                     self.umax, self.P, x0, self.T)
        return run

    def run_nonlinear(self, x0: Array) -> dict[str, Any]:
        run: dict[str, Any] = {"x0": x0, "V0": float(x0 @ self.P @ x0)}
        try:
            try:
                run.update(self.with_simulate(x0))
            except Exception as exc:  # the simulator refused: fall back, and say so
                run.update(self.with_solve_ivp(x0, f"ctrlcheck.simulate raised "
                                               f"{type(exc).__name__}: {exc}"))
            if run.pop("escaped"):
                run["outcome"] = "diverged"
            elif run.pop("failed"):
                run["outcome"] = "integration_failed"
            elif run["final_V"] < V_CONVERGED:
                run["outcome"] = "converged"
            else:
                run["outcome"] = "undecided"
        except Exception as exc:  # singular configuration, NaN: not a divergence by itself
            run.update({"outcome": "integration_failed",
                        "error": f"{type(exc).__name__}: {exc}"})
        run.pop("escaped", None)
        run.pop("failed", None)
        return run


def simulate_ellipsoid(ctx: Any, cl: ClosedLoop, cert: Mapping[str, Any], *, check_id: str,
                       count: int | None = None, horizon: float | None = None, seed: int = 0,
                       rate: float = 1.0) -> CheckResult:
    """Simulate the nonlinear saturated loop from the ellipsoid's boundary (direct test).

    The certificate is for the *linearized* saturated loop; this is the direct test of
    the nonlinear one. ±β dⱼ (`boundary_points`) are single runs; then ``count`` seeded
    boundary starts (default `sample_count`, 688: a diverging share of 1 % is missed with
    probability (0.99)⁶⁸⁸ < 10⁻³) run as one `ctrlcheck.simulate.simulate_batch`, and
    `ctrlcheck.simulate.boundary_search.pattern_search` climbs log₁₀ V(T) from the worst of
    them; the worst start found is run once more singly and reported (``worst_start``).
    Each run starts at x* + x₀ with x₀ᵀPx₀ = 1 and lasts
    ``horizon`` seconds (default 10/σ*, within [5, 30] s). It uses
    `ctrlcheck.simulate.simulate` (the derived nonlinear model with the
    controller sampled, zero-order held and saturated as the hardware runs it);
    if that raises, scipy ``solve_ivp`` on `Plant.forward_dynamics` with
    u = clip(u* − K(x − x*), ±u_max) instead, and the run says so. A run diverges
    when V = (x − x*)ᵀP(x − x*) exceeds `V_DIVERGE` (FAIL); it converges when
    V(T) < `V_CONVERGED`; anything else (or an integration failure) leaves the
    check INCONCLUSIVE. The linearized saturated loop, which is what the
    certificate is about, is simulated from the same points and its largest V is
    reported (it must stay ≤ 1).

    Parameters
    ----------
    ctx
        The run's `ctrlcheck.verify.registry.CheckContext`.
    cl
        The linearized state-feedback loop the certificate is about.
    cert
        ``{"P", "beta", "directions"}`` of the certified ellipsoid {xᵀPx ≤ 1}.
    check_id
        Id of the result.
    count
        Number of seeded boundary samples (default `sample_count`).
    horizon
        Duration of each run [s].
    seed
        Seed of the random boundary points.
    rate
        σ* = −max Re λ(A_cl) [1/s], for the default horizon.

    Returns
    -------
    CheckResult
        measured = number of diverging runs, bound 0.5.
    """
    from ctrlcheck.model import Plant

    plant = ctx.model
    P = np.asarray(cert["P"], dtype=float)
    if not isinstance(plant, Plant):
        return CheckResult.inconclusive(check_id, reason="a linear spec has no nonlinear "
                                        "model to simulate", equation=EQ_SIMULATION)
    T = float(horizon) if horizon else float(np.clip(10.0 / max(rate, 1e-9), 5.0, 30.0))
    t_start = time.perf_counter()
    sim = _StateFeedbackRuns(ctx, cl, P, T)
    D = np.atleast_2d(cert["directions"])
    runs = [sim.run(x0) for x0 in boundary_points(P, D, cert["beta"], 2 * len(D), seed)]
    batch = BoundaryBatch(ctx, cl, P, T, sim.run_nonlinear)
    M = whitening(P)
    found = sample_and_search(batch, lambda W: W @ M.T, P.shape[0], count, seed)
    worst = extend_undecided(lambda x0, t: _StateFeedbackRuns(ctx, cl, P, t).run(x0),
                             found["worst"], T, sim.run(found["worst"]))
    outcomes = [r["outcome"] for r in runs] + list(found["sampled"].outcome) + \
        [worst["outcome"]]
    runs.append({**worst, "where": "worst start of the search"})
    details = {"runs": runs, "horizon": T,
               "simulators": sorted({str(r.get("simulator")) for r in runs}
                                    | {"ctrlcheck.simulate.simulate_batch"}),
               "diverged": outcomes.count("diverged"), "converged": outcomes.count("converged"),
               "undecided": outcomes.count("undecided"),
               "integration_failed": outcomes.count("integration_failed"),
               "linear_max_V": max(r["linear_max_V"] for r in runs), "P": P,
               **sampling_details(found, worst, batch),
               "certifies": "the linearized saturated loop (this check tests the nonlinear one)",
               "elapsed": time.perf_counter() - t_start}
    return _verdict(check_id, outcomes, details)


def simulate_certificate(ctx: Any, name: str, sat: SaturatedCertificate) -> CheckResult:
    """``lyapunov.<name>.saturated_simulation`` from the certificate ``sat``.

    Parameters
    ----------
    ctx
        The run's `ctrlcheck.verify.registry.CheckContext`.
    name
        The controller.
    sat
        Its certificate (`ctrlcheck.verify.lyapunov.saturated_certificate`).

    Returns
    -------
    CheckResult
        The simulations' verdict, with the details every result of the controller carries.
    """
    cert = {"P": sat.P, "beta": sat.beta, "directions": sat.directions}
    run: Callable[..., CheckResult] = (simulate_ellipsoid if sat.loop.kind == "state_feedback"
                                       else simulate_pid_ellipsoid)
    r = run(ctx, sat.loop, cert, check_id=f"lyapunov.{name}.saturated_simulation",
            count=sat.simulations, horizon=sat.horizon, seed=sat.seed, rate=sat.rate)
    return with_details(r, sat.common)


def ellipsoid_simulations(ctx: Any, name: str) -> list[CheckResult]:
    """Run the boundary simulations of controller ``name`` (none without a certificate).

    Parameters
    ----------
    ctx
        The run's `ctrlcheck.verify.registry.CheckContext`.
    name
        The controller.

    Returns
    -------
    list of CheckResult
        ``[lyapunov.<name>.saturated_simulation]``, or ``[]`` when the saturated check
        certified no ellipsoid or the spec asks for ``simulations: 0``.
    """
    sat = saturated_certificate(ctx, name)
    if sat is None:
        cid = f"lyapunov.{name}.saturated_simulation"
        if any(e.get("key") == cid for e in (getattr(ctx, "entries", None) or [])):
            # the spec documents this check: say why it did not run instead of leaving its
            # `verify:` key unmatched (a bad spec)
            return [CheckResult.inconclusive(
                cid, reason=f"not run: lyapunov.{name}.saturated certified no ellipsoid to "
                "simulate from", equation="simulations of the nonlinear loop from the "
                "boundary of the certified ellipsoid")]
        return []
    if sat.simulations is not None and sat.simulations <= 0:
        return []
    return [simulate_certificate(ctx, name, sat)]


def _after(check_id: str) -> str | None:
    """``lyapunov.<c>.saturated_simulation`` is listed right after ``lyapunov.<c>.saturated``."""
    head, sep, _ = check_id.rpartition(".saturated_simulation")
    return head + ".saturated" if sep else None


@register("lyapunov_simulated", prefixes=("lyapunov.",), applies=has_closed_loop, order=61,
          after=_after)
def ellipsoid_simulation_family(ctx: CheckContext) -> list[CheckResult]:
    """Simulate the nonlinear saturated loops from their certified ellipsoids."""
    out: list[CheckResult] = []
    for name in lyapunov_controllers(ctx.spec):
        try:
            out += ellipsoid_simulations(ctx, name)
        except SpecError:
            raise
        except PkgError:  # the loop cannot be built: the lyapunov family reports why
            continue
    return out
