name: uniform-exponential            # used in messages and reports
description: a uniform disk whose points lose mass exponentially
parameters:                          # every symbol the expressions use besides t
  M:   {value: 20.0, unit: kg, description: body mass}
  m0:  {value: 10.0, unit: kg, description: initial mass of each point}
  tau: {value: 25.0, unit: s, description: time constant of the mass laws}
  v_r: {value: 10.0, unit: m/s, description: relative speed of the expelled particles}
  R:   {value: 0.5, unit: m, description: radius}
  g:   {value: 9.80665, unit: m/s^2, description: gravitational acceleration}
  a:   {value: 1.0, unit: m, description: length scale of the final position}
body: {mass: M, inertia: M*R**2/2}   # inertia about C, the body's own centre and frame origin
points:                              # body frame: xi along lambda (the axis C-xi), eta along mu
  - {name: A, at: [-R, 0], mass: m0*exp(-t/tau), v_rel: [-v_r, 0]}
  - {name: B, at: [R, 0],  mass: m0*exp(-t/tau), v_rel: [0, -v_r]}
gravity: g                           # uniform, along -y, on the body and on every point
forces: [0, 0, 0]                    # optional: non-potential generalized forces Q^w (eq. 6)
final: [0.7*a, 0, pi/2]              # q(t_f), eq. (13); q(0) = 0 and E(0) = E0, eq. (12)
