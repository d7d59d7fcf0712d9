# yaml-language-server: $schema=../ctrlcheck.schema.json
# The 3-DOF Cartesian robot of Pérez Méndez 2022, §2.7.2: three prismatic joints d1
# (vertical, along z0), d2 (along y0), d3 (along x0), DH table Tabla 2.4:
#   link  a  alpha   d   theta
#   1     0  -pi/2   d1  0
#   2     0  -pi/2   d2  -pi/2
#   3     0  0       d3  0
# giving f_R(d) = [d3, d2, d1] (eq. (2.65)), J = I (eq. (2.70)) and
#   M = diag(m1 + m2 + m3, m2 + m3, m3),  g = [(m1 + m2 + m3) g, 0, 0]
# (eqs. (2.78)-(2.86)): M and g are constant, so k_C1 = k_g = 0 and the PID
# region of Pérez Méndez 2022, §3.4 is the whole space.
# The masses, travel ranges, friction and force limits are ASSUMED (the thesis
# gives symbols only, Tabla 2.3). Each carriage is taken as a point mass at
# its frame origin (only the masses enter: the joints do not rotate).
#
# Misprints of §2.7.2 met here (not load-bearing): (2.55) writes l1 cos(0)
# and d2 in the translation column of H_0^1 where the DH row has a = 0 and
# d = d1 (the simplified (2.56) is right); (2.58) likewise has l1 and d1 for
# H_1^2 (right in (2.59)); (2.87) has + B ḋ inside the bracket where the model
# (2.86) needs − B ḋ.
name: cartesian-3dof
title: 3-DOF Cartesian robot (Pérez Méndez 2022, §2.7.2), assumed numbers
source: "Structure: Pérez Méndez 2022, §2.7.2, Tabla 2.4 and eqs. (2.54)-(2.87); masses, ranges, friction and force limits ASSUMED (the thesis gives none)"
references:
  - "G. Pérez Méndez, \"Algoritmos de control PID no lineal\", B.Eng. thesis (Mecatrónica), Benemérita Universidad Autónoma de Puebla, 2022, advisor F. Reyes Cortés, §2.7.2 (robot cartesiano de 3 gdl)."

parameters:
  m1: 3.0           # kg; ASSUMED: vertical carriage
  m2: 2.0           # kg; ASSUMED
  m3: 1.0           # kg; ASSUMED: tool carriage
  g0: 9.81

plant:
  kind: serial_dh
  gravity: [0, 0, -g0]          # z0 vertical, up: U = (m1 + m2 + m3) g d1, eq. (2.79)
  joints:
    - name: d1
      type: prismatic
      dh: {a: 0, alpha: -pi/2, theta: 0}
      mass: m1
      friction: {viscous: 5}            # N s/m, ASSUMED
      limits: {effort: 100, position: [0, 0.5]}   # N, m; ASSUMED travel 0.5 m
    - name: d2
      type: prismatic
      dh: {a: 0, alpha: -pi/2, theta: -pi/2}
      mass: m2
      friction: {viscous: 5}
      limits: {effort: 50, position: [0, 0.5]}
    - name: d3
      type: prismatic
      dh: {a: 0, alpha: 0, theta: 0}
      mass: m3
      friction: {viscous: 5}
      limits: {effort: 50, position: [0, 0.5]}

operating_points:
  home:
    coordinates: {d1: 0.1, d2: 0.1, d3: 0.1}
    description: near the lower corner of the work box (gravity held by the d1 force)

# Gains chosen for this spec (N/m, N s/m, N/(m s)); they satisfy the corrected
# conditions of Pérez Méndez 2022, §3.4.
controllers:
  pd: {kind: pd, Kp: [150, 200, 200], Kv: [60, 60, 40], sample_time: 0.0025}
  pid: {kind: pid, Kp: [150, 200, 200], Kv: [60, 60, 40], Ki: [50, 30, 20], sample_time: 0.0025}

# a 0.2 m move on every axis, from rest
task:
  initial: {d1: 0.1, d2: 0.1, d3: 0.1}
  target: {d1: 0.3, d2: 0.3, d3: 0.3}
  duration: 10
