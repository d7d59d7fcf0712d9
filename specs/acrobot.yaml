# yaml-language-server: $schema=../ctrlcheck.schema.json
# Acrobot: planar two-link arm in a vertical plane, actuated at the elbow
# (joint 2) only; the shoulder is passive. Alvarado, Campa & Ollervides, sec. I, fig. 4.
#
# Parameters of Spong (1995) as used by Drake's AcrobotPlant ("parameters
# from Spong95"): m1 = m2 = 1 kg, l1 = 1 m, l2 = 2 m, lc1 = 0.5 m,
# lc2 = 1 m, I1 = 0.083 kg m^2, I2 = 0.33 kg m^2 (about the centres of mass,
# i.e. uniform rods, m l^2 / 12).
#
# serial_dh with standard DH frames (frame i at the distal end of link i):
# at q = 0 both links lie along +x0, and gravity is put along -x0 so that
# q = 0 is the upright equilibrium (q1 link 1 from the upward vertical,
# q2 relative). The `actuators:` section lists only q2, which makes q1
# unactuated.
name: acrobot
title: Acrobot (Spong 1995 parameters), actuated at joint 2
source: "Spong (1995), acrobot parameters, as used in Drake's AcrobotPlant (m1 = m2 = 1, l1 = 1, l2 = 2, lc1 = 0.5, lc2 = 1, I1 = 0.083, I2 = 0.33; input limit 10 N m)"
references:
  - "M. W. Spong, \"The swing up control problem for the Acrobot\", IEEE Control Systems Magazine, vol. 15, no. 1, pp. 49-55, February 1995."
  - "R. Tedrake and the Drake Development Team, \"Drake: model-based design and verification for robotics\", examples/acrobot (AcrobotPlant), https://drake.mit.edu."

parameters:
  m1: 1.0           # kg
  m2: 1.0           # kg
  l1: 1.0           # m
  l2: 2.0           # m
  lc1: 0.5          # m, joint 1 to centre of mass of link 1
  lc2: 1.0          # m, joint 2 to centre of mass of link 2
  I1: 0.083         # kg m^2, about the centre of mass (z)
  I2: 0.33          # kg m^2
  g0: 9.81          # m/s^2 (Drake's value)

plant:
  kind: serial_dh
  gravity: ["-g0", 0, 0]   # acceleration; "up" is +x0, so q = 0 is upright
  joints:
    - name: q1
      type: revolute
      dh: {a: l1, alpha: 0, d: 0, offset: 0}
      mass: m1
      com: [lc1 - l1, 0, 0]
      inertia: [I1, I1, I1, 0, 0, 0]   # only Izz matters in the plane; Ixx = Iyy = Izz keeps the tensor realizable
    - name: q2
      type: revolute
      dh: {a: l2, alpha: 0, d: 0, offset: 0}
      mass: m2
      com: [lc2 - l2, 0, 0]
      inertia: [I2, I2, I2, 0, 0, 0]

actuators:
  q2: {kind: torque, effort: 10}   # N m; Drake's input limit (not from Spong 1995). q1 has no entry: unactuated.

operating_points:
  upright:
    coordinates: {q1: 0, q2: 0}
  home:
    coordinates: {q1: 0, q2: 0}
controllers:
  lqr:
    kind: state_feedback
    K:
      - [-246.716, -98.784, -106.511, -50.1602]
    states: [q1, q2, q1_dot, q2_dot]

verify:
  # lyapunov.lqr.saturated certifies its ellipsoid for the *linearized* saturated loop only.
  # On the nonlinear acrobot 130 of the 688 seeded boundary starts diverge (~19 %), e.g.
  # x - x* = [0.295, 0.263, -0.264, -1.588] (rad, rad/s); scipy solve_ivp on the derived
  # model with continuous saturated control agrees (V passes 10^3 at 1.5 s).
  lyapunov.lqr.saturated_simulation:
    expect: fail
    note: "the ellipsoid is certified for the linearized loop; on the nonlinear plant ~19 % of its boundary diverges (130 of 688 seeded starts; worst start in details.worst_start)"
