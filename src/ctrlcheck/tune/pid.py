"""Performance tuning of PD / PID / hyperbolic-PID gains on the nonlinear sampled loop.

The objective (a weighted sum of indices, `ctrlcheck.tune.objective`) is measured on
the simulation of the spec's task as the hardware runs it (`simulate_gains`: zero-order
hold, saturation, Coulomb and static friction), worst over the vertices of the
parameters' ``range:`` box with ``robust``. It is minimized subject to

* the certified tuning conditions of `ctrlcheck.verify.pid_conditions.check_pid` that
  apply to the law (``constraints="certified"``; for the hyperbolic PID, Pérez Méndez
  2022 proves none, so only the gains, α and the linearization are required), or the
  local stability of the closed loop linearized at q_d only (``constraints="local"``);
* the peak command within the effort limits at every sample, max_k |u_cmd,j,k| <= u_max,j;
* diagonal positive gains (the search space).

The search is scipy's differential evolution (fixed seed, a population evaluated per
batch of simulations) followed by a Nelder-Mead polish, both on log10 of the gains.
Constraints enter as a penalty that ranks every feasible point before every infeasible
one. The region-of-attraction condition (``task_in_region``), the expensive one, is
evaluated only for a point that would become the best so far, so the best point
returned has passed every condition.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import differential_evolution, minimize
from scipy.stats import qmc

from ctrlcheck.errors import SpecError, SynthesisError
from ctrlcheck.model import Plant
from ctrlcheck.simulate import GainBatchResult, Status, prepare, simulate_gains
from ctrlcheck.simulate.core import DEFAULT_MAX_STEP, DEFAULT_TOL
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import PD, PID, PIDTanh
from ctrlcheck.tune.objective import INDICES, Objective
from ctrlcheck.tune.results import (
    ConstraintMode,
    Evaluation,
    Kind,
    PerformanceDesign,
    gains_fields,
    is_constraint,
    rounded,
)
from ctrlcheck.verify.pid_conditions import (
    Constants,
    Gains,
    StepTask,
    check_pid,
    controller_gains,
    model_constants,
    step_task,
)
from ctrlcheck.verify.result import CheckResult, Verdict

Array = NDArray[np.float64]

#: checks that need the step (expensive or covered by the simulation during the search)
_TASK_CHECKS = {"task_in_region", "initial_torque"}
_INFEASIBLE = 1e6
_FAILED_RUN = 1e8
MAX_VERTICES = 256
#: integration tolerance of the search (rad); the result is re-simulated at the default 1e-6
SEARCH_TOL = 1e-4
#: relative margin every constraint keeps during the search, so that the gains rounded to
#: the 6 digits ``--write`` stores and re-simulated at the finer tolerance still satisfy it
MARGIN_REL = 1e-3


def _template(spec: Spec, plant: Plant, kind: Kind, name: str) -> PD | PID | PIDTanh:
    """Return the spec's controller ``name`` if it has this kind, else a default one."""
    c = spec.model.controllers.get(name)
    if c is not None and c.kind == kind:
        assert isinstance(c, PD | PID | PIDTanh)
        return c
    h: Any = None
    for other in spec.model.controllers.values():
        if isinstance(other, PD | PID | PIDTanh) and other.sample_time is not None:
            h = other.sample_time
            break
    one: list[Any] = [1.0] * plant.n
    if kind == "pd":
        return PD(kind="pd", Kp=one, Kv=one, sample_time=h)
    if kind == "pid":
        return PID(kind="pid", Kp=one, Kv=one, Ki=one, sample_time=h)
    return PIDTanh(kind="pid_tanh", Kp=one, Kv=one, Ki=one, sample_time=h)


_CONSTANTS: dict[tuple[str, tuple[float, ...]], Constants] = {}


def _constants(plant: Plant) -> Constants:
    """`model_constants`, computed once per model (the Pareto runs reuse them)."""
    key = (plant.name, tuple(float(v) for v in plant.parameter_vector))
    if key not in _CONSTANTS:
        _CONSTANTS[key] = model_constants(plant)
    return _CONSTANTS[key]


