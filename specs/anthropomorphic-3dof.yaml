# yaml-language-server: $schema=../ctrlcheck.schema.json
# The 3-DOF anthropomorphic arm of Pérez Méndez 2022, chapter 4 (the BUAP direct-drive
# platform of Figura 4.1): a base joint about the vertical axis and a shoulder
# and an elbow moving in the vertical plane the base turns, aluminium 6061
# links of 0.45 m, direct-drive servomotors with the torque limits of
# Tabla 4.1 (base DM1050A 15 N m, shoulder DM1150A 50 N m, elbow DM1015B 4 N m).
#
# Frames (standard DH, Rz(q + offset) Tz(d) Tx(a) Rx(alpha)): joint 1 about
# z0 (vertical); alpha1 = pi/2 makes the shoulder axis z1 horizontal; the
# shoulder offset -pi/2 makes q2 = 0 hang straight down, like the 2-DOF arm of
# §2.7.3 (q = 0 "hanging" is the thesis's convention: the experiments start at
# q = 0 with zero torque on the base, Tabla 4.2 ff.). q3 is the elbow angle
# relative to link 2. With these frames
#   U = −m2 g lc2 cos q2 − m3 g (l2 cos q2 + lc3 cos(q2 + q3)) + const,
#   g(q) = [0, g((m2 lc2 + m3 l2) sin q2 + m3 lc3 sin(q2 + q3)), g m3 lc3 sin(q2 + q3)].
#
# The masses, centres of mass and inertias are NOT published. They are ASSUMED,
# chosen so that g(q_d) at q_d = [45, 45, 90] deg reproduces the steady-state
# torques the thesis measured with all three controllers (sec. 4.2-4.4:
# τ_ss = [0, 12.5301, 0.7267] N m (PD), [0, 12.5341, 0.7245] (PID),
# [0, 12.5331, 0.7251] (hyperbolic PID)): m3 lc3 = 0.7267 / (g sin 135°) =
# 0.10476 kg m and m2 lc2 + m3 l2 = 1.7015 kg m. Link 2 carries the elbow motor
# (hence its centre of mass near the elbow); link 3 is a bare bar with a light
# tool. The base's inertia about the vertical axis is a guess for the rotating
# shoulder assembly. Friction is left out, as in the thesis's design (it
# attributes its steady-state errors to unmodelled static friction, sec. 4.2).
name: anthropomorphic-3dof
title: Anthropomorphic 3-DOF direct-drive arm (Pérez Méndez 2022, ch. 4), Tabla 4.2 gains
source: "Pérez Méndez 2022, ch. 4: 0.45 m links, torque limits of Tabla 4.1, gains of Tabla 4.2, task of sec. 4.1; masses, centres of mass and inertias ASSUMED (not published), fitted to the measured steady-state torques of sec. 4.2-4.4"
references:
  - "G. Pérez Méndez, \"Algoritmos de control PID no lineal\", B.Eng. thesis (Mecatrónica), Benemérita Universidad Autónoma de Puebla, 2022, advisor F. Reyes Cortés, ch. 4, Tablas 4.1-4.2, sec. 4.1-4.4."
  - "R. Kelly, V. Santibáñez, A. Loría, \"Control of Robot Manipulators in Joint Space\", Springer, 2005, ch. 13 (PID tuning)."

parameters:
  l1: 0.45          # m; base column height (0.45 m links, sec. 4.1); does not enter the dynamics
  l2: 0.45          # m; shoulder-elbow link, sec. 4.1
  l3: 0.45          # m; elbow-tool link, sec. 4.1
  m1: 6.0           # kg; ASSUMED: rotating base with the shoulder motor
  I1: 0.25          # kg m^2; ASSUMED: base inertia about the vertical axis
  m2: 4.0           # kg; ASSUMED: bar plus elbow motor
  lc2: 0.369        # m; ASSUMED, so that m2 lc2 + m3 l2 = 1.7015 kg m (sec. 4.2-4.4 torques)
  I2: 0.035         # kg m^2; ASSUMED, about the centre of mass
  m3: 0.5           # kg; ASSUMED
  lc3: 0.2095       # m; ASSUMED, so that m3 lc3 = 0.10476 kg m (sec. 4.2-4.4 torques)
  I3: 0.0085        # kg m^2; ASSUMED: bar of 0.45 m, 0.5 kg about its centre
  g0: 9.81

