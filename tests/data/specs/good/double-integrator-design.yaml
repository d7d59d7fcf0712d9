# Two decoupled double integrators p'' = u1/m, r'' = u2/m with state-feedback
# controllers designed from requirements (Bryson's rule; damping and bandwidth), the
# test plant of tests/cli/test_tune_requirements.py: with diagonal Q and R every
# block's LQR gain has a closed form (Anderson & Moore, Optimal Control, 1990,
# sec. 2.4, the double integrator).
name: double-integrator-design
title: Two double integrators, state feedback from requirements
references:
  - "B. D. O. Anderson, J. B. Moore, Optimal Control: Linear Quadratic Methods, Prentice Hall, 1990."
parameters:
  m: 2.0
plant:
  kind: linear
  states: [p, r, p_dot, r_dot]
  inputs: [u1, u2]
  A:
    - [0, 0, 1, 0]
    - [0, 0, 0, 1]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
  B:
    - [0, 0]
    - [0, 0]
    - [1/m, 0]
    - [0, 1/m]
controllers:
  bryson:
    kind: state_feedback
    design: {method: lqr, bryson: {max_state: {p: 0.5, r: 0.25}, max_input: {u1: 4, u2: 2}}}
  placed:
    kind: state_feedback
    design: {method: place, place: {damping: 0.7, bandwidth: 3}}
