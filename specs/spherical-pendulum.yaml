# yaml-language-server: $schema=../ctrlcheck.schema.json
# Spherical inverted pendulum on a five-bar mechanism (Alvarado, Campa & Ollervides).
#
# Alvarado, Campa & Ollervides, "Modelado y Control de un Mecanismo Tipo
# Péndulo Invertido Esférico" (Instituto Tecnológico de La Laguna). The rig is a
# copy of Quanser's "2DOF Inverted Pendulum": a horizontal five-bar linkage,
# driven at q1 and q2 by two geared DC motors, carries a platform (x, y) on
# which a rod hangs from a universal joint (delta, eps). Four degrees of
# freedom: q1, q2 (or x, y) and delta, eps.
#
# The whole nonlinear model is written here as one Lagrangian on eight
# coordinates, tied together by the four loop-closure constraints of eq. (4).
# The paper never writes that combined model: it models the five-bar (III-A)
# and the pendulum (III-B) apart, linearizes each (IV-A, IV-B) and glues the
# linear models by Newton's law (IV-C). The paper's decoupled linear model as
# printed is in spherical-pendulum-paper-linear.yaml.
#
# Misprints and inconsistencies found in Alvarado, Campa & Ollervides, checked with sympy (the
# ones that touch what is written here are repeated beside it below):
#   * eq. (5): the q1 and q2 rows of D(rho) print +L sin(q1) and +L sin(q2);
#     d(gamma_1)/dq1 = -L sin(q1) and d(gamma_2)/dq2 = -L sin(q2) by
#     differentiating eq. (4). With the printed D the stated identity
#     R^T D^T = 0 fails (entries 2 L sin(q1), 2 L sin(q2)); with the
#     corrected D it holds. R(rho) below eq. (6) is correct.
#   * eq. (14): the left-hand side lists beta1_dot, beta2_dot where the
#     accelerations beta1_ddot, beta2_ddot are meant (the rest of the vector
#     is accelerations). The matrix itself equals R(rho*) and is correct.
#   * eq. (11): a = r Ka / (Ra [2 I + L^2 (M + 5/2 m)]) is r Ka / (Ra Mbar_11)
#     with no motor inertia, although eq. (10) adds J = r^2 Jm. With the
#     printed Jm, r^2 Jm = 11.76 kg m^2 against Mbar_11 = 0.0101 kg m^2, so
#     a = 23.2 as printed but 0.0200 with J (a factor of about 1160).
#   * sec. III-C: Jm = 0.0027 kg m^2 cannot be the rotor of a 22 mm motor
#     (a solid steel cylinder 22 mm across and 24 mm long has about
#     4e-6 kg m^2). Ka = 6.92 mNm/A and Ra = 1.94 ohm look like catalogue
#     values of the 2224U006SR; Jm looks like a unit slip. Kept as printed.
#   * sec. III-A: M55 = M66 = m + M. With the centre of mass of every link at
#     mid-link (stated in sec. II) the distal links' mass is already in
#     M11..M44, so the extra m counts one link mass again at the platform.
#     Kept as printed, because eq. (11) (the 5/2 m in a) is built on it.
#   * sec. IV-B: the y-subsystem prints b and c in the eps_dot column instead
#     of the eps column; see spherical-pendulum-paper-linear.yaml.
#   * sec. IV-C: F_x = (M + mp) x_ddot is Newton's law for the pendulum's
#     total mass, but the pendulum model (III-B) then gives
#     x_ddot = F_x/M - (mp g/M) delta, not the x_ddot that produced F_x. Not a
#     misprint, but the glued linear model is not the linearization of the
#     coupled plant (this file's linearization is).
#   * The C matrices of III-A and III-B and g_p agree with the Christoffel
#     symbols of the printed M and M_p, and with the potential below.
name: spherical-pendulum
title: Spherical inverted pendulum on a five-bar mechanism (ITL copy of Quanser 2DOF IP)
source: "Alvarado, Campa & Ollervides: Table I, eqs. (1), (4), secs. III-A, III-B, III-C, V"
references:
  - "O. Alvarado, R. Campa, J. Ollervides, \"Modelado y Control de un Mecanismo Tipo Péndulo Invertido Esférico\", División de Estudios de Posgrado e Investigación, Instituto Tecnológico de La Laguna, Torreón, México."
  - "R. Olfati-Saber, \"Nonlinear control of underactuated mechanical systems with application to robotics and aerospace vehicles\", Ph.D. thesis, Massachusetts Institute of Technology, Cambridge, MA, February 2001."
  - "Quanser, \"2DOF Robot - User Manual\" and \"2DOF Joint - User Manual\", technical documents, 2010 (source of Table I)."
  - "R. Kelly, V. Santibáñez, \"Control de Movimiento de Robots Manipuladores\", Pearson/Prentice Hall, 2003 (motor model, eq. (8))."

