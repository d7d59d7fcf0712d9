"""The CLI's BLAS pin: OpenBLAS itself reports the kernel it runs (`openblas_get_corename`)."""

from __future__ import annotations

import os
import platform
import subprocess
import sys

import pytest

PROBE = r"""
import ctypes, glob, os, sys
import ctrlcheck.cli  # pins before numpy loads
import numpy
libs = glob.glob(os.path.join(os.path.dirname(numpy.__file__), os.pardir, "numpy.libs",
                              "*openblas*"))
for f in libs:
    lib = ctypes.CDLL(f)
    for fn in ("scipy_openblas_get_corename64_", "openblas_get_corename",
               "scipy_openblas_get_corename"):
        if hasattr(lib, fn):
            g = getattr(lib, fn)
            g.restype = ctypes.c_char_p
            print(g().decode(), os.environ.get("OPENBLAS_NUM_THREADS"))
            sys.exit(0)
print("none")
"""


def _probe(**env: str) -> str:
    e = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE",
                                                        "CTRLCHECK_NATIVE_BLAS")}
    e.update(env)
    out = subprocess.run([sys.executable, "-c", PROBE], env=e, capture_output=True, text=True,
                         timeout=120, check=True)
    return out.stdout.strip()


@pytest.mark.skipif(platform.machine().lower() not in ("x86_64", "amd64"), reason="x86-64 only")
def test_the_cli_runs_one_kernel_whatever_the_environment_asks():
    first = _probe(OPENBLAS_CORETYPE="Sandybridge")
    if first == "none":
        pytest.skip("numpy's BLAS is not OpenBLAS")
    assert first == "Nehalem 1"
    assert _probe(OPENBLAS_CORETYPE="Haswell") == "Nehalem 1"
    # the opt-out keeps what the environment asks for
    assert _probe(OPENBLAS_CORETYPE="Sandybridge", CTRLCHECK_NATIVE_BLAS="1").split()[0] == \
        "Sandybridge"
