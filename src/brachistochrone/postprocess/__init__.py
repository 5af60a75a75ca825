"""Post-processing of solved extremals: kinematics (the body's points, centrodes, reactions),
their extrema, refined sampling, Kelley's condition, and the per-case tables behind Figures 2-6.
The forward dynamics of the realization (the body rolled on the centrodes) is a room of its own,
:mod:`brachistochrone.realization`.

Takes a converged solution with its dense interpolant (duck-typed: ``tf``, ``E0``,
``p_final``, ``sol``) and never solves, so the solver layer can use it (the critical energy and
the sweep evaluate the reactions along their solutions).
"""
