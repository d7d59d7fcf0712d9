# yaml-language-server: $schema=../ctrlcheck.schema.json
# Pendubot: planar two-link arm in a vertical plane, actuated at the
# shoulder (joint 1) only; the elbow is passive. Alvarado, Campa & Ollervides, sec. I, fig. 4.
#
# Written as a Lagrangian in Spong's five lumped parameters:
#   theta1 = m1 lc1^2 + m2 l1^2 + I1, theta2 = m2 lc2^2 + I2,
#   theta3 = m2 l1 lc2, theta4 = m1 lc1 + m2 l1, theta5 = m2 lc2,
#   M(q) = [[theta1 + theta2 + 2 theta3 cos(q2), theta2 + theta3 cos(q2)],
#           [theta2 + theta3 cos(q2),            theta2]],
#   U = g (theta4 cos(q1) + theta5 cos(q1 + q2)).
# Angles: q1 link 1 from the UPWARD vertical, q2 link 2 relative to link 1,
# so q = (0, 0) is the fully upright equilibrium (Spong measures q1 from the
# horizontal, so his upright is q1 = pi/2; sin(q1_Spong) = cos(q1) here).
# Values as commonly quoted for Spong & Block's Pendubot (Mechatronic
# Systems, l1 = 0.2032 m, l2 = 0.3556 m); theta4, theta5 in kg m. NOT checked
# against the 1995 paper itself; they agree with a public implementation that
# quotes them "from the book" (GitHub dinies/QuadrotorModelling,
# UNDERACTUATED/Pendubot.m). Fantoni, Lozano & Spong (2000) use the same model.
name: pendubot
title: Pendubot (Spong & Block 1995 lumped parameters), actuated at joint 1
source: "Spong & Block (1995), identified parameters theta1..theta5 of the Pendubot: 0.034, 0.0125, 0.01, 0.215, 0.073 (as commonly quoted)"
references:
  - "M. W. Spong, D. J. Block, \"The Pendubot: a mechatronic system for control research and education\", Proc. 34th IEEE Conference on Decision and Control, New Orleans, LA, 1995."
  - "I. Fantoni, R. Lozano, M. W. Spong, \"Energy based control of the Pendubot\", IEEE Transactions on Automatic Control, vol. 45, no. 4, pp. 725-729, 2000."

parameters:
  theta1: 0.034     # kg m^2
  theta2: 0.0125    # kg m^2
  theta3: 0.01      # kg m^2
  theta4: 0.215     # kg m
  theta5: 0.073     # kg m
  g0: 9.81          # m/s^2

plant:
  kind: lagrangian
  coordinates: [q1, q2]
  kinetic: >-
    (theta1 + theta2 + 2*theta3*cos(q2))*q1_dot**2/2
    + (theta2 + theta3*cos(q2))*q1_dot*q2_dot
    + theta2*q2_dot**2/2
  potential: "g0*(theta4*cos(q1) + theta5*cos(q1 + q2))"
  inputs: {q1: tau1}     # shoulder torque only; the elbow is unactuated

operating_points:
  upright:
    coordinates: {q1: 0, q2: 0}
    inputs: {tau1: 0}
  home:
    coordinates: {q1: 0, q2: 0}
    inputs: {tau1: 0}
controllers:
  lqr:
    kind: state_feedback
    K:
      - [-45.2323, -44.8021, -8.20151, -5.92642]
    states: [q1, q2, q1_dot, q2_dot]
