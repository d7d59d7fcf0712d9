# yaml-language-server: $schema=../ctrlcheck.schema.json
# The 2-DOF arm of Pérez Méndez 2022, §2.7.3 with M, C and g copied EXACTLY as printed
# in the matrix form of eq. (2.128), errors included, and the Pelican numbers
# of Kelly, Santibáñez & Loría (2005), Table 5.1. The correct model is
# planar-2dof-arm.yaml (serial_dh) and, as matrices,
# tests/data/specs/good/planar-2dof-arm-C-transposed.yaml shows the
# Christoffel C (transposed there on purpose).
#
# What is wrong with the printed C (checked with sympy), writing
# h = m2 l1 lc2 sin(q2):
#   printed  C = [[ 2 h q2_dot, -h q2_dot ],
#                 [   h q1_dot,     0     ]]
#   so C q_dot = [ +2 h q1_dot q2_dot - h q2_dot^2 ,  h q1_dot^2 ].
# * Sign: the scalar equation (2.125), obtained from (2.120) + (2.121), has
#   -2 h q1_dot q2_dot - h q2_dot^2 in tau_1; the matrix form (2.128) has
#   +2 h q1_dot q2_dot. The q2_dot^2 term and the tau_2 row (h q1_dot^2,
#   eq. (2.126)) agree. So (2.128) disagrees with (2.125) in the sign of the
#   Coriolis term, and (2.125) is the right one (it follows from the
#   Lagrangian (2.113)-(2.114)).
# * Not the Christoffel form even with the sign fixed: the Christoffel C is
#   [[-h q2_dot, -h (q1_dot + q2_dot)], [h q1_dot, 0]]. With the printed C,
#   M_dot - 2 C = [[-6 h q2_dot, h q2_dot], [-h q2_dot - 2 h q1_dot, 0]] is not
#   skew-symmetric (nonzero diagonal), so Property 2.7 (eq. (2.26)) and
#   eq. (2.27) M_dot = C + C^T both fail for it; the verifier should flag it.
# * M (2.128) and g (2.128) are right: they match (2.125)-(2.126) and the
#   serial_dh model.
# Other misprints in Pérez Méndez 2022, §2.7 (not affecting the matrices copied here):
# * (2.116): the potential enters the Lagrangian as
#   - m2 g [[l1 + lc2] + [l1 cos(q1) + lc2 cos(q1 + q2)]]; (2.114) has a minus
#   between the brackets, and (2.121)/(2.124) are derived from (2.114).
# * (2.106): l_c1^2 cos^2(q1) q1_dot (and the sin^2 term) lack the square on
#   q1_dot; (2.107) has it.
# * (2.102)-(2.103) are the velocities of the link ends (l1, l2) while (2.105)
#   and (2.109) use the centres of mass (lc1, lc2) under the same names v1, v2.
# * (2.111): the rotational term sums q_k_dot for k = 1..n; it is k = 1..i
#   (link i turns at q1_dot + ... + qi_dot), as (2.112) then uses.
# * (2.129): the state-space form omits g(q): it should be
#   M^-1 [tau - C q_dot - g(q) - B q_dot - ...], and its left side is written
#   d/dt [q_dot; q_ddot] for d/dt [q; q_dot]. (2.53), for the pendulum, has
#   the gravity term. The same slip is in (2.87) (+B d_dot instead of -B d_dot,
#   first block row empty).
# * §2.7.2: (2.55) prints d_2 where H_0^1 has d_1, and (2.58) prints d_1 where
#   H_1^2 has d_2 (the simplified (2.56), (2.59) are right); (2.60) writes
#   H_Tz0 for H_Tz2.
# Friction of (2.128) (B q_dot + F_c sign(q_dot) + static term) has no place in
# a `matrices` plant; see planar-2dof-arm.yaml for it.
name: planar-2dof-arm-printed
title: 2-DOF planar arm with M, C, g exactly as printed in Pérez Méndez 2022, eq. (2.128) (C is wrong)
source: "Pérez Méndez 2022, §2.7.3, eq. (2.128) (matrix form); numbers: Kelly, Santibáñez, Loría (2005), Table 5.1 (Pelican)"
references:
  - "G. Pérez Méndez, \"Algoritmos de control PID no lineal\", B.Eng. thesis (Mecatrónica), Benemérita Universidad Autónoma de Puebla, 2022, advisor F. Reyes Cortés, chapter 2, §2.7.3 \"Robot antropomórfico de 2 gdl\", eq. (2.128)."
  - "R. Kelly, V. Santibáñez, A. Loría, \"Control of Robot Manipulators in Joint Space\", Springer, London, 2005, Table 5.1 (Pelican prototype)."

parameters:
  l1: 0.26          # m
  l2: 0.26          # m (does not appear in M, C, g)
  lc1: 0.0983       # m
  lc2: 0.0229       # m
  m1: 6.5225        # kg
  m2: 2.0458        # kg
  I1: 0.1213        # kg m^2 (the thesis's script I_1)
  I2: 0.0116        # kg m^2
  g0: 9.81          # m/s^2 (the thesis's g)

plant:
  kind: matrices
  coordinates: [q1, q2]
  # eq. (2.128), first matrix (correct)
  M:
    - ["m1*lc1**2 + m2*l1**2 + m2*lc2**2 + 2*m2*l1*lc2*cos(q2) + I1 + I2", "m2*lc2**2 + m2*l1*lc2*cos(q2) + I2"]
    - ["m2*lc2**2 + m2*l1*lc2*cos(q2) + I2", "m2*lc2**2 + I2"]
  # eq. (2.128), second matrix, AS PRINTED (wrong sign of the Coriolis term,
  # not the Christoffel factorization: see the header)
  C:
    - ["2*m2*l1*lc2*sin(q2)*q2_dot", "-m2*l1*lc2*sin(q2)*q2_dot"]
    - ["m2*l1*lc2*sin(q2)*q1_dot", 0]
  # eq. (2.128), gravity vector (correct)
  g:
    - "g0*(lc1*m1*sin(q1) + m2*l1*sin(q1) + m2*lc2*sin(q1 + q2))"
    - "g0*lc2*m2*sin(q1 + q2)"
  inputs: {q1: tau1, q2: tau2}

actuators:
  q1: {kind: torque, effort: 150}   # N m, Kelly et al. Table 5.1
  q2: {kind: torque, effort: 15}    # N m

operating_points:
  home:
    coordinates: {q1: 0, q2: 0}     # hanging down

task:
  initial: {q1: 0, q2: 0}
  target: {q1: 45 deg, q2: 90 deg}
  duration: 10

# The audit's findings, documented: the printed C is not the Christoffel form and C q̇ has the
# wrong sign of the q̇1 q̇2 term (compare eq. (2.125)).
verify:
  "model.skew_symmetry":
    expect: fail
    note: "Pérez Méndez 2022, eq. (2.128): printed C makes Ṁ − 2C non-skew (diagonal −6 h q̇2)"
  "model.christoffel":
    expect: fail
    note: "printed C differs from the Christoffel matrix of the printed M"
  "model.coriolis_vector":
    expect: fail
    note: "printed C q̇ has +2h q̇1q̇2 where eq. (2.125) has −2h q̇1q̇2"
