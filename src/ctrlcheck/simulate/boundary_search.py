"""Sample the boundary of a certified set, then search it for the worst start (direct tests).

A simulation check that can refute a certificate on the nonlinear plant must look at enough
of the boundary. With N independent starts drawn from a distribution on the boundary, a set
of starts that diverge and has probability (share) s under that distribution is missed by
all N with probability (1 − s)ᴺ. `sample_count` picks the smallest N with
(1 − s)ᴺ < p: for s = 1 % and p = 10⁻³, N = ⌈ln p / ln(1 − s)⌉ = 688. The starts are
whitened directions: with P = LLᵀ, x = L⁻ᵀw/‖w‖ for w standard normal (seeded), i.e. the
uniform distribution on the unit sphere of the P-metric.

After sampling, a deterministic pattern search (`pattern_search`, a fixed number of rounds
of ± coordinate steps in the whitened coordinates, re-projected onto the boundary) climbs a
*badness* measure (log₁₀ V(T) of the run, V = xᵀPx; a diverged run counts as the maximum)
from the worst sampled starts, so a diverging start near a converging one is found even
when its share is below 1 %. Every step is counted work, nothing depends on wall time.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import SimulationError
from ctrlcheck.verify.lyapunov import ClosedLoop

Array = NDArray[np.float64]

#: V = xᵀPx above this along a simulated trajectory counts as divergence.
V_DIVERGE = 1e3
#: RK4 substeps per controller period in the boundary simulations (fixed: the simulator's
#: automatic step halving repeats diverging runs up to its cap, minutes per run).
SIM_SUBSTEPS = 4
#: V(T) below this (the start is V = 1) counts as convergence.
V_CONVERGED = 5e-2
#: Shortest first horizon [s] of the staged batches (`BoundaryBatch.run`).
STAGE_MIN = 2.0
#: Simulated seconds of the samples of a loop with an integral state, whose runs cannot be
#: staged (the batch does not return the integral): 688 runs of the longest (30 s)
#: state-feedback horizon. N = this / T, at most 688; fewer says the weaker statement.
INTEGRAL_SIM_BUDGET = 688 * 30.0

#: The diverging share the default number of samples must not miss ...
MISS_SHARE = 0.01
#: ... except with this probability.
MISS_PROBABILITY = 1e-3
#: Badness of a diverged run (log₁₀ V is clipped below it).
BADNESS_DIVERGED = 12.0
#: Rounds of the pattern search, and how many of the worst samples it starts from.
SEARCH_ROUNDS = 6
SEARCH_STARTS = 3
#: At most this many runs for the search (a quarter of the 688 samples): fewer rounds on
#: big loops (2·dim candidates per start and round).
SEARCH_BUDGET = 172
#: First step of the pattern search (whitened coordinates, the boundary has radius 1).
SEARCH_STEP = 0.5
PROBABILITY_FORMULA = ("N = ceil(ln p / ln(1 - s)): N seeded starts drawn uniformly on the "
                       "P-unit sphere miss a diverging share s with probability (1 - s)^N < p")


def sample_count(share: float = MISS_SHARE, probability: float = MISS_PROBABILITY) -> int:
    """Smallest N with (1 − share)ᴺ < probability: N = ⌈ln p / ln(1 − s)⌉ (688 by default).

    Parameters
    ----------
    share
        The diverging share s ∈ (0, 1) not to miss.
    probability
        The allowed probability p ∈ (0, 1) of missing it.

    Returns
    -------
    int
        N.
    """
    n = math.ceil(math.log(probability) / math.log1p(-share))
    while (1 - share) ** n >= probability:  # guard the ceiling against rounding
        n += 1
    return n


def detectable_share(count: int, probability: float = MISS_PROBABILITY) -> float:
    """Return the least share s that N samples miss with probability below p: 1 − p^(1/N)."""
    return 1.0 - float(probability ** (1.0 / max(count, 1)))


def probability_statement(count: int, diverged: int,
                          probability: float = MISS_PROBABILITY) -> str:
    """State the sampling's guarantee in words, for the result's details."""
    s = detectable_share(count, probability)
    if diverged:
        return (f"{diverged} of {count} seeded boundary starts diverged: the certified set "
                "contains starts of the nonlinear loop that do not converge")
    weaker = "" if s <= MISS_SHARE + 1e-12 else (
        f" (fewer than the {sample_count()} the {MISS_SHARE:.0%} / {MISS_PROBABILITY:g} rule "
        "needs: a weaker statement)")
    return (f"none of {count} seeded boundary starts diverged: if a share s ≥ {s:.3%} of the "
            f"boundary (uniform on the P-unit sphere) diverged, all {count} would miss it with "
            f"probability (1 − s)^{count} < {probability:g}{weaker}")


def whitening(P: Array) -> Array:
    """M with x = Mw ⇒ xᵀPx = wᵀw: M = L⁻ᵀ for the Cholesky factor P = LLᵀ."""
    L = np.linalg.cholesky(np.asarray(P, float))
    out: Array = np.linalg.inv(L).T
    return out


def sphere_directions(dim: int, count: int, seed: int) -> Array:
    """``count`` seeded unit vectors uniform on the sphere of R^dim (normalized normals)."""
    W = np.random.default_rng(seed).normal(size=(count, dim))
    out: Array = W / np.linalg.norm(W, axis=1, keepdims=True)
    return out


@dataclass(frozen=True)
class SearchResult:
    """Outcome of `pattern_search`.

    Attributes
    ----------
    direction
        The worst direction found (unit, whitened coordinates).
    badness
        Its badness.
    evaluations
        Number of simulated starts the search used.
    rounds
        Rounds run (fewer than asked when a diverging start was found).
    """

    direction: Array
    badness: float
    evaluations: int
    rounds: int


def pattern_search(evaluate: Callable[[Array], Array], starts: Array, badness: Array, *,
                   rounds: int = SEARCH_ROUNDS, step: float = SEARCH_STEP) -> SearchResult:
    """Maximize ``evaluate`` over unit directions by compass steps (deterministic, budgeted).

    Each round tries w ± step·eᵢ (renormalized) around every current point, in one call of
    ``evaluate`` (one batch); a point moves to its best candidate if that is worse
    (higher badness), and the step halves for the points that did not move. Work: at most
    ``rounds`` × 2·dim × len(starts) evaluations; it stops once a start diverges (nothing
    is worse).

    Parameters
    ----------
    evaluate
        Rows of unit directions → badness per row.
    starts
        The directions to start from (rows, unit).
    badness
        Their badness.
    rounds, step
        Number of rounds and the first step.

    Returns
    -------
    SearchResult
        The worst direction seen (the starts included).
    """
    W = np.array(starts, float, ndmin=2)
    b = np.array(badness, float).reshape(-1)
    k, dim = W.shape
    steps = np.full(k, float(step))
    E = np.vstack([np.eye(dim), -np.eye(dim)])
    evals = 0
    done = 0
    for _ in range(rounds):
        if b.max() >= BADNESS_DIVERGED:  # a diverging start: nothing is worse
            break
        done += 1
        C = (W[:, None, :] + steps[:, None, None] * E[None, :, :]).reshape(-1, dim)
        C /= np.linalg.norm(C, axis=1, keepdims=True)
        bc = np.asarray(evaluate(C), float).reshape(k, 2 * dim)
        evals += len(C)
        best = np.argmax(bc, axis=1)  # first maximum: deterministic ties
        for i in range(k):
            if bc[i, best[i]] > b[i]:
                W[i] = C[i * 2 * dim + best[i]]
                b[i] = bc[i, best[i]]
            else:
                steps[i] *= 0.5
    j = int(np.argmax(b))
    return SearchResult(W[j].copy(), float(b[j]), evals, done)


def badness_of(V_final: Array, diverged: NDArray[np.bool_]) -> Array:
    """log₁₀ V(T) clipped to [−300, `BADNESS_DIVERGED`]; a diverged run is the maximum."""
    V = np.asarray(V_final, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        b = np.log10(np.where(np.isfinite(V), np.maximum(V, 1e-300), np.inf))
    b = np.minimum(b, BADNESS_DIVERGED)
    out: Array = np.where(diverged, BADNESS_DIVERGED, b)
    return out


@dataclass(frozen=True)
class BatchOutcomes:
    """Outcomes of a batch of starts (rows follow the starts).

    Attributes
    ----------
    outcome
        ``diverged``, ``converged``, ``undecided`` or ``integration_failed`` per start.
    V_final
        V at the end of each run (for a PD/PID loop, of its (q̃, q̇) part).
    badness
        `badness_of` per run.
    simulate_s
        Wall time of the batch [s] (reported, never judged).
    """

    outcome: tuple[str, ...]
    V_final: Array
    badness: Array
    simulate_s: float


def classify(V_final: Array, status: tuple[str, ...], *, v_diverge: float,
             v_converged: float, simulate_s: float = 0.0) -> BatchOutcomes:
    """Outcome per run from V(T) and the simulator's status (as the single runs decide)."""
    V = np.asarray(V_final, float)
    out = []
    for v, st in zip(V, status, strict=True):
        if st == "singular":  # the model cannot be evaluated: not a divergence by itself
            out.append("integration_failed")
        elif st == "diverged" or not math.isfinite(v) or v >= v_diverge:
            out.append("diverged")
        elif v < v_converged:
            out.append("converged")
        else:
            out.append("undecided")
    div = np.array([o == "diverged" for o in out], dtype=bool)
    return BatchOutcomes(tuple(out), V, badness_of(V, div), simulate_s)


