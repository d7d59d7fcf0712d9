# yaml-language-server: $schema=../ctrlcheck.schema.json
# Cart-pole: a uniform pole hinged on a cart that a horizontal force pushes
# along a rail. One of the inverted-pendulum family listed in Alvarado, Campa & Ollervides, sec. I
# (fig. 1, "sistema carro-péndulo").
#
# Parameters are the classic benchmark of Barto, Sutton & Anderson (1983):
# cart 1.0 kg, pole 0.1 kg, pole half-length 0.5 m, force +-10 N, g = 9.8.
# Their equations treat the pole as a uniform rod of length 2 l (the 4/3 in
# the pole equation), i.e. inertia about its centre of mass mp (2 l)^2 / 12 =
# mp l^2 / 3; Florian (2007) rederives them. Friction is left out.
#
# Coordinates: x cart position [m]; theta pole angle from the upward vertical
# [rad], positive when the pole leans towards +x. The pole's centre of mass
# is at (x + l sin(theta), l cos(theta)).
name: cart-pole
title: Cart-pole (Barto, Sutton & Anderson 1983 benchmark parameters)
source: "Barto, Sutton, Anderson (1983), cart-pole simulation parameters (mc = 1.0 kg, mp = 0.1 kg, l = 0.5 m, |F| <= 10 N, g = 9.8 m/s^2)"
references:
  - "A. G. Barto, R. S. Sutton, C. W. Anderson, \"Neuronlike adaptive elements that can solve difficult learning control problems\", IEEE Transactions on Systems, Man, and Cybernetics, vol. SMC-13, no. 5, pp. 834-846, 1983."
  - "R. V. Florian, \"Correct equations for the dynamics of the cart-pole system\", Center for Cognitive and Neural Studies (Coneural), Romania, technical report, 2007."

parameters:
  mc: {value: 1.0, range: [0.9, 1.1]}     # kg, cart (range ASSUMED, +-10 %, for the robust Lyapunov certificate)
  mp: {value: 0.1, range: [0.08, 0.12]}   # kg, pole (range ASSUMED, +-20 %)
  l: {value: 0.5, range: [0.45, 0.55]}    # m, pivot to the pole's centre of mass (half the pole length; range ASSUMED, +-10 %)
  Jp: "mp*l**2/3"   # kg m^2, uniform pole of length 2 l, about its centre of mass
  g0: 9.8           # m/s^2 (the value used by Barto et al.)

plant:
  kind: lagrangian
  coordinates: [x, theta]
  kinetic: >-
    (mc + mp)*x_dot**2/2 + mp*l*cos(theta)*x_dot*theta_dot
    + (mp*l**2 + Jp)*theta_dot**2/2
  potential: "mp*g0*l*cos(theta)"
  inputs: {x: F}    # horizontal force on the cart [N]

actuators:
  x: {kind: torque, effort: 10}   # generalized force on x, so newtons here; +-10 N as in Barto et al.

operating_points:
  upright:
    coordinates: {x: 0, theta: 0}
    inputs: {F: 0}
  home:
    coordinates: {x: 0, theta: 0}
    inputs: {F: 0}
controllers:
  lqr:
    kind: state_feedback
    K:
      - [-1.0, -31.8681, -2.30297, -8.17507]
    states: [x, theta, x_dot, theta_dot]

# The balance task of the Monte Carlo sweep (`ctrlcheck sweep`, docs/sweep.md): released
# at rest with the pole 5° off upright, 5 s. Sweeps draw the initial tilt uniformly from
# +-5° (initial_range) and mc, mp, l from their ranges above.
task:
  initial: {x: 0, theta: 5 deg}
  target: {x: 0, theta: 0}
  duration: 5
  initial_range: {theta: [-5 deg, 5 deg]}

verify:
  # What "balanced" means for this loop (the requirements of the sweep). The defaults of
  # the simulate checks are step-response bounds; the cart's slow return (K_x = -1 N/m)
  # keeps the pole ~0.14° off upright at 5 s, outside the 2 % band of the 5° step (it
  # enters it at 5.5 s), and L2 mixes the cart's metres with the pole's radians.
  simulate.lqr.peak_tilt: {max: 10, note: "the pole never leans more than 10° (deg)"}
  simulate.lqr.steady_state_error.theta: {max: 0.00873, note: "within 0.5° of upright at 5 s (rad)"}
  simulate.lqr.l2_deg: {max: 15, note: "nominal 9.5; bounds the combined cart and pole error"}
  simulate.lqr.settling_time.theta:
    expect: fail
    note: "enters the 2 % band of the 5° step at 5.5 s, after the 5 s task"
  # lyapunov.lqr.saturated certifies its ellipsoid for the *linearized* saturated loop only.
  # On the nonlinear cart-pole about 4 % of its boundary diverges (the cart runs off): 28 of
  # the 688 seeded boundary starts and the pattern search's worst start, e.g.
  # x - x* = [-1.016 m, 0.507 rad, -3.492 m/s, 1.328 rad/s].
  lyapunov.lqr.saturated_simulation:
    expect: fail
    note: "the ellipsoid is certified for the linearized loop; on the nonlinear plant ~4 % of its boundary diverges (28 of 688 seeded starts; worst start in details.worst_start)"
  montecarlo.lqr.success_rate:
    min: 0.99
    samples: 2000
    note: "Wilson 95 % lower bound of the fraction of sampled plants meeting the simulate thresholds above"
  # Region of attraction of the nonlinear, saturated loop (docs/roa.md): at least 10° of
  # initial tilt at rest proved in outward-rounded arithmetic; the search stops once reached
  roa.lqr.certified:
    options: {min_extent: {theta: 10 deg}}
  roa.lqr.simulated: {}
