# expect: plant: the inertia matrix M is not positive definite at home
# Hostile/wrong spec (issue 11): m = 0 makes M = 0 (no forward dynamics).
name: zero-mass-parameter
title: Pendulum (zero-mass-parameter)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "0*m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
