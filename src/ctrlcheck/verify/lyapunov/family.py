"""The ``lyapunov`` check family: every certificate of every closed loop of a spec.

Ids ``lyapunov.<controller>.<check>`` with ``<check>`` one of ``decay``,
``decay_sdp``, ``discrete``, ``robust``, ``saturated`` (what each asserts:
`ctrlcheck.verify.lyapunov.certificates`). The certified ellipsoid of
``saturated`` is kept in the run's context (`saturated_certificate`); the
simulate stage reads it for ``lyapunov.<controller>.saturated_simulation``
(`ctrlcheck.simulate.ellipsoid_checks`). The (3.27) bound of Pérez Méndez 2022
is ``pid.<controller>.bound_matrix`` (`ctrlcheck.verify.pid_conditions`); the old
id ``lyapunov.<controller>.pid_bound`` is accepted as its alias
(`ctrlcheck.verify.aliases`).
"""

from __future__ import annotations

import fnmatch
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.verify import _lmi
from ctrlcheck.verify.lyapunov.certificates import (
    EQ_ROBUST,
    EQ_SATURATED,
    certify_decay,
    certify_decay_sdp,
    certify_discrete,
    certify_robust,
    certify_saturated,
)
from ctrlcheck.verify.lyapunov.loops import ClosedLoop, closed_loop, pid_discrete, samples, vertices
from ctrlcheck.verify.registry import CheckContext, register
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]

#: The SDP cross-check of the nominal rate runs for loops with at most this many states.
SDP_MAX_STATES = 16
#: At most 2**MAX_RANGED vertices for the robust certificate.
MAX_RANGED = 6
#: largest closed loop (states) for which the PD/PID saturated-ellipsoid SDP is attempted
SATURATED_MAX_STATES = 14
#: Options accepted under ``verify: {lyapunov...: {options: {...}}}``.
OPTIONS = {"sdp": bool, "samples": int, "seed": int, "directions": list, "simulations": int,
           "horizon": float, "rate_fraction": float, "bounds": dict}
#: The checks of one controller whose ``verify:`` entries carry options of this family.
CHECKS = ("decay", "decay_sdp", "discrete", "robust", "saturated", "saturated_simulation")


@dataclass(frozen=True)
class SaturatedCertificate:
    """The certified ellipsoid {xᵀPx ≤ 1} of one saturated loop, for the boundary simulations.

    Attributes
    ----------
    loop
        The linearized closed loop it certifies.
    P, beta, directions
        The ellipsoid, and ±β dⱼ on its boundary along each direction dⱼ.
    rate
        σ* = −max Re λ(A_cl), which sets the default simulation horizon.
    simulations, horizon, seed
        The spec's options (``simulations: 0`` asks for none; None: the default number,
        `ctrlcheck.simulate.boundary_search.sample_count`).
    common
        The details every result of the controller carries.
    """

    loop: ClosedLoop
    P: Array
    beta: float
    directions: Array
    rate: float
    simulations: int | None
    horizon: float | None
    seed: int
    common: dict[str, Any] = field(default_factory=dict)


def lyapunov_options(ctx: Any, name: str) -> dict[str, Any]:
    """Read the options of controller ``name`` from the ``verify:`` entries of its checks.

    Parameters
    ----------
    ctx
        A `ctrlcheck.verify.registry.CheckContext` (its ``entries``).
    name
        A controller of the spec.

    Returns
    -------
    dict
        Option name -> value (typed as `OPTIONS`), plus ``point`` if an entry gives one.
    """
    out: dict[str, Any] = {}
    ids = [f"lyapunov.{name}.{s}" for s in CHECKS]
    for e in ctx.entries:
        key = e.get("key", "")
        if e.get("controller") not in (None, name):
            continue
        if not any(fnmatch.fnmatchcase(i, key) or i.startswith(key.rstrip("*").rstrip(".")
                                                                 + ".") for i in ids):
            continue
        for k, v in (e.get("options") or {}).items():
            if k not in OPTIONS:
                raise ctx.spec.error(("verify", key, "options", k),
                                     f"unknown option {k!r} for the lyapunov checks; known: "
                                     f"{sorted(OPTIONS)}")
            typ = OPTIONS[k]
            ok = isinstance(v, typ) or (typ is float and isinstance(v, int | float)
                                        and not isinstance(v, bool))
            if not ok:
                raise ctx.spec.error(("verify", key, "options", k),
                                     f"expected {typ.__name__}, found {v!r}")
            out[k] = v
        if e.get("point"):
            out["point"] = e["point"]
    return out


