# Planar 2-link arm in Craig's modified DH convention, with drive trains (one negative ratio).
# Oracle: the closed form of a planar 2R arm (Spong, Hutchinson & Vidyasagar, Robot Modeling
# and Control, 2006, sec. 7.3.1), see tests/unit/model/test_rigid.py.
name: planar-2link-mdh
source: "ctrlcheck test data"
parameters:
  m1: 1.3
  m2: 0.8
  l1: 0.45
  lc1: 0.2
  lc2: 0.17
  I1: 0.031
  I2: 0.012
plant:
  kind: serial_dh
  dh_convention: modified
  gravity: [0, -9.81, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0, alpha: 0}
      mass: m1
      com: [lc1, 0, 0]
      inertia: [0.016, 0.017, I1, 0, 0, 0]   # planar: only Izz enters M; Ixx + Iyy >= Izz (a rigid body)
      motor: {inertia: 1.5e-4, ratio: -40}
    - name: q2
      type: revolute
      dh: {a: l1, alpha: 0}
      mass: m2
      com: [lc2, 0, 0]
      inertia: [0.006, 0.007, I2, 0, 0, 0]
      motor: {inertia: 1.0e-4, ratio: 25}
