r"""A body rolled without slipping on a pair of centrodes: the outcome of the rolling.

The mechanics are those of :mod:`.rolling` (the 1-DOF equation in the kinetic speed ``u``, the
reaction of the track, the energy balance); here the outcome of its integration is read off.

Outcome. The body is rolled on a two-sided track (the paper's remedy above the critical
energy: centrodes "with small toothing", like gears), which holds it whatever the sign of
``F_N``: the integration (DOP853, :data:`REALIZATION_RTOL`) stops when ``sigma`` reaches the
end of the curves (*arrived*, at ``t_rolled``) or when ``u`` falls to zero (*stalled*). On the
one-sided track of the paper's rolling the body leaves where ``F_N`` first changes sign
(*detached*, at ``t_detach``, ``sigma_detach``). The normal reaction dips sharply (~1e-4 s) at
a near-cusp, narrower than an integration step, so ``F_N`` is not an event of the integration:
it is sampled on the dense output and refined by bounded Brent search around every local
minimum of ``F_N`` and of the base speed. ``F_N`` within :data:`REALIZATION_CONTACT_TOL` of
zero *touches* (the critical energy is defined by that), below it the body detaches, at the
zero of ``F_N`` located by Brent's method. A motion that neither arrives nor stalls by the
horizon, or an integration that fails, gives ``success = False`` with a message.

The rolled state is reached through a :class:`Trace`, so that the outcome is read off the same
way whichever integrator made it (scipy's for any curves, :mod:`.curve_rolling`; the C one for
an extremal's centrodes, :mod:`.extremal_rolling`).

The tolerances are defined below (``REALIZATION_*``), each with its reason.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..postprocess.brent import find_zero, refined_minima
from .rolling import Branch, CurvePair

#: Samples of the rolled motion, uniform in t (the per-case table). Local minima of F_N and of
#: the base speed between samples are refined by Brent's method to REALIZATION_SHARP_XTOL [s].
REALIZATION_TABLE_POINTS = 2001
REALIZATION_SHARP_XTOL = 1e-12

#: Relative and absolute tolerance of the rolled integration (DOP853). The states are of order
#: one (sigma ~ 0.3-0.9 s, u ~ 2-4 m/s, the work w ~ 10-100 J); at 1e-12 the rolled time is
#: accurate to ~1e-12 s, far inside the 1e-8 s the realization must meet.
REALIZATION_RTOL = 1e-12
REALIZATION_ATOL = 1e-12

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


def merged(*grids) -> np.ndarray:
    """The values of ``grids`` (1-D, finite) sorted ascending without repeats: ``np.unique``
    of their concatenation, without the import of ``numpy.ma`` that ``np.unique`` makes (~30 ms,
    a tenth of a realization job)."""
    x = np.sort(np.concatenate([np.asarray(g, dtype=float).ravel() for g in grids]))
    return x[np.concatenate([[True], x[1:] != x[:-1]])] if x.size else x


@dataclass(frozen=True)
class Trace:
    """The rolled state along the time, however it was integrated.

    Attributes
    ----------
    along : callable
        ``along(t) -> (sigma, u, w, jets)`` for a 1-D array ``t``: the rolling parameter, the
        kinetic speed, the work and the curves' jets ``(b, b1, b2, r, r1, r2)`` at the contact.
    at : callable
        The same for one float ``t`` (floats and pairs of floats): the scalar fast path.
    source : callable, optional
        ``source(t) -> array (k, n)``: the state the curves are made of at the contact at times
        ``t`` (see :attr:`CurvePair.source`), where the curves have one.
    """

    along: Callable
    at: Callable
    source: Callable | None = None


def curve_trace(curves: CurvePair, sol) -> Trace:
    """The :class:`Trace` of a dense output ``sol(t) -> (sigma, u, w)`` on ``curves``."""

    def along(t):
        sigma, u, w = sol(t)
        return sigma, u, w, curves.jets(sigma)

    def at(t):
        sigma, u, w = (float(v) for v in sol(t))
        return sigma, u, w, curves.at(sigma)

    def source(t):
        return curves.source(sol(t)[0])

    return Trace(along, at, source if curves.source is not None else None)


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
    trace : Trace
        The rolled state on ``[0, t_end]`` (dense output).
    sharp : ndarray
        Times of the refined local minima of ``F_N`` and of the base speed.
    """

    success: bool
    status: int
    outcome: str
    message: str
    curves: CurvePair = field(repr=False)
    body: object = field(repr=False)  # Body or DescribedBody: motion_at, kinetic_speed
    branch: Branch = field(repr=False)
    arrived: bool = False
    t_end: float = math.nan
    sigma_end: float = math.nan
    t_detach: float = math.nan
    sigma_detach: float = math.nan
    t_min_F_N: float = math.nan
    min_F_N: float = math.nan
    nfev: int = 0
    trace: Trace | None = field(repr=False, default=None)
    sharp: np.ndarray = field(repr=False, default_factory=lambda: np.empty(0))

    def evaluate(self, t) -> dict:
        """All quantities of the body's ``motion_at`` at times ``t`` (1-D array) of the rolled
        motion, and ``t``, ``sigma``, ``u`` and the work ``work``."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        sigma, u, w, jets = self.trace.along(t)
        out = self.body.motion_at(t, sigma, u, jets, self.branch)
        out.update(t=t, sigma=sigma, u=u, work=w)
        return out

    def scalar(self, name: str, t: float) -> float:
        """One quantity of the body's ``motion_at`` at one time (the scalar fast path)."""
        sigma, u, _w, jet = self.trace.at(float(t))
        return float(self.body.motion_at(t, sigma, u, jet, self.branch)[name])

    def sigma(self, t: float) -> float:
        """The rolling parameter at time ``t``."""
        return self.trace.at(float(t))[0]

    def source(self, t) -> np.ndarray:
        """The state the curves are made of at the contact at times ``t`` (1-D array), e.g. the
        extremal's reduced state on its centrodes (see :attr:`CurvePair.source`)."""
        if self.trace.source is None:
            raise ValueError("these curves are not made of a state (CurvePair.source is None)")
        return self.trace.source(np.atleast_1d(np.asarray(t, dtype=float)))