class BoundaryBatch:
    """Starts relative to the equilibrium, run as one `ctrlcheck.simulate.simulate_batch`.

    State feedback: x = x* + x₀, V(T) = eᵀPe of the final error. PD/PID (states ζ̃, q̃, q̇):
    q = q* − q̃, integral from ζ = 0 as the single runs, viscous friction only, target q_d;
    V(T) is that of the final (q̃, q̇) with the P₂₂ block (the batch does not return the
    integral state; the single run of the worst start reports the full V).
    """

    def __init__(self, ctx: Any, cl: ClosedLoop, P: Array, T: float,
                 single: Callable[[Array], dict[str, Any]], z0: Array | None = None):
        self.ctx, self.cl, self.P, self.T = ctx, cl, P, T
        self.nq = ctx.model.n
        self.z0 = z0
        self.single = single
        self.runs = 0
        self.simulate_s = 0.0
        #: why the starts run one by one (a constrained plant), None when batched
        self.fallback: str | None = None

    def one_by_one(self, X: Array) -> BatchOutcomes:
        """Run ``single`` on each row in order, until one diverges (the rest: skipped)."""
        V, status = np.full(len(X), -np.inf), ["skipped"] * len(X)
        t0 = time.perf_counter()
        for i, x0 in enumerate(X):
            r = self.single(x0)
            self.runs += 1
            V[i] = float(r.get("final_V", math.nan))
            status[i] = {"diverged": "diverged", "integration_failed": "singular"}.get(
                r["outcome"], "ok")
            if r["outcome"] == "diverged":
                break
        self.simulate_s += time.perf_counter() - t0
        out = classify(np.where(np.isfinite(V) | (V > 0), V, 0.0), tuple(status),
                       v_diverge=V_DIVERGE, v_converged=V_CONVERGED)
        marks = tuple("skipped" if st == "skipped" else o
                      for o, st in zip(out.outcome, status, strict=True))
        return BatchOutcomes(marks, V, np.where(np.array(status) == "skipped", -np.inf,
                                                out.badness), out.simulate_s)

    def absolute(self, X: Array) -> Array:
        """(q(0), q̇(0)) per row of relative starts."""
        n = self.nq
        if self.z0 is None:
            assert self.cl.x0 is not None
            out: Array = self.cl.x0[None, :] + X
            return out
        k = len(self.z0)
        q_star = np.asarray(self.cl.info["q_star"], float)
        return np.hstack([q_star[None, :] - X[:, k:k + n], X[:, k + n:]])

    @property
    def stages(self) -> list[float]:
        """Horizons of the staged batches: T₀ = max(`STAGE_MIN`, T/8), doubling, then T.

        A run that converges (or diverges) by a stage is decided there; only the undecided
        rows go on to the next, longer horizon. Sound when the final state is the whole
        state (state feedback, PD); a PID loop's integral is not returned, so its runs
        use T alone.
        """
        if self.z0 is not None and len(self.z0):
            return [self.T]
        out, t = [], max(STAGE_MIN, self.T / 8)
        while t < self.T:
            out.append(t)
            t *= 2
        return [*out, self.T]

    def run(self, X: Array) -> BatchOutcomes:
        """Simulate every row (staged horizons, `stages`); outcome and badness per row."""
        X = np.ascontiguousarray(np.atleast_2d(X), dtype=float)
        if self.fallback is not None:
            return self.one_by_one(X)
        outcome = ["undecided"] * len(X)
        V = np.full(len(X), np.nan)
        badness = np.full(len(X), np.nan)
        pending = np.arange(len(X))
        for T in self.stages:
            part = self.run_for(X[pending], T)
            if part is None:
                return self.one_by_one(X)
            for j, i in enumerate(pending):
                outcome[i], V[i], badness[i] = part.outcome[j], part.V_final[j], part.badness[j]
            pending = np.array([i for i in pending if outcome[i] == "undecided"], dtype=int)
            if not len(pending):
                break
        return BatchOutcomes(tuple(outcome), V, badness, 0.0)

    def run_for(self, X: Array, T: float) -> BatchOutcomes | None:
        """One batch of the rows ``X`` over ``T`` seconds (None: the batch refused them)."""
        from ctrlcheck.simulate.batch import simulate_batch

        plant, n = self.ctx.model, self.nq
        extra: dict[str, Any] = {}
        if self.z0 is not None:
            q_d = np.asarray(self.cl.info["q_d"], float)
            extra = {"target": dict(zip(plant.coordinates, q_d.tolist(), strict=True)),
                     "friction": "viscous"}
        try:
            res = simulate_batch(plant, self.ctx.spec, self.cl.name, samples={},
                                 count=len(X), duration=T, substeps=SIM_SUBSTEPS,
                                 initial_states=self.absolute(X), **extra)
        except SimulationError as exc:  # e.g. a constrained plant: per-run starts refused
            self.fallback = str(exc)
            return None
        F = np.asarray(res.final_state, float)
        if self.z0 is None:
            assert self.cl.x0 is not None
            E = F - self.cl.x0[None, :]
            Pm = self.P
        else:
            k = len(self.z0)
            q_star = np.asarray(self.cl.info["q_star"], float)
            E = np.hstack([q_star[None, :] - F[:, :n], F[:, n:]])
            Pm = self.P[k:, k:]
        with np.errstate(over="ignore", invalid="ignore"):
            V = np.einsum("bi,ij,bj->b", E, Pm, E)
        self.runs += len(X)
        self.simulate_s += res.simulate_s
        return classify(V, tuple(str(st.value) for st in res.status), v_diverge=V_DIVERGE,
                        v_converged=V_CONVERGED)


