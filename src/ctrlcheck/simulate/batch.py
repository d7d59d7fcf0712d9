"""`simulate_batch`: the same closed loop for many sampled plant parameters.

Each sample is one call of the compiled `_kernel.run` (which releases the GIL),
spread over a thread pool; each run's trajectory lives only until its indices are
computed, so a thousand 10 s runs at 1 kHz need the memory of a few. The controller keeps its
nominal model (its gravity compensation does not know the sampled plant); the
RK4 substeps are those the step-halving search picks for the nominal plant.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import SimulationError
from ctrlcheck.model import Plant
from ctrlcheck.simulate.codes import LawRecord, Stat, run_kernel
from ctrlcheck.simulate.core import (
    DEFAULT_MAX_STEP,
    DEFAULT_TOL,
    FrictionMode,
    Setup,
    friction_arrays,
    integrate,
    prepare,
)
from ctrlcheck.simulate.laws import AnyController, Law
from ctrlcheck.simulate.metrics import FALLEN_TILT, RAD2DEG
from ctrlcheck.simulate.trajectory import Measurement, Status, status_of
from ctrlcheck.spec import Spec

Array = NDArray[np.float64]


@dataclass(frozen=True)
class BatchResult:
    """Indices of every sampled run (rows follow ``samples``).

    Attributes
    ----------
    parameters, samples
        The sampled parameters' names and values (runs × parameters).
    coordinates, inputs
        Names of the columns of the per-coordinate and per-input indices.
    l2_rad, settling_time, overshoot, steady_state_error
        Tracking indices per run (see `ctrlcheck.simulate.Metrics`).
    peak_effort, rms_effort, time_in_saturation
        Effort indices per run and input.
    peak_tilt_deg
        Largest tilt of the unactuated coordinates (None if fully actuated).
    final_state
        (q(T), q̇(T)) per run.
    status
        How each run ended.
    constraint_residual
        Largest |γ(ρ)| per run.
    sample_time, substeps
        Controller period (s) and RK4 substeps per period of every run.
    simulate_s
        Wall time of all runs (s).
    """

    parameters: tuple[str, ...]
    samples: Array
    coordinates: tuple[str, ...]
    inputs: tuple[str, ...]
    l2_rad: Array
    settling_time: Array
    overshoot: Array
    steady_state_error: Array
    peak_effort: Array
    rms_effort: Array
    time_in_saturation: Array
    peak_tilt_deg: Array | None
    final_state: Array
    status: tuple[Status, ...]
    constraint_residual: Array
    sample_time: float
    substeps: int
    simulate_s: float

    @property
    def count(self) -> int:
        """Number of runs."""
        return len(self.l2_rad)

    @property
    def stayed_up(self) -> NDArray[np.bool_] | None:
        """Per run: the pendulum's tilt stayed below 90° (None for fully actuated plants)."""
        if self.peak_tilt_deg is None:
            return None
        return self.peak_tilt_deg < FALLEN_TILT * RAD2DEG

    def summary(self) -> dict[str, Any]:
        """Worst case and spread of each index (JSON-ready)."""
        def stats(a: Array) -> dict[str, float | None]:
            a = np.asarray(a, float)
            ok = a[np.isfinite(a)]
            if ok.size == 0:
                return {"min": None, "median": None, "max": None, "not_finite": int(a.size)}
            return {"min": float(ok.min()), "median": float(np.median(ok)),
                    "max": float(ok.max()), "not_finite": int(a.size - ok.size)}

        out: dict[str, Any] = {
            "count": self.count, "parameters": list(self.parameters),
            "ok": sum(s is Status.OK for s in self.status),
            "l2_rad": stats(self.l2_rad),
            "settling_time": {c: stats(self.settling_time[:, i])
                              for i, c in enumerate(self.coordinates)},
            "overshoot": {c: stats(self.overshoot[:, i]) for i, c in enumerate(self.coordinates)},
            "peak_effort": {u: stats(self.peak_effort[:, j]) for j, u in enumerate(self.inputs)},
            "timing": {"simulate_s": self.simulate_s},
        }
        if self.peak_tilt_deg is not None:
            up = self.stayed_up
            assert up is not None
            out["peak_tilt_deg"] = stats(self.peak_tilt_deg)
            out["stayed_up"] = int(up.sum())
        return out


def _base_parameters(plant: Plant) -> set[str]:
    """Return the names a sample may set.

    The symbolic model's base parameters, or a rigid-body plant's ``params`` (the model
    stage rebuilds its chain in ``with_params``).
    """
    sym = getattr(plant, "symbolic", None)
    if sym is not None:
        return {str(s) for s in sym.params}
    return set(getattr(plant, "params", {}) or {})


