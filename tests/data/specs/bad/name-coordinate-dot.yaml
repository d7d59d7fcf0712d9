# expect: plant.coordinates.1: coordinate 'th_dot' has the name of the velocity
# Hostile/wrong spec (issue 11): a coordinate named th_dot aliased the velocity of th.
name: name-coordinate-dot
title: Pendulum (name-coordinate-dot)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [th, th_dot]
  kinetic: "m*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
