# Configuration of the replication. Every key is documented (type, unit, equation) in
# workflow/schemas/config.schema.yaml; config/README.md explains how to change it.

# Model variant: "as_printed" is eq. (18) exactly as printed (Table 1 was computed with it);
# "consistent" lets the control moment act through the inertia (M + 2m) R^2 of eq. (4).
model: as_printed

# Physical parameters, eq. (40).
params:
  M: 20.0          # disk mass [kg]
  m0: 10.0         # initial mass of each point A, B [kg], eq. (1)
  k: 0.4           # mass rate of each point [kg/s], eq. (1); eq. (40) prints "1/s"
  v_r: 10.0        # relative speed of the expelled particles [m/s], eq. (2)
  R: 0.5           # disk radius [m]
  g: 9.80665       # gravitational acceleration [m/s^2]
  a: 1.0           # length scale of the final position [m], eq. (13)

# Final position, eq. (13): q1 = 0.7 a, q2 = 0, q3 = pi/2. The initial one is q = 0, eq. (12).
boundary:
  q1_final_over_a: 0.7
  q2_final: 0.0      # [m]
  q3_final_over_pi: 0.5

# Initial energies E0 [J], eq. (12), in table order: numbers, or the word "critical" for the
# computed energy at which min_t F_N first reaches zero. Default: the rows of Table 1.
energies: [10, 30, 60, 90, 150, 201, critical]

# Shooting integration (DOP853) and output sampling.
solver:
  rtol: 1.0e-12            # relative integration tolerance
  atol: 1.0e-12            # absolute integration tolerance
  trajectory_points: 2001  # points of each stored trajectory, uniform in t
  backend: auto            # integrator: native (C, needs a compiler), scipy, or auto

# Critical energy search: bracket upward from search_start by factor growth, then Brent.
critical:
  search_start: 100.0  # [J], an energy where min_t F_N > 0
  growth: 1.05         # bracketing factor, > 1

# Post-processing of each solved case (rule analysis): the grid of the tables behind Figures
# 2-6 and of the Kelley check (eq. 39). A uniform grid, bisected where the reactions (eq. 44)
# change fast: near the critical energy they change within ~0.1 ms.
analysis:
  grid_points: 2001         # uniform base grid on [0, t_f]
  max_turn_deg: 1.0         # largest turn of the fixed centrode's tangent between samples [deg]
  max_reaction_step: 0.005  # largest change of F_T, F_N between samples, fraction of max |u|
  max_log_mu_step: 0.02     # largest change of log10 |F_T|/F_N between samples [decades]
  mu_floor: 0.01            # |F_T|/F_N below this is not resolved (bottom of Figure 4)
  max_rounds: 40            # bisection rounds at most

# Figures 2-6.
figures:
  centrode_energies: [90, 150]  # cases drawn in Figure 6 (the paper's); solved if not in energies

# Parameter study (target `study`, not part of the default run): energies x mass rates k, one
# job each. A small grid here; config/study.yaml is the cluster-sized one.
study:
  energies: [60, 150]  # [J], eq. (12)
  k: [0.2, 0.4]        # [kg/s], eq. (1); replaces params.k in each study job

# Energy sweep (rule sweep, part of the default run): t_f, final velocities, min_t F_N and
# max_t |F_T|/F_N on a uniform grid from low to the computed critical energy, by continuation.
sweep:
  low: 1.0      # [J], eq. (12)
  points: 100   # grid points, both ends included
