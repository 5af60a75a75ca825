r"""The paper's disk written by hand: the rolling's hand-written body and its one fixture.

The realization rolls the described body, its rolling terms generated from
``config/systems/paper.yaml`` (:mod:`brachistochrone.symbolic.rolling_code`); this is the same
body typed in (eq. 4: ``W = M + 2 m``, ``m = m0 - k t``, inertia ``W R^2``; eq. 18's thrust
read consistently), rolled by the hand-written :class:`Body` below (a rigid body of linearly
varying mass, its centre of mass at C), against which the generated path is checked; the
same body rolls the curves given directly (a disk on an incline). The geometry (the pose from
the two curves) is :mod:`brachistochrone.realization.rolling`'s.

Dynamics of the hand-written body: one degree of freedom
--------------------------------------------------------
The body has mass ``W(t) = W0 + Wdot t`` and moment of inertia ``W rho^2`` about ``C``
(the paper's disk of eq. 4 is one). With ``q = (x_C, y_C, phi)`` and
``A = diag(1, 1, rho^2)`` the variable-mass equations (7)-(10) reduce to
``W A q'' = F + Q_reaction`` (the ``mdot v . dr/dq`` terms of eq. 10 cancel ``a^{-1} adot qdot``
of eq. 7, see :mod:`brachistochrone.postprocess.kinematics`), with ``F`` the generalized
active force: gravity ``-W g j`` and the thrust of the expelled particles. On the constraint
``q = Q(sigma)`` the reaction, applied at the instantaneous centre, does no work:
``Q_reaction . Q' = 0``. Projecting on ``Q'``,

.. math:: W \left(G \ddot\sigma + \tfrac12 G' \dot\sigma^2\right) = Q'^T F,
          \qquad G = Q'^T A Q' = \varphi'^2 (|d|^2 + \rho^2).

It is integrated in the kinetic speed ``u = sqrt(G) sigma_dot`` (``T = W u^2 / 2``):

.. math::
    \dot\sigma = \frac{u}{\sqrt G}, \qquad
    \dot u = \frac{Q'^T F}{W \sqrt G}
           = \operatorname{sign}(\varphi')\,\frac{M_C + d \times F_{xy}}{W \sqrt{|d|^2 + \rho^2}}

(the moment of the active forces about the contact over the root of the inertia about it).
This form needs ``Q'`` only (no ``G'``, so no third derivative of the curves) and stays regular
where ``u`` passes through zero (the body stalls and turns back).

Reaction of the track. With ``omega = phi' sigma_dot`` and ``S = sqrt(|d|^2 + rho^2)``,
``omega = sign(phi') u / S`` and, since ``d(|d|^2)/dt = -2 sigma_dot d . b'``,
``omega_dot = sign(phi') (u_dot / S + u sigma_dot (d . b') / S^3)``. The acceleration of C
follows from ``v_C = omega J d`` and ``d_dot = v_C - b' sigma_dot``:
``a_C = omega_dot J d - omega^2 d - omega sigma_dot J b'``. Newton's law for C gives the
reaction ``F_c = W a_C - F_xy``; the moment balance about C with ``F_c`` applied at the contact,
``W rho^2 omega_dot = M_C - d x F_c``, then holds identically if the 1-DOF equation is right
(its residual is reported, a check). ``F_c`` is resolved on the base tangent ``b'/|b'|`` and
its normal, the tangent turned by -90 degrees as in eq. (44):
``F_T = F_c . b'/|b'|``, ``F_N = (F_x b'_y - F_y b'_x) / |b'|``; the friction coefficient
needed is ``|F_T| / F_N``.

Energy balance. With ``E = T + Pi = W u^2 / 2 + W g y_C``, along the motion

.. math:: \dot E = P_{thrust} + \dot W \left(\tfrac12 u^2 + g\, y_C\right), \qquad
          P_{thrust} = v_C \cdot F_{thrust} + \omega M_{thrust},

(the reaction does no work; the last term is the explicit change of mass in ``T`` and ``Pi``).
The right-hand side is integrated alongside as ``w(t)``, with ``v_C`` from ``C'``, and
``E(t) - E(0) - w(t)`` (with ``E`` from the pose ``C(sigma)`` itself) is reported: it checks
that ``C'`` is the derivative of ``C`` and that the power of ``u_dot`` is the power of ``F``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from brachistochrone.core.description import load
from brachistochrone.realization.rolling import (
    Branch,
    CurvePair,
    _cross,
    _dot,
    contact_state,
    pose,
)

#: The description of the paper's system.
PAPER_SYSTEM = Path(__file__).resolve().parents[1] / "config" / "systems" / "paper.yaml"


def no_thrust(t, phi):
    """No forces besides gravity (a body of constant mass)."""
    zero = 0.0 * np.asarray(phi, dtype=float)
    return zero, zero, zero


@dataclass(frozen=True)
class Body:
    """Rigid body of linearly varying mass, its centre of mass at C, written by hand.

    A simple body for curves given directly (a disk on an incline) and the hand-written
    reference against which the generated rolling of a described body
    (:class:`brachistochrone.realization.body_rolling.DescribedBody`, the one the realization
    rolls) is tested.

    Attributes
    ----------
    mass0 : float
        ``W(0)`` [kg].
    mass_rate : float
        ``Wdot`` [kg/s]: ``W(t) = mass0 + mass_rate t`` (eq. 1: ``-2 k``).
    gyration_radius : float
        ``rho`` [m]: the moment of inertia about C is ``W rho^2`` (eq. 4: ``rho = R``).
    g : float
        Gravity ``-g j`` [m/s^2].
    thrust : callable
        ``thrust(t, phi) -> (F_x, F_y, M_C)``: the force of the expelled particles and its
        moment about C, vectorised (:func:`no_thrust`; eq. (18)'s is the test fixture's).
    """

    mass0: float
    mass_rate: float
    gyration_radius: float
    g: float
    thrust: Callable = no_thrust

    def mass(self, t):
        return self.mass0 + self.mass_rate * t

    def motion_at(self, t, sigma, u, jet, branch: Branch) -> dict:
        """:func:`motion_at` of this body (the protocol of a rolled body, as
        :class:`brachistochrone.realization.body_rolling.DescribedBody`)."""
        return motion_at(t, sigma, u, jet, branch, self)

    def kinetic_speed(self, jet, sigma, branch: Branch, sigma_dot: float, t: float = 0.0):
        """:func:`kinetic_speed` of this body at one ``sigma`` (``T = W u^2 / 2``)."""
        return kinetic_speed(jet, sigma, branch, self, sigma_dot)

    @property
    def depletion_time(self) -> float:
        """Time at which the mass law would reach zero (inf for a constant mass)."""
        return math.inf if self.mass_rate >= 0 else -self.mass0 / self.mass_rate


def motion_at(t, sigma, u, jet, branch: Branch, body: Body) -> dict:
    """Everything at ``(t, sigma, u)`` given the curves' jets there: pose, rates,
    accelerations, reaction, energy rates (floats or arrays; see :func:`rolling_state`)."""
    b1 = jet[1]
    C, phi, d, dphi = pose(jet, sigma, branch)
    rho2 = body.gyration_radius**2
    S = np.sqrt(_dot(d, d) + rho2)
    sign = np.sign(dphi)
    W = body.mass(t)
    Tx, Ty, Tm = body.thrust(t, phi)
    Fx, Fy = Tx, Ty - W * body.g  # active force on C
    sigma_dot = u / (np.abs(dphi) * S)
    u_dot = sign * (Tm + _cross(d, (Fx, Fy))) / (W * S)
    omega = sign * u / S
    Jd = (-d[1], d[0])
    v_C = (omega * Jd[0], omega * Jd[1])
    omega_dot = sign * (u_dot / S + u * sigma_dot * _dot(d, b1) / S**3)
    Jb1 = (-b1[1], b1[0])
    a_C = tuple(omega_dot * Jd[i] - omega**2 * d[i] - omega * sigma_dot * Jb1[i] for i in (0, 1))
    Rx, Ry = W * a_C[0] - Fx, W * a_C[1] - Fy  # reaction of the track
    moment_residual = W * rho2 * omega_dot - Tm + _cross(d, (Rx, Ry))
    power_thrust = v_C[0] * Tx + v_C[1] * Ty + omega * Tm
    energy_rate = power_thrust + body.mass_rate * (u**2 / 2 + body.g * C[1])
    return contact_state(
        (Rx, Ry),
        b1,
        C=C,
        phi=phi,
        dphi=dphi,
        sigma_dot=sigma_dot,
        u_dot=u_dot,
        omega=omega,
        v_C=v_C,
        moment_residual=moment_residual,
        energy=W * (u**2 / 2 + body.g * C[1]),
        energy_rate=energy_rate,
        mass=W,
    )


def kinetic_speed(jet, sigma, branch: Branch, body: Body, sigma_dot: float) -> float:
    """The kinetic speed ``u = |phi'| sqrt(|d|^2 + rho^2) sigma_dot`` (``T = W u^2 / 2``) at
    ``sigma`` (one float), from the curves' jets there."""
    _C, _phi, d, dphi = pose(jet, sigma, branch)
    return float(sigma_dot * abs(dphi) * math.sqrt(_dot(d, d) + body.gyration_radius**2))


