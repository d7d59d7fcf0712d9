"""An optional wall-clock limit that stops a computation and never changes its result.

Every budget that can change a verdict counts work (boxes, bisection steps,
attempts, samples), so a result is the same on any machine and under any load.
A user may still want a run bounded in seconds (``ctrlcheck roa --time-budget``,
the roa options' ``time_budget``): `WallClock.check` raises
`ctrlcheck.errors.WallClockLimit` (exit 3, "no verdict") once the limit is
passed, so the run ends with an error that names the limit instead of a verdict
that depends on the machine's speed.
"""

from __future__ import annotations

import math
import time

from ctrlcheck.errors import WallClockLimit

__all__ = ["WallClock", "WallClockLimit"]


class WallClock:
    """A wall-clock limit in seconds, or none (``seconds=None``: `check` never raises).

    Parameters
    ----------
    seconds
        The limit (> 0), or None.
    what
        How the user asked for it, for the message (``"--time-budget 60 s"``,
        ``"specs/x.yaml:62:14: verify.roa.pd.certified.options.time_budget = 20 s"``).
    started
        `time.monotonic` at the start of what the limit covers (default: now).
    """

    def __init__(self, seconds: float | None, *, what: str, started: float | None = None):
        if seconds is not None and not (math.isfinite(seconds) and seconds > 0):
            raise ValueError(f"a wall-clock limit must be a finite number > 0 (got {seconds!r})")
        self.seconds = seconds
        self.what = what
        self.started = time.monotonic() if started is None else started

    @classmethod
    def none(cls) -> WallClock:
        """Return the absent limit.

        Returns
        -------
        WallClock
            A clock whose `check` never raises.
        """
        return cls(None, what="none")

    def check(self, done: str = "") -> None:
        """Raise `WallClockLimit` when the limit has passed (the result is then not given).

        Parameters
        ----------
        done
            The work done so far, for the message (e.g. ``"412 000 boxes"``).

        Raises
        ------
        WallClockLimit
            Once more than ``seconds`` have passed since ``started``.
        """
        if self.seconds is None or time.monotonic() - self.started <= self.seconds:
            return
        after = f" after {done}" if done else ""
        raise WallClockLimit(
            f"wall-clock limit {self.what} reached{after}: no verdict. Results depend on "
            "work budgets only (the roa search: max_boxes / --max-boxes), never on time; "
            "raise the limit or drop it to get the verdict")
