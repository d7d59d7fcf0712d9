# expect: plant.constraints: constraints need `independent:`
# Loader test: holonomic constraints but no list of independent coordinates.
# Otherwise a valid spec: the five-bar linkage of Alvarado, Campa & Ollervides, sec. III-A alone
# (constraints of eq. (4), kinetic energy of the printed M(rho)).
name: constraints-without-independent
title: Five-bar linkage (constraints-without-independent)
source: "Alvarado, Campa & Ollervides, sec. III-A, eq. (4), Table I"
parameters:
  m: 0.127
  L: 0.127
  I: 8.74e-5
  Mpl: 0.300
plant:
  kind: lagrangian
  coordinates: [q1, q2, beta1, beta2, x, y]
  kinetic: >-
    (I + 5/4*m*L**2)*(q1_dot**2 + q2_dot**2)/2
    + (I + 1/4*m*L**2)*(beta1_dot**2 + beta2_dot**2)/2
    + 1/2*m*L**2*(cos(q1 - beta1)*q1_dot*beta1_dot + cos(q2 - beta2)*q2_dot*beta2_dot)
    + (m + Mpl)*(x_dot**2 + y_dot**2)/2
  constraints:
    - "L*cos(q1) + L*cos(beta1) - x"
    - "2*L + L*cos(q2) + L*cos(beta2) - x"
    - "L*sin(q1) + L*sin(beta1) - y"
    - "L*sin(q2) + L*sin(beta2) - y"
  home: {q1: 0, q2: pi/2, beta1: pi/2, beta2: pi, x: L, y: L}
  inputs: {q1: tau1, q2: tau2}
