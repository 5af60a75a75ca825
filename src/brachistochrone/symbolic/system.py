"""The state equations (16)-(17) of a described system, derived by the paper's route, eqs. (3)-(17).

Math
----
A system description (:mod:`brachistochrone.core.description`) gives a body of mass ``M_b``
and inertia ``I_C`` about its centre ``C`` and points ``l`` at ``s_l = (xi_l, eta_l)`` in the
body frame with masses ``m_l(t)`` and relative velocities ``w_l(t)`` of their expelled
particles (body frame). With ``Rot(q3)`` the rotation by ``q3`` and ``J s = (-eta, xi)``:

- positions ``r_C = (q1, q2)``, ``r_l = r_C + Rot(q3) s_l``; so ``dr_l/dq1 = e_x``,
  ``dr_l/dq2 = e_y``, ``dr_l/dq3 = Rot(q3) J s_l``; ``r_l`` has no explicit ``t``.
- kinetic energy ``T = 1/2 M_b |v_C|^2 + 1/2 I_C q3'^2 + sum_l 1/2 m_l |v_l|^2 =
  1/2 a_ij q^i' q^j'`` (eq. 3), exactly quadratic in ``q'``, with the metric
  ``a_ij(q, t) = M_b (dr_C/dq^i . dr_C/dq^j) + I_C d_i3 d_j3 + sum_l m_l(t) dr_l/dq^i .
  dr_l/dq^j``. Dot products are formed with ``Rot^T Rot = 1`` applied exactly (a vector is
  kept as a fixed-frame part plus ``Rot(q3)`` times a body-frame part), so no
  ``sin^2 + cos^2`` is left to simplify.
- Christoffel symbols of the first kind ``G_i,kr = 1/2 (d_k a_ir + d_r a_ik - d_i a_kr)``;
  those of the second kind are ``Gamma^d_kr = a^di G_i,kr`` (:func:`christoffel`).
- ``da_ij/dt`` of eq. (7) is the **partial** time derivative of the metric at fixed ``q``
  (the paper writes it with a dot): Lagrange's equations
  ``d/dt(a_ij q^j') - 1/2 d_i a_kr q^k' q^r' = Q_i`` give
  ``a_ij q^j'' + G_i,kr q^k' q^r' + (d_t a_ij) q^j' = Q_i``, the total derivative along the
  motion having been split into ``d_k a_ij q^k'`` (the Christoffel part) and ``d_t a_ij``.
- ``Q^var_i = sum_l m_l' (v_l + v_l^rel) . dr_l/dq^i`` (eq. 10) with
  ``v_l^rel = Rot(q3) w_l`` in the fixed frame.
- ``Pi = g (M_b y_C + sum_l m_l y_l)`` (eq. 5, gravity along ``-y``); ``Pi(q0)`` need not
  be 0. ``Q^w_i`` are the description's forces (eq. 6).
- with ``p = q'`` (eq. 16) and the covariant forces
  ``F_i = -(d_t a_ij) p^j - G_i,kr p^k p^r - d_i Pi + Q^w_i + Q^var_i``:
  ``c^d = a^di F_i`` and ``d^ad = a^ad - a^3d p^a / p^3`` (eq. 17), which is eq. (17) with
  ``a^di G_i,kr = Gamma^d_kr``; the control moment is ``u3 = -(u_a p^a)/p^3`` (eq. 15).

The metric has the structure of one rigid body carrying points: ``a_11 = a_22 = m`` (the
total mass), ``a_12 = 0``, ``(a_13, a_23) = Rot(q3) J S`` with ``S = sum_l m_l s_l`` the first
moment about ``C`` (body frame), ``a_33 = I_C + sum_l m_l |s_l|^2``. Since
``a_13^2 + a_23^2 = |S|^2``, ``det a = m D`` with ``D = m a_33 - |S|^2 = m I_G > 0`` (``I_G``
the inertia about the mass centre), and the inverse is, exactly and unexpanded,
``a^11 = 1/m + a_13^2/(m D)``, ``a^12 = a_13 a_23/(m D)``, ``a^13 = -a_13/D``,
``a^22 = 1/m + a_23^2/(m D)``, ``a^23 = -a_23/D``, ``a^33 = m/D``: no trigonometric
identity is left to simplify, and where ``S = 0`` (the paper's disk) ``a^11 = 1/a_11`` and
``a^33 = 1/a_33`` fall out of sympy's own arithmetic. Only the small covariant forces ``F_i``
are expanded (``expand_mul``), so that the ``d_t a`` term and the ``m' v_l`` part of
``Q^var`` cancel term by term (they are equal: both are ``sum_l m_l' dr_l/dq^i . v_l``);
nothing is cancelled, factored or simplified.

Symbols are made from the checked trees of the description node by node (:func:`to_sympy`);
no text is given to ``sympify``, so a parameter named ``I``, ``E``, ``N``, ``S`` or ``beta``
is a plain ``Symbol``. The state, costate and control symbols are those of
:func:`.model.symbols`; an equation parameter whose ``sign`` is ``positive`` or
``nonnegative`` is a positive symbol (as every parameter of :func:`.model.symbols`), any other
a real one.

:func:`mechanics` returns every quantity above, and the points' positions, mass laws and
kinetic energies, so that the derivation document prints each step from ``T`` to eq. (17)
as it was derived (:func:`.document.system_steps`).

The module is ~400 lines, most of them the math above and the one function that forms each
quantity of eqs. (3)-(17) in turn; splitting it would split the chain of one derivation.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..core.description import SystemDescription
from ..core.expressions import COORDINATES, TIME, fold
from .model import SymbolicModel, build, symbols

_FUNCTIONS = {
    "sin": sp.sin,
    "cos": sp.cos,
    "tan": sp.tan,
    "asin": sp.asin,
    "acos": sp.acos,
    "atan": sp.atan,
    "sinh": sp.sinh,
    "cosh": sp.cosh,
    "tanh": sp.tanh,
    "exp": sp.exp,
    "log": sp.log,
    "sqrt": sp.sqrt,
}


def to_sympy(tree: tuple, names: dict) -> sp.Expr:
    """The sympy expression of a checked tree (:mod:`brachistochrone.core.expressions`).

    ``names`` maps every name the tree uses to its sympy object. An integer is an
    ``Integer``; a decimal with an integral value (``2.0``) too, else a ``Float``.
    """

    def number(value):
        if isinstance(value, float):
            return sp.Integer(int(value)) if value.is_integer() else sp.Float(value)
        return sp.Integer(value)

    return fold(
        tree,
        number=number,
        symbol=names.__getitem__,
        pi=sp.pi,
        call=lambda name, arg: _FUNCTIONS[name](arg),
        power=lambda a, b: a**b,
    )


def parameter_symbols(desc: SystemDescription) -> dict:
    """``name -> Symbol`` of every parameter, in declaration order (see the module
    docstring for the assumptions)."""
    return {
        name: sp.Symbol(name, positive=True)
        if p.sign in ("positive", "nonnegative")
        else sp.Symbol(name, real=True)
        for name, p in desc.parameters.items()
    }


def final_position(desc: SystemDescription) -> tuple:
    """The final position ``q(t_f)`` of eq. (13) in the parameters' symbols (which may
    include parameters outside the equations' ``par``, as the paper's ``a``)."""
    names = parameter_symbols(desc)
    return tuple(to_sympy(e.tree, names) for e in desc.final)


class _Vector:
    """A plane vector ``fixed + Rot(q3) body``, its two parts kept apart (see the module
    docstring)."""

    def __init__(self, fixed=(0, 0), body=(0, 0)):
        self.fixed = tuple(sp.sympify(v) for v in fixed)
        self.body = tuple(sp.sympify(v) for v in body)

    def __add__(self, other):
        return _Vector(
            [a + b for a, b in zip(self.fixed, other.fixed, strict=True)],
            [a + b for a, b in zip(self.body, other.body, strict=True)],
        )

    def scaled(self, factor):
        return _Vector([factor * v for v in self.fixed], [factor * v for v in self.body])

    def dot(self, other, angle) -> sp.Expr:
        c, s = sp.cos(angle), sp.sin(angle)

        def mixed(f, b):  # f . Rot b
            return f[0] * (c * b[0] - s * b[1]) + f[1] * (s * b[0] + c * b[1])

        return (
            _dot2(self.fixed, other.fixed)
            + mixed(self.fixed, other.body)
            + mixed(other.fixed, self.body)
            + _dot2(self.body, other.body)
        )

    def x(self, angle) -> sp.Expr:
        """The ``x`` component in the fixed frame."""
        return self.fixed[0] + sp.cos(angle) * self.body[0] - sp.sin(angle) * self.body[1]

    def y(self, angle) -> sp.Expr:
        """The ``y`` component in the fixed frame."""
        return self.fixed[1] + sp.sin(angle) * self.body[0] + sp.cos(angle) * self.body[1]


def _dot2(a, b) -> sp.Expr:
    return a[0] * b[0] + a[1] * b[1]


def _zero_or(expr: sp.Expr) -> sp.Expr:
    """``0`` where ``expr`` vanishes identically (seen after ``expand_mul``), else ``expr``
    as it is (so that an entry such as ``R sin q3 m - R sin q3 m`` written in two forms is
    an exact zero)."""
    return sp.Integer(0) if sp.expand_mul(expr) == 0 else expr


@dataclass(frozen=True)
class MassPoint:
    """One point of the description as :func:`mechanics` uses it; vectors are ``(x, y)`` in
    the fixed frame (what the derivation document prints, :func:`.document.system_steps`)."""

    name: str
    at: tuple  # (xi_l, eta_l), body frame
    position: tuple  # r_l = r_C + Rot(q3) s_l
    mass: sp.Expr  # m_l(t)
    rate: sp.Expr  # m_l'
    v_rel: tuple  # v_l^rel = Rot(q3) w_l
    kinetic: sp.Expr  # 1/2 m_l |v_l|^2


@dataclass(frozen=True)
class Mechanics:
    """The quantities of eqs. (3)-(17) for one description (see the module docstring).

    Matrices are tuples of tuples; indices run over ``q1, q2, q3``. ``d[a][k]`` is
    ``d^{a k}`` of eq. (17) (``a`` the control, ``k`` the equation).
    """

    q: tuple
    p: tuple
    t: sp.Symbol
    par: dict
    masses: tuple  # m_l(t)
    metric: tuple  # a_ij
    metric_dt: tuple  # partial d a_ij / dt
    christoffel_first: tuple  # G_i,kr
    kinetic: sp.Expr  # T
    potential: sp.Expr  # Pi
    q_var: tuple  # eq. (10)
    q_w: tuple  # eq. (6)
    covariant: tuple  # F_i
    total_mass: sp.Expr  # m = M_b + sum m_l
    first_moment: tuple  # S = sum m_l s_l, body frame
    inverse: tuple  # a^ij
    reduced_determinant: sp.Expr  # D = m a_33 - |S|^2, det a = m D
    c: tuple  # eq. (17)
    d: tuple  # eq. (17)
    u3: sp.Expr  # eq. (15)
    body_kinetic: sp.Expr  # 1/2 M_b |v_C|^2 + 1/2 I_C q3'^2
    points: tuple  # MassPoint of each point


def mechanics(desc: SystemDescription) -> Mechanics:
    """Every quantity of eqs. (3)-(17) of the system ``desc`` (see the module docstring)."""
    x, _costate, u, _par = symbols()
    q, t, p = x[:3], x[3], x[4:]
    par = parameter_symbols(desc)
    names = {**par, TIME: t, **dict(zip(COORDINATES, q, strict=True))}

    def expr(e):
        return to_sympy(e.tree, names)

    phi = q[2]
    body_mass, inertia = expr(desc.body.mass), expr(desc.body.inertia)
    g = expr(desc.gravity)
    translations = (_Vector(fixed=(1, 0)), _Vector(fixed=(0, 1)))
    points = []
    for point in desc.points:
        xi, eta = (expr(e) for e in point.at)
        partials = (*translations, _Vector(body=(-eta, xi)))  # dr_l/dq^i
        points.append(
            {
                "at": _Vector(fixed=(q[0], q[1]), body=(xi, eta)),
                "s": (xi, eta),
                "partials": partials,
                "mass": expr(point.mass),
                "v_rel": _Vector(body=tuple(expr(e) for e in point.v_rel)),
            }
        )
    masses = tuple(pt["mass"] for pt in points)

    # The metric from the kinematics (module docstring): a_11 = a_22 = m, a_12 = 0,
    # (a_13, a_23) = Rot(q3) J S with S the first moment about C, a_33 = I_C + sum m_l |s_l|^2.
    total = body_mass + sum(masses, sp.Integer(0))
    moment = tuple(
        _zero_or(sum((pt["mass"] * pt["s"][j] for pt in points), sp.Integer(0))) for j in range(2)
    )
    rotational = inertia + sum((pt["mass"] * _dot2(pt["s"], pt["s"]) for pt in points), 0)
    coupling = _Vector(body=(-moment[1], moment[0]))  # dr/dq3 summed: Rot(q3) J S
    a13, a23 = (coupling.dot(e, phi) for e in translations)
    zero = sp.Integer(0)
    a = ((total, zero, a13), (zero, total, a23), (a13, a23, rotational))
    # The inverse: with |(a_13, a_23)|^2 = |S|^2 (Rot^T Rot = 1), det a = m D where
    # D = m a_33 - |S|^2 = m I_G > 0 (I_G: the inertia about the centre of mass).
    reduced = total * rotational - _dot2(moment, moment)
    inv = (
        (1 / total + a13**2 / (total * reduced), a13 * a23 / (total * reduced), -a13 / reduced),
        (a13 * a23 / (total * reduced), 1 / total + a23**2 / (total * reduced), -a23 / reduced),
        (-a13 / reduced, -a23 / reduced, total / reduced),
    )
    a_dt = tuple(tuple(sp.diff(a[i][j], t) for j in range(3)) for i in range(3))
    da = [[[sp.diff(a[i][j], qk) for qk in q] for j in range(3)] for i in range(3)]
    gamma = tuple(
        tuple(
            tuple(sp.Rational(1, 2) * (da[i][r][k] + da[i][k][r] - da[k][r][i]) for r in range(3))
            for k in range(3)
        )
        for i in range(3)
    )

    kinetic = sp.Rational(1, 2) * sum(a[i][j] * p[i] * p[j] for i in range(3) for j in range(3))
    potential = g * (body_mass * q[1] + sum(pt["mass"] * pt["at"].y(phi) for pt in points))

    def velocity(pt):
        v = _Vector()
        for pi_, part in zip(p, pt["partials"], strict=True):
            v = v + part.scaled(pi_)
        return v

    q_var = tuple(
        sum(
            (
                sp.diff(pt["mass"], t) * (velocity(pt) + pt["v_rel"]).dot(pt["partials"][i], phi)
                for pt in points
            ),
            sp.Integer(0),
        )
        for i in range(3)
    )
    q_w = tuple(expr(e) for e in desc.forces)
    covariant = tuple(
        sp.expand_mul(
            -sum(a_dt[i][j] * p[j] for j in range(3))
            - sum(gamma[i][k][r] * p[k] * p[r] for k in range(3) for r in range(3))
            - sp.diff(potential, q[i])
            + q_w[i]
            + q_var[i]
        )
        for i in range(3)
    )
    c = tuple(sum(inv[k][i] * covariant[i] for i in range(3)) for k in range(3))
    d = tuple(tuple(inv[al][k] - inv[2][k] * p[al] / p[2] for k in range(3)) for al in range(2))
    u3 = -(u[0] * p[0] + u[1] * p[1]) / p[2]

    def kinetic_of(pt):  # 1/2 m_l |v_l|^2, the 1/2 not distributed over m_l
        v = velocity(pt)
        return sp.Mul(sp.Rational(1, 2), pt["mass"], v.dot(v, phi))

    return Mechanics(
        q=q,
        p=p,
        t=t,
        par=par,
        masses=masses,
        metric=a,
        metric_dt=a_dt,
        christoffel_first=gamma,
        kinetic=kinetic,
        potential=potential,
        q_var=q_var,
        q_w=q_w,
        covariant=covariant,
        total_mass=total,
        first_moment=moment,
        inverse=inv,
        reduced_determinant=reduced,
        c=c,
        d=d,
        u3=u3,
        body_kinetic=sp.Rational(1, 2) * body_mass * (p[0] ** 2 + p[1] ** 2)
        + sp.Rational(1, 2) * inertia * p[2] ** 2,
        points=tuple(
            MassPoint(
                name=point.name,
                at=pt["s"],
                position=(pt["at"].x(phi), pt["at"].y(phi)),
                mass=pt["mass"],
                rate=sp.diff(pt["mass"], t),
                v_rel=(pt["v_rel"].x(phi), pt["v_rel"].y(phi)),
                kinetic=kinetic_of(pt),
            )
            for point, pt in zip(desc.points, points, strict=True)
        ),
    )


def christoffel(mech: Mechanics) -> tuple:
    """Christoffel symbols of the second kind ``Gamma^d_kr = a^di G_i,kr`` (eq. 7),
    ``[d][k][r]``."""
    inv, gamma = mech.inverse, mech.christoffel_first
    return tuple(
        tuple(
            tuple(sum(inv[dd][i] * gamma[i][k][r] for i in range(3)) for r in range(3))
            for k in range(3)
        )
        for dd in range(3)
    )


def state_equations(desc: SystemDescription, mech: Mechanics | None = None) -> SymbolicModel:
    """The derived model of ``desc``: ``x' = f(x, u)`` of eq. (16) with eq. (17).

    ``par`` holds the equation parameters (:meth:`SystemDescription.equation_parameters`) in
    declaration order; ``energy`` is ``T + Pi``; ``hamiltonian`` is ``-1 + costate . f``
    (eq. 20), as in :func:`.model.build`. ``mech`` is :func:`mechanics` of ``desc`` where the
    caller has it already.
    """
    x, costate, u, _par = symbols()
    mech = mechanics(desc) if mech is None else mech
    p = mech.p
    f = (
        *p,
        sp.Integer(1),
        *(mech.c[k] + sum(mech.d[al][k] * u[al] for al in range(2)) for k in range(3)),
    )
    par = tuple(mech.par[name] for name in desc.equation_parameters())
    energy = mech.kinetic + mech.potential
    hamiltonian = -1 + sum(ci * fi for ci, fi in zip(costate, f, strict=True))
    return SymbolicModel(desc.name, x, costate, u, par, f, energy, hamiltonian)


def models(desc: SystemDescription) -> dict:
    """``variant -> SymbolicModel`` of every model of ``desc``, in the order of
    :attr:`~brachistochrone.core.description.SystemDescription.model_variants`: the derived
    equations under the name the file gives them (key ``derived``), and those the file
    declares (``as_printed``: eq. (18) as printed, :func:`.model.build`)."""
    return {
        name: state_equations(desc) if desc.is_derived(name) else build(name)
        for name in desc.model_variants
    }
