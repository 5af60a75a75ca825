r"""Rolling without slipping of a rigid body of varying mass on a pair of centrodes.

The generic core of the realization by centrodes (:mod:`.realization`): any fixed curve, any
moving curve of the body, any body of linearly varying mass with gravity and a thrust. The
paper's disk on its own centrodes is one use of it; a disk on an incline is another (tests).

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
from ``sigma_0`` on a grid (``REALIZATION_BRANCH_POINTS``).

Regular parameter. Near the critical energy the base speed ``|b'|`` of an extremal nearly
vanishes (a near-cusp, ~4e-4 m/s, where the base tangent turns by ~177 degrees within ~0.1 ms),
so the arc length is not a regular parameter: ``d sigma / ds = 1 / |b'|`` blows up there. The
contact is therefore labelled by the extremal's own time ``sigma in [0, t_f]``, in which ``b``,
``r`` and the pose ``Q(sigma) = (C, phi)`` are smooth, ``|Q'|`` stays of order one
(``phi' = p3 >= 0.3`` rad/s) and nothing is divided by a small number except inside the
formula for ``phi'`` above, whose two large terms (~|b''|/|b'| ~ 3e4 1/s at the near-cusp)
cancel to ``p3`` with a relative round-off of ~1e-12 there. The equation of motion below
needs no derivative of the pose beyond ``Q'``.

Dynamics: one degree of freedom
-------------------------------
The body has mass ``W(t) = W0 + Wdot t`` and moment of inertia ``W rho^2`` about ``C``
(eq. 4: ``W = M + 2m``, ``m = m0 - k t``, ``rho = R``). With ``q = (x_C, y_C, phi)`` and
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

Outcome. The body is rolled on a two-sided track (the paper's remedy above the critical
energy: centrodes "with small toothing", like gears), which holds it whatever the sign of
``F_N``: the integration (DOP853, ``REALIZATION_RTOL``) stops when ``sigma`` reaches the end of the
curves (*arrived*, at ``t_rolled``) or when ``u`` falls to zero (*stalled*). On the one-sided
track of the paper's rolling the body leaves where ``F_N`` first changes sign (*detached*, at
``t_detach``, ``sigma_detach``). The normal reaction dips sharply (~1e-4 s) at a near-cusp,
narrower than an integration step, so ``F_N`` is not an event of the integration: it is
sampled on the dense output and refined by bounded Brent search around every local minimum
of ``F_N`` and of the base speed. ``F_N`` within ``REALIZATION_CONTACT_TOL`` of zero *touches* (the
critical energy is defined by that), below it the body detaches, at the zero of ``F_N``
located by Brent's method. A motion that neither arrives nor stalls by the horizon, or an
integration that fails, gives ``success = False`` with a message.

The tolerances are defined below (``REALIZATION_*``), each with its reason.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .brent import minimize_bounded

#: Samples of the rolled motion, uniform in t (the per-case table). Local minima of F_N and of
#: the base speed between samples are refined by Brent's method to REALIZATION_SHARP_XTOL [s].
REALIZATION_TABLE_POINTS = 2001
REALIZATION_SHARP_XTOL = 1e-12

#: Relative and absolute tolerance of the rolled integration (DOP853). The states are of order
#: one (sigma ~ 0.3-0.9 s, u ~ 2-4 m/s, the work w ~ 10-100 J); at 1e-12 the rolled time is
#: accurate to ~1e-12 s, far inside the 1e-8 s the realization must meet.
REALIZATION_RTOL = 1e-12
REALIZATION_ATOL = 1e-12

#: Grid (points on the curves' span) on which the 2 pi branch of phi is continued from its
#: start: it needs phi to change by less than pi between neighbours (the extremals turn by
#: pi/2 in all), and costs one vectorised evaluation of the curves.
REALIZATION_BRANCH_POINTS = 2001

#: A sampled local minimum is refined only if it lies below both neighbours by this fraction
#: of the largest sample: far above round-off (~1e-15), far below any real dip (a sharp F_N
#: dip of the extremals drops by >1e-3 of the scale at the nearest sample).
REALIZATION_MINIMUM_PROMINENCE = 1e-9

#: A body still rolling at this many times the span of the curves (in time) has neither
#: arrived, stalled nor detached within any plausible time: reported as a failure. For a
#: variable mass the horizon is also cut at the depletion time m0 / k.
REALIZATION_HORIZON_FACTOR = 50.0

#: Root of F_N = 0 (detachment) located to this [s]; scipy's brentq default xtol 2e-12 is
#: close to the integration accuracy already.
REALIZATION_ROOT_XTOL = 1e-13

#: Normal reaction [N] within which F_N "touches" zero rather than changes sign. At the critical
#: energy min F_N = 0 by definition, but it is indeterminate there to ~1e-6 N: the minimum
#: moves by dF_N/dE0 ~ 100-500 N/J (measured on both models) times the energy accuracy of a
#: solved extremal (~1e-8 J), and two solves at the same E0 differ by ~7e-7 N. A body detaches
#: only where F_N < -REALIZATION_CONTACT_TOL; it then leaves at the zero of F_N just before.
REALIZATION_CONTACT_TOL = 1e-5

#: Arrival, stall and detachment are told apart in words in the summary.
OUTCOMES = ("arrived", "stalled", "detached")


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
    """

    span: tuple
    jets: Callable
    jet: Callable | None = None

    def at(self, sigma: float):
        if self.jet is not None:
            return self.jet(sigma)
        out = self.jets(np.array([float(sigma)]))
        return tuple((float(v[0][0]), float(v[1][0])) for v in out)


