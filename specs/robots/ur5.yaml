name: ur5
title: Universal Robots UR5 (6 joints) from its URDF
source: >-
  URDF robots/ur_description/urdf/ur5_robot.urdf of Gepetto/example-robot-data (BSD-3-Clause,
  see urdf/LICENSE.example-robot-data), upstream ros-industrial/universal_robot
  ur_description (BSD); committed unchanged as urdf/ur5_robot.urdf (meshes are not needed).
references:
  - >-
    Universal Robots, UR5 technical specifications (joint torques 150 N m base, shoulder and
    elbow, 28 N m wrists; joint speeds 180 deg/s), the values of the URDF's <limit> tags.
  - >-
    J. Carpentier et al., "The Pinocchio C++ library", IEEE/SICE SII, 2019 (URDF parser and
    rigid-body algorithms used for M, C, g and their derivatives).
notes:
  - >-
    Coordinates are the URDF joint names in Pinocchio's kinematic order. Effort, velocity
    and position limits come from the URDF; its <dynamics damping="0" friction="0"> gives no
    friction.
plant:
  kind: urdf
  file: urdf/ur5_robot.urdf
operating_points:
  home:
    coordinates: {shoulder_pan_joint: 0, shoulder_lift_joint: 0, elbow_joint: 0,
                  wrist_1_joint: 0, wrist_2_joint: 0, wrist_3_joint: 0}
    description: all joints at zero (arm stretched horizontally); gravity held by the inputs
controllers:
  # PD + gravity compensation (Pérez Méndez 2022, sec. 4.1) and PID (eq. (3.43)); gains tuned with
  # `ctrlcheck tune SPEC --method pid --controller pd|pid --write` (searched model constants)
  pd: {kind: pd, Kp: [450.0, 378.46, 595.739, 125.128, 126.0, 6.70097], Kv: [47.9989, 40.3681, 63.5441, 13.3466, 13.4397, 0.714754], sample_time: 0.001}
  pid: {kind: pid, Kp: [125.128, 125.128, 125.128, 125.128, 125.128, 125.128], Kv: [13.3359, 13.3359, 13.3359, 13.3359, 13.3359, 13.3359], Ki: [0.266717, 0.266717, 0.266717, 0.266717, 0.266717, 0.266717], sample_time: 0.001}
task:
  initial: {shoulder_pan_joint: 0, shoulder_lift_joint: -1.2, elbow_joint: 1.0,
            wrist_1_joint: 0, wrist_2_joint: 0, wrist_3_joint: 0}
  target: {shoulder_pan_joint: 0.3, shoulder_lift_joint: -1.0, elbow_joint: 1.2,
           wrist_1_joint: -0.2, wrist_2_joint: 0.2, wrist_3_joint: 0.2}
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
      the 18-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for
      (its cost grows like n^6; at 18-21 states it took 50-100 s per solve here and its candidate
      failed the numpy re-check); nothing is claimed, the exact and discrete certificates decide
      stability
