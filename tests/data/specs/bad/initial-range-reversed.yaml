# expect: 22:40 task.initial_range.q1_dot: expected [lo, hi] with lo <= hi
# Loader test: an initial range [lo, hi] needs lo <= hi.
name: initial-range-reversed
parameters:
  l1: 0.5
  m1: 1.0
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
task:
  initial: {q1: 0.1}
  target: {q1: 0}
  initial_range: {q1: [-5 deg, 5 deg], q1_dot: [0.2, -0.2]}
