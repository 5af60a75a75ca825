"""Automated derivation of the singular-arc TPBVP (eqs. 20-39) from the state equations.

Nothing here is typed in per model: every formula is obtained from the state equations of
:mod:`.model` with sympy, by Poisson brackets of the Hamilton-Pontryagin function
``H = H0 + H^a u_a`` (eqs. 20, 22, 23). With ``x`` the state and ``psi`` its costate,
``{A, B} = sum_i dA/dx_i dB/dpsi_i - dA/dpsi_i dB/dx_i`` so that ``dA/dt = {A, H}``.

The chain is staged, so that no expression is ever substituted into another symbolically
(which would make them explode); the generated code evaluates the stages in order:

1. ``H^a = dH/du_a = 0`` (eq. 24) is linear in ``v``: solve for ``v1, v2`` (eq. 30).
2. ``{H^a, H0} = 0`` (first time derivative, eq. 26, with ``{H^1, H^2} = 0`` checked to hold
   identically) is linear in ``lambda``: solve for ``lambda1, lambda2`` (eq. 31).
3. The second derivative (eq. 27) is ``b_a + K_ab u_b = 0`` with ``b_a = {{H^a, H0}, H0}`` and
   ``K_ab = {{H^a, H0}, H^b}``. ``K`` is the Kelley matrix of eq. (39); the singular control is
   ``u = -K^{-1} b`` (eq. 38).
4. The reduced TPBVP has the nine unknowns ``y = (q1, q2, q3, q4, p1, p2, p3, lambda3, v3)``:
   ``x' = f(x, u)``, ``lambda3' = -dH/dq3``, ``v3' = -dH/dp3`` (eq. 21), all evaluated with the
   stage values above. ``lambda4`` never enters (``H`` is affine in it with coefficient 1), and
   ``lambda1, lambda2`` are constants of the motion (``H`` does not depend on ``q1, q2``).
5. Terminal conditions: ``v(t_f) = 0`` and ``lambda4(t_f) = 0`` (eq. 36) put into stage 2 and
   ``H(t_f) = 0`` (eq. 35) give ``lambda3(t_f)`` as a function of ``p(t_f)`` (eq. 37).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .model import SymbolicModel, build


@dataclass(frozen=True)
class Derivation:
    """All derived formulas of one model variant, as sympy expressions.

    Every expression is in the full canonical variables ``(x, costate, u)`` and the parameters;
    the stage at which each is evaluated is given in the module docstring.
    """

    model: SymbolicModel
    switching: tuple  # H^a, eq. (23)
    switching_dot: tuple  # {H^a, H0}, eq. (26)
    bracket_12: sp.Expr  # {H^1, H^2}, zero identically
    v_alpha: tuple  # (v1, v2) on H^a = 0, eq. (30)
    lambda_alpha: tuple  # (lambda1, lambda2) on {H^a, H0} = 0, eq. (31)
    drift: tuple  # b_a = {{H^a, H0}, H0}
    kelley: tuple  # K_ab = {{H^a, H0}, H^b}, eq. (39); 2x2 as nested tuples
    costate_rhs: tuple  # -dH/dx for all seven costates, eq. (21)
    lambda3_final: sp.Expr  # eq. (37), in terms of p(t_f) and t_f


def poisson(A: sp.Expr, B: sp.Expr, x, costate) -> sp.Expr:
    """Poisson bracket ``{A, B}`` with ``dA/dt = {A, H}`` along the canonical flow."""
    return sum(
        sp.diff(A, xi) * sp.diff(B, pi) - sp.diff(A, pi) * sp.diff(B, xi)
        for xi, pi in zip(x, costate, strict=True)
    )


def _solve_linear(equations, unknowns) -> tuple:
    """Solve equations that are linear in ``unknowns``; fail loudly if they are not."""
    matrix, rhs = sp.linear_eq_to_matrix([sp.expand(e) for e in equations], unknowns)
    if any(entry.has(*unknowns) for entry in matrix):
        raise ValueError(f"equations are not linear in {unknowns}")
    solution = matrix.LUsolve(rhs)
    return tuple(sp.cancel(s) for s in solution)


def derive(name: str | SymbolicModel = "as_printed") -> Derivation:
    """Derive the reduced singular-arc TPBVP of model variant ``name`` (or of the
    :class:`~.model.SymbolicModel` given instead of a name).

    Raises
    ------
    ValueError
        If the model is not of the structure the method needs: ``{H^1, H^2}`` not identically
        zero (the controls are not first-order singular, eq. 26), or the switching conditions
        not linear in the costates.
    """
    model = build(name) if isinstance(name, str) else name
    x, psi, u = model.x, model.costate, model.u
    lam1, lam2, lam3, lam4, v1, v2, v3 = psi
    H = model.hamiltonian
    H0 = H.subs({ui: 0 for ui in u})
    Ha = tuple(sp.diff(H, ui) for ui in u)
    if any(sp.simplify(sp.diff(h, ui)) != 0 for h in Ha for ui in u):
        raise ValueError("the Hamiltonian is not affine in the controls")

    bracket_12 = sp.simplify(poisson(Ha[0], Ha[1], x, psi))
    if bracket_12 != 0:
        raise ValueError(
            "the controls are not first-order singular (eq. 26): "
            f"{{H^1, H^2}} = {bracket_12} is not identically zero"
        )

    Ha_dot = tuple(poisson(h, H0, x, psi) for h in Ha)
    drift = tuple(poisson(h, H0, x, psi) for h in Ha_dot)
    kelley = tuple(tuple(poisson(h, hb, x, psi) for hb in Ha) for h in Ha_dot)

    v_alpha = _solve_linear(Ha, (v1, v2))
    on_v = dict(zip((v1, v2), v_alpha, strict=True))
    lambda_alpha = _solve_linear([e.subs(on_v) for e in Ha_dot], (lam1, lam2))

    costate_rhs = tuple(-sp.diff(H, xi) for xi in x)

    # Terminal lambda3: v = 0, lambda4 = 0 (eq. 36), stage 2, then H = 0 (eq. 35).
    at_final = {v1: 0, v2: 0, v3: 0, lam4: 0}
    lam_f = {lam: e.subs(at_final) for lam, e in zip((lam1, lam2), lambda_alpha, strict=True)}
    h_final = H0.subs(at_final).subs(lam_f)
    (lambda3_final,) = _solve_linear([h_final], (lam3,))

    return Derivation(
        model=model,
        switching=Ha,
        switching_dot=Ha_dot,
        bracket_12=bracket_12,
        v_alpha=v_alpha,
        lambda_alpha=lambda_alpha,
        drift=drift,
        kelley=kelley,
        costate_rhs=costate_rhs,
        lambda3_final=sp.factor(lambda3_final),
    )