def vertices(spec: Spec, plant: Plant) -> tuple[dict[str, float], ...]:
    """Every corner of the box of the base parameters' ``range:`` (sorted by name).

    Parameters
    ----------
    spec, plant
        The spec and its derived model.

    Returns
    -------
    tuple of dict
        One {parameter: value} per vertex.

    Raises
    ------
    SpecError
        The spec declares no range for a base parameter.
    SynthesisError
        More than `MAX_VERTICES` vertices.
    """
    base = {str(s) for s in plant.symbolic.params}
    rng = {k: v for k, v in sorted(spec.ranges.items()) if k in base}
    if not rng:
        raise SpecError.single(str(spec.path), ("parameters",),
                               "robust tuning needs parameter ranges; declare some as "
                               "`name: {value: ..., range: [lo, hi]}`")
    if 2 ** len(rng) > MAX_VERTICES:
        raise SynthesisError(f"robust tuning: {len(rng)} uncertain parameters give "
                             f"{2 ** len(rng)} vertices (at most {MAX_VERTICES})")
    names = list(rng)
    return tuple({k: float(v) for k, v in zip(names, combo, strict=True)}
                 for combo in itertools.product(*(rng[k] for k in names)))


class _Problem:
    """Search space, simulation and constraints of one tuning run."""

    def __init__(self, spec: Spec, plant: Plant, *, kind: Kind, controller: str,
                 objective: Objective, constraints: ConstraintMode, robust: bool,
                 threads: int | None, effort_cap: float = 1.0,
                 friction_scale: Sequence[float] = (1.0,)) -> None:
        self.effort_cap = effort_cap
        self.tol = SEARCH_TOL
        # the search starts the step halving at one RK4 step per sample
        self.max_step = math.inf
        fr = plant.friction
        dry = np.concatenate([np.abs(fr["coulomb"]), np.nan_to_num(np.abs(fr["static"]))])
        # without Coulomb or static friction the scaled cases are the nominal one
        self.friction_scale = tuple(float(f) for f in friction_scale) if np.any(dry > 0) \
            else (1.0,)
        self.spec, self.plant, self.kind, self.name = spec, plant, kind, controller
        self.objective, self.constraints = objective, constraints
        self.template = _template(spec, plant, kind, controller)
        self.prepared = prepare(plant, spec, self.template)
        self.gc = bool(self.template.gravity_compensation)
        self.vertices: tuple[dict[str, float], ...] = vertices(spec, plant) if robust else ()
        self.threads = threads
        task = step_task(spec, plant.coordinates)
        if task is None:
            raise SpecError.single(str(spec.path), ("task",),
                                   "performance tuning needs a set-point `task:` (initial, "
                                   "constant target, duration)")
        self.task: StepTask = task
        self.step = task.q_d - task.q0
        n = plant.n
        needs = kind == "pid" or not self.gc
        self.constants: Constants = (_constants(plant) if needs else
                                     Constants.unavailable("not needed"))
        lim = np.asarray(plant.input_limits, float)
        self.limits = lim
        spec_kp = np.ones(n)
        c = spec.model.controllers.get(controller)
        if isinstance(c, PD | PID | PIDTanh) and c.kind == kind:
            spec_kp = np.diag(controller_gains(spec, controller, n).Kp)
        # the command at t = 0 is Kp q̃(0) (+ g): Kp above limit/|step| starts saturated
        e0 = np.maximum(np.abs(self.step), 0.1)
        hi = np.where(np.isfinite(lim), lim / (1.0 if kind == "pid_tanh" else e0),
                      100 * np.maximum(spec_kp, 1.0))
        self.kp_hi = hi
        lo_parts = [hi / 1e3, hi / 1e4]
        hi_parts = [hi, hi]
        self.labels = [f"Kp_{c}" for c in plant.coordinates] + \
            [f"Kv_{c}" for c in plant.coordinates]
        if kind != "pd":
            lo_parts.append(hi / 1e4)
            hi_parts.append(10 * hi)
            self.labels += [f"Ki_{c}" for c in plant.coordinates]
        lo = np.concatenate(lo_parts)
        up = np.concatenate(hi_parts)
        if kind == "pid_tanh":
            lo, up = np.append(lo, 0.5), np.append(up, 50.0)
            self.labels.append("alpha")
        self.lo, self.up = np.log10(lo), np.log10(up)
        self.evaluations = 0
        self.simulate_s = 0.0
        self.substeps: int | None = None
        self.best_f = math.inf
        self.best: Evaluation | None = None
        self.archive: list[tuple[dict[str, float], bool]] = []
        self.lazy = True
        self.pending: list[Evaluation] = []
        self.meta: GainBatchResult | None = None

    # --- gains ------------------------------------------------------------------------
    def gains_of(self, x: Array) -> Gains:
        n = self.plant.n
        v = 10.0 ** np.asarray(x, float)
        Kp, Kv = np.diag(v[:n]), np.diag(v[n:2 * n])
        Ki = np.diag(v[2 * n:3 * n]) if self.kind != "pd" else None
        alpha = float(v[3 * n]) if self.kind == "pid_tanh" else None
        return Gains(self.name, self.kind, Kp, Kv, Ki, alpha, None, self.gc)

    @staticmethod
    def x_of(g: Gains) -> Array:
        parts = [np.diag(g.Kp), np.diag(g.Kv)]
        if g.Ki is not None:
            parts.append(np.diag(g.Ki))
        if g.alpha is not None:
            parts.append(np.array([g.alpha]))
        return np.log10(np.concatenate(parts))

    # --- conditions --------------------------------------------------------------------
    def _applies(self, check_id: str) -> bool:
        return is_constraint(self.kind, self.constraints, check_id)

    def conditions(self, g: Gains, *, full: bool) -> tuple[list[CheckResult], float]:
        res = check_pid(self.plant, g, self.constants, task=self.task if full else None)
        viol = 0.0
        for r in res:
            if not self._applies(r.check_id):
                continue
            if not full and r.check_id.rsplit(".", 1)[-1] in _TASK_CHECKS:
                continue
            m = r.margin if r.margin is not None and math.isfinite(r.margin) else -1.0
            scale = max(abs(r.bound) if math.isfinite(r.bound) else 0.0,
                        abs(r.measured) if math.isfinite(r.measured) else 0.0, 1e-9)
            if r.verdict is Verdict.PASS:
                if math.isinf(r.margin) or m >= MARGIN_REL * scale - 1e-15:
                    continue
                # passing, but too close to the bound: rounding the gains to the digits
                # written, or the finer re-simulation, could flip it
                viol += MARGIN_REL - m / scale
                continue
            viol += max(1e-6, -m / scale)
        return res, viol

    # --- simulation and indices -------------------------------------------------------
    def indices(self, res: GainBatchResult) -> list[tuple[dict[str, float], dict[str, list[float]],
                                                           bool]]:
        S = res.param_count
        T = res.duration
        band = 0.02 * np.abs(self.step)
        has_step = np.abs(self.step) > 0
        lim = self.limits
        out = []
        for gi in range(res.gain_count):
            rows = slice(gi * S, (gi + 1) * S)
            ok = all(s is Status.OK for s in res.status[rows])
            ts = res.settling_time[rows].copy()
            sse = np.abs(res.steady_state_error[rows])
            not_settled = has_step[None, :] & ~np.isfinite(ts)
            ts = np.where(not_settled,
                          T * (1 + sse / np.where(band > 0, band, 1.0)), ts)
            ts = np.where(has_step[None, :], ts, 0.0)
            os_ = np.where(has_step[None, :], np.nan_to_num(res.overshoot[rows]), 0.0)
            cmd = res.peak_command[rows]
            ratio = np.where(np.isfinite(lim), cmd / np.where(np.isfinite(lim), lim, 1.0), cmd)
            per = {"settling": ts.max(axis=0).tolist(), "overshoot": os_.max(axis=0).tolist(),
                   "sse": sse.max(axis=0).tolist(), "effort": ratio.max(axis=0).tolist(),
                   "peak_command": cmd.max(axis=0).tolist(),
                   "peak_effort": res.peak_effort[rows].max(axis=0).tolist()}
            vals = {"l2": float(np.max(res.l2_rad[rows])), "settling": float(ts.max()),
                    "overshoot": float(os_.max()), "sse": float(sse.max()),
                    "effort": float(ratio.max()), "itae": float(np.max(res.itae[rows]))}
            ok = ok and all(math.isfinite(v) for v in vals.values())
            out.append((vals, per, ok))
        return out

    def simulate(self, gains: Sequence[Gains]) -> GainBatchResult:
        mats = []
        for g in gains:
            d: dict[str, Any] = {"Kp": g.Kp, "Kv": g.Kv}
            if g.Ki is not None:
                d["Ki"] = g.Ki
            if g.alpha is not None:
                d["alpha"] = g.alpha
            mats.append(d)
        res = simulate_gains(self.plant, self.spec, self.template, mats, tol=self.tol,
                             max_step=self.max_step,
                             params=list(self.vertices) or None,
                             friction_scale=self.friction_scale, substeps=self.substeps,
                             prepared=self.prepared,
                             threads=self.threads)
        self.substeps = res.substeps
        self.meta = res
        self.simulate_s += res.simulate_s
        self.evaluations += len(gains)
        return res

    def evaluate(self, gains: Sequence[Gains], *, full: bool = False,
                 track: bool = True) -> list[Evaluation]:
        res = self.simulate(gains)
        out: list[Evaluation] = []
        for g, (vals, per, ok) in zip(gains, self.indices(res), strict=True):
            conds, viol = self.conditions(g, full=full)
            viol += self._effort_violation(vals["effort"])
            f = float(self.objective.value({k: np.array(vals[k]) for k in INDICES}))
            out.append(Evaluation(g, vals, per, f, tuple(conds), viol, ok))
        if track:
            self._track(out)
        return out

    def _effort_violation(self, effort: float) -> float:
        if not np.isfinite(self.limits).any() and self.effort_cap >= 1.0:
            return 0.0
        return max(0.0, effort - self.effort_cap * (1 - MARGIN_REL))

    def penalized(self, e: Evaluation) -> float:
        if not e.ok or not math.isfinite(e.objective):
            return _FAILED_RUN
        if e.violation > 0:
            return _INFEASIBLE * (1.0 + e.violation)
        return e.objective

    def _track(self, evs: list[Evaluation]) -> None:
        """Check the task conditions of points that would become the best (lazily)."""
        for e in evs:
            self.archive.append(({**e.indices}, e.feasible))
        order = sorted(range(len(evs)), key=lambda i: self.penalized(evs[i]))
        for i in order:
            e = evs[i]
            if not e.feasible or e.objective >= self.best_f:
                break
            if not self.lazy:
                # polish: many small improvements; checked once at the end (`settle`)
                self.pending.append(e)
                break
            conds, viol = self.conditions(e.gains, full=True)
            viol += self._effort_violation(e.indices["effort"])
            full = Evaluation(e.gains, e.indices, e.per_coordinate, e.objective, tuple(conds),
                              viol, e.ok)
            evs[i] = full
            if full.feasible:
                self.best_f, self.best = e.objective, full
                break

    def settle(self) -> None:
        """Full check of the polish's improvements, best first, until one passes."""
        for e in sorted(self.pending, key=lambda e: e.objective):
            if e.objective >= self.best_f:
                break
            conds, viol = self.conditions(e.gains, full=True)
            viol += self._effort_violation(e.indices["effort"])
            if viol == 0.0:
                self.best_f = e.objective
                self.best = Evaluation(e.gains, e.indices, e.per_coordinate, e.objective,
                                       tuple(conds), viol, e.ok)
                break
        self.pending = []

    def values(self, X: Array) -> Array:
        """Penalized objective of each column of X (D x S), as scipy's vectorized DE wants."""
        X = np.atleast_2d(np.asarray(X, float))
        if X.shape[0] != len(self.lo):
            X = X.T
        gains = [self.gains_of(X[:, j]) for j in range(X.shape[1])]
        evs = self.evaluate(gains)
        return np.array([self.penalized(e) for e in evs])


