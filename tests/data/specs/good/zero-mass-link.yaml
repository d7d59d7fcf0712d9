# A link of zero mass with a rotational inertia is how published robot data lumps a link that
# only turns about its own axis (Corke's Puma 560 link 1, issue 17): valid while M stays
# positive definite (a zero mass that makes M singular is rejected: bad/zero-mass-parameter.yaml).
name: zero-mass-link
title: Chain (zero-mass-link)
source: "ctrlcheck test data"
plant:
  kind: serial_dh
  gravity: [9.81, 0, 0]
  joints:
    - name: q1
      type: revolute
      dh: {a: 0.5, alpha: 0, d: 0, offset: 0}
      mass: 0
      com: [-0.25, 0, 0]
      inertia: [0.01, 0.01, 0.02, 0, 0, 0]
