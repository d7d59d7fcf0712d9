# yaml-language-server: $schema=../ctrlcheck.schema.json
# 2-DOF vertical planar arm of Pérez Méndez 2022, §2.7.3 ("robot antropomórfico de 2
# gdl"), with the numbers of the Pelican prototype of Kelly, Santibáñez &
# Loría (2005), Table 5.1. Pérez Méndez 2022 gives only symbols (Tabla 2.5); the
# Pelican has exactly this structure (two revolute joints, vertical plane,
# q = 0 hanging down) and the same notation (l_i, l_ci, m_i, I_i, b_i, f_ci).
#
# Frames: standard DH as in Tabla 2.6 (a_i = l_i, alpha_i = 0, theta_i = q_i).
# The thesis's d_i = beta_i (thickness of link + servo) only shifts the links
# along z and changes nothing in the planar dynamics, so d = 0 here.
# Pérez Méndez 2022 rotates the base by R_z(-pi/2) (eqs. (2.97)-(2.99)) so that q = 0
# hangs along -y0: x1 = l1 sin(q1), y1 = -l1 cos(q1) (eq. (2.100)). Here the
# base frame is left unrotated and gravity is put along +x0 instead
# (gravity: [g0, 0, 0] is the acceleration vector): the DH frame's x0 is the
# thesis's -y0 and its y0 is the thesis's x0. Same physics: the potential energy
# is U = -m1 g0 lc1 cos(q1) - m2 g0 (l1 cos(q1) + lc2 cos(q1 + q2)), i.e.
# eq. (2.114) up to a constant, and the resulting M, C, g are the ones of
# eqs. (2.125)-(2.126) (checked with sympy; the matrix form printed in
# (2.128) has a wrong Coriolis sign, see planar-2dof-arm-printed.yaml).
name: planar-2dof-arm
title: Pelican 2-DOF planar arm in a vertical plane (Pérez Méndez 2022, §2.7.3, parameters of Kelly et al. Table 5.1)
source: "Structure: Pérez Méndez 2022, §2.7.3, Tabla 2.6 and eqs. (2.100)-(2.101), (2.113)-(2.114), (2.125)-(2.126); numbers: Kelly, Santibáñez, Loría (2005), Table 5.1 (Pelican)"
references:
  - "R. Kelly, V. Santibáñez, A. Loría, \"Control of Robot Manipulators in Joint Space\", Springer, London, 2005, Table 5.1 (Pelican prototype)."
  - "G. Pérez Méndez, \"Algoritmos de control PID no lineal\", B.Eng. thesis (Mecatrónica), Benemérita Universidad Autónoma de Puebla, 2022, advisor F. Reyes Cortés, chapter 2, §2.7.3 \"Robot antropomórfico de 2 gdl\"."

parameters:
  # Kelly, Santibáñez & Loría (2005), Table 5.1
  l1: 0.26          # m, length of link 1
  l2: 0.26          # m, length of link 2
  lc1: 0.0983       # m, joint 1 to centre of mass of link 1
  lc2: 0.0229       # m, joint 2 to centre of mass of link 2
  m1: 6.5225        # kg
  m2: 2.0458        # kg
  I1: 0.1213        # kg m^2, link 1 inertia about its centre of mass, axis z
  I2: 0.0116        # kg m^2, link 2 inertia about its centre of mass, axis z
  g0: 9.81          # m/s^2
  # Friction (same source) is given per joint below: viscous b_i [N m s/rad],
  # Coulomb f_ci [N m]; Pérez Méndez 2022, eq. (2.125) writes it as
  # b_i q_i_dot + f_ci sign(q_i_dot) + [1 - |sign(q_i_dot)|] sat(tau_i; fbar_i).

