"""Controller gains written in a spec: a list (a diagonal) or a list of rows (a matrix).

The one parser of ``Kp``, ``Kv``, ``Ki`` (and any other square gain) of a spec; the
verify and simulate stages call it through `Spec.gain_matrix`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from ctrlcheck.spec.document import Spec
    from ctrlcheck.spec.yaml_lines import Path_

Array = NDArray[np.float64]


def _shape_of(value: Any) -> str:
    """How a malformed gain looks, for the error message (``3 entries``, ``2×3 matrix``)."""
    if not isinstance(value, list | tuple):
        return f"{type(value).__name__} {value!r}"
    if value and all(isinstance(r, list | tuple) for r in value):
        widths = sorted({len(r) for r in value})
        cols = str(widths[0]) if len(widths) == 1 else "/".join(map(str, widths))
        return f"a {len(value)}×{cols} matrix"
    return f"{len(value)} entries"


def gain_matrix(spec: Spec, path: Path_, value: Any, n: int) -> Array:
    """Read the n×n gain at ``path``: a list is its diagonal, a list of rows the matrix.

    Parameters
    ----------
    spec
        The spec the gain belongs to (evaluates parameter expressions, locates errors).
    path
        Key path of the gain in the spec, e.g. ``("controllers", "pid", "Kp")``.
    value
        The gain as written: n numbers/expressions, or n rows of n.
    n
        Number of coordinates the gain acts on.

    Returns
    -------
    ndarray
        The n×n matrix (float64) at the nominal parameter values.

    Raises
    ------
    SpecError
        The gain is neither n entries nor an n×n matrix; the message names the field
        (through ``path``) and the shape found.
    """
    rows = isinstance(value, list | tuple) and bool(value) and \
        any(isinstance(r, list | tuple) for r in value)
    if rows:
        ok = len(value) == n and all(isinstance(r, list | tuple) and len(r) == n for r in value)
        if ok:
            return spec.matrix(path, value)
    elif isinstance(value, list | tuple) and len(value) == n:
        return np.diag([spec.value(path + (i,), v) for i, v in enumerate(value)]).astype(float)
    raise spec.error(path, f"expected {n} gains (one per coordinate, the diagonal) or an "
                     f"{n}×{n} matrix for the {n} coordinates; found {_shape_of(value)}")
