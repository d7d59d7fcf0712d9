"""ctrlcheck: plant specs to verified controllers.

``import ctrlcheck`` is cheap: the API (`load`, `derive`, `linearize`, `verify`,
`simulate`; see `ctrlcheck.api`) is imported on first use.

Three API names are also stage modules (`ctrlcheck.linearize`, `ctrlcheck.verify`,
`ctrlcheck.simulate`). They stay the real modules, so ``import ctrlcheck.verify.result``
and ``mock.patch("ctrlcheck.simulate.simulate")`` work as usual, and calling one runs the
API function of that name: ``ctrlcheck.linearize("specs/cart-pole.yaml")``.
"""

from __future__ import annotations

import importlib as _importlib
import sys as _sys
import types as _types
from typing import Any as _Any

__version__ = "0.1.0"

__all__ = ["__version__", "derive", "linearize", "load", "simulate", "verify"]
_FUNCTIONS = frozenset({"load", "derive"})
_CALLABLE_MODULES = frozenset({"linearize", "verify", "simulate"})


def _api(name: str) -> _Any:
    # importlib rather than an import statement: every stage imports `ctrlcheck` for
    # __version__, and a static import of the top layer here would make import-linter see
    # each of them import the pipeline
    return getattr(_importlib.import_module("ctrlcheck.api"), name)


class _CallableModule(_types.ModuleType):
    """A stage module that, when called, runs the API function of the same name."""

    def __call__(self, *args: _Any, **kwargs: _Any) -> _Any:
        return _api(self.__name__.rsplit(".", 1)[1])(*args, **kwargs)


class _Package(_types.ModuleType):
    def __getattribute__(self, name: str) -> _Any:
        if name in _FUNCTIONS:
            return _api(name)
        if name in _CALLABLE_MODULES:
            mod = _importlib.import_module(f"ctrlcheck.{name}")
            if not isinstance(mod, _CallableModule):
                mod.__class__ = _CallableModule
            return mod
        return super().__getattribute__(name)

    def __dir__(self) -> list[str]:
        return sorted(_FUNCTIONS | _CALLABLE_MODULES | {"__version__"})


_sys.modules[__name__].__class__ = _Package
