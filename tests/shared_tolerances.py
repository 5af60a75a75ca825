"""Tolerances that several test modules share, each with its reason.

A tolerance that one test module uses is defined in that module.
"""

#: Both backends converge to residuals <= 1e-10 with differently computed Jacobians: their
#: roots agree to ~1e-12 in t_f and p(t_f); 1e-9 is the stability promise of the replication.
BACKEND_AGREEMENT_TOL = 1e-9

#: Finite-difference check of derivatives: central differences with h ~ 1e-6 are accurate to
#: ~1e-8 relative (h^2 truncation against 1e-16/h round-off).
FD_REL_TOL = 1e-6
