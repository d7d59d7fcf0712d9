# expect: parameters.k: exponent
# Hostile/wrong spec (issue 11): 2**2**2**2**2**2 (an exponent tower); limit MAX_EXPONENT.
name: expr-exponent-tower
title: Pendulum (expr-exponent-tower)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
  k: "2**2**2**2**2**2"
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
