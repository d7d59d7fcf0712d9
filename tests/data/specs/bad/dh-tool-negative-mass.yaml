# expect: plant.tool.mass: must be >= 0
# Loader test: a tool payload with negative mass.
name: dh-tool-negative-mass
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  tool: {mass: -2, com: [0, 0, 0.1]}
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
