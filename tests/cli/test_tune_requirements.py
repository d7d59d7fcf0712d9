"""``ctrlcheck tune`` of state feedback from requirements, ``--write`` provenance, ``--dry-run``,
and ``verify``'s ``design.<controller>.gain_current``.

Oracles: the LQR gain of a double integrator p'' = u/m with Q = diag(q, 0), R = r in
closed form, K = [√(q/r), √(2 m √(q/r))] (Anderson & Moore, Optimal Control, 1990,
sec. 2.4), and the bandwidth formula of the standard second-order system written
out here.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app
from ctrlcheck.spec import load_spec

ROOT = Path(__file__).parents[2]
SPEC = ROOT / "tests" / "data" / "specs" / "good" / "double-integrator-design.yaml"
M = 2.0


def _run(*args: object):
    return CliRunner().invoke(app, [str(x) for x in args])


def _json(result, codes=(0,)):
    assert result.exit_code in codes, (result.stdout, result.stderr, result.exception)
    return json.loads(result.stdout)


def _lqr_double_integrator(q: float, r: float) -> tuple[float, float]:
    k1 = math.sqrt(q / r)
    return k1, math.sqrt(2 * M * k1)


def test_bryson_gain_closed_form() -> None:
    data = _json(_run("tune", SPEC, "--controller", "bryson", "--json"))
    K = np.array(data["controller"]["K"])
    assert data["controller"]["states"] == ["p", "r", "p_dot", "r_dot"]
    # Bryson: q_p = 1/0.5², r_1 = 1/4²; q_r = 1/0.25², r_2 = 1/2²
    kp = _lqr_double_integrator(1 / 0.5**2, 1 / 4**2)
    kr = _lqr_double_integrator(1 / 0.25**2, 1 / 2**2)
    want = np.array([[kp[0], 0, kp[1], 0], [0, kr[0], 0, kr[1]]])
    np.testing.assert_allclose(K, want, rtol=1e-9, atol=1e-12)


def test_place_from_damping_and_bandwidth() -> None:
    data = _json(_run("tune", SPEC, "--controller", "placed", "--json"))
    z = np.array([complex(a, b) for a, b in data["closed_loop_eigenvalues"]])
    zeta, wb = 0.7, 3.0
    wn = wb / math.sqrt(1 - 2 * zeta**2 + math.sqrt(4 * zeta**4 - 4 * zeta**2 + 2))
    np.testing.assert_allclose(-z.real / np.abs(z), zeta, rtol=1e-9)
    assert np.abs(z).min() == np.float64(np.abs(z).min())
    np.testing.assert_allclose(np.abs(z).min(), wn, rtol=1e-9)


def test_write_records_provenance_and_verify_passes(tmp_path: Path) -> None:
    spec = tmp_path / SPEC.name
    shutil.copy(SPEC, spec)
    before = spec.read_text()
    dry = _run("tune", spec, "--controller", "placed", "--method", "place", "--damping", "0.5",
               "--bandwidth", "2", "--dry-run")
    assert dry.exit_code == 0, dry.stderr
    assert spec.read_text() == before  # --dry-run writes nothing
    name = str(spec).lstrip("/")
    assert f"--- a/{name}" in dry.stdout and f"+++ b/{name}" in dry.stdout
    assert "+    design: {method: place, place: {damping: 0.5, bandwidth: 2.0}" in dry.stdout
    r = _run("tune", spec, "--controller", "placed", "--method", "place", "--damping", "0.5",
             "--bandwidth", "2", "--write")
    assert r.exit_code == 0, r.stderr
    r = _run("tune", spec, "--controller", "bryson", "--write")
    assert r.exit_code == 0, r.stderr
    c = load_spec(spec).model.controllers
    assert c["placed"].design.place.damping == 0.5
    assert c["placed"].design.place.bandwidth == 2.0
    assert c["placed"].design.ctrlcheck is not None
    assert c["bryson"].design.bryson is not None  # the spec's own design kept
    assert c["bryson"].K is not None
    data = _json(_run("verify", spec, "--only", "design.*", "--json", "-"))
    ids = {x["check_id"]: x["verdict"] for x in data["results"]} if "results" in data else {
        x["check_id"]: x["verdict"] for s in data["specs"] for x in s["results"]}
    assert ids == {"design.bryson.gain_current": "pass", "design.placed.gain_current": "pass"}


@pytest.mark.slow
def test_stale_gain_fails_with_the_difference(tmp_path: Path) -> None:
    spec = tmp_path / SPEC.name
    shutil.copy(SPEC, spec)
    assert _run("tune", spec, "--controller", "bryson", "--write").exit_code == 0
    text = spec.read_text()
    kp = _lqr_double_integrator(4.0, 1 / 16)
    # K written with 6 significant digits: 8 and 5.65685; make K[0][0] stale
    assert "[8.0, 0.0, 5.65685, 0.0]" in text
    spec.write_text(text.replace("[8.0, 0.0, 5.65685, 0.0]", "[9.0, 0.0, 5.65685, 0.0]"))
    r = _run("verify", spec, "--only", "design.*", "--json", "-")
    assert r.exit_code == 1, (r.stdout, r.stderr)
    data = json.loads(r.stdout)
    res = data["results"] if "results" in data else [x for s in data["specs"]
                                                     for x in s["results"]]
    (hit,) = [x for x in res if x["check_id"] == "design.bryson.gain_current"]
    assert hit["verdict"] == "fail"
    np.testing.assert_allclose(hit["measured"], (9.0 - kp[0]) / kp[0], rtol=1e-9)
    assert hit["margin"] < 0