def sample_parameters(plant: Plant, spec: Spec, *, count: int, seed: int = 0,
                      ranges: Mapping[str, tuple[float, float]] | None = None
                      ) -> tuple[tuple[str, ...], Array]:
    """Uniform samples of the base parameters over their ranges (the spec's by default).

    Parameters
    ----------
    plant, spec
        The plant and its spec.
    count, seed
        Number of samples and the seed of the random generator.
    ranges
        (low, high) per parameter name; default: the spec's ranges of base parameters.

    Returns
    -------
    tuple
        The parameter names (sorted) and the (count × parameters) samples.

    Raises
    ------
    SimulationError
        No ranges, or names that are not base parameters of the plant.
    """
    base = _base_parameters(plant)
    rng_map = dict(ranges) if ranges is not None else {k: v for k, v in spec.ranges.items()
                                                        if k in base}
    if not rng_map:
        raise SimulationError(f"{spec.path}: no parameter ranges to sample; declare some as "
                         "`name: {value: ..., range: [lo, hi]}` or pass ranges=")
    unknown = set(rng_map) - base
    if unknown:
        raise SimulationError(f"not base parameters of {plant.name}: {sorted(unknown)}")
    names = tuple(sorted(rng_map))
    rng = np.random.default_rng(seed)
    lo = np.array([rng_map[k][0] for k in names], float)
    hi = np.array([rng_map[k][1] for k in names], float)
    return names, lo + (hi - lo) * rng.random((count, len(names)))


_KEYS_N = ("ts", "os", "sse")
_KEYS_U = ("peak", "rms", "sat", "cmd")


def _new_outputs(B: int, n: int, mu: int) -> dict[str, Array]:
    """Allocate the per-run index arrays of B runs (filled by `_run_all`)."""
    out: dict[str, Array] = {k: np.zeros((B, n)) for k in _KEYS_N}
    out.update({k: np.zeros((B, mu)) for k in _KEYS_U})
    out.update({"l2": np.zeros((B, 1)), "tilt": np.zeros((B, 2)), "itae": np.zeros(B),
                "status": np.zeros(B, dtype=np.int64), "final": np.zeros((B, 2 * n)),
                "stats": np.zeros((B, 6))})
    return out


def _parameter_rows(plant: Plant, setup: Setup, psets: Sequence[Mapping[str, float]]
                    ) -> Array:
    """Build the kernel's parameter array of each parameter set (nominal values elsewhere)."""
    if setup.mod.route == "chain":
        # a rigid-body tree: each parameter set is its plant packed (`rigidbody.pack_plant`)
        from ctrlcheck.simulate.rigidbody import pack_plant

        if not any(psets):  # the nominal plant only: pack it once
            return np.tile(pack_plant(plant), (len(psets), 1)).reshape(len(psets), -1)
        return np.array([pack_plant(plant.with_params(**{k: float(v) for k, v in ps.items()}))
                         for ps in psets]).reshape(len(psets), -1)
    order = [str(s) for s in plant.symbolic.params]
    P = np.tile(setup.p, (len(psets), 1))
    for r, ps in enumerate(psets):
        for k, v in ps.items():
            if k not in order:
                raise SimulationError(f"params: {k!r} is not a base parameter of {plant.name}")
            P[r, order.index(k)] = float(v)
    return P


@dataclass(frozen=True)
class _Runs:
    """What varies between the runs of a batch: row ``g * S + s`` is law g on plant s."""

    laws: list[LawRecord]
    P: Array
    frictions: list[tuple[Array, Array, Array]]
    limits: list[Array]
    #: optional (runs × 2n) initial states, one per run
    x0: Array | None = None


def _runs(plant: Plant, setup: Setup, laws: list[LawRecord],
          psets: Sequence[Mapping[str, float]], fscale: Sequence[float] | None = None,
          x0: Array | None = None) -> _Runs:
    """Collect parameter rows, friction (Coulomb and static scaled) and effort limits."""
    P = _parameter_rows(plant, setup, psets)
    n_all, mu = len(plant.all_coordinates), max(plant.m, 1)
    frictions, limits = [], []
    for s in range(len(P)):
        p = np.ascontiguousarray(P[s])
        visc, coul, stat = friction_arrays(setup.mod, p, n_all, setup.fmode)
        if fscale is not None:
            coul, stat = coul * fscale[s], stat * fscale[s]
        frictions.append((visc, coul, stat))
        lim = np.zeros(mu)
        setup.mod.limits_all(p, lim)
        limits.append(lim)
    return _Runs(laws, P, frictions, limits, x0)