def rolling_state(curves: CurvePair, body: Body, t, sigma, u) -> dict:
    """Pose, rates, reaction and energy of ``body`` on ``curves`` at ``(t, sigma, u)``.

    ``u = sqrt(G) sigma_dot`` is the kinetic speed (``T = W u^2 / 2``). Returns a dict with the
    pose ``C`` and ``phi``, ``dphi`` (``phi'``), ``sigma_dot``, ``u_dot``, ``omega``, ``v_C``,
    the reaction of the track ``reaction`` and its ``F_T``, ``F_N`` (eq. 44's resolution),
    ``base_speed``, ``moment_residual``, ``energy`` and ``energy_rate`` (see the module
    docstring); vectorised over 1-D arrays.
    """
    sigma = np.asarray(sigma, dtype=float)
    return motion_at(t, sigma, u, curves.jets(sigma), Branch(curves), body)


@dataclass(frozen=True)
class Eq18Thrust:
    """Thrust of the particles expelled from A and B (eqs. 2, 10, 18 read consistently).

    Each point loses mass at ``k`` with relative velocity ``-v_r lambda`` (A, at ``C - R
    lambda``) and ``-v_r mu`` (B, at ``C + R lambda``), so the reactive forces are
    ``k v_r lambda`` and ``k v_r mu``: the force ``k v_r (cos phi - sin phi, cos phi + sin phi)``
    and, about C, only B's, ``R lambda x k v_r mu = k v_r R``.
    """

    k: float
    v_r: float
    R: float

    def __call__(self, t, phi):
        """``(F_x, F_y, M_C)`` [N, N, N m] at times ``t`` and angles ``phi``."""
        c, s = np.cos(phi), np.sin(phi)
        kv = self.k * self.v_r
        return kv * (c - s), kv * (c + s), kv * self.R + 0.0 * c


def disk_body(params) -> Body:
    """The paper's disk of eq. (4) by hand: ``W = M + 2 m(t)``, inertia ``W R^2``, eq. (18)."""
    return Body(
        mass0=params.M + 2 * params.m0,
        mass_rate=-2 * params.k,
        gyration_radius=params.R,
        g=params.g,
        thrust=Eq18Thrust(params.k, params.v_r, params.R),
    )


def paper_body():
    """The generated rolling of the body of ``config/systems/paper.yaml``."""
    from brachistochrone.symbolic.rolling_code import compile_body

    return compile_body(load(PAPER_SYSTEM))
