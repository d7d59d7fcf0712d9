"""False passes on chain plants: singular M, linearize at a singular M, bounds within limits."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app
from ctrlcheck.errors import LinearizationError
from ctrlcheck.linearize import linearize
from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec, load_spec_text
from ctrlcheck.verify.bounds import certified_bounds
from ctrlcheck.verify.model_checks import check_model
from ctrlcheck.verify.result import Verdict

pytest.importorskip("pinocchio")
ROOT = Path(__file__).parents[3]

# the last link has neither mass nor inertia: the column of M for q2 is zero, M is singular
SINGULAR = """
name: singular-m
plant:
  kind: serial_dh
  backend: pinocchio
  gravity: [0, 0, -9.81]
  joints:
    - {name: q1, type: revolute, dh: {a: 0.5}, mass: 1, com: [-0.25, 0, 0],
       inertia: [0.01, 0.01, 0.02, 0, 0, 0]}
    - {name: q2, type: revolute, dh: {a: 0.3}, mass: 0}
"""


def test_singular_M_is_not_a_pass():
    plant = derive_plant(load_spec_text(SINGULAR))
    q = np.array([0.3, -0.7])
    assert np.linalg.eigvalsh(plant.M(q)).min() == pytest.approx(0.0, abs=1e-15)
    pd = next(r for r in check_model(plant, samples=16)
              if r.check_id == "model.M_positive_definite")
    assert pd.verdict is not Verdict.PASS


def test_linearize_singular_M_is_a_clear_error(tmp_path):
    spec = load_spec_text(SINGULAR)
    with pytest.raises(LinearizationError, match="singular"):
        linearize(derive_plant(spec), spec)
    f = tmp_path / "singular-m.yaml"
    f.write_text(SINGULAR)
    r = CliRunner().invoke(app, ["linearize", str(f)])
    assert r.exit_code == 2 and "singular" in r.stderr and "Traceback" not in r.stderr


def test_chain_bounds_search_inside_position_limits_and_are_honest():
    plant = derive_plant(load_spec(ROOT / "specs" / "robots" / "puma560.yaml"))
    b = certified_bounds(plant, names=["lambda_min_M", "lambda_max_M", "k_g"])
    lo, hi = -160 * math.pi / 180, 160 * math.pi / 180
    for name in ("lambda_max_M", "k_g"):
        c = b[name]
        assert not c.converged and c.unbounded  # searched only: never claimed as certified
        assert math.isinf(c.guaranteed)
        assert lo <= c.at["q1"] <= hi
    # the searched λmin is attained: it is an eigenvalue of M at the reported point
    c = b["lambda_min_M"]
    q = np.array([c.at[k] for k in plant.coordinates])
    assert np.linalg.eigvalsh(plant.M(q, with_actuators=True)).min() == pytest.approx(c.upper)
    # its certified side is the smallest reflected rotor inertia G² Jm (33e-6 · 71.923²)
    assert c.lower == pytest.approx(33e-6 * 71.923**2, rel=1e-8)
    rng = np.random.default_rng(5)
    for q in rng.uniform(-np.pi, np.pi, size=(200, 6)):
        assert np.linalg.eigvalsh(plant.M(q, with_actuators=True)).min() >= c.lower


def test_chain_without_rotor_inertia_has_no_certified_lambda_min():
    plant = derive_plant(load_spec(ROOT / "specs" / "robots" / "ur5.yaml"))
    c = certified_bounds(plant, names=["lambda_min_M"])["lambda_min_M"]
    assert c.lower == -math.inf and c.unbounded and c.upper > 0


def test_sympy_bounds_use_revolute_position_limits():
    """A declared revolute range replaces the periodic [−π, π] search (symbolic route)."""
    from ctrlcheck.verify.bounds import domain_description

    text = (ROOT / "tests" / "data" / "specs" / "good" / "anthropomorphic-3dof-test.yaml"
            ).read_text()
    free = domain_description(derive_plant(load_spec_text(text), use_cache=False))
    assert free["q2"] == (-math.pi, math.pi)
    limited = text.replace("      mass: 3.2\n",
                           "      mass: 3.2\n      limits: {position: [-1, 0.5]}\n")
    assert limited != text
    dom = domain_description(derive_plant(load_spec_text(limited), use_cache=False))
    assert dom["q2"] == (-1.0, 0.5)
