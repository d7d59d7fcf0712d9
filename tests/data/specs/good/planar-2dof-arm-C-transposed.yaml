# Loader test data: a VALID spec whose dynamics are wrong on purpose.
# The Pelican arm (Pérez Méndez 2022, §2.7.3; Kelly, Santibáñez, Loría 2005, Table 5.1)
# with the correct M and g and the transpose of the Christoffel C.
# With h = m2 l1 lc2 sin(q2) the Christoffel matrix is
#   C = [[-h q2_dot, -h (q1_dot + q2_dot)], [h q1_dot, 0]],
# and below is C^T = [[-h q2_dot, h q1_dot], [-h (q1_dot + q2_dot), 0]].
#
# Expected verifier outcome (checked with sympy):
# * M_dot - 2 C^T = [[0, -h (2 q1_dot + q2_dot)], [h (2 q1_dot + q2_dot), 0]]
#   IS skew-symmetric. This is not an accident of this arm: M_dot - 2 C is
#   skew iff M_dot = C + C^T, which is unchanged when C is replaced by C^T.
#   The skew-symmetry check (Pérez Méndez 2022 Property 2.7, eq. (2.26)) and the
#   power balance q_dot^T (M_dot/2 - C) q_dot = 0 therefore PASS for any
#   transposed Christoffel matrix and cannot catch this error.
# * What fails is consistency with M: C^T q_dot = [0, -h q1_dot (q1_dot + q2_dot)]
#   differs from the Christoffel vector C q_dot = [-h (2 q1_dot q2_dot + q2_dot^2), h q1_dot^2]
#   (e.g. at q2 = pi/2, q_dot = (1, 0): [0, -h] instead of [0, h]).
#   A check "C(q, q_dot) q_dot equals the Coriolis/centrifugal vector
#   derived from M" (sum_ij Gamma_kij q_i_dot q_j_dot) must flag it.
name: planar-2dof-arm-c-transposed   # names must match [a-z0-9-]+, so this one cannot equal the file stem (capital C, the file name the tests use)
title: Pelican 2-DOF arm, correct M and g, Christoffel C transposed (wrong on purpose)
source: "Kelly, Santibáñez, Loría (2005), Table 5.1; structure of Pérez Méndez 2022, §2.7.3 eqs. (2.125)-(2.126)"
references:
  - "R. Kelly, V. Santibáñez, A. Loría, \"Control of Robot Manipulators in Joint Space\", Springer, London, 2005, Table 5.1 (Pelican prototype)."

parameters:
  l1: 0.26
  lc1: 0.0983
  lc2: 0.0229
  m1: 6.5225
  m2: 2.0458
  I1: 0.1213
  I2: 0.0116
  g0: 9.81
  h0: "m2*l1*lc2"   # h = h0 sin(q2)

plant:
  kind: matrices
  coordinates: [q1, q2]
  M:
    - ["m1*lc1**2 + m2*l1**2 + m2*lc2**2 + 2*h0*cos(q2) + I1 + I2", "m2*lc2**2 + h0*cos(q2) + I2"]
    - ["m2*lc2**2 + h0*cos(q2) + I2", "m2*lc2**2 + I2"]
  C:                       # TRANSPOSE of the Christoffel C
    - ["-h0*sin(q2)*q2_dot",              "h0*sin(q2)*q1_dot"]
    - ["-h0*sin(q2)*(q1_dot + q2_dot)",   0]
  g:
    - "g0*((m1*lc1 + m2*l1)*sin(q1) + m2*lc2*sin(q1 + q2))"
    - "g0*m2*lc2*sin(q1 + q2)"
  inputs: {q1: tau1, q2: tau2}

operating_points:
  home:
    coordinates: {q1: 0, q2: 0}
