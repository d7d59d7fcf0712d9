# expect: plant.joints.0.mass: must be > 0
# Hostile/wrong spec (issue 11): a massless link.
name: zero-mass-link
title: Chain (zero-mass-link)
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
