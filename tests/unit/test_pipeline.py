"""`ctrlcheck.pipeline.run`: numerical warnings land on the check they occur in."""

from __future__ import annotations

import dataclasses
import textwrap
import warnings

import pytest

from ctrlcheck.pipeline import RunOptions, discover, run
from ctrlcheck.verify import registry
from ctrlcheck.verify.result import CheckResult

SPEC = """
name: warn
plant:
  kind: linear
  states: [x, v]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  k: {kind: state_feedback, K: [[1, 2]]}
"""


def _result(cid: str, measured: float) -> CheckResult:
    return CheckResult.from_bound(cid, measured=measured, bound=0.0, sense="<=",
                                  equation="test")


def _family(monkeypatch: pytest.MonkeyPatch, fn: registry.Family) -> None:
    discover()
    fam = registry._FAMILIES["closed_loop"]
    monkeypatch.setitem(registry._FAMILIES, "closed_loop", dataclasses.replace(fam, fn=fn))


def _warned(tmp_path, only: str = "closed_loop.*") -> dict[str, str | None]:
    path = tmp_path / "warn.yaml"
    path.write_text(textwrap.dedent(SPEC))
    rec = run(path, RunOptions(only=(only,)))
    return {o.result.check_id: o.result.details.get("warnings") for o in rec.outcomes}


def test_a_yielding_family_gets_each_warning_on_its_own_check(tmp_path, monkeypatch):
    def fn(ctx):
        yield _result("closed_loop.k.first", -1.0)
        warnings.warn("overflow in the second check", RuntimeWarning, stacklevel=1)
        yield _result("closed_loop.k.second", -1.0)
        yield _result("closed_loop.k.third", -1.0)

    _family(monkeypatch, fn)
    got = _warned(tmp_path)
    assert got["closed_loop.k.first"] is None
    assert "RuntimeWarning: overflow in the second check" in got["closed_loop.k.second"]
    assert got["closed_loop.k.third"] is None


def test_a_list_family_gets_each_warning_on_the_check_computed_when_it_was_raised(
        tmp_path, monkeypatch):
    def fn(ctx):
        out = [_result("closed_loop.k.first", -1.0)]
        warnings.warn("ill-conditioned in the second check", RuntimeWarning, stacklevel=1)
        out.append(_result("closed_loop.k.second", -1.0))
        out.append(_result("closed_loop.k.third", -1.0))
        warnings.warn("raised after the last check", RuntimeWarning, stacklevel=1)
        return out

    _family(monkeypatch, fn)
    got = _warned(tmp_path)
    assert got["closed_loop.k.first"] is None
    assert got["closed_loop.k.second"].startswith(
        "RuntimeWarning: ill-conditioned in the second check (test_pipeline.py:")
    assert "after the last" not in got["closed_loop.k.second"]
    assert "RuntimeWarning: raised after the last check" in got["closed_loop.k.third"]
    assert len(got) == 3


def test_a_yielding_family_that_fails_keeps_its_results_and_reports_the_error(tmp_path,
                                                                           monkeypatch):
    from ctrlcheck.errors import SolverError

    def fn(ctx):
        yield _result("closed_loop.k.first", -1.0)
        raise SolverError("no candidate")

    _family(monkeypatch, fn)
    got = _warned(tmp_path)
    assert list(got) == ["closed_loop.k.first", "closed_loop.error"]
