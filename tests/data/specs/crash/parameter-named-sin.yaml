# CI-gate fixture: a parameter named like a whitelisted function (sin). Either the
# loader rejects the name (a bad spec, exit 2, at this file's line) or the model uses
# it consistently; it must never crash the run.
name: parameter-named-sin
parameters:
  sin: 2.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [q1]
  kinetic: 0.5*sin*l**2*q1_dot**2
  potential: sin*g0*l*(1 - cos(q1))
  inputs: {q1: tau1}
controllers:
  pd: {kind: pd, Kp: [9], Kv: [1.5]}
