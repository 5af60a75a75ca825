r"""Rolling without slipping of a rigid body of varying mass on a pair of centrodes.

The geometric core of the realization by centrodes (:mod:`.realize`): any fixed curve, any
moving curve of the body (the pose from the two curves, below). The realization rolls the
system's real body, whose dynamics are generated from its description
(:mod:`.body_rolling`); the dynamics written here by hand, a body of linearly varying mass with
its centre of mass at C, gravity and a thrust (:class:`Body`), serve curves given directly
(a disk on an incline, tests) and are the reference the generated path is tested against.

Geometry: placing the body from two curves
------------------------------------------
Let ``sigma`` (the *rolling parameter*) label the contact. The fixed centrode is a plane curve
``b(sigma)``, the moving centrode a curve ``r(sigma)`` of the body frame ``C xi eta``. In the
pose ``(C, phi)`` the body point ``r`` is at ``C + Rot(phi) r``. Contact means
``b = C + Rot(phi) r``; rolling without slipping means that the body point at the contact
has zero velocity, which (differentiate the contact condition) is

.. math:: b'(\sigma) = \mathrm{Rot}(\varphi(\sigma))\, r'(\sigma)          \qquad (1)

(same speed, tangents agree). Hence, from the curves alone,

.. math::
    \varphi = \operatorname{atan2}(r' \times b',\ r' \cdot b') \ (\text{continued from }
    \varphi(\sigma_0)), \qquad C = b - \mathrm{Rot}(\varphi)\, r,

and, differentiating (1) (Euler-Savary: the difference of the curvatures times the speed),

.. math::
    \varphi' = \frac{b' \times b''}{|b'|^2} - \frac{r' \times r''}{|r'|^2}, \qquad
    C' = \varphi' J d, \quad d = C - b, \quad J = \mathrm{Rot}(\pi/2)

(``v_C = omega x (C - P)`` with the contact ``P = b`` the instantaneous centre). Only
``b, b', b''`` and ``r, r', r''`` are needed; a 2 pi branch of ``phi`` is chosen continuously
from ``sigma_0`` on a grid (:data:`REALIZATION_BRANCH_POINTS`).

Regular parameter. Near the critical energy the base speed ``|b'|`` of an extremal nearly
vanishes (a near-cusp, ~4e-4 m/s, where the base tangent turns by ~177 degrees within ~0.1 ms),
so the arc length is not a regular parameter: ``d sigma / ds = 1 / |b'|`` blows up there. The
contact is therefore labelled by the extremal's own time ``sigma in [0, t_f]``, in which ``b``,
``r`` and the pose ``Q(sigma) = (C, phi)`` are smooth, ``|Q'|`` stays of order one
(``phi' = p3 >= 0.3`` rad/s) and nothing is divided by a small number except inside the
formula for ``phi'`` above, whose two large terms (~|b''|/|b'| ~ 3e4 1/s at the near-cusp)
cancel to ``p3`` with a relative round-off of ~1e-12 there. The equation of motion below
needs no derivative of the pose beyond ``Q'``.

Dynamics of the hand-written body: one degree of freedom
--------------------------------------------------------
The body has mass ``W(t) = W0 + Wdot t`` and moment of inertia ``W rho^2`` about ``C``
(the paper's disk of eq. 4 is one). With ``q = (x_C, y_C, phi)`` and
``A = diag(1, 1, rho^2)`` the variable-mass equations (7)-(10) reduce to
``W A q'' = F + Q_reaction`` (the ``mdot v . dr/dq`` terms of eq. 10 cancel ``a^{-1} adot qdot``
of eq. 7, see :mod:`.kinematics`), with ``F`` the generalized active force: gravity ``-W g j`` and
the thrust of the expelled particles. On the constraint ``q = Q(sigma)`` the reaction, applied
at the instantaneous centre, does no work: ``Q_reaction . Q' = 0``. Projecting on ``Q'``,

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

The integration of this equation, its outcome (arrival, stall, detachment) and the rolled
motion's dense output are in :mod:`.rolled_motion`.

The rolling equation's pieces (the poses from the centrodes, the constraint, the energy check)
share their arrays; hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: Grid (points on the curves' span) on which the 2 pi branch of phi is continued from its
#: start: it needs phi to change by less than pi between neighbours (the extremals turn by
#: pi/2 in all), and costs one vectorised evaluation of the curves.
REALIZATION_BRANCH_POINTS = 2001

# -- generic curves and body -------------------------------------------------------------------


@dataclass(frozen=True)
class CurvePair:
    """A fixed and a moving centrode as functions of one rolling parameter ``sigma``.

    Attributes
    ----------
    span : tuple of float
        ``(sigma_0, sigma_1)``: the rolling starts at ``sigma_0`` and arrives at ``sigma_1``.
    jets : callable
        ``jets(sigma) -> (b, b1, b2, r, r1, r2)``, vectorised over a 1-D array ``sigma``: the
        fixed centrode ``b`` and its first two ``sigma``-derivatives (fixed frame) and the
        moving centrode ``r`` and its derivatives (body frame), each a pair ``(x, y)`` of
        arrays.
    jet : callable, optional
        The same for one float ``sigma`` (pairs of floats); the integration calls it at every
        stage, so a scalar fast path pays. Defaults to ``jets`` on a one-element array.
    source : callable, optional
        ``source(sigma) -> array (k, n)``: the state the curves are made of at ``sigma`` (an
        extremal's reduced state for its centrodes), for 1-D ``sigma``; None for curves given
        directly.
    """

    span: tuple
    jets: Callable
    jet: Callable | None = None
    source: Callable | None = None

    def at(self, sigma: float):
        if self.jet is not None:
            return self.jet(sigma)
        out = self.jets(np.array([float(sigma)]))
        return tuple((float(v[0][0]), float(v[1][0])) for v in out)


def no_thrust(t, phi):
    """No forces besides gravity (a body of constant mass)."""
    zero = 0.0 * np.asarray(phi, dtype=float)
    return zero, zero, zero


@dataclass(frozen=True)
class Body:
    """Rigid body of linearly varying mass, its centre of mass at C, written by hand.

    A simple body for curves given directly (a disk on an incline) and the hand-written
    reference against which the generated rolling of a described body
    (:class:`.body_rolling.DescribedBody`, the one the realization rolls) is tested.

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
        :class:`.body_rolling.DescribedBody`)."""
        return motion_at(t, sigma, u, jet, branch, self)

    def kinetic_speed(self, jet, sigma, branch: Branch, sigma_dot: float, t: float = 0.0):
        """:func:`kinetic_speed` of this body at one ``sigma`` (``T = W u^2 / 2``)."""
        return kinetic_speed(jet, sigma, branch, self, sigma_dot)

    @property
    def depletion_time(self) -> float:
        """Time at which the mass law would reach zero (inf for a constant mass)."""
        return math.inf if self.mass_rate >= 0 else -self.mass0 / self.mass_rate


# -- kinematics and dynamics on the curves (vectorised; floats work too) -----------------------


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


class Branch:
    """Continuous 2 pi branch of the rolling angle, fixed on a grid from its start."""

    def __init__(self, curves: CurvePair, points: int = REALIZATION_BRANCH_POINTS):
        s = np.linspace(*curves.span, points)
        _b, b1, _b2, _r, r1, _r2 = curves.jets(s)
        raw = np.arctan2(_cross(r1, b1), _dot(r1, b1))
        self.grid, self.reference = s, np.unwrap(raw)

    def __call__(self, sigma, raw):
        ref = np.interp(sigma, self.grid, self.reference)
        return raw + 2 * np.pi * np.round((ref - raw) / (2 * np.pi))


def pose(jet, sigma, branch: Branch):
    """Pose ``(C, phi)``, ``d = C - b`` and ``phi'`` from the curves' jets at ``sigma``
    (floats or arrays; see the module docstring)."""
    b, b1, b2, r, r1, r2 = jet
    phi = branch(sigma, np.arctan2(_cross(r1, b1), _dot(r1, b1)))
    c, s = np.cos(phi), np.sin(phi)
    d = (-(c * r[0] - s * r[1]), -(s * r[0] + c * r[1]))  # -Rot(phi) r
    C = (b[0] + d[0], b[1] + d[1])
    dphi = _cross(b1, b2) / _dot(b1, b1) - _cross(r1, r2) / _dot(r1, r1)
    return C, phi, d, dphi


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
    speed_b = np.sqrt(_dot(b1, b1))
    power_thrust = v_C[0] * Tx + v_C[1] * Ty + omega * Tm
    energy_rate = power_thrust + body.mass_rate * (u**2 / 2 + body.g * C[1])
    return {
        "C": C,
        "phi": phi,
        "dphi": dphi,
        "sigma_dot": sigma_dot,
        "u_dot": u_dot,
        "omega": omega,
        "v_C": v_C,
        "reaction": (Rx, Ry),
        "F_T": (Rx * b1[0] + Ry * b1[1]) / speed_b,
        "F_N": (Rx * b1[1] - Ry * b1[0]) / speed_b,
        "base_speed": speed_b,
        "moment_residual": moment_residual,
        "energy": W * (u**2 / 2 + body.g * C[1]),
        "energy_rate": energy_rate,
        "mass": W,
    }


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