@dataclass(frozen=True)
class Eq18Thrust:
    """Thrust of the particles expelled from A and B (eqs. 2, 10, 18 read consistently).

    Each point loses mass at ``k`` with relative velocity ``-v_r lambda`` (A, at ``C - R
    lambda``) and ``-v_r mu`` (B, at ``C + R lambda``), so the reactive forces are
    ``k v_r lambda`` and ``k v_r mu``: the force ``k v_r (cos phi - sin phi, cos phi + sin phi)``
    and, about C, only B's, ``R lambda x k v_r mu = k v_r R``. These are the thrust terms of
    the ``consistent`` variant of :mod:`.model` (times ``W`` and ``W R^2``).
    """

    k: float
    v_r: float
    R: float

    def __call__(self, t, phi):
        """``(F_x, F_y, M_C)`` [N, N, N m] at times ``t`` and angles ``phi``."""
        c, s = np.cos(phi), np.sin(phi)
        kv = self.k * self.v_r
        return kv * (c - s), kv * (c + s), kv * self.R + 0.0 * c


def no_thrust(t, phi):
    """No forces besides gravity (a body of constant mass)."""
    zero = 0.0 * np.asarray(phi, dtype=float)
    return zero, zero, zero


@dataclass(frozen=True)
class Body:
    """Rigid body of linearly varying mass, its centre of mass at C.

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
        moment about C, vectorised (:class:`Eq18Thrust`, :func:`no_thrust`).
    """

    mass0: float
    mass_rate: float
    gyration_radius: float
    g: float
    thrust: Callable = no_thrust

    def mass(self, t):
        return self.mass0 + self.mass_rate * t

    @property
    def depletion_time(self) -> float:
        """Time at which the mass law would reach zero (inf for a constant mass)."""
        return math.inf if self.mass_rate >= 0 else -self.mass0 / self.mass_rate


# -- kinematics and dynamics on the curves (vectorised; floats work too) -----------------------


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


class _Branch:
    """Continuous 2 pi branch of the rolling angle, fixed on a grid from its start."""

    def __init__(self, curves: CurvePair, points: int = REALIZATION_BRANCH_POINTS):
        s = np.linspace(*curves.span, points)
        _b, b1, _b2, _r, r1, _r2 = curves.jets(s)
        raw = np.arctan2(_cross(r1, b1), _dot(r1, b1))
        self.grid, self.reference = s, np.unwrap(raw)

    def __call__(self, sigma, raw):
        ref = np.interp(sigma, self.grid, self.reference)
        return raw + 2 * np.pi * np.round((ref - raw) / (2 * np.pi))


