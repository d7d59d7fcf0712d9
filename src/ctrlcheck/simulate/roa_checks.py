"""Check ``roa.<c>.simulated``: the certified region of attraction against the nonlinear simulator.

Starts (seeded) on the boundary of the certified set Ω_ρ = {V ≤ ρ} of
``roa.<c>.certified`` (`ctrlcheck.verify.roa`), in the whole state space and on
a 2-D slice, and on a grid of the slice reaching twice the certified extent.
Every run is the nonlinear plant under the controller as the simulator runs it
(`ctrlcheck.simulate.simulate`, sampled at 1 ms unless the controller has its own
period, saturated). A start *converges* when the final error state has
V ≤ 10⁻³ρ (or |e| ≤ 10⁻⁶). Besides those (plotted) starts, N = 688 seeded starts on the
boundary of Ω_ρ (`ctrlcheck.simulate.boundary_search.sample_count`: a share of 1 % that
does not converge is missed with probability (0.99)⁶⁸⁸ < 10⁻³) run as one
`ctrlcheck.simulate.simulate_batch`, then a pattern search from the worst of them
maximizes log₁₀ V(T)/ρ; the worst start found is reported. measured = the number of
starts inside Ω_ρ that do not converge, bound 0: the certificate predicts none. Starts
beyond Ω_ρ are reported (converged or not) and plotted, not judged.

For a PID loop the integral state starts at its equilibrium (the simulator
starts the integral at zero, which is the equilibrium with gravity
compensation); the boundary starts are taken on the slice ζ̃ = 0.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError, SpecError
from ctrlcheck.verify.registry import CheckContext, register
from ctrlcheck.verify.result import CheckResult, Verdict

Array = NDArray[np.float64]
EQUATION = ("every simulated start inside the certified Ω_ρ = {V ≤ ρ} of roa.<c>.certified "
            "converges to x* (the certificate's prediction)")
BOUNDARY_STARTS = 16
SLICE_STARTS = 16
GRID = 9


def _asked(spec: Any) -> bool:
    return any(str(k).startswith("roa") for k in spec.model.verify)


def _slice_axes(cert: Any) -> tuple[int, int]:
    """Return the first angle (unactuated if any: largest certified tilt) and its velocity."""
    states = list(cert.states)
    n_int = sum(1 for u in cert.units if u.endswith(" s"))
    n = (len(states) - n_int) // 2
    # the coordinate with the smallest extent relative to a radian is the binding one
    coords = list(range(n_int, n_int + n))
    ext = cert.extent
    i = min(coords, key=lambda k: ext[states[k]]) if coords else 0
    return i, i + n


def _to_qqd(cert: Any, e: Array, kind: str, n: int) -> tuple[Array, Array]:
    x = e + cert.x_star
    n_int = len(e) - 2 * n
    if kind == "state_feedback":
        return x[:n], x[n:]
    # PD/PID states (ζ̃, q̃, q̇) around the equilibrium: q = q_d − q̃
    return x[n_int:n_int + n], x[n_int + n:]


def _converged(cert: Any, P: Array, e_final: Array) -> bool:
    if not np.all(np.isfinite(e_final)):
        return False
    return bool(e_final @ P @ e_final <= 1e-3 * cert.level or np.abs(e_final).max() <= 1e-6)


def _starts(cert: Any, P: Array, n_int: int, seed: int
            ) -> tuple[list[tuple[Array, str]], tuple[int, int], Array]:
    """Seeded starts on the boundary of Ω_ρ, on its 2-D slice and on a grid beyond it."""
    nx = len(cert.states)
    rng = np.random.default_rng(seed)
    starts: list[tuple[Array, str]] = []
    free = [k for k in range(nx) if k >= n_int]
    # boundary of Ω_ρ (integral coordinates at equilibrium)
    Pf = P[np.ix_(free, free)]
    for _ in range(BOUNDARY_STARTS):
        d = rng.normal(size=len(free))
        d *= math.sqrt(cert.level / float(d @ Pf @ d)) * (1 - 1e-6)
        e = np.zeros(nx)
        e[free] = d
        starts.append((e, "boundary"))
    i, j = _slice_axes(cert)
    Ps = P[np.ix_([i, j], [i, j])]
    for t in np.linspace(0, 2 * math.pi, SLICE_STARTS, endpoint=False):
        d = np.array([math.cos(t), math.sin(t)])
        d *= math.sqrt(cert.level / float(d @ Ps @ d)) * (1 - 1e-6)
        e = np.zeros(nx)
        e[[i, j]] = d
        starts.append((e, "slice boundary"))
    ext = cert.extent
    gi = np.linspace(-2, 2, GRID) * ext[cert.states[i]]
    gj = np.linspace(-2, 2, GRID) * ext[cert.states[j]]
    for a in gi:
        for b in gj:
            e = np.zeros(nx)
            e[[i, j]] = (a, b)
            if e @ P @ e > cert.level:
                starts.append((e, "beyond"))
    return starts, (i, j), Ps


def simulate_certificate(ctx: CheckContext, name: str, cert: Any, *, seed: int = 0,
                         duration: float | None = None) -> dict[str, Any]:
    """Run the starts for one certificate; returns the runs and the slice for the plot.

    Parameters
    ----------
    ctx
        The check context.
    name
        The controller.
    cert
        Its `ctrlcheck.verify.roa.RoaCertificate`.
    seed
        Seed of the boundary samples.
    duration
        Seconds per run (default from the slowest eigenvalue).

    Returns
    -------
    dict
        ``runs`` (start, where, converged) and the slice for the plot.
    """
    from ctrlcheck.model import Plant
    from ctrlcheck.simulate import Status, simulate
    from ctrlcheck.verify.roa import loop_of, options_for

    rl = loop_of(ctx, name, coulomb=str(options_for(ctx, name).get("coulomb", "refuse")))
    plant = ctx.model
    assert isinstance(plant, Plant)  # loop_of refuses linear models
    n = plant.n
    P = np.asarray(cert.P, float)
    nx = len(cert.states)
    n_int = nx - 2 * n
    starts, (i, j), Ps = _starts(cert, P, n_int, seed)
    lam = np.linalg.eigvals(rl.A_cl).real.max()
    T = duration if duration is not None else float(min(40.0, max(10.0, 12.0 / -lam)))
    c = ctx.spec.model.controllers[name]
    h = 1e-3 if c.sample_time is None else None
    runs = []
    for e, where in starts:
        q, qd = _to_qqd(cert, e, rl.kind, n)
        init = dict(zip(plant.coordinates, map(float, q), strict=True))
        vel = dict(zip(plant.coordinates, map(float, qd), strict=True))
        target = None
        if rl.kind == "state_feedback":
            target = dict(zip(plant.coordinates, map(float, cert.x_star[:n]), strict=True))
        try:
            traj = simulate(plant, ctx.spec, name, duration=T, initial=init,
                            initial_velocity=vel, target=target, sample_time=h, substeps=4,
                            estimate_error=False, friction="viscous")
            qf, qdf = traj.q[-1], traj.qd[-1]
            if rl.kind == "state_feedback":
                ef = np.concatenate([qf, qdf]) - cert.x_star
            else:  # the integral is not judged (it settles with q̃ and q̇)
                ef = np.concatenate([np.zeros(n_int), traj.q_ref[-1] - qf, qdf]) - cert.x_star
                ef[:n_int] = 0.0
            ok = traj.status == Status.OK and _converged(cert, P, ef)
        except (ModelError, SpecError, FloatingPointError) as exc:
            ok, ef = False, np.full(nx, np.nan)
            where = f"{where} (error: {exc})"
        runs.append({"start": (e + cert.x_star).tolist(), "where": where, "converged": bool(ok),
                     "V0_over_level": float(e @ P @ e / cert.level) if cert.level > 0
                     else math.inf})
    return {"runs": runs, "slice": [cert.states[i], cert.states[j]],
            "states": list(cert.states),
            "P_slice": (Ps / cert.level).tolist() if cert.level > 0 else None,
            "x_star_slice": [float(cert.x_star[i]), float(cert.x_star[j])],
            "duration": T, "sample_time": h or c.sample_time}


def _searched_boundary(ctx: CheckContext, name: str, cert: Any, kind: str, T: float,
                       h: float | None, seed: int = 0) -> dict[str, Any]:
    """``sample_count()`` seeded starts on ∂Ω_ρ (batched), then a pattern search for the worst.

    State-feedback certificates only (the caller keeps the single runs for PD/PID). The
    starts are whitened directions of P scaled onto V = ρ (times 1 − 10⁻⁶, inside).
    """
    from ctrlcheck.model import Plant
    from ctrlcheck.simulate.batch import simulate_batch
    from ctrlcheck.simulate.boundary_search import (
        PROBABILITY_FORMULA,
        badness_of,
        pattern_search,
        probability_statement,
        sample_count,
        sphere_directions,
        whitening,
    )

    plant = ctx.model
    assert isinstance(plant, Plant)  # loop_of refuses linear models
    n = plant.n
    P = np.asarray(cert.P, float)
    nx = len(cert.states)
    n_int = nx - 2 * n
    M = whitening(P[n_int:, n_int:]) * math.sqrt(cert.level) * (1 - 1e-6)
    x_star = np.asarray(cert.x_star, float)
    target = dict(zip(plant.coordinates, map(float, x_star[:n]), strict=True))
    runs = {"count": 0}

    def errors(W: Array) -> Array:
        E = np.zeros((len(W), nx))
        E[:, n_int:] = W @ M.T
        return E

    def evaluate(W: Array) -> tuple[Array, NDArray[np.bool_]]:
        E = errors(W)
        X0 = np.array([np.concatenate(_to_qqd(cert, e, kind, n)) for e in E])
        res = simulate_batch(plant, ctx.spec, name, samples={}, count=len(W), duration=T,
                             sample_time=h, substeps=4, friction="viscous", target=target,
                             initial_states=X0)
        runs["count"] += len(W)
        F = np.asarray(res.final_state, float)
        Ef = F - x_star[None, :]  # state feedback: the state is (q, q̇)
        ok = np.array([st.value == "ok" and _converged(cert, P, e)
                       for st, e in zip(res.status, Ef, strict=True)], dtype=bool)
        with np.errstate(over="ignore", invalid="ignore"):
            V = np.einsum("bi,ij,bj->b", Ef, P, Ef) / cert.level
        bad = np.array([st.value in ("diverged", "singular") for st in res.status])
        return badness_of(np.where(ok, np.minimum(V, 1e-3), np.maximum(V, 1e-3)), bad), ok

    N = sample_count()
    W = sphere_directions(nx - n_int, N, seed)
    b, ok = evaluate(W)
    order = np.argsort(-b, kind="stable")[:3]
    search = pattern_search(lambda C: evaluate(C)[0], W[order], b[order])
    _, ok_w = evaluate(search.direction[None])
    worst = (errors(search.direction[None])[0] + x_star).tolist()
    failed = [i for i in range(N) if not ok[i]]
    return {"samples": N, "sampled_not_converged": len(failed),
            "first_failure_start": (errors(W[failed[:1]])[0] + x_star).tolist()
            if failed else None,
            "worst_start": worst, "worst_start_converged": bool(ok_w[0]),
            "worst_start_badness": search.badness, "search_evaluations": search.evaluations,
            "batch_runs": runs["count"],
            "probability": probability_statement(N, len(failed)),
            "probability_formula": PROBABILITY_FORMULA}


def _search_if_batched(ctx: CheckContext, name: str, cert: Any, sim: dict[str, Any]
                       ) -> dict[str, Any]:
    """`_searched_boundary` for a state-feedback certificate ({} otherwise, with the reason)."""
    from ctrlcheck.errors import SimulationError
    from ctrlcheck.verify.roa import loop_of, options_for

    kind = loop_of(ctx, name, coulomb=str(options_for(ctx, name).get("coulomb",
                                                                     "refuse"))).kind
    if kind != "state_feedback":
        return {"sampling": f"{BOUNDARY_STARTS} seeded boundary starts only (the batched "
                "sampling covers state-feedback certificates): a weaker statement than the "
                "1 % / 10⁻³ rule"}
    c = ctx.spec.model.controllers[name]
    try:
        return _searched_boundary(ctx, name, cert, kind, sim["duration"],
                                  1e-3 if c.sample_time is None else None)
    except SimulationError as exc:  # a constrained plant: per-run starts refused
        return {"sampling": f"{BOUNDARY_STARTS} seeded boundary starts only ({exc})"}


@register("roa_simulated", prefixes=("roa.",), applies=_asked, default=False, order=85)
def roa_simulated_family(ctx: CheckContext) -> list[CheckResult]:
    """Run the simulated starts on and beyond the certified regions of attraction.

    Parameters
    ----------
    ctx
        The check context.

    Returns
    -------
    list of CheckResult
        One ``roa.<c>.simulated`` per certified controller.
    """
    from ctrlcheck.verify.roa import NotApplicable, asked_controllers, certificate_for

    out: list[CheckResult] = []
    for name in asked_controllers(ctx):
        cid = f"roa.{name}.simulated"
        try:
            cert = certificate_for(ctx, name)
        except NotApplicable as exc:
            out.append(CheckResult.inconclusive(cid, reason=f"not applicable: {exc}",
                                                equation=EQUATION))
            continue
        if cert.verdict is Verdict.FAIL or cert.level <= 0:
            out.append(CheckResult.inconclusive(cid, reason="no certified region to simulate",
                                                equation=EQUATION))
            continue
        sim = simulate_certificate(ctx, name, cert)
        inside = [r for r in sim["runs"] if r["where"] != "beyond"]
        bad = [r for r in inside if not r["converged"]]
        searched = _search_if_batched(ctx, name, cert, sim)
        n_bad = len(bad) + searched.get("sampled_not_converged", 0) + int(
            searched.get("worst_start_converged") is False
            and not searched.get("sampled_not_converged"))
        beyond = [r for r in sim["runs"] if r["where"] == "beyond"]
        details = {"inside": len(inside), "inside_diverged": len(bad),
                   "beyond": len(beyond),
                   "beyond_converged": sum(r["converged"] for r in beyond),
                   "first_failure": bad[0] if bad else None, "duration": sim["duration"],
                   "slice": sim["slice"], "level": cert.level, **searched}
        out.append(CheckResult.from_bound(cid, measured=float(n_bad), bound=0.0, sense="<=",
                                          equation=EQUATION, details=details))
        ctx.artifacts.setdefault("roa_slices", {})[name] = sim
    return out
