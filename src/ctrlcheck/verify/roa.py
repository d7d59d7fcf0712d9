"""Certified region of attraction of the nonlinear, saturated loop (``roa.<c>.certified``).

For the closed loop ẋ = f(x) of a controller (the derived nonlinear plant, the
controller as it runs in continuous time, actuator saturation, viscous
friction) and the quadratic Lyapunov candidate V(x) = (x − x*)ᵀP(x − x*) of the
linear certificate, the check proves the largest level ρ it can such that

    V̇(x) = ∇V(x)·f(x) < 0   for every x with 0 < V(x) ≤ ρ,

so that the sublevel set Ω_ρ = {V ≤ ρ} is positively invariant and every
trajectory starting in it converges to x* (Khalil, *Nonlinear Systems*, 3rd ed.,
Prentice Hall 2002, Thm 4.1 and the estimate of the region of attraction of
sec. 8.2: Ω_ρ ⊂ region of attraction). The proof is a branch and bound over
boxes covering Ω_ρ (`ctrlcheck.verify._roa_search`): every box is either
outside Ω_ρ or carries an interval enclosure of V̇ below zero (a certified
linearization remainder near x*, where V̇ → 0). The search runs in float
intervals; every box it closes is then re-proved in ``arb`` ball arithmetic
(python-flint, outward rounding), and only that proof makes the result pass.

Every budget counts work (boxes evaluated, over all levels: ``max_boxes``), so a
certificate is the same on any machine and under any load; a wall-clock limit
(``time_budget``) can only end the run with `ctrlcheck.errors.WallClockLimit`.

Bisection on ρ is done by the branch and bound itself: it minimizes V over the
boxes where V̇ < 0 is not proved, so it returns a bracket ρ ≤ ρ* < ρ_refuted,
where ρ_refuted is V at a state with V̇ ≥ 0 (a counterexample, re-evaluated in
arb) and ρ is within the requested relative gap of it; the level reported is
the one proved in arb.

P is the solution of the continuous Lyapunov equation A_clᵀP + PA_cl = −Q of
the linearized closed loop (`ctrlcheck.verify.lyapunov.closed_loop`), with
Q = I by default (``options: {lyapunov_q: decay}`` uses the P of the
``lyapunov.<c>.decay`` certificate instead).

Applies to unconstrained mechanical plants without Coulomb friction, under a
``state_feedback`` controller written over (q, q̇) or a ``pd`` / ``pid``
controller (not ``pid_tanh``); other loops are reported as not applicable
(inconclusive with the reason).
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ctrlcheck.errors import ModelError
from ctrlcheck.verify import roa_enclosures as E
from ctrlcheck.verify import roa_search as S
from ctrlcheck.verify._intervals import arb_description
from ctrlcheck.verify.registry import CheckContext, register
from ctrlcheck.verify.result import CheckResult, Verdict
from ctrlcheck.verify.roa_loop import NotApplicable, RoaLoop, loop_of
from ctrlcheck.verify.roa_options import (
    GAP,
    default_max_boxes,
    min_extent_of,
    options_for,
    spec_clock,
)
from ctrlcheck.verify.wallclock import WallClock

__all__ = ["NotApplicable", "RoaCertificate", "RoaLoop", "asked_controllers", "candidate_P",
           "certificate_for", "certify", "loop_of", "min_extent_of", "options_for", "result_of",
           "spec_clock", "without_timing"]

Array = NDArray[np.float64]

EQUATION = ("V̇ = ∇V·f < 0 on {0 < V ≤ ρ}, V = (x − x*)ᵀP(x − x*): Ω_ρ lies in the region of "
            "attraction (Khalil, Nonlinear Systems, 3rd ed., 2002, Thm 4.1, sec. 8.2)")


def arithmetic_description() -> str:
    """Which arithmetic proves the certificate, for its ``arithmetic`` field.

    Returns
    -------
    str
        The description (library versions included).
    """
    return ("float64 intervals in numpy, every end rounded outward by one ulp (IEEE 754 "
            "correct rounding; sin/cos by Taylor with a rigorous error bound, no libm), "
            "constant matrices and the sublevel-set cover in " + arb_description())


#: Default half-widths of the search box: angles, lengths, velocities, integrals (SI).
DEFAULT_BOX = {"revolute": math.pi, "prismatic": 5.0, "velocity": 20.0, "integral": 20.0}

#: Decay rate fraction of the saturated-ellipsoid candidate: a P with a decay margin (the
#: default 1e-2 of the lyapunov family gives a nearly marginal V̇ that no nonlinear
#: remainder survives; measured on the cart-pole: 0.3 certifies 7.4°, 0.6 less).
SATURATED_RATE = 0.3


def default_candidate(rl: RoaLoop) -> str:
    """``saturated`` for a state feedback with input limits, else ``identity``.

    Parameters
    ----------
    rl
        The loop.

    Returns
    -------
    str
        The ``lyapunov_q`` used by ``auto``.
    """
    cl = rl.linear
    if rl.kind == "state_feedback" and cl is not None and cl.limits is not None and \
            cl.limits.size and np.all(np.isfinite(cl.limits)):
        return "saturated"
    return "identity"


def candidate_P(rl: RoaLoop, *, lyapunov_q: str = "auto") -> Array:
    """P of V = eᵀPe from a linear certificate of the loop.

    ``identity``: A_clᵀP + PA_cl = −I (Lyapunov equation); ``decay``: the P of the
    ``lyapunov.<c>.decay`` certificate; ``saturated``: the P of the saturated
    ellipsoid certificate (`ctrlcheck.verify.lyapunov.certify_saturated`, largest
    invariant ellipsoid along the unactuated coordinates, decay fraction
    `SATURATED_RATE`); ``auto``: `default_candidate`.

    Parameters
    ----------
    rl
        The loop.
    lyapunov_q
        ``auto``, ``identity``, ``decay`` or ``saturated``.

    Returns
    -------
    numpy.ndarray
        P, symmetric, scaled to max |Pᵢⱼ| = 1.

    Raises
    ------
    ModelError
        For an unknown ``lyapunov_q`` or a certificate that gives no P.
    """
    if lyapunov_q == "auto":
        try:
            return candidate_P(rl, lyapunov_q=default_candidate(rl))
        except ModelError:
            return candidate_P(rl, lyapunov_q="identity")
    if lyapunov_q == "saturated":
        from ctrlcheck.verify.lyapunov import certify_saturated

        cl = rl.linear
        n = len(rl.states) // 2
        Bq = cl.B[n:]
        dirs = [i for i in range(n) if not np.any(np.abs(Bq[i]) > 1e-12 * np.abs(Bq).max())]
        dirs = dirs or list(range(n))
        D = np.zeros((len(dirs), len(rl.states)))
        for row, i in enumerate(dirs):
            D[row, i] = 1.0
        _, cert = certify_saturated(cl.A, cl.B, cl.K, cl.limits - np.abs(cl.u0), D,
                                    rate_fraction=SATURATED_RATE)
        if cert is None:
            raise ModelError(f"{rl.name}: the saturated ellipsoid certificate gave no P")
        P = np.asarray(cert["P"], float)
    elif lyapunov_q == "decay":
        from ctrlcheck.verify.lyapunov import certify_decay

        r = certify_decay(rl.A_cl, states=rl.states)
        Pd = r.details.get("P")
        if Pd is None:
            raise ModelError(f"{rl.name}: the decay certificate gave no P")
        P = np.asarray(Pd, float)
    elif lyapunov_q == "identity":
        P = scipy.linalg.solve_continuous_lyapunov(rl.A_cl.T, -np.eye(len(rl.states)))
    else:
        raise ModelError("lyapunov_q must be 'auto', 'identity', 'decay' or 'saturated' "
                         f"(got {lyapunov_q!r})")
    P = 0.5 * (P + P.T)
    return np.asarray(P / float(np.abs(P).max()), dtype=float)


@dataclass(frozen=True)
class RoaCertificate:
    """The certificate of one loop (the JSON contract of ``ctrlcheck roa``)."""

    controller: str
    states: tuple[str, ...]
    units: tuple[str, ...]
    x_star: Array
    P: Array
    level: float
    level_refuted: float
    counterexample: Array | None
    verdict: Verdict
    reason: str
    arithmetic: str
    boxes: int
    time_s: float
    search_box: Array
    proof: Mapping[str, Any]

    @property
    def extent(self) -> dict[str, float]:
        """Largest certified deviation along each state axis, other states at x* (SI).

        Returns
        -------
        dict
            State name to √(ρ/Pᵢᵢ) (SI).
        """
        return {s: float(math.sqrt(max(self.level, 0.0) / self.P[i, i]))
                for i, s in enumerate(self.states)}

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON contract: states, candidate, P, level, certified_extent, verdict, ...

        Returns
        -------
        dict
            JSON-ready fields (docs/roa.md).
        """
        ext = self.extent
        deg = {s: math.degrees(v) for (s, v), u in zip(ext.items(), self.units, strict=True)
               if u == "rad"}
        cex = None
        if self.counterexample is not None:
            cex = {s: float(v) for s, v in zip(self.states, self.counterexample + self.x_star,
                                               strict=True)}
        return {"states": list(self.states), "candidate": "quadratic", "P": self.P.tolist(),
                "level": self.level, "certified_extent": ext, "verdict": self.verdict.value,
                "arithmetic": self.arithmetic, "boxes": self.boxes,
                "time_s": round(self.time_s, 3),
                "certified_extent_deg": deg, "units": dict(zip(self.states, self.units,
                                                               strict=True)),
                "x_star": self.x_star.tolist(),
                "level_refuted": None if not math.isfinite(self.level_refuted)
                else self.level_refuted,
                "counterexample": cex, "search_box": self.search_box.tolist(),
                "proof": dict(self.proof), "reason": self.reason}


