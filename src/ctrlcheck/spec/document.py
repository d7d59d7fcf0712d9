"""The loaded spec: `Spec` (validated model, symbols, nominal values, line map) and names."""

from __future__ import annotations

import keyword
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

from ctrlcheck.errors import ExprError, SpecError, SpecIssue
from ctrlcheck.spec.expr import CONSTANTS, FUNCTIONS, parse_expr
from ctrlcheck.spec.schema import SpecModel
from ctrlcheck.spec.urdf import UrdfSource
from ctrlcheck.spec.yaml_lines import Locations, Path_, locate

__all__ = ["RESERVED_NAMES", "Spec", "dot"]

#: names a parameter or coordinate may not take: the functions and constants of expressions,
#: time, and Python's keywords and module names (they would clash in generated code)
RESERVED_NAMES = frozenset({*FUNCTIONS, *CONSTANTS, "t", "oo", "nan", "zoo", "math", "np",
                            "numpy", "numba", *keyword.kwlist})


def dot(name: str) -> str:
    """Name of the velocity of coordinate ``name`` as written in specs (``q1_dot``)."""
    return f"{name}_dot"


@dataclass(frozen=True)
class Spec:
    """A validated spec: the pydantic model plus what later stages need.

    Attributes
    ----------
    path, text, sha256
        Where it came from and its exact content (reports cite the hash).
    model
        The validated `SpecModel`.
    locations
        ``{key path: (line, column)}`` for every node, 1-based.
    symbols
        Base parameters (those given as numbers or ranges) as sympy symbols;
        they stay symbolic through derivation so robustness sweeps can vary them.
    nominal
        Nominal value of every parameter, base and derived.
    parameter_exprs
        Every parameter as a sympy expression of the base symbols.
    ranges
        Uncertainty ranges of the parameters that declare one.
    urdf
        For ``kind: urdf``: the URDF file read and checked (`UrdfSource`), else None.
    """

    path: Path
    text: str
    sha256: str
    model: SpecModel
    locations: Locations
    symbols: dict[str, sp.Symbol]
    nominal: dict[str, float]
    parameter_exprs: dict[str, sp.Expr]
    ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    urdf: UrdfSource | None = None

    @property
    def name(self) -> str:
        """The spec's ``name:``."""
        return self.model.name

    def issue(self, path: Path_, message: str, hint: str | None = None) -> SpecIssue:
        """Return a `SpecIssue` located at ``path`` (or its nearest located ancestor)."""
        line, col = locate(self.locations, path)
        return SpecIssue(str(self.path), path, line, col, message, hint)

    def error(self, path: Path_, message: str, hint: str | None = None) -> SpecError:
        """Return a `SpecError` for one problem at ``path``."""
        return SpecError([self.issue(path, message, hint)])

    def expr(
        self, path: Path_, value: Any, extra: Mapping[str, sp.Expr] | None = None
    ) -> sp.Expr:
        """Parse the expression at ``path`` with parameters (and ``extra`` names) in scope."""
        names: dict[str, sp.Expr] = dict(self.parameter_exprs)
        if extra:
            names.update(extra)
        try:
            return parse_expr(value, names)
        except ExprError as exc:
            raise self.error(path, str(exc)) from None

    def value(self, path: Path_, value: Any) -> float:
        """Evaluate a parameter-only expression at the nominal parameter values."""
        e = self.expr(path, value).subs(self.symbols_to_nominal())
        try:
            return float(e)
        except TypeError:
            raise self.error(path, f"expected a number, found {value!r}") from None

    def matrix(self, path: Path_, rows: Any) -> np.ndarray:
        """Evaluate a matrix (list of rows) of parameter expressions at the nominal values."""
        return np.array([[self.value(path + (i, j), v) for j, v in enumerate(r)]
                         for i, r in enumerate(rows)], dtype=float)

    def gain_matrix(self, path: Path_, value: Any, n: int) -> np.ndarray:
        """Read the n×n gain at ``path`` (a list is the diagonal); see `ctrlcheck.spec.gains`.

        Parameters
        ----------
        path
            Key path of the gain, e.g. ``("controllers", "pid", "Kp")``.
        value
            The gain as written in the spec.
        n
            Number of coordinates.

        Returns
        -------
        ndarray
            The n×n float64 matrix; a `SpecError` naming the field for any other shape.
        """
        from ctrlcheck.spec.gains import gain_matrix

        return gain_matrix(self, path, value, n)

    def symbols_to_nominal(self) -> dict[sp.Symbol, float]:
        """Substitution dict: base symbol -> nominal value."""
        return {s: self.nominal[n] for n, s in self.symbols.items()}