parameters:
  # Table I (Alvarado, Campa & Ollervides)
  m: 0.127          # kg, mass of each of the four links
  L: 0.127          # m, length of each link (also the base half-spacing: motor 2 sits at (2L, 0))
  I: 8.74e-5        # kg m^2, link inertia about its centre of mass (printed "8.74E^-5")
  Mpl: {value: 0.300, range: [0.27, 0.33]}  # kg, mass of the moving platform (the paper's M; renamed: names are case-sensitive and m is taken; range ASSUMED, +-10 %)
  mp: {value: 0.127, range: [0.11, 0.14]}   # kg, pendulum mass (range ASSUMED, about +-10 %, for the robust Lyapunov certificate)
  lp: {value: 0.3048, range: [0.29, 0.32]}  # m, distance from the universal joint to the pendulum's centre of mass (range ASSUMED, about +-5 %)
  g0: 9.81          # m/s^2, sec. III-B

plant:
  kind: lagrangian
  # rho = [q, beta, x] of sec. III-A followed by zeta = [delta, eps] of III-B.
  # q1, q2: actuated link angles; beta1, beta2: absolute angles of the passive
  # (distal) links; x, y: platform position; delta (in the XZ plane) and eps
  # (in the YZ plane): rod inclination, 0 = upright.
  coordinates: [q1, q2, beta1, beta2, x, y, delta, eps]
  # Kinetic energy = 1/2 rho_dot^T M(rho) rho_dot of sec. III-A, exactly as
  # printed (M11 = M22 = I + 5/4 m L^2, M33 = M44 = I + 1/4 m L^2,
  # M13 = 1/2 m L^2 cos(q1 - beta1), M24 = 1/2 m L^2 cos(q2 - beta2),
  # M55 = M66 = m + M; it equals the energy of four uniform links with their
  # centres of mass at mid-link plus a mass m + M at the platform), plus
  # 1/2 mp |p_dot|^2 for the pendulum of sec. III-B in Olfati-Saber's form,
  # the bob's position relative to the base frame being
  #   p = (x + lp sin(delta), y + lp cos(delta) sin(eps), lp cos(delta) cos(eps)).
  # The printed M_p has M_p11 = M_p22 = M + mp: it already contains the
  # platform mass M, which the five-bar's M55 = m + M also contains. Only
  # the pendulum's own mp terms are added here, so that the platform is
  # counted once; the x/y block of the Hessian is then m + M + mp.
  # Checked with sympy: the Hessian of this expression in the velocities is
  # the printed M(rho) in the five-bar block and the printed M_p (with M_p11 =
  # M_p22 = M + mp) in the (x, y, delta, eps) block once the five-bar's m is
  # taken out; no cross terms between the link angles and the pendulum.
  kinetic: >-
    (I + 5/4*m*L**2)*(q1_dot**2 + q2_dot**2)/2
    + (I + 1/4*m*L**2)*(beta1_dot**2 + beta2_dot**2)/2
    + 1/2*m*L**2*(cos(q1 - beta1)*q1_dot*beta1_dot + cos(q2 - beta2)*q2_dot*beta2_dot)
    + (m + Mpl)*(x_dot**2 + y_dot**2)/2
    + mp/2*((x_dot + lp*cos(delta)*delta_dot)**2
    + (y_dot - lp*sin(delta)*sin(eps)*delta_dot + lp*cos(delta)*cos(eps)*eps_dot)**2
    + (lp*sin(delta)*cos(eps)*delta_dot + lp*cos(delta)*sin(eps)*eps_dot)**2)
  # The five-bar moves in the horizontal plane (g(rho) = 0, sec. III-A); only
  # the pendulum has potential energy. Its gradient is the printed
  # g_p = -mp g lp [0, 0, sin(delta) cos(eps), cos(delta) sin(eps)].
  potential: "mp*g0*lp*cos(delta)*cos(eps)"
  # eq. (4): loop closure. Motor 1 at the origin, motor 2 at (2L, 0).
  constraints:
    - "L*cos(q1) + L*cos(beta1) - x"
    - "2*L + L*cos(q2) + L*cos(beta2) - x"
    - "L*sin(q1) + L*sin(beta1) - y"
    - "L*sin(q2) + L*sin(beta2) - y"
  independent: [q1, q2, delta, eps]
  # eq. (1): rho* = [0, pi/2, pi/2, pi, L, L], plus the pendulum upright.
  # The Jacobian of (4) in (beta1, beta2, x, y) is regular there; it is
  # singular where sin(beta1 - beta2) = 0 (see R(rho) in sec. III-A).
  home: {q1: 0, q2: pi/2, beta1: pi/2, beta2: pi, x: L, y: L, delta: 0, eps: 0}
  # tau_rho = [tau1, tau2, 0, ...] (sec. III-A); with the dc_motor actuators
  # below, v1 and v2 are the motor voltages.
  inputs: {q1: v1, q2: v2}