def tune_performance(spec: Spec, plant: Plant, *, kind: Kind, objective: Objective,
                     controller: str | None = None, constraints: ConstraintMode = "certified",
                     robust: bool = False, seed: int = 0, maxiter: int = 60,
                     popsize: int = 10, polish: bool = True, threads: int | None = None,
                     effort_cap: float = 1.0, friction_scale: Sequence[float] = (1.0, 0.75),
                     start: Sequence[Gains] = (),
                     progress: Callable[[int, int], None] | None = None) -> PerformanceDesign:
    """Minimize ``objective`` over diagonal positive gains subject to the certified conditions.

    Parameters
    ----------
    spec, plant
        The spec (its ``task:`` is the step) and its derived model.
    kind
        ``pd``, ``pid`` (Pérez Méndez 2022, eq. (3.43)) or ``pid_tanh`` (eq. (3.57)).
    objective
        `ctrlcheck.tune.objective.parse_objective` output.
    controller
        Name of the spec's controller whose structure (gravity compensation,
        anti-windup, sample time) is kept and whose gains are the baseline
        (default: ``kind``).
    constraints
        ``certified``: every condition of `check_pid` that applies to the law;
        ``local``: gains positive definite and the linearization at q_d Hurwitz.
    robust
        Objective and simulated constraints worst over the vertices of the
        parameters' ``range:`` box.
    seed, maxiter, popsize
        Differential evolution settings (scipy.optimize.differential_evolution).
    polish
        Refine the best point with Nelder-Mead.
    friction_scale
        Each run is repeated with the Coulomb and static friction scaled by these
        factors and the worst case counts: where stiction stops a joint depends on the
        friction level, so the optimizer cannot tune the gains to make a weak loop stop
        exactly at q_d by coincidence (it must reach it by integral action).
    effort_cap
        Largest admissible peak command over its limit (1: the limits themselves;
        the ε of the ε-constraint runs of `ctrlcheck.tune.pareto`).
    start
        Gain sets added to the initial population (e.g. a neighbouring ε-run's optimum).
    progress
        Called as ``progress(done, total)`` after each generation.

    Returns
    -------
    PerformanceDesign
        The best feasible gains (``best.feasible`` is False when none was found).
    """
    t0 = time.perf_counter()
    name = controller or kind
    prob = _Problem(spec, plant, kind=kind, controller=name, objective=objective,
                    constraints=constraints, robust=robust, threads=threads,
                    effort_cap=effort_cap, friction_scale=friction_scale)
    baseline = None
    c = spec.model.controllers.get(name)
    if isinstance(c, PD | PID | PIDTanh) and c.kind == kind:
        g0 = controller_gains(spec, name, plant.n)
        baseline = prob.evaluate([g0], full=True, track=False)[0]
    else:
        # substeps from the middle of the box (else from the spec's gains), nominal plant
        prob.simulate([prob.gains_of(0.5 * (prob.lo + prob.up))])
    total = maxiter + (1 if polish else 0)
    gen = [0]

    def cb(*_a: Any, **_k: Any) -> None:
        gen[0] += 1
        if progress is not None:
            progress(gen[0], total)

    x_de = _search(prob, baseline, seed=seed, maxiter=maxiter, popsize=popsize, callback=cb,
                   start=start)
    if polish:
        _polish(prob, x_de)
        if progress is not None:
            progress(total, total)
    g = prob.best.gains if prob.best is not None else prob.gains_of(x_de)
    baseline, best = _final(prob, baseline, g)
    return _design(prob, best, baseline, seed=seed, generations=gen[0],
                   wall_s=time.perf_counter() - t0)