def _box(rl: RoaLoop, given: Mapping[str, Any] | None) -> Array:
    half = np.array([DEFAULT_BOX[k] for k in rl.box_kind], float)
    for k, v in (given or {}).items():
        if k not in rl.states:
            raise ModelError(f"search_box: {k!r} is not a state; the states are "
                             f"{list(rl.states)}")
        half[rl.states.index(k)] = float(v)
    return half


def certify(rl: RoaLoop, P: Array, *, search_box: Mapping[str, Any] | None = None,
            max_boxes: int | None = None, gap: float = GAP,
            goal_extent: Mapping[str, float] | None = None,
            clock: WallClock | None = None, time_budget: float | None = None
            ) -> RoaCertificate:
    """Prove the largest level ρ with V̇ < 0 on {0 < V ≤ ρ} (see the module docstring).

    Parameters
    ----------
    rl
        The loop (`loop_of`).
    P
        The candidate (symmetric; it need not be a Lyapunov matrix: a candidate
        that is not is refuted with a counterexample).
    search_box
        Half-width per state (SI) of the region searched; the level is capped at
        the largest sublevel set inside it.
    max_boxes, gap
        Work budget (boxes evaluated by the search, all levels together; default
        `ctrlcheck.verify.roa_options.default_max_boxes` of the loop's dimension) and
        the relative gap between the proved and the refuted level at which it stops.
    goal_extent
        Extents per state (SI) at which the search may stop (the level
        maxᵢ mᵢ² Pᵢᵢ gives them), e.g. the spec's ``min_extent``.
    clock, time_budget
        Optional wall-clock limit (a running `WallClock`, or seconds from now; the
        latter is the former meaning of ``time_budget``, kept for callers): reaching
        it raises `ctrlcheck.errors.WallClockLimit` (no certificate), it never
        changes one.

    Returns
    -------
    RoaCertificate
        PASS only when the level is proved in arb and the search closed; FAIL
        when the linearized loop is unstable or the candidate is refuted at every
        level (a counterexample arbitrarily close to x*); INCONCLUSIVE otherwise.
    """
    t0 = time.monotonic()  # for the time_s report only
    if max_boxes is None:
        max_boxes = default_max_boxes(len(rl.states))
    if clock is None and time_budget is not None:
        clock = WallClock(time_budget, what=f"time_budget = {time_budget:g} s", started=t0)
    P = np.asarray(P, float)
    P = 0.5 * (P + P.T)
    enc = E.Enclosures(rl.loop)
    half = _box(rl, search_box)
    common: dict[str, Any] = dict(controller=rl.name, states=rl.states, units=rl.units,
                                  x_star=rl.x_star, P=P, arithmetic=arithmetic_description(),
                                  search_box=half)
    J0 = _check_linearization(rl, enc)
    early = _refuted_at_x_star(rl, enc, P, common, t0)
    if early is not None:
        return early
    frame = E.Frame.of(P, J0)
    rho_max = float(np.min(half**2 / np.diag(np.linalg.inv(P))))
    goal = max((float(v) ** 2 * P[rl.states.index(k), rl.states.index(k)]
                for k, v in (goal_extent or {}).items() if k in rl.states), default=math.inf)
    res = S.search(enc, frame, rho_max, gap=gap, max_boxes=max_boxes,
                   wstar=enc.w_at_zero(), goal=goal * (1 + 1e-9), clock=clock)
    cex = res.counterexample
    if cex is not None and not S.confirm_counterexample(enc, P, cex)[0]:
        cex = None  # not confirmed in arb: keep the bracket from the search only
    level = res.level_lower if res.level_lower > 0 and \
        S.covered_cube_ok(frame, res.level_lower, res.cube) else 0.0
    pinfo = {"search_boxes": res.boxes, "search_s": round(res.time_s, 3),
             "leaves": len(res.leaves), "leaves_by_method": res.by_tag,
             "search_closed": res.closed, "stopped": res.stopped, "gap": gap,
             "max_boxes": max_boxes,
             "level_search": res.level_lower,
             "restarts": res.restarts, "levels_tried": res.levels_tried,
             "frame": "e = T z, TᵀPT ≈ I (boxes in z)"}
    return _verdict(common, level, res, cex, rho_max, (gap, max_boxes), pinfo,
                    time.monotonic() - t0)


