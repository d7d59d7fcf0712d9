name: puma560
title: Unimation Puma 560 (6 joints, standard DH, with drive trains)
source: >-
  P. Corke, Robotics Toolbox for Python, roboticstoolbox/models/DH/Puma560.py (standard DH,
  kinematic and dynamic parameters, armature inertia Jm, gear ratios G, motor friction B, Tc);
  after B. Armstrong, O. Khatib, J. Burdick, "The explicit dynamic model and inertial
  parameters of the PUMA 560 arm", IEEE ICRA 1986, pp. 510-518.
references:
  - >-
    B. Armstrong, O. Khatib, J. Burdick, "The explicit dynamic model and inertial parameters
    of the PUMA 560 arm", Proc. IEEE Int. Conf. Robotics and Automation, 1986, pp. 510-518.
  - >-
    P. Corke, B. Armstrong-Helouvry, "A search for consensus among model parameters reported
    for the PUMA 560 robot", Proc. IEEE ICRA, San Diego, 1994, pp. 1608-1613.
  - >-
    P. Corke, "Robotics, Vision and Control", 3rd ed., Springer, 2023; Robotics Toolbox for
    Python, models/DH/Puma560.py (the numbers below, copied row by row).
notes:
  - >-
    Link 1 has zero mass (Armstrong found no value; it does not enter tau1 once the inertia
    is taken about the link frame) but a rotational inertia Izz-like 0.35 kg m² about y1.
  - >-
    Motor-side Coulomb friction Tc is asymmetric in Corke's model ([Tc+, Tc-]); this spec
    uses the mean of the two magnitudes (the spec format has one symmetric Coulomb level).
  - >-
    Effort limits: Corke's model has none. The values below are peak joint torques commonly
    used for the Puma 560 in the control literature (97.6, 186.4, 89.4, 24.2, 20.1, 21.3 N m);
    treat them as approximate, not as a data sheet.
plant:
  kind: serial_dh
  gravity: [0, 0, -9.81]
  # Corke's parameters lump link inertias (link 1 is [0, 0.35, 0] about its COM; link 3's
  # principal moments 0.0125 + 0.066 < 0.086 are not those of one rigid body): kept as published
  lumped_inertia: true
  joints:
    - name: q1
      type: revolute
      dh: {d: 0.672, a: 0, alpha: pi/2}
      mass: 0
      com: [0, 0, 0]
      inertia: [0, 0.35, 0, 0, 0, 0]
      motor: {inertia: 200e-6, ratio: -62.6111, friction: {viscous: 1.48e-3, coulomb: 0.415}}
      limits: {position: [-160 deg, 160 deg], effort: 97.6}
    - name: q2
      type: revolute
      dh: {d: 0, a: 0.4318, alpha: 0}
      mass: 17.4
      com: [-0.3638, 0.006, 0.2275]
      inertia: [0.13, 0.524, 0.539, 0, 0, 0]
      motor: {inertia: 200e-6, ratio: 107.815, friction: {viscous: 0.817e-3, coulomb: 0.0985}}
      limits: {position: [-45 deg, 225 deg], effort: 186.4}
    - name: q3
      type: revolute
      dh: {d: 0.15005, a: 0.0203, alpha: -pi/2}
      mass: 4.8
      com: [-0.0203, -0.0141, 0.070]
      inertia: [0.066, 0.086, 0.0125, 0, 0, 0]
      motor: {inertia: 200e-6, ratio: -53.7063, friction: {viscous: 1.38e-3, coulomb: 0.1185}}
      limits: {position: [-225 deg, 45 deg], effort: 89.4}
    - name: q4
      type: revolute
      dh: {d: 0.4318, a: 0, alpha: pi/2}
      mass: 0.82
      com: [0, 0.019, 0]
      inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0]
      motor: {inertia: 33e-6, ratio: 76.0364, friction: {viscous: 71.2e-6, coulomb: 14.05e-3}}
      limits: {position: [-110 deg, 170 deg], effort: 24.2}
    - name: q5
      type: revolute
      dh: {d: 0, a: 0, alpha: -pi/2}
      mass: 0.34
      com: [0, 0, 0]
      inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0]
      motor: {inertia: 33e-6, ratio: 71.923, friction: {viscous: 82.6e-6, coulomb: 11.88e-3}}
      limits: {position: [-100 deg, 100 deg], effort: 20.1}
    - name: q6
      type: revolute
      dh: {d: 0, a: 0, alpha: 0}
      mass: 0.09
      com: [0, 0, 0.032]
      inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]
      motor: {inertia: 33e-6, ratio: 76.686, friction: {viscous: 36.7e-6, coulomb: 7.23e-3}}
      limits: {position: [-266 deg, 266 deg], effort: 21.3}
