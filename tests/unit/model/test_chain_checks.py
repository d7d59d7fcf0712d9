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
    b = certified_bounds(plant, names=["lambda_min_M", "lambda_max_M", "k_g", "k_C1"])
    lo, hi = -160 * math.pi / 180, 160 * math.pi / 180
    for c in b.constants.values():
        assert lo <= c.at.get("q1", 0.0) <= hi
    for name in ("lambda_max_M", "k_g", "k_C1"):  # geometric upper bounds, width reported
        c = b[name]
        assert c.unbounded is None and c.lower <= c.upper < math.inf
        assert c.gap == pytest.approx((c.upper - c.lower) / c.upper)
    # the searched λmin is attained: it is an eigenvalue of M at the reported point
    c = b["lambda_min_M"]
    q = np.array([c.at[k] for k in plant.coordinates])
    assert np.linalg.eigvalsh(plant.M(q, with_actuators=True)).min() == pytest.approx(c.upper)
    # its certified side is the smallest reflected rotor inertia G² Jm (33e-6 · 71.923²)
    assert c.lower == pytest.approx(33e-6 * 71.923**2, rel=1e-8)
    rng = np.random.default_rng(5)
    for q in rng.uniform(-np.pi, np.pi, size=(200, 6)):
        assert np.linalg.eigvalsh(plant.M(q, with_actuators=True)).min() >= c.lower


@pytest.mark.slow
def test_chain_without_rotor_inertia_has_no_certified_lambda_min():
    plant = derive_plant(load_spec(ROOT / "specs" / "robots" / "ur5.yaml"))
    c = certified_bounds(plant, names=["lambda_min_M"])["lambda_min_M"]
    assert c.lower == -math.inf and c.unbounded and c.upper > 0


@pytest.mark.slow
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


@pytest.mark.parametrize("spec_path", [
    "specs/robots/puma560.yaml", "specs/robots/ur5.yaml", "specs/robots/panda.yaml",
    "tests/data/specs/good/anthropomorphic-3dof-test.yaml", "specs/cartesian-3dof.yaml"])
def test_geometric_upper_bounds_hold_at_random_configurations(spec_path):
    """The certified sides dominate λmax{M}, ‖∂g/∂q‖₂, n max|∂g_i/∂q_j| and ‖g‖ everywhere."""
    from ctrlcheck.verify.chain_bounds import chain_domains, geometric_bounds

    text = (ROOT / spec_path).read_text()
    if "kind: serial_dh" in text:
        text = text.replace("kind: serial_dh", "kind: serial_dh\n  backend: pinocchio", 1)
    spec = load_spec_text(text, path=ROOT / spec_path)
    plant = derive_plant(spec)
    ub = geometric_bounds(plant)
    assert all(math.isfinite(v) for v in ub.values())
    doms = np.array(chain_domains(plant))
    rng = np.random.default_rng(2)
    n = plant.n
    for q in doms[:, 0] + (doms[:, 1] - doms[:, 0]) * rng.uniform(size=(300, n)):
        M = plant.M(q, with_actuators=True)
        J = plant.g_full_jacobian(q)
        assert np.linalg.eigvalsh(M).max() <= ub["lambda_max_M"]
        assert n * np.abs(M).max() <= ub["beta"]
        assert np.linalg.norm(J, 2) <= ub["k_g"]
        assert n * np.abs(J).max() <= ub["k_g_elementwise"]
        assert np.linalg.norm(plant.g(q)) <= ub["k_prime"]


def test_unlimited_prismatic_joint_has_no_geometric_bound():
    from ctrlcheck.verify.chain_bounds import geometric_bounds

    text = (ROOT / "specs" / "cartesian-3dof.yaml").read_text()
    text = text.replace("kind: serial_dh", "kind: serial_dh\n  backend: pinocchio", 1)
    text = text.replace("limits: {effort: 100, position: [0, 0.5]}", "limits: {effort: 100}")
    plant = derive_plant(load_spec_text(text))
    assert math.isinf(geometric_bounds(plant)["lambda_max_M"])


@pytest.mark.parametrize("spec_path", ["specs/robots/puma560.yaml", "specs/robots/panda.yaml",
                                       "specs/cartesian-3dof.yaml"])
def test_dM_bound_dominates_pinocchio_derivatives_and_kc1_the_search(spec_path):
    """T ≥ |∂M_ab/∂q_i| entrywise (Pinocchio's analytical RNEA derivatives) at random q."""
    from ctrlcheck.model.rigid import PinocchioDynamics
    from ctrlcheck.verify.chain_bounds import chain_domains, dM_bound, kc1_bound

    text = (ROOT / spec_path).read_text().replace("kind: serial_dh",
                                                   "kind: serial_dh\n  backend: pinocchio", 1)
    plant = derive_plant(load_spec_text(text, path=ROOT / spec_path))
    T = dM_bound(plant)
    assert T is not None
    dyn = PinocchioDynamics(plant.chain)
    doms = np.array(chain_domains(plant))
    rng = np.random.default_rng(4)
    for q in doms[:, 0] + (doms[:, 1] - doms[:, 0]) * rng.uniform(size=(100, plant.n)):
        D = dyn.dM(q)  # D[i, a, b] = ∂M_ab/∂q_i
        assert np.all(np.abs(np.einsum("iab->abi", D)) <= T + 1e-12)
    kc1 = certified_bounds(plant, names=["k_C1"])["k_C1"]
    assert kc1.lower <= kc1.upper == pytest.approx(kc1_bound(plant))