def _run_all(setup: Setup, runs: _Runs, substeps: int, out: dict[str, Array], *,
             threads: int | None, commands: bool = False) -> float:
    """Every run of ``runs`` (the one inner loop of the batches); returns the wall time.

    Each run's trajectory lives only until its indices are in ``out``; ``commands`` adds
    the peak command and the ITAE (`simulate_gains`).
    """
    mod, n, h = setup.mod, len(setup.q0), setup.h
    S = len(runs.P)
    B = len(runs.laws) * S
    base = setup.records(substeps)
    t = np.arange(setup.nsamp + 1) * h

    def one(b: int) -> None:
        g, s = divmod(b, S)
        p = np.ascontiguousarray(runs.P[s])
        visc, coul, stat = runs.frictions[s]
        lim = runs.limits[s]
        task = base.task
        if runs.x0 is not None:
            q0 = np.ascontiguousarray(runs.x0[b, :n])
            task = task._replace(q0=q0, qd0=np.ascontiguousarray(runs.x0[b, n:]), rho0=q0)
        res, _ = run_kernel(mod, base._replace(
            task=task, law=runs.laws[g], plant=base.plant._replace(
                p=p, visc=visc, coul=coul, stat=stat, lim=lim)))
        stats = res.stats
        k = int(stats[Stat.SAMPLES]) + 1
        e = np.zeros((k, n))
        mod.errors(res.q, setup.qref, k, e)
        if k >= 2:
            mod.indices(h, e, res.u, res.u_cmd, lim, setup.unactuated, k, out["l2"][b],
                        out["ts"][b], out["os"][b], out["sse"][b], out["peak"][b],
                        out["rms"][b], out["sat"][b], out["tilt"][b])
            if commands:
                out["cmd"][b] = np.abs(res.u_cmd[:k - 1]).max(axis=0)
                w = t[:k, None] * np.abs(e)
                out["itae"][b] = float(np.sum(0.5 * h * (w[1:] + w[:-1])))
        else:
            out["l2"][b] = math.nan
            out["itae"][b] = math.nan
        out["status"][b] = int(stats[Stat.STATUS])
        out["final"][b, :n] = res.q[k - 1]
        out["final"][b, n:] = res.qd[k - 1]
        out["stats"][b] = stats

    t0 = time.perf_counter()
    # the compiled run releases the GIL (nogil), so threads run samples in parallel
    workers = max(1, min(B, os.cpu_count() or 1)) if threads is None else threads
    if workers == 1 or B == 1:
        for b in range(B):
            one(b)
    else:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            list(pool.map(one, range(B)))
    return time.perf_counter() - t0


def _sampled_values(plant: Plant, spec: Spec, samples: Mapping[str, Sequence[float]] | None,
                    count: int, seed: int, ranges: Mapping[str, tuple[float, float]] | None
                    ) -> tuple[tuple[str, ...], Array]:
    """Return names and values (runs × parameters) of the batch's parameter samples."""
    if samples is None:
        return sample_parameters(plant, spec, count=count, seed=seed, ranges=ranges)
    if not samples:  # ``samples={}``: ``count`` runs of the nominal plant
        return (), np.zeros((count, 0))
    names = tuple(samples)
    unknown = set(names) - _base_parameters(plant)
    if unknown:
        raise SimulationError(f"samples: not base parameters of {plant.name}: "
                              f"{sorted(unknown)}")
    cols = [np.asarray(samples[k], float) for k in names]
    if len({len(c) for c in cols}) != 1:
        raise SimulationError("samples: every parameter needs the same number of values")
    return names, np.column_stack(cols)


def _initial_states(plant: Plant, initial_states: Array | None, B: int) -> Array | None:
    """Check the per-run (q(0), q̇(0)) array."""
    if initial_states is None:
        return None
    x0 = np.asarray(initial_states, float)
    n = plant.n
    if x0.shape != (B, 2 * n):
        raise SimulationError(f"initial_states: expected shape {(B, 2 * n)}, found "
                              f"{x0.shape}")
    if plant.constrained:
        raise SimulationError(f"{plant.name}: per-run initial states need an unconstrained "
                              "plant (a constrained one solves its dependent coordinates first)")
    return x0


