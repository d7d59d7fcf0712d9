# expect: controllers.placed.design.place.bandwidth: required field is missing
# Loader test: a pole requirement needs both the damping and the bandwidth.
name: place-missing-bandwidth
title: Double integrator (place-missing-bandwidth)
source: "ctrlcheck test data"
plant:
  kind: linear
  states: [p, p_dot]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  placed:
    kind: state_feedback
    design:
      method: place
      place: {damping: 0.7}