def loop_of(ctx: Any, name: str, point: str | None) -> ClosedLoop:
    """`closed_loop` of controller ``name`` at ``point``, computed once per context.

    Parameters
    ----------
    ctx
        A `ctrlcheck.verify.registry.CheckContext`.
    name
        A controller of the spec.
    point
        Operating point (None: the controller's own, or the task's target).

    Returns
    -------
    ClosedLoop
        The linearized loop.
    """
    return ctx.memo(("lyapunov.closed_loop", name, point),  # type: ignore[no-any-return]
                    lambda: closed_loop(ctx, name, point=point))


def with_details(r: CheckResult, extra: Mapping[str, Any]) -> CheckResult:
    """``r`` with the keys of ``extra`` added to its details (existing keys win).

    Parameters
    ----------
    r
        A result.
    extra
        Details to add.

    Returns
    -------
    CheckResult
        A copy of ``r``.
    """
    d = dict(r.details)
    for k, v in extra.items():
        d.setdefault(k, v)
    return CheckResult(r.check_id, r.verdict, r.measured, r.bound, r.sense, r.margin,
                       r.equation, d)


def _common(cl: ClosedLoop, name: str) -> dict[str, Any]:
    return {"controller": name, "kind": cl.kind, **{k: v for k, v in cl.info.items()
                                                    if k in ("point", "q_d", "q_star")}}


def check_lyapunov(ctx: Any, name: str) -> list[CheckResult]:
    """Every Lyapunov certificate of controller ``name`` in ``ctx.spec``.

    Parameters
    ----------
    ctx
        A `ctrlcheck.verify.registry.CheckContext`.
    name
        A controller of the spec (``state_feedback`` with K, or ``pd``/``pid``/
        ``pid_tanh`` on a mechanical plant).

    Returns
    -------
    list of CheckResult
        ``lyapunov.<name>.decay`` always; ``decay_sdp`` (≤ `SDP_MAX_STATES`
        states unless ``options: {sdp: ...}``), ``discrete`` (with a sample time),
        ``robust`` (with ``range:`` parameters), ``saturated`` (state feedback or
        PD/PID with input limits on every input). The boundary simulations of the
        saturated certificate are `ctrlcheck.simulate.ellipsoid_checks`.
    """
    from ctrlcheck.synthesize.state_feedback import zoh

    opts = lyapunov_options(ctx, name)
    cl = loop_of(ctx, name, opts.get("point"))
    pre = f"lyapunov.{name}"
    common = _common(cl, name)
    out = [with_details(certify_decay(cl.A_cl, check_id=f"{pre}.decay", states=cl.states),
                        common)]
    if opts.get("sdp", cl.A_cl.shape[0] <= SDP_MAX_STATES):
        out.append(with_details(certify_decay_sdp(cl.A_cl, check_id=f"{pre}.decay_sdp",
                                                  states=cl.states), common))
    if cl.sample_time and cl.A is not None and cl.B is not None and cl.K is not None:
        if cl.kind == "state_feedback":
            Phi, Gam = zoh(cl.A, cl.B, cl.sample_time)
            Ad = Phi - Gam @ cl.K
        else:  # PD / PID: plant held by ZOH, integral summed by the controller
            n_int = np.asarray(cl.info["Ki"]).shape[0] if cl.info.get("Ki") is not None else 0
            Ad = pid_discrete(cl.A, cl.B, cl.K, cl.sample_time, n_int)
        out.append(with_details(certify_discrete(Ad, sample_time=cl.sample_time,
                                                 check_id=f"{pre}.discrete", states=cl.states),
                                common))
    if ctx.spec.ranges:
        out.append(with_details(_robust(ctx, cl, opts, f"{pre}.robust"), common))
    sat, _ = _saturated_entry(ctx, name)
    if sat is not None:
        out.append(with_details(sat, common))
    return out


