# yaml-language-server: $schema=../ctrlcheck.schema.json
# The decoupled linear model of Alvarado, Campa & Ollervides exactly as printed (secs. IV-A..IV-C),
# misprint included. For the nonlinear plant it came from, see
# spherical-pendulum.yaml.
#
# How it is put together (Alvarado, Campa & Ollervides):
#   * eq. (12): two planar inverted pendulums, one per plane,
#       d/dt [x, delta, x_dot, delta_dot] = A_x [..] + [0, 0, d, e]^T F_x
#       d/dt [y, eps,   y_dot, eps_dot]   = A_y [..] + [0, 0, d, e]^T F_y
#     with b = -g mp/M, c = g (M + mp)/(M lp), d = 1/M, e = -1/(M lp).
#     These four formulas are right: they are the linearization at
#     delta = eps = 0 of the pendulum of sec. III-B (checked with sympy).
#   * sec. IV-C: [F_x; F_y] = a (M + mp) L [[0, -1], [1, 0]] [v1; v2], from
#     eq. (11) (q_ddot = a v) and eq. (14) (x_ddot = -L q2_ddot,
#     y_ddot = L q1_ddot) with Newton's law F = (M + mp) x_ddot.
# So B has v2 driving the x/delta plane (with a minus sign) and v1 the
# y/eps plane.
#
# Misprints and inconsistencies (see also the header of spherical-pendulum.yaml):
#   * sec. IV-B, y-subsystem: printed rows 3-4 are [0 0 0 b] and [0 0 0 c],
#     i.e. b and c in the eps_dot column. They belong in the eps column,
#     [0 b 0 0] and [0 c 0 0]: (a) eq. (12) itself, of which the y-subsystem
#     is one half, has b I and c I in the zeta column; (b) the x-subsystem is
#     printed with them in the delta column; (c) at delta = 0 the pendulum
#     of sec. III-B is symmetric in (x, delta) and (y, eps) (M_p23 = 0,
#     M_p24 = mp lp, M_p44 = mp lp^2, g_p4 = -mp g lp eps), so the two planes
#     must have the same A. KEPT AS PRINTED below (rows eps_dot-column).
#     Effect: the printed y-plane has eigenvalues {0, 0, 0, c} instead of
#     {0, 0, +-sqrt(c)} (c = 45.8 1/s^2 with Table I, so eps_dot grows like
#     exp(45.8 t) instead of exp(6.77 t)), and it is no longer controllable:
#     rank [B, AB, A^2 B, A^3 B] = 3 for the y-plane (PBH fails at
#     lambda = 0, so it is not even stabilizable), and the printed 8-state
#     model has controllability rank 7.
#   * eq. (11): a omits the motor inertia r^2 Jm of eq. (10) (printed
#     formula used here, as asked; a = 23.2 rad/(s^2 V); with r^2 Jm it would
#     be 0.0200).
#   * sec. IV-C uses F = (M + mp) x_ddot while the pendulum model gives
#     x_ddot = F/M + b delta: the two halves are not consistent (a modelling
#     shortcut, not a typo). The linearization of the coupled plant is in
#     spherical-pendulum.yaml.
#   * The states are deviations from rho* (x = y = L at eq. (1)); the printed
#     r* = [L L 0 0 0 0 0 0] lists that offset, the A matrix does not use it.
name: spherical-pendulum-paper-linear
title: Spherical inverted pendulum, paper's decoupled linear model as printed (Alvarado, Campa & Ollervides, eqs. (11)-(12), sec. IV-C)
source: "Alvarado, Campa & Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C"
references:
  - "O. Alvarado, R. Campa, J. Ollervides, \"Modelado y Control de un Mecanismo Tipo Péndulo Invertido Esférico\", División de Estudios de Posgrado e Investigación, Instituto Tecnológico de La Laguna, Torreón, México."
  - "R. Olfati-Saber, \"Nonlinear control of underactuated mechanical systems with application to robotics and aerospace vehicles\", Ph.D. thesis, Massachusetts Institute of Technology, Cambridge, MA, February 2001."

