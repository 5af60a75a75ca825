"""The model's sympy expressions as functions for numeric tools that are not generated code.

The audit needs a few derived quantities outside the generated module: the energy gradient
(transversality, eqs. 33-34), the weight of the quadratic form the controls conserve, and the
state equations on another tool's symbols (the direct method, on CasADi's): the paper's two
models' (:func:`state_equations_on`) and a described system's, derived for any metric
(:func:`system_equations_on`). They are made here, so that sympy stays in this layer; the
numeric tool passes in its own ``sin, cos, sqrt`` (and whatever else the equations call).
"""

from __future__ import annotations

import functools

import sympy as sp

from .model import SymbolicModel, build


@functools.cache
def energy_gradient(model: str):
    """``grad(x, par) -> [dE/dp1, dE/dp2, dE/dp3]`` of the energy (12), on Python floats."""
    m = build(model)
    gradient = [sp.diff(m.energy, p) for p in m.x[4:]]
    return sp.lambdify([m.x, m.par], gradient, modules="math")


@functools.cache
def invariant_weight(model: str) -> sp.Expr:
    """Weight ``c`` of the form ``K = W (p1^2 + p2^2 + c p3^2) / 2`` the controls conserve.

    The control terms of the state equations are ``(u1, u2, -(u1 p1 + u2 p2) / (c p3)) / W``,
    so ``dK/dp . (control terms) = 0``: the controls turn ``p`` on a level set of ``K``.
    ``c = R^2`` makes ``K`` the kinetic energy of eq. (4) (``consistent``); eq. (18) as printed
    has ``c = 1``, so its controls conserve ``|p|^2``, not the energy.
    """
    m = build(model)
    p1, p3 = m.x[4], m.x[6]
    u1 = m.u[0]
    translational = sp.diff(m.f[4], u1)  # 1 / W
    moment = sp.simplify(-sp.diff(m.f[6], u1) * p3 / p1)  # 1 / (W c)
    return sp.simplify(translational / moment)


def invariant_weight_value(model: str, physical) -> float:
    """:func:`invariant_weight` at the parameter values ``physical`` (``Params.physical``)."""
    values = dict(zip(build(model).par, physical, strict=True))
    return float(invariant_weight(model).subs(values))


def with_control_moment(model: str) -> tuple[SymbolicModel, sp.Symbol, list]:
    """State equations of ``model`` with the control moment ``u3`` as a third control.

    Each variant's ``p3'`` is affine in ``(u1, u2)`` with coefficients ``-c p_a / p3`` (the
    moment ``u3 = -(u1 p1 + u2 p2) / p3`` of eq. 15 acting through ``c``); ``c`` is read off
    the model and ``p3' = p3'(u = 0) + c u3`` replaces the elimination.

    Returns
    -------
    m, u3, f : the model, the symbol ``u3`` and the expressions ``f(x, u1, u2, u3)``.
    """
    m = build(model)
    p1, p2, p3 = m.x[4:]
    u1, u2 = m.u
    u3 = sp.Symbol("u3", real=True)
    f = list(m.f)
    c = sp.simplify(-sp.diff(f[6], u1) * p3 / p1)
    if c.has(p1, p2, p3) or sp.simplify(sp.diff(f[6], u2) + c * p2 / p3) != 0:
        raise ValueError(f"model {model}: p3' is not of the form p3'(u=0) - c (u . p) / p3")
    f[6] = f[6].subs({u1: 0, u2: 0}) + c * u3
    return m, u3, f


def _evaluate_on(symbols, exprs, args, functions: dict, cse: bool = False):
    """Evaluate sympy ``exprs`` of ``symbols`` on another tool's symbols ``args`` (their common
    subexpressions computed once where ``cse``)."""
    fn = sp.lambdify(symbols, exprs, modules=[functions, "math"], cse=cse)
    return fn(*args)


def state_equations_on(model: str, physical, x, u, functions: dict) -> tuple[list, object]:
    """``(f, E)``: the state equations with ``u3`` (:func:`with_control_moment`) and the energy
    (12) at the parameter values ``physical``, evaluated on the symbols ``x`` (7) and ``u`` (3)
    of a numeric tool whose ``sin``, ``cos`` and ``sqrt`` are ``functions``."""
    m, u3, f = with_control_moment(model)
    values = dict(zip(m.par, physical, strict=True))
    rates = _evaluate_on([*m.x, *m.u, u3], [fi.subs(values) for fi in f], [*x, *u], functions)
    energy = _evaluate_on(list(m.x), m.energy.subs(values), list(x), functions)
    return rates, energy


def system_with_control_moment(desc) -> tuple[SymbolicModel, sp.Symbol, list]:
    """The derived state equations of the described system ``desc`` with the control moment
    ``u3`` as a third control, for any metric (``a_13``, ``a_23`` need not vanish).

    The controls are covariant generalized forces: ``p^k' = c^k + a^{ki} u_i`` (eq. 7 with
    ``Q_i = u_i``), ``u3`` entering through the inverse metric as ``u1`` and ``u2`` do.
    Eliminating ``u3`` by the zero-power constraint (11) ``u_i p^i = 0`` gives eq. (17)'s
    ``d^{ak} u_a``, the equations the indirect method solves
    (:func:`.system.state_equations`); here (11) is left to the caller, a path constraint.

    Returns
    -------
    m, u3, f : the derived model, the symbol ``u3`` and the expressions ``f(x, u1, u2, u3)``.
    """
    from .system import mechanics, state_equations

    mech = mechanics(desc)
    m = state_equations(desc, mech)
    u3 = sp.Symbol("u3", real=True)
    controls = (*m.u, u3)
    moving = [mech.c[k] + sum(mech.inverse[k][i] * controls[i] for i in range(3)) for k in range(3)]
    return m, u3, [*m.f[:4], *moving]


def system_equations_on(desc, physical, x, u, functions: dict) -> tuple[list, object]:
    """``(f, E)`` of :func:`state_equations_on` for the described system ``desc``: its derived
    equations with ``u3`` (:func:`system_with_control_moment`) and its energy (12), ``T +
    Pi``, at the equation parameters' values ``physical`` (``System.physical``)."""
    m, u3, f = system_with_control_moment(desc)
    values = dict(zip(m.par, physical, strict=True))
    exprs = [sp.sympify(fi).subs(values) for fi in f]
    rates = _evaluate_on([*m.x, *m.u, u3], exprs, [*x, *u], functions, cse=True)
    energy = _evaluate_on(list(m.x), m.energy.subs(values), list(x), functions, cse=True)
    return rates, energy
