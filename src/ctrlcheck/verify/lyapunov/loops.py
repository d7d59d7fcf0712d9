"""Closed loops of a spec as the Lyapunov certificates need them: state feedback, PD, PID, pid_tanh.

`closed_loop` linearizes the loop of one controller: state feedback through
`ctrlcheck.linearize.linearize`, PD/PID/pid_tanh through
`ctrlcheck.linearize.pid_closed_loop` and `ctrlcheck.linearize.pid_open_loop`;
`pid_discrete` is the sampled PD/PID loop as the controller runs it.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def pid_discrete(A: Array, B: Array, K: Array, h: float, n_int: int) -> Array:
    """A_d of the sampled PD/PID loop as the controller runs it (Pérez Méndez 2022, sec. 4.1).

    The plant part z = (q̃, q̇) is held by a zero-order hold over each period,
    z[k+1] = Φ z[k] + Γ v[k] with (Φ, Γ) = zoh(A_zz, B_z, h); the integral is the
    controller's forward-Euler sum ζ̃[k+1] = ζ̃[k] + h q̃[k], and v[k] = −K_ζ ζ̃[k] − K_z z[k]
    uses the integral *before* its update (as `ctrlcheck.simulate` does). So

        A_d = [[I, h [I 0]], [−Γ K_ζ, Φ − Γ K_z]].

    For a PD (``n_int = 0``, no integral states) this is Φ − Γ K, as for state feedback.
    """
    from ctrlcheck.synthesize.state_feedback import zoh

    N = A.shape[0]
    n_q = (N - n_int) // 2
    Azz, Bz = A[n_int:, n_int:], B[n_int:]
    Phi, Gam = zoh(Azz, Bz, h)
    if n_int == 0:
        return np.asarray(Phi - Gam @ K, dtype=float)
    Kz, Kzeta = K[:, n_int:], K[:, :n_int]
    Ad = np.zeros((N, N))
    Ad[:n_int, :n_int] = np.eye(n_int)
    Ad[:n_int, n_int:n_int + n_q] = h * np.eye(n_q)
    Ad[n_int:, :n_int] = -Gam @ Kzeta
    Ad[n_int:, n_int:] = Phi - Gam @ Kz
    return Ad


@dataclass
class ClosedLoop:
    """One closed loop of a spec, as the certificates need it."""

    name: str
    kind: str
    states: tuple[str, ...]
    A_cl: Array
    build: Callable[[Any], Array]  # plant (other parameters) -> A_cl
    A: Array | None = None  # open loop and gain (state feedback only)
    B: Array | None = None
    K: Array | None = None
    x0: Array | None = None
    u0: Array | None = None
    limits: Array | None = None
    sample_time: float | None = None
    info: dict[str, Any] = field(default_factory=dict)


def _target(spec: Any, plant: Any, point: str | None) -> Array:
    """q_d: the operating point ``point``, else the task's target, else home."""
    from ctrlcheck.linearize import operating_point

    if point:
        q, _, _ = operating_point(spec, plant, point)
        return q
    task = spec.model.task
    q, _, _ = operating_point(spec, plant, "home")
    if task is not None:
        for c, v in task.target.items():
            if c not in plant.coordinates:
                raise spec.error(("task", "target", c), f"{c!r} is not a coordinate; the "
                                 f"plant's coordinates are {list(plant.coordinates)}")
            q[plant.coordinates.index(c)] = spec.value(("task", "target", c), v)
    return q


