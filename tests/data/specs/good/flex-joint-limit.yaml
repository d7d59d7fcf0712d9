# A flexible joint: motor inertia Jm and load inertia Jl coupled by a torsion spring k, one
# torque input on the motor with a 1 N m limit (the linear elastic-joint model of Spong,
# 1987, without gravity). LQR weights that ask for a fast load response command more than
# the limit at t = 0: the fixture of tests/cli/test_tune_verify.py (tune = verify).
name: flex-joint-limit
title: Flexible joint against a 1 N m torque limit
references:
  - "M. W. Spong, \"Modeling and control of elastic joint robots\", ASME J. Dyn. Syst. Meas. Control 109 (1987) 310-319."
parameters:
  Jm: 0.01
  Jl: 0.02
  k: 5.0
  b: 0.02
plant:
  kind: lagrangian
  coordinates: [qm, ql]
  kinetic: 0.5*Jm*qm_dot**2 + 0.5*Jl*ql_dot**2
  potential: 0.5*k*(qm - ql)**2
  inputs: {qm: tau}
  friction: {qm: {viscous: b}, ql: {viscous: b}}
  limits: {qm: {effort: 1}}
operating_points:
  home:
    coordinates: {qm: 0, ql: 0}
task:
  initial: {qm: 30 deg, ql: 30 deg}
  target: {qm: 0, ql: 0}
  duration: 4