# sec. III-C, eqs. (8)-(10): r^2 Jm q_ddot + tau = r (Ka/Ra) v, armature
# inductance and back-EMF neglected (as the paper does). Values as printed
# (Jm is implausible, see the header).
actuators:
  q1: {kind: dc_motor, Jm: 0.0027, Ka: 0.00692, Ra: 1.94, r: 66, v_max: 10}   # v_max ASSUMED: the BE15A8 servo amplifiers take +-10 V commands; not stated in the paper
  q2: {kind: dc_motor, Jm: 0.0027, Ka: 0.00692, Ra: 1.94, r: 66, v_max: 10}   # v_max ASSUMED, as above

operating_points:
  # eq. (1) with the rod upright (sec. IV linearizes about this point).
  home:
    coordinates: {q1: 0, q2: pi/2, delta: 0, eps: 0}
    inputs: {v1: 0, v2: 0}

outputs:
  x: x              # absolute platform position (L at home)
  y: y
  delta: delta
  eps: eps

controllers:
  # sec. V: "un simple controlador PD en cada péndulo desacoplado",
  #   v1 = -k1^T [x, delta, x_dot, delta_dot],  k1 = [-3, 40, -1, 1]
  #   v2 = -k2^T [y, eps, y_dot, eps_dot],      k2 = [-1, 40, -1, 1.5]
  # sampled at 1 ms. Written as v = -K s with s (deviations from home) in
  # the order given by `states`. x and y are dependent coordinates: the gain
  # acts on them through the constraint Jacobian.
  # Checked (linearization at home, both pairings): NOT stabilizing on this
  # model, max Re(eig) = 5.67 (paper_pd) and 5.71 (paper_pd_swapped), about
  # the open-loop sqrt(g0/lp): with the printed Jm the reflected inertia
  # r^2 Jm = 11.8 kg m^2 makes v almost powerless. Even with a realistic Jm
  # they cannot stabilize: position and angle gains have opposite signs,
  # which no stabilizing PD of this plant has (see the Routh argument in
  # spherical-pendulum-paper-linear.yaml).
  # LQR designed per decoupled block (`ctrlcheck tune specs/spherical-pendulum.yaml
  # --controller lqr --write` reads `design:` and rewrites K): Q weights position 10,
  # tilt 100, rates 1; R = 1 per volt.
  lqr:
    kind: state_feedback
    design: {method: lqr, Q: [10, 10, 100, 100, 1, 1, 1, 1], R: 1}
    sample_time: 0.001
    K:
      - [0.0, -3.16228, 0.0, -7900.43, 0.0, -51.0293, 0.0, -1392.47]
      - [3.16228, 0.0, 7900.43, 0.0, 51.0293, 0.0, 1392.47, 0.0]
    states: [x, y, delta, eps, x_dot, y_dot, delta_dot, eps_dot]
  paper_pd:
    kind: state_feedback
    states: [x, y, delta, eps, x_dot, y_dot, delta_dot, eps_dot]
    K:
      - [-3, 0, 40, 0, -1, 0, 1, 0]
      - [0, -1, 0, 40, 0, -1, 0, 1.5]
    sample_time: 0.001
  # The coupling matrix of sec. IV-C, [F_x; F_y] = a (M + mp) L [[0, -1], [1, 0]] [v1; v2]
  # (equivalently eq. (14): x_ddot = -L q2_ddot, y_ddot = L q1_ddot), says
  # that motor 2 moves the platform along x and motor 1 along y. Here each
  # gain vector stays with its pendulum plane (k1 with x/delta, k2 with
  # y/eps) and is sent to the motor that actually drives that plane:
  #   v2 = -k1^T [x, delta, x_dot, delta_dot],  v1 = -k2^T [y, eps, y_dot, eps_dot].
  # Signs are not changed (the coupling also has a minus sign on v2 -> F_x).
  paper_pd_swapped:
    kind: state_feedback
    states: [x, y, delta, eps, x_dot, y_dot, delta_dot, eps_dot]
    K:
      - [0, -1, 0, 40, 0, -1, 0, 1.5]
      - [-3, 0, 40, 0, -1, 0, 1, 0]
    sample_time: 0.001