def simulate_batch(plant: Plant, spec: Spec, controller: str | AnyController | None, *,
                   count: int = 1000, seed: int = 0,
                   ranges: Mapping[str, tuple[float, float]] | None = None,
                   samples: Mapping[str, Sequence[float]] | None = None,
                   duration: float | None = None, initial: Mapping[str, Any] | None = None,
                   target: Mapping[str, Any] | None = None, sample_time: float | None = None,
                   substeps: int | None = None, tol: float = DEFAULT_TOL,
                   friction: FrictionMode = "full", measurement: Measurement | None = None,
                   threads: int | None = None,
                   initial_states: Array | None = None) -> BatchResult:
    """Simulate the task for many values of the plant's parameters.

    Parameters
    ----------
    plant, spec, controller
        As in `ctrlcheck.simulate.simulate`.
    count, seed, ranges
        ``count`` uniform samples over ``ranges`` (default: the spec's parameter ranges)
        drawn with ``seed``, unless ``samples`` is given.
    samples
        Explicit values per parameter name (equal lengths); ``{}``: ``count`` runs of the
        nominal plant (with ``initial_states``, one per start).
    duration, initial, target, sample_time, friction, measurement
        As in `ctrlcheck.simulate.simulate`.
    substeps, tol
        RK4 substeps per period (default: the step-halving search on the nominal plant,
        to ``tol``).
    threads
        Worker threads (default: one per CPU); the compiled runs release the GIL.
    initial_states
        Optional (samples × 2n) array of (q(0), q̇(0)) per run, in the order of
        ``plant.coordinates`` (unconstrained plants only); default: the task's.

    Returns
    -------
    BatchResult
        The indices of every run.

    Raises
    ------
    SimulationError
        Unknown parameters, unequal sample lengths or badly shaped initial states.
    """
    names, values = _sampled_values(plant, spec, samples, count, seed, ranges)
    setup = prepare(plant, spec, controller, duration=duration, initial=initial, target=target,
                    sample_time=sample_time, friction=friction, measurement=measurement)
    if substeps is None:
        _, substeps, _, _ = integrate(setup, substeps=None, max_step=DEFAULT_MAX_STEP, tol=tol,
                                      estimate_error=False)
    B, n, m = len(values), plant.n, plant.m
    x0 = _initial_states(plant, initial_states, B)
    psets = [{k: float(v) for k, v in zip(names, row, strict=True)} for row in values]
    runs = _runs(plant, setup, [setup.law.record()], psets, x0=x0)
    out = _new_outputs(B, n, max(m, 1))
    wall = _run_all(setup, runs, substeps, out, threads=threads)
    under = bool(np.any(setup.unactuated))
    return BatchResult(
        parameters=names, samples=values, coordinates=plant.coordinates, inputs=plant.inputs,
        l2_rad=out["l2"][:, 0], settling_time=out["ts"], overshoot=out["os"],
        steady_state_error=out["sse"], peak_effort=out["peak"][:, :m],
        rms_effort=out["rms"][:, :m], time_in_saturation=out["sat"][:, :m],
        peak_tilt_deg=out["tilt"][:, 0] * RAD2DEG if under else None,
        final_state=out["final"], status=tuple(status_of(s) for s in out["status"]),
        constraint_residual=out["stats"][:, 0], sample_time=setup.h, substeps=substeps,
        simulate_s=wall)


@dataclass(frozen=True)
class GainBatchResult:
    """Indices of runs of one task for many controller gains (and plant parameter values).

    Row ``g * len(params) + s`` is gain set ``g`` on parameter set ``s``.

    Attributes
    ----------
    coordinates, inputs
        Names of the columns of the per-coordinate and per-input indices.
    gain_count, param_count
        Numbers of gain sets and of parameter sets (with friction factors).
    l2_rad, settling_time, overshoot, steady_state_error, peak_effort
        Indices per run (see `ctrlcheck.simulate.Metrics`).
    peak_command
        max_k |u_cmd,k| per run and input (before saturation).
    itae
        Σ_i ∫ t |q̃_i| dt per run.
    status
        How each run ended.
    limits
        Effort limits per parameter set and input.
    duration, sample_time, substeps
        Task duration and controller period (s), RK4 substeps per period.
    simulate_s
        Wall time of all runs (s).
    """

    coordinates: tuple[str, ...]
    inputs: tuple[str, ...]
    gain_count: int
    param_count: int
    l2_rad: Array
    settling_time: Array
    overshoot: Array
    steady_state_error: Array
    peak_effort: Array
    peak_command: Array
    itae: Array
    status: tuple[Status, ...]
    limits: Array
    duration: float
    sample_time: float
    substeps: int
    simulate_s: float


