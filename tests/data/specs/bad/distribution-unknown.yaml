# expect: 6:39 parameters.m1.distribution
# Loader test: only uniform, normal and lognormal distributions exist.
name: distribution-unknown
parameters:
  l1: 0.5
  m1: {value: 1.0, range: [0.5, 1.5], distribution: gaussian}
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
