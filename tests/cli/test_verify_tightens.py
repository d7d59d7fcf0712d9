"""Mathematics only tightens: a spec threshold may make a mathematical check stricter, not looser.

Oracle: the closed-loop poles of x'' = u under u = -k1 x - k2 x' are the roots of
s² + k2 s + k1 (closed form), and the classification of the issue (stability,
certificates, regions of attraction, PID conditions, model properties: mathematical;
settling, L2, peak, overshoot, success rate: performance).
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from ctrlcheck.cli.app import app
from ctrlcheck.pipeline import discover
from ctrlcheck.spec.load import load_spec_text
from ctrlcheck.verify.registry import CheckKind, check_kind, families
from ctrlcheck.verify.result import CheckResult
from ctrlcheck.verify.semantics import loosened_thresholds

SPEC = """
name: integrator-pair
plant:
  kind: linear
  states: [x1, x2]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  k:
    kind: state_feedback
    K: [[{k1}, {k2}]]
verify:
{verify}
"""


def _write(tmp_path: Path, k1: float, k2: float, verify: str) -> Path:
    p = tmp_path / "integrator-pair.yaml"
    p.write_text(textwrap.dedent(SPEC).format(k1=k1, k2=k2, verify=verify))
    return p


def test_relaxing_stability_is_a_bad_spec_with_the_expect_fail_hint(runner, tmp_path):
    # s² + s − 1: a root at (−1 + √5)/2 = +0.618; max: 100 would let it pass
    p = _write(tmp_path, -1.0, 1.0, '  "closed_loop.k.stable": {max: 100}')
    line = p.read_text().splitlines().index('  "closed_loop.k.stable": {max: 100}') + 1
    for cmd in (["verify", str(p)], ["check-spec", str(p)]):
        res = runner.invoke(app, cmd)
        assert res.exit_code == 2, res.stdout + res.stderr
        assert f"{p}:{line}:3: verify.closed_loop.k.stable: relaxes the mathematical" in res.stderr
        assert "expect: fail" in res.stderr and "note" in res.stderr


def test_relaxing_a_certificate_by_glob_is_refused_after_the_checks_ran(runner, tmp_path):
    # lyapunov.k.decay holds when the certified rate >= 0; min: -100 would accept anything
    p = _write(tmp_path, -1.0, 1.0, '  "lyapunov.k.*": {min: -100}')
    res = runner.invoke(app, ["verify", str(p)])
    assert res.exit_code == 2, res.stdout + res.stderr
    assert "verify.lyapunov.k.*: relaxes the mathematical condition lyapunov.k." in res.stderr


def test_tightening_is_accepted(runner, tmp_path):
    # s² + 2s + 1: double pole at −1, so max Re λ = −1 <= −0.5 passes and <= −2 fails
    ok = _write(tmp_path, 1.0, 2.0, '  "closed_loop.k.stable": {max: -0.5}')
    assert runner.invoke(app, ["verify", str(ok)]).exit_code == 0
    strict = _write(tmp_path, 1.0, 2.0, '  "closed_loop.k.stable": {max: -2}')
    assert runner.invoke(app, ["verify", str(strict)]).exit_code == 1
    doc = _write(tmp_path, -1.0, 1.0, '  "*.k.*": {expect: fail, note: "unstable K"}')
    assert runner.invoke(app, ["verify", str(doc)]).exit_code == 0


def test_a_performance_threshold_can_be_loosened():
    spec = load_spec_text(textwrap.dedent(SPEC).format(
        k1=1, k2=2, verify='  "simulate.k.peak_effort.u": {max: 100}\n'
                           '  "simulate.k.settling_time.*": {max: 50}'))
    discover()
    rs = [CheckResult.from_bound("simulate.k.peak_effort.u", measured=3.0, bound=1.0,
                                 sense="<=", equation="-"),
          CheckResult.from_bound("simulate.k.settling_time.x1", measured=3.0, bound=5.0,
                                 sense="<=", equation="-")]
    assert loosened_thresholds(spec, rs) == []
    # the same on a mathematical id of that family is refused
    spec2 = load_spec_text(textwrap.dedent(SPEC).format(
        k1=1, k2=2, verify='  "simulate.k.integration_error": {max: 1}'))
    r = CheckResult.from_bound("simulate.k.integration_error", measured=0.1, bound=1e-6,
                               sense="<=", equation="-")
    assert len(loosened_thresholds(spec2, [r])) == 1


MATHEMATICAL = {"model", "linear", "closed_loop", "design", "pid", "lyapunov",
                "lyapunov_simulated", "roa", "roa_simulated", "audit"}
PERFORMANCE = {"simulate", "montecarlo"}


@pytest.mark.parametrize("suffix", ["c.stable", "c.settling_time.q1", "x"])
def test_every_registered_family_and_check_id_is_classified(suffix):
    discover()
    fams = families()
    assert {f.name for f in fams} <= MATHEMATICAL | PERFORMANCE, "classify the new family"
    for f in fams:
        want = CheckKind.MATHEMATICAL if f.name in MATHEMATICAL else CheckKind.PERFORMANCE
        assert f.check_kind is want, f.name
        for p in f.prefixes:
            assert check_kind(p + suffix) is not None
    assert check_kind("simulate.c.integration_error") is CheckKind.MATHEMATICAL
    assert check_kind("simulate.c.completed") is CheckKind.MATHEMATICAL
    assert check_kind("simulate.c.peak_command.u") is CheckKind.PERFORMANCE