def _check_linearization(rl: RoaLoop, enc: E.Enclosures) -> Array:
    """Return the Jacobian at x*, after checking x* is an equilibrium with the linear A_cl."""
    f0 = enc.f_points(np.zeros((1, len(rl.states))))[0]
    J0 = enc.jacobian_at_zero()
    if np.abs(f0).max() > 1e-8 * max(1.0, float(np.abs(J0).max())):
        raise ModelError(f"{rl.name}: x* is not an equilibrium of the nonlinear loop "
                         f"(|f(x*)| = {np.abs(f0).max():.3g})")
    if np.abs(J0 - rl.A_cl).max() > 1e-6 * max(1.0, float(np.abs(rl.A_cl).max())):
        raise ModelError(f"{rl.name}: the Jacobian of the nonlinear loop differs from the "
                         f"linearized A_cl by {np.abs(J0 - rl.A_cl).max():.3g}")
    return J0


def _refuted_at_x_star(rl: RoaLoop, enc: E.Enclosures, P: Array, common: dict[str, Any],
                       t0: float) -> RoaCertificate | None:
    """FAIL for an unstable linearization or a V that is not a Lyapunov function at x*."""
    lam = np.linalg.eigvals(rl.A_cl)
    if np.max(lam.real) >= 0:
        return RoaCertificate(**common, level=0.0, level_refuted=0.0, counterexample=None,
                              verdict=Verdict.FAIL, reason="the linearized closed loop has an "
                              f"eigenvalue with Re = {np.max(lam.real):.4g} >= 0: x* is not "
                              "asymptotically stable", boxes=0,
                              time_s=time.monotonic() - t0, proof={})
    eigP = np.linalg.eigvalsh(P)
    wq, vq = np.linalg.eigh(P @ rl.A_cl + rl.A_cl.T @ P)
    if eigP[0] > 0 and wq[-1] < 0:
        return None
    # refuted near x*: V is not positive definite or V̇ is not negative definite there
    v = vq[:, -1] if eigP[0] > 0 else np.linalg.eigh(P)[1][:, 0]
    for scale in 10.0 ** -np.arange(2, 9):
        e = v * scale
        ok, Vu, vdl = S.confirm_counterexample(enc, P, e)
        if ok or eigP[0] <= 0:
            return RoaCertificate(**common, level=0.0, level_refuted=max(Vu, 0.0),
                                  counterexample=e, verdict=Verdict.FAIL,
                                  reason="the candidate is refuted at every level: "
                                  + ("P is not positive definite" if eigP[0] <= 0 else
                                     f"V̇ >= 0 (lower end {vdl:.3g}, arb) at a state with "
                                     f"V = {Vu:.3g} next to x*"),
                                  boxes=0, time_s=time.monotonic() - t0, proof={})
    return RoaCertificate(**common, level=0.0, level_refuted=math.inf, counterexample=None,
                          verdict=Verdict.INCONCLUSIVE, reason="PA + AᵀP is not negative "
                          "definite but no counterexample was confirmed", boxes=0,
                          time_s=time.monotonic() - t0, proof={})


