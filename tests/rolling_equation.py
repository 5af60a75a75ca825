r"""Symbolic derivation of the rolling equation of the realization by centrodes (sympy).

The body of eq. (4) is a disk of mass ``M`` and inertia ``M R^2`` about its centre C with the
variable-mass points A and B at ``C -/+ R lambda`` (see
:mod:`brachistochrone.postprocess.kinematics`), each of mass ``m(t) = m0 - k t`` and expelling
particles with relative velocities ``-v_r lambda`` (A) and ``-v_r mu`` (B), eq. (2). It rolls
without slipping along a prescribed pose ``(X(sigma), Y(sigma), Phi(sigma))`` (generic functions
of the rolling parameter): one degree of freedom ``sigma(t)``. Lagrange's equation with a
time-dependent kinetic energy, which is eq. (7) in covariant form (``a q'' + Gamma q' q' + adot
q' = Q``), reads

.. math:: \frac{d}{dt}\frac{\partial T}{\partial\dot\sigma} - \frac{\partial T}{\partial\sigma}
          = Q_\sigma, \qquad
          Q_\sigma = -\frac{\partial \Pi}{\partial \sigma}
          + \sum_{l = A, B} \dot m\,(\vec v_l + \vec v_l^{rel}) \cdot
            \frac{\partial \vec r_l}{\partial \sigma}

(eqs. 9-10 projected on the constraint; the ideal reaction of the track does not enter). The
kinetic energy is summed from the disk and the two points, not copied from eq. (4), so that
its agreement with eq. (4) is a result. :func:`derive` solves for ``sigma''``;
:func:`centrodes_of_pose` gives the fixed and moving centrodes of a pose (eqs. 42-43 with
``p = (X', Y')`` and ``p3 = Phi'``) and :func:`reaction_of_pose` the reaction of Newton-Euler,
so that the numerical rolling of :mod:`brachistochrone.realization.rolling` is tested against
this derivation.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class RollingEquation:
    """The 1-DOF equation of the body of eq. (4) rolling along a generic pose.

    Attributes
    ----------
    s, sd, t : sympy.Symbol
        Rolling parameter ``sigma``, its rate ``sigma_dot`` and time.
    X, Y, Phi : sympy.FunctionClass
        The pose ``(x_C, y_C, phi)`` as undefined functions of ``sigma``.
    par : tuple of sympy.Symbol
        ``(M, m0, k, v_r, R, g)`` (the order of :data:`.model.PARAM_NAMES`).
    kinetic_energy : sympy.Expr
        ``T(sigma, sigma_dot, t)`` summed over the disk and the points A, B.
    generalized_force : sympy.Expr
        ``Q_sigma``: gravity and the reactive forces of eq. (10).
    sigma_ddot : sympy.Expr
        ``sigma''`` solved from Lagrange's equation.
    """

    s: sp.Symbol
    sd: sp.Symbol
    t: sp.Symbol
    X: sp.FunctionClass
    Y: sp.FunctionClass
    Phi: sp.FunctionClass
    par: tuple
    kinetic_energy: sp.Expr
    generalized_force: sp.Expr
    sigma_ddot: sp.Expr


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def derive() -> RollingEquation:
    """Derive ``sigma''`` by Lagrange's equation for a generic pose (see the module docstring)."""
    t = sp.Symbol("t", real=True)
    s, sd, sdd = sp.symbols("sigma sigma_dot sigma_ddot", real=True)
    par = sp.symbols("M m0 k v_r R g", positive=True)
    M, m0, k, v_r, R, g = par
    X, Y, Phi = sp.Function("X"), sp.Function("Y"), sp.Function("Phi")
    sigma = sp.Function("sigma")(t)

    m = m0 - k * t  # eq. (1)
    phi = Phi(sigma)
    lam = (sp.cos(phi), sp.sin(phi))
    mu = (-sp.sin(phi), sp.cos(phi))
    r_C = (X(sigma), Y(sigma))
    r_A = (r_C[0] - R * lam[0], r_C[1] - R * lam[1])
    r_B = (r_C[0] + R * lam[0], r_C[1] + R * lam[1])

    def velocity(r):
        return tuple(sp.diff(c, t) for c in r)

    def partial_sigma(r):  # d r / d sigma at fixed t
        return tuple(sp.diff(c.subs(sigma, s), s).subs(s, sigma) for c in r)

    v_C, v_A, v_B = velocity(r_C), velocity(r_A), velocity(r_B)
    T = (
        M * _dot(v_C, v_C) / 2
        + M * R**2 * sp.diff(phi, t) ** 2 / 2
        + m * _dot(v_A, v_A) / 2
        + m * _dot(v_B, v_B) / 2
    )
    Pi = M * g * r_C[1] + m * g * (r_A[1] + r_B[1])
    mdot = sp.diff(m, t)
    rel = {"A": tuple(-v_r * c for c in lam), "B": tuple(-v_r * c for c in mu)}
    Q = -partial_sigma((Pi,))[0]
    for r, v, name in ((r_A, v_A, "A"), (r_B, v_B, "B")):
        w = tuple(v[i] + rel[name][i] for i in (0, 1))
        Q += mdot * _dot(w, partial_sigma(r))

    # Lagrange with sigma(t), sigma'(t), sigma''(t) replaced by symbols where they are partials.
    d1, d2 = sp.diff(sigma, t), sp.diff(sigma, t, 2)

    def to_symbols(e):
        return e.subs(d2, sdd).subs(d1, sd).subs(sigma, s)

    def from_symbols(e):
        return e.subs(sd, d1).subs(s, sigma)

    T_s = sp.expand(to_symbols(T))
    lhs = sp.diff(from_symbols(sp.diff(T_s, sd)), t) - from_symbols(sp.diff(T_s, s))
    equation = sp.expand(to_symbols(lhs - Q))
    inertia = equation.coeff(sdd)
    rest = sp.expand(equation - inertia * sdd)
    if inertia.has(sdd) or rest.has(sdd) or inertia == 0:
        raise RuntimeError("Lagrange's equation is not linear in sigma''")
    return RollingEquation(
        s=s,
        sd=sd,
        t=t,
        X=X,
        Y=Y,
        Phi=Phi,
        par=par,
        kinetic_energy=T_s,
        generalized_force=sp.expand(to_symbols(Q)),
        sigma_ddot=-rest / inertia,
    )


