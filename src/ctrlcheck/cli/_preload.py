"""Imported once by the forkserver of ``verify --jobs N``: every check family, registered.

Each worker process forks from the server, so the imports (numpy, sympy, cvxpy, numba,
python-control, ...) and the family registration are paid once, not once per worker.
"""

from ctrlcheck.cli import verify_run as _verify_run  # noqa: F401
from ctrlcheck.pipeline import discover

discover()