def _verdict(common: dict[str, Any], level: float, res: S.SearchResult, cex: Array | None,
             rho_max: float, budget: tuple[float, int], pinfo: dict[str, Any], elapsed: float
             ) -> RoaCertificate:
    """PASS when the proved level is the best of V (search box, or within the gap)."""
    gap, max_boxes = budget
    if level <= 0:
        why = f"no level was closed within the budget of {max_boxes} boxes (max_boxes)" \
            if res.level_lower <= 0 else \
            "the cover of the sublevel set by the cube of boxes was not proved in arb"
        return RoaCertificate(**common, level=0.0, level_refuted=res.level_upper,
                              counterexample=cex, verdict=Verdict.INCONCLUSIVE, reason=why,
                              boxes=res.boxes, time_s=elapsed, proof=pinfo)
    full = level >= rho_max * (1 - 1e-5)
    refuted_close = math.isfinite(res.level_upper) and level >= (1 - gap) * res.level_upper
    if full:
        why = "the largest sublevel set inside the search box is certified"
    elif refuted_close:
        why = (f"V̇ >= 0 at a state with V = {res.level_upper:.4g} (the refuted level), within "
               f"the gap {gap} of the proved level")
    elif res.stopped == "goal":
        why = ("the search stopped once the proved level reached the goal (min_extent); "
               "the levels above it were not tried, the level given is proved")
    else:
        why = ("the levels above the proved one were not decided within the budget of "
               f"{max_boxes} boxes (max_boxes; no counterexample closer than the gap {gap}); "
               "the level given is proved")
    return RoaCertificate(**common, level=level, level_refuted=res.level_upper,
                          counterexample=cex, verdict=Verdict.PASS if full or refuted_close
                          else Verdict.INCONCLUSIVE, reason=why, boxes=res.boxes,
                          time_s=elapsed, proof=pinfo)