def _pose(jet, sigma, branch):
    """Pose ``(C, phi)``, ``d = C - b`` and ``phi'`` from the curves at ``sigma``."""
    b, b1, b2, r, r1, r2 = jet
    phi = branch(sigma, np.arctan2(_cross(r1, b1), _dot(r1, b1)))
    c, s = np.cos(phi), np.sin(phi)
    d = (-(c * r[0] - s * r[1]), -(s * r[0] + c * r[1]))  # -Rot(phi) r
    C = (b[0] + d[0], b[1] + d[1])
    dphi = _cross(b1, b2) / _dot(b1, b1) - _cross(r1, r2) / _dot(r1, r1)
    return C, phi, d, dphi


def _motion(t, sigma, u, jet, branch, body: Body):
    """Everything at ``(t, sigma, u)``: pose, rates, accelerations, reaction, energy rates."""
    b1 = jet[1]
    C, phi, d, dphi = _pose(jet, sigma, branch)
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


def rolling_state(curves: CurvePair, body: Body, t, sigma, u) -> dict:
    """Pose, rates, reaction and energy of ``body`` on ``curves`` at ``(t, sigma, u)``.

    ``u = sqrt(G) sigma_dot`` is the kinetic speed (``T = W u^2 / 2``). Returns a dict with the
    pose ``C`` and ``phi``, ``dphi`` (``phi'``), ``sigma_dot``, ``u_dot``, ``omega``, ``v_C``,
    the reaction of the track ``reaction`` and its ``F_T``, ``F_N`` (eq. 44's resolution),
    ``base_speed``, ``moment_residual``, ``energy`` and ``energy_rate`` (see the module
    docstring); vectorised over 1-D arrays.
    """
    sigma = np.asarray(sigma, dtype=float)
    return _motion(t, sigma, u, curves.jets(sigma), _Branch(curves), body)


# -- the rolling core ----------------------------------------------------------------------------


