"""The ``ctrlcheck`` command: a thin typer layer over the library.

Exit codes: 0 every check passes, 1 a check failed, 2 bad spec or usage,
3 inconclusive or solver error, 4 internal error (a bug in ctrlcheck or a
dependency; see docs/ci.md). Errors users can cause are `PkgError`s, caught
once per command and printed to stderr as ``file:line:col: field: message``.
Anything else is a bug: a rich traceback (locals only with ``--debug``), exit 4.

Start-up is lazy: the command modules (and numpy, sympy, python-control, ...)
are imported only when their command runs. ``ctrlcheck --help`` lists the
commands from an `ast` scan of ``ctrlcheck/cli/commands/*.py`` (the name in
``@app.command("name")`` and the first docstring line), so it costs a python
start plus typer.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer

# typer vendors its own click (typer._click); its group calls these hooks with those types
from typer._click import Command, Context, HelpFormatter
from typer.core import TyperCommand, TyperGroup

from ctrlcheck import __version__

#: exit code of an unexpected exception (a bug), distinct from 1 "a check failed"
EXIT_INTERNAL = 4


@dataclass(frozen=True)
class _Entry:
    name: str
    module: str
    help: str


def _manifest() -> list[_Entry]:
    """Commands of every module in `ctrlcheck.cli.commands`, found without importing them."""
    from ctrlcheck.cli import commands

    order = ["model", "design"]  # first in --help: the everyday flow
    mods = sorted((m.name for m in pkgutil.iter_modules(commands.__path__)),
                  key=lambda n: (order.index(n) if n in order else len(order), n))
    out: list[_Entry] = []
    for mod in mods:
        path = Path(commands.__path__[0]) / f"{mod}.py"
        try:
            tree = ast.parse(path.read_text(encoding="utf-8"))
        except (OSError, SyntaxError):  # not a plain source file: fall back to importing it
            out += _entries_by_import(mod)
            continue
        for node in ast.walk(tree):
            if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                continue
            for deco in node.decorator_list:
                if not (isinstance(deco, ast.Call) and isinstance(deco.func, ast.Attribute)
                        and deco.func.attr == "command"):
                    continue
                name = node.name.replace("_", "-")
                if deco.args and isinstance(deco.args[0], ast.Constant):
                    name = str(deco.args[0].value)
                text = ast.get_docstring(node) or ""
                for kw in deco.keywords:
                    if kw.arg == "name" and isinstance(kw.value, ast.Constant):
                        name = str(kw.value.value)
                    if kw.arg == "help" and isinstance(kw.value, ast.Constant):
                        text = str(kw.value.value)
                out.append(_Entry(name, mod, text))
    return out


def _entries_by_import(mod: str) -> list[_Entry]:
    sub = _load(mod)
    return [_Entry(n, mod, c.help or "") for n, c in sub.items()]


_LOADED: dict[str, dict[str, Command]] = {}


def _load(mod: str) -> dict[str, Command]:
    """Import one command module and build its click commands (once)."""
    if mod not in _LOADED:
        module = importlib.import_module(f"ctrlcheck.cli.commands.{mod}")
        reg = getattr(module, "register", None)
        sub = typer.Typer(add_completion=False, pretty_exceptions_show_locals=False)
        if callable(reg):
            reg(sub)

        @sub.callback()
        def _noop() -> None:  # forces a group, so one-command modules work the same way
            pass

        group = typer.main.get_group(sub)
        _LOADED[mod] = dict(group.commands)
    return _LOADED[mod]


class _LazyGroup(TyperGroup):
    """A typer group whose commands are imported only when they run (or their help shows)."""

    def list_commands(self, ctx: Context) -> list[str]:
        return [e.name for e in _manifest_cached()]

    def get_command(self, ctx: Context, cmd_name: str) -> Command | None:
        entry = next((e for e in _manifest_cached() if e.name == cmd_name), None)
        if entry is None:
            return None
        if entry.module in _LOADED or not getattr(self, "_listing", False):
            return _load(entry.module).get(cmd_name)
        # listing the commands in the root --help: a stub with the help text is enough
        return TyperCommand(cmd_name, help=entry.help)

    def format_help(self, ctx: Context, formatter: HelpFormatter) -> None:
        self._listing = True
        try:
            super().format_help(ctx, formatter)
        finally:
            self._listing = False

    def resolve_command(self, ctx: Context,
                        args: list[str]) -> tuple[str | None, Command | None, list[str]]:
        self.commands = {e.name: TyperCommand(e.name) for e in _manifest_cached()}  # typo hints
        return super().resolve_command(ctx, args)


_MANIFEST: list[_Entry] | None = None


def _manifest_cached() -> list[_Entry]:
    global _MANIFEST
    if _MANIFEST is None:
        _MANIFEST = _manifest()
    return _MANIFEST


app = typer.Typer(
    name="ctrlcheck",
    cls=_LazyGroup,
    help="Describe a plant once in YAML; derive its model, linearize, design, verify, "
    "simulate and report.",
    no_args_is_help=True,
    pretty_exceptions_show_locals=False,
    add_completion=False,
)


def _version(value: bool) -> None:
    if value:
        print(f"ctrlcheck {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    debug: Annotated[bool, typer.Option("--debug", help="Show locals in tracebacks.")] = False,
    version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                          help="Print the version and exit.")] = False,
) -> None:
    """Ctrlcheck: exact models, certified checks, honest verdicts."""
    # typer reads this when it prints the traceback of an unexpected error
    app.pretty_exceptions_show_locals = debug
    global DEBUG
    DEBUG = debug


#: set by the root callback: --debug was given
DEBUG = False


def main() -> None:
    """Console-script entry point: exit 4 (not 1) when ctrlcheck itself crashes."""
    try:
        app()
    except Exception as exc:  # the last line of defence: a bug, not a user error
        _internal_error(exc)


def _internal_error(exc: BaseException) -> None:
    """Print a rich traceback (locals only under ``--debug``) and exit `EXIT_INTERNAL`."""
    from rich.traceback import Traceback

    from ctrlcheck.cli import console

    console.err.print(Traceback.from_exception(type(exc), exc, exc.__traceback__,
                                               show_locals=DEBUG))
    console.err.print(f"internal error (a bug in ctrlcheck, please report it): "
                      f"{type(exc).__name__}: {exc}")
    sys.exit(EXIT_INTERNAL)