def _design(prob: _Problem, best: Evaluation, baseline: Evaluation | None, *, seed: int,
            generations: int, wall_s: float) -> PerformanceDesign:
    """Assemble the `PerformanceDesign` of a finished run."""
    return PerformanceDesign(
        kind=prob.kind, controller=prob.name, objective=prob.objective,
        constraints=prob.constraints, robust=bool(prob.vertices), seed=seed, best=best,
        baseline=baseline, vertices=prob.vertices, friction_scale=prob.friction_scale,
        evaluations=prob.evaluations, generations=generations, wall_s=wall_s,
        simulate_s=prob.simulate_s, substeps=int(prob.substeps or 0),
        sample_time=prob.meta.sample_time if prob.meta else math.nan,
        duration=prob.meta.duration if prob.meta else math.nan,
        bounds={lab: ([float(10 ** lo)], [float(10 ** up)])
                for lab, lo, up in zip(prob.labels, prob.lo, prob.up, strict=True)},
        archive=tuple(prob.archive))


def _search(prob: _Problem, baseline: Evaluation | None, *, seed: int, maxiter: int,
            popsize: int, callback: Callable[..., None], start: Sequence[Gains] = ()) -> Array:
    """Differential evolution from a seeded Latin hypercube; returns its best x.

    The spec's gains are one member of the initial population: when the certified
    region is thin, the search starts from a point inside it.
    """
    bounds = list(zip(prob.lo, prob.up, strict=True))
    D = len(bounds)
    size = max(5, popsize * D)
    init = qmc.LatinHypercube(d=D, seed=seed).random(size)
    init = prob.lo + init * (prob.up - prob.lo)
    if baseline is not None:
        init[0] = np.clip(prob.x_of(baseline.gains), prob.lo, prob.up)
    for i, g in enumerate(start[:size - 1]):
        init[i + 1] = np.clip(prob.x_of(g), prob.lo, prob.up)
    res = differential_evolution(prob.values, bounds, seed=seed, maxiter=maxiter,
                                 popsize=popsize, tol=1e-3, mutation=(0.5, 1.0),
                                 recombination=0.7, init=init, polish=False,
                                 updating="deferred", vectorized=True, callback=callback)
    return np.asarray(res.x, dtype=float)


