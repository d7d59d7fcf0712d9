"""Closed-loop checks of state feedback: eigenvalues, discrete spectral radius, margins."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.linearize import StateSpace
from ctrlcheck.synthesize.state_feedback import zoh
from ctrlcheck.verify.result import CheckResult

Array = NDArray[np.float64]
#: max Re λ must be below −STABILITY_TOL for PASS (|margin| smaller is inconclusive).
STABILITY_TOL = 1e-9
#: working precisions (bits) of the certified eigenvalue enclosures, tried in turn until the
#: sign is decided; fewer for large matrices (arb's eig costs about n³ · precision²:
#: 0.6 s at n = 20 and 2048 bits, 6 s at n = 42 measured on a loaded 2-core machine)
PRECISIONS = (64, 256, 1024, 4096)
#: the largest precision (bits) by matrix size: (n at most, bits)
PRECISION_CAP = ((8, 4096), (24, 1024), (10**9, 256))


@dataclass(frozen=True)
class Spectrum:
    """A certified enclosure [lo, hi] of max f(λ) over the eigenvalues of a matrix.

    ``f`` is Re λ (continuous time) or |λ| (discrete time). ``value`` is what is reported
    as measured: numpy's value when it lies in the enclosure, else the enclosure's
    midpoint; ``eigenvalues`` likewise numpy's, or the enclosures' midpoints.
    """

    value: float
    lo: float
    hi: float
    eigenvalues: NDArray[np.complex128]
    bits: int
    method: str

    @property
    def radius(self) -> float:
        """Half the width of the enclosure (what the measured value is uncertain by)."""
        return 0.5 * (self.hi - self.lo) if math.isfinite(self.hi - self.lo) else math.inf


def _decided(lo: float, hi: float, bound: float, tol: float) -> bool:
    return hi < bound - tol or lo > bound + tol or (lo >= bound - tol and hi <= bound + tol)


def certified_spectrum(M: Array, *, modulus: bool = False, bound: float = 0.0,
                       tol: float = STABILITY_TOL) -> Spectrum:
    """Enclose max Re λ(M) (or max |λ(M)|) rigorously, in arb ball arithmetic.

    numpy's ``eigvals`` is backward stable in norm: its eigenvalues err by about
    ε ‖M‖ cond(λ), so an eigenvalue −0.67 next to one of −3·10³⁰⁰ (a parameter 1e-300)
    comes out as 0, and balancing (`scipy.linalg.matrix_balance`) cannot help since the
    norm is the large eigenvalue itself. The enclosures of `flint.acb_mat.eig` (Rump's
    cluster bounds, ``multiple=True``, so repeated eigenvalues are enclosed too) at
    increasing working precision (`PRECISIONS`, capped by `PRECISION_CAP`) are exact
    statements about the matrix as stored, at any magnitude (arb's exponents are
    unbounded). The precision grows until the enclosure of the maximum lies below
    ``bound − tol``, above ``bound + tol`` or inside ``bound ± tol``.

    Parameters
    ----------
    M
        A square real matrix (finite entries).
    modulus
        Enclose max |λ| instead of max Re λ.
    bound, tol
        The bound the maximum is compared with, and the tolerance of that comparison.

    Returns
    -------
    Spectrum
    """
    import flint

    M = np.asarray(M, dtype=float)
    n = M.shape[0]
    ev = np.linalg.eigvals(M).astype(np.complex128)
    fe = np.abs(ev) if modulus else ev.real
    num = float(fe.max()) if n else -math.inf
    cap = next(bits for size, bits in PRECISION_CAP if n <= size)
    lo, hi, bits, mids = -math.inf, math.inf, 0, ev
    for bits in (b for b in PRECISIONS if b <= cap):
        old = flint.ctx.prec
        flint.ctx.prec = bits
        try:
            A = flint.acb_mat([[flint.acb(float(x)) for x in row] for row in M])
            enc = A.eig(multiple=True)
            vals = [abs(z) if modulus else z.real for z in enc]
            # float() rounds to nearest: one float outward keeps the enclosure rigorous
            lo = math.nextafter(max(float(v.lower()) for v in vals), -math.inf)
            hi = math.nextafter(max(float(v.upper()) for v in vals), math.inf)
            mids = np.array([complex(float(z.real.mid()), float(z.imag.mid())) for z in enc])
        except (ValueError, ZeroDivisionError):  # not isolated at this precision
            lo, hi = -math.inf, math.inf
        finally:
            flint.ctx.prec = old
        if _decided(lo, hi, bound, tol):
            break
    method = (f"arb eigenvalue enclosures (python-flint acb_mat.eig, Rump) at {bits} bits"
              if math.isfinite(hi) else "numpy eigvals (arb enclosures failed)")
    if not math.isfinite(lo - hi):  # no enclosure at any precision: numpy's value alone
        return Spectrum(num, num, num, ev, bits, method)
    if lo <= num <= hi:
        return Spectrum(num, lo, hi, ev, bits, method)
    return Spectrum(0.5 * (lo + hi), lo, hi, mids.astype(np.complex128), bits, method)


def _stability(check_id: str, M: Array, *, modulus: bool, equation: str,
               details: dict[str, object]) -> CheckResult:
    bound = 1.0 if modulus else 0.0
    if not np.all(np.isfinite(M)):
        return CheckResult.inconclusive(
            check_id, reason="the closed-loop matrix has non-finite entries (a parameter "
            "too large or too small for 64-bit floats)", equation=equation, bound=bound,
            details=details)
    sp = certified_spectrum(M, modulus=modulus, bound=bound)
    d = {**details, "eigenvalues": [[z.real, z.imag] for z in sp.eigenvalues],
         "eigenvalue_method": sp.method, "enclosure": [sp.lo, sp.hi]}
    # the verdict needs the whole enclosure on one side: |margin| within its radius is
    # inconclusive like |margin| within the tolerance
    return CheckResult.from_bound(check_id, measured=sp.value, bound=bound, sense="<=",
                                  tolerance=max(STABILITY_TOL, sp.radius), equation=equation,
                                  details=d)


def check_closed_loop(ss: StateSpace, K: Array, *, name: str,
                      sample_time: float | None = None) -> list[CheckResult]:
    """Stability of A − B K (continuous), and of Ad − Bd K at ``sample_time`` (ZOH).

    FAIL needs a direct test: an eigenvalue with Re λ ≥ 0 (or |λ| ≥ 1 discrete), here
    the certified enclosure of `certified_spectrum` lying above the bound.
    """
    with np.errstate(all="ignore"):
        Acl = ss.A - ss.B @ K
    out = [_stability(f"closed_loop.{name}.stable", Acl, modulus=False,
                      equation="max Re λ(A − B K) < 0 (Lyapunov's indirect method)",
                      details={"point": ss.point})]
    if sample_time:
        with np.errstate(all="ignore"):
            Ad, Bd = zoh(ss.A, ss.B, sample_time) if np.all(np.isfinite(Acl)) else (Acl, ss.B)
            Md = Ad - Bd @ K
        out.append(_stability(
            f"closed_loop.{name}.discrete_stable", Md, modulus=True,
            equation="spectral radius of Ad − Bd K < 1, zero-order hold at the sample time",
            details={"sample_time": sample_time}))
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
