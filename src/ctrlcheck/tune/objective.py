"""Tuning objectives: weighted sums of named performance indices, parsed by a tiny grammar.

Grammar (no ``eval``: a hand-written tokenizer and recursive descent)::

    objective := term ('+' term)*
    term      := factor ('*' factor)*        (at most one factor is an index name)
    factor    := NUMBER | NAME

Indices of one simulated run (worst over the coordinates / inputs; SI units, angles in rad):

* ``l2``: L2 index √((1/T) ∫ ‖q̃‖²), Pérez Méndez 2022, eq. (4.2) (rad).
* ``settling``: the largest 2 % settling time (s); a coordinate not settled by T counts as
  T (1 + |q̃(T)| / band), so the objective still tells "almost" from "far".
* ``overshoot``: the largest overshoot (percent of the step).
* ``sse``: the largest steady-state error |q̃_i(T)| (rad).
* ``effort``: the largest peak command over its limit, max_j max_k |u_cmd,j,k| / u_max,j
  (1 = at the limit; inputs without a limit count their peak in SI units).
* ``itae``: Σ_i ∫ t |q̃_i(t)| dt (rad s²).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import SynthesisError

Array = NDArray[np.float64]

#: index name -> (unit, description)
INDICES: dict[str, tuple[str, str]] = {
    "l2": ("rad", "L2 index, Pérez Méndez 2022, eq. (4.2)"),
    "settling": ("s", "largest 2 % settling time"),
    "overshoot": ("%", "largest overshoot"),
    "sse": ("rad", "largest |steady-state error|"),
    "effort": ("1", "largest peak command / effort limit"),
    "itae": ("rad s²", "Σ ∫ t |q̃| dt"),
}

_TOKEN = re.compile(r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_]"
                    r"[A-Za-z0-9_]*)|(?P<op>[+*]))")


@dataclass(frozen=True)
class Objective:
    """A weighted sum Σ w_k index_k (+ a constant).

    Attributes
    ----------
    text
        The objective as the user wrote it.
    terms
        (weight, index name) pairs.
    constant
        Sum of the terms without an index.
    """

    text: str
    terms: tuple[tuple[float, str], ...]
    constant: float = 0.0

    @property
    def names(self) -> tuple[str, ...]:
        """The indices used, in order of appearance."""
        return tuple(dict.fromkeys(n for _, n in self.terms))

    def value(self, values: dict[str, Array]) -> Array:
        """Σ w_k index_k for arrays of index values (one entry per run)."""
        total: Array = np.full(np.shape(next(iter(values.values()))), self.constant, float)
        for w, name in self.terms:
            total = total + w * values[name]
        return total


def parse_objective(text: str) -> Objective:
    """Parse ``'settling + 0.1*effort'`` into an `Objective` (see the module docstring).

    Parameters
    ----------
    text
        Names of `INDICES`, numbers, ``+`` and ``*`` (one index per term).

    Returns
    -------
    Objective
        The parsed weighted sum.

    Raises
    ------
    SynthesisError
        The text is not in the grammar (nothing is ever evaluated as code).
    """
    tokens: list[tuple[str, str]] = []
    pos = 0
    src = text.strip()
    while pos < len(src):
        m = _TOKEN.match(src, pos)
        if m is None or m.end() == pos:
            raise SynthesisError(f"--objective: cannot read {src[pos:]!r} in {text!r}; write a "
                             "weighted sum of " + ", ".join(INDICES) + ", e.g. "
                             "'settling+0.1*effort'")
        kind = m.lastgroup
        assert kind is not None
        tokens.append((kind, m.group(kind)))
        pos = m.end()
        while pos < len(src) and src[pos].isspace():
            pos += 1
    if not tokens:
        raise SynthesisError("--objective is empty; e.g. 'settling+0.1*effort'")
    terms: list[tuple[float, str]] = []
    constant = 0.0
    i = 0

    def factor() -> tuple[float, str | None]:
        nonlocal i
        if i >= len(tokens) or tokens[i][0] == "op":
            raise SynthesisError(f"--objective: expected a number or an index name in {text!r}")
        kind, tok = tokens[i]
        i += 1
        if kind == "num":
            v = float(tok)
            if not math.isfinite(v):
                raise SynthesisError(f"--objective: weight {tok!r} is not finite")
            return v, None
        if tok not in INDICES:
            raise SynthesisError(f"--objective: unknown index {tok!r}; the indices are "
                             + ", ".join(INDICES))
        return 1.0, tok

    while True:
        w, name = factor()
        while i < len(tokens) and tokens[i] == ("op", "*"):
            i += 1
            w2, n2 = factor()
            if name is not None and n2 is not None:
                raise SynthesisError(f"--objective: {name}*{n2}: products of indices are not "
                                 "weighted sums")
            w, name = w * w2, name or n2
        if name is None:
            constant += w
        else:
            terms.append((w, name))
        if i >= len(tokens):
            break
        if tokens[i] != ("op", "+"):
            raise SynthesisError(f"--objective: expected '+' or '*' before {tokens[i][1]!r} in "
                             f"{text!r}")
        i += 1
        if i >= len(tokens):
            raise SynthesisError(f"--objective: {text!r} ends with '+'")
    if not terms:
        raise SynthesisError(f"--objective: {text!r} names no index (" + ", ".join(INDICES) + ")")
    return Objective(text=text, terms=tuple(terms), constant=constant)


__all__ = ["INDICES", "Objective", "parse_objective"]
