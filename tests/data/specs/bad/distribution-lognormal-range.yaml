# expect: 6:20 parameters.m1.range: a lognormal parameter needs a positive range
# Loader test: ln x must exist over the whole range.
name: distribution-lognormal-range
parameters:
  l1: 0.5
  m1: {value: 0.0, range: [-0.5, 1.5], distribution: {lognormal: [0.0, 0.2]}}
title: One-link pendulum (sweep fields)
source: "ctrlcheck test data"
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