def saturated_certificate(ctx: Any, name: str) -> SaturatedCertificate | None:
    """Return the certified ellipsoid of ``lyapunov.<name>.saturated`` (computed once).

    Parameters
    ----------
    ctx
        A `ctrlcheck.verify.registry.CheckContext`.
    name
        A controller of the spec.

    Returns
    -------
    SaturatedCertificate or None
        None when the loop has no saturated check or it certified nothing.
    """
    return _saturated_entry(ctx, name)[1]


def _saturated_entry(ctx: Any, name: str
                     ) -> tuple[CheckResult | None, SaturatedCertificate | None]:
    """Compute (result of ``saturated``, its certificate) once per controller."""

    def compute() -> tuple[CheckResult | None, SaturatedCertificate | None]:
        opts = lyapunov_options(ctx, name)
        cl = loop_of(ctx, name, opts.get("point"))
        if cl.limits is None or not cl.limits.size or not np.all(np.isfinite(cl.limits)):
            return None, None
        pre = f"lyapunov.{name}"
        if cl.kind == "state_feedback":
            res, cert = _saturated(ctx, cl, opts, pre)
        else:
            res, cert = _saturated_pid(ctx, cl, opts, pre)
        if cert is None:
            return res, None
        return res, SaturatedCertificate(
            cl, np.asarray(cert["P"], dtype=float), float(cert["beta"]),
            np.asarray(cert["directions"], dtype=float), -_lmi.abscissa(cl.A_cl),
            None if opts.get("simulations") is None else int(opts["simulations"]),
            opts.get("horizon"), int(opts.get("seed", 0)),
            _common(cl, name))

    return ctx.memo(("lyapunov.saturated", name), compute)  # type: ignore[no-any-return]


def _robust(ctx: Any, cl: ClosedLoop, opts: Mapping[str, Any], check_id: str) -> CheckResult:
    spec = ctx.spec
    if len(spec.ranges) > MAX_RANGED:
        return CheckResult.inconclusive(
            check_id, reason=f"{len(spec.ranges)} parameters have ranges; the vertex "
            f"certificate is limited to {MAX_RANGED} (2**{MAX_RANGED} vertices)",
            equation=EQ_ROBUST)
    model = ctx.model
    t0 = time.perf_counter()
    vpts, _ = vertices(spec)
    spts = samples(spec, int(opts.get("samples", 16)), int(opts.get("seed", 0)))
    Vs, Ss = [], []
    try:
        for p in vpts:
            Vs.append(cl.build(model.with_params(**p)))
        for p in spts:
            Ss.append(cl.build(model.with_params(**p)))
    except Exception as exc:  # linearization / model errors at a box point
        return CheckResult.inconclusive(
            check_id, reason=f"cannot build the closed loop at a point of the parameter box: "
            f"{type(exc).__name__}: {exc}", equation=EQ_ROBUST)
    t_lin = time.perf_counter() - t0
    r = certify_robust(Vs, check_id=check_id, samples=Ss, vertex_points=vpts,
                       sample_points=spts, nominal=cl.A_cl, states=cl.states)
    return with_details(r, {"ranges": {k: list(v) for k, v in spec.ranges.items()},
                            "linearization_time": t_lin})


def _directions(ctx: Any, cl: ClosedLoop, names: Sequence[str]) -> Array:
    """Stack unit vectors along the named states (a `SpecError` for a name not a state)."""
    D = []
    for s in names:
        if s not in cl.states:
            raise ctx.spec.error(("verify",), f"direction {s!r} is not a state; the states "
                                 f"are {list(cl.states)}")
        d = np.zeros(len(cl.states))
        d[cl.states.index(s)] = 1.0
        D.append(d)
    return np.array(D)