# ===== the check family =======================================================================
def certificate_for(ctx: CheckContext, name: str, opts: Mapping[str, Any] | None = None,
                    *, clock: WallClock | None = None) -> RoaCertificate:
    """Return the certificate of controller ``name`` with the spec's options (memoized).

    Parameters
    ----------
    ctx
        The check context.
    name
        The controller.
    opts
        The options (default: the spec's, `options_for`).
    clock
        A wall-clock limit already running (``ctrlcheck roa --time-budget``); default:
        the spec's ``time_budget`` (`spec_clock`), started when the certificate is
        computed, else none. Reaching it raises `ctrlcheck.errors.WallClockLimit`.

    Returns
    -------
    RoaCertificate
        The certificate.

    Raises
    ------
    NotApplicable
        When the loop is outside what the certificate handles.
    WallClockLimit
        When the wall-clock limit is reached (no certificate).
    """
    o = dict(options_for(ctx, name)) if opts is None else dict(opts)
    if o.get("candidate", "quadratic") != "quadratic":
        raise NotApplicable(f"candidate {o['candidate']!r} is not implemented (quadratic only)")

    def run() -> RoaCertificate:
        wall = clock if clock is not None else spec_clock(ctx, name)  # covers the loop and P
        coul = str(o.get("coulomb", "refuse"))
        if coul not in ("refuse", "ignore"):
            raise ModelError(f"option coulomb must be 'refuse' or 'ignore' (got {coul!r})")
        rl = loop_of(ctx, name, coulomb=coul)
        P = candidate_P(rl, lyapunov_q=str(o.get("lyapunov_q", "auto")))
        box = {k: ctx.spec.value(("verify", "roa", "options", "search_box", k), v)
               for k, v in (o.get("search_box") or {}).items()}
        mb = o.get("max_boxes")
        cert = certify(rl, P, search_box=box, max_boxes=None if mb is None else int(mb),
                       gap=float(o.get("gap", GAP)), goal_extent=min_extent_of(ctx, name, o),
                       clock=wall)
        if coul == "ignore" and np.any(np.asarray(getattr(ctx.model, "friction", {}).get(
                "coulomb", 0.0)) != 0):
            from dataclasses import replace

            cert = replace(cert, reason=cert.reason + "; Coulomb friction left out "
                           "(options: coulomb: ignore): the certificate is about the loop "
                           "with viscous friction only")
        return cert

    key = ("roa", name, tuple(sorted((k, repr(v)) for k, v in o.items())))
    return ctx.memo(key, run)  # type: ignore[no-any-return]


