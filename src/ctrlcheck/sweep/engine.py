"""Run a sweep: plan once, simulate chunks of samples anywhere, gather in sample order.

A `SweepPlan` is everything a chunk needs (spec text, controller, draws, requirements,
substeps), small and picklable, so a chunk runs the same in a thread of this process,
in a `distributed.LocalCluster` worker or on a remote Dask cluster: `run_chunk(plan,
start, stop)` rebuilds (and caches, per process) the spec and the derived plant, draws
its samples from their own random streams (`ctrlcheck.sweep.sampling`) and returns
their measured indices and margins. Nothing depends on which chunk or worker runs a
sample, so the gathered arrays are identical for every scheduler, chunking and worker
count. A chunk lost with its worker is run again by Dask's scheduler (twice at most),
then reported as missing (`ctrlcheck.sweep.scheduler`).
"""

from __future__ import annotations

import math
import os
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import PkgError, SweepError
from ctrlcheck.model import LinearModel, Plant
from ctrlcheck.spec import Spec, dot
from ctrlcheck.spec.schema import StateFeedback
from ctrlcheck.sweep.requirements import Requirement, margins, select_requirements
from ctrlcheck.sweep.sampling import Draw, draw, initial_draws, parameter_draws
from ctrlcheck.sweep.scheduler import (
    CONNECT_TIMEOUT,
    WORKER_TIMEOUT,
    Execution,
    dask_client,
    gather,
    parse_address,
)

Array = NDArray[np.float64]
#: samples per chunk when not given: thousands, so scheduling stays a small fraction
DEFAULT_CHUNK = 2000
#: below this many samples the default scheduler is a thread pool in this process
THREADS_BELOW = 20000
Progress = Callable[[int, int, int], None]


@dataclass(frozen=True)
class SweepPlan:
    """What every chunk of one sweep needs (picklable; no numpy or sympy objects)."""

    spec_text: str
    spec_path: str
    controller: str
    seed: int
    samples: int
    parameters: tuple[Draw, ...]
    initial: tuple[Draw, ...]
    requirements: tuple[Requirement, ...]
    duration: float
    substeps: int
    linear: bool
    point: str


@dataclass(frozen=True)
class ChunkResult:
    """Samples ``start .. stop − 1``: drawn values, measured indices, bounds, margins."""

    start: int
    stop: int
    values: Array
    measured: Array
    bounds: Array
    simulate_s: float
    pid: int


# ------------------------------------------------------------------ per-process cache
_LOCK = threading.Lock()
_CACHE: dict[tuple[str, str], tuple[Spec, Plant]] = {}


def _context(plan: SweepPlan) -> tuple[Spec, Plant]:
    """Return the plan's spec and derived plant, built once per process (the model cache helps)."""
    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec.load import load_spec_text as _load

    key = (plan.spec_path, plan.spec_text)
    with _LOCK:
        if key not in _CACHE:
            spec = _load(plan.spec_text, path=plan.spec_path)
            plant = derive_plant(spec)
            assert isinstance(plant, Plant)
            _CACHE[key] = (spec, plant)
        return _CACHE[key]


def prime(spec: Spec, plant: Plant) -> None:
    """Reuse an already derived plant for in-process chunks of this spec."""
    with _LOCK:
        _CACHE[(str(spec.path), spec.text)] = (spec, plant)


# ------------------------------------------------------------------ one chunk
def _initial_states(plant: Plant, setup: Any, draws: tuple[Draw, ...], values: Array
                    ) -> Array | None:
    if not draws:
        return None
    n = plant.n
    x0 = np.tile(np.concatenate([setup.q0, setup.qd0]), (len(values), 1))
    for j, d in enumerate(draws):
        col = (plant.coordinates.index(d.name) if d.name in plant.coordinates
               else n + [dot(c) for c in plant.coordinates].index(d.name))
        x0[:, col] = values[:, j]
    return x0


