"""docs/checks.md documents every check id the code can emit.

The ids come from two places, neither of which is the documentation itself: the family
registry (every family's prefix) and the check ids the bundled specs actually produced in
the committed `reports/verify.json` (written by `make demo`), plus fixture runs below.
"""

from __future__ import annotations

import json
import re
import textwrap

import pytest

from ctrlcheck.pipeline import discover, run
from ctrlcheck.verify.registry import families
from tests.conftest import ROOT

DOC = ROOT / "docs" / "checks.md"


def _patterns() -> list[re.Pattern[str]]:
    ids = re.findall(r"^\| `([^`]+)` \|", DOC.read_text(), flags=re.M)
    assert len(ids) > 30
    out = []
    for i in ids:
        rx = re.escape(i)
        rx = re.sub(r"<[A-Za-z]+>", r"[^.]+", rx.replace(r"\<", "<").replace(r"\>", ">"))
        out.append(re.compile(rx + r"\Z"))
    return out


def _undocumented(ids) -> list[str]:
    pats = _patterns()
    return sorted(i for i in set(ids) if not any(p.match(i) for p in pats))


def test_every_family_is_documented():
    discover()
    text = DOC.read_text()
    for fam in families():
        for prefix in fam.prefixes:
            assert f"`{prefix}" in text, fam.name


def test_every_check_id_of_the_bundled_specs_is_documented():
    doc = json.loads((ROOT / "reports" / "verify.json").read_text())
    ids = [r["check_id"] for s in doc["specs"] for r in s["results"]]
    assert len(set(ids)) > 50
    assert _undocumented(ids) == []


def test_fixture_ids_are_documented(tmp_path):
    spec = tmp_path / "loops.yaml"
    spec.write_text(textwrap.dedent("""
        name: loops
        plant:
          kind: linear
          states: [x, v]
          inputs: [u]
          outputs: [x]
          A: [[0, 1], [0, 0]]
          B: [[0], [1]]
          C: [[1, 0]]
          D: [[0]]
        controllers:
          good: {kind: state_feedback, K: [[1, 2]], sample_time: 0.01}
          bad: {kind: state_feedback, K: [[-1, 1]]}
        """))
    rec = run(spec)
    ids = [o.result.check_id for o in rec.outcomes]
    assert "closed_loop.bad.stable" in ids
    assert _undocumented(ids) == []


@pytest.mark.parametrize("check_id", ["simulate.pid.settling_time.q1", "audit.A.x.x_dot",
                                      "lyapunov.error", "pid.hpid.hyperbolic_alpha"])
def test_placeholders_match_one_component(check_id):
    assert _undocumented([check_id]) == []
    assert _undocumented([check_id + ".extra"]) == [check_id + ".extra"]
