"""`ctrlcheck.linearize`: exact Jacobians against closed forms and a numerical Jacobian.

Oracles:

* the simple pendulum, θ = 0 upright: m l² θ̈ = m g l sin θ + τ − b θ̇, so
  about θ = 0: A = [[0, 1], [g/l, −b/(m l²)]], B = [[0], [1/(m l²)]];
  about θ = π (hanging): A[θ̈, θ] = −g/l;
* the cart-pole, closed form derived by hand (see `test_cart_pole_closed_form`);
* the spherical pendulum of Alvarado, Campa & Ollervides (specs/spherical-pendulum.yaml):
  central differences of `Plant.forward_dynamics` at home.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ctrlcheck.cli.app import app
from ctrlcheck.errors import LinearizationError
from ctrlcheck.linearize import decouple, linearize
from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec, load_spec_text

ROOT = Path(__file__).parents[2]
SPHERICAL = ROOT / "specs" / "spherical-pendulum.yaml"

# pendulum and cart-pole parameters (arbitrary, distinct so that a swapped symbol shows)
m, l, g0, b = 0.5, 0.4, 9.81, 0.03
Mc = 1.2

PENDULUM = f"""
name: pendulum
parameters: {{m: {m}, l: {l}, g0: {g0}}}
plant:
  kind: lagrangian
  coordinates: [theta]
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g0*l*cos(theta)      # theta = 0 upright
  inputs: {{theta: tau}}
operating_points:
  upright: {{coordinates: {{theta: 0}}}}
  hanging: {{coordinates: {{theta: pi}}}}
"""

PENDULUM_FRICTION = f"""
name: pendulum-friction
parameters: {{m: {m}, l: {l}, g0: {g0}, b: {b}}}
plant:
  kind: lagrangian
  coordinates: [theta]
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g0*l*cos(theta)
  inputs: {{theta: tau}}
  friction: {{theta: {{viscous: b}}}}
operating_points:
  upright: {{coordinates: {{theta: 0}}}}
"""

UNACTUATED = f"""
name: free-pendulum
parameters: {{m: {m}, l: {l}, g0: {g0}}}
plant:
  kind: lagrangian
  coordinates: [theta]
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g0*l*cos(theta)
operating_points:
  upright: {{coordinates: {{theta: 0}}}}
  tilted: {{coordinates: {{theta: 0.3}}}}
"""

# Bob at (x + l sin θ, l cos θ): T = ½(Mc + m) ẋ² + m l cos θ ẋ θ̇ + ½ m l² θ̇², U = m g l cos θ.
CART_POLE = f"""
name: cart-pole-test
parameters: {{Mc: {Mc}, m: {m}, l: {l}, g0: {g0}, b: {b}}}
plant:
  kind: lagrangian
  coordinates: [x, theta]
  kinetic: 0.5*(Mc + m)*x_dot**2 + m*l*cos(theta)*x_dot*theta_dot + 0.5*m*l**2*theta_dot**2
  potential: m*g0*l*cos(theta)
  inputs: {{x: F}}
  FRICTION
operating_points:
  upright: {{coordinates: {{x: 0, theta: 0}}}}
  tilted: {{coordinates: {{x: 0, theta: 0.3}}}}
