"""No verdict depends on time (issue 26, item 1): `ctrlcheck.verify.wallclock` and a scan of src/.

Oracles: the source itself (an AST scan: which functions of the verify and simulate
stages read a clock, against an allow-list that says why each reading is only a
timing report or the wall-clock limit), and a fake clock (a limit passes when the
clock says so, and only then).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from ctrlcheck.errors import PkgError, WallClockLimit
from ctrlcheck.verify import wallclock
from ctrlcheck.verify.wallclock import WallClock

SRC = Path(__file__).resolve().parents[3] / "src" / "ctrlcheck"
#: the functions of time that read a clock
CLOCKS = {"monotonic", "monotonic_ns", "perf_counter", "perf_counter_ns", "process_time",
          "process_time_ns", "thread_time", "thread_time_ns", "time", "time_ns"}

_REPORT = "elapsed seconds for a timing field only (moved to `timing` / dropped by --no-timing)"
#: (module under src/ctrlcheck, function) -> why its clock readings cannot change a verdict
ALLOWED = {
    ("verify/wallclock.py", "WallClock.__init__"): "start of the user's wall-clock limit",
    ("verify/wallclock.py", "WallClock.check"): "the wall-clock limit: raises WallClockLimit "
                                                 "(no verdict), never returns a result",
    ("verify/roa.py", "certify"): _REPORT + ": RoaCertificate.time_s",
    ("verify/roa.py", "_refuted_at_x_star"): _REPORT + ": RoaCertificate.time_s",
    ("verify/roa_search.py", "search"): _REPORT + ": SearchResult.time_s, levels_tried[].s",
    ("verify/roa_search.py", "prove"): _REPORT + ": ProofResult.time_s",
    ("verify/_lmi.py", "_solve"): _REPORT + ": solve_time",
    ("verify/_lmi.py", "decay_exact"): _REPORT + ": solve_time",
    ("verify/_lmi.py", "discrete_exact"): _REPORT + ": solve_time",
    ("verify/_lmi.py", "decay_sdp"): _REPORT + ": construction_time",
    ("verify/_lmi.py", "saturated_ellipsoid"): _REPORT + ": construction_time",
    ("verify/sdp_cache.py", "memoize_solution.wrapper"): _REPORT + ": solve_time of a hit",
    ("verify/lyapunov/certificates.py", "certify_decay"): _REPORT + ": total_time",
    ("verify/lyapunov/certificates.py", "certify_robust"): _REPORT + ": total_time",
    ("verify/lyapunov/family.py", "_robust"): _REPORT + ": linearization_time",
    ("simulate/batch.py", "_run_all"): _REPORT + ": the batch's simulate_s",
    ("simulate/codes.py", "run_kernel"): _REPORT + ": a trajectory's simulate_s",
    ("simulate/linear.py", "simulate_linear"): _REPORT + ": a trajectory's simulate_s",
    ("simulate/ellipsoid_checks.py", "simulate_ellipsoid"): _REPORT + ": elapsed",
    ("simulate/ellipsoid_checks.py", "_run_details"): _REPORT + ": elapsed",
    ("simulate/boundary_search.py", "BoundaryBatch.one_by_one"): _REPORT + ": simulate_s",
    ("simulate/ellipsoid_checks.py", "simulate_pid_ellipsoid"): _REPORT + ": elapsed",
}


def _clock_reads(path: Path) -> list[tuple[str, int]]:
    """Return (qualified function name, line) of every clock reading in a module.

    A reading is ``time.<clock>(...)``, ``from time import <clock>`` or
    ``datetime.now()`` / ``datetime.today()`` / ``date.today()``.
    """
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out: list[tuple[str, int]] = []

    def visit(node: ast.AST, scope: list[str]) -> None:
        for c in ast.iter_child_nodes(node):
            if isinstance(c, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
                visit(c, [*scope, c.name])
                continue
            name = ".".join(scope) or "<module>"
            if isinstance(c, ast.ImportFrom) and c.module == "time" and \
                    any(a.name in CLOCKS or a.name == "*" for a in c.names):
                out.append((name + " (from time import)", c.lineno))
            if isinstance(c, ast.Call) and isinstance(c.func, ast.Attribute) and \
                    isinstance(c.func.value, ast.Name):
                base, attr = c.func.value.id, c.func.attr
                if (base == "time" and attr in CLOCKS) or \
                        (base in ("datetime", "date") and attr in ("now", "today", "utcnow")):
                    out.append((name, c.lineno))
            visit(c, scope)

    visit(tree, [])
    return out


@pytest.mark.parametrize("stage", ["verify", "simulate"])
def test_no_clock_reading_outside_the_allow_list(stage: str) -> None:
    """A verdict path of the verify and simulate stages never reads a clock.

    Every reading is in a function of `ALLOWED`, whose reason says it only feeds a
    timing field or the wall-clock limit (which raises). A new reading must be added
    there with its reason, or (if it would steer a computation) replaced by a work
    budget.
    """
    found = []
    for p in sorted((SRC / stage).rglob("*.py")):
        rel = p.relative_to(SRC).as_posix()
        for fn, line in _clock_reads(p):
            if (rel, fn) not in ALLOWED:
                found.append(f"src/ctrlcheck/{rel}:{line} in {fn}")
    assert not found, "clock readings that may steer a verdict:\n" + "\n".join(found)


def test_the_scan_finds_what_it_looks_for(tmp_path: Path) -> None:
    # the scanner itself: each form of clock reading is found, a timing-free module is clean
    p = tmp_path / "m.py"
    p.write_text("import time\nfrom time import perf_counter\nfrom datetime import datetime\n"
                 "def f():\n    return time.monotonic()\n"
                 "class C:\n    def g(self):\n        return datetime.now()\n"
                 "def h(x):\n    return time.strftime(x)\n")
    assert _clock_reads(p) == [("<module> (from time import)", 2), ("f", 5), ("C.g", 8)]


class _FakeTime:
    """A stand-in for the `time` module whose clock is set by hand."""

    def __init__(self) -> None:
        self.now = 100.0

    def monotonic(self) -> float:
        return self.now


def test_wall_clock_limit_raises_once_passed(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = _FakeTime()
    monkeypatch.setattr(wallclock, "time", fake)
    clock = WallClock(60.0, what="--time-budget 60 s")
    fake.now += 59.9
    clock.check("10 boxes")  # within the limit: nothing happens
    fake.now += 0.2
    with pytest.raises(WallClockLimit) as info:
        clock.check("12 boxes")
    msg = str(info.value)
    assert msg.startswith("wall-clock limit --time-budget 60 s reached after 12 boxes: "
                          "no verdict")
    assert "max_boxes" in msg  # names the budget that decides the result
    assert isinstance(info.value, PkgError) and info.value.exit_code == 3
    fake.now += 1e9
    WallClock.none().check()  # no limit: never raises


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_wall_clock_limit_must_be_positive(bad: float) -> None:
    with pytest.raises(ValueError, match="finite number > 0"):
        WallClock(bad, what="x")


def test_bounds_time_limit_stops_with_the_error_never_a_looser_bound(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """`branch_and_bound` of `ctrlcheck bounds`: max cos(x) on [−1, 1] is 1 (closed form)."""
    import numpy as np

    from ctrlcheck.verify.bounds.search import branch_and_bound

    def evaluate(c: np.ndarray, r: np.ndarray, t: np.ndarray):
        # an upper bound of cos on [c − r, c + r] (|cos'| <= 1), and its value at c
        return np.cos(c[:, 0]) + r[:, 0], np.cos(c[:, 0]), c.copy()

    args = (evaluate, np.zeros((1, 1)), np.ones((1, 1)), np.zeros(1, int), np.ones(1))
    free = branch_and_bound(*args, gap=1e-6, max_nodes=400, time_limit=None, report=None)
    assert free.lower == 1.0 and 1.0 <= free.upper <= 1.001 and free.nodes > 2
    limited = branch_and_bound(*args, gap=1e-6, max_nodes=400, time_limit=1e6, report=None)
    assert (limited.lower, limited.upper, limited.nodes) == (free.lower, free.upper, free.nodes)
    fake = _FakeTime()
    monkeypatch.setattr(wallclock, "time", fake)

    def slow(c: np.ndarray, r: np.ndarray, t: np.ndarray):
        fake.now += 3600.0  # an hour per batch
        return evaluate(c, r, t)

    with pytest.raises(WallClockLimit, match="time_limit = 60 s of a model constant"):
        branch_and_bound(slow, *args[1:], gap=1e-6, max_nodes=400, time_limit=60,
                         report=None)
