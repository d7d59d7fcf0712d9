"""Controllability and observability that an engineer can trust.

- Kalman rank of [B, AB, …, Aⁿ⁻¹B] by SVD with a stated tolerance, computed on
  the time-scaled pair (A/‖A‖, B/‖B‖) so that the powers do not overflow the scale;
  its condition number σ₁/σₙ says how close to uncontrollable the system is.
- PBH test for every eigenvalue λ: σ_min([A/‖A‖ − λ/‖A‖ I, B/‖B‖]); a mode is
  uncontrollable when it is below the tolerance, weak when below `WEAK_TOL`.
  Stabilizable ⇔ every mode with Re λ ≥ 0 passes.

References
----------
.. [1] T. Kailath, Linear Systems, Prentice Hall, 1980, sec. 2.4 (PBH tests).
.. [2] C. Paige, "Properties of numerical algorithms related to computing
   controllability", IEEE Trans. Automatic Control 26 (1981) 130-138.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.linearize import StateSpace
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]
#: Relative PBH singular value below which a mode is declared uncontrollable.
PBH_TOL = 1e-9
#: ... and below which it is reported as weakly controllable.
WEAK_TOL = 1e-6


@dataclass(frozen=True)
class ModeReport:
    """One eigenvalue and its PBH measure."""

    eigenvalue: complex
    pbh: float  # σ_min([(A − λI)/‖A‖, B/‖B‖]), independent of the units of x and u scale
    dominant_states: tuple[str, ...]

    @property
    def status(self) -> str:
        """'uncontrollable', 'weak' or 'ok'."""
        if self.pbh < PBH_TOL:
            return "uncontrollable"
        return "weak" if self.pbh < WEAK_TOL else "ok"


@dataclass(frozen=True)
class ControllabilityReport:
    """Everything `check_controllability` measured."""

    rank: int
    n: int
    tolerance: float
    singular_values: Array
    condition: float
    modes: tuple[ModeReport, ...]

    @property
    def controllable(self) -> bool:
        """Kalman rank is full and no PBH value is below the tolerance."""
        return self.rank == self.n and all(m.status != "uncontrollable" for m in self.modes)

    @property
    def stabilizable(self) -> bool:
        """Every mode with Re λ ≥ 0 is controllable."""
        return all(m.status != "uncontrollable" for m in self.modes
                   if m.eigenvalue.real >= -1e-12)


def _dominant(v: NDArray[np.complex128], names: tuple[str, ...]) -> tuple[str, ...]:
    w = np.abs(v)
    if w.max() == 0:
        return ()
    return tuple(names[i] for i in np.argsort(-w) if w[i] > 0.3 * w.max())[:3]


def analyze(A: Array, B: Array, names: tuple[str, ...]) -> ControllabilityReport:
    """Kalman rank, condition number and per-mode PBH values of (A, B)."""
    n = A.shape[0]
    if n == 0:
        return ControllabilityReport(0, 0, 0.0, np.zeros(0), 1.0, ())
    a = float(np.linalg.norm(A, 2)) or 1.0
    b = float(np.linalg.norm(B, 2)) or 1.0
    As, Bs = A / a, B / b
    blocks, Pk = [], Bs
    for _ in range(n):
        blocks.append(Pk)
        Pk = As @ Pk
    Wc = np.hstack(blocks) if B.size else np.zeros((n, 0))
    sv = np.asarray(np.linalg.svd(Wc, compute_uv=False) if Wc.size else np.zeros(n), dtype=float)
    sv = np.concatenate([sv, np.zeros(max(0, n - sv.size))])
    tol = max(Wc.shape) * np.finfo(float).eps * (sv[0] if sv.size else 0.0) * 1e3
    rank = int(np.sum(sv > tol))
    cond = float(sv[0] / sv[n - 1]) if sv[n - 1] > 0 else float("inf")
    lam, V = np.linalg.eig(A)
    modes = []
    for i, lm in enumerate(lam):
        # on the scaled pair (A/‖A‖, B/‖B‖), so the measure does not depend on input units
        Mx = np.hstack([As - (lm / a) * np.eye(n), Bs.astype(complex)])
        s = np.linalg.svd(Mx, compute_uv=False)
        modes.append(ModeReport(complex(lm), float(s[-1]) if s.size >= n else 0.0,
                                _dominant(V[:, i], names)))
    return ControllabilityReport(rank, n, float(tol), sv, cond, tuple(modes))


def check_controllability(ss: StateSpace) -> tuple[list[CheckResult], ControllabilityReport]:
    """Check results ``linear.controllable`` and ``linear.stabilizable`` with their report."""
    rep = analyze(ss.A, ss.B, ss.states)
    weakest = min(rep.modes, key=lambda m: m.pbh) if rep.modes else None
    details = {
        "rank": rep.rank, "n": rep.n, "rank_tolerance": rep.tolerance,
        "condition_number": rep.condition,
        "pbh": [{"eigenvalue": [m.eigenvalue.real, m.eigenvalue.imag], "pbh": m.pbh,
                 "status": m.status, "states": list(m.dominant_states)} for m in rep.modes],
        "point": ss.point,
    }
    res = [CheckResult.from_bound(
        "linear.controllable", measured=weakest.pbh if weakest else 0.0, bound=PBH_TOL,
        sense=">=", equation="Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ",
        details={**details, "weak_modes": [list(m.dominant_states) for m in rep.modes
                                            if m.status != "ok"]})]
    unstable = [m for m in rep.modes if m.eigenvalue.real >= -1e-12]
    if unstable:
        w = min(unstable, key=lambda m: m.pbh)
        res.append(CheckResult.from_bound(
            "linear.stabilizable", measured=w.pbh, bound=PBH_TOL, sense=">=",
            equation="PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0",
            details={"unstable_modes": [[m.eigenvalue.real, m.eigenvalue.imag]
                                        for m in unstable],
                     "weakest": list(w.dominant_states)}))
    if ss.C.shape[0]:
        obs = analyze(ss.A.T, ss.C.T, ss.states)
        wo = min(obs.modes, key=lambda m: m.pbh)
        res.append(CheckResult.from_bound(
            "linear.observable", measured=wo.pbh, bound=PBH_TOL, sense=">=",
            equation="PBH: rank [A − λI; C] = n ∀λ",
            details={"rank": obs.rank, "condition_number": obs.condition,
                     "outputs": list(ss.outputs),
                     "unobservable_modes": [[m.eigenvalue.real, m.eigenvalue.imag]
                                            for m in obs.modes if m.status == "uncontrollable"],
                     }))
    return res, rep


from ctrlcheck.verify.registry import CheckContext, register  # noqa: E402


def _points(ctx: CheckContext) -> list[str]:
    pts = {str(e["point"]) for e in ctx.entries if e.get("point")}
    ops = ctx.spec.model.operating_points
    return sorted(pts) if pts else (["home"] if "home" in ops or not ops else sorted(ops)[:1])


@register("linear", order=20)
def linear_family(ctx: CheckContext) -> list[CheckResult]:
    """Check controllability, stabilizability (and observability) of the linearization."""
    out: list[CheckResult] = []
    for point in _points(ctx):
        res, _ = check_controllability(ctx.linearization(point))
        out += res
    return out
