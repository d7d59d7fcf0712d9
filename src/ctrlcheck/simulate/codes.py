"""The simulation kernel's interface, named once: integer codes and packed setup records.

The compiled kernel (`_kernel.py`, compiled by `codegen`) sees plain integers: code
generation writes every member of the `IntEnum` s below into the kernel module as a
module-level constant (`kernel_constants`, e.g. ``LAW_PID = 3``), which numba freezes
at compile time. The Python side builds its arguments from the same enums, so a code
exists in one place only.

One call of the kernel's ``run(task, plant, law, meas, out, F)`` takes five records
(`typing.NamedTuple` s, which numba passes as typed tuples) instead of a long list of
positional arguments: `TaskRecord` (initial state, target, sampling), `PlantRecord`
(the simulated plant's parameters, friction, limits and stops), `LawRecord` (the
control law's gains, `ctrlcheck.simulate.laws.Law`), `MeasureRecord` (encoders,
velocity estimate, delay) and `OutputRecord` (the arrays the kernel fills). The
integers and booleans in them are plain `int` / `bool` (never enum members, which
numba would type differently).
"""

from __future__ import annotations

import time
from enum import IntEnum
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


class LawId(IntEnum):
    """Control law computed at each sample (see `ctrlcheck.simulate.laws`)."""

    OPEN_LOOP = 0
    STATE_FEEDBACK = 1
    PD = 2
    PID = 3
    PID_TANH = 4


class AntiWindup(IntEnum):
    """Anti-windup of the PID integral (``anti_windup:`` of a PID controller)."""

    NONE = 0
    CLAMP = 1
    BACK_CALCULATION = 2


class VelocityMode(IntEnum):
    """How the controller measures q̇ (`ctrlcheck.simulate.Measurement.velocity`)."""

    TRUE = 0
    DIFFERENCE = 1
    FILTERED = 2


class FrictionId(IntEnum):
    """Friction simulated (the ``friction`` option of `ctrlcheck.simulate.simulate`)."""

    NONE = 0  # no friction at all
    VISCOUS = 1  # viscous only: Coulomb friction and stiction removed
    FULL = 2  # viscous, Coulomb and stiction


class KernelStatus(IntEnum):
    """How a kernel run ended (`ctrlcheck.simulate.trajectory.status_of` names it)."""

    OK = 0
    SINGULAR = 1
    DIVERGED = 2


class Stat(IntEnum):
    """Slots of the kernel's ``stats`` output array."""

    RESIDUAL = 0  # max constraint residual |γ(ρ)|
    SAMPLES = 1  # index of the last sample recorded
    STATUS = 2  # a `KernelStatus`
    REST_EVENTS = 3  # sliding joints come to rest
    BREAKAWAYS = 4  # stuck joints released
    STOP_CONTACTS = 5  # joints put back on their stops


#: length of the ``stats`` array
N_STATS = len(Stat)

#: the names of the spec / API options
LAW_IDS: dict[str, LawId] = {"open_loop": LawId.OPEN_LOOP,
                             "state_feedback": LawId.STATE_FEEDBACK, "pd": LawId.PD,
                             "pid": LawId.PID, "pid_tanh": LawId.PID_TANH}
ANTI_WINDUP_IDS: dict[str, AntiWindup] = {"none": AntiWindup.NONE, "clamp": AntiWindup.CLAMP,
                                          "back_calculation": AntiWindup.BACK_CALCULATION}
VELOCITY_IDS: dict[str, VelocityMode] = {"true": VelocityMode.TRUE,
                                         "difference": VelocityMode.DIFFERENCE,
                                         "filtered": VelocityMode.FILTERED}
FRICTION_IDS: dict[str, FrictionId] = {"none": FrictionId.NONE,
                                       "viscous": FrictionId.VISCOUS, "full": FrictionId.FULL}

#: prefix of each enum's constants in the kernel module
_PREFIXES: tuple[tuple[str, type[IntEnum]], ...] = (
    ("LAW_", LawId), ("AW_", AntiWindup), ("VEL_", VelocityMode), ("FRICTION_", FrictionId),
    ("STATUS_", KernelStatus), ("ST_", Stat))


def kernel_constants() -> str:
    """Python source of the enums as module-level int constants (``LAW_PID = 3``, ...).

    Returns
    -------
    str
        One assignment per enum member, in a block `codegen` writes into the kernel.
    """
    lines = ["# integer codes of ctrlcheck.simulate.codes (generated)"]
    for prefix, enum in _PREFIXES:
        lines += [f"{prefix}{member.name} = {int(member)}" for member in enum]
    lines.append(f"N_STATS = {N_STATS}")
    return "\n".join(lines) + "\n"


class TaskRecord(NamedTuple):
    """Initial state, target and sampling of one run.

    Attributes
    ----------
    q0, qd0
        Initial independent coordinates and velocities (n,).
    rho0
        Initial values of all coordinates (the dependent ones solved; (N,)).
    qref
        Target q_d(t_k) per sample ((nsamp + 1, n)).
    h
        Controller period (s).
    nsamp
        Number of controller periods.
    nsub
        RK4 substeps per period.
    """

    q0: Array
    qd0: Array
    rho0: Array
    qref: Array
    h: float
    nsamp: int
    nsub: int


