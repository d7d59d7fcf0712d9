# expect: parameters.th_dot: parameter 'th_dot' has the name of the velocity
# Hostile/wrong spec (issue 11): a parameter named like a velocity is shadowed in the kinetic energy.
name: name-parameter-dot
title: Pendulum (name-parameter-dot)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
  th_dot: 2
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
