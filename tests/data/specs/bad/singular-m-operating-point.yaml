# expect: operating_points.side: the inertia matrix M is not positive definite
# Hostile/wrong spec (issue 11): M = diag(m, m cos(q2)^2) is singular at q2 = pi/2.
name: singular-m-operating-point
parameters:
  m: 1.0
plant:
  kind: matrices
  coordinates: [q1, q2]
  M: [[m, 0], [0, "m*cos(q2)**2"]]
  g: [0, 0]
operating_points:
  side: {coordinates: {q1: 0, q2: pi/2}}
