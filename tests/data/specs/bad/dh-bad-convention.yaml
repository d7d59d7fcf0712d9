# expect: plant.dh_convention: expected one of
# Loader test: a DH convention that does not exist.
name: dh-bad-convention
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  dh_convention: craig
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
