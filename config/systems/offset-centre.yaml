# A system whose centre of mass leaves C: only A loses mass, B keeps its own, and B sits on
# the axis C-eta. The mass centre is at (R (0, m_B) - R (m_A(t), 0)) / (M + m_A + m_B) in the
# body frame, so the metric a_ij of eq. (3) has the cross terms a_13, a_23 (it is not
# diagonal), the potential Pi of eq. (5) depends on the angle q3, and both change with t.
name: offset-centre
description: >-
  A uniform disk with a point A on the rim at -R lambda that loses mass linearly and
  expels particles along -lambda, and a point B of constant mass on the rim at R mu: the
  centre of mass leaves C and moves in the body frame as A empties
parameters:
  M: {value: 20.0, unit: kg, description: "disk mass (uniform disk, I_C = M R^2/2)", sign: positive}
  m0: {value: 10.0, unit: kg, description: "initial mass of the point A", sign: positive}
  k: {value: 0.4, unit: kg/s, description: "mass rate of A, m_A = m0 - k t", sign: nonnegative}
  m_B: {value: 5.0, unit: kg, description: "mass of the point B (constant)", sign: nonnegative}
  v_r: {value: 10.0, unit: m/s, description: "relative speed of the particles A expels", sign: nonnegative}
  R: {value: 0.5, unit: m, description: "disk radius", sign: positive}
  g: {value: 9.80665, unit: m/s^2, description: "gravitational acceleration", sign: positive}
  a: {value: 1.0, unit: m, description: "length scale of the final position", sign: positive}
body: {mass: M, inertia: M*R**2/2}
points:
  - {name: A, at: [-R, 0], mass: m0 - k*t, v_rel: [-v_r, 0]}
  - {name: B, at: [0, R], mass: m_B, v_rel: [0, 0]}
gravity: g
final: [0.7*a, 0, pi/2]
