name: panda
title: Franka Emika Panda (7 joints) from its URDF, fingers locked
source: >-
  URDF robots/panda_description/urdf/panda.urdf of Gepetto/example-robot-data (Apache-2.0,
  see urdf/LICENSE.panda), upstream frankaemika/franka_ros franka_description; committed
  unchanged as urdf/panda.urdf (meshes are not needed).
references:
  - >-
    Franka Emika, Panda datasheet (joint torque limits 87 N m for joints 1-4 and 12 N m for
    5-7; the values of the URDF's <limit> tags).
  - >-
    J. Carpentier et al., "The Pinocchio C++ library", IEEE/SICE SII, 2019 (URDF parser and
    rigid-body algorithms used for M, C, g and their derivatives).
notes:
  - >-
    The two prismatic finger joints are locked at 0 (`joints:` keeps the seven arm joints);
    their masses stay on the hand. Damping 0.003 N m s/rad per joint comes from the URDF.
plant:
  kind: urdf
  file: urdf/panda.urdf
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6,
           panda_joint7]
  locked: {panda_finger_joint1: 0, panda_finger_joint2: 0}
operating_points:
  ready:
    coordinates: {panda_joint1: 0, panda_joint2: -0.785, panda_joint3: 0, panda_joint4: -2.356,
                  panda_joint5: 0, panda_joint6: 1.571, panda_joint7: 0.785}
    description: Franka's "ready" pose; gravity held by the inputs
controllers:
  # PD + gravity compensation (Pérez Méndez 2022, sec. 4.1) tuned with `ctrlcheck tune SPEC
  # --method pid --controller pd --objective margins --write` (searched model constants); the PID
  # (eq. (3.43)) is that PD with Ki = 0.1 Kp. The conditions tuner gave equal gains on every
  # joint (Kp 34.6, Kv 17.6) that ignore the 1 ms sample time: on joint 7 (M77 = 0.0067 kg m²)
  # Kv h / M77 = 2.6 > 2 made the sampled loop unstable (ρ(A_d) = 1.74), so they were replaced.
  pd: {kind: pd, Kp: [261.0, 76.2118, 242.176, 155.579, 39.171, 34.6381, 2.11164], Kv: [30.7166, 8.96921, 28.5013, 18.3097, 4.60996, 4.07649, 0.248515], sample_time: 0.001}
  pid: {kind: pid, Kp: [261.0, 76.2118, 242.176, 155.579, 39.171, 34.6381, 2.11164], Kv: [30.7166, 8.96921, 28.5013, 18.3097, 4.60996, 4.07649, 0.248515], Ki: [26.1, 7.62118, 24.2176, 15.5579, 3.9171, 3.46381, 0.211164], sample_time: 0.001}
task:
  initial: {panda_joint1: 0, panda_joint2: -0.785, panda_joint3: 0, panda_joint4: -2.356,
            panda_joint5: 0, panda_joint6: 1.571, panda_joint7: 0.785}
  target: {panda_joint1: 0.3, panda_joint2: -0.5, panda_joint3: 0.2, panda_joint4: -2.0,
           panda_joint5: 0.2, panda_joint6: 1.8, panda_joint7: 0.5}
  duration: 5

verify:
  # Numeric (Pinocchio) model: the constants of Pérez Méndez 2022, §2.6 are searched, not certified
  # (ctrlcheck bounds), so the PID conditions that need them cannot be decided.
  "pid.pid.kp_condition": {expect: inconclusive, note: "needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant"}
  "pid.pid.kv_condition": {expect: inconclusive, note: "needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant"}
  "pid.pid.alpha_interval": {expect: inconclusive, note: "needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant"}
  "pid.pid.alpha_choice": {expect: inconclusive, note: "needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant"}
  "pid.pid.bound_matrix": {expect: inconclusive, note: "needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant"}
  "pid.pid.region_radius": {expect: inconclusive, note: "needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant"}
  "pid.pid.task_in_region": {expect: inconclusive, note: "needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant"}
  "lyapunov.pid.saturated":
    expect: inconclusive
    note: >-
      the 21-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for
      (its cost grows like n^6; at 18-21 states it took 50-100 s per solve here and its candidate
      failed the numpy re-check); nothing is claimed, the exact and discrete certificates decide
      stability
