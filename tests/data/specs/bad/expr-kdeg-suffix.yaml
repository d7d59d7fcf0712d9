# expect: parameters.k2: undefined name 'kdeg'
# Hostile/wrong spec (issue 11): `k*kdeg` was read as k*k*pi/180 (the deg unit matched the end of a name); kdeg is not defined here.
name: expr-kdeg-suffix
title: Pendulum (expr-kdeg-suffix)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
  k: 2
  k2: "k*kdeg"
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