class PlantRecord(NamedTuple):
    """The simulated plant's numbers.

    Attributes
    ----------
    p
        Parameters of the simulated plant (the packed chain on the chain route).
    pc
        Parameters of the controller's model (gravity compensation, output map).
    visc, coul, stat
        Viscous, Coulomb and static friction of every coordinate (N,) (stat NaN: none).
    lim
        Effort limit per input (max(m, 1),), NaN: none.
    stops
        Lower and upper joint stop per independent coordinate ((2, n), NaN: none).
    """

    p: Array
    pc: Array
    visc: Array
    coul: Array
    stat: Array
    lim: Array
    stops: Array


class LawRecord(NamedTuple):
    """Gain arrays of one control law (fields of `ctrlcheck.simulate.laws.Law`).

    Attributes
    ----------
    law
        A `LawId`, as an int.
    Kp, Kv, Ki
        Joint-space gains (n, n) of the PD / PID laws.
    Kx
        State-feedback gain (m, 2 n), or (m, 2 n_z) over the output coordinates.
    ustar, zstar
        Operating-point input, and output-coordinate state (z*, ż*).
    alpha
        Argument scale of the hyperbolic PID.
    gcomp
        Gravity compensation with the controller's model.
    aw
        An `AntiWindup`, as an int.
    Tt
        Back-calculation tracking time constant per coordinate (s).
    sfout
        The state feedback acts on the output coordinates.
    Binv, Ec
        E⁻¹ (torques to inputs) and E (inputs to torques).
    """

    law: int
    Kp: Array
    Kv: Array
    Ki: Array
    Kx: Array
    ustar: Array
    zstar: Array
    alpha: float
    gcomp: bool
    aw: int
    Tt: Array
    sfout: bool
    Binv: Array
    Ec: Array


class MeasureRecord(NamedTuple):
    """How the controller sees the plant (`ctrlcheck.simulate.Measurement`, resolved).

    Attributes
    ----------
    enc
        Encoder resolution per coordinate (rad or m; 0: exact).
    vmode
        A `VelocityMode`, as an int.
    filt
        Biquad (b0, b1, b2, a1, a2) of the velocity filter (zeros unless filtered).
    delay
        Apply each command one sample late.
    """

    enc: Array
    vmode: int
    filt: Array
    delay: bool


class OutputRecord(NamedTuple):
    """What the kernel fills (rows 0..nsamp).

    Attributes
    ----------
    q, qd
        Coordinates and velocities at the samples ((nsamp + 1, n)).
    u, u_cmd
        Applied and commanded inputs ((nsamp + 1, max(m, 1))).
    stats
        (N_STATS,), slots named by `Stat`.
    """

    q: Array
    qd: Array
    u: Array
    u_cmd: Array
    stats: Array


def new_output(nsamp: int, n: int, m: int) -> OutputRecord:
    """Zeroed output arrays of a run of ``nsamp`` periods.

    Parameters
    ----------
    nsamp
        Number of controller periods (the arrays have nsamp + 1 rows).
    n, m
        Numbers of independent coordinates and inputs.

    Returns
    -------
    OutputRecord
    """
    rows, mu = nsamp + 1, max(m, 1)
    return OutputRecord(np.zeros((rows, n)), np.zeros((rows, n)), np.zeros((rows, mu)),
                        np.zeros((rows, mu)), np.zeros(N_STATS))



class KernelArgs(NamedTuple):
    """The records one kernel run takes (see `ctrlcheck.simulate.codes`).

    Attributes
    ----------
    task, plant, law, meas
        The task, plant, control-law and measurement records.
    """

    task: TaskRecord
    plant: PlantRecord
    law: LawRecord
    meas: MeasureRecord


def run_kernel(mod: Any, args: KernelArgs) -> tuple[OutputRecord, float]:
    """Run the compiled kernel once on ``args``.

    Parameters
    ----------
    mod
        The compiled simulation (`ctrlcheck.simulate.codegen.SimModule`).
    args
        Its input records.

    Returns
    -------
    tuple
        The filled `OutputRecord` and the wall time of the call (s).
    """
    out = new_output(args.task.nsamp, len(args.task.q0), len(args.law.ustar))
    t0 = time.perf_counter()
    mod.run(*args, out)
    return out, time.perf_counter() - t0


__all__ = [
    "ANTI_WINDUP_IDS",
    "FRICTION_IDS",
    "LAW_IDS",
    "N_STATS",
    "VELOCITY_IDS",
    "AntiWindup",
    "FrictionId",
    "KernelArgs",
    "KernelStatus",
    "LawId",
    "LawRecord",
    "MeasureRecord",
    "OutputRecord",
    "PlantRecord",
    "Stat",
    "TaskRecord",
    "VelocityMode",
    "kernel_constants",
    "new_output",
    "run_kernel",
]
