"""`ctrlcheck verify` as a CI gate: every exit path, strictness, crash isolation, streaming,
GitHub annotations, JUnit escaping and byte-identical outputs (docs/ci.md)."""

from __future__ import annotations

import dataclasses
import json
import os
import re
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from ctrlcheck.cli.app import app
from tests.conftest import DATA, ROOT, SPECS

SPEC = """
name: {name}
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
{verify}
"""


def _spec(tmp_path: Path, name: str = "pair", *, k1: float = 1.0, k2: float = 2.0,
          verify: str = "") -> Path:
    p = tmp_path / f"{name}.yaml"
    p.write_text(textwrap.dedent(SPEC.format(name=name, k1=k1, k2=k2, verify=verify)))
    return p


def _line_of(path: Path, needle: str) -> int:
    """1-based line of the first line of ``path`` containing ``needle`` (read independently)."""
    return next(i for i, t in enumerate(path.read_text().splitlines(), 1) if needle in t)


# ----- exit paths ----------------------------------------------------------------------------
def test_exit_0_when_every_check_passes(runner, tmp_path):
    # x'' = u, u = -x1 - 2 x2: s^2 + 2 s + 1, double pole at -1
    res = runner.invoke(app, ["verify", str(_spec(tmp_path))])
    assert res.exit_code == 0, res.stderr
    assert re.search(r"^ok\s+\S+pair\.yaml: \d+ passed", res.stderr, re.M)


def test_exit_1_lists_the_failure_at_the_end(runner, tmp_path):
    # u = x1 - x2: s^2 + s - 1 has the root (-1 + sqrt 5)/2 = 0.618034 > 0
    res = runner.invoke(app, ["verify", str(_spec(tmp_path, k1=-1.0, k2=1.0))])
    assert res.exit_code == 1
    tail = res.stderr.split("problem(s):", 1)[1]
    assert "FAILED closed_loop.k.stable: fails: 0.618034 > 0 (limit)" in tail


def test_exit_2_for_a_bad_spec_and_the_others_still_run(runner, tmp_path):
    good = _spec(tmp_path, "good")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nplant:\n  kind: linear\n  states: [x]\n  inputs: [u]\n"
                   "  A: [[0]]\n  B: [[1]]\n  colour: red\n")
    out = tmp_path / "out.json"
    res = runner.invoke(app, ["verify", str(bad), str(good), "--json", str(out), "-j", "1"])
    assert res.exit_code == 2
    doc = json.loads(out.read_text())
    assert [s["name"] for s in doc["specs"]] == ["good"]
    assert doc["errors"][0]["kind"] == "spec" and doc["exit_code"] == 2


def test_exit_3_when_inconclusive(runner, tmp_path):
    # K = 0: eigenvalues exactly 0, |margin| within the tolerance -> inconclusive
    res = runner.invoke(app, ["verify", str(_spec(tmp_path, k1=0.0, k2=0.0)),
                              "--only", "closed_loop.*"])
    assert res.exit_code == 3
    assert "INCONCLUSIVE closed_loop.k.stable" in res.stderr


@pytest.fixture
def broken_family(monkeypatch):
    """Make the closed_loop family raise a bug (ZeroDivisionError) for specs named 'crash'."""
    from ctrlcheck.pipeline import discover
    from ctrlcheck.verify import registry

    discover()
    fam = registry._FAMILIES["closed_loop"]

    def fn(ctx):
        if ctx.spec.name == "crash":
            return [1 / 0]
        return fam.fn(ctx)

    monkeypatch.setitem(registry._FAMILIES, "closed_loop", dataclasses.replace(fam, fn=fn))


def test_exit_4_for_an_internal_error_and_outputs_are_written(runner, tmp_path, broken_family):
    crash, good = _spec(tmp_path, "crash"), _spec(tmp_path, "good")
    out, junit = tmp_path / "out.json", tmp_path / "junit.xml"
    res = runner.invoke(app, ["verify", str(crash), str(good), "--json", str(out),
                              "--junit", str(junit), "-j", "1"])  # the patch is in-process
    assert res.exit_code == 4, res.stderr
    assert "internal error: ZeroDivisionError" in res.stderr
    assert "Traceback" not in res.stderr and "--debug" in res.stderr
    doc = json.loads(out.read_text())
    assert [s["name"] for s in doc["specs"]] == ["good"]
    assert doc["errors"][0]["kind"] == "internal" and doc["exit_code"] == 4
    root = ET.fromstring(junit.read_text())
    assert root.find(".//error").get("type") == "InternalError"
    res = runner.invoke(app, ["--debug", "verify", str(crash)])
    assert res.exit_code == 4 and "Traceback" in res.stderr and "1 / 0" in res.stderr


