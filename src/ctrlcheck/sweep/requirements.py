"""Per-sample requirements of a sweep: the ``simulate.*`` checks with the spec's thresholds.

The candidates are the checks `ctrlcheck.simulate.checks.results_for` makes of one run
(same ids, default bounds and equations) that a batch run can measure, plus the linear
certificate ``closed_loop.<c>.stable`` of a state feedback at the sample's parameters.
Each candidate is passed once through the spec's ``verify:`` entries with
`ctrlcheck.verify.outcome.apply_expectations` (the pipeline's own threshold logic); the
bound, sense and expectation it comes back with apply to every sample.

When the spec sets thresholds (``min``/``max``) on some ``simulate.<c>.*`` ids, those are
the requirements, together with ``simulate.<c>.completed`` (the run did not diverge) and
the linear certificate; otherwise every candidate with its default bound is one.
Checks documented as failing (``expect: fail``/``inconclusive``) are left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ctrlcheck.simulate.checks import OVERSHOOT_MAX, RESIDUAL_MAX, TILT_MAX_DEG
from ctrlcheck.spec import Spec
from ctrlcheck.verify.closed_loop import STABILITY_TOL
from ctrlcheck.verify.outcome import apply_expectations
from ctrlcheck.verify.result import CheckResult

#: a per-sample bound that depends on the sample (the L2 and steady-state defaults)
PER_SAMPLE = math.nan


@dataclass(frozen=True)
class Requirement:
    """One requirement every sample is checked against.

    ``kind`` names the measured index; ``index`` the coordinate or input it is about;
    ``bound`` is NaN when it is the per-sample default (‖q̃(0)‖ for L2, 2 % of the step
    for the steady-state error). A sample meets it when its margin (bound − measured
    for ``<=``, measured − bound for ``>=``) exceeds ``tolerance`` (or is 0 with none).
    """

    check_id: str
    kind: str
    index: int
    bound: float
    sense: str
    equation: str
    tolerance: float = 0.0
    threshold_from: str = ""

    def to_dict(self) -> dict[str, object]:
        """JSON form."""
        return {"check_id": self.check_id, "bound": None if math.isnan(self.bound)
                else self.bound, "sense": self.sense, "equation": self.equation,
                "threshold_from": self.threshold_from or None}


def _candidates(name: str, coordinates: tuple[str, ...], inputs: tuple[str, ...],
                stepped: tuple[bool, ...], limits: tuple[float, ...], *, degrees: bool,
                underactuated: bool, constrained: bool, duration: float,
                linear: bool) -> list[tuple[str, str, int, float, str, str, float]]:
    base = f"simulate.{name}"
    eq_l2 = "L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2)"
    out = [(f"{base}.completed", "completed", 0, 1.0, ">=",
            "the closed loop ran to the end of the task without diverging or reaching a "
            "singular configuration", 0.0),
           (f"{base}.l2_deg" if degrees else f"{base}.l2_rad", "l2", 0, PER_SAMPLE, "<=",
            eq_l2 + (" (sec. 4.5), in degrees" if degrees else " (SI units)"), 0.0)]
    for i, c in enumerate(coordinates):
        if not stepped[i]:
            continue
        out += [(f"{base}.settling_time.{c}", "settling_time", i, duration, "<=",
                 "2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, "
                 "Tabla 4.2)", 0.0),
                (f"{base}.overshoot.{c}", "overshoot", i, OVERSHOOT_MAX, "<=",
                 "percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)",
                 0.0),
                (f"{base}.steady_state_error.{c}", "steady_state_error", i, PER_SAMPLE, "<=",
                 "|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, "
                 "4.8)", 0.0)]
    for j, u in enumerate(inputs):
        if j < len(limits) and math.isfinite(limits[j]):
            out += [(f"{base}.peak_effort.{u}", "peak_effort", j, limits[j], "<=",
                     "max |u| applied (after saturation)", 0.0),
                    (f"{base}.time_in_saturation.{u}", "time_in_saturation", j, duration,
                     "<=", "Σ h over the samples with |u_cmd| > u_max", 0.0)]
    if underactuated:
        out.append((f"{base}.peak_tilt", "peak_tilt", 0, TILT_MAX_DEG, "<=",
                    "max over t of the unactuated coordinates' |q̃| in degrees", 0.0))
    if constrained:
        out.append((f"{base}.constraint_residual", "constraint_residual", 0, RESIDUAL_MAX,
                    "<=", "max |γ(ρ)| left by Newton on the loop-closure constraints "
                    "(Alvarado, Campa & Ollervides eq. (4))", 0.0))
    if linear:
        out.append((f"closed_loop.{name}.stable", "stable", 0, 0.0, "<=",
                    "max Re λ(A(p) − B(p) K) < 0 at the sample's parameters (Lyapunov's "
                    "indirect method)", STABILITY_TOL))
    return out


def select_requirements(spec: Spec, name: str, coordinates: tuple[str, ...],
                        inputs: tuple[str, ...], stepped: tuple[bool, ...],
                        limits: tuple[float, ...], *, degrees: bool, underactuated: bool,
                        constrained: bool, duration: float, linear: bool
                        ) -> tuple[Requirement, ...]:
    """Return the requirements of controller ``name`` (see the module docstring).

    Parameters
    ----------
    spec
        The spec whose ``verify:`` thresholds apply.
    name
        The controller.
    coordinates, inputs, stepped, limits
        The plant's independent coordinates, inputs, which coordinates have a step
        (nonzero q̃(0) or a sampled initial value) and the input limits.
    degrees, underactuated, constrained, duration, linear
        L2 in degrees (all revolute), a tilt check, a constraint-residual check, the
        task's length T, and whether the linear certificate is checked.

    Returns
    -------
    tuple of Requirement
    """
    cands = _candidates(name, coordinates, inputs, stepped, limits, degrees=degrees,
                        underactuated=underactuated, constrained=constrained,
                        duration=duration, linear=linear)
    # one template result per id, through the pipeline's threshold logic; a per-sample
    # default is represented by 1.0 (only whether the spec replaces it matters)
    templates = [CheckResult.from_bound(cid, measured=0.0, bound=1.0 if math.isnan(b) else b,
                                        sense=sense, equation=eq, tolerance=tol)  # type: ignore[arg-type]
                 for cid, _, _, b, sense, eq, tol in cands]
    outcomes = apply_expectations(spec, templates)
    reqs, explicit = [], []
    for (cid, kind, idx, b, sense, eq, tol), o in zip(cands, outcomes, strict=True):
        if o.expect != "pass":
            continue
        src = str(o.result.details.get("threshold_from", ""))
        if src:
            r = Requirement(cid, kind, idx, float(o.result.bound), o.result.sense, eq, tol, src)
            explicit.append(r)
        else:
            r = Requirement(cid, kind, idx, b, sense, eq, tol)
        reqs.append(r)
    if any(r.check_id.startswith("simulate.") for r in explicit):
        keep = {f"simulate.{name}.completed", f"closed_loop.{name}.stable"}
        reqs = [r for r in reqs if r.threshold_from or r.check_id in keep]
    return tuple(reqs)


def margins(reqs: tuple[Requirement, ...], measured: np.ndarray, bounds: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray]:
    """(margin, passed) per sample (rows) and requirement (columns); NaN never passes.

    Parameters
    ----------
    reqs
        The requirements (columns).
    measured, bounds
        Samples × requirements.

    Returns
    -------
    tuple of numpy.ndarray
        Signed margins (≥ 0 means met) and the boolean pass matrix.
    """
    sense = np.array([r.sense == "<=" for r in reqs])
    tol = np.array([r.tolerance for r in reqs])
    m = np.where(sense, bounds - measured, measured - bounds)
    with np.errstate(invalid="ignore"):
        ok = (m > tol) | ((tol == 0.0) & (m == 0.0))
    return m, ok & ~np.isnan(m)


__all__ = ["Requirement", "margins", "select_requirements"]