operating_points:
  ready:
    coordinates: {q1: 0, q2: pi/2, q3: -pi/2, q4: 0, q5: 0, q6: 0}
    description: Corke's qr, the arm pointing up; gravity held by the inputs
controllers:
  # PD + gravity compensation (Pérez Méndez 2022, sec. 4.1) and PID (eq. (3.43)); gains tuned with
  # `ctrlcheck tune SPEC --method pid --controller pd|pid --write` (searched model constants)
  pd: {kind: pd, Kp: [292.8, 658.526, 296.714, 108.76, 63.3747, 95.85], Kv: [32.2299, 72.4871, 32.6608, 11.9717, 6.97596, 10.5507], sample_time: 0.001}
  pid: {kind: pid, Kp: [63.3749, 63.3747, 63.3747, 63.3749, 63.3747, 63.3749], Kv: [7.54124, 7.54121, 7.54121, 7.54124, 7.54121, 7.54124], Ki: [0.150825, 0.150824, 0.150824, 0.150825, 0.150824, 0.150825], sample_time: 0.001}
task:
  initial: {q1: 0, q2: 0.785, q3: 3.1416, q4: 0, q5: 0.785, q6: 0}
  target: {q1: 0.3, q2: 0.6, q3: 2.9, q4: 0.2, q5: 0.5, q6: 0.2}
  duration: 5

verify:
  # The Pinocchio model has no symbolic form for the interval branch and bound; `ctrlcheck
  # bounds` certifies λmin{M} >= 0.1707 (smallest G²Jm, Weyl) and geometric upper bounds
  # (λmax{M} <= 34.9, k_C1 <= 112, k_g <= 274) that are 6-75 times the searched values
  # (5.55, 1.49, 47.7). With those pessimistic constants the PID conditions of Pérez Méndez
  # 2022, §3.4 cannot be met within the effort limits; with the searched ones they would be.
  "pid.pid.kv_condition": {expect: inconclusive, note: "fails with the certified k_C1 <= 112, passes with the searched 1.49"}
  "pid.pid.alpha_interval": {expect: inconclusive, note: "the interval (3.21) is empty with the certified constants, not with the searched ones"}
  "pid.pid.bound_matrix": {expect: inconclusive, note: "fails with the certified constants, passes with the searched ones"}
  "pid.pid.alpha_choice":
    expect: fail
    note: "no α lies in the interval (3.21) computed with the certified (conservative) constants: it is empty"
  "pid.*.friction_model":
    expect: inconclusive
    note: "the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) is outside Pérez Méndez 2022, §3.4, which analyses viscous friction only"
  "simulate.*.settling_time.*":
    expect: fail
    note: >-
      the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of
      the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions
      tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of
      Coulomb friction) is too small to remove that error within 5 s
  "simulate.*.steady_state_error.*":
    expect: fail
    note: >-
      as above: stick-slip friction holds the joints outside the 2 % band at the end of the run
  "lyapunov.pid.saturated*":
    expect: inconclusive
    note: >-
      the 18-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for
      (its cost grows like n^6); nothing is claimed, the exact and discrete certificates decide
      stability
