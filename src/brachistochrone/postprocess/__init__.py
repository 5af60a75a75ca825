"""Post-processing of solved extremals: kinematics (rim points, centrodes, reactions), their
extrema, refined sampling, Kelley's condition, and the per-case tables behind Figures 2-6.

Takes a converged solution with its dense interpolant (duck-typed: ``tf``, ``E0``,
``p_final``, ``sol``) and never solves, so the solver layer can use it (the critical energy and
the sweep evaluate the reactions along their solutions).
"""
