"""Imported once by the forkserver of ``verify --jobs N``: every check family, registered.

Each worker process forks from the server, so the imports (numpy, sympy, cvxpy, numba,
python-control, ...) and the family registration are paid once, not once per worker.
The report writer is imported too (``verify --report``), since a worker may need it.
"""

from ctrlcheck.cli import verify_run as _verify_run  # noqa: F401
from ctrlcheck.cli.commands import report as _report  # noqa: F401
from ctrlcheck.pipeline import discover

discover()
