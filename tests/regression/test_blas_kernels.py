"""Reported values agree across BLAS kernels to the precision their method states.

The same bundled specs are verified twice in subprocesses, once with this machine's default
OpenBLAS kernel and once with ``OPENBLAS_CORETYPE`` forcing another one (only those
subprocesses see it; the test suite's environment is not changed). Kernels differ in
floating-point summation order, which is how ill-conditioned SDPs used to give answers 40 %
apart (the acrobot's ``lyapunov.lqr.decay_sdp``: 1.3022 vs 0.7735).

Oracle: a mathematical property, not a stored output: two evaluations of one quantity must
agree to the precision the method states in ``details.precision_rel`` (the final bisection
bracket, or the solver's accuracy, `ctrlcheck.verify._lmi`), else to 1e-6 relative (exact
routes: Schur / Lyapunov equations in double precision); and every outcome status (pass as
expected, documented failure, ...) must be the same; written values (rounded by
`ctrlcheck.verify.precision`, rounded toward the bound on the grid ``precision.step``) lie on
their grid and differ by at most one step.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT, SPECS

SPEC_NAMES = ("acrobot.yaml", "pendubot.yaml", "inertia-wheel-pendulum.yaml",
              "pendulum-1dof.yaml")
#: exact routes (eigenvalues, Lyapunov equations): double precision, well conditioned
EXACT_RTOL = 1e-6


def _core(coretype: str | None) -> str | None:
    """The kernel OpenBLAS picks with ``OPENBLAS_CORETYPE=coretype`` (None: not OpenBLAS)."""
    env = dict(os.environ, OPENBLAS_VERBOSE="2")
    env.pop("OPENBLAS_CORETYPE", None)
    if coretype:
        env["OPENBLAS_CORETYPE"] = coretype
    out = subprocess.run([sys.executable, "-c", "import numpy; numpy.ones(2) @ numpy.ones(2)"],
                         env=env, capture_output=True, text=True, check=False)
    text = out.stdout + out.stderr
    for line in text.splitlines():
        if line.startswith("Core:"):
            return line.split(":", 1)[1].strip()
    return None


def _verify(tmp: Path, coretype: str | None) -> dict[tuple[str, str], dict]:
    env = dict(os.environ, CTRLCHECK_NATIVE_BLAS="1")  # the kernels themselves, unpinned
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    env.pop("OPENBLAS_CORETYPE", None)
    if coretype:
        env["OPENBLAS_CORETYPE"] = coretype
    out = tmp / f"{coretype or 'default'}.json"
    res = subprocess.run([sys.executable, "-c", "from ctrlcheck.cli.app import main; main()",
                          "verify", *(str(SPECS / n) for n in SPEC_NAMES), "--only",
                          "lyapunov.*", "--only", "closed_loop.*", "-q", "--jobs", "2",
                          "--json", str(out)], env=env, capture_output=True, text=True,
                         timeout=1800, check=False)
    assert res.returncode in (0, 1, 3), res.stderr[-3000:]
    doc = json.loads(out.read_text())
    return {(Path(s["spec"]).name, r["check_id"]): r for s in doc["specs"]
            for r in s["results"]}


def _num(x: object) -> float:
    if x is None:
        return math.nan
    if isinstance(x, str):
        return float(x)  # "inf" / "-inf"
    return float(x)  # type: ignore[arg-type]


@pytest.mark.slow
@pytest.mark.solver
def test_values_agree_across_openblas_kernels(tmp_path):
    default = _core(None)
    if default is None:
        pytest.skip("numpy is not linked to OpenBLAS")
    other = next((c for c in ("Sandybridge", "Haswell", "Nehalem") if c != default
                  and _core(c) == c), None)
    if other is None:
        pytest.skip(f"OpenBLAS accepts no other kernel than {default} here")
    a, b = _verify(tmp_path, None), _verify(tmp_path, other)
    assert set(a) == set(b)
    bad = []
    for key in sorted(a):
        ra, rb = a[key], b[key]
        if ra["status"] != rb["status"]:
            bad.append((key, "status", ra["status"], rb["status"]))
            continue
        if "pass" not in {ra["verdict"], rb["verdict"]} or ra["verdict"] != rb["verdict"]:
            continue  # no value is claimed by an inconclusive result
        x, y = _num(ra["measured"]), _num(rb["measured"])
        rtol = max(EXACT_RTOL, float(ra["details"].get("precision_rel", 0.0)),
                   float(rb["details"].get("precision_rel", 0.0)))
        # written at its precision (ctrlcheck.verify.precision): values that agree to rtol
        # are at most one grid step (>= 2 rtol |x|) apart once written, and no written
        # digit is finer than the grid the result states
        step = max(float(ra["precision"]["step"] or 0.0), float(rb["precision"]["step"] or 0.0))
        if not (x == y or abs(x - y) <= max(step * (1 + 1e-9),
                                            rtol * max(abs(x), abs(y)) + 1e-12)):
            bad.append((key, "measured", x, y, f"rtol {rtol:g}, step {step:g}"))
        for r in (ra, rb):
            st = r["precision"]["step"]
            if st and math.isfinite(_num(r["measured"])):
                n = _num(r["measured"]) / float(st)
                if abs(n - round(n)) > 1e-6:
                    bad.append((key, "off its grid", r["measured"], st))
    assert not bad, f"{default} vs {other}: {bad}"


def _pinned_json(tmp: Path, coretype: str | None) -> bytes:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    for var in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE", "CTRLCHECK_NATIVE_BLAS"):
        env.pop(var, None)
    if coretype:
        env["OPENBLAS_CORETYPE"] = coretype
    env["CTRLCHECK_CACHE_DIR"] = str(tmp / f"cache-{coretype}")  # no SDP memo shared
    out = tmp / f"pinned-{coretype or 'default'}.json"
    res = subprocess.run([sys.executable, "-c", "from ctrlcheck.cli.app import main; main()",
                          "verify", str(SPECS / "acrobot.yaml"), "--only", "lyapunov.*",
                          "--no-timing", "-q", "--json", str(out)], env=env,
                         capture_output=True, text=True, timeout=1800, check=False)
    assert res.returncode in (0, 1, 3), res.stderr[-3000:]
    doc = json.loads(out.read_text())
    doc.pop("command", None)  # names the output file
    return json.dumps(doc, sort_keys=True).encode()


@pytest.mark.slow
def test_the_command_writes_the_same_bytes_under_every_kernel(tmp_path):
    """The CLI pins one OpenBLAS kernel: the acrobot's SDPs (whose ``decay_sdp`` took the SCS
    fallback under Haswell only, before the pin) give byte-identical JSON whatever kernel the
    environment asks for."""
    if _core("Sandybridge") != "Sandybridge":
        pytest.skip("numpy's BLAS is not a DYNAMIC_ARCH OpenBLAS")
    runs = {c: _pinned_json(tmp_path, c) for c in (None, "Haswell", "Sandybridge")}
    assert runs[None] == runs["Haswell"] == runs["Sandybridge"]
