# expect: plant.inputs: input name 'm'
# Hostile/wrong spec (issue 11): an input named like a parameter.
name: name-input-clash
title: Pendulum (name-input-clash)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: m}