def failed(message, curves, body, branch, nfev=0) -> RolledMotion:
    """A :class:`RolledMotion` of a rolling that could not be computed, saying why."""
    return RolledMotion(False, -1, "failed", message, curves, body, branch, nfev=nfev)


def horizon(curves: CurvePair, body) -> float:
    """The default horizon of a rolling: ``REALIZATION_HORIZON_FACTOR`` times the span of the
    curves, cut at the depletion time of the mass [s]."""
    s0, s1 = (float(v) for v in curves.span)
    return min(REALIZATION_HORIZON_FACTOR * (s1 - s0), body.depletion_time)


def conclude(curves, body, branch, trace: Trace, status: int, t_end: float, nfev: int,
             samples: int = REALIZATION_TABLE_POINTS) -> RolledMotion:  # fmt: skip
    """The :class:`RolledMotion` of a rolling that ended at ``t_end`` by arrival (``status``
    0) or stall (1): its detachment located on ``trace`` (:func:`locate_detachment`) and its
    message."""
    motion = RolledMotion(
        True, status, OUTCOMES[status], "", curves, body, branch, arrived=status == 0,
        t_end=t_end, nfev=nfev, trace=trace,
    )  # fmt: skip
    motion.sigma_end = motion.sigma(t_end)
    locate_detachment(motion, samples)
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


def locate_detachment(motion: RolledMotion, samples: int) -> None:
    """Minimum of F_N and its first zero on ``[0, t_end]``, sharp minima refined.

    F_N is sampled uniformly; every local minimum of F_N and of the base speed between samples
    is refined by bounded Brent search and inserted (the near-cusp dip of F_N is ~1e-4 s wide,
    narrower than an integration step). The body detaches if ``F_N < -REALIZATION_CONTACT_TOL``
    somewhere: at the zero of ``F_N`` between the last positive sample before that and the next
    one (Brent's zero finder).
    """
    t = np.linspace(0.0, motion.t_end, samples)
    m = motion.evaluate(t)
    minima = []
    for name in ("F_N", "base_speed"):
        minima += refined_minima(
            lambda s, name=name: motion.scalar(name, s),
            t,
            np.asarray(m[name]),
            REALIZATION_SHARP_XTOL,
            REALIZATION_MINIMUM_PROMINENCE,
        )
    motion.sharp = merged([x for x, _v in minima])
    grid = merged(t, motion.sharp)
    F_N = np.asarray(motion.evaluate(grid)["F_N"])
    i_min = int(np.argmin(F_N))
    motion.t_min_F_N, motion.min_F_N = float(grid[i_min]), float(F_N[i_min])
    below = np.flatnonzero(F_N < -REALIZATION_CONTACT_TOL)
    if below.size:
        positive = np.flatnonzero(F_N[: below[0]] > 0)
        t_detach = 0.0
        if positive.size:
            i = int(positive[-1])
            t_detach = find_zero(
                lambda s: motion.scalar("F_N", s),
                grid[i],
                grid[i + 1],
                xtol=REALIZATION_ROOT_XTOL,
            )
        motion.t_detach = float(t_detach)
        motion.sigma_detach = motion.sigma(t_detach)