def _box(ctx: Any, cl: ClosedLoop, box: Mapping[str, Any]) -> Array:
    """|x_k| ≤ b_k per named state, ∞ elsewhere (a `SpecError` for a name that is not a state)."""
    bounds = np.full(len(cl.states), np.inf)
    for s, b in box.items():
        if s not in cl.states:
            raise ctx.spec.error(("verify",), f"bound on {s!r}: not a state; the states "
                                 f"are {list(cl.states)}")
        bounds[cl.states.index(s)] = float(b)
    return bounds


def _saturated(ctx: Any, cl: ClosedLoop, opts: Mapping[str, Any], pre: str
               ) -> tuple[CheckResult, dict[str, Any] | None]:
    assert cl.A is not None and cl.B is not None and cl.K is not None
    assert cl.u0 is not None and cl.limits is not None and cl.x0 is not None
    plant = ctx.model
    nq = len(cl.states) // 2
    names = opts.get("directions")
    default_dirs = names is None
    if names is None:
        from ctrlcheck.model import Plant

        if isinstance(plant, Plant):
            Bq = plant.input_matrix(cl.x0[:nq])
            names = [plant.coordinates[i] for i in range(nq) if not np.any(Bq[i] != 0)]
        names = names or list(cl.states[:nq])
    D = _directions(ctx, cl, names)
    box = opts.get("bounds")
    if box is None and default_dirs:
        # the default directions are the unactuated coordinates (pendulum tilts): keep the
        # ellipsoid where they stay within ±90°, above the horizontal, where the upright
        # linearization is meant to hold (``options: {bounds: {}}`` removes it)
        box = {s: math.pi / 2 for s in names}
    bounds = _box(ctx, cl, box) if box else None
    u0 = cl.limits - np.abs(cl.u0)
    return certify_saturated(cl.A, cl.B, cl.K, u0, D, check_id=f"{pre}.saturated",
                             states=cl.states, direction_names=names, bounds=bounds,
                             rate_fraction=float(opts.get("rate_fraction", 1e-2)))


_PID_NOTE = ("u = u* + v, u* = g(q*) the equilibrium torque, v = -K x; the limits of v are "
             "[-u_max - u*, u_max - u*], certified with the symmetric v_limit = "
             "u_max - |u*| (sound: smaller); Coulomb friction is left out of the "
             "linearization (pid_closed_loop). The ellipsoid is certified for the "
             "linearized saturated loop; the nonlinear arm is tested by the boundary "
             "simulations (saturated_simulation). certified_error_deg = 180/pi/sqrt(P_ii) "
             "along each q~_i; restrict with options: {bounds: {e_<q>: rad}}")