# Known failures, documented rather than hidden (`ctrlcheck verify` exits 0 while they fail as
# stated and 1 if one of them starts passing).
verify:
  "closed_loop.paper_pd.*":
    expect: fail
    note: "Alvarado, Campa & Ollervides, sec. V gains as the paper pairs them: unstable on the derived model (see above)"
  "closed_loop.paper_pd_swapped.*":
    expect: fail
    note: "sec. V gains paired as the coupling of sec. IV-C says: unstable on the derived model"
  "lyapunov.paper_pd*":
    expect: fail
    note: "no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test)"
  # The saturated-sector SDP of this 8-state loop is ill-conditioned (eigenvalues of P from
  # 1e-2 to 2e5): Clarabel stops at optimal_inaccurate and its P misses the numpy re-check of
  # the sector LMI by 1e-6 (scaled) with the pinned BLAS kernel; under other kernels it passed
  # with 0.145 deg of tilt, an ellipsoid that stretched to radians along q1, q2 where the
  # five-bar reaches singular configurations, and 6 of 8 nonlinear runs from its boundary
  # diverged. Either way the linear sector certificate says nothing about the rig.
  "lyapunov.lqr.saturated":
    expect: inconclusive
    note: "the sector SDP ends optimal_inaccurate and its P fails the numpy re-check of the sector LMI (by 1e-6, scaled): no certified ellipsoid for the linearized saturated loop"
  "lyapunov.lqr.saturated_simulation":
    expect: inconclusive
    note: "no certified ellipsoid to simulate from (see lyapunov.lqr.saturated); an earlier, kernel-dependent 0.145 deg ellipsoid was refuted on the nonlinear plant (6 of 8 boundary runs diverged)"
  # Entry-by-entry audit of the printed decoupled model (11)-(12) + sec. IV-C.
  "audit.*":
    options: {against: spherical-pendulum-paper-linear.yaml, rtol: 0.01}
  "audit.A.x_dot.delta":
    expect: fail
    note: "b of eq. (12) = -g mp/M assumes a force-driven platform; with the motors of eq. (10) the platform is almost position-driven and the tilt barely pushes it back"
  "audit.A.delta_dot.delta":
    expect: fail
    note: "c of eq. (12) = g (M + mp)/(M lp); the coupled plant gives about g/lp (platform held by the reflected motor inertia)"
  "audit.A.y_dot.*":
    expect: fail
    note: "sec. IV-B prints b in the eps_dot column (misprint) and the value differs as for x"
  "audit.A.eps_dot.*":
    expect: fail
    note: "sec. IV-B prints c in the eps_dot column (misprint) and the value differs as for x"
  "audit.B.*":
    expect: fail
    note: "a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large"
