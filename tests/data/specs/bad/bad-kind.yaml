# expect: plant: unknown kind 'mjcf'
# Loader test: a plant kind the format does not know.
# Otherwise a valid spec: a 1-link pendulum hanging along +x0 (serial_dh).
name: bad-kind
title: One-link pendulum (bad-kind)
source: "ctrlcheck test data"
parameters:
  m1: 1.0
  l1: 0.5
plant:
  kind: mjcf
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: l1, alpha: 0, d: 0, offset: 0}
      mass: m1
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
