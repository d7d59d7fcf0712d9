# expect: plant.joints.0.inertia: the principal moments
# Hostile/wrong spec (issue 11): Izz > Ixx + Iyy: no rigid body has this inertia.
name: inertia-triangle-inequality
title: Chain (inertia-triangle-inequality)
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.05, 0, 0, 0]
