"""``ctrlcheck simulate``: JSON shape, files written, exit codes and messages.

The numbers themselves are checked against independent oracles in
tests/unit/simulate/ and tests/regression/test_perez_mendez_2022_chapter4.py; here the CLI
must report the same run (the library's `simulate`) and write valid files.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app

ROOT = Path(__file__).parents[2]
ARM3 = ROOT / "specs" / "anthropomorphic-3dof.yaml"


@pytest.fixture(scope="module", autouse=True)
def _sim_cache() -> None:
    os.environ.setdefault("CTRLCHECK_SIM_CACHE_DIR", str(
        Path(tempfile.gettempdir()) / f"ctrlcheck-sim-test-{os.getuid()}"))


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


def test_table_output() -> None:
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pd", "--duration",
                                 "1"])
    assert r.exit_code == 0, r.output
    assert "L2 (Pérez Méndez 2022, eq. (4.2))" in r.stdout and "tau_q3" in r.stdout


def test_unknown_controller_is_a_usage_error() -> None:
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "lqr"])
    assert r.exit_code == 2
    assert "no controller 'lqr'; the spec has ['pd', 'pid', 'pid_tanh']" in r.stderr


def test_controller_is_required_when_the_spec_has_several() -> None:
    r = CliRunner().invoke(app, ["simulate", str(ARM3)])
    assert r.exit_code == 2
    assert "choose a controller with --controller" in r.stderr


def test_bad_option_values() -> None:
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pd", "--friction",
                                 "sticky"])
    assert r.exit_code == 2
    assert "--friction must be one of full, viscous, none; found 'sticky'" in r.stderr
    r = CliRunner().invoke(app, ["simulate", str(ARM3), "--controller", "pd", "--initial",
                                 "q9=1"])
    assert r.exit_code == 2
    assert "--initial: 'q9' is not one of ['q1', 'q2', 'q3']" in r.stderr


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
