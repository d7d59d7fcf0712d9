"""The results of the certified bounds: `ConstantBound` per constant, `ModelBounds` per plant."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

if TYPE_CHECKING:
    from ctrlcheck.model import Plant

#: The constants, in report order, with the equation each comes from.
CONSTANTS: dict[str, str] = {
    "lambda_min_M": "λmin{M} = inf_q λmin{M(q)}, Pérez Méndez 2022, eq. (2.19)",
    "lambda_max_M": "λmax{M} = sup_q λmax{M(q)}, Pérez Méndez 2022, eq. (2.20)",
    "beta": "β = n · max_{i,j,q} |m_ij(q)|, Pérez Méndez 2022, eq. (2.21)",
    "k_M": "k_M = sup_q ‖M(q)‖₂, Pérez Méndez 2022, eq. (2.22)",
    "k_C1": "k_C1 = sup ‖C(q, x) y‖ / (‖x‖ ‖y‖), Pérez Méndez 2022, eq. (2.24)",
    "k_g": "k_g = sup_q ‖∂g/∂q‖₂ (Lipschitz constant of g), Pérez Méndez 2022, eqs. (2.30)-(2.31)",
    "k_g_elementwise": "n · max_{i,j,q} |∂g_i/∂q_j|, Pérez Méndez 2022, eq. (2.32)",
    "k_prime": "k' = sup_q ‖g(q)‖, Pérez Méndez 2022, eq. (2.33)",
}

#: Relative inflation of a guaranteed bound that is not re-proved in arb (k_C1).
ROUNDING = 1e-9
#: Boxes whose float upper bound is below the best value by this relative margin are dropped.
DROP_MARGIN = 1e-9
#: At most this many final boxes are re-proved in arb (else: float + ROUNDING, stated).
ARB_MAX_BOXES = 20_000

ProgressFn = Callable[[str, float, float, float], None]



@dataclass(frozen=True)
class ConstantBound:
    """One certified constant: the search value and the guaranteed bound.

    Attributes
    ----------
    name
        ``lambda_min_M``, ``k_C1``, ...
    lower, upper
        The true constant lies in ``[lower, upper]``. For a supremum ``lower``
        is the search value and ``upper`` the guaranteed bound; for an infimum
        (``lambda_min_M``) the other way round. ``upper = inf`` (``lower =
        -inf`` for an infimum) when no bound exists (see ``unbounded``).
    kind
        ``"sup"`` or ``"inf"``.
    equation
        Where the constant is defined.
    gap
        Achieved relative gap ``(upper − lower) / max(|lower|, |upper|)``.
    converged
        Whether the requested gap was reached within the node budget.
    nodes
        Boxes evaluated.
    at
        Coordinates (and, for ``k_C1``, the direction) of the search value.
    unbounded
        Why there is no guaranteed bound (an unranged prismatic coordinate), else None.
    """

    name: str
    lower: float
    upper: float
    kind: Literal["sup", "inf"]
    equation: str
    gap: float
    converged: bool
    nodes: int
    at: Mapping[str, float] = field(default_factory=dict)
    unbounded: str | None = None
    #: which arithmetic proved the guaranteed end
    arithmetic: str = "float, inflated by a relative 1e-9"

    @property
    def search(self) -> float:
        """The value found by search (attained, up to rounding)."""
        return self.lower if self.kind == "sup" else self.upper

    @property
    def guaranteed(self) -> float:
        """The certified side: an upper bound of a supremum, a lower bound of an infimum."""
        return self.upper if self.kind == "sup" else self.lower

    def to_dict(self) -> dict[str, float | None]:
        """``{"lower": x, "upper": y}`` (infinite values become None).

        Returns
        -------
        dict
            ``{"lower": x, "upper": y}``, infinite values as None.
        """
        return {"lower": finite_or_none(self.lower), "upper": finite_or_none(self.upper)}

    def details(self) -> dict[str, Any]:
        """Everything else, JSON-ready.

        Returns
        -------
        dict
            Kind, equation, gap, convergence, nodes, point, reason and arithmetic.
        """
        return {"kind": self.kind, "equation": self.equation,
                "gap": finite_or_none(self.gap), "converged": self.converged,
                "nodes": self.nodes, "at": dict(self.at), "unbounded": self.unbounded,
                "arithmetic": self.arithmetic}


@dataclass(frozen=True)
class ModelBounds:
    """The certified constants of one plant."""

    plant: str
    target_gap: float
    constants: Mapping[str, ConstantBound]
    domain: Mapping[str, tuple[float, float] | str]

    def __getitem__(self, name: str) -> ConstantBound:
        """Return the constant ``name``."""
        return self.constants[name]

    def to_dict(self) -> dict[str, dict[str, float | None]]:
        """``{name: {"lower": x, "upper": y}}`` for every constant computed.

        Returns
        -------
        dict
            ``{name: {"lower": x, "upper": y}}``.
        """
        return {k: v.to_dict() for k, v in self.constants.items()}


def finite_or_none(x: float) -> float | None:
    """``x`` if finite, else None (JSON has no infinity).

    Parameters
    ----------
    x
        A number.

    Returns
    -------
    float or None
        ``x`` or None.
    """
    return float(x) if math.isfinite(x) else None


ROUNDED_FLOATS = "float Taylor models, guaranteed end inflated by a relative 1e-9 (not in arb)"


def unbounded_bound(plant: Plant, name: str, kind: Literal["sup", "inf"], missing: list[str]
                    ) -> ConstantBound:
    """Return the result for a constant that depends on coordinates without a bounded domain.

    Parameters
    ----------
    plant
        The plant (unused; kept for the call sites' symmetry).
    name
        The constant.
    kind
        ``"sup"`` or ``"inf"``.
    missing
        The coordinates without a domain.

    Returns
    -------
    ConstantBound
        Infinite on the guaranteed side, with the reason.
    """
    reason = (f"coordinate(s) {', '.join(missing)} enter {name} and have no bounded domain "
              "(a prismatic or non-periodic coordinate needs limits.position)")
    lo, hi = (-math.inf, math.nan) if kind == "inf" else (math.nan, math.inf)
    return ConstantBound(name, lo, hi, kind, CONSTANTS[name], math.inf, False, 0, {}, reason)

