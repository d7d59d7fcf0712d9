"""``ctrlcheck simulate``: JSON shape, files written, exit codes and messages.

The numbers themselves are checked against independent oracles in
tests/unit/simulate/ and tests/regression/test_perez_mendez_2022_chapter4.py; here the CLI
must report the same run (the library's `simulate`) and write valid files.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app

ROOT = Path(__file__).parents[2]
ARM3 = ROOT / "specs" / "anthropomorphic-3dof.yaml"


@pytest.fixture(scope="module", autouse=True)
def _sim_cache() -> None:
    os.environ.setdefault("CTRLCHECK_SIM_CACHE_DIR", str(
        Path(tempfile.gettempdir()) / f"ctrlcheck-sim-test-{os.getuid()}"))


@pytest.mark.slow
def test_json_csv_and_plot(tmp_path: Path) -> None:
    csv, svg = tmp_path / "out.csv", tmp_path / "out.svg"
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pid", "--duration",
                                 "2", "--csv", str(csv), "--plot", str(svg), "--json"])
    assert r.exit_code == 0, r.output
    data = json.loads(r.stdout)
    m = data["metrics"]
    assert set(m) >= {"l2_deg", "l2_rad", "settling_time", "overshoot", "steady_state_error",
                      "peak_effort", "rms_effort", "time_in_saturation"}
    assert m["l2_deg"] == pytest.approx(math.degrees(m["l2_rad"]), rel=1e-12)
    assert len(m["settling_time"]) == 3 and len(data["final_state"]) == 6
    assert data["timing"]["simulate_s"] > 0
    assert data["integration"]["sample_time"] == 0.0025 and data["status"] == "ok"
    rows = csv.read_text().splitlines()
    assert rows[0].split(",")[:4] == ["t", "q1", "q2", "q3"]
    assert len(rows) == 1 + 801  # 2 s at 2.5 ms, both ends
    last = [float(v) for v in rows[-1].split(",")]
    assert last[1:4] == pytest.approx(data["final_state"][:3], rel=1e-9)
    assert svg.read_text().lstrip().startswith("<?xml")
    root = ET.parse(svg).getroot()  # well-formed XML
    # text is kept as <text> (svg.fonttype "none", which importing ctrlcheck.report.plots sets
    # process-wide) or drawn as glyph paths, each preceded by a comment holding the text
    texts = {t.text for t in root.iter("{http://www.w3.org/2000/svg}text")}
    texts |= set(re.findall(r"<!-- (.*?) -->", svg.read_text()))
    for label in ("t [s]", "q̃ = q_d − q [deg]", "q̇ [deg/s]", "q1", "q2", "q3", "tau_q3"):
        assert label in texts, label
    assert f"anthropomorphic-3dof: pid (L2 = {m['l2_deg']:.4g}°, h = 2.5 ms, ok)" in texts
    # at rest at t = 0 with the integral still 0 (and g(0) = 0): u = Kp q̃(0)
    first = [float(v) for v in rows[1].split(",")]
    cols = rows[0].split(",")
    np.testing.assert_allclose([first[cols.index(f"tau_q{i}_cmd")] for i in (1, 2, 3)],
                               [15 * math.pi / 4, 50 * math.pi / 4, 4 * math.pi / 2], rtol=1e-9)


def _table_rows(text: str, first: str) -> list[list[str]]:
    """Cells of the rich table rows whose first cell starts with ``first``."""
    return [[c.strip() for c in ln.strip("│").split("│")] for ln in text.splitlines()
            if ln.startswith(f"│ {first}")]


@pytest.mark.slow
def test_table_output(tmp_path: Path) -> None:
    """The table's numbers against closed forms and the trajectory written alongside.

    At t = 0 the arm hangs at rest (g(0) = 0), so the PD command is Kp q̃(0) =
    [15 π/4, 50 π/4, 4 π/2] N m; the elbow's 2π N m saturates at its 4 N m limit (Tabla 4.1),
    so the peaks are [15 π/4, 50 π/4, 4]. The steady-state error is q_d − q at T, and
    L2 = √((1/T) ∫ ‖q̃‖² dt) (Pérez Méndez 2022, eq. (4.2)) by the trapezoidal rule on the CSV.
    """
    csv = tmp_path / "run.csv"
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pd", "--duration",
                                 "1", "--csv", str(csv)])
    assert r.exit_code == 0, r.output
    head, *rows = csv.read_text().splitlines()
    cols = head.split(",")
    data = np.array([[float(v) for v in row.split(",")] for row in rows])
    col = {c: data[:, i] for i, c in enumerate(cols)}
    np.testing.assert_allclose([col[f"tau_q{i}_cmd"][0] for i in (1, 2, 3)],
                               [15 * math.pi / 4, 50 * math.pi / 4, 4 * math.pi / 2], rtol=1e-9)
    inputs = _table_rows(r.stdout, "tau_q")
    assert [row[0] for row in inputs] == ["tau_q1", "tau_q2", "tau_q3"]
    peak = [float(row[1]) for row in inputs]
    np.testing.assert_allclose(peak, [15 * math.pi / 4, 50 * math.pi / 4, 4.0], rtol=5e-4)
    assert [float(row[4]) for row in inputs] == [15.0, 50.0, 4.0]  # limits, Tabla 4.1
    rms = [math.sqrt(np.mean(col[f"tau_q{i}"] ** 2)) for i in (1, 2, 3)]
    np.testing.assert_allclose([float(row[2]) for row in inputs], rms, rtol=2e-2)
    assert float(inputs[0][3]) == 0.0 and float(inputs[1][3]) == 0.0
    saturated = np.count_nonzero(np.abs(col["tau_q3_cmd"]) > 4.0) * 0.0025
    assert float(inputs[2][3]) == pytest.approx(saturated, abs=2 * 0.0025)
    coords = _table_rows(r.stdout, "q")
    assert [row[0] for row in coords] == ["q1", "q2", "q3"]
    err = [abs(col[f"q{i}_ref"][-1] - col[f"q{i}"][-1]) for i in (1, 2, 3)]
    np.testing.assert_allclose([float(row[3]) for row in coords], np.degrees(err), rtol=5e-4)
    e2 = sum((col[f"q{i}_ref"] - col[f"q{i}"]) ** 2 for i in (1, 2, 3))
    l2 = math.sqrt(np.trapezoid(e2, col["t"]) / 1.0)
    m = re.search(r"L2 \(Pérez Méndez 2022, eq\. \(4\.2\)\) = ([\d.]+) rad = ([\d.]+) deg "
                  r"over T = 1 s", r.stdout)
    assert m, r.stdout
    assert float(m.group(1)) == pytest.approx(l2, rel=1e-2)
    assert float(m.group(2)) == pytest.approx(math.degrees(float(m.group(1))), rel=1e-4)


def test_unknown_controller_is_a_usage_error() -> None:
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "lqr"])
    assert r.exit_code == 2
    assert "no controller 'lqr'; the spec has ['pd', 'pid', 'pid_tanh']" in r.stderr


def test_controller_is_required_when_the_spec_has_several() -> None:
    r = CliRunner().invoke(app, ["simulate", str(ARM3)])
    assert r.exit_code == 2
    assert "choose a controller with --controller" in r.stderr


@pytest.mark.slow
def test_bad_option_values() -> None:
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pd", "--friction",
                                 "sticky"])
    assert r.exit_code == 2
    assert "--friction must be one of full, viscous, none; found 'sticky'" in r.stderr
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pd", "--initial",
                                 "q9=1"])
    assert r.exit_code == 2
    assert "--initial: 'q9' is not one of ['q1', 'q2', 'q3']" in r.stderr


@pytest.mark.slow
def test_a_run_outside_its_tolerance_exits_3() -> None:
    # no run can be accurate to 1e-16 rad (double rounding): "inaccurate", never ok, exit 3
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pd", "--duration",
                                 "0.2", "--tol", "1e-16", "--json"])
    assert r.exit_code == 3, r.output
    data = json.loads(r.stdout)
    assert data["status"] == "inaccurate"
    assert data["integration"]["error_estimate"] > data["integration"]["tolerance"]


def test_a_simulation_error_exits_2_with_the_library_message() -> None:
    # the library raises SimulationError (a PkgError); the CLI prints it once and exits 2
    spec = str(ROOT / "specs" / "pendulum-1dof.yaml")
    r = CliRunner().invoke(app, ["simulate", spec, "--controller", "nope"])
    assert r.exit_code == 2
    assert r.stderr == (f"error: {spec}: no controller 'nope'; the spec has ['pd', 'pid', "
                        "'pid_no_gravity']\n")
    assert r.stdout == ""