def _abscissa(M: Array) -> float:
    """Max Re λ(M): numpy's, or the certified enclosure's when numpy's may be rounding noise.

    numpy's eigenvalues err by about n ε ‖M‖ (times the eigenvalue's condition); when its
    answer is within 10⁴ times that of 0 (e.g. a −0.67 pole next to −3·10³⁰⁰), the
    enclosure of `ctrlcheck.verify.closed_loop.certified_spectrum` decides, and NaN (no
    pass) is returned when even that cannot.
    """
    from ctrlcheck.verify.closed_loop import STABILITY_TOL, certified_spectrum

    if not np.all(np.isfinite(M)):
        return math.nan
    num = float(np.linalg.eigvals(M).real.max())
    noise = 1e4 * len(M) * np.finfo(float).eps * float(np.abs(M).sum(axis=0).max())
    if abs(num) > noise:
        return num
    sp = certified_spectrum(M)
    return sp.value if sp.radius <= STABILITY_TOL or abs(sp.value) > sp.radius else math.nan


def _stable(plant: Plant, spec: Spec, plan: SweepPlan, params: Array) -> Array:
    """Max Re λ(A(p) − B(p) K) per sample: the linearization of `ctrlcheck.linearize` at p.

    The operating point and the gain are the nominal ones (the controller does not know
    the sample); A(p), B(p) follow `ctrlcheck.linearize.linearize` at the sample's
    parameters, A = [[0, I], [M̄ₜ⁻¹ ∂(Rᵀ(E u* − g))/∂q, −M̄ₜ⁻¹ B̄_v]], B = [[0], [M̄ₜ⁻¹ Rᵀ E]],
    with u* re-solved so the point stays an equilibrium when the spec gives no input.
    A sample whose point is no equilibrium or whose M̄ₜ is singular gets NaN (no pass).
    """
    from ctrlcheck.linearize import EQUILIBRIUM_TOL, controller_gain, linearize, operating_point

    nominal = linearize(plant, spec, point=plan.point)
    in_outputs = nominal.T is not None
    ss = nominal.in_output_coordinates() if in_outputs else nominal
    K, _ = controller_gain(spec, ss, plan.controller)
    q, _, u_spec = operating_point(spec, plant, plan.point)
    order = [str(s) for s in plant.symbolic.params]
    cols = [order.index(d.name) for d in plan.parameters]
    n, m = plant.n, plant.m
    out = np.full(len(params), math.nan)
    P = np.tile(plant.parameter_vector, (len(params), 1))
    P[:, cols] = params
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    B = np.zeros((2 * n, m))
    for b in range(len(params)):
        # Plant.with_params(**values) without re-printing the sympy symbols per sample
        # (the numeric methods read only the parameter vector)
        pl = replace(plant, _p=P[b])
        try:
            # the reduced M̄, ḡ, Rᵀ E, Rᵀ diag(b) R of `Plant.M`, `.g`, ... with ρ(q) and
            # R(ρ) computed once instead of once per quantity
            rho = pl.solve_configuration(q)
            R = pl.velocity_map(rho)
            g = R.T @ pl.g_full(rho)
            Bq = R.T @ pl.input_map_full()
            u = u_spec if u_spec is not None else np.linalg.lstsq(Bq, g, rcond=None)[0]
            scale = max(1.0, float(np.abs(g).max(initial=0.0)), float(np.abs(Bq).max()))
            if float(np.abs(Bq @ u - g).max(initial=0.0)) / scale > EQUILIBRIUM_TOL:
                continue
            Minv = np.linalg.inv(R.T @ pl.M_full(rho, with_actuators=True) @ R)
            Kq = (pl.generalized_force_jacobian(q, u) if plant.constrained
                  else R.T @ (-pl.g_full_jacobian(rho)) @ R)
            A[n:, :n] = Minv @ Kq
            A[n:, n:] = -Minv @ (R.T @ np.diag(pl.friction["viscous"]) @ R)
            B[n:, :] = Minv @ Bq
            Kx = K
            if in_outputs:
                H = pl.output_jacobian(q)
                Kx = K @ np.block([[H, np.zeros((n, n))], [np.zeros((n, n)), H]])
            out[b] = _abscissa(A - B @ Kx)
        except (np.linalg.LinAlgError, PkgError):
            continue
    return out


