# The pendulum of Pérez Méndez 2022, §2.7.1: one aluminium 6061 link on a direct-drive
# servomotor, moving in a vertical plane, q = 0 hanging down (Figura 2.1).
# Model, eqs. (2.42)-(2.52):
#   K = ½ (m lc² + I_r) q̇²,   U = m g lc (1 − cos q),
#   τ = (m lc² + I_r) q̈ + m g lc sin q + b q̇ + f_c sign(q̇) + f_e [1 − |sign(q̇)|]
# The seed gives only symbols (Tabla 2.1). The numbers below are ASSUMED: a
# 0.45 m aluminium bar (the link length of the chapter 4 platform) on a
# direct-drive motor of the size of the chapter 4 base motor (15 N m).
# Coulomb and static friction (f_c, f_e) are left out: the PID analysis of
# Pérez Méndez 2022, §3.4 covers the viscous term b q̇ only, and there is no number for
# them anyway.
#
# Misprints of §2.7.1 met while writing this (not load-bearing): (2.37) is not
# a Jacobian (the "singularities" of (2.38) at q = ±nπ/2 are artefacts of
# writing the 2-vector v as a diagonal matrix times [q̇, q̇]); (2.50) writes
# sin(q) for sin(q1).
name: roa-pendulum
title: Direct-drive pendulum (Pérez Méndez 2022, §2.7.1), assumed numbers
source: "Structure: Pérez Méndez 2022, §2.7.1, eqs. (2.42)-(2.53); numbers ASSUMED (the seed gives none): m, lc, I_r, b, effort limit"
references:
  - "G. Pérez Méndez, \"Algoritmos de control PID no lineal\", B.Eng. thesis (Mecatrónica), Benemérita Universidad Autónoma de Puebla, 2022, advisor F. Reyes Cortés, §2.7.1 (péndulo)."
  - "R. Kelly, V. Santibáñez, A. Loría, \"Control of Robot Manipulators in Joint Space\", Springer, 2005, ch. 13 (PID tuning)."

parameters:
  m: {value: 1.2, range: [1.0, 1.4], unit: kg, note: "ASSUMED: 0.45 m aluminium bar plus hub"}
  lc: {value: 0.2, unit: m, range: [0.18, 0.22], note: "ASSUMED: centre of mass near mid-length"}
  Ir: {value: 0.012, unit: kg m^2, range: [0.008, 0.016], note: "ASSUMED: link about its COM plus rotor"}
  b: {value: 0.05, unit: N m s/rad, range: [0.0, 0.1], note: "ASSUMED viscous friction"}
  g0: 9.81

plant:
  kind: lagrangian
  coordinates: [q1]
  kinetic: 0.5*(m*lc**2 + Ir)*q1_dot**2          # eq. (2.42)
  potential: m*g0*lc*(1 - cos(q1))               # eq. (2.44)
  inputs: {q1: tau1}
  friction: {q1: {viscous: b}}
  limits: {q1: {effort: 15}}                     # N m, ASSUMED (size of the DM1050A of Tabla 4.1)

operating_points:
  home:
    coordinates: {q1: 0}

# Gains chosen for this spec; they satisfy the corrected conditions of
# Pérez Méndez 2022, §3.4 (see `ctrlcheck verify specs/pendulum-1dof.yaml`).
controllers:
  pd: {kind: pd, Kp: [9], Kv: [1.5], sample_time: 0.0025}
  pid: {kind: pid, Kp: [9], Kv: [1.5], Ki: [2], sample_time: 0.0025}
  # the same PID without g(q) in τ: the case Kelly et al. (ch. 13) analyse, in
  # which k_g = m g lc enters the conditions (λmin{Kp} > k_g)
  pid_no_gravity: {kind: pid, Kp: [9], Kv: [1.5], Ki: [2], gravity_compensation: false, sample_time: 0.0025}

# a 90 degree step from rest, 10 s (the protocol of Pérez Méndez 2022, ch. 4)
task:
  initial: {q1: 0}
  target: {q1: 90 deg}
  duration: 10

# region-of-attraction certificate of the PD + g loop (ctrlcheck roa; docs/roa.md)
verify:
  roa.pd.certified:
    options: {time_budget: 600, search_box: {q1_dot: 40}, min_extent: {e_q1: 1.5707963}}
  roa.pd.simulated: {}
