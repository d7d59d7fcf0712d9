"""Closed-loop checks of state feedback: eigenvalues, discrete spectral radius, margins."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.linearize import StateSpace
from ctrlcheck.synthesize.state_feedback import zoh
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]
#: max Re λ must be below −STABILITY_TOL for PASS (|margin| smaller is inconclusive).
STABILITY_TOL = 1e-9


def check_closed_loop(ss: StateSpace, K: Array, *, name: str,
                      sample_time: float | None = None) -> list[CheckResult]:
    """Stability of A − B K (continuous), and of Ad − Bd K at ``sample_time`` (ZOH).

    FAIL needs a direct test: an eigenvalue with Re λ ≥ 0 (or |λ| ≥ 1 discrete).
    """
    eig = np.linalg.eigvals(ss.A - ss.B @ K)
    out = [CheckResult.from_bound(
        f"closed_loop.{name}.stable", measured=float(eig.real.max()), bound=0.0, sense="<=",
        tolerance=STABILITY_TOL, equation="max Re λ(A − B K) < 0 (Lyapunov's indirect method)",
        details={"eigenvalues": [[z.real, z.imag] for z in eig], "point": ss.point})]
    if sample_time:
        Ad, Bd = zoh(ss.A, ss.B, sample_time)
        ed = np.linalg.eigvals(Ad - Bd @ K)
        out.append(CheckResult.from_bound(
            f"closed_loop.{name}.discrete_stable", measured=float(np.abs(ed).max()), bound=1.0,
            sense="<=", tolerance=STABILITY_TOL,
            equation="spectral radius of Ad − Bd K < 1, zero-order hold at the sample time",
            details={"sample_time": sample_time,
                     "eigenvalues": [[z.real, z.imag] for z in ed]}))
    return out


def loop_margins(ss: StateSpace, K: Array) -> list[dict[str, float | str]]:
    """Gain and phase margin of each single loop broken at the plant input.

    For input j, the other loops stay closed: L_j(s) = K_j (sI − A + B₋ⱼK₋ⱼ)⁻¹ B_j,
    and `control.stability_margins` gives the margins of 1 + L_j.
    """
    import control  # lazily: python-control costs 2 s of start-up (scipy.signal)

    out: list[dict[str, float | str]] = []
    for j in range(ss.m):
        others = [k for k in range(ss.m) if k != j]
        Aj = ss.A - ss.B[:, others] @ K[others, :]
        sys_j = control.ss(Aj, ss.B[:, [j]], K[[j], :], np.zeros((1, 1)))
        gm, pm, _, wpc, wgc, _ = control.stability_margins(sys_j)
        out.append({
            "input": ss.inputs[j],
            "gain_margin_db": float(20 * math.log10(gm)) if np.isfinite(gm) and gm > 0
            else math.inf,
            "phase_margin_deg": float(pm),
            "phase_crossover_rad_s": float(wpc),
            "gain_crossover_rad_s": float(wgc),
        })
    return out


def damping(eig: NDArray[np.complex128]) -> list[tuple[complex, float, float]]:
    """(λ, natural frequency ωn, damping ratio ζ) of each eigenvalue."""
    out = []
    for z in eig:
        wn = abs(z)
        zeta = -z.real / wn if wn > 0 else (1.0 if z.real <= 0 else -1.0)
        out.append((complex(z), float(wn), float(zeta)))
    return out


from ctrlcheck.verify.registry import CheckContext, register  # noqa: E402


def _has_state_feedback(spec: object) -> bool:
    from ctrlcheck.spec import Spec
    from ctrlcheck.spec.schema import StateFeedback

    assert isinstance(spec, Spec)
    return any(isinstance(c, StateFeedback) and c.K is not None
               for c in spec.model.controllers.values())


@register("closed_loop", applies=_has_state_feedback, order=30)
def closed_loop_family(ctx: CheckContext) -> list[CheckResult]:
    """Closed-loop eigenvalues of every state-feedback controller in the spec."""
    from ctrlcheck.spec.schema import StateFeedback

    out: list[CheckResult] = []
    spec = ctx.spec
    for name, c in spec.model.controllers.items():
        if not isinstance(c, StateFeedback) or c.K is None:
            continue
        from ctrlcheck.linearize import controller_gain

        ss = ctx.linearization(c.point or "home")
        Kx, h = controller_gain(spec, ss, name)
        out += check_closed_loop(ss, Kx, name=name, sample_time=h)
    return out
