"""Helpers shared by the commands: error handling, argument parsing, writing files."""

from __future__ import annotations

import functools
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, ParamSpec, TypeVar

import numpy as np
import typer

from ctrlcheck.errors import ExprError, PkgError, UsageError
from ctrlcheck.spec.expr import parse_expr

P = ParamSpec("P")
T = TypeVar("T")


_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def printable(text: str) -> str:
    r"""``text`` with control characters (ESC, NUL, ...) shown as ``\x1b`` escapes.

    Spec text (keys, names) reaches the terminal through this, so a key holding an escape
    sequence cannot restyle the terminal, whether or not colour is on.
    """
    return _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}", text)


def handles_errors(fn: Callable[P, T]) -> Callable[P, T]:
    """Report `PkgError` on stderr (one paragraph per problem) and exit with its code."""

    @functools.wraps(fn)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> T:
        from ctrlcheck.cli import console

        console.reset_consoles()
        try:
            return fn(*args, **kwargs)
        except PkgError as exc:
            text = printable(str(exc))
            console.err.print(f"error: {text}" if "\n" not in text else
                              "error: " + text.replace("\n", "\n       "))
            raise typer.Exit(code=exc.exit_code) from None

    return wrapper


def parse_assignments(text: str | None, names: Sequence[str], *, option: str) -> dict[str, float]:
    """Parse ``q1=0.3,q2=-1.2`` (values may be expressions such as ``pi/4`` or ``45 deg``)."""
    out: dict[str, float] = {}
    if not text:
        return out
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        if "=" not in part:
            raise UsageError(f"{option}: expected NAME=VALUE pairs separated by commas, "
                             f"found {part!r}")
        key, value = (s.strip() for s in part.split("=", 1))
        if key not in names:
            raise UsageError(f"{option}: {key!r} is not one of {list(names)}")
        try:
            out[key] = float(parse_expr(value, {}))
        except (ExprError, TypeError) as exc:
            raise UsageError(f"{option}: cannot read the value of {key}: {exc}") from None
    return out


def atomic_write(path: Path, data: str | bytes) -> Path:
    """Write a file atomically; a failure is a `UsageError` (exit 2).

    As `ctrlcheck.model.cachedir.atomic_write`: temporary file in the same folder, fsync,
    rename, fsync of the folder; a symlink's target is replaced and the mode of a replaced
    file is kept.

    Returns
    -------
    Path
        The file written (a symlink's target).
    """
    from ctrlcheck.model.cachedir import atomic_write as _atomic_write

    try:
        return _atomic_write(path, data)
    except OSError as exc:
        raise UsageError(f"cannot write {path}: {exc.strerror or exc}") from None


def matrix_list(a: Any) -> Any:
    """Numpy -> nested lists of floats, with tiny round-off (|x| < 1e-14 max) set to 0."""
    arr = np.asarray(a, dtype=float)
    scale = max(1.0, float(np.abs(arr).max())) if arr.size else 1.0
    arr = np.where(np.abs(arr) < 1e-14 * scale, 0.0, arr)
    return arr.tolist()


def default_controller(spec: Any) -> str:
    """Return the spec's one simulable controller, for commands run without ``--controller``.

    Parameters
    ----------
    spec
        The loaded spec (`ctrlcheck.spec.Spec`).

    Returns
    -------
    str
        The controller's name.

    Raises
    ------
    UsageError
        The spec has none, or several, that can be simulated.
    """
    from ctrlcheck.simulate.checks import runnable_controllers

    names = runnable_controllers(spec)
    if len(names) == 1:
        return names[0]
    raise UsageError(f"{spec.path}: choose a controller with --controller; the spec has "
                     f"{names or 'none that can be simulated'}")