plant:
  kind: serial_dh
  gravity: [0, 0, -g0]          # z0 vertical, up
  joints:
    - name: q1                  # base
      type: revolute
      dh: {a: 0, alpha: pi/2, d: l1, offset: 0}
      mass: m1
      com: [0, -0.2, 0]         # on the vertical axis (frame 1's y1 is z0), below the shoulder
      inertia: [I1, I1, I1, 0, 0, 0]   # only the vertical-axis moment (Iyy in frame 1) matters
      limits: {effort: 15}      # N m, DM1050A, Tabla 4.1
    - name: q2                  # shoulder
      type: revolute
      dh: {a: l2, alpha: 0, d: 0, offset: -pi/2}
      mass: m2
      com: [lc2 - l2, 0, 0]
      inertia: [0.002, I2, I2, 0, 0, 0]   # slender along x2
      limits: {effort: 50}      # N m, DM1150A, Tabla 4.1
    - name: q3                  # elbow
      type: revolute
      dh: {a: l3, alpha: 0, d: 0, offset: 0}
      mass: m3
      com: [lc3 - l3, 0, 0]
      inertia: [0.0005, I3, I3, 0, 0, 0]
      limits: {effort: 4}       # N m, DM1015B, Tabla 4.1

operating_points:
  home:
    coordinates: {q1: 0, q2: 0, q3: 0}   # hanging down: an equilibrium with zero torque

# Tabla 4.2: kp_i, kv_i = c_i kp_i, ki_i = 0.02 kv_i, alpha = 1.05 pi, with the
# sample time h = 0.0025 s of sec. 4.1 (gains in N m/rad, N m s/rad, N m/(rad s)).
controllers:
  pd:
    kind: pd
    Kp: [15, 50, 4]
    Kv: [0.76*15, 0.4*50, 0.31*4]
    sample_time: 0.0025
  pid:
    kind: pid
    Kp: [15, 50, 4]
    Kv: [0.76*15, 0.4*50, 0.31*4]
    Ki: [0.02*0.76*15, 0.02*0.4*50, 0.02*0.31*4]
    sample_time: 0.0025
  pid_tanh:
    kind: pid_tanh
    Kp: [15, 50, 4]
    Kv: [0.76*15, 0.4*50, 0.31*4]
    Ki: [0.02*0.76*15, 0.02*0.4*50, 0.02*0.31*4]
    alpha: 1.05*pi
    sample_time: 0.0025

# sec. 4.1: from q = 0 at rest to q_d = [45, 45, 90] deg, 10 s runs
task:
  initial: {q1: 0, q2: 0, q3: 0}
  target: {q1: 45 deg, q2: 45 deg, q3: 90 deg}
  duration: 10

# What the corrected conditions of Pérez Méndez 2022, §3.4 say about the thesis's own
# gains (with the assumed masses above; `ctrlcheck verify` re-derives each):
verify:
  "pid.pd.initial_torque":
    expect: fail
    note: "at t = 0 the elbow is asked kp3 * 90 deg = 4 * pi/2 = 6.28 N m, above its 4 N m limit (Tabla 4.1): the linear PD starts saturated"
  "pid.pid.initial_torque":
    expect: fail
    note: "same 6.28 N m > 4 N m at the elbow (the integral term starts at 0)"
  "pid.pid.kv_condition":
    expect: fail
    note: "(4.3) with its inequality corrected needs λmin{Kv} > λmax{Ki}/λmin{Kp} · λ²max{M}/λmin{M} = 0.4/4 · 1.056²/0.0227 = 4.9; Tabla 4.2 gives λmin{Kv} = 0.31 * 4 = 1.24"
  "pid.pid.alpha_interval":
    expect: fail
    note: "(3.21) is empty (equivalent to (3.30) = the corrected (4.3))"
  "pid.pid.alpha_choice":
    expect: fail
    note: "no α lies in the empty interval (3.21)"
  "pid.pid.bound_matrix":
    expect: fail
    note: "the lower-bound matrix (3.27) is indefinite for every α outside (3.21)"
  # pid.pid.task_in_region passes: completing the square in V (3.20) shows V > 0 for
  # λmax{Ki}/λmin{Kp} < α < λmin{Kv}/λmax{M}, a wider interval than (3.21), and the
  # step starts inside a level set of V within ‖q̃‖ < η_α: the Table 4.2 PID step is
  # certified to converge even though the thesis's own sufficient condition fails.
  # the simulated step agrees: the elbow command exceeds its limit
  "simulate.pd.peak_command.tau_q3":
    expect: fail
    note: "the largest elbow command is the one at t = 0, 4 * pi/2 = 6.28 N m > 4 N m (Tabla 4.1)"
  "simulate.pid.peak_command.tau_q3":
    expect: fail
    note: "6.28 N m at t = 0, as for the PD"
  "simulate.pid_tanh.peak_command.tau_q3":
    expect: fail
    note: "|kp3 s(alpha q~3)| < kp3 = 4 N m, but the damping term Kv s(alpha q_dot) (up to kv3 = 1.24 N m) and the integral add to it during the transient"
  "pid.pid_tanh.kp_condition": {expect: inconclusive, note: "Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID"}
  "pid.pid_tanh.kv_condition": {expect: inconclusive, note: "Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID"}
  "pid.pid_tanh.lyapunov_decrease": {expect: inconclusive, note: "Θ of (3.66) has state-dependent entries and undefined symbols"}
  "pid.pid_tanh.task_in_region": {expect: inconclusive, note: "no region of attraction follows from Pérez Méndez 2022, §3.5.2"}