def _gain_law(law0: Law, g: Mapping[str, Any], n: int) -> Law:
    """Return ``law0`` with the gains of one run (Kp, Kv, optional Ki and alpha)."""
    Kp = np.asarray(g["Kp"], float)
    Kv = np.asarray(g["Kv"], float)
    Ki = np.asarray(g.get("Ki", np.zeros((n, n))), float)
    ki, kv = np.diag(Ki), np.diag(Kv)
    Tt = np.where(ki > 0, np.sqrt(np.where(ki > 0, kv / np.where(ki > 0, ki, 1.0), 1.0)), 1.0)
    return replace(law0, Kp=Kp, Kv=Kv, Ki=Ki, Tt=Tt, alpha=float(g.get("alpha", law0.alpha)))


def simulate_gains(plant: Plant, spec: Spec, controller: str | AnyController,
                   gains: Sequence[Mapping[str, Any]], *,
                   params: Sequence[Mapping[str, float]] | None = None,
                   friction_scale: Sequence[float] | None = None,
                   substeps: int | None = None, tol: float = DEFAULT_TOL,
                   max_step: float = DEFAULT_MAX_STEP,
                   friction: FrictionMode = "full", measurement: Measurement | None = None,
                   threads: int | None = None, prepared: Setup | None = None
                   ) -> GainBatchResult:
    """Simulate the spec's task with many gain sets of one PD / PID / hyperbolic-PID law.

    Parameters
    ----------
    plant, spec
        The plant and its spec.
    controller
        The law whose structure is kept (kind, gravity compensation, anti-windup,
        sample time): a controller name of the spec or a schema object.
    gains
        One mapping per run with ``Kp``, ``Kv`` (n x n), optionally ``Ki`` (n x n)
        and ``alpha`` (hyperbolic PID).
    params
        Values of base parameters of the simulated plant, one mapping per parameter
        set (default: the nominal plant only); the controller keeps the nominal model.
    friction_scale
        Factors applied to the Coulomb and static friction of every parameter set
        (default: 1 only); each factor is one more case per parameter set. Row
        ``g * S + s * F + f`` is gain set g, parameter set s, factor f.
    substeps
        RK4 substeps per period (default: chosen by step halving for the first gain
        set on the nominal plant).
    tol, max_step
        Tolerance and first step of that search.
    friction, measurement, threads
        As in `simulate_batch`.
    prepared
        The output of `prepare` for this plant, spec and controller, to reuse
        between calls (preparing looks up the compiled module, which costs more
        than a run).

    Returns
    -------
    GainBatchResult
        Per run: the indices of `ctrlcheck.simulate.Metrics`, the peak command
        max_k |u_cmd,k| per input (before saturation) and ITAE = Σ_i ∫ t |q̃_i| dt.

    Raises
    ------
    SimulationError
        The law is not a PD / PID / hyperbolic PID, or a parameter is unknown.
    """
    setup = prepared if prepared is not None else prepare(
        plant, spec, controller, friction=friction, measurement=measurement)
    law0 = setup.law
    if law0.kind not in {"pd", "pid", "pid_tanh"}:
        raise SimulationError(f"simulate_gains needs a pd, pid or pid_tanh law; found "
                              f"{law0.kind}")
    n, m = plant.n, plant.m
    laws = [_gain_law(law0, g, n) for g in gains]
    psets0 = list(params) if params else [{}]
    scales = [float(f) for f in friction_scale] if friction_scale else [1.0]
    psets = [ps for ps in psets0 for _ in scales]
    fscale = [f for _ in psets0 for f in scales]
    runs = _runs(plant, setup, [law.record() for law in laws], psets, fscale)
    if substeps is None:
        _, substeps, _, _ = integrate(replace(setup, law=laws[0]) if laws else setup,
                                      substeps=None, max_step=max_step, tol=tol,
                                      estimate_error=False)
    G, S = len(laws), len(psets)
    out = _new_outputs(G * S, n, max(m, 1))
    wall = _run_all(setup, runs, substeps, out, threads=threads, commands=True)
    return GainBatchResult(
        coordinates=plant.coordinates, inputs=plant.inputs, gain_count=G, param_count=S,
        l2_rad=out["l2"][:, 0], settling_time=out["ts"], overshoot=out["os"],
        steady_state_error=out["sse"], peak_effort=out["peak"][:, :m],
        peak_command=out["cmd"][:, :m], itae=out["itae"],
        status=tuple(status_of(x) for x in out["status"]),
        limits=np.array(runs.limits)[:, :m], duration=setup.nsamp * setup.h,
        sample_time=setup.h, substeps=int(substeps), simulate_s=wall)


__all__ = ["BatchResult", "GainBatchResult", "sample_parameters", "simulate_batch",
           "simulate_gains"]