def closed_loop(ctx: Any, name: str, *, point: str | None = None) -> ClosedLoop:
    """Linearize the closed loop of controller ``name`` (state feedback or PD/PID on a plant).

    State feedback u = u* − K(x − x*) is linearized about its point in the
    independent coordinates (q, q̇), with K mapped as in
    `ctrlcheck.verify.closed_loop.closed_loop_family` (``gain_in_states``).
    """
    from ctrlcheck.linearize import linearize, pid_closed_loop, pid_open_loop
    from ctrlcheck.model import Plant
    from ctrlcheck.spec.schema import PD, PID, PIDTanh, StateFeedback

    spec = ctx.spec
    c = spec.model.controllers[name]
    base = ("controllers", name)
    if isinstance(c, StateFeedback):
        if c.K is None:
            raise spec.error(base, "the controller has no gain K (run `ctrlcheck tune` first)")
        from ctrlcheck.linearize import controller_gain

        K = spec.matrix(base + ("K",), c.K)
        pt = point or c.point or "home"
        ss = ctx.linearization(pt, "q")
        Kx, h = controller_gain(spec, ss, name)

        def build(model: Any) -> Array:
            s = linearize(model, spec, point=pt)
            return np.asarray(s.A - s.B @ s.gain_in_states(K, c.states), dtype=float)

        return ClosedLoop(name, "state_feedback", ss.states, ss.A - ss.B @ Kx, build,
                          A=ss.A, B=ss.B, K=Kx, x0=ss.x0, u0=ss.u0, limits=ss.input_limits,
                          sample_time=h, info={"point": pt})
    if isinstance(c, PD | PID | PIDTanh):
        model = ctx.model
        if not isinstance(model, Plant):
            raise spec.error(base, f"a {c.kind} controller needs a mechanical plant, "
                             f"not a {model.kind} model")
        n = model.n
        Kp = spec.gain_matrix(base + ("Kp",), c.Kp, n)
        Kv = spec.gain_matrix(base + ("Kv",), c.Kv, n)
        Ki = spec.gain_matrix(base + ("Ki",), c.Ki, n) if isinstance(c, PID) else None
        ta = (spec.value(base + ("alpha",), c.alpha) if isinstance(c, PIDTanh) else None)
        q_d = _target(spec, model, point)

        def build(model: Any) -> Array:
            A, _, _ = pid_closed_loop(model, q_d, Kp=Kp, Kv=Kv, Ki=Ki,
                                      gravity_compensation=c.gravity_compensation,
                                      tanh_alpha=ta)
            return A

        try:
            A, states, info = pid_closed_loop(model, q_d, Kp=Kp, Kv=Kv, Ki=Ki,
                                              gravity_compensation=c.gravity_compensation,
                                              tanh_alpha=ta)
        except (ValueError, np.linalg.LinAlgError) as exc:
            raise spec.error(base, f"cannot linearize the closed loop: {exc}") from None
        info.update({"Kp": Kp, "Kv": Kv, "Ki": Ki})
        A_ol, B_ol, K_ol = pid_open_loop(model, A, info)
        if isinstance(c, PID) and c.lyapunov_alpha is not None:
            info["lyapunov_alpha"] = spec.value(base + ("lyapunov_alpha",), c.lyapunov_alpha)
        return ClosedLoop(name, c.kind, states, A, build, A=A_ol, B=B_ol, K=K_ol,
                          u0=np.asarray(info["u_star"], dtype=float),
                          limits=np.asarray(model.input_limits, dtype=float), info=info,
                          sample_time=(spec.value(base + ("sample_time",), c.sample_time)
                                       if c.sample_time else None))
    raise spec.error(base, f"controller kind {c.kind!r} has no closed loop")  # pragma: no cover


def vertices(spec: Any) -> tuple[list[dict[str, float]], list[str]]:
    """List the vertices of the box of the spec's ``range:`` parameters, and their names.

    Parameters
    ----------
    spec
        The spec (`ctrlcheck.spec.Spec`).

    Returns
    -------
    tuple
        The vertices as ``{name: value}`` and the sorted parameter names.
    """
    names = sorted(spec.ranges)
    pts = [dict(zip(names, combo, strict=True))
           for combo in itertools.product(*(spec.ranges[k] for k in names))]
    return pts, names


def samples(spec: Any, count: int, seed: int) -> list[dict[str, float]]:
    """Draw the nominal point and ``count - 1`` seeded uniform samples of the parameter box.

    Parameters
    ----------
    spec
        The spec (`ctrlcheck.spec.Spec`).
    count
        Number of points, the nominal one included.
    seed
        Seed of `numpy.random.default_rng`.

    Returns
    -------
    list of dict
        ``{name: value}`` per point.
    """
    rng = np.random.default_rng(seed)
    names = sorted(spec.ranges)
    pts = [{k: float(spec.nominal[k]) for k in names}]
    for _ in range(max(count - 1, 0)):
        pts.append({k: float(rng.uniform(*spec.ranges[k])) for k in names})
    return pts
