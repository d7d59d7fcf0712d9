"""The removed id ``lyapunov.<c>.pid_bound`` is accepted as an alias of ``pid.<c>.bound_matrix``."""

from __future__ import annotations

from pathlib import Path

import pytest

from ctrlcheck.verify.aliases import expand
from ctrlcheck.verify.semantics import id_matches

SPECS = Path(__file__).resolve().parents[3] / "specs"


def test_expand_maps_the_old_id_and_leaves_others_alone():
    assert expand("lyapunov.pid.pid_bound") == ("lyapunov.pid.pid_bound", "pid.pid.bound_matrix")
    assert expand("lyapunov.*.pid_bound") == ("lyapunov.*.pid_bound", "pid.*.bound_matrix")
    assert expand("lyapunov.pid.decay") == ("lyapunov.pid.decay",)
    assert expand("lyapunov.pid.pid_bound.x") == ("lyapunov.pid.pid_bound.x",)


def test_matching_follows_the_alias():
    assert id_matches("pid.pid.bound_matrix", "lyapunov.pid.pid_bound")
    assert id_matches("pid.arm.bound_matrix", "lyapunov.*.pid_bound")
    assert not id_matches("pid.pid.kv_condition", "lyapunov.pid.pid_bound")
    assert not id_matches("lyapunov.pid.decay", "lyapunov.pid.pid_bound")


@pytest.mark.slow
def test_an_old_spec_with_the_removed_id_still_runs(tmp_path):
    """Strict mode: the old key matches the surviving check (its expectation applies to it)."""
    from ctrlcheck.pipeline import RunOptions, run
    from ctrlcheck.verify.outcome import Status

    text = (SPECS / "pendulum-1dof.yaml").read_text()
    p = tmp_path / "p.yaml"
    p.write_text(text + "\nverify:\n  lyapunov.pid.pid_bound: {expect: fail, note: old id}\n")
    rec = run(p, RunOptions(only=("lyapunov.pid.pid_bound",)))
    assert [o.result.check_id for o in rec.outcomes] == ["pid.pid.bound_matrix"]
    (o,) = rec.outcomes
    # the (3.27) matrix of this pendulum is positive definite: expect fail -> XPASS
    assert o.expect == "fail" and o.note == "old id"
    assert o.result.verdict.value == "pass" and o.status is Status.XPASS
