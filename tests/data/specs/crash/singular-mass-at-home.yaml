# CI-gate fixture (tests/cli/test_verify_ci.py): M(q) = m (l sin q1)^2 is singular at
# home q1 = 0 (the inertia about the axis vanishes there), so the dynamics cannot be
# solved for the accelerations at the operating point every check linearizes about.
# The run must report this spec's error and still run the other specs.
name: singular-mass-at-home
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [q1]
  kinetic: 0.5*m*(l*sin(q1))**2*q1_dot**2
  potential: m*g0*l*(1 - cos(q1))
  inputs: {q1: tau1}
controllers:
  pd: {kind: pd, Kp: [9], Kv: [1.5]}
