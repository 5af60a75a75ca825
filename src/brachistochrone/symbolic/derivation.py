"""Automated derivation of the singular-arc TPBVP (eqs. 20-39) from the state equations.

Nothing here is typed in per model: every formula is obtained from the state equations of
:mod:`.model` (or of a described system, :mod:`.system`) with sympy, by Poisson brackets of
the Hamilton-Pontryagin function ``H = H0 + H^a u_a`` (eqs. 20, 22, 23). With ``x`` the state
and ``psi`` its costate, ``{A, B} = sum_i dA/dx_i dB/dpsi_i - dA/dpsi_i dB/dx_i`` so that
``dA/dt = {A, H}``.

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
   stage values above. ``lambda4`` never enters (``H`` is affine in it with coefficient 1).
   ``lambda1, lambda2`` are not integrated: eq. (31) gives them at every instant, and the flow
   of eq. (21) with the control of eq. (38) keeps ``H^a = 0`` and ``{H^a, H0} = 0``, so they
   are ``lambda1, lambda2`` of eq. (21) whether or not those are constants of the motion. (They
   are, where ``H`` does not depend on ``q1, q2``: the paper's models and every described system
   whose forces ``Q^w`` do not; the reduction does not need it.)
5. Terminal conditions: ``v(t_f) = 0`` and ``lambda4(t_f) = 0`` (eq. 36) put into stage 2 and
   ``H(t_f) = 0`` (eq. 35) give ``lambda3(t_f)`` as a function of ``p(t_f)``, ``t_f`` and, where
   the metric is not diagonal, of the final position ``q(t_f)`` (eq. 37).

The linear systems of stages 1 and 2 are 2x2; they are solved by one of two routes:

closed form
    ``sp.cancel`` of the solution, so that ``v_a`` and ``lambda_a`` are small rational
    functions (the document prints them, the tests compare them with the paper). It is taken
    where the coefficients of ``v`` in ``H^a`` form a diagonal matrix (a diagonal metric,
    ``a^{13} = a^{23} = 0``) and the state equations are rational in ``t``: the paper's models
    (eq. 18) and a described system with linear mass laws, where cancelling takes ~1 s.
staged
    everywhere else (a non-diagonal metric, mass laws such as ``exp(-t/tau)``, where cancelling
    takes from seconds to more than minutes): the entries of the 2x2 system ``S w + r = 0``
    and its right-hand side become symbols of their own, evaluated as a stage before the
    solution ``w = -S^{-1} r`` by Cramer's rule on those symbols (:attr:`Derivation.v_stage`,
    :attr:`Derivation.lambda_stage`); nothing is cancelled, factored or simplified.

``{H^1, H^2} = 0`` is checked numerically, at random points with 30 digits (an analytic
function that vanishes there to 20 digits relative to its terms is taken as zero), and
symbolically only where those points tell nothing (a value not finite or not real).
"""

from __future__ import annotations

import random
from dataclasses import dataclass

import sympy as sp

from ..core.description import PRINTED
from .differentiation import Differentiator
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
    lambda3_final: sp.Expr  # eq. (37), in terms of p(t_f), t_f (and q(t_f) if staged)
    #: Staged route (module docstring): ``(symbol, expr)`` pairs of the entries of the 2x2
    #: system of eq. (30), evaluated before ``v_alpha`` (empty in the closed-form route).
    v_stage: tuple = ()
    #: The same for eq. (31), evaluated after ``v_alpha`` (its entries use ``v1, v2``) and
    #: before ``lambda_alpha``, which is then in ``x, lambda3, v`` and these symbols.
    lambda_stage: tuple = ()


