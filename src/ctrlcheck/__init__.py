"""ctrlcheck: plant specs to verified controllers.

``import ctrlcheck`` is cheap: the API functions (`load`, `derive`, `linearize`,
`verify`, `simulate`; see `ctrlcheck.api`) are imported on first use.
"""

from __future__ import annotations

import importlib as _importlib
import sys as _sys
import types as _types
from typing import Any as _Any

__version__ = "0.1.0"

__all__ = ["__version__", "derive", "linearize", "load", "simulate", "verify"]
_API = frozenset(__all__) - {"__version__"}


class _Package(_types.ModuleType):
    """``ctrlcheck.linearize`` is the API function even once the stage module of the same
    name is imported (the import system sets each submodule as an attribute of its package;
    ``import ctrlcheck.linearize`` and ``from ctrlcheck.linearize import ...`` still reach
    the module through ``sys.modules``)."""

    def __getattribute__(self, name: str) -> _Any:
        if name in _API:
            # importlib rather than an import statement: every stage imports `ctrlcheck` for
            # __version__, and a static import of the top layer here would make
            # import-linter see each of them import the pipeline
            return getattr(_importlib.import_module("ctrlcheck.api"), name)
        return super().__getattribute__(name)

    def __dir__(self) -> list[str]:
        return sorted(_API | {"__version__"})


_sys.modules[__name__].__class__ = _Package
