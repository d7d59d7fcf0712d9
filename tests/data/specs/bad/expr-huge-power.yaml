# expect: parameters.k: 
# Hostile/wrong spec (issue 11): (1e10)**40 = 10^400; limit MAX_POWER_DIGITS.
name: expr-huge-power
title: Pendulum (expr-huge-power)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
  k: "10000000000**40"
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
