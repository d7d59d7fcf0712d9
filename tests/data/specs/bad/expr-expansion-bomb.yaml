# expect: plant.kinetic: 
# Hostile/wrong spec (issue 11): a 60-byte kinetic energy that expands to millions of terms; limit MAX_EXPANDED_TERMS.
name: expr-expansion-bomb
title: Pendulum (expr-expansion-bomb)
source: "ctrlcheck test data"
parameters:
  m: 1.0
  l: 0.5
  g0: 9.81
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: "(m + l + g0 + th + m*l + l*g0 + g0*m + 1)**40*th_dot**2/2"
  potential: "-m*g0*l*cos(th)"
  inputs: {th: tau}