def run_chunk(plan: SweepPlan, start: int, stop: int) -> ChunkResult:
    """Simulate samples ``start .. stop − 1`` of ``plan`` (the task of every scheduler).

    Parameters
    ----------
    plan
        The sweep.
    start, stop
        Sample indices (each sample draws from its own random stream).

    Returns
    -------
    ChunkResult
    """
    from ctrlcheck.simulate import Status, prepare, simulate_batch

    spec, plant = _context(plan)
    t0 = time.perf_counter()
    draws = plan.parameters + plan.initial
    values = draw(draws, plan.seed, start, stop)
    k = len(plan.parameters)
    params, init = values[:, :k], values[:, k:]
    setup = prepare(plant, spec, plan.controller, duration=plan.duration)
    x0 = _initial_states(plant, setup, plan.initial, init)
    samples = {d.name: params[:, j] for j, d in enumerate(plan.parameters)}
    if not samples:  # only the initial state varies: every run at the nominal parameters
        first = str(plant.symbolic.params[0])
        samples = {first: np.full(stop - start, plant.params[first])}
    res = simulate_batch(plant, spec, plan.controller, samples=cast(Any, samples),
                         substeps=plan.substeps,
                         duration=plan.duration, threads=1, initial_states=x0)
    n = plant.n
    q0 = x0[:, :n] if x0 is not None else np.tile(setup.q0, (stop - start, 1))
    e0 = setup.qref[0][None, :] - q0
    T, h = (setup.nsamp) * setup.h, setup.h
    reqs = plan.requirements
    meas = np.full((stop - start, len(reqs)), math.nan)
    bnds = np.tile(np.array([r.bound for r in reqs], float), (stop - start, 1))
    ok = np.array([s is Status.OK for s in res.status])
    for c, r in enumerate(reqs):
        i = r.index
        if r.kind == "completed":
            meas[:, c] = ok.astype(float)
        elif r.kind == "l2":
            deg = r.check_id.endswith("_deg")
            scale = 180.0 / math.pi if deg else 1.0
            meas[:, c] = res.l2_rad * scale
            default = np.sqrt((e0 ** 2).sum(axis=1)) * scale
        elif r.kind == "settling_time":
            ts = res.settling_time[:, i]
            meas[:, c] = np.where(np.isfinite(ts), ts, T + h)
        elif r.kind == "overshoot":
            meas[:, c] = res.overshoot[:, i]
        elif r.kind == "steady_state_error":
            meas[:, c] = np.abs(res.steady_state_error[:, i])
            default = 0.02 * np.abs(e0[:, i])
        elif r.kind == "peak_effort":
            meas[:, c] = res.peak_effort[:, i]
        elif r.kind == "time_in_saturation":
            meas[:, c] = res.time_in_saturation[:, i]
        elif r.kind == "peak_tilt":
            assert res.peak_tilt_deg is not None
            meas[:, c] = res.peak_tilt_deg
        elif r.kind == "constraint_residual":
            meas[:, c] = res.constraint_residual
        elif r.kind == "stable":
            meas[:, c] = _stable(plant, spec, plan, params)
        if math.isnan(r.bound) and r.kind in ("l2", "steady_state_error"):
            bnds[:, c] = default
        if r.kind != "completed":
            # an index of a run that stopped early does not describe the task
            meas[~ok, c] = math.nan
    return ChunkResult(start, stop, values, meas, bnds, time.perf_counter() - t0, os.getpid())


