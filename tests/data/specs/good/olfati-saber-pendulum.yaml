# Loader test data (valid): the spherical pendulum of Alvarado, Campa & Ollervides, sec. III-B on
# its own, in Olfati-Saber's (2001) form, driven by horizontal forces on the
# platform, tau_p = [F_x, F_y, 0, 0]. Table I numbers.
# Bob position: p = (x + lp sin(delta), y + lp cos(delta) sin(eps), lp cos(delta) cos(eps)).
# The Hessian of the kinetic energy in the velocities is the printed M_p
# (M_p11 = M_p22 = M + mp, M_p13 = mp lp cos(delta),
# M_p23 = -mp lp sin(delta) sin(eps), M_p24 = mp lp cos(delta) cos(eps),
# M_p33 = mp lp^2, M_p44 = mp lp^2 cos(delta)^2); its Christoffel symbols are
# the printed C_p and the gradient of the potential is the printed g_p
# (all checked with sympy). The linearization at the upright point is
# eq. (12) of Alvarado, Campa & Ollervides with b = -g mp/M, c = g (M + mp)/(M lp), d = 1/M,
# e = -1/(M lp), in both planes.
name: olfati-saber-pendulum
title: Spherical pendulum on a force-driven platform (Alvarado, Campa & Ollervides, sec. III-B)
source: "Alvarado, Campa & Ollervides, sec. III-B and Table I"
references:
  - "O. Alvarado, R. Campa, J. Ollervides, \"Modelado y Control de un Mecanismo Tipo Péndulo Invertido Esférico\", Instituto Tecnológico de La Laguna."
  - "R. Olfati-Saber, \"Nonlinear control of underactuated mechanical systems with application to robotics and aerospace vehicles\", Ph.D. thesis, MIT, 2001."

parameters:
  M: 0.300          # kg, platform (Table I's M; no link mass m in this spec, so M is unambiguous)
  mp: 0.127         # kg, pendulum
  lp: 0.3048        # m, joint to pendulum centre of mass
  g0: 9.81          # m/s^2

plant:
  kind: lagrangian
  coordinates: [x, y, delta, eps]
  kinetic: >-
    M*(x_dot**2 + y_dot**2)/2
    + mp/2*((x_dot + lp*cos(delta)*delta_dot)**2
    + (y_dot - lp*sin(delta)*sin(eps)*delta_dot + lp*cos(delta)*cos(eps)*eps_dot)**2
    + (lp*sin(delta)*cos(eps)*delta_dot + lp*cos(delta)*sin(eps)*eps_dot)**2)
  potential: "mp*g0*lp*cos(delta)*cos(eps)"
  inputs: {x: Fx, y: Fy}

operating_points:
  upright:
    coordinates: {x: 0, y: 0, delta: 0, eps: 0}
    inputs: {Fx: 0, Fy: 0}
  home:
    coordinates: {x: 0, y: 0, delta: 0, eps: 0}
    inputs: {Fx: 0, Fy: 0}

outputs:
  x: x
  y: y
  delta: delta
  eps: eps
