"""The numerical constants that several modules share, each with its reason.

A constant that one module uses is defined in that module, beside its use, with its reason
(the Newton constants in :mod:`brachistochrone.solving.newton`, the continuation's in
:mod:`brachistochrone.solving.continuation`, and so on), as scipy's ``_bvp`` defines the
parameters of its algorithm inside it. Only the ones whose value several modules must agree
on live here.
"""

#: Shooting converges when every boundary residual (q1, q2 in units of a, q3 in rad, and the
#: energy residual relative to E0) is at or below this: far below the paper's printed 6 digits,
#: and attainable because the residual map is evaluated with a fixed integration. The solver
#: stops on it, its result states it, and ``make verify`` checks stored solutions against it.
RESIDUAL_TOL = 1e-10

#: The extremal counts as realized by its centrodes when the disk rolled on them arrives within
#: this of t_f [s] and the pose rebuilt from the two curves alone is within REALIZATION_POSE_TOL
#: of the extremal's configuration [m and rad]: the rolled integration is accurate to ~1e-12 s,
#: the extremal's dense output to ~1e-10, so 1e-8 leaves two orders of margin (issue 12). The
#: claims and the report both call an extremal realized by these.
REALIZATION_TIME_TOL = 1e-8
REALIZATION_POSE_TOL = 1e-8