@dataclass
class RolledMotion:
    """Outcome of :func:`roll` (modelled on a scipy solver result).

    The body is rolled on a two-sided track (the paper's "toothing", which holds it whatever
    the sign of ``F_N``) until it arrives or stalls; on a one-sided track it leaves where
    ``F_N`` first changes sign (below ``-REALIZATION_CONTACT_TOL``), which is recorded and
    decides ``outcome``.

    Attributes
    ----------
    success : bool
        The rolling was computed to its end (arrival or stall) without numerical failure.
    status : int
        0 arrived, 1 stalled, 2 detached first (on a one-sided track), -1 failed.
    outcome : str
        ``"arrived"``, ``"stalled"``, ``"detached"`` or ``"failed"``.
    message : str
        What happened, in words, with where and when.
    arrived : bool
        Whether the two-sided rolling reached the end of the curves.
    t_end, sigma_end : float
        Time and rolling parameter where the two-sided rolling ended (arrival or stall).
    t_detach, sigma_detach : float
        Where a one-sided track lets the body go: the zero of ``F_N`` before it first falls
        below ``-REALIZATION_CONTACT_TOL`` (nan if it never does).
    t_min_F_N, min_F_N : float
        Where and how low the rolled normal reaction gets on ``[0, t_end]``.
    nfev : int
        Right-hand side evaluations of the integration.
    sol : callable
        Dense output ``sol(t) -> (sigma, u, w)`` on ``[0, t_end]``.
    sharp : ndarray
        Times of the refined local minima of ``F_N`` and of the base speed.
    """

    success: bool
    status: int
    outcome: str
    message: str
    curves: CurvePair = field(repr=False)
    body: Body = field(repr=False)
    branch: _Branch = field(repr=False)
    arrived: bool = False
    t_end: float = math.nan
    sigma_end: float = math.nan
    t_detach: float = math.nan
    sigma_detach: float = math.nan
    t_min_F_N: float = math.nan
    min_F_N: float = math.nan
    nfev: int = 0
    sol: object = field(repr=False, default=None)
    sharp: np.ndarray = field(repr=False, default_factory=lambda: np.empty(0))

    def evaluate(self, t) -> dict:
        """All quantities of :func:`_motion` at times ``t`` (1-D array) of the rolled motion."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        sigma, u, w = self.sol(t)
        out = _motion(t, sigma, u, self.curves.jets(sigma), self.branch, self.body)
        out.update(t=t, sigma=sigma, u=u, work=w)
        return out

    def scalar(self, name: str, t: float) -> float:
        """One quantity of :func:`_motion` at one time (the scalar fast path of the curves)."""
        sigma, u, _w = self.sol(t)
        jet = self.curves.at(float(sigma))
        return float(_motion(t, float(sigma), float(u), jet, self.branch, self.body)[name])


def _failed(message, curves, body, branch, nfev=0) -> RolledMotion:
    return RolledMotion(False, -1, "failed", message, curves, body, branch, nfev=nfev)


def _refined_minima(f, x, values, xatol: float) -> list[tuple[float, float]]:
    """Local minima of samples ``values = f(x)``, each refined by bounded Brent search.

    Only minima deeper than ``REALIZATION_MINIMUM_PROMINENCE`` (relative to ``max |values|``)
    than both neighbours count: a constant quantity evaluated in floating point has round-off minima
    everywhere, a sharp feature between samples shows as a clear dip at the nearest sample.
    """
    values = np.asarray(values, dtype=float)
    if values.size < 3:
        return []
    depth = REALIZATION_MINIMUM_PROMINENCE * float(np.max(np.abs(values)))
    mid = values[1:-1]
    inner = np.flatnonzero((mid < values[:-2] - depth) & (mid < values[2:] - depth)) + 1
    out = []
    for i in inner:
        opt = minimize_bounded(f, (x[i - 1], x[i + 1]), xatol=xatol)
        out.append((float(opt.x), float(opt.fun)) if opt.fun < values[i] else (x[i], values[i]))
    return out


def roll(
    curves: CurvePair,
    body: Body,
    sigma_dot0: float,
    t_max: float | None = None,
    *,
    rtol: float = REALIZATION_RTOL,
    atol: float = REALIZATION_ATOL,
    samples: int = REALIZATION_TABLE_POINTS,
) -> RolledMotion:
    r"""Roll ``body`` without slipping on ``curves`` from ``sigma_0`` at rate ``sigma_dot0``.

    Integrates ``sigma_dot = u / sqrt(G)``, ``u_dot = Q'^T F / (W sqrt(G))`` and the work
    ``w_dot = P_thrust + Wdot (u^2/2 + g y_C)`` (see the module docstring) with DOP853 until
    ``sigma`` reaches ``sigma_1`` (arrived) or ``u`` falls to 0 (stalled); then locates the
    first ``F_N <= 0`` on the dense output (detached), refining sharp minima.

    Parameters
    ----------
    curves : CurvePair
        Fixed and moving centrode and their derivatives.
    body : Body
        Mass law, inertia, gravity and thrust.
    sigma_dot0 : float
        Initial rate of the rolling parameter, > 0 [1/s per unit of sigma].
    t_max : float, optional
        Horizon [s]; default ``REALIZATION_HORIZON_FACTOR`` times the span, cut at the
        depletion time.
    rtol, atol : float
        Integration tolerances.
    samples : int
        Samples of the dense output on which ``F_N`` is scanned for its minima.

    Returns
    -------
    RolledMotion
    """
    from scipy.integrate import solve_ivp

    branch = _Branch(curves)
    s0, s1 = (float(v) for v in curves.span)
    if t_max is None:
        t_max = min(REALIZATION_HORIZON_FACTOR * (s1 - s0), body.depletion_time)
    if not sigma_dot0 > 0:
        return _failed(f"sigma_dot0 = {sigma_dot0!r} is not positive", curves, body, branch)
    jet0 = curves.at(s0)
    _C, _phi, d0, dphi0 = _pose(jet0, s0, branch)
    u0 = float(sigma_dot0 * abs(dphi0) * math.sqrt(_dot(d0, d0) + body.gyration_radius**2))

    def rhs(t, state):
        sigma, u, _w = state
        m = _motion(t, sigma, u, curves.at(sigma), branch, body)
        return [m["sigma_dot"], m["u_dot"], m["energy_rate"]]

    def arrive(t, state):
        return state[0] - s1

    def stall(t, state):
        return state[1]

    arrive.terminal = stall.terminal = True
    arrive.direction, stall.direction = 1.0, -1.0
    try:
        with np.errstate(divide="raise", invalid="raise", over="raise"):
            sol = solve_ivp(
                rhs,
                (0.0, t_max),
                [s0, u0, 0.0],
                method="DOP853",
                rtol=rtol,
                atol=atol,
                events=(arrive, stall),
                dense_output=True,
            )
    except (FloatingPointError, ZeroDivisionError, ValueError) as exc:
        return _failed(f"arithmetic failure in the rolling equation ({exc})", curves, body, branch)
    if sol.status == -1:
        return _failed(f"integration failed: {sol.message}", curves, body, branch, sol.nfev)
    if sol.t_events[0].size:
        t_end, status = float(sol.t_events[0][0]), 0
    elif sol.t_events[1].size:
        t_end, status = float(sol.t_events[1][0]), 1
    else:
        return _failed(
            f"neither arrived nor stalled by the horizon t = {t_max:.6g} s "
            f"(sigma = {sol.y[0, -1]:.6g} of {s1:.6g})",
            curves,
            body,
            branch,
            sol.nfev,
        )
    motion = RolledMotion(
        True, status, OUTCOMES[status], "", curves, body, branch, arrived=status == 0,
        t_end=t_end, sigma_end=float(sol.sol(t_end)[0]), nfev=sol.nfev, sol=sol.sol,
    )  # fmt: skip
    _locate_detachment(motion, samples)
    where = f"t = {motion.t_end:.12g} s, sigma = {motion.sigma_end:.12g}"
    end = {0: f"arrived at the end of the curves at {where}", 1: f"stalled at {where}"}[status]
    if math.isnan(motion.t_detach):
        motion.message = end
    else:
        motion.status, motion.outcome = 2, "detached"
        motion.message = (
            f"detached (F_N reached 0) at t = {motion.t_detach:.12g} s, "
            f"sigma = {motion.sigma_detach:.12g}; held by a two-sided track it {end}"
        )
    return motion


def _locate_detachment(motion: RolledMotion, samples: int) -> None:
    """Minimum of F_N and its first zero on ``[0, t_end]``, sharp minima refined.

    F_N is sampled uniformly; every local minimum of F_N and of the base speed between samples
    is refined by bounded Brent search and inserted (the near-cusp dip of F_N is ~1e-4 s wide,
    narrower than an integration step). The body detaches if ``F_N < -REALIZATION_CONTACT_TOL``
    somewhere: at the zero of ``F_N`` between the last positive sample before that and the next one.
    """
    t = np.linspace(0.0, motion.t_end, samples)
    m = motion.evaluate(t)
    minima = []
    for name in ("F_N", "base_speed"):
        minima += _refined_minima(
            lambda s, name=name: motion.scalar(name, s),
            t,
            np.asarray(m[name]),
            REALIZATION_SHARP_XTOL,
        )
    motion.sharp = np.unique([x for x, _v in minima])
    grid = np.unique(np.concatenate([t, motion.sharp]))
    F_N = np.asarray(motion.evaluate(grid)["F_N"])
    i_min = int(np.argmin(F_N))
    motion.t_min_F_N, motion.min_F_N = float(grid[i_min]), float(F_N[i_min])
    below = np.flatnonzero(F_N < -REALIZATION_CONTACT_TOL)
    if below.size:
        positive = np.flatnonzero(F_N[: below[0]] > 0)
        t_detach = 0.0
        if positive.size:
            i = int(positive[-1])
            from scipy.optimize import brentq

            t_detach = brentq(
                lambda s: motion.scalar("F_N", s),
                grid[i],
                grid[i + 1],
                xtol=REALIZATION_ROOT_XTOL,
            )
        motion.t_detach = float(t_detach)
        motion.sigma_detach = float(motion.sol(t_detach)[0])
