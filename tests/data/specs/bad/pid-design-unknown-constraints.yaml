# expect: controllers.pd.design.constraints: expected one of certified or local
# Loader test: the provenance of a tuned PD names its constraints certified or local.
name: pid-design-unknown-constraints
title: One-link pendulum (pid-design-unknown-constraints)
source: "ctrlcheck test data"
parameters:
  m1: 1.0
  l1: 0.5
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: l1, alpha: 0, d: 0, offset: 0}
      mass: m1
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
controllers:
  pd:
    kind: pd
    Kp: [10]
    Kv: [1]
    design: {method: performance, objective: settling, constraints: global}
