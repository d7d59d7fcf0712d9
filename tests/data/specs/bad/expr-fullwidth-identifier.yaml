# expect: plant.kinetic: non-ASCII character
# Hostile/wrong spec (issue 11): full-width ｍ, which Python would fold into m (NFKC).
name: expr-fullwidth-identifier
title: Pendulum (expr-fullwidth-identifier)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "ｍ*l**2*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
