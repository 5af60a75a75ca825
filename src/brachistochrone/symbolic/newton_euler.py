"""A second route to the equations of motion of a described system: Newton-Euler with
Meshchersky's thrust, independent of the metric, the Christoffel symbols and eq. (10).

Math
----
Each point ``l`` of mass ``m_l(t)`` obeys Meshchersky's equation
``m_l a_l = F_l + m_l g_vec + m_l' v_l^rel`` (the particles it expels leave at ``v_l^rel``
relative to it; ``F_l`` is the force the body exerts on it), and the body
``M_b a_C = -sum_l F_l + M_b g_vec + u`` with the control force ``u = (u1, u2)`` (eq. 14)
and the non-potential force ``(Q^w_1, Q^w_2)`` at ``C``. Summed, the internal forces cancel:

- linear momentum: ``M_b a_C + sum_l m_l a_l = m g_vec + sum_l m_l' v_l^rel + u + Q^w``;
- angular momentum about ``C`` (the body's own centre, so its own term is ``I_C phi''``):
  ``I_C phi'' + sum_l rho_l x m_l a_l = sum_l rho_l x (m_l g_vec + m_l' v_l^rel) + u3 + Q^w_3``
  with ``rho_l = r_l - r_C`` and the control moment ``u3 = -(u1 q1' + u2 q2')/q3'``
  (eqs. 11, 15).

The accelerations ``a_C``, ``a_l`` are formed by :mod:`sympy.physics.mechanics` (frames
``N`` fixed and ``B`` turned by ``q3`` about ``N.z``, points ``C`` and ``l``, the two-point
theorem). The three scalar equations are linear in ``q''``; they are solved by LU
(:func:`accelerations`), giving ``q'' = c + d u`` in the symbols of
:func:`brachistochrone.symbolic.model.symbols` (``q'`` as ``p``, ``t`` as ``q4``), to be compared
with eq. (17) of :mod:`.system`.
"""

from __future__ import annotations

import sympy as sp
from sympy.physics import mechanics as me

from ..core.description import SystemDescription
from ..core.expressions import COORDINATES, TIME
from .model import symbols
from .system import parameter_symbols, to_sympy


def balance(desc: SystemDescription):
    """The momentum balances of ``desc`` as ``(A, b, qdd)``: ``A qdd = b`` with ``A`` a 3x3
    sympy Matrix, in the model's symbols (see the module docstring)."""
    x, _costate, u, _par = symbols()
    q_s, t_s, p_s = x[:3], x[3], x[4:]
    t = me.dynamicsymbols._t
    q = me.dynamicsymbols("q1 q2 q3")
    qd = [qi.diff(t) for qi in q]
    names = {**parameter_symbols(desc), TIME: t, **dict(zip(COORDINATES, q, strict=True))}

    def expr(e):
        return to_sympy(e.tree, names)

    frame_n = me.ReferenceFrame("N")
    frame_b = me.ReferenceFrame("B")
    frame_b.orient_axis(frame_n, frame_n.z, q[2])
    origin = me.Point("O")
    origin.set_vel(frame_n, 0)
    centre = origin.locatenew("C", q[0] * frame_n.x + q[1] * frame_n.y)
    centre.set_vel(frame_n, qd[0] * frame_n.x + qd[1] * frame_n.y)
    centre.set_acc(frame_n, qd[0].diff(t) * frame_n.x + qd[1].diff(t) * frame_n.y)

    g = expr(desc.gravity)
    down = -g * frame_n.y
    body_mass, inertia = expr(desc.body.mass), expr(desc.body.inertia)
    u3 = -(u[0] * qd[0] + u[1] * qd[1]) / qd[2]  # eq. (15)
    forces = [expr(e) for e in desc.forces]

    momentum = body_mass * centre.acc(frame_n)  # sum of m a
    loads = body_mass * down + (u[0] + forces[0]) * frame_n.x + (u[1] + forces[1]) * frame_n.y
    angular = inertia * qd[2].diff(t) * frame_n.z  # about C
    torques = (u3 + forces[2]) * frame_n.z
    for point in desc.points:
        xi, eta = (expr(e) for e in point.at)
        rho = xi * frame_b.x + eta * frame_b.y
        particle = centre.locatenew(point.name, rho)
        particle.v2pt_theory(centre, frame_n, frame_b)
        acc = particle.a2pt_theory(centre, frame_n, frame_b)
        mass = expr(point.mass)
        thrust = mass.diff(t) * sum(
            (expr(e) * axis for e, axis in zip(point.v_rel, (frame_b.x, frame_b.y), strict=True)),
            me.Vector(0),
        )
        momentum += mass * acc
        loads += mass * down + thrust
        angular += rho.cross(mass * acc)
        torques += rho.cross(mass * down + thrust)

    equations = [
        (momentum - loads).dot(frame_n.x),
        (momentum - loads).dot(frame_n.y),
        (angular - torques).dot(frame_n.z),
    ]
    qdd = sp.symbols("qdd1 qdd2 qdd3", real=True)
    to_model = {qd[i].diff(t): qdd[i] for i in range(3)}
    to_model.update({qd[i]: p_s[i] for i in range(3)})
    to_model.update({q[i]: q_s[i] for i in range(3)})
    equations = [me.msubs(e, to_model).subs(t, t_s) for e in equations]
    A, b = sp.linear_eq_to_matrix(equations, qdd)
    return A, b, qdd


def accelerations(desc: SystemDescription) -> tuple:
    """``(q1'', q2'', q3'')`` of ``desc`` by Newton-Euler, solved by LU, unsimplified."""
    A, b, _qdd = balance(desc)
    return tuple(A.LUsolve(b))