def test_crash_fixtures_are_bad_specs_at_their_line(runner, tmp_path):
    out = tmp_path / "out.json"
    good = _spec(tmp_path, "good")
    res = runner.invoke(app, ["verify", str(DATA / "specs" / "crash"), str(good),
                              "--json", str(out), "-j", "1"])
    assert res.exit_code == 2, res.stderr
    doc = json.loads(out.read_text())
    assert [s["name"] for s in doc["specs"]] == ["good"]
    errs = {Path(e["spec"]).stem: e["error"] for e in doc["errors"]}
    assert set(errs) == {"huge-mass", "parameter-named-sin", "singular-mass-at-home"}
    assert all(e["kind"] == "spec" for e in doc["errors"])
    sin = DATA / "specs" / "crash" / "parameter-named-sin.yaml"
    assert f"{sin}:{_line_of(sin, '  sin: 2.0')}:3: parameters.sin" in errs[sin.stem]
    assert "not positive definite at home (singular" in errs["singular-mass-at-home"]
    assert "not finite" in errs["huge-mass"]


# ----- strictness ----------------------------------------------------------------------------
def test_only_pattern_no_family_can_match_is_a_usage_error(runner, tmp_path):
    res = runner.invoke(app, ["verify", str(_spec(tmp_path)), "--only", "closedloop.*"])
    assert res.exit_code == 2
    assert "--only 'closedloop.*' matches no check" in res.stderr


def test_only_pattern_matching_no_check_of_any_spec_is_an_error(runner, tmp_path):
    res = runner.invoke(app, ["verify", str(_spec(tmp_path)), "--only", "closed_loop.kk.*"])
    assert res.exit_code == 2
    assert "--only 'closed_loop.kk.*' matches no check of any spec" in res.stderr


@pytest.mark.parametrize(("key", "why"), [
    ("closed_loop.kk.*", "there is no controller 'kk'"),
    ("closed_loop.k.stabel", "matches no check id of this spec"),
    ("simulate.k.overshoot", "does not apply to this spec (it has no `task:`)"),
    ("closedloop.k.stable", "no check family has ids starting like this"),
])
def test_verify_key_matching_no_check_is_an_error_at_its_line(runner, tmp_path, key, why):
    spec = _spec(tmp_path, verify=f'verify:\n  "{key}": {{expect: fail}}\n')
    res = runner.invoke(app, ["verify", str(spec)])
    assert res.exit_code == 2, res.stderr
    assert f"{spec}:{_line_of(spec, key)}:3: verify.{key}: " in res.stderr
    assert why in res.stderr


def test_check_spec_runs_the_semantic_validation_of_verify(runner, tmp_path):
    spec = _spec(tmp_path)
    text = spec.read_text().replace("    K: [[1.0, 2.0]]", "    K: [[1.0, 2.0]]\n"
                                    "    states: [x1, x3]")
    spec.write_text(text)
    for cmd in ("check-spec", "verify"):
        res = runner.invoke(app, [cmd, str(spec)])
        assert res.exit_code == 2, (cmd, res.stderr)
        assert f"{spec}:{_line_of(spec, 'K: [[')}:" in res.stderr
        assert "'x3'" in res.stderr
    bad_key = _spec(tmp_path, "keyed", verify='verify:\n  "lyapunov.kk.decay": {min: 1}\n')
    res = runner.invoke(app, ["check-spec", str(bad_key)])
    assert res.exit_code == 2 and "there is no controller 'kk'" in res.stderr


# ----- output --------------------------------------------------------------------------------
def test_github_annotations_point_at_the_spec_line(runner, tmp_path):
    spec = _spec(tmp_path, k1=-1.0, k2=1.0)
    res = runner.invoke(app, ["verify", str(spec), "--format", "github"])
    assert res.exit_code == 1
    line = _line_of(spec, "  k:")
    ann = [t for t in res.stdout.splitlines() if t.startswith("::error ")]
    assert any(t.startswith(f"::error file={spec},line={line},title=FAILED "
                            "closed_loop.k.stable::fails: 0.618034 > 0 (limit)") for t in ann), ann
    th = _spec(tmp_path, "th", verify='verify:\n  "closed_loop.k.stable": {max: -2}\n')
    res = runner.invoke(app, ["verify", str(th), "--format", "github"])
    assert f"file={th},line={_line_of(th, 'closed_loop.k.stable')}," in res.stdout