"""


def _lin(text: str, point: str, path: str = "test.yaml"):
    spec = load_spec_text(text, path=path)
    return linearize(derive_plant(spec), spec, point=point)


def _cart_pole(friction: str = "") -> str:
    return CART_POLE.replace("FRICTION", friction)


# --------------------------------------------------------------------------- simple pendulum


def test_pendulum_upright_closed_form():
    ss = _lin(PENDULUM, "upright")
    assert ss.states == ("theta", "theta_dot")
    assert ss.inputs == ("tau",)
    np.testing.assert_allclose(ss.A, [[0, 1], [g0 / l, 0]], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(ss.B, [[0], [1 / (m * l**2)]], rtol=1e-12, atol=1e-14)
    # the equilibrium torque at the top is zero: m g l sin 0 = 0
    np.testing.assert_allclose(ss.u0, [0.0], atol=1e-14)


def test_pendulum_hanging_closed_form():
    ss = _lin(PENDULUM, "hanging")
    np.testing.assert_allclose(ss.A, [[0, 1], [-g0 / l, 0]], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(ss.B, [[0], [1 / (m * l**2)]], rtol=1e-12)
    np.testing.assert_allclose(ss.x0, [np.pi, 0.0], rtol=1e-15)
    # hanging is stable: eigenvalues ±j sqrt(g/l)
    np.testing.assert_allclose(np.sort(np.linalg.eigvals(ss.A).imag),
                               [-np.sqrt(g0 / l), np.sqrt(g0 / l)], rtol=1e-12)


def test_pendulum_viscous_friction():
    """m l² θ̈ = m g l sin θ − b θ̇ + τ  ⇒  A[θ̇, θ̇] = −b/(m l²)."""
    ss = _lin(PENDULUM_FRICTION, "upright")
    np.testing.assert_allclose(ss.A, [[0, 1], [g0 / l, -b / (m * l**2)]], rtol=1e-12,
                               atol=1e-14)
    np.testing.assert_allclose(ss.B, [[0], [1 / (m * l**2)]], rtol=1e-12)


def test_actuated_pendulum_any_angle_is_an_equilibrium_with_the_holding_torque():
    """With τ on θ every angle can be held: τ* = −m g l sin θ* (sign: U = m g l cos θ)."""
    text = PENDULUM.replace("hanging: {coordinates: {theta: pi}}",
                            "side: {coordinates: {theta: 0.3}}")
    ss = _lin(text, "side")
    np.testing.assert_allclose(ss.u0, [-m * g0 * l * np.sin(0.3)], rtol=1e-12)
    np.testing.assert_allclose(ss.A[1, 0], g0 / l * np.cos(0.3), rtol=1e-12)


# --------------------------------------------------------------------------- cart-pole


@pytest.mark.slow
def test_cart_pole_closed_form():
    """Cart-pole about the upright, derived by hand.

    q = (x, θ), θ from the upright, bob at (x + l sin θ, l cos θ), force F on the cart:
    M(q) = [[Mc + m, m l cos θ], [m l cos θ, m l²]], U = m g l cos θ, so the
    generalized force is (F, m g l sin θ) and at θ = 0
    M = [[Mc + m, m l], [m l, m l²]], det M = Mc m l²,
    M⁻¹ = [[m l², −m l], [−m l, Mc + m]] / (Mc m l²).
    ∂(force)/∂θ = (0, m g l), ∂(force)/∂F = (1, 0), hence

    A[ẍ, θ] = −m l · m g l / (Mc m l²) = −m g / Mc
    A[θ̈, θ] = (Mc + m) m g l / (Mc m l²) = (Mc + m) g / (Mc l)
    B = (m l², −m l) / (Mc m l²) = (1/Mc, −1/(Mc l)).
    """
    ss = _lin(_cart_pole(), "upright")
    assert ss.states == ("x", "theta", "x_dot", "theta_dot")
    A = np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    A[2, 1] = -m * g0 / Mc
    A[3, 1] = (Mc + m) * g0 / (Mc * l)
    B = np.array([[0], [0], [1 / Mc], [-1 / (Mc * l)]])
    np.testing.assert_allclose(ss.A, A, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(ss.B, B, rtol=1e-12, atol=1e-14)


def test_cart_pole_viscous_friction_on_the_pole():
    """Friction b θ̇ on the pole enters as −M⁻¹ diag(0, b).

    Column θ̇ of the acceleration rows: (b/(Mc l), −(Mc + m) b/(Mc m l²)).
    """
    ss = _lin(_cart_pole("friction: {theta: {viscous: b}}"), "upright")
    np.testing.assert_allclose(ss.A[2:, 3], [b / (Mc * l), -(Mc + m) * b / (Mc * m * l**2)],
                               rtol=1e-12)
    np.testing.assert_allclose(ss.A[2:, 2], 0.0, atol=1e-14)


def test_cart_pole_tilted_is_not_an_equilibrium():
    """The cart force cannot balance m g l sin 0.3 on the unactuated pole."""
    with pytest.raises(LinearizationError, match=r"'tilted'.*not an equilibrium"):
        _lin(_cart_pole(), "tilted")


# --------------------------------------------------------------------------- not an equilibrium


def test_unactuated_pendulum_upright_is_an_equilibrium():
    ss = _lin(UNACTUATED, "upright")
    np.testing.assert_allclose(ss.A, [[0, 1], [g0 / l, 0]], rtol=1e-12)
    assert ss.B.shape == (2, 0)


def test_unactuated_pendulum_off_equilibrium_raises():
    with pytest.raises(LinearizationError, match="'tilted'"):
        _lin(UNACTUATED, "tilted")


def test_unknown_operating_point_raises():
    with pytest.raises(LinearizationError, match="no operating point 'sideways'"):
        _lin(PENDULUM, "sideways")


def test_cli_off_equilibrium_exits_2_naming_the_point(tmp_path):
    path = tmp_path / "free-pendulum.yaml"
    path.write_text(UNACTUATED)
    result = CliRunner().invoke(app, ["linearize", str(path), "--point", "tilted"])
    assert result.exit_code == 2, (result.stdout, result.stderr, result.exception)
    assert "'tilted'" in result.stderr
    assert "not an equilibrium" in result.stderr
    assert str(path) in result.stderr
    assert result.stdout == ""


def test_cli_cart_pole_off_equilibrium_exits_2(tmp_path):
    path = tmp_path / "cart-pole-test.yaml"
    path.write_text(_cart_pole())
    result = CliRunner().invoke(app, ["linearize", str(path), "--point", "tilted", "--json"])
    assert result.exit_code == 2, (result.stdout, result.stderr, result.exception)
    assert "'tilted'" in result.stderr
    assert result.stdout == ""


# --------------------------------------------------------------------------- spherical pendulum


@pytest.fixture(scope="module")
def spherical():
    spec = load_spec(SPHERICAL)
    plant = derive_plant(spec)
    return plant, linearize(plant, spec, point="home")


def test_spherical_pendulum_matches_numerical_jacobian(spherical):
    """Central differences of x' = (q̇, forward_dynamics(q, q̇, u)) at home, u = u*."""
    plant, ss = spherical
    n = plant.n
    x0, u0 = ss.x0, ss.u0

    def f(x, u):
        return np.concatenate([x[n:], plant.forward_dynamics(x[:n], x[n:], u)])

    np.testing.assert_allclose(f(x0, u0), 0.0, atol=1e-10)  # it is an equilibrium
    h = 1e-6
    A = np.column_stack([(f(x0 + h * e, u0) - f(x0 - h * e, u0)) / (2 * h)
                         for e in np.eye(2 * n)])
    B = np.column_stack([(f(x0, u0 + h * e) - f(x0, u0 - h * e)) / (2 * h)
                         for e in np.eye(plant.m)])
    np.testing.assert_allclose(ss.A, A, rtol=1e-5, atol=1e-7 * np.abs(A).max())
    np.testing.assert_allclose(ss.B, B, rtol=1e-5, atol=1e-7 * np.abs(B).max())