def poisson(A: sp.Expr, B: sp.Expr, x, costate, diff=None) -> sp.Expr:
    """Poisson bracket ``{A, B}`` with ``dA/dt = {A, H}`` along the canonical flow.

    ``diff`` is the :class:`Differentiator` to take the derivatives with (one that has
    already taken some of them saves their time), a new one if not given.
    """
    d = Differentiator() if diff is None else diff
    zero = sp.S.Zero

    def product(a, b):  # a * b, without forming 0 * b or a * 0 where that is 0
        if (a is zero and d.tame(b)) or (b is zero and d.tame(a)):
            return zero
        return a * b

    # One Add of all terms: the same expression as sum() gives, without re-flattening the
    # growing sum at each of the 14 terms (seconds for the brackets of a non-diagonal metric).
    return sp.Add(
        *(
            product(d(A, xi), d(B, pi)) - product(d(A, pi), d(B, xi))
            for xi, pi in zip(x, costate, strict=True)
        )
    )


def _solve_linear(equations, unknowns) -> tuple:
    """Solve equations that are linear in ``unknowns``; fail loudly if they are not."""
    matrix, rhs = sp.linear_eq_to_matrix([sp.expand(e) for e in equations], unknowns)
    if any(entry.has(*unknowns) for entry in matrix):
        raise ValueError(f"equations are not linear in {unknowns}")
    solution = matrix.LUsolve(rhs)
    return tuple(sp.cancel(s) for s in solution)


def _linear_system(equations, unknowns, diff=None) -> tuple[list, list]:
    """``(S, r)`` with ``equations = S unknowns + r``, by differentiation (nothing expanded);
    fail loudly if the equations are not affine in ``unknowns``. ``diff`` as for
    :func:`poisson`."""
    d = Differentiator() if diff is None else diff
    S = [[d(e, w) for w in unknowns] for e in equations]
    if any(entry.has(*unknowns) for row in S for entry in row):
        raise ValueError(f"equations are not linear in {unknowns}")
    r = [e.xreplace(dict.fromkeys(unknowns, sp.Integer(0))) for e in equations]
    return S, r


def _cramer(S, r) -> tuple:
    """``w = -S^{-1} r`` of the 2x2 system ``S w + r = 0``, by Cramer's rule, unexpanded."""
    det = S[0][0] * S[1][1] - S[0][1] * S[1][0]
    return ((S[0][1] * r[1] - S[1][1] * r[0]) / det, (S[1][0] * r[0] - S[0][0] * r[1]) / det)


def _staged_solve(equations, unknowns, tag: str, diff=None) -> tuple[tuple, tuple]:
    """The staged route (module docstring): ``(stage, solution)``, the entries of ``S`` and
    ``r`` as ``(symbol, expr)`` pairs named ``_S{tag}ij``, ``_r{tag}i``, and ``w`` by Cramer's
    rule on those symbols. ``diff`` as for :func:`poisson`."""
    S, r = _linear_system(equations, unknowns, diff)
    S_sym = [[sp.Symbol(f"_S{tag}{i + 1}{j + 1}", real=True) for j in range(2)] for i in range(2)]
    r_sym = [sp.Symbol(f"_r{tag}{i + 1}", real=True) for i in range(2)]
    stage = [(S_sym[i][j], S[i][j]) for i in range(2) for j in range(2)]
    stage += [(r_sym[i], r[i]) for i in range(2)]
    return tuple(stage), _cramer(S_sym, r_sym)


def _closed_form(model: SymbolicModel, Ha, diff) -> bool:
    """Whether the closed-form route is taken (module docstring): the coefficients of ``v1,
    v2`` in ``H^a`` are a diagonal matrix and the state equations are rational in ``t``."""
    v1, v2 = model.costate[4:6]
    diagonal = diff(Ha[0], v2) == 0 and diff(Ha[1], v1) == 0
    return diagonal and all(fi.is_rational_function(model.x[3]) for fi in model.f)


#: The numerical zero test of ``{H^1, H^2}`` (module docstring): points, digits of the
#: arithmetic, and the relative size below which a value is zero (10 digits of margin for the
#: cancellation among its terms).
CHECK_POINTS = 3
CHECK_DIGITS = 30
CHECK_ZERO = 1e-20


def random_point(symbols, seed: int) -> dict:
    """Values in [0.5, 1.5) for ``symbols`` (positive, as the parameters must be), as
    40-digit Floats, from a seeded generator (the same points in every run)."""
    rng = random.Random(seed)
    ordered = sorted(symbols, key=lambda s: s.name)
    return {s: sp.Float(sp.Rational(rng.randrange(500, 1500), 1000), 40) for s in ordered}


