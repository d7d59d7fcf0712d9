# expect: controllers.lqr.design.bryson.max_states: unknown key
# Loader test: Bryson's rule takes max_state (singular) and max_input.
name: bryson-unknown-key
title: Double integrator (bryson-unknown-key)
source: "ctrlcheck test data"
plant:
  kind: linear
  states: [p, p_dot]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  lqr:
    kind: state_feedback
    design:
      bryson:
        max_states: {p: 1}
