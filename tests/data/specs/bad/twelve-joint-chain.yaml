# expect: plant.joints: 12 joints
# Hostile/wrong spec (issue 11): a 12-joint chain derived symbolically (grows ~8x per joint); limit MAX_SERIAL_JOINTS.
name: twelve-joint-chain
title: Chain (twelve-joint-chain)
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  backend: sympy
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q2
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q3
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q4
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q5
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q6
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q7
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q8
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q9
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q10
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q11
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q12
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
