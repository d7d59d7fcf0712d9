# yaml-language-server: $schema=../ctrlcheck.schema.json
# Inertia (reaction) wheel pendulum: a pendulum with a motor-driven wheel at
# its tip; the only input is the motor torque between pendulum and wheel.
# Alvarado, Campa & Ollervides, sec. I, fig. 3 (Spong et al., 2001).
#
# Model in the form of Spong, Corke & Lozano (2001):
#   d11 q1_ddot + d12 q2_ddot - mbar g sin(q1) = 0
#   d21 q1_ddot + d22 q2_ddot                  = tau
# with q1 the pendulum angle from the upward vertical, q2 the wheel angle
# relative to the pendulum, d11 = m1 lc1^2 + m2 l1^2 + I1 + I2,
# d12 = d21 = d22 = I2 (wheel inertia), mbar = m1 lc1 + m2 l1.
# Kinetic energy = 1/2 [q1_dot q2_dot] D [q1_dot q2_dot]^T.
#
# NUMBERS: these are NOT the values of Spong et al. 2001 (not available to
# us). They are the lumped parameters of a laboratory IWP published in the
# MATLAB appendix of a public student project (GitHub
# dtpalmer1220/Group-5-Reaction-Wheel, README: d11 = 0.0014636,
# d12 = d22 = 0.0000076, "mgl" = mbar g = 0.12597, motor R = 4.172 ohm,
# km = 0.00775 N m/A, Umax = 13 V). Same structure, SI units.
name: inertia-wheel-pendulum
title: Inertia wheel pendulum (Spong, Corke & Lozano 2001 model, lumped laboratory parameters)
source: "Model: Spong, Corke, Lozano (2001), eq. of motion with d11, d12 = d22, mbar; numbers: lumped parameters of a laboratory IWP in GitHub dtpalmer1220/Group-5-Reaction-Wheel (README, MATLAB appendix), not from the paper"
references:
  - "M. W. Spong, P. Corke, R. Lozano, \"Nonlinear control of the reaction wheel pendulum\", Automatica, vol. 37, no. 11, pp. 1845-1851, 2001."
  - "H. Canevaro, T. Patricio, R. Perez-Cossio, M. Rodriguez, B. Root, A. Vang, \"Group 5 - Inertial Pendulum\", GitHub repository dtpalmer1220/Group-5-Reaction-Wheel, README (parameter values)."

parameters:
  d11: 0.0014636    # kg m^2, pendulum + wheel about the pivot (m1 lc1^2 + m2 l1^2 + I1 + I2)
  d22: 0.0000076    # kg m^2, wheel inertia I2 (= d12 = d21)
  mbar_g0: 0.12597  # N m, (m1 lc1 + m2 l1) g
  R: 4.172          # ohm, motor resistance
  km: 0.00775       # N m/A, motor torque constant
  Umax: 13          # V

plant:
  kind: lagrangian
  coordinates: [q1, q2]
  kinetic: "d11*q1_dot**2/2 + d22*q1_dot*q2_dot + d22*q2_dot**2/2"
  potential: "mbar_g0*cos(q1)"
  inputs: {q2: tau}      # motor torque, acts on the wheel's relative angle

actuators:
  q2: {kind: torque, effort: 0.0241}   # DERIVED: stall torque km * Umax / R = 0.00775 * 13 / 4.172 N m

operating_points:
  upright:
    coordinates: {q1: 0, q2: 0}       # q2 is cyclic: any wheel angle is as good
    inputs: {tau: 0}
  home:
    coordinates: {q1: 0, q2: 0}
    inputs: {tau: 0}
controllers:
  lqr:
    kind: state_feedback
    K:
      - [-3958.68, -1.0, -426.707, -1.21559]
    states: [q1, q2, q1_dot, q2_dot]

# Documented: the wheel's tiny inertia makes B about 1.3e5 (N m)^-1 s^-2 while A is O(1), so the
# LQR closed loop is badly scaled and a quadratic certificate is numerically out of reach in
# float64 (cond(P) ~ 3e11). The eigenvalue test (closed_loop.lqr.stable) still decides stability.
verify:
  "lyapunov.lqr.decay":
    expect: inconclusive
    note: "cond(P) ~ 3e11: the numpy re-check cannot certify a P this ill-conditioned"
  "lyapunov.lqr.saturated":
    expect: inconclusive
    note: "the invariant-ellipsoid SDP is as ill-conditioned as the decay certificate"
