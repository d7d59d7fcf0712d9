"""Wall time of ``ctrlcheck verify specs/`` as CI runs it: cold cache, warm cache, --jobs.

Rows (each a fresh ``ctrlcheck`` process on the bundled specs, output discarded):

* ``--help``: CPU time of ``ctrlcheck --help`` (target ≤ 0.3 s).
* cold cache, ``--jobs 2``: an empty ``CTRLCHECK_CACHE_DIR`` (every model derived and every
  simulator compiled); target ≤ 2 min on a 2-core machine.
* warm cache, ``--jobs 2``: the same cache again; target ≤ 40 s.
* warm cache, ``--jobs 1``: the baseline the parallel run is compared with, measured in
  the same run (ratio column).

The CPU column counts the ``ctrlcheck`` process (and, with ``--jobs 1``, everything); with
``--jobs 2`` the work happens in forkserver workers, which are not its children.

Times depend on the machine and its load (nothing here asserts a time). Set
``BENCH_VERIFY_SPECS`` to a folder or file to time something smaller.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _ctrlcheck(args: list[str], cache: Path) -> tuple[float, float, int]:
    """(wall s, CPU s of the child processes, exit code) of one ``ctrlcheck`` process."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    env["CTRLCHECK_CACHE_DIR"] = str(cache)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", "from ctrlcheck.cli.app import main; main()",
                           *args], env=env, cwd=ROOT, capture_output=True, text=True,
                          check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, proc.returncode


def main() -> list[dict[str, object]]:
    """Run the rows and print a table."""
    specs = os.environ.get("BENCH_VERIFY_SPECS", "specs")
    rows: list[dict[str, object]] = []
    with tempfile.TemporaryDirectory(prefix="ctrlcheck-bench-") as tmp:
        cache = Path(tmp) / "cache"
        wall, cpu, code = _ctrlcheck(["--help"], cache)
        rows.append({"case": "ctrlcheck --help", "wall_s": wall, "cpu_s": cpu, "exit": code,
                     "target_s": 0.3})
        for label, jobs, target in (("cold cache, --jobs 2", 2, 120.0),
                                    ("warm cache, --jobs 2", 2, 40.0),
                                    ("warm cache, --jobs 1", 1, None)):
            wall, cpu, code = _ctrlcheck(["verify", specs, "-q", "--jobs", str(jobs)], cache)
            rows.append({"case": f"verify {specs} ({label})", "wall_s": wall, "cpu_s": cpu,
                         "exit": code, "target_s": target})
    base = rows[-1]["wall_s"]
    print(f"{'case':<44} {'wall s':>8} {'CPU s':>8} {'target s':>9} {'vs -j1':>7} exit")
    for r in rows:
        ratio = f"{r['wall_s'] / base:.2f}" if "verify" in str(r["case"]) else ""  # type: ignore[operator]
        target = "" if r["target_s"] is None else f"{r['target_s']:.1f}"
        print(f"{r['case']:<44} {r['wall_s']:>8.2f} {r['cpu_s']:>8.2f} {target:>9} "
              f"{ratio:>7} {r['exit']}", flush=True)
    return rows


if __name__ == "__main__":
    main()