def specialize(expr: sp.Expr, eq: RollingEquation, X: sp.Expr, Y: sp.Expr, Phi: sp.Expr):
    """``expr`` with the generic pose functions replaced by expressions in ``eq.s``."""
    pose = {eq.X: sp.Lambda(eq.s, X), eq.Y: sp.Lambda(eq.s, Y), eq.Phi: sp.Lambda(eq.s, Phi)}
    return expr.subs(pose).doit()


def centrodes_of_pose(X: sp.Expr, Y: sp.Expr, Phi: sp.Expr, s: sp.Symbol):
    """Fixed and moving centrodes of the pose ``(X, Y, Phi)(s)`` and two derivatives of each.

    The instantaneous centre of the motion along ``s`` is ``P = C + J C' / Phi'``
    (``v_C = omega J (C - P)``), i.e. eq. (42) with ``p = (X', Y')``, ``p3 = Phi'``; in the body
    frame ``r = Rot(-Phi)(P - C)``, eq. (43). Returns ``(b, b1, b2, r, r1, r2)``, each a pair
    of sympy expressions in ``s``.
    """
    dX, dY, dPhi = sp.diff(X, s), sp.diff(Y, s), sp.diff(Phi, s)
    n = (-dY / dPhi, dX / dPhi)
    b = (X + n[0], Y + n[1])
    c, sn = sp.cos(Phi), sp.sin(Phi)
    r = (c * n[0] + sn * n[1], -sn * n[0] + c * n[1])

    def jets(curve):
        first = tuple(sp.diff(e, s) for e in curve)
        return curve, first, tuple(sp.diff(e, s) for e in first)

    return (*jets(b), *jets(r))


def reaction_of_pose(eq: RollingEquation, X: sp.Expr, Y: sp.Expr, Phi: sp.Expr):
    """Reaction of the track and the moment balance about C, by Newton-Euler, for one pose.

    With ``sigma''`` from :func:`derive`, ``a_C = C'' sigma_dot^2 + C' sigma''`` and
    ``phi'' = Phi'' sigma_dot^2 + Phi' sigma''``; the reaction is
    ``F = W a_C - (thrust - W g j)`` and the moment balance about C with ``F`` applied at the
    contact ``P = b`` is ``W R^2 phi'' - k v_r R - (P - C) x F`` (zero if the equation is
    right). Returns ``(F_x, F_y, moment_residual, sigma_ddot)`` in ``(s, sd, t)``.
    """
    M, m0, k, v_r, R, g = eq.par
    s, sd = eq.s, eq.sd
    sdd = specialize(eq.sigma_ddot, eq, X, Y, Phi)
    W = M + 2 * (m0 - k * eq.t)
    dX, dY, dPhi = (sp.diff(e, s) for e in (X, Y, Phi))
    ddX, ddY, ddPhi = (sp.diff(e, s, 2) for e in (X, Y, Phi))
    a_C = (ddX * sd**2 + dX * sdd, ddY * sd**2 + dY * sdd)
    phi_dd = ddPhi * sd**2 + dPhi * sdd
    c, sn = sp.cos(Phi), sp.sin(Phi)
    thrust = (k * v_r * (c - sn), k * v_r * (c + sn))
    F = (W * a_C[0] - thrust[0], W * a_C[1] - (thrust[1] - W * g))
    arm = (-dY / dPhi, dX / dPhi)  # P - C
    moment = W * R**2 * phi_dd - k * v_r * R - (arm[0] * F[1] - arm[1] * F[0])
    return F[0], F[1], moment, sdd
