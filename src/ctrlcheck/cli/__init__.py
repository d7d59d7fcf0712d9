"""Command-line interface (typer + rich).

Importing this package pins the BLAS kernel before numpy is loaded (`pin_numerics`), so the
command's numbers do not depend on the CPU it runs on (docs/ci.md, "Same numbers on any
machine").
"""

from __future__ import annotations

import os
import platform
import sys

#: OpenBLAS kernel every x86-64 CPU numpy supports can run (SSE4.2, numpy's x86-64 baseline)
PINNED_CORETYPE = "Nehalem"
#: the environment the command's BLAS runs with, unless CTRLCHECK_NATIVE_BLAS is set
PINNED_ENV = {"OPENBLAS_CORETYPE": PINNED_CORETYPE, "OPENBLAS_L2_SIZE": "512",
              "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
              "MKL_CBWR": "COMPATIBLE"}


def pin_numerics() -> bool:
    """Fix the BLAS kernel, its cache-size blocking and its thread count before numpy loads.

    OpenBLAS picks a kernel for the CPU (SkylakeX, Haswell, Zen, ...) and a thread count for
    the machine; each changes the order of floating-point sums, so the last bits of every
    matrix product, and through ill-conditioned steps (SDPs, Cholesky of near-singular
    matrices) digits a report shows, depend on the machine. One fixed kernel, blocking and a
    single thread make them the same on every x86-64 CPU. ``CTRLCHECK_NATIVE_BLAS=1`` keeps
    the machine's own choice (faster on large problems; numbers may then differ in digits
    beyond their stated precision).

    Returns
    -------
    bool
        True when the environment was pinned, False when numpy was already loaded, the
        machine is not x86-64 or the user opted out.
    """
    if os.environ.get("CTRLCHECK_NATIVE_BLAS", "") not in ("", "0"):
        return False
    if "numpy" in sys.modules or platform.machine().lower() not in ("x86_64", "amd64"):
        return False
    os.environ.update(PINNED_ENV)
    return True


pin_numerics()
