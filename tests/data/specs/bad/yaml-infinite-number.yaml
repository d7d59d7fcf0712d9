# expect: verify.lyapunov.options.horizon: every number must be finite
# Hostile spec (issue 11): 1.0e+999 overflows to inf.
name: yaml-infinite-number
plant: {kind: linear, states: [x], inputs: [u], A: [[0]], B: [[1]]}
verify:
  lyapunov:
    options: {horizon: 1.0e+999}