plant:
  kind: serial_dh
  gravity: [g0, 0, 0]   # acceleration, base frame; "down" is +x0, so q = 0 hangs down
  joints:
    - name: q1
      type: revolute
      dh: {a: l1, alpha: 0, d: 0, offset: 0}
      mass: m1
      com: [lc1 - l1, 0, 0]   # frame 1 sits at the elbow; the centre of mass is lc1 from joint 1
      # Only Izz enters a planar arm whose joint axes are all parallel to z.
      # Ixx, Iyy are not given by the source; set equal to Izz so that the
      # tensor is physically realizable (triangle inequalities hold).
      inertia: [I1, I1, I1, 0, 0, 0]
      friction: {viscous: 2.288, coulomb: 7.17, static: 8.0}   # b1, fc1 of Table 5.1; static 8.0 N m ASSUMED (a bit above fc1; not in the source)
      limits: {effort: 150}   # N m, Table 5.1 (tau1_max)
    - name: q2
      type: revolute
      dh: {a: l2, alpha: 0, d: 0, offset: 0}
      mass: m2
      com: [lc2 - l2, 0, 0]
      inertia: [I2, I2, I2, 0, 0, 0]   # only Izz matters, as above
      friction: {viscous: 0.175, coulomb: 1.734, static: 2.0}   # b2, fc2 of Table 5.1; static 2.0 N m ASSUMED (a bit above fc2)
      limits: {effort: 15}    # N m, Table 5.1 (tau2_max)

operating_points:
  home:
    coordinates: {q1: 0, q2: 0}   # hanging straight down (stable); equilibrium with zero torque

# Set-point experiment in the style of Pérez Méndez 2022, chapter 4 (10 s runs, start
# at rest at q = 0, 45 and 90 degree targets).
task:
  initial: {q1: 0, q2: 0}
  target: {q1: 45 deg, q2: 90 deg}
  duration: 10

# PD, PID and hyperbolic PID (Pérez Méndez 2022, sec. 4.1, eqs. (3.43), (3.57)), all
# with gravity compensation + g(q). Gains in N m/rad, N m s/rad, N m/(rad s),
# chosen for this arm so that the corrected tuning conditions of Pérez Méndez 2022
# §3.4 hold (λmin{M} = 0.0109, λmax{M} = 0.3615, k_C1 = 0.0200 from
# `ctrlcheck bounds`) and the torque at the start of the step stays within the
# limits (joint 2: 8 * pi/2 = 12.6 N m < 15 N m). `ctrlcheck tune --method pid`
# proposes others (softer on joint 1: its margins use eigenvalues of the whole
# gain matrices).
controllers:
  pd: {kind: pd, Kp: [30, 8], Kv: [7, 1.5], sample_time: 0.0025}
  pid: {kind: pid, Kp: [30, 8], Kv: [7, 1.5], Ki: [0.8, 0.4], sample_time: 0.0025}
  # |Kp s(alpha q~)| < Kp: the proportional torque saturates at kp_i (12 + max|g2| = 12.5 < 15)
  pid_tanh: {kind: pid_tanh, Kp: [30, 12], Kv: [7, 1.5], Ki: [0.8, 0.4], alpha: 1.05*pi, sample_time: 0.0025}

verify:
  "pid.*.friction_model":
    expect: inconclusive
    note: "Table 5.1 has Coulomb friction (7.17 and 1.734 N m); Pérez Méndez 2022, §3.4 analyses viscous friction only, so convergence of the step is not proved with it"
  # what the friction outside the analysis does to the simulated 10 s step: the PD
  # stops where Kp q~ balances Coulomb friction, |q~_ss| = f_c/kp = 7.17/30 = 0.239 rad
  # and 1.734/8 = 0.217 rad; the integral of the PID (Ki limited by the corrected
  # (4.3) to about 1) builds the missing torque too slowly to settle within 10 s
  "simulate.*.settling_time.*":
    expect: fail
    note: "Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s"
  "simulate.*.steady_state_error.*":
    expect: fail
    note: "PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki <= ~1 by the corrected (4.3)) is still building up at t = 10 s"
  "pid.pid_tanh.kp_condition": {expect: inconclusive, note: "Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID"}
  "pid.pid_tanh.kv_condition": {expect: inconclusive, note: "Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID"}
  "pid.pid_tanh.lyapunov_decrease": {expect: inconclusive, note: "Θ of (3.66) has state-dependent entries and undefined symbols"}
  "pid.pid_tanh.task_in_region": {expect: inconclusive, note: "no region of attraction follows from Pérez Méndez 2022, §3.5.2"}
