# expect: plant: the inertia matrix M is not positive definite at home
# Hostile/wrong spec (issue 11): a negative mass in a printed M.
name: negative-mass-matrix
parameters:
  m: -1.0
plant:
  kind: matrices
  coordinates: [q1]
  M: [[m]]
  g: [0]
