# Test fixture for tests/regression/test_rnea_3dof.py (not a published robot).
#
# An anthropomorphic 3-DOF arm in the layout of Pérez Méndez 2022, ch. 4 (base about the
# vertical z0, shoulder, elbow; 0.45 m aluminium links). Pérez Méndez 2022 gives no
# inertial data for it, so masses, centres of mass and inertia tensors here are
# made up, chosen to exercise every term of the serial_dh derivation:
#   * full inertia tensors with nonzero products of inertia (all six entries),
#   * centres of mass off the link axes (all three components nonzero),
#   * a nonzero joint offset (q3) and a nonzero constant d on a later joint (q3),
#   * alpha = pi/2 on the base joint, so the shoulder axis is horizontal.
# Each tensor is positive definite and its principal moments satisfy the
# triangle inequality (checked in the test module).
#
# Conventions (the serial_dh contract): standard DH, T_{i-1,i} = Rz(q_i + offset)
# Tz(d) Tx(a) Rx(alpha); `com` and `inertia` (about the COM, ordered
# [Ixx, Iyy, Izz, Ixy, Iyz, Ixz], tensor entries, not their negatives) are in
# link frame i, the distal frame of link i. No friction.
#
# The test reads the numbers below with yaml.safe_load, so keep every value a
# plain number (or the string "pi/2" for alpha).
name: anthropomorphic-3dof-test
title: Anthropomorphic 3-DOF arm (test fixture, full inertia tensors)
source: Pérez Méndez 2022, ch. 4 (layout and 0.45 m links only); inertial data invented for the test
references:
  - "Pérez Méndez 2022, ch. 4, sec. 4.1: 3-DOF anthropomorphic platform, aluminium 6061 links of 0.45 m."
plant:
  kind: serial_dh
  gravity: [0, 0, -9.81]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0, alpha: pi/2, d: 0.45, offset: 0}
      mass: 5.0
      com: [0.012, -0.21, 0.015]
      inertia: [0.060, 0.045, 0.055, 0.004, -0.003, 0.002]
    - name: q2
      type: revolute
      dh: {a: 0.45, alpha: 0, d: 0, offset: 0}
      mass: 3.2
      com: [-0.24, 0.006, 0.011]
      inertia: [0.006, 0.062, 0.060, 0.0015, 0.001, -0.002]
    - name: q3
      type: revolute
      dh: {a: 0.45, alpha: 0, d: 0.02, offset: -0.2}
      mass: 1.1
      com: [-0.19, -0.004, 0.008]
      inertia: [0.002, 0.021, 0.020, -0.0006, 0.0004, 0.0009]
actuators:
  q1: {kind: torque}
  q2: {kind: torque}
  q3: {kind: torque}