def _saturated_pid(ctx: Any, cl: ClosedLoop, opts: Mapping[str, Any], pre: str
                   ) -> tuple[CheckResult, dict[str, Any] | None]:
    """Certify the saturated-input ellipsoid of a PD/PID loop (manipulator effort limits).

    u = u* + v, u* = Bq⁻¹ḡ(q*) and v = −Kx (`ctrlcheck.linearize.pid_open_loop`); the
    actuator clips u at ±u_max, i.e. v at [−u_max − u*, u_max − u*]. The symmetric level
    v̄ = u_max − |u*| lies inside that interval, so sat_v̄(v) = sat(u* + v) − u*
    wherever |v| ≤ v̄ and the sector condition for the level v̄ is sound
    (the state-feedback case does the same, `_saturated`). v̄ᵢ ≤ 0 (the limit cannot
    even hold the arm against gravity at q*) is INCONCLUSIVE. Default directions: the
    position errors q̃ᵢ; ``details.certified_error_deg`` is the largest |q̃ᵢ| [deg]
    along each coordinate direction, 1/√Pᵢᵢ (tq̃ᵢ eᵢ ∈ {xᵀPx ≤ 1} iff t ≤ 1/√Pᵢᵢ).
    """
    assert cl.A is not None and cl.B is not None and cl.K is not None
    assert cl.u0 is not None and cl.limits is not None
    plant = ctx.model
    nq = plant.n
    ofs = len(cl.states) - 2 * nq  # the integral states come first
    names = opts.get("directions") or [cl.states[ofs + i] for i in range(nq)]
    D = _directions(ctx, cl, names)
    bounds = _box(ctx, cl, opts["bounds"]) if opts.get("bounds") else None
    vbar = cl.limits - np.abs(cl.u0)
    extra: dict[str, Any] = {
        "u_star": cl.u0, "input_limits": cl.limits, "v_limit": vbar,
        "inputs": list(plant.inputs),
        "note": _PID_NOTE + ("; pid_tanh: linearized law (gains × α/2)"
                             if cl.kind == "pid_tanh" else "")}
    check_id = f"{pre}.saturated"
    states = {"states": list(cl.states)}
    if np.any(vbar <= 0):
        bad = [f"{plant.inputs[i]}: u_max = {cl.limits[i]:.6g}, |g(q*)| = "
               f"{abs(cl.u0[i]):.6g}" for i in np.flatnonzero(vbar <= 0)]
        return CheckResult.inconclusive(
            check_id, reason="the effort limit does not exceed the torque that holds the arm "
            "at the target against gravity (" + "; ".join(bad) + "): no margin is left for "
            "the feedback", equation=EQ_SATURATED, details={**extra, **states}), None
    max_states = int(opts.get("saturated_max_states", SATURATED_MAX_STATES))
    if len(cl.states) > max_states:
        # the SDP's cost grows like n^6 (18-21-state arm PID loops took 50-100 s per solve,
        # re-solved at a tighter tolerance when inaccurate): a budget by size, not by seconds
        return CheckResult.inconclusive(
            check_id, reason=f"not attempted: the loop has {len(cl.states)} states, more than "
            f"the {max_states} the saturated-ellipsoid SDP is run for (raise it with the "
            "verify option saturated_max_states)", equation=EQ_SATURATED,
            details={**extra, **states}), None
    res, cert = certify_saturated(cl.A, cl.B, cl.K, vbar, D, check_id=check_id,
                                  states=cl.states, direction_names=names, bounds=bounds,
                                  rate_fraction=float(opts.get("rate_fraction", 1e-2)))
    if "P" in res.details:
        P = np.asarray(res.details["P"], dtype=float)
        extra["certified_error_deg"] = {
            plant.coordinates[i]: math.degrees(1 / math.sqrt(P[ofs + i, ofs + i]))
            for i in range(nq)}
    return with_details(res, extra), cert


def has_closed_loop(spec: Any) -> bool:
    """Whether the spec has a loop to certify (state feedback with K, or PD/PID on a plant).

    Parameters
    ----------
    spec
        The spec.

    Returns
    -------
    bool
        True when `lyapunov_controllers` may be non-empty.
    """
    from ctrlcheck.spec.schema import PD, PID, LinearPlant, PIDTanh, StateFeedback

    for c in spec.model.controllers.values():
        if isinstance(c, StateFeedback) and c.K is not None:
            return True
        if isinstance(c, PD | PID | PIDTanh) and not isinstance(spec.model.plant, LinearPlant):
            return True
    return False


def lyapunov_controllers(spec: Any) -> list[str]:
    """List the controllers whose closed loops the family certifies, in spec order.

    Parameters
    ----------
    spec
        The spec.

    Returns
    -------
    list of str
        State feedback with a gain K; PD/PID/pid_tanh on a mechanical plant.
    """
    from ctrlcheck.spec.schema import StateFeedback

    out = []
    for name, c in spec.model.controllers.items():
        if isinstance(c, StateFeedback) and c.K is None:
            continue
        if not isinstance(c, StateFeedback) and spec.model.plant.kind == "linear":
            continue
        out.append(name)
    return out


@register("lyapunov", applies=has_closed_loop, order=60)
def lyapunov_family(ctx: CheckContext) -> list[CheckResult]:
    """Lyapunov certificates (decay, discrete, robust, saturated) of every closed loop."""
    out: list[CheckResult] = []
    for name in lyapunov_controllers(ctx.spec):
        out += check_lyapunov(ctx, name)
    return out
