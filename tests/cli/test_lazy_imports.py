"""``ctrlcheck --help`` and ``check-spec`` import only what they use (issue 10).

Measured by the modules a fresh interpreter has loaded, not by time (speed belongs in
benchmarks/): ``--help`` needs no numerical library; ``check-spec`` needs the spec, the
model and the check families' declarations, but not the report (jinja2, matplotlib), the
Dask scheduler or scipy.stats (a sweep's sampling).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

PROBE = """
import json, sys
from ctrlcheck.cli.app import main
sys.argv = ["ctrlcheck", *{args!r}]
try:
    main()
except SystemExit:
    pass
print("MODULES=" + json.dumps(sorted(sys.modules)), file=sys.stderr)
"""


def _modules(*args: str) -> set[str]:
    res = subprocess.run([sys.executable, "-c", PROBE.format(args=list(args))], cwd=ROOT,
                         capture_output=True, text=True, timeout=300, check=False)
    line = next(ln for ln in res.stderr.splitlines() if ln.startswith("MODULES="))
    return set(json.loads(line.removeprefix("MODULES=")))


def test_help_imports_no_numerical_library_and_no_command_module():
    mods = _modules("--help")
    assert not {"numpy", "sympy", "scipy", "control", "cvxpy", "numba", "matplotlib",
                "pydantic"} & mods
    assert not any(m.startswith("ctrlcheck.cli.commands.") for m in mods)


@pytest.mark.slow
def test_check_spec_imports_the_family_modules_but_not_the_report_or_the_sweep_engine():
    from ctrlcheck.pipeline import FAMILY_MODULES

    mods = _modules("check-spec", str(ROOT / "specs" / "pendulum-1dof.yaml"))
    assert set(FAMILY_MODULES) <= mods  # the families say which verify: keys can match
    assert not {"jinja2", "matplotlib", "distributed", "dask", "scipy.stats"} & mods
    assert not any(m.startswith("ctrlcheck.report") for m in mods)