# ------------------------------------------------------------------ planning
def plan_sweep(spec: Spec, plant: Plant | LinearModel, controller: str, *, samples: int,
               seed: int = 0, ranges: Mapping[str, tuple[float, float]] | None = None,
               duration: float | None = None, linear: bool = True) -> SweepPlan:
    """Resolve draws, requirements and the integration step of a sweep once.

    Parameters
    ----------
    spec, plant
        The spec and its derived (mechanical) plant.
    controller
        A controller of the spec that can be simulated.
    samples, seed
        Number of samples and the seed of their random streams.
    ranges
        Replace the spec's parameter ranges (e.g. ±10 % of nominal).
    duration
        Replace the task's duration (s).
    linear
        Also check the linear certificate of a state feedback at each sample.

    Returns
    -------
    SweepPlan
    """
    from ctrlcheck.simulate import prepare
    from ctrlcheck.simulate.core import DEFAULT_MAX_STEP, DEFAULT_TOL, integrate

    if isinstance(plant, LinearModel):
        raise SweepError(f"{spec.path}: a sweep needs a mechanical plant (the batch "
                         "simulator integrates the nonlinear model)")
    if samples < 1:
        raise SweepError(f"--samples must be >= 1; found {samples}")
    if spec.model.task is None:
        raise SweepError(f"{spec.path}: a sweep simulates the spec's task; add `task:` "
                         "(initial, target, duration, optional initial_range)")
    if controller not in spec.model.controllers:
        raise SweepError(f"{spec.path}: no controller {controller!r}; the spec has "
                         f"{sorted(spec.model.controllers)}")
    base = tuple(str(s) for s in plant.symbolic.params)
    params = parameter_draws(spec, base, ranges=ranges)
    init = initial_draws(spec, plant.coordinates)
    if init and plant.constrained:
        raise SweepError(f"{spec.path}: task.initial_range needs an unconstrained plant")
    if not params and not init:
        raise SweepError(f"{spec.path}: nothing to sample; give parameters a `range:` or the "
                         "task an `initial_range:`")
    setup = prepare(plant, spec, controller, duration=duration)
    T = setup.nsamp * setup.h
    _, substeps, _, _ = integrate(setup, substeps=None, max_step=DEFAULT_MAX_STEP,
                                  tol=DEFAULT_TOL, estimate_error=False)
    e0 = setup.qref[0] - setup.q0
    varied = {d.name for d in init}
    stepped = tuple(bool(e0[i] != 0.0 or c in varied) for i, c in enumerate(plant.coordinates))
    ctrl = spec.model.controllers[controller]
    sf = isinstance(ctrl, StateFeedback) and ctrl.K is not None
    reqs = select_requirements(
        spec, controller, plant.coordinates, plant.inputs, stepped,
        tuple(float(v) for v in setup.lim[:plant.m]), degrees=bool(np.all(setup.revolute)),
        underactuated=bool(np.any(setup.unactuated)), constrained=plant.constrained,
        duration=T, linear=linear and sf and bool(params))
    point = (ctrl.point or "home") if isinstance(ctrl, StateFeedback) else "home"
    return SweepPlan(spec.text, str(spec.path), controller, int(seed), int(samples), params,
                     init, reqs, float(T), int(substeps), bool(linear and sf), point)


# ------------------------------------------------------------------ schedulers
def chunks(samples: int, chunk: int) -> list[tuple[int, int]]:
    """Consecutive [start, stop) ranges of at most ``chunk`` samples."""
    return [(s, min(s + chunk, samples)) for s in range(0, samples, chunk)]


def default_chunk(samples: int, workers: int) -> int:
    """Thousands per task, but at least four tasks per worker when N is small."""
    return max(50, min(DEFAULT_CHUNK, math.ceil(samples / (4 * max(workers, 1)))))


def check_scheduler(scheduler: str, *, connect_timeout: float = CONNECT_TIMEOUT,
                    worker_timeout: float = WORKER_TIMEOUT) -> str:
    """Validate ``--scheduler`` and the timeouts before any work; return the scheduler.

    Raises
    ------
    SweepError
        Not threads, processes, auto or a well-formed Dask address (`parse_address`), or
        a timeout that is not a positive number of seconds.
    """
    for opt, v in (("--connect-timeout", connect_timeout), ("--worker-timeout", worker_timeout)):
        if not (math.isfinite(v) and v > 0):
            raise SweepError(f"{opt} must be a positive number of seconds; found {v!r}")
    if scheduler in ("threads", "processes", "auto"):
        return scheduler
    if "://" not in scheduler:
        raise SweepError(f"--scheduler must be threads, processes, auto or a Dask "
                         f"scheduler address such as tcp://host:8786; found {scheduler!r}")
    return parse_address(scheduler)


