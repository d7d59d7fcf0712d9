# expect: plant.joints.0.motor.ratio: the gear ratio must be nonzero
# Loader test: a drive train with gear ratio 0.
name: dh-motor-zero-ratio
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
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
      motor: {inertia: 1.0e-4, ratio: 0}