def _polish(prob: _Problem, x_de: Array) -> None:
    """Nelder-Mead from the best feasible point (else DE's); improvements checked at the end."""
    x0 = prob.x_of(prob.best.gains) if prob.best is not None else x_de
    bounds = list(zip(prob.lo, prob.up, strict=True))

    def f1(x: Array) -> float:
        x = np.clip(x, prob.lo, prob.up)
        return float(prob.values(x.reshape(-1, 1))[0])

    prob.lazy = False
    minimize(f1, x0, method="Nelder-Mead", bounds=bounds,
             options={"maxfev": 30 * len(x0), "xatol": 1e-3, "fatol": 1e-4})
    prob.settle()


def _final(prob: _Problem, baseline: Evaluation | None, g: Gains
           ) -> tuple[Evaluation | None, Evaluation]:
    """Baseline and result re-simulated at the default tolerance, every condition re-checked.

    Each with the substeps chosen for its own gains; the result as rounded to the
    digits ``--write`` stores.
    """
    prob.tol, prob.max_step = DEFAULT_TOL, DEFAULT_MAX_STEP
    if baseline is not None:
        prob.substeps = None
        baseline = prob.evaluate([baseline.gains], full=True, track=False)[0]
    prob.substeps = None
    best = prob.evaluate([rounded(g)], full=True, track=False)[0]
    return baseline, best


__all__ = ["ConstraintMode", "Evaluation", "Kind", "PerformanceDesign", "gains_fields",
           "rounded", "tune_performance", "vertices"]

