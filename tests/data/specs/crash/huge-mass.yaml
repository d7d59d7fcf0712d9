# CI-gate fixture: a mass of 1e308 (finite, but M, g and every product with it
# overflow to inf in double precision). The run must report this spec (as a failed
# or inconclusive check or as a bad spec) and still run the other specs.
name: huge-mass
parameters:
  m: 1e308
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [q1]
  kinetic: 0.5*m*l**2*q1_dot**2
  potential: m*g0*l*(1 - cos(q1))
  inputs: {q1: tau1}
controllers:
  pd: {kind: pd, Kp: [9], Kv: [1.5]}