def _vanishes(expr: sp.Expr) -> bool | None:
    """``True`` if ``expr`` is zero at :data:`CHECK_POINTS` random points, ``False`` if not,
    ``None`` if a value there is not a finite real number (the points tell nothing)."""
    for seed in range(CHECK_POINTS):
        point = random_point(expr.free_symbols, seed)
        terms = [sp.N(t.xreplace(point), CHECK_DIGITS) for t in sp.Add.make_args(expr)]
        if not all(t.is_number and t.is_extended_real and t.is_finite for t in terms):
            return None
        if abs(sum(terms)) > CHECK_ZERO * sum(abs(t) for t in terms):
            return False
    return True


def _first_order_singular(Ha, x, psi, diff=None) -> sp.Expr:
    """``{H^1, H^2}``, which must vanish identically (eq. 26): ``0`` where it does, else
    :class:`ValueError` naming it."""
    bracket = poisson(Ha[0], Ha[1], x, psi, diff)
    zero = _vanishes(bracket)
    if zero is None:
        bracket = sp.simplify(bracket)
        zero = bracket == 0
    if not zero:
        shown = bracket if sp.count_ops(bracket) < 100 else "an expression"
        raise ValueError(
            "the controls are not first-order singular (eq. 26): "
            f"{{H^1, H^2}} = {shown} is not identically zero"
        )
    return sp.Integer(0)


def derive(name: str | SymbolicModel = PRINTED) -> Derivation:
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
    diff = Differentiator()  # one for all: the brackets share the derivatives of H0
    Ha = tuple(diff(H, ui) for ui in u)
    second = (diff(h, ui) for h in Ha for ui in u)
    if any(e != 0 and sp.simplify(e) != 0 for e in second):
        raise ValueError("the Hamiltonian is not affine in the controls")

    bracket_12 = _first_order_singular(Ha, x, psi, diff)

    Ha_dot = tuple(poisson(h, H0, x, psi, diff) for h in Ha)
    drift = tuple(poisson(h, H0, x, psi, diff) for h in Ha_dot)
    kelley = tuple(tuple(poisson(h, hb, x, psi, diff) for hb in Ha) for h in Ha_dot)
    costate_rhs = tuple(-diff(H, xi) for xi in x)
    at_final = {v1: 0, v2: 0, v3: 0, lam4: 0}

    if _closed_form(model, Ha, diff):
        v_alpha = _solve_linear(Ha, (v1, v2))
        on_v = dict(zip((v1, v2), v_alpha, strict=True))
        lambda_alpha = _solve_linear([e.subs(on_v) for e in Ha_dot], (lam1, lam2))
        # Terminal lambda3: v = 0, lambda4 = 0 (eq. 36), stage 2, then H = 0 (eq. 35).
        lam_f = {lam: e.subs(at_final) for lam, e in zip((lam1, lam2), lambda_alpha, strict=True)}
        h_final = H0.subs(at_final).subs(lam_f)
        (lambda3_final,) = _solve_linear([h_final], (lam3,))
        lambda3_final = sp.factor(lambda3_final)
        v_stage = lambda_stage = ()
    else:
        v_stage, v_alpha = _staged_solve(Ha, (v1, v2), "v", diff)
        lambda_stage, lambda_alpha = _staged_solve(Ha_dot, (lam1, lam2), "l", diff)
        # Terminal lambda3 as above, with the (small) entries at v = 0 put in, not staged.
        final_dot = [e.xreplace(at_final) for e in Ha_dot]
        lam_f_values = _cramer(*_linear_system(final_dot, (lam1, lam2), diff))
        lam_f = dict(zip((lam1, lam2), lam_f_values, strict=True))
        h_final = H0.xreplace(at_final).xreplace(lam_f)
        ((c3,),), (rest,) = _linear_system([h_final], (lam3,), diff)
        lambda3_final = -rest / c3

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
        lambda3_final=lambda3_final,
        v_stage=v_stage,
        lambda_stage=lambda_stage,
    )
