# yaml-language-server: $schema=../ctrlcheck.schema.json
# Furuta (rotary inverted) pendulum: an arm turning in the horizontal plane,
# driven by a DC motor, carries at its tip a pendulum swinging in the plane
# perpendicular to the arm. Alvarado, Campa & Ollervides, sec. I, fig. 2.
#
# Numbers: Quanser QUBE-Servo 2 with its rotary pendulum module (arm
# 0.095 kg, 0.085 m from pivot to end; pendulum 0.024 kg, 0.129 m; motor
# rotor 4.0e-6 kg m^2; module hub 0.6e-6 kg m^2; Rm = 8.4 ohm,
# kt = 0.042 N m/A). Both links are modelled as uniform slender rods, the arm
# pivoted at one end (Quanser's convention), the pendulum hinged at its end.
#
# Model: Cazzolato & Prime (2011) with slender links (no inertia about a
# link's own long axis), which gives the textbook equations
#   theta: (Jr + mp Lr^2 + (mp lp^2 + Jp) sin^2(alpha)) theta_ddot + mp Lr lp cos(alpha) alpha_ddot + ... = tau
#   alpha: mp Lr lp cos(alpha) theta_ddot + (mp lp^2 + Jp) alpha_ddot + ... - mp g lp sin(alpha) = 0
# Coordinates: theta arm angle [rad]; alpha pendulum angle from the upward
# vertical [rad]. The pendulum's centre of mass is at
#   (Lr cos(theta) - lp sin(alpha) sin(theta), Lr sin(theta) + lp sin(alpha) cos(theta), lp cos(alpha)),
# whose speed squared is the bracket multiplying mp below. Viscous friction
# and the motor's back-EMF are left out (the input is the motor torque).
name: furuta-pendulum
title: Furuta pendulum (Quanser QUBE-Servo 2 rotary pendulum module)
source: "Quanser QUBE-Servo 2 User Manual, system parameters table (rotary pendulum module and motor); slender-link model of Cazzolato & Prime (2011)"
references:
  - "B. S. Cazzolato, Z. Prime, \"On the dynamics of the Furuta pendulum\", Journal of Control Science and Engineering, vol. 2011, Article ID 528341, 2011."
  - "Quanser Inc., \"QUBE-Servo 2 User Manual\", Markham, Ontario (system parameters)."
  - "K. Furuta, M. Yamakita, S. Kobayashi, \"Swing-up control of inverted pendulum using pseudo-state feedback\", Journal of Systems and Control Engineering (Proc. IMechE Part I), vol. 206, pp. 263-269, 1992 (as cited in Alvarado, Campa & Ollervides)."

parameters:
  mr: 0.095         # kg, rotary arm
  Lr: 0.085         # m, arm length, pivot to end
  mp: 0.024         # kg, pendulum link
  Lp: 0.129         # m, pendulum length
  lp: "Lp/2"        # m, hinge to the pendulum's centre of mass
  Jm: 4.0e-6        # kg m^2, motor rotor
  Jh: 0.6e-6        # kg m^2, module attachment hub
  Jr: "mr*Lr**2/3 + Jm + Jh"   # kg m^2, everything turning with theta, about the motor axis (pendulum excluded)
  Jp: "mp*Lp**2/12" # kg m^2, pendulum about its centre of mass, transverse axis
  Rm: 8.4           # ohm, motor terminal resistance
  kt: 0.042         # N m/A, motor torque constant
  g0: 9.81          # m/s^2

plant:
  kind: lagrangian
  coordinates: [theta, alpha]
  kinetic: >-
    Jr*theta_dot**2/2
    + mp/2*((Lr*theta_dot + lp*cos(alpha)*alpha_dot)**2
    + lp**2*sin(alpha)**2*theta_dot**2 + lp**2*sin(alpha)**2*alpha_dot**2)
    + Jp/2*(alpha_dot**2 + sin(alpha)**2*theta_dot**2)
  potential: "mp*g0*lp*cos(alpha)"
  inputs: {theta: tau}   # motor torque on the arm [N m]

actuators:
  theta: {kind: torque, effort: 0.05}   # DERIVED: stall torque kt * 10 V / Rm at the +-10 V recommended amplifier range

operating_points:
  upright:
    coordinates: {theta: 0, alpha: 0}
    inputs: {tau: 0}
  home:
    coordinates: {theta: 0, alpha: 0}
    inputs: {tau: 0}
controllers:
  lqr:
    kind: state_feedback
    K:
      - [-1.0, -26.2131, -1.20559, -2.64728]
    states: [theta, alpha, theta_dot, alpha_dot]

verify:
  # lyapunov.lqr.saturated certifies its ellipsoid for the *linearized* saturated loop only
  # (it reaches arm speeds of ~10 rad/s). On the nonlinear pendulum 99 of the 688 seeded
  # boundary starts diverge (~14 %), e.g. x - x* = [1.115, -0.678, 10.52, 1.706] (rad,
  # rad/s); scipy solve_ivp on the derived model with continuous saturated control agrees.
  lyapunov.lqr.saturated_simulation:
    expect: fail
    note: "the ellipsoid is certified for the linearized loop; on the nonlinear plant ~14 % of its boundary diverges (99 of 688 seeded starts; worst start in details.worst_start)"
