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
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import UsageError
from ctrlcheck.model import Plant
from ctrlcheck.simulate.core import (
    _STATUS,
    DEFAULT_MAX_STEP,
    DEFAULT_TOL,
    FrictionMode,
    Measurement,
    Status,
    _friction,
    _integrate,
    prepare,
)
from ctrlcheck.simulate.laws import AnyController
from ctrlcheck.simulate.metrics import FALLEN_TILT, RAD2DEG
from ctrlcheck.spec import Spec

Array = NDArray[np.float64]


@dataclass(frozen=True)
class BatchResult:
    """Indices of every sampled run (rows follow ``samples``)."""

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
    def stayed_up(self) -> Array | None:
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
    """Names a sample may set: the symbolic model's base parameters, or a rigid-body plant's
    ``params`` (the model stage rebuilds its chain in ``with_params``)."""
    sym = getattr(plant, "symbolic", None)
    if sym is not None:
        return {str(s) for s in sym.params}
    return set(getattr(plant, "params", {}) or {})


def sample_parameters(plant: Plant, spec: Spec, *, count: int, seed: int = 0,
                      ranges: Mapping[str, tuple[float, float]] | None = None
                      ) -> tuple[tuple[str, ...], Array]:
    """Uniform samples of the base parameters over their ranges (the spec's by default)."""
    base = _base_parameters(plant)
    rng_map = dict(ranges) if ranges is not None else {k: v for k, v in spec.ranges.items()
                                                        if k in base}
    if not rng_map:
        raise UsageError(f"{spec.path}: no parameter ranges to sample; declare some as "
                         "`name: {value: ..., range: [lo, hi]}` or pass ranges=")
    unknown = set(rng_map) - base
    if unknown:
        raise UsageError(f"not base parameters of {plant.name}: {sorted(unknown)}")
    names = tuple(sorted(rng_map))
    rng = np.random.default_rng(seed)
    lo = np.array([rng_map[k][0] for k in names], float)
    hi = np.array([rng_map[k][1] for k in names], float)
    return names, lo + (hi - lo) * rng.random((count, len(names)))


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
    samples
        Explicit values per parameter name (equal lengths); otherwise ``count``
        uniform samples over ``ranges`` (default: the spec's parameter ranges).
    threads
        Worker threads (default: one per CPU); the compiled runs release the GIL.
    initial_states
        Optional (samples × 2n) array of (q(0), q̇(0)) per run, in the order of
        ``plant.coordinates`` (unconstrained plants only); default: the task's.
    Other parameters
        As in `ctrlcheck.simulate.simulate`.
    """
    if samples is not None:
        names = tuple(samples)
        unknown = set(names) - _base_parameters(plant)
        if unknown:
            raise UsageError(f"samples: not base parameters of {plant.name}: {sorted(unknown)}")
        cols = [np.asarray(samples[k], float) for k in names]
        if len({len(c) for c in cols}) != 1:
            raise UsageError("samples: every parameter needs the same number of values")
        values = np.column_stack(cols)
    else:
        names, values = sample_parameters(plant, spec, count=count, seed=seed, ranges=ranges)
    setup = prepare(plant, spec, controller, duration=duration, initial=initial, target=target,
                    sample_time=sample_time, friction=friction, measurement=measurement)
    if substeps is None:
        _, substeps, _, _ = _integrate(setup, substeps=None, max_step=DEFAULT_MAX_STEP, tol=tol,
                                       estimate_error=False)
    if setup.mod.route == "chain":
        # a rigid-body tree: each sample is its plant packed (`rigidbody.pack_plant`)
        from ctrlcheck.simulate.rigidbody import pack_plant

        P = np.array([pack_plant(plant.with_params(**{k: float(v) for k, v in
                                                      zip(names, row, strict=True)}))
                      for row in values]).reshape(len(values), -1)
    else:
        order = [str(s) for s in plant.symbolic.params]
        P = np.tile(setup.p, (len(values), 1))
        for j, k in enumerate(names):
            P[:, order.index(k)] = values[:, j]
    B, n, m = len(values), plant.n, plant.m
    if initial_states is not None:
        initial_states = np.asarray(initial_states, float)
        if initial_states.shape != (B, 2 * n):
            raise UsageError(f"initial_states: expected shape {(B, 2 * n)}, found "
                             f"{initial_states.shape}")
        if plant.constrained:
            raise UsageError(f"{plant.name}: per-run initial states need an unconstrained "
                             "plant (a constrained one solves its dependent coordinates first)")
    mu = max(m, 1)
    out = {"l2": np.zeros((B, 1)), "ts": np.zeros((B, n)), "os": np.zeros((B, n)),
           "sse": np.zeros((B, n)), "peak": np.zeros((B, mu)), "rms": np.zeros((B, mu)),
           "sat": np.zeros((B, mu)), "tilt": np.zeros((B, 2)),
           "status": np.zeros(B, dtype=np.int64), "final": np.zeros((B, 2 * n)),
           "stats": np.zeros((B, 6))}
    args = setup.args(substeps)
    mod = setup.mod
    n_all = len(plant.all_coordinates)

    def one(b: int) -> None:
        p = np.ascontiguousarray(P[b])
        visc, coul, stat = _friction(mod, p, n_all, setup.fmode)
        lim = np.zeros(mu)
        mod.limits_all(p, lim)
        rows = setup.nsamp + 1
        tq, tqd = np.zeros((rows, n)), np.zeros((rows, n))
        tu, tuc = np.zeros((rows, mu)), np.zeros((rows, mu))
        stats = np.zeros(6)
        if initial_states is None:
            x0, rho0 = args[:2], setup.rho0
        else:
            q0 = np.ascontiguousarray(initial_states[b, :n])
            x0, rho0 = (q0, np.ascontiguousarray(initial_states[b, n:])), q0
        st = mod.run(*x0, p, *args[3:], visc, coul, stat, lim, rho0, setup.stops,
                     tq, tqd, tu,
                     tuc, stats)
        k = int(stats[1]) + 1
        e = np.zeros((k, n))
        mod.errors(tq, setup.qref, k, e)
        if k >= 2:
            mod.indices(setup.h, e, tu, tuc, lim, setup.unactuated, k, out["l2"][b],
                        out["ts"][b], out["os"][b], out["sse"][b], out["peak"][b],
                        out["rms"][b], out["sat"][b], out["tilt"][b])
        else:
            out["l2"][b] = math.nan
        out["status"][b] = st
        out["final"][b, :n] = tq[k - 1]
        out["final"][b, n:] = tqd[k - 1]
        out["stats"][b] = stats

    t0 = time.perf_counter()
    # the compiled run releases the GIL (nogil), so threads run samples in parallel
    workers = max(1, min(len(values), os.cpu_count() or 1)) if threads is None else threads
    if workers == 1:
        for b in range(B):
            one(b)
    else:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            list(pool.map(one, range(B)))
    wall = time.perf_counter() - t0
    under = bool(np.any(setup.unactuated))
    return BatchResult(
        parameters=names, samples=values, coordinates=plant.coordinates, inputs=plant.inputs,
        l2_rad=out["l2"][:, 0], settling_time=out["ts"], overshoot=out["os"],
        steady_state_error=out["sse"], peak_effort=out["peak"][:, :m],
        rms_effort=out["rms"][:, :m], time_in_saturation=out["sat"][:, :m],
        peak_tilt_deg=out["tilt"][:, 0] * RAD2DEG if under else None,
        final_state=out["final"], status=tuple(_STATUS[int(s)] for s in out["status"]),
        constraint_residual=out["stats"][:, 0], sample_time=setup.h, substeps=substeps,
        simulate_s=wall)


@dataclass(frozen=True)
class GainBatchResult:
    """Indices of runs of one task for many controller gains (and plant parameter values).

    Row ``g * len(params) + s`` is gain set ``g`` on parameter set ``s``.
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


def simulate_gains(plant: Plant, spec: Spec, controller: str | AnyController,
                   gains: Sequence[Mapping[str, Any]], *,
                   params: Sequence[Mapping[str, float]] | None = None,
                   friction_scale: Sequence[float] | None = None,
                   substeps: int | None = None, tol: float = DEFAULT_TOL,
                   max_step: float = DEFAULT_MAX_STEP,
                   friction: FrictionMode = "full", measurement: Measurement | None = None,
                   threads: int | None = None, prepared: Any = None) -> GainBatchResult:
    """Simulate the spec's task with many gain sets of one PD / PID / hyperbolic-PID law.

    Parameters
    ----------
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
    prepared
        The output of `prepare` for this plant, spec and controller, to reuse
        between calls (preparing looks up the compiled module, which costs more
        than a run).
    Other parameters
        As in `ctrlcheck.simulate.simulate`.

    Returns
    -------
    GainBatchResult
        Per run: the indices of `ctrlcheck.simulate.Metrics`, the peak command
        max_k |u_cmd,k| per input (before saturation) and ITAE = Σ_i ∫ t |q̃_i| dt.
    """
    from dataclasses import replace

    setup = prepared if prepared is not None else prepare(
        plant, spec, controller, friction=friction, measurement=measurement)
    law0 = setup.law
    if law0.kind not in {"pd", "pid", "pid_tanh"}:
        raise UsageError(f"simulate_gains needs a pd, pid or pid_tanh law; found {law0.kind}")
    n, m = plant.n, plant.m
    mu = max(m, 1)

    def law_of(g: Mapping[str, Any]) -> Any:
        Kp = np.asarray(g["Kp"], float)
        Kv = np.asarray(g["Kv"], float)
        Ki = np.asarray(g.get("Ki", np.zeros((n, n))), float)
        ki, kv = np.diag(Ki), np.diag(Kv)
        Tt = np.where(ki > 0, np.sqrt(np.where(ki > 0, kv / np.where(ki > 0, ki, 1.0), 1.0)),
                      1.0)
        return replace(law0, Kp=Kp, Kv=Kv, Ki=Ki, Tt=Tt,
                       alpha=float(g.get("alpha", law0.alpha)))

    laws = [law_of(g) for g in gains]
    psets0 = list(params) if params else [{}]
    scales = [float(f) for f in friction_scale] if friction_scale else [1.0]
    psets = [ps for ps in psets0 for _ in scales]
    fscale = [f for _ in psets0 for f in scales]
    if setup.mod.route == "chain":
        # a rigid-body tree: each parameter set is its plant packed (`rigidbody.pack_plant`)
        from ctrlcheck.simulate.rigidbody import pack_plant

        P = np.array([pack_plant(plant.with_params(**{k: float(v) for k, v in ps.items()}))
                      for ps in psets]).reshape(len(psets), -1)
    else:
        order = [str(s) for s in plant.symbolic.params]
        P = np.tile(setup.p, (len(psets), 1))
        for r, ps in enumerate(psets):
            for k, v in ps.items():
                if k not in order:
                    raise UsageError(f"params: {k!r} is not a base parameter of {plant.name}")
                P[r, order.index(k)] = float(v)
    if substeps is None:
        _, substeps, _, _ = _integrate(replace(setup, law=laws[0]) if laws else setup,
                                       substeps=None, max_step=max_step, tol=tol,
                                       estimate_error=False)
    G, S = len(laws), len(psets)
    B = G * S
    out = {"l2": np.zeros((B, 1)), "ts": np.zeros((B, n)), "os": np.zeros((B, n)),
           "sse": np.zeros((B, n)), "peak": np.zeros((B, mu)), "cmd": np.zeros((B, mu)),
           "rms": np.zeros((B, mu)), "sat": np.zeros((B, mu)), "tilt": np.zeros((B, 2)),
           "itae": np.zeros(B), "status": np.zeros(B, dtype=np.int64)}
    mod = setup.mod
    n_all = len(plant.all_coordinates)
    frictions = []
    for s in range(S):
        visc, coul, stat = _friction(mod, np.ascontiguousarray(P[s]), n_all, setup.fmode)
        frictions.append((visc, coul * fscale[s], stat * fscale[s]))
    limits = []
    for s in range(S):
        lim = np.zeros(mu)
        mod.limits_all(np.ascontiguousarray(P[s]), lim)
        limits.append(lim)
    t = np.arange(setup.nsamp + 1) * setup.h

    def one(b: int) -> None:
        g, s = divmod(b, S)
        args = replace(setup, law=laws[g]).args(substeps)
        p = np.ascontiguousarray(P[s])
        visc, coul, stat = frictions[s]
        lim = limits[s]
        rows = setup.nsamp + 1
        tq, tqd = np.zeros((rows, n)), np.zeros((rows, n))
        tu, tuc = np.zeros((rows, mu)), np.zeros((rows, mu))
        stats = np.zeros(6)
        st = mod.run(*args[:2], p, *args[3:], visc, coul, stat, lim, setup.rho0, setup.stops,
                     tq, tqd, tu, tuc, stats)
        k = int(stats[1]) + 1
        e = np.zeros((k, n))
        mod.errors(tq, setup.qref, k, e)
        if k >= 2:
            mod.indices(setup.h, e, tu, tuc, lim, setup.unactuated, k, out["l2"][b],
                        out["ts"][b], out["os"][b], out["sse"][b], out["peak"][b],
                        out["rms"][b], out["sat"][b], out["tilt"][b])
            out["cmd"][b] = np.abs(tuc[:k - 1]).max(axis=0)
            w = t[:k, None] * np.abs(e)
            out["itae"][b] = float(np.sum(0.5 * setup.h * (w[1:] + w[:-1])))
        else:
            out["l2"][b] = math.nan
            out["itae"][b] = math.nan
        out["status"][b] = st

    t0 = time.perf_counter()
    workers = max(1, min(B, os.cpu_count() or 1)) if threads is None else threads
    if workers == 1 or B == 1:
        for b in range(B):
            one(b)
    else:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            list(pool.map(one, range(B)))
    wall = time.perf_counter() - t0
    return GainBatchResult(
        coordinates=plant.coordinates, inputs=plant.inputs, gain_count=G, param_count=S,
        l2_rad=out["l2"][:, 0], settling_time=out["ts"], overshoot=out["os"],
        steady_state_error=out["sse"], peak_effort=out["peak"][:, :m],
        peak_command=out["cmd"][:, :m], itae=out["itae"],
        status=tuple(_STATUS[int(x)] for x in out["status"]),
        limits=np.array(limits)[:, :m], duration=setup.nsamp * setup.h,
        sample_time=setup.h, substeps=int(substeps), simulate_s=wall)


__all__ = ["BatchResult", "GainBatchResult", "sample_parameters", "simulate_batch",
           "simulate_gains"]
