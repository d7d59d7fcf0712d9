# expect: parameters.sin: 'sin' is a function
# Hostile/wrong spec (issue 11): a parameter named like a function broke code generation.
name: name-parameter-sin
title: Pendulum (name-parameter-sin)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
  sin: 3
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
