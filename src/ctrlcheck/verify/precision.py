"""Numbers written at the precision their computation guarantees (the one rounding rule).

Every value ctrlcheck writes (JSON, JUnit, HTML and Markdown reports) goes through `rounded`
or `rounded_result` first, so that the written digits are the ones the computation
guarantees and nothing below them: the committed reports are then the same under another
BLAS kernel or CPU, which sums in another order.

The rule
--------
A value known to relative precision ``p`` (and to an absolute tolerance ``t``) with scale
``s`` is written on the decimal grid ``10**e``, the finest with ``10**e >= 2 max(p s, t)``
(for the ``p s`` part never coarser than the leading digit of ``s``: 5.2 at 10 % is 5):

- half a unit in the last written digit covers the uncertainty, so no digit is written that
  the computation does not guarantee (``0.807551`` with ``p = 5e-3`` is written ``0.81``);
- the written value is within half a grid step of the computed one, and that step is less
  than ten times the uncertainty (never more than one digit coarser than needed);
- ``s = |x|``; in a vector or matrix each entry is rounded on its own grid, with ``t`` at
  least `NOISE_FLOOR` times the largest entry: an entry 1e-19 in a matrix of norm 100 is
  rounding noise (``cos(π/2)``, a product with an exact zero) and is written as 0.

The relative precision comes from the result: ``details.precision_rel`` (an SDP's bisection
bracket or solver accuracy, `ctrlcheck.verify.lyapunov`), else `SIMULATION_REL` for a
simulated metric (the ``integration_error`` check bounds RK4's step-halving error by 1e-6),
else `DEFAULT_REL` (closed forms in double precision). ``measured`` is rounded toward the
bound, and the margin is the written bound minus the written measured value, so no written
margin is larger than the computed one. The SDP's own inputs (the closed loop's matrices,
the operating point: `EXACT_KEYS`) are exact and keep `DEFAULT_REL`; the certificate's data
(`CERTIFICATE_KEYS`) are written in full in the JSON, since a reader re-checks the proof
with them.

The boundary problem
--------------------
No rounding rule makes two nearby values always print alike: any map onto a grid has steps,
and two values on either side of a midpoint print one step apart however close they are. The
grid only makes it rare: values ``δ`` apart straddle a midpoint with probability
``δ / 10**e <= δ / (2 p s)``. Differences between BLAS kernels are far below the stated
precision (measured: 1e-5 relative on SDP values stated to 5e-3, 1e-11 to 1e-13 on closed
forms stated to 1e-9), so a written value changes with probability of order 1e-3 to 1e-4. When
one does, it changes by one unit in its last digit. A stated precision that itself changes
with the kernel (an SDP that needed the SCS fallback under one kernel only) changes the grid.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from contextvars import Token
from decimal import ROUND_CEILING, ROUND_FLOOR, ROUND_HALF_EVEN, Decimal, localcontext
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from ctrlcheck.verify.result import CheckResult

#: relative precision of a value whose result states none (double-precision closed forms:
#: eigenvalues and Lyapunov equations agree to about 1e-9 across BLAS kernels, docs/ci.md)
DEFAULT_REL = 1e-9
#: relative precision of a simulated metric (``simulate.*``): the bound 1e-6 that
#: ``simulate.<c>.integration_error`` holds RK4's step-halving difference to
SIMULATION_REL = 1e-6
#: digits below the grid at which a value rounded toward its bound is first rounded to nearest
GUARD_DIGITS = 6
#: entries of a vector or matrix below this share of its largest entry are rounding noise
#: (far above double-precision round-off, far below any entry that carries information)
NOISE_FLOOR = 1e-9
#: the data a reader re-checks a certificate with (`numpy.linalg.eigvalsh` of the LMI): the
#: JSON writes them in full, since rounding an ill-conditioned P (condition number 1e6 for
#: the cart-pole) at any stated precision breaks the proof; reports show them rounded
CERTIFICATE_KEYS = frozenset({"P", "A_cl", "A", "B", "K", "A_d", "decay_rate", "G", "T",
                              "vertex_A_cl", "u0", "level"})
#: details of an SDP result that are its exact inputs, not solver output (kept at DEFAULT_REL)
EXACT_KEYS = frozenset({
    "A", "B", "K", "A_cl", "A_d", "K_design", "K_spec", "Q", "u0", "u_star", "q_star", "q_d",
    "x_star", "bounds", "directions", "input_limits", "v_limit", "abscissa", "best_rate",
    "vertex_A_cl", "vertex_points", "vertices", "binding_vertex", "binding_vertex_index",
    "worst_sampled_point", "ranges", "tolerance", "precision_rel",
    "eigenvalues", "samples", "seed", "sample_time", "inputs", "states"})


def _pow10_at_least(u: float) -> int | None:
    """Smallest ``e`` with ``10**e >= u`` (None for a zero or non-finite ``u``)."""
    if not (math.isfinite(u) and u > 0.0):
        return None
    lg = math.log10(u)
    e = math.ceil(lg)
    if abs(lg - round(lg)) < 1e-9:
        # log10 is not exact near powers of ten: decide there in exact decimal arithmetic
        e = round(lg)
        while Decimal(10) ** (e - 1) >= Decimal(u):
            e -= 1
        while Decimal(10) ** e < Decimal(u):
            e += 1
    return e


def grid_exponent(scale: float, rel: float, tol: float = 0.0) -> int | None:
    """Exponent ``e`` of the finest decimal grid ``10**e >= 2 max(rel·|scale|, tol)``.

    The relative part keeps at least the leading digit (``e <= floor(log10 |scale|)``: 5.2
    known to 10 % is written 5, not 0 or 10); the absolute tolerance is not capped. None when
    there is nothing to round to (a zero or non-finite uncertainty).
    """
    e_rel = _pow10_at_least(2.0 * rel * abs(scale))
    if e_rel is not None:
        lead = _pow10_at_least(abs(scale))
        if lead is not None:
            lead -= 1 if Decimal(10) ** lead > Decimal(abs(scale)) else 0
            e_rel = min(e_rel, lead)
    e_tol = _pow10_at_least(2.0 * abs(tol))
    cands = [e for e in (e_rel, e_tol) if e is not None]
    return max(cands) if cands else None


def on_grid(x: float, e: int | None) -> float:
    """``x`` rounded to the nearest multiple of ``10**e`` (half to even), as the nearest float.

    Exact: the binary value of ``x`` is rounded in decimal, so the same input always gives the
    same output, and a value already on the grid is returned unchanged. ``-0.0`` becomes 0.0.
    """
    if e is None or not math.isfinite(x):
        return x
    # CPython's round(float, n) rounds the exact binary value correctly (half to even), as
    # Decimal(x).quantize(10**e, ROUND_HALF_EVEN) does (the unit test compares the two)
    return round(x, -e) + 0.0


def toward(x: float, e: int | None, target: float) -> float:
    """``x`` on the grid ``10**e``, rounded toward ``target`` (exact decimal rounding).

    A measured value rounded toward its bound never shows a larger margin than was computed
    (a certified decay rate 0.807551 at step 0.01 is written 0.80, not 0.81).
    """
    if e is None or not math.isfinite(x):
        return x
    # first to the nearest point of a grid a million times finer: a value a few ulps off a
    # grid point (0.9999999999999996 for an exact 1) must not drop a whole step
    # (in decimal: a float is rarely the decimal it prints as, 0.99899999 is 0.9989999899...)
    mode = ROUND_CEILING if target > x else ROUND_FLOOR
    with localcontext() as ctx:
        ctx.prec = 800
        fine = Decimal(x).quantize(Decimal(1).scaleb(e - GUARD_DIGITS), rounding=ROUND_HALF_EVEN)
        return float(fine.quantize(Decimal(1).scaleb(e), rounding=mode)) + 0.0


def _leaves(x: Any) -> list[complex]:
    """Return the numeric leaves of a nested array (None and non-numbers are skipped)."""
    if isinstance(x, np.ndarray):
        return _leaves(x.tolist())
    if isinstance(x, list | tuple):
        return [v for item in x for v in _leaves(item)]
    if isinstance(x, int | float | complex | np.number) and not isinstance(x, bool):
        return [complex(x)]
    return []


def _is_array(x: Any) -> bool:
    """Tell a vector or matrix: an array, or a nested sequence of numbers, None, strings."""
    if isinstance(x, np.ndarray):
        return x.dtype.kind in "fc"
    if not isinstance(x, list | tuple) or not x:
        return False

    def ok(v: Any) -> bool:
        if isinstance(v, list | tuple):
            return all(ok(w) for w in v)
        return v is None or isinstance(v, str | int | float | complex | np.number)

    return all(ok(v) for v in x) and any(isinstance(v, float | complex | np.floating
                                                     | list | tuple) for v in x)


def _scale(x: Any) -> float:
    finite = [abs(v) for v in _leaves(x) if math.isfinite(abs(v))]
    return max(finite, default=0.0)


def _apply(x: Any, rel: float, tol: float) -> Any:
    """Every float leaf of ``x`` on its own grid (ints, strings and None unchanged)."""
    if isinstance(x, np.ndarray):
        if x.dtype.kind not in "fc":
            return x
        return np.asarray(_apply(x.tolist(), rel, tol), dtype=x.dtype)
    if isinstance(x, list):
        return [_apply(v, rel, tol) for v in x]
    if isinstance(x, tuple):
        return tuple(_apply(v, rel, tol) for v in x)
    if isinstance(x, bool | int | str) or x is None:
        return x
    if isinstance(x, complex | np.complexfloating):
        # one grid for both parts, from the modulus (an eigenvalue is known to |λ|·rel)
        e = stable_exponent(abs(complex(x)), rel, tol)
        return complex(on_grid(float(x.real), e), on_grid(float(x.imag), e))
    if isinstance(x, float | np.floating):
        return on_grid(float(x), stable_exponent(float(x), rel, tol))
    return x


def stable_exponent(x: float, rel: float, tol: float = 0.0) -> int | None:
    """Grid exponent for the number ``x`` such that rounding again changes nothing.

    Rounding can raise the scale across a power of ten (0.0996 -> 0.1); then the coarser
    grid of the rounded value is used, so that rounding is idempotent.
    """
    if not math.isfinite(x):
        return None
    e = grid_exponent(x, rel, tol)
    for _ in range(4):
        y = on_grid(x, e)
        if e is None or abs(y) <= abs(x):
            break  # the scale did not grow: the grid stays
        e2 = grid_exponent(y, rel, tol)
        if e2 is None or e2 <= e:
            break
        e = e2
    return e


def rounded(x: Any, rel: float = DEFAULT_REL, tol: float = 0.0) -> Any:
    """``x`` with every number on the grid its precision allows (the module's rule).

    Parameters
    ----------
    x
        A number, a vector or matrix (numpy array or nested lists: each entry to ``rel``
        of itself, and entries below `NOISE_FLOOR` of the largest one are rounding noise),
        or mappings and lists of these. Strings, ints, bools and None are returned unchanged.
    rel
        Relative precision of the values.
    tol
        Absolute tolerance of the values (the grid is at least twice it).

    Returns
    -------
    Any
        The same structure and types, rounded.
    """
    if isinstance(x, Mapping):
        return {k: rounded(v, rel, tol) for k, v in x.items()}
    if _is_array(x):
        return _apply(x, rel, max(tol, NOISE_FLOOR * _scale(x)))
    if isinstance(x, float | complex | np.floating | np.complexfloating):
        return _apply(x, rel, tol)
    if isinstance(x, list | tuple):
        out = [rounded(v, rel, tol) for v in x]
        return out if isinstance(x, list) else tuple(out)
    return x


def _num(x: Any, default: float) -> float:
    try:
        v = float(x)
    except (TypeError, ValueError):
        return default
    return v if math.isfinite(v) and v >= 0.0 else default


def result_precision(details: Mapping[str, Any], check_id: str = "") -> tuple[float, float]:
    """(relative precision, absolute tolerance) a result states for its number.

    ``details.precision_rel`` when given; `SIMULATION_REL` for a simulated metric
    (``simulate.*``: RK4 with the step-halving bound of ``simulate.<c>.integration_error``);
    else `DEFAULT_REL`.
    """
    default = SIMULATION_REL if check_id.startswith("simulate.") else DEFAULT_REL
    return (max(_num(details.get("precision_rel"), default), DEFAULT_REL),
            _num(details.get("tolerance"), 0.0))


def _sorted_spectrum(v: Any) -> Any:
    """Eigenvalues in one order (real part, then imaginary): LAPACK's order is not stable."""
    items = list(v)

    def key(z: Any) -> tuple[float, float]:
        c = complex(z[0], z[1]) if isinstance(z, list | tuple) and len(z) == 2 else complex(z)
        return (c.real, c.imag)

    try:
        return sorted(items, key=key)
    except (TypeError, ValueError):
        return v


def rounded_fields(r: CheckResult, *, display: bool = False) -> dict[str, Any]:
    """Measured, bound, margin and details of ``r`` at their precision, plus the rule used.

    measured is rounded on the grid of its relative precision, toward the bound (`toward`);
    the bound is an exact threshold (`DEFAULT_REL`); the margin is computed from these two
    written numbers (``bound − measured`` or ``measured − bound``, exactly what a reader
    gets), so it is never larger than the computed one. ``precision.abs`` states the check's
    tolerance: a margin within it is too close to call (the verdict says inconclusive).
    Details use the result's relative precision, except its exact inputs (`EXACT_KEYS`,
    `DEFAULT_REL`) and, unless ``display``, the certificate's data (`CERTIFICATE_KEYS`,
    written in full); eigenvalue lists are sorted.
    """
    rel, tol = result_precision(r.details, r.check_id)
    lead = r.measured if math.isfinite(r.measured) else r.margin
    e = grid_exponent(lead, rel) if math.isfinite(lead) else None
    bound = rounded(float(r.bound))
    measured = toward(r.measured, e, bound)
    if e is not None and math.isfinite(measured) and measured != 0.0:
        # the grid of the written value (rounding may cross a power of ten, 1.00000000001e11
        # -> 1e11): what reading it back gives, so that a written result is a fixed point
        e = grid_exponent(measured, rel)
    details: dict[str, Any] = {}
    for k, v in r.details.items():
        if k in CERTIFICATE_KEYS and not display:
            details[k] = v
        elif isinstance(v, float) and v == r.measured and k not in EXACT_KEYS:
            details[k] = measured  # the measured value under another name: written alike
        elif k == "eigenvalues" and isinstance(v, list | tuple | np.ndarray):
            details[k] = _sorted_spectrum(rounded(v, DEFAULT_REL))
        else:
            details[k] = rounded(v, DEFAULT_REL if k in EXACT_KEYS else rel)
    if math.isfinite(measured) and math.isfinite(bound):
        # from the written numbers (what a reader's bound − measured gives), on the finer
        # of their two grids so that float noise (1 − 1.6 = −0.6000000000000001) goes
        diff = (bound - measured) if r.sense == "<=" else (measured - bound)
        grids = [g for g in (e, stable_exponent(bound, DEFAULT_REL)) if g is not None]
        margin = on_grid(diff, min(grids)) if grids else diff
    else:
        margin = toward(r.margin, e, 0.0)
    return {"measured": measured, "bound": bound, "margin": margin, "details": details,
            "precision": {"rel": rel, "abs": tol, "step": _step(e)}}


def _step(e: int | None) -> float | None:
    return None if e is None else float(Decimal(1).scaleb(e))


def rounded_result(r: CheckResult) -> CheckResult:
    """``r`` with its numbers at their precision (`rounded_fields`, certificates too): reports."""
    from ctrlcheck.verify.result import RESULT_CREATED, CheckResult

    f = rounded_fields(r, display=True)
    token: Token[Any] = RESULT_CREATED.set(None)  # not a new result of the running check
    try:
        return CheckResult(r.check_id, r.verdict, f["measured"], f["bound"], r.sense,
                           f["margin"], r.equation, f["details"])
    finally:
        RESULT_CREATED.reset(token)


def text(x: float) -> str:
    """Write an already rounded float as its shortest text (``0.81``, ``40``, ``1e-05``)."""
    if math.isnan(x):
        return "nan"
    return f"{x:.15g}"