def _missing_chunk(plan: SweepPlan, start: int, stop: int) -> ChunkResult:
    """Rows for samples that did not run: their drawn values, NaN measured (no pass)."""
    values = draw(plan.parameters + plan.initial, plan.seed, start, stop)
    shape = (stop - start, len(plan.requirements))
    bounds = np.tile(np.array([r.bound for r in plan.requirements], float), (stop - start, 1))
    return ChunkResult(start, stop, values, np.full(shape, math.nan), bounds, 0.0, -1)


def execute(plan: SweepPlan, *, scheduler: str = "auto", chunk: int | None = None,
            workers: int | None = None, progress: Progress | None = None,
            connect_timeout: float = CONNECT_TIMEOUT, worker_timeout: float = WORKER_TIMEOUT
            ) -> tuple[list[ChunkResult], Execution]:
    """Run every chunk of ``plan`` and return them in sample order.

    Parameters
    ----------
    scheduler
        ``threads`` (a pool in this process; the compiled runs release the GIL),
        ``processes`` (a `distributed.LocalCluster` of one-thread workers on 127.0.0.1),
        a Dask scheduler address (``tcp://host:8786``), or ``auto`` (threads below
        `THREADS_BELOW` samples, else processes).
    chunk
        Samples per task (default `default_chunk`).
    workers
        Threads or local worker processes (default: one per CPU).
    progress
        Called as ``progress(done, total, passed)`` after each chunk.
    connect_timeout, worker_timeout
        Longest waits (s) for a Dask scheduler to answer and for it to have a worker
        (`ctrlcheck.sweep.scheduler`); either running out is a `SweepError`.

    Returns
    -------
    tuple
        The chunks' results in sample order, and how they ran (`Execution`). A chunk
        Dask gave up on is listed in ``Execution.missing`` and its rows are NaN.
    """
    w = workers or os.cpu_count() or 1
    scheduler = check_scheduler(scheduler, connect_timeout=connect_timeout,
                                worker_timeout=worker_timeout)
    if scheduler == "auto":
        scheduler = "threads" if plan.samples < THREADS_BELOW else "processes"
    if chunk is not None and chunk < 1:
        raise SweepError(f"--chunk must be >= 1; found {chunk}")
    k = chunk or default_chunk(plan.samples, w)
    parts = chunks(plan.samples, k)
    results: dict[int, ChunkResult] = {}
    passed = 0

    def done(r: ChunkResult) -> None:
        nonlocal passed
        results[r.start] = r
        _, ok = margins(plan.requirements, r.measured, r.bounds)
        passed += int(ok.all(axis=1).sum())
        if progress is not None:
            progress(sum(x.stop - x.start for x in results.values()), plan.samples, passed)

    if scheduler == "threads":
        from concurrent.futures import ThreadPoolExecutor, as_completed

        ex = Execution("threads", w)
        with ThreadPoolExecutor(max_workers=w) as pool:
            futs = [pool.submit(run_chunk, plan, a, b) for a, b in parts]
            for f in as_completed(futs):
                done(f.result())
    else:
        address = None if scheduler == "processes" else scheduler
        ex = Execution("processes" if address is None else address, w)
        with dask_client(address, w, ex, connect_timeout=connect_timeout,
                         worker_timeout=worker_timeout) as client:
            # pure=False: a chunk's key is unique to this run; a chunk lost with its
            # worker is recomputed (up to 2 retries), then reported as missing
            futs = [client.submit(run_chunk, plan, a, b, pure=False, retries=2)
                    for a, b in parts]
            gather(client, futs, parts, ex, done, worker_timeout=worker_timeout)
    for a, b, _ in ex.missing:
        results[a] = _missing_chunk(plan, a, b)
    return [results[a] for a, _ in parts], ex


__all__ = ["ChunkResult", "Execution", "SweepPlan", "check_scheduler", "chunks",
           "default_chunk", "execute",
           "plan_sweep", "prime", "run_chunk"]
