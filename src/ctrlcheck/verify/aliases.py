"""Check ids that were renamed or merged, still accepted in ``verify:`` keys and ``--only``.

An old spec file (strict mode rejects keys that match no check) keeps working: a
key or pattern written with an old id also matches the id that replaced it.

``lyapunov.<c>.pid_bound`` -> ``pid.<c>.bound_matrix``
    Pérez Méndez 2022, eq. (3.27) was evaluated twice; the one check is
    ``pid.<c>.bound_matrix`` (`ctrlcheck.verify.pid_conditions`), computed with
    `ctrlcheck.verify.lyapunov.pid_bound_matrix`.
"""

from __future__ import annotations

import re

#: (old id pattern, replacement); ``<c>`` is any controller name or glob without a dot
ALIASES: tuple[tuple[re.Pattern[str], str], ...] = (
    (re.compile(r"^lyapunov\.([^.]+)\.pid_bound$"), r"pid.\1.bound_matrix"),
)


def expand(pattern: str) -> tuple[str, ...]:
    """``pattern`` and, if it names an old check id, the id (or pattern) that replaced it.

    Parameters
    ----------
    pattern
        A ``verify:`` key or ``--only`` pattern (glob, id or id prefix).

    Returns
    -------
    tuple of str
        ``(pattern,)`` or ``(pattern, replacement)``.
    """
    out = [pattern]
    for old, new in ALIASES:
        if old.match(pattern):
            out.append(old.sub(new, pattern))
    return tuple(out)
