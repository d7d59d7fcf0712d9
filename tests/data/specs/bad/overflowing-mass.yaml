# expect: plant.joints.0.mass: every number must be finite
# Hostile spec (issue 11): 1e300*1e300 overflows to inf when evaluated.
name: overflowing-mass
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: "1e300*1e300"
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
