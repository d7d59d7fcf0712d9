# Type-checker view of the lazily imported API (see __init__.py).
from ctrlcheck.api import derive as derive
from ctrlcheck.api import linearize as linearize
from ctrlcheck.api import load as load
from ctrlcheck.api import simulate as simulate
from ctrlcheck.api import verify as verify

__version__: str
__all__ = ["__version__", "derive", "linearize", "load", "simulate", "verify"]
