"""`simulate`: the nonlinear plant in closed loop with a sampled controller -> `Trajectory`.

Integration: classical RK4 with a fixed step dt = h / k inside each controller
period h (the input is constant there, so the right-hand side is smooth between
friction events). k is found by step halving: starting from ⌈h / 1 ms⌉, the run with k substeps is
compared with one with 2k; the largest difference of any position over all
samples estimates the error of the k run (for a smooth right-hand side RK4's
error at 2k is about 1/16 of it). When it is at most ``tol`` (default 1e-6 rad
or m) the k run is returned with that estimate, otherwise k doubles, up to
`MAX_SUBSTEPS` per period. A trajectory whose (finite) difference does not shrink at
RK4's rate (chaotic, e.g. a fallen pendulum) stops the search and its estimate is
reported as it is. While the estimate is infinite (one of the two runs diverged or
stopped, e.g. the coarse step is outside RK4's stability region on a stiff plant) the
search keeps halving up to the cap: a stop is only believed when the runs with k and 2k
substeps stop the same way at the same sample, at least one sample in, and agree up to
it (`ctrlcheck.simulate.halving.same_stop`); a divergence that finer steps do not
reproduce is a numerical failure, reported as ``inaccurate`` (every check measured on
it inconclusive), never as ``diverged``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import sympy as sp
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError, SimulationError
from ctrlcheck.model import LinearModel, Plant
from ctrlcheck.simulate import codegen
from ctrlcheck.simulate.codes import (
    FRICTION_IDS,
    VELOCITY_IDS,
    FrictionId,
    KernelArgs,
    MeasureRecord,
    OutputRecord,
    PlantRecord,
    Stat,
    TaskRecord,
    VelocityMode,
    run_kernel,
)
from ctrlcheck.simulate.halving import error_estimate
from ctrlcheck.simulate.laws import AnyController, Law, resolve_controller
from ctrlcheck.simulate.linear import simulate_linear
from ctrlcheck.simulate.metrics import from_arrays
from ctrlcheck.simulate.rigidbody import pack_plant, plant_chain
from ctrlcheck.simulate.trajectory import (
    DEFAULT_DURATION,
    DEFAULT_SAMPLE_TIME,
    Measurement,
    Status,
    Trajectory,
    status_of,
)
from ctrlcheck.spec import Spec
from ctrlcheck.spec.expr import as_expr, parse_expr

Array = NDArray[np.float64]
#: largest RK4 step to start the step-halving search from (s)
DEFAULT_MAX_STEP = 1e-3
#: default tolerance of the step-halving search (rad or m)
DEFAULT_TOL = 1e-6
#: the step-halving search stops at this many substeps per period
MAX_SUBSTEPS = 256
FrictionMode = Literal["full", "viscous", "none"]


def _butterworth(cutoff_hz: float, h: float) -> Array:
    """Biquad (b0, b1, b2, a1, a2) of a 2nd-order Butterworth low-pass (bilinear, pre-warped)."""
    if not 0 < cutoff_hz < 0.5 / h:
        raise SimulationError(f"the velocity filter cutoff must be in (0, {0.5 / h:g}) Hz "
                              f"(below the Nyquist frequency of the {h:g} s sampling); found "
                              f"{cutoff_hz:g}")
    K = math.tan(math.pi * cutoff_hz * h)
    r2 = math.sqrt(2.0)
    norm = 1.0 / (1.0 + r2 * K + K * K)
    b0 = K * K * norm
    return np.array([b0, 2 * b0, b0, 2 * (K * K - 1) * norm, (1 - r2 * K + K * K) * norm])


def _coordinate_values(spec: Spec, plant: Plant, values: Mapping[str, Any] | None,
                       path: tuple[str | int, ...], default: Array) -> Array:
    out = default.copy()
    for c, v in (values or {}).items():
        if c not in plant.coordinates:
            raise SimulationError(f"{c!r} is not an independent coordinate of {plant.name}; "
                                  "expected "
                             f"one of {list(plant.coordinates)}")
        i = plant.coordinates.index(c)
        out[i] = spec.value(path + (c,), v) if isinstance(v, str) else float(v)
    return out


def _targets(spec: Spec, plant: Plant, target: Mapping[str, Any] | None, t: Array,
             default: Array, path: tuple[str | int, ...]) -> Array:
    """q_d(t_k) per coordinate: constants or expressions of t."""
    qref = np.tile(default, (len(t), 1))
    tsym = sp.Symbol("t", real=True)
    for c, v in (target or {}).items():
        if c not in plant.coordinates:
            raise SimulationError(f"target: {c!r} is not an independent coordinate; expected "
                                  "one of "
                             f"{list(plant.coordinates)}")
        i = plant.coordinates.index(c)
        if isinstance(v, str):
            e = (spec.expr(path + (c,), v, {"t": tsym}) if path else
                 parse_expr(v, {**spec.parameter_exprs, "t": tsym}))
            e = e.subs(spec.symbols_to_nominal())
            free = e.free_symbols - {tsym}
            if free:
                raise spec.error(path + (c,), f"unknown names {sorted(map(str, free))}")
            f = sp.lambdify(tsym, e, "numpy")
            qref[:, i] = np.broadcast_to(np.asarray(f(t), float), t.shape)
        else:
            qref[:, i] = float(v)
    return qref


@dataclass(frozen=True)
class Setup:
    """Everything the kernel needs for one task, resolved once by `prepare`.

    Reused by the step-halving search and by the batches (which replace the plant's
    numbers or the law per run, see `Setup.records`).

    Attributes
    ----------
    mod
        The compiled simulation (`ctrlcheck.simulate.codegen.SimModule`).
    law
        The control law's gain arrays.
    q0, qd0, rho0
        Initial independent coordinates and velocities, and all coordinates.
    p, pc
        Parameters of the simulated plant and of the controller's model.
    h, nsamp
        Controller period (s) and number of periods.
    qref
        Target per sample ((nsamp + 1, n)).
    enc, vmode, filt, delay
        Measurement (see `ctrlcheck.simulate.codes.MeasureRecord`).
    fmode
        A `ctrlcheck.simulate.codes.FrictionId`.
    visc, coul, stat, lim
        Friction of every coordinate and effort limit per input.
    unactuated, revolute
        Per independent coordinate.
    notes
        What the set-up assumed or rounded.
    stops
        (2, n) lower and upper joint stops (NaN: none).
    velocity_limits
        Velocity limit per coordinate (NaN: none), checked on the trajectory.
    """

    mod: Any
    law: Law
    q0: Array
    qd0: Array
    p: Array
    pc: Array
    h: float
    nsamp: int
    qref: Array
    enc: Array
    vmode: int
    filt: Array
    delay: bool
    fmode: int
    rho0: Array
    visc: Array
    coul: Array
    stat: Array
    lim: Array
    unactuated: Array
    revolute: Array
    notes: tuple[str, ...]
    stops: Array = field(default_factory=lambda: np.zeros((2, 0)))
    velocity_limits: Array = field(default_factory=lambda: np.zeros(0))

    def records(self, nsub: int) -> KernelArgs:
        """Pack the kernel's input records for ``nsub`` RK4 substeps per period.

        Parameters
        ----------
        nsub
            RK4 substeps per controller period.

        Returns
        -------
        KernelArgs
            Task, plant, law and measurement records (replace fields with ``_replace``).
        """
        return KernelArgs(
            TaskRecord(self.q0, self.qd0, self.rho0, self.qref, self.h, self.nsamp, int(nsub)),
            PlantRecord(self.p, self.pc, self.visc, self.coul, self.stat, self.lim, self.stops),
            self.law.record(),
            MeasureRecord(self.enc, int(self.vmode), self.filt, bool(self.delay)))

    def run(self, nsub: int) -> tuple[OutputRecord, float]:
        """One kernel run with ``nsub`` substeps per period.

        Parameters
        ----------
        nsub
            RK4 substeps per controller period.

        Returns
        -------
        tuple
            The filled `OutputRecord` and the wall time of the kernel call (s).
        """
        return run_kernel(self.mod, self.records(nsub))


def friction_arrays(mod: Any, p: Array, n_all: int, fmode: int) -> tuple[Array, Array, Array]:
    """Viscous, Coulomb and static friction of every coordinate under a friction mode.

    Parameters
    ----------
    mod
        The compiled simulation.
    p
        Parameters of the simulated plant.
    n_all
        Number of coordinates (independent and dependent).
    fmode
        A `FrictionId`: ``VISCOUS`` drops Coulomb friction and stiction, ``NONE`` all.

    Returns
    -------
    tuple
        ``visc``, ``coul``, ``stat`` (stat NaN where none).
    """
    visc, coul, stat = np.zeros(n_all), np.zeros(n_all), np.zeros(n_all)
    mod.friction_all(p, visc, coul, stat)
    if fmode != FrictionId.FULL:
        coul[:] = 0.0
        stat[:] = np.nan
    if fmode == FrictionId.NONE:
        visc[:] = 0.0
    return visc, coul, stat


def _sampling(spec: Spec, law: Law, sample_time: float | None, duration: float | None,
              notes: list[str]) -> tuple[float, int]:
    """Return the controller period h and the number of periods of the task."""
    h = sample_time if sample_time is not None else law.sample_time
    if h is None:
        h = DEFAULT_SAMPLE_TIME
        if law.kind != "open_loop":
            notes.append(f"controller {law.name!r} has no sample_time: {h * 1e3:g} ms assumed")
    if not h > 0:
        raise SimulationError(f"the sample time must be > 0; found {h}")
    task = spec.model.task
    T = duration if duration is not None else (
        spec.value(("task", "duration"), task.duration) if task is not None
        else DEFAULT_DURATION)
    if not T > 0:
        raise SimulationError(f"the duration must be > 0; found {T}")
    _check_cost(T, h)
    nsamp = max(1, round(T / h))
    if abs(nsamp * h - T) > 1e-9 * max(1.0, T):
        notes.append(f"duration rounded to {nsamp * h:g} s (a whole number of samples)")
    return float(h), nsamp


def _initial_task(plant: Plant, spec: Spec, law: Law, h: float, nsamp: int,
                  initial: Mapping[str, Any] | None,
                  initial_velocity: Mapping[str, Any] | None,
                  target: Mapping[str, Any] | None,
                  notes: list[str]) -> tuple[Array, Array, Array]:
    """Return q(0), q̇(0) and the target per sample (arguments, else the spec's task)."""
    task = spec.model.task
    if getattr(plant, "constrained", False):
        home = plant.home()[[plant.all_coordinates.index(c) for c in plant.coordinates]]
    else:
        home = np.zeros(plant.n)
    q_star = law.q_star if law.q_star is not None else home
    q0 = _coordinate_values(spec, plant, initial if initial is not None else
                            (task.initial if task is not None else None),
                            () if initial is not None else ("task", "initial"), q_star.copy())
    qd0 = _coordinate_values(spec, plant, initial_velocity if initial_velocity is not None else
                             (task.initial_velocity if task is not None else None),
                             () if initial_velocity is not None else ("task", "initial_velocity"),
                             np.zeros(plant.n))
    t = np.asarray(np.arange(nsamp + 1) * h, dtype=np.float64)
    tgt = target if target is not None else (task.target if task is not None else None)
    default_ref = q_star if law.kind == "state_feedback" else q0
    qref = _targets(spec, plant, tgt, t, default_ref, () if target is not None
                    else ("task", "target"))
    if law.kind in {"pd", "pid", "pid_tanh"} and tgt is None:
        notes.append("no target given: the initial configuration is held")
    return q0, qd0, np.ascontiguousarray(qref)


def _encoders(plant: Plant, meas: Measurement) -> Array:
    """Return the encoder resolution per coordinate (rad or m per count; 0: exact)."""
    n = plant.n
    enc = np.zeros(n)
    if meas.encoder_counts is not None:
        counts = np.broadcast_to(np.asarray(meas.encoder_counts, float), (n,))
        for i, (c, typ) in enumerate(zip(counts, _joint_types(plant) or ("revolute",) * n,
                                         strict=False)):
            if c and c > 0:
                enc[i] = (2 * math.pi / c) if typ == "revolute" else 1.0 / c
    return enc


def _joint_kinds(plant: Plant, mod: Any) -> tuple[Array, Array]:
    """Return (unactuated, revolute) per independent coordinate."""
    n = plant.n
    ind_names = plant.coordinates
    if mod.route == "chain":
        E = np.asarray(plant.input_map_full(), float).reshape(n, -1)
        actuated = {c for c, row in zip(ind_names, E, strict=True) if np.any(row != 0)}
    else:
        actuated = {a.coordinate for a in plant.symbolic.actuators}
    unact = np.array([c not in actuated for c in ind_names], dtype=bool)
    types = _joint_types(plant) or ("revolute",) * len(plant.all_coordinates)
    type_of = dict(zip(plant.all_coordinates, types, strict=False))
    revolute = np.array([type_of.get(c, "revolute") == "revolute" for c in ind_names])
    return unact, revolute


def prepare(plant: Plant, spec: Spec, controller: str | AnyController | None = None, *,
            duration: float | None = None, initial: Mapping[str, Any] | None = None,
            initial_velocity: Mapping[str, Any] | None = None,
            target: Mapping[str, Any] | None = None, sample_time: float | None = None,
            friction: FrictionMode = "full", measurement: Measurement | None = None,
            params: Mapping[str, float] | None = None,
            controller_params: Mapping[str, float] | None = None,
            open_loop_input: Sequence[float] | None = None) -> Setup:
    """Resolve the controller, task and options into the kernel's arrays.

    Parameters
    ----------
    plant, spec, controller
        As in `simulate`.
    duration, initial, initial_velocity, target, sample_time, friction, measurement
        As in `simulate`.
    params, controller_params, open_loop_input
        As in `simulate`.

    Returns
    -------
    Setup
        What `Setup.run` and the batches pass to the compiled kernel.

    Raises
    ------
    SimulationError
        The plant has no inputs to control, or the task or options are out of range.
    """
    if plant.m == 0 and controller is not None:
        raise SimulationError(f"{plant.name} has no inputs to control")
    meas = measurement or Measurement()
    mod = codegen.module_for(plant)
    true_plant = plant.with_params(**params) if params else plant
    ctrl_plant = plant.with_params(**controller_params) if controller_params else plant
    if mod.route == "chain":
        # the robot travels in the parameter array (`rigidbody.pack`)
        p, pc = pack_plant(true_plant), pack_plant(ctrl_plant)
    else:
        p, pc = true_plant.parameter_vector, ctrl_plant.parameter_vector
    name = controller if isinstance(controller, str) else None
    obj = controller if controller is not None and not isinstance(controller, str) else None
    law = resolve_controller(plant, spec, name, obj, pc=pc,
                             open_loop_input=None if open_loop_input is None
                             else np.asarray(open_loop_input, float))
    notes: list[str] = []
    h, nsamp = _sampling(spec, law, sample_time, duration, notes)
    q0, qd0, qref = _initial_task(plant, spec, law, h, nsamp, initial, initial_velocity,
                                  target, notes)
    vmode = VELOCITY_IDS[meas.velocity]
    filt = _butterworth(meas.cutoff_hz, h) if vmode == VelocityMode.FILTERED else np.zeros(5)
    fmode = FRICTION_IDS[friction]
    visc, coul, stat = friction_arrays(mod, p, len(plant.all_coordinates), fmode)
    lim = np.zeros(max(plant.m, 1))
    mod.limits_all(p, lim)
    if plant.m == 0:
        lim[:] = np.nan
    if getattr(plant, "constrained", False):
        try:
            rho0 = true_plant.solve_configuration(q0)
        except ModelError as exc:
            raise ModelError(f"initial configuration: {exc}") from None
    else:
        rho0 = q0.copy()
    unact, revolute = _joint_kinds(plant, mod)
    stops, vmax = joint_limits(true_plant, spec)
    return Setup(mod, law, q0, qd0, p, pc, h, nsamp, qref, _encoders(plant, meas), int(vmode),
                 filt, bool(meas.delay), int(fmode), np.asarray(rho0, float), visc, coul, stat,
                 lim, unact, revolute, tuple(notes), stops, vmax)


def joint_limits(plant: Plant, spec: Spec) -> tuple[Array, Array]:
    """Joint stops and velocity limits per independent coordinate (NaN where none).

    A plant with numeric ``joint_position_limits`` ((n, 2) array) and
    ``joint_velocity_limits`` ((n,) array) attributes (the rigid-body plants of the model
    stage) gives them directly; a symbolic plant gives the ``limits.position`` of its
    joints (`SymbolicModel.position_limits`), and a ``serial_dh`` spec the
    ``limits.velocity`` of its joints.

    Returns
    -------
    tuple
        ``stops`` (2, n): lower and upper stop, and ``vmax`` (n,).
    """
    n = plant.n
    stops = np.full((2, n), np.nan)
    vmax = np.full(n, np.nan)
    pos = getattr(plant, "joint_position_limits", None)
    vel = getattr(plant, "joint_velocity_limits", None)
    if pos is not None:
        stops[:] = np.asarray(pos, float).reshape(n, 2).T
    elif plant_chain(plant) is None and getattr(plant, "symbolic", None) is not None:
        sym = plant.symbolic
        values = {s: plant.params[str(s)] for s in sym.params}
        for c, lims in zip(sym.coordinates, sym.position_limits, strict=False):
            if lims is not None and c in plant.coordinates:
                i = plant.coordinates.index(c)
                stops[0, i], stops[1, i] = (float(as_expr(e).subs(values)) for e in lims)
    if vel is not None:
        vmax[:] = np.asarray(vel, float).reshape(n)
    else:
        joints = getattr(spec.model.plant, "joints", None) or []
        for k, j in enumerate(joints):
            name = getattr(j, "name", None)
            lim = getattr(j, "limits", None)
            if name in plant.coordinates and lim is not None and lim.velocity is not None:
                vmax[plant.coordinates.index(name)] = spec.value(
                    ("plant", "joints", k, "limits", "velocity"), lim.velocity)
    return np.ascontiguousarray(stops), vmax


def _joint_types(plant: Plant) -> tuple[str, ...]:
    """Return revolute / prismatic per coordinate (the chain's kinds on the chain route)."""
    chain = plant_chain(plant)
    if chain is not None:
        return tuple(chain.kinds)
    return tuple(plant.symbolic.joint_types)


def _check_cost(T: float, h: float) -> None:
    """Duration and sample count within `ctrlcheck.spec.limits` (bounded time and memory)."""
    from ctrlcheck.spec import limits

    if not math.isfinite(T) or T > limits.MAX_DURATION:
        raise SimulationError(f"the duration {T:g} s is longer than {limits.MAX_DURATION:g} s "
                              f"({limits.named('MAX_DURATION')})")
    if h < limits.MIN_SAMPLE_TIME:
        raise SimulationError(f"the sample time {h:g} s is shorter than "
                              f"{limits.MIN_SAMPLE_TIME:g} s ({limits.named('MIN_SAMPLE_TIME')})")
    if T / h > limits.MAX_SAMPLES:
        raise SimulationError(f"{T:g} s at {h:g} s are {T / h:.3g} samples "
                              f"({limits.named('MAX_SAMPLES')})")


def integrate(setup: Setup, *, substeps: int | None, max_step: float = DEFAULT_MAX_STEP,
              tol: float = DEFAULT_TOL, estimate_error: bool = True
              ) -> tuple[OutputRecord, int, float, float]:
    """Run the task, choosing the RK4 substeps by step halving unless given.

    Parameters
    ----------
    setup
        The task (`prepare`).
    substeps
        RK4 substeps per period; None: the search of the module docstring.
    max_step
        Largest RK4 step the search starts from (s).
    tol
        Tolerance of the search on the position difference (rad or m).
    estimate_error
        With ``substeps`` given, also run 2 × substeps for the error estimate.

    Returns
    -------
    tuple
        The kept run's `OutputRecord`, its substeps, its error estimate (NaN when not
        estimated) and the wall time of that run (s).

    Raises
    ------
    SimulationError
        ``substeps`` < 1.
    """
    if substeps is not None:
        if substeps < 1:
            raise SimulationError(f"substeps must be >= 1; found {substeps}")
        out, wall = setup.run(substeps)
        err = math.nan
        if estimate_error:
            fine, _ = setup.run(2 * substeps)
            err = error_estimate(out, fine)
        return out, substeps, err, wall
    k = max(1, math.ceil(setup.h / max_step - 1e-9))
    coarse, wall = setup.run(k)
    previous = math.inf
    while True:
        fine, wall_fine = setup.run(2 * k)
        err = error_estimate(coarse, fine)
        if err <= tol:
            # the coarse run is within the tolerance of one twice as fine (whose own
            # error is ~1/16 of it for a smooth right-hand side): keep it, with err as
            # its error estimate (for two runs that stop alike, their relative difference)
            return coarse, k, err, wall
        k *= 2
        # halving stops paying when a finite difference does not shrink at RK4's rate (a
        # chaotic trajectory, e.g. a fallen pendulum); report the finest run and its
        # estimate as they are. An infinite one (a run diverged that the other did not
        # reproduce) keeps halving up to the cap.
        if 2 * k > MAX_SUBSTEPS or (math.isfinite(err) and math.isfinite(previous)
                                    and not err < previous / 4):
            return fine, k, err, wall_fine
        previous = err
        coarse, wall = fine, wall_fine


def _method(setup: Setup, plant: Plant, nsub: int) -> str:
    """Describe how the run was integrated (the trajectory's ``method``)."""
    h = setup.h
    method = (f"RK4, {nsub} substep(s) of {h / nsub:.4g} s per {h:g} s controller period "
              "(zero-order hold); switching stick-slip friction (Pérez Méndez 2022, eq. "
              "(2.127)) with located rest events")
    if getattr(plant, "constrained", False):
        method += "; dependent coordinates by Newton on γ(ρ) = 0 at every evaluation"
    if setup.mod.route == "chain":
        method += "; rigid-body tree: M by the CRBA, C q̇ + g by the RNEA (Featherstone 2008)"
    return method


def _trajectory(setup: Setup, plant: Plant, spec: Spec, out: OutputRecord, nsub: int,
                err: float, tol: float, wall: float) -> Trajectory:
    stats = out.stats
    k = int(stats[Stat.SAMPLES]) + 1
    h = setup.h
    mod = setup.mod
    n, m = plant.n, plant.m
    q, qd = out.q[:k], out.qd[:k]
    u, ucmd = out.u[:k, :m], out.u_cmd[:k, :m]
    qref = setup.qref[:k]
    e = np.zeros((k, n))
    mod.errors(q, qref, k, e)
    mu = max(m, 1)
    arrs = [np.zeros(1), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(mu), np.zeros(mu),
            np.zeros(mu), np.zeros(2)]
    uu = np.ascontiguousarray(out.u[:k])
    uc = np.ascontiguousarray(out.u_cmd[:k])
    if k >= 2:
        mod.indices(h, e, uu, uc, setup.lim, setup.unactuated, k, *arrs)
    else:
        arrs[0][0] = math.nan
    metrics = from_arrays(h, arrs[0][0], arrs[1], arrs[2], arrs[3], arrs[4][:m], arrs[5][:m],
                          arrs[6][:m], arrs[7], revolute=setup.revolute,
                          unactuated=setup.unactuated, duration=(k - 1) * h)
    status = status_of(stats[Stat.STATUS])
    notes = list(setup.notes)
    if status is Status.DIVERGED and not math.isnan(err) and not err <= tol:
        # the halving never saw this escape twice (another step size ran on, or left
        # ±1e6 elsewhere): the integrator failed, which says nothing about the loop
        status = Status.INACCURATE
        notes.append(f"the run with {nsub} substep(s) per period left ±1e6 after t = "
                     f"{(k - 1) * h:g} s, but step halving (up to {MAX_SUBSTEPS} substeps "
                     "per period) never saw two step sizes stop alike and agree: a "
                     "numerical failure of the integration (e.g. a step outside RK4's "
                     "stability region on a stiff plant), not an instability; nothing "
                     "measured on it is decided")
    elif status is not Status.OK:
        notes.append(f"stopped at t = {(k - 1) * h:g} s: {status.value}")
    elif not math.isnan(err) and not err <= tol:
        # a run whose own error estimate exceeds its tolerance is not "ok"
        status = Status.INACCURATE
        notes.append(f"error estimate {err:.3g} exceeds the tolerance {tol:g} even with "
                     f"{nsub} substep(s): the trajectory is not accurate to the tolerance")
    contacts = int(stats[Stat.STOP_CONTACTS])
    if contacts > 0:
        notes.append(f"{contacts} joint-stop contact(s): rigid, inelastic stops at the "
                     "declared position limits")
    return Trajectory(
        spec_name=spec.name, controller=setup.law.name, coordinates=plant.coordinates,
        inputs=plant.inputs, t=np.asarray(np.arange(k) * h, dtype=np.float64), q=q.copy(),
        qd=qd.copy(), u=u.copy(),
        u_cmd=ucmd.copy(), q_ref=qref.copy(), metrics=metrics, status=status, sample_time=h,
        substeps=nsub, error_estimate=err, tolerance=tol,
        constraint_residual=float(stats[Stat.RESIDUAL]),
        rest_events=int(stats[Stat.REST_EVENTS]), breakaways=int(stats[Stat.BREAKAWAYS]),
        simulate_s=wall, method=_method(setup, plant, nsub),
        law=setup.law.description, notes=tuple(notes), limits=setup.lim[:m].copy(),
        velocity_limits=setup.velocity_limits.copy(), stop_contacts=contacts,
        planned_samples=int(setup.nsamp))


def simulate(plant: Plant | LinearModel, spec: Spec,
             controller: str | AnyController | None = None, *,
             duration: float | None = None, initial: Mapping[str, Any] | None = None,
             initial_velocity: Mapping[str, Any] | None = None,
             target: Mapping[str, Any] | None = None, sample_time: float | None = None,
             substeps: int | None = None, max_step: float = DEFAULT_MAX_STEP,
             tol: float = DEFAULT_TOL, estimate_error: bool = True,
             friction: FrictionMode = "full", measurement: Measurement | None = None,
             params: Mapping[str, float] | None = None,
             controller_params: Mapping[str, float] | None = None,
             open_loop_input: Sequence[float] | None = None) -> Trajectory:
    """Simulate the nonlinear plant in closed loop with a sampled controller.

    Parameters
    ----------
    plant
        The derived model (`ctrlcheck.model.derive_plant`); a `LinearModel` is
        integrated as x' = A x + B u.
    spec
        Its spec (controllers, task, operating points).
    controller
        A controller name of the spec, a controller object of the schema, or None for
        the open loop with the constant input ``open_loop_input`` (zeros by default).
    duration, initial, initial_velocity, target
        Override the spec's ``task:`` (coordinates in rad or m; a target may be an
        expression of ``t``). Without a task, a state feedback starts at and regulates
        to its operating point, a PD/PID holds its initial configuration.
    sample_time
        Controller period h (default: the controller's ``sample_time``, else 1 ms).
    substeps, max_step, tol, estimate_error
        RK4 substeps per period; by default chosen by step halving from
        ⌈h / max_step⌉ until two runs differ by at most ``tol`` in every position.
        With ``substeps`` given, one run (plus one at 2× for the estimate when
        ``estimate_error``).
    friction
        ``full`` (viscous, Coulomb and stiction), ``viscous`` or ``none``.
    measurement
        Encoder quantization, velocity estimation and computation delay.
    params
        Values of base parameters of the simulated plant (the controller keeps the
        nominal ones, or ``controller_params``).

    Returns
    -------
    Trajectory
        Samples at the controller instants, indices and integration details.
    """
    if isinstance(plant, LinearModel):
        return simulate_linear(plant, spec, controller, duration=duration, initial=initial,
                               sample_time=sample_time, substeps=substeps, max_step=max_step,
                               tol=tol, open_loop_input=open_loop_input)
    setup = prepare(plant, spec, controller, duration=duration, initial=initial,
                    initial_velocity=initial_velocity, target=target, sample_time=sample_time,
                    friction=friction, measurement=measurement, params=params,
                    controller_params=controller_params, open_loop_input=open_loop_input)
    out, nsub, err, wall = integrate(setup, substeps=substeps, max_step=max_step, tol=tol,
                                     estimate_error=estimate_error)
    return _trajectory(setup, plant, spec, out, nsub, err, tol, wall)


def time_run(setup: Setup, nsub: int, repeat: int = 5) -> float:
    """Best wall time of ``repeat`` runs (benchmarks; the module is compiled first).

    Parameters
    ----------
    setup
        The task (`prepare`).
    nsub
        RK4 substeps per period.
    repeat
        Number of timed runs.

    Returns
    -------
    float
        The shortest wall time (s).
    """
    setup.run(nsub)
    return min(setup.run(nsub)[1] for _ in range(repeat))

