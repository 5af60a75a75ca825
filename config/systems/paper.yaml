# The paper's system (section 1, eqs. 1-4, 13, 40): a disk of mass M and radius R whose
# mass is on its rim (I_C = M R^2: a thin ring, as the inertia (M + 2m) R^2 of eq. (4)
# requires), with two points A and B on the rim at the ends of the diameter C-xi, each
# losing mass as m = m0 - k t (eq. 1) and expelling particles at v_A^rel = -v_r lambda,
# v_B^rel = -v_r mu (eq. 2). Its derived equations are the model "consistent" (key derived:
# the control moment acts through the inertia (M + 2m) R^2 of eq. 4); eq. (18) as printed is
# the variant as_printed. These two names are the paper's models wherever they are listed.
#
# Why A and B are where they are. They lie on the rim and the axis C-xi through the centre has
# the direction AB, so they are diametrically opposite, A behind C and B ahead of it along xi
# (which also puts the mass centre at C, as the kinetic energy (4) without cross terms
# requires). The reactive part of the generalized forces (10), mdot v_rel . dr/dq, is then
# mdot v_r (sin q3 - cos q3) and -mdot v_r (sin q3 + cos q3) for q1, q2, whatever the rim
# positions, as in eq. (18); for q3, dr_B/dq3 = R mu gives -mdot v_r R from B, and
# dr_A/dq3 = -R mu is orthogonal to -v_r lambda, so A's thrust (radial, through C) has no
# moment: the thrust moment -mdot v_r R of eq. (18) (printed divided by R^2). With B at
# C - R lambda the moment would change sign, so only B = C + R lambda fits. The terms
# mdot v . dr/dq of eq. (10) cancel against -a^{i delta} adot_ij qdot^j of eq. (7) for these
# positions (tests/test_system_equations.py).
#
# Each parameter's description, unit and sign are its meaning wherever it is named: the
# configuration's schema, config/README.md, Params' rules and rejections, the command line's
# --help and the figures' labels read them here (brachistochrone.core.meanings). The first
# clause says what it is (the unit follows it in words), the first sentence is what a rejected
# value quotes, further sentences are remarks.
name: paper
description: >-
  The paper's disk: a ring of mass M and radius R carrying two rim points A and B that
  lose mass at the rate k and expel particles at v_r along -lambda and -mu (eqs. 1, 2, 4, 40)
parameters:
  M: {value: 20.0, unit: kg, description: "disk mass, eq. (40)", sign: positive}
  m0: {value: 10.0, unit: kg, description: "initial mass of each point A and B, eqs. (1), (40)", sign: positive}
  k:
    value: 0.4
    unit: kg/s
    description: >-
      mass rate of each point, m = m0 - k t, eqs. (1), (40); 0 is the constant-mass limit. Eq.
      (40) prints its unit as 1/s; eq. (1) needs kg/s. That m stays positive up to t_f
      (t_f < m0/k) is checked by the solver: t_f is known only after solving.
    sign: nonnegative
  v_r: {value: 10.0, unit: m/s, description: "relative speed of the expelled particles, eqs. (2), (40)", sign: nonnegative}
  R: {value: 0.5, unit: m, description: "disk radius, eqs. (4), (40)", sign: positive}
  g: {value: 9.80665, unit: m/s^2, description: "gravitational acceleration, eqs. (18), (40)", sign: positive}
  a: {value: 1.0, unit: m, description: "length scale of the final position, eqs. (13), (40)", sign: positive}
  q1_final_over_a: {value: 0.7, unit: "1", description: "final q1 in units of a, eq. (13)"}
  q2_final: {value: 0.0, unit: m, description: "final q2, eq. (13)"}
  q3_final_over_pi:
    value: 0.5
    unit: "1"
    description: >-
      final q3 in units of pi, eq. (13). Not 0: the controls (15) divide by dq3/dt, so q3 is
      strictly monotone along the motion.
body: {mass: M, inertia: M*R**2}
points:
  - {name: A, at: [-R, 0], mass: m0 - k*t, v_rel: [-v_r, 0]}
  - {name: B, at: [R, 0], mass: m0 - k*t, v_rel: [0, -v_r]}
gravity: g
forces: [0, 0, 0]
final: [q1_final_over_a*a, q2_final, q3_final_over_pi*pi]
derived: consistent
variants: [as_printed]
