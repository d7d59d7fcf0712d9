"""``ctrlcheck check-spec``: exit codes and ``file:line:col: field.path: message`` on stderr.

Every ``tests/data/specs/bad/*.yaml`` carries an ``# expect:`` comment naming the
field path its error must report; each must exit 2 with stderr holding the
file name, a line number and that field path, and nothing on stdout that
claims the spec is valid.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app

ROOT = Path(__file__).parents[2]
BAD = sorted((ROOT / "tests" / "data" / "specs" / "bad").glob("*.yaml"))
EXPECT = re.compile(r"^\s*#\s*expect:\s*(?P<text>.+?)\s*$", re.MULTILINE)


def _expectation(path: Path) -> dict[str, str | int | None]:
    """Read ``# expect:`` as ``[LINE[:COL]:] FIELD.PATH[: message...]`` (line/col optional)."""
    m = EXPECT.search(path.read_text(encoding="utf-8"))
    assert m, f"{path.name} has no '# expect:' comment"
    text = m.group("text")
    loc = re.match(r"^(?:line\s+)?(?P<line>\d+)(?::(?P<col>\d+))?[:,]?\s+(?P<rest>.*)$", text)
    line = col = None
    if loc:
        line = int(loc.group("line"))
        col = int(loc.group("col")) if loc.group("col") else None
        text = loc.group("rest")
    field = re.split(r":\s|\s", text, maxsplit=1)[0].rstrip(":")
    return {"field": field, "line": line, "col": col, "raw": m.group("text")}


def test_bad_specs_exist():
    """The bad-spec corpus is not empty (an empty glob would make the test below vacuous)."""
    assert len(BAD) >= 5


#: bad specs whose check takes 0.3 s or more (CPU): left out of `make test-fast`
SLOW_BAD = {"yaml-deep-nesting.yaml", "singular-home.yaml"}


@pytest.mark.parametrize("path", [pytest.param(p, marks=pytest.mark.slow) if p.name in SLOW_BAD
                                  else p for p in BAD], ids=[p.name for p in BAD])
def test_bad_spec_exit_2_with_location(path: Path):
    exp = _expectation(path)
    result = CliRunner().invoke(app, ["check-spec", str(path)])
    assert result.exit_code == 2, (result.exit_code, result.stdout, result.stderr)
    err = result.stderr
    # file:line[:col]: field.path
    pattern = re.escape(path.name) + r":(?P<line>\d+)(?::(?P<col>\d+))?: (?P<field>\S+):"
    hits = [m for m in re.finditer(pattern, err)]
    assert hits, f"no 'file:line:col: field:' location in stderr:\n{err}"
    fields = [m.group("field") for m in hits]
    assert exp["field"] in fields, f"expected field {exp['field']!r}, got {fields}\n{err}"
    if exp["line"] is not None:
        lines = [int(m.group("line")) for m in hits if m.group("field") == exp["field"]]
        assert exp["line"] in lines, f"expected line {exp['line']}, got {lines}\n{err}"
    assert "Traceback" not in err
    assert "valid" not in result.stdout


def test_missing_file_is_exit_2():
    result = CliRunner().invoke(app, ["check-spec", str(ROOT / "specs" / "no-such-spec.yaml")])
    assert result.exit_code == 2
    assert "no-such-spec.yaml" in result.stderr


def test_valid_spec_with_passing_checks_exits_0():
    result = CliRunner().invoke(app, ["check-spec", str(ROOT / "specs" / "planar-2dof-arm.yaml")])
    assert result.exit_code == 0, result.stderr
    assert result.stderr == ""


def test_printed_2_128_fails_a_check_exit_1(tmp_path):
    """Pérez Méndez 2022, eq. (2.128) as printed: Ṁ − 2C not skew -> a model check fails -> exit 1.

    The bundled spec documents that failure (`verify:` with `expect: fail`), so the check is
    run on a copy without that section; the bundled spec itself reports FAIL (expected) and exits 0.
    """
    bundled = ROOT / "specs" / "planar-2dof-arm-printed.yaml"
    text = bundled.read_text()
    spec = tmp_path / "planar-2dof-arm-printed.yaml"
    spec.write_text(text.split("\nverify:", 1)[0] + "\n")
    result = CliRunner().invoke(app, ["check-spec", str(spec)])
    assert result.exit_code == 1, (result.stdout, result.stderr)
    assert "model.skew_symmetry" in result.stdout
    documented = CliRunner().invoke(app, ["check-spec", str(bundled)],
                                    env={"COLUMNS": "200"})  # the verdict column unfolded
    assert documented.exit_code == 0, (documented.stdout, documented.stderr)
    assert "FAIL (expected)" in documented.stdout


@pytest.mark.slow
def test_rnea_fixture_exits_0():
    """Every property check of the full-inertia 3-DOF fixture passes, and the smallest
    eigenvalue of M reported is that of the numeric recursive Newton-Euler oracle
    (tests/regression/test_rnea_3dof.py: M's column j is RNEA(q, 0, e_j)) at the
    configuration the check names."""
    from tests.regression.test_rnea_3dof import _links_from_yaml, rnea_M

    spec = ROOT / "tests" / "data" / "specs" / "good" / "anthropomorphic-3dof-test.yaml"
    result = CliRunner().invoke(app, ["check-spec", str(spec), "--json"])
    assert result.exit_code == 0, (result.stdout, result.stderr)
    res = {r["check_id"]: r for r in json.loads(result.stdout)["specs"][0]["results"]}
    assert {"model.M_symmetric", "model.M_positive_definite", "model.skew_symmetry",
            "model.gravity_gradient"} <= set(res)
    assert all(r["verdict"] == "pass" for r in res.values())
    pd = res["model.M_positive_definite"]
    at = pd["details"]["at"]
    assert list(at) == ["q1", "q2", "q3"]
    links, _ = _links_from_yaml(spec)
    M = rnea_M(links, np.array([at["q1"], at["q2"], at["q3"]]))
    # written at its stated precision (one step of its grid)
    assert pd["measured"] == pytest.approx(np.linalg.eigvalsh((M + M.T) / 2).min(),
                                           abs=pd["precision"]["step"])
    assert pd["precision"]["step"] <= 1e-8 * abs(pd["measured"])
