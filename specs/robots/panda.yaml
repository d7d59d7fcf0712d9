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
  # PD + gravity compensation (Pérez Méndez 2022, sec. 4.1) and PID (eq. (3.43)); gains tuned with
  # `ctrlcheck tune SPEC --method pid --controller pd|pid --write` (searched model constants)
  pd: {kind: pd, Kp: [261.0, 76.2118, 242.176, 155.579, 39.171, 34.6381, 2.11164], Kv: [30.7166, 8.96921, 28.5013, 18.3097, 4.60996, 4.07649, 0.248515], sample_time: 0.001}
  pid: {kind: pid, Kp: [34.6381, 34.6382, 34.6381, 34.6384, 34.6381, 34.6381, 34.6384], Kv: [17.582, 17.582, 17.582, 17.5822, 17.582, 17.582, 17.5822], Ki: [0.351641, 0.351641, 0.351641, 0.351644, 0.351641, 0.351641, 0.351644], sample_time: 0.001}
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
  "lyapunov.pid.discrete":
    expect: fail
    note: >-
      `tune --method pid` (Pérez Méndez 2022, §3.4 conditions, continuous time) gives equal gains on
      every joint and ignores the 1 ms sample time; on joint 7 (M77 = 0.0067 kg m² at the target)
      Kv h / M77 = 17.58 · 0.001 / 0.0067 = 2.6 > 2, so the sampled loop is unstable
      (ρ(A_d) = 1.74). A faster sampling or a smaller wrist Kv fixes it; kept as tuned to show it.
