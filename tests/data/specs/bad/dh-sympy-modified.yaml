# expect: plant.backend: the sympy backend supports standard DH rows only
# Loader test: the sympy backend forced on a modified-DH chain.
name: dh-sympy-modified
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  dh_convention: modified
  backend: sympy
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
