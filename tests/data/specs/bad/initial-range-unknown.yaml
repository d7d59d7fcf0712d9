# expect: 22:19 task.initial_range.q2: is neither an independent coordinate nor its velocity
# Loader test: task.initial_range names coordinates (or their _dot velocities).
name: initial-range-unknown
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
  initial_range: {q2: [-0.1, 0.1]}
