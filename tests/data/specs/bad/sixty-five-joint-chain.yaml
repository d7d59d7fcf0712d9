# expect: plant.joints: 65 joints
# Hostile spec (issue 11): a 65-joint chain evaluated numerically; limit MAX_CHAIN_JOINTS.
name: sixty-five-joint-chain
title: Chain (sixty-five-joint-chain)
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q2
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q3
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q4
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q5
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q6
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q7
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q8
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q9
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q10
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q11
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q12
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q13
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q14
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q15
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q16
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q17
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q18
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q19
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q20
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q21
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q22
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q23
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q24
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q25
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q26
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q27
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q28
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q29
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q30
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q31
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q32
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q33
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q34
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q35
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q36
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q37
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q38
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q39
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q40
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q41
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q42
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q43
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q44
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q45
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q46
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q47
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q48
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q49
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q50
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q51
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q52
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q53
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q54
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q55
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q56
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q57
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q58
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q59
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q60
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q61
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q62
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q63
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q64
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
    - name: q65
      type: revolute
      dh: {a: 0.1, alpha: 0, d: 0, offset: 0}
      mass: 1.0
      com: [-0.05, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