def without_timing(d: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """Split a certificate's JSON (`RoaCertificate.to_dict`) into its result and its wall times.

    Parameters
    ----------
    d
        The JSON fields.

    Returns
    -------
    tuple
        (the fields without ``time_s``, ``proof.search_s`` and ``proof.levels_tried[].s``,
        which are the same on any machine and under any load; the wall times as
        ``{"time_s", "search_s", "levels_s"}``).
    """
    rest = {k: v for k, v in d.items() if k != "time_s"}
    proof = dict(rest.get("proof") or {})
    levels = [dict(t) for t in proof.get("levels_tried", [])]
    timing = {"time_s": d.get("time_s"), "search_s": proof.pop("search_s", None),
              "levels_s": [t.pop("s", None) for t in levels]}
    if levels:
        proof["levels_tried"] = levels
    if "proof" in rest:
        rest["proof"] = proof
    return rest, timing


def _without_wall_times(d: dict[str, Any]) -> dict[str, Any]:
    """Return the certificate's fields with the wall times moved into a ``timing`` block.

    ``verify --no-timing`` drops ``timing`` blocks, so the rest is byte-identical
    between runs (every budget counts boxes).
    """
    details, timing = without_timing(d)
    details.pop("verdict", None)
    details.setdefault("proof", {})
    details["timing"] = timing
    return details


def result_of(cert: RoaCertificate, check_id: str, min_extent: Mapping[str, float] | None = None
              ) -> CheckResult:
    """Return the `CheckResult` of a certificate: measured = proved level ρ (or extent ratio).

    Parameters
    ----------
    cert
        The certificate.
    check_id
        ``roa.<c>.certified``.
    min_extent
        Extents (SI) the check asks for, or None.

    Returns
    -------
    CheckResult
        PASS when the level is the best of V or the extents reach ``min_extent``.
    """
    details = _without_wall_times(cert.to_dict())
    details["equation"] = EQUATION
    if cert.verdict is Verdict.FAIL:
        return CheckResult.from_bound(check_id, measured=-1.0 if cert.level <= 0 else 0.0,
                                      bound=0.0, sense=">=", equation=EQUATION,
                                      details={**details, "measured_is": "−1: refuted"})
    if min_extent and cert.level > 0:
        ext = cert.extent
        ratio = min(ext[s] / float(v) for s, v in min_extent.items())
        details["min_extent"] = dict(min_extent)
        if ratio >= 1:
            return CheckResult.from_bound(check_id, measured=ratio, bound=1.0, sense=">=",
                                          equation=EQUATION, details=details)
    if cert.verdict is Verdict.INCONCLUSIVE:
        return CheckResult.inconclusive(check_id, reason=cert.reason, equation=EQUATION,
                                        measured=cert.level, bound=0.0, sense=">=",
                                        details=details)
    if min_extent:
        ext = cert.extent
        ratio = min(ext[s] / float(v) for s, v in min_extent.items())
        details["min_extent"] = dict(min_extent)
        if ratio < 1 and math.isfinite(cert.level_refuted):
            return CheckResult.from_bound(check_id, measured=ratio, bound=1.0, sense=">=",
                                          equation=EQUATION, details=details)
        if ratio < 1:
            return CheckResult.inconclusive(check_id, reason="the certified extent is below "
                                            "min_extent", equation=EQUATION, measured=ratio,
                                            bound=1.0, sense=">=", details=details)
        return CheckResult.from_bound(check_id, measured=ratio, bound=1.0, sense=">=",
                                      equation=EQUATION, details=details)
    return CheckResult.from_bound(check_id, measured=cert.level, bound=0.0, sense=">=",
                                  equation=EQUATION, details=details)


def _asked(spec: Any) -> bool:
    return any(str(k).startswith("roa") for k in spec.model.verify)


@register("roa", applies=_asked, default=False, order=70)
def roa_family(ctx: CheckContext) -> list[CheckResult]:
    """Certified regions of attraction of the nonlinear closed loops (asked for in ``verify:``).

    Parameters
    ----------
    ctx
        The check context.

    Returns
    -------
    list of CheckResult
        One ``roa.<c>.certified`` per controller asked for.
    """
    out: list[CheckResult] = []
    for name in asked_controllers(ctx):
        cid = f"roa.{name}.certified"
        opts = options_for(ctx, name)
        try:
            cert = certificate_for(ctx, name, opts)
        except NotApplicable as exc:
            out.append(CheckResult.inconclusive(cid, reason=f"not applicable: {exc}",
                                                equation=EQUATION))
            continue
        out.append(result_of(cert, cid, min_extent_of(ctx, name, opts)))
        ctx.artifacts.setdefault("roa", {})[name] = cert.to_dict()
    return out


def asked_controllers(ctx: CheckContext) -> list[str]:
    """Return the controllers named by ``roa.<c>...`` entries (``roa.*``: every one).

    Parameters
    ----------
    ctx
        The check context.

    Returns
    -------
    list of str
        Controller names, in the spec's order.
    """
    from ctrlcheck.spec.schema import StateFeedback

    names: list[str] = []
    every = [n for n, c in ctx.spec.model.controllers.items()
             if not (isinstance(c, StateFeedback) and c.K is None)]
    for k in ctx.spec.model.verify:
        parts = str(k).split(".")
        if parts[0] != "roa":
            continue
        if len(parts) == 1 or parts[1] == "*":
            names += [n for n in every if n not in names]
        elif parts[1] in ctx.spec.model.controllers and parts[1] not in names:
            names.append(parts[1])
    return names
