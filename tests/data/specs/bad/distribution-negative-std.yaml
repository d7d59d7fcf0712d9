# expect: 6:68 parameters.m1.distribution.normal.1: the std must be > 0
# Loader test: a truncated normal needs a positive standard deviation (ctrlcheck sweep).
name: distribution-negative-std
parameters:
  l1: 0.5
  m1: {value: 1.0, range: [0.5, 1.5], distribution: {normal: [1.0, -0.1]}}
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