def test_quiet_verbose_and_expected_inconclusive_counts(runner, tmp_path):
    spec = _spec(tmp_path, k1=0.0, k2=0.0,
                 verify='verify:\n  "closed_loop.k.*": {expect: inconclusive}\n')
    res = runner.invoke(app, ["verify", str(spec), "-q", "--only", "closed_loop.*"])
    assert res.exit_code == 0, res.stderr
    assert res.stderr.count("\n") == 1  # the summary line only
    assert "1 inconclusive as documented" in res.stderr and "0 inconclusive," in res.stderr
    res = runner.invoke(app, ["verify", str(spec), "-v", "--only", "closed_loop.*"])
    assert "closed_loop.k.stable" in res.stdout  # the full table


def test_exitfirst_stops_after_the_first_failing_spec(runner, tmp_path):
    bad, good = _spec(tmp_path, "bad", k1=-1.0, k2=1.0), _spec(tmp_path, "good")
    out = tmp_path / "out.json"
    res = runner.invoke(app, ["verify", str(bad), str(good), "-x", "--json", str(out),
                              "-j", "1"])
    assert res.exit_code == 1
    assert "1 spec(s) not run (--exitfirst)" in res.stderr
    assert [s["name"] for s in json.loads(out.read_text())["specs"]] == ["bad"]


def test_control_characters_are_escaped(runner, tmp_path, monkeypatch):
    monkeypatch.setenv("NO_COLOR", "1")
    spec = _spec(tmp_path, verify='verify:\n  "closed_loop.\\e[31mk.*": {expect: fail}\n')
    junit = tmp_path / "junit.xml"
    res = runner.invoke(app, ["verify", str(spec), "--junit", str(junit)])
    assert res.exit_code == 2
    assert "\x1b" not in res.stderr and "\\x1b[31m" in res.stderr
    text = junit.read_text()
    assert "\x1b" not in text and "\\x1b[31m" in text
    ET.fromstring(text)  # well-formed XML 1.0


# ----- determinism ---------------------------------------------------------------------------
def _strip_timing(x):
    if isinstance(x, dict):
        return {k: _strip_timing(v) for k, v in x.items() if k != "timing"}
    if isinstance(x, list):
        return [_strip_timing(v) for v in x]
    return x


@pytest.mark.slow
def test_two_runs_give_byte_identical_outputs(runner, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    specs = [str(_spec(tmp_path)), str(SPECS / "pendubot.yaml")]
    outs = []
    for i in range(2):
        res = runner.invoke(app, ["verify", *specs, "--json", "out/r.json", "--junit",
                                  "out/j.xml", "--report", "out/rep", "-j", "1"])
        assert res.exit_code == 0, res.stderr
        outs.append({p.relative_to("out").as_posix(): p.read_bytes()
                     for p in sorted(Path("out").rglob("*")) if p.is_file()})
        Path("out").rename(f"out{i}")
    a, b = outs
    assert set(a) == set(b) and any(k.endswith(".md") for k in a)
    assert any(b"<svg" in v for v in a.values())
    for name in a:
        if name.endswith(".json"):
            ja, jb = (_strip_timing(json.loads(x)) for x in (a[name], b[name]))
            assert json.dumps(ja) == json.dumps(jb)
        elif name.endswith(".html"):  # one documented field: "Generated ... on <date>"
            strip = re.compile(rb"<p>Generated by ctrlcheck .*?</p>")
            assert strip.sub(b"", a[name]) == strip.sub(b"", b[name]), name
        else:
            assert a[name] == b[name], name


# ----- parallel runs (real worker processes) -------------------------------------------------
def _ctrlcheck(*args: str, env: dict[str, str] | None = None, cwd: Path | None = None
               ) -> subprocess.CompletedProcess[str]:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + e.get("PYTHONPATH", "")
    e.update(env or {})
    return subprocess.run([sys.executable, "-c", "from ctrlcheck.cli.app import main; main()",
                           *args], capture_output=True, text=True, env=e, cwd=cwd,
                          timeout=600, check=False)


@pytest.mark.slow
def test_jobs_2_prints_specs_in_input_order(tmp_path):
    # the first spec is the slowest (a nonlinear 2-link arm), the others small linear specs
    files = [str(SPECS / "pendubot.yaml")] + [str(_spec(tmp_path, f"s{i}")) for i in range(4)]
    res = _ctrlcheck("verify", *files, "--jobs", "2", "--json", str(tmp_path / "o.json"))
    assert res.returncode == 0, res.stderr
    lines = [t.split()[1].rstrip(":") for t in res.stderr.splitlines()
             if t.startswith("ok ")]
    assert lines == files
    doc = json.loads((tmp_path / "o.json").read_text())
    assert [s["spec"] for s in doc["specs"]] == files