def test_spherical_pendulum_output_coordinates_decouple_into_two_planes(spherical):
    _, ss = spherical
    z = ss.in_output_coordinates()
    assert set(z.states) == {"x", "y", "delta", "eps", "x_dot", "y_dot", "delta_dot",
                             "eps_dot"}
    blocks = decouple(z)
    assert len(blocks) == 2
    got = {frozenset(bl.states): bl.inputs for bl in blocks}
    x_plane = frozenset({"x", "delta", "x_dot", "delta_dot"})
    y_plane = frozenset({"y", "eps", "y_dot", "eps_dot"})
    assert set(got) == {x_plane, y_plane}
    assert len(got[x_plane]) == 1
    assert len(got[y_plane]) == 1
    assert {*got[x_plane], *got[y_plane]} == set(z.inputs)
    # independently of decouple(): the off-block entries of A and B are zero
    xi = [z.states.index(s) for s in x_plane]
    yi = [z.states.index(s) for s in y_plane]
    ux, uy = z.inputs.index(got[x_plane][0]), z.inputs.index(got[y_plane][0])
    scale_a, scale_b = np.abs(z.A).max(), np.abs(z.B).max()
    assert np.abs(z.A[np.ix_(xi, yi)]).max() <= 1e-12 * scale_a
    assert np.abs(z.A[np.ix_(yi, xi)]).max() <= 1e-12 * scale_a
    assert np.abs(z.B[xi, uy]).max() <= 1e-12 * scale_b
    assert np.abs(z.B[yi, ux]).max() <= 1e-12 * scale_b
    # z = T x: the output-coordinate model is similar to the q model
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(z.A)),
                               np.sort_complex(np.linalg.eigvals(ss.A)), atol=1e-9)