parameters:
  # Table I
  m: 0.127          # kg, link mass
  L: 0.127          # m, link length
  I: 8.74e-5        # kg m^2, link inertia about its centre of mass
  Mpl: 0.300        # kg, platform mass (the paper's M)
  mp: 0.127         # kg, pendulum mass
  lp: 0.3048        # m, joint to pendulum centre of mass
  g0: 9.81          # m/s^2
  # sec. III-C (motor inertia Jm = 0.0027 deliberately not used: eq. (11) omits it)
  r: 66             # gear ratio
  Ka: 0.00692       # N m/A
  Ra: 1.94          # ohm
  # eq. (11), as printed (no r^2 Jm): q_ddot = a v
  a: "r*Ka/(Ra*(2*I + L**2*(Mpl + 5/2*m)))"
  # eq. (12)
  b: "-g0*mp/Mpl"
  c: "g0*(Mpl + mp)/(Mpl*lp)"
  d: "1/Mpl"
  e: "-1/(Mpl*lp)"
  # sec. IV-C: |F| per volt
  kF: "a*(Mpl + mp)*L"

plant:
  kind: linear
  states: [x, delta, x_dot, delta_dot, y, eps, y_dot, eps_dot]
  inputs: [v1, v2]
  # A = blockdiag(A_x, A_y) with A_x, A_y as printed in sec. IV-B.
  A:
    #  x  delta x_dot delta_dot  y  eps y_dot eps_dot
    - [0, 0, 1, 0,   0, 0, 0, 0]
    - [0, 0, 0, 1,   0, 0, 0, 0]
    - [0, b, 0, 0,   0, 0, 0, 0]
    - [0, c, 0, 0,   0, 0, 0, 0]
    - [0, 0, 0, 0,   0, 0, 1, 0]
    - [0, 0, 0, 0,   0, 0, 0, 1]
    - [0, 0, 0, 0,   0, 0, 0, b]    # MISPRINT kept: b belongs in the eps column (6th), not eps_dot
    - [0, 0, 0, 0,   0, 0, 0, c]    # MISPRINT kept: c belongs in the eps column (6th), not eps_dot
  # B = [0 0 d e]^T F per plane, F_x = -kF v2, F_y = kF v1 (sec. IV-C).
  B:
    #  v1       v2
    - [0,       0]
    - [0,       0]
    - [0,       "-d*kF"]
    - [0,       "-e*kF"]
    - [0,       0]
    - [0,       0]
    - ["d*kF",  0]
    - ["e*kF",  0]

controllers:
  # sec. V gains in this model's state order, v = -K s.
  # NEITHER of these stabilizes this model (nor the corrected one, nor
  # spherical-pendulum.yaml): with F = -G k.s on a plane of eq. (12),
  # s = [x, delta, x_dot, delta_dot], k = [k_x, k_d, k_v, k_w] and G the
  # force per volt with its sign, the closed-loop polynomial is (times M lp)
  #   M lp s^4 + G (lp k_v - k_w) s^3 + (G (lp k_x - k_d) - (M + mp) g) s^2 - G g k_v s - G g k_x,
  # so all four gains must have the same sign, and k1 = [-3, 40, -1, 1],
  # k2 = [-1, 40, -1, 1.5] do not. On the corrected model the gains do
  # stabilize (slowest pole -0.13) if x and x_dot (y, y_dot) gains are
  # negated AND they are paired as in paper_pd_swapped with the v1 row
  # negated (F_y = +kF v1 but F_x = -kF v2): the rig's position (or angle)
  # encoders must count the other way from the model's conventions.
  # As the paper pairs them (v1 from the x/delta plane, v2 from the y/eps plane):
  paper_pd:
    kind: state_feedback
    K:
      - [-3, 40, -1, 1,    0,  0,  0,   0]
      - [ 0,  0,  0, 0,   -1, 40, -1, 1.5]
    sample_time: 0.001
  # As the coupling of sec. IV-C suggests (v2 drives x/delta, v1 drives y/eps):
  paper_pd_swapped:
    kind: state_feedback
    K:
      - [ 0,  0,  0, 0,   -1, 40, -1, 1.5]
      - [-3, 40, -1, 1,    0,  0,  0,   0]
    sample_time: 0.001

# Documented consequences of the misprints above.
verify:
  "linear.controllable":
    expect: fail
    note: "sec. IV-B misprint (b, c in the eps_dot column) makes the printed y-plane uncontrollable (rank 7/8)"
  "linear.stabilizable":
    expect: fail
    note: "the uncontrollable printed y-plane mode at lambda = 0 ... and c > 0 is unstable"
  "closed_loop.paper_pd.*":
    expect: fail
    note: "sec. V gains on the printed model as the paper pairs them (max Re 33.1)"
  "closed_loop.paper_pd_swapped.*":
    expect: fail
    note: "sec. V gains paired as sec. IV-C suggests (max Re 76.2)"
  "lyapunov.paper_pd*":
    expect: fail
    note: "unstable closed loops have no Lyapunov certificate (direct eigenvalue test)"