def sample_and_search(batch: BoundaryBatch, to_points: Callable[[Array], Array], dim: int,
                      count: int | None, seed: int) -> dict[str, Any]:
    """``count`` seeded whitened boundary starts, then `pattern_search` from the worst.

    Default count: `sample_count` (688); a loop with an integral state (one horizon, no
    stages) gets ⌊`INTEGRAL_SIM_BUDGET` / T⌋ (at least 2·dim, at most 688) and a search of
    3 rounds from the single worst sample; the result states the weaker guarantee. The
    search runs at most `SEARCH_BUDGET` starts (fewer rounds for big loops, at least one).
    """
    staged = len(batch.stages) > 1 or batch.z0 is None or not len(batch.z0)
    if count is None:
        count = sample_count() if staged else int(np.clip(
            INTEGRAL_SIM_BUDGET // batch.T, 2 * dim, sample_count()))
    W = sphere_directions(dim, count, seed)
    res = batch.run(to_points(W))
    starts, rounds = (SEARCH_STARTS, SEARCH_ROUNDS) if staged else (1, 3)
    rounds = max(1, min(rounds, SEARCH_BUDGET // (starts * 2 * dim)))
    order = np.argsort(-res.badness, kind="stable")[:starts]
    search = pattern_search(lambda C: batch.run(to_points(C)).badness, W[order],
                            res.badness[order], rounds=rounds)
    X = to_points(W)
    div = [i for i, o in enumerate(res.outcome) if o == "diverged"]
    return {"samples": count, "sampled": res, "worst": to_points(search.direction[None])[0],
            "search": search, "first_diverged": X[div[0]] if div else None,
            "sampled_diverged": len(div)}


def sampling_details(found: dict[str, Any], worst_run: Mapping[str, Any],
                      batch: BoundaryBatch) -> dict[str, Any]:
    """Collect the details of a boundary-simulation result about its sampling and search."""
    res: BatchOutcomes = found["sampled"]
    n = found["samples"]
    outs = list(res.outcome)
    return {
        "samples": n, "sampled_diverged": found["sampled_diverged"],
        "sampled_converged": outs.count("converged"),
        "sampled_undecided": outs.count("undecided"),
        "sampled_integration_failed": outs.count("integration_failed"),
        "probability": probability_statement(n, found["sampled_diverged"]),
        "probability_formula": PROBABILITY_FORMULA,
        "detectable_share": detectable_share(n), "miss_share": MISS_SHARE,
        "miss_probability": MISS_PROBABILITY, "rule_samples": sample_count(),
        "sampling": "seeded whitened directions x = L^-T w/|w|, P = L L^T, w ~ N(0, I)",
        "search": f"pattern search: {found['search'].rounds} rounds of ± coordinate steps "
                  "(whitened, re-projected on the boundary) from the worst samples, "
                  "maximizing log10 V(T)",
        "search_evaluations": found["search"].evaluations,
        "worst_start": worst_run["x0"], "worst_start_max_V": worst_run.get("max_V"),
        "worst_start_final_V": worst_run.get("final_V"),
        "worst_start_outcome": worst_run["outcome"],
        "diverging_start": found["first_diverged"] if found["first_diverged"] is not None
        else (worst_run["x0"] if worst_run["outcome"] == "diverged" else None),
        "batch_runs": batch.runs, "horizons": [batch.T] if batch.fallback else batch.stages,
        "simulate_s": batch.simulate_s,
        **({"one_by_one": f"the batch refused ({batch.fallback}): single runs in order, "
                          "stopped at the first diverging start",
            "sampled_skipped": outs.count("skipped")} if batch.fallback else {}),
    }


def extend_undecided(run: Callable[[Array, float], dict[str, Any]], x0: Array, T: float,
                     outcome: dict[str, Any]) -> dict[str, Any]:
    """Run an undecided start again over 2T, then 4T (its run is returned, marked so).

    The search maximizes V(T), so its worst start is often one that converges slowly;
    a longer single run decides it (one or two runs, deterministic).
    """
    for f in (2.0, 4.0):
        if outcome["outcome"] != "undecided":
            break
        outcome = {**run(x0, f * T), "horizon_extended": f * T}
    return outcome
