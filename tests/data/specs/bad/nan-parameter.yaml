# expect: parameters.m: every number must be finite
# Hostile spec (issue 11): .nan as a parameter.
name: nan-parameter
parameters:
  m: .nan
plant: {kind: linear, states: [x], inputs: [u], A: [[0]], B: [[m]]}
