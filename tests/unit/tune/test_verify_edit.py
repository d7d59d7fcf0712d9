"""``tune --write`` narrows stale ``verify:`` expectations: the text edit, checked by re-loading."""

from __future__ import annotations

import yaml

from ctrlcheck.cli.verify_edit import StaleEntry, matches, narrow_expectations

TEXT = """\
name: x
verify:
  # the old gains' failures
  "simulate.*.settling_time.*":
    expect: fail
    note: "does not settle"
  # another comment
  "simulate.*.steady_state_error.*": {expect: fail, note: "integral too slow"}
  "pid.b.kp_condition": {expect: inconclusive}
  "simulate.a.overshoot.q1":
    expect: fail
options: {}
"""


def test_glob_entry_is_split_per_controller_and_others_kept() -> None:
    stale = [StaleEntry("simulate.*.settling_time.*", ("simulate.b.settling_time.q1",),
                        ("simulate.a.settling_time.*", "simulate.c.settling_time.*")),
             StaleEntry("simulate.*.steady_state_error.*", ("simulate.b.steady_state_error.q1",),
                        ("simulate.a.steady_state_error.q2",)),
             StaleEntry("simulate.a.overshoot.q1", ("simulate.a.overshoot.q1",), ())]
    new = narrow_expectations(TEXT, stale)
    doc = yaml.safe_load(new)
    assert list(doc["verify"]) == ["simulate.a.settling_time.*", "simulate.c.settling_time.*",
                                   "simulate.a.steady_state_error.q2", "pid.b.kp_condition"]
    assert doc["verify"]["simulate.c.settling_time.*"] == {"expect": "fail",
                                                         "note": "does not settle"}
    assert doc["verify"]["simulate.a.steady_state_error.q2"]["note"] == "integral too slow"
    assert doc["options"] == {}
    # comments and the untouched entries are kept byte for byte
    for line in ("  # the old gains' failures\n", "  # another comment\n",
                 '  "pid.b.kp_condition": {expect: inconclusive}\n'):
        assert line in new
    # no stale entry: nothing changes
    assert narrow_expectations(TEXT, []) == TEXT


def test_replacements_cover_exactly_the_failing_checks() -> None:
    ids = [f"simulate.{c}.settling_time.q{i}" for c in "abc" for i in (1, 2)]
    repl = ("simulate.a.settling_time.*", "simulate.c.settling_time.q2")
    covered = {i for i in ids if any(matches(i, k) for k in repl)}
    assert covered == {"simulate.a.settling_time.q1", "simulate.a.settling_time.q2",
                       "simulate.c.settling_time.q2"}
    assert matches("simulate.b.settling_time.q1", "simulate.*.settling_time.*")
    assert not matches("simulate.b.overshoot.q1", "simulate.*.settling_time.*")
