r"""Necessary physical conditions of a motion, checked from the configuration alone.

The shooting finds the extremal of a parameter set, if there is one; where a necessary
condition of *any* motion fails there is nothing to find, and the refusal should say which
parameter breaks which bound, not "the solver did not converge". The conditions here need only
the parameters and the initial energy, so the workflow's validation of the configuration
(:mod:`brachistochrone.settings.validate`) can give the same line before any job runs as
:func:`brachistochrone.solve` and the command line do (:func:`feasibility_problems`). The lines
are worded as the rejections of :mod:`.params` (:func:`~.params.not_allowed`).

The speed the controls conserve
-------------------------------
The controls do no work on ``K = W w^2 / 2`` with ``w^2 = p1^2 + p2^2 + c p3^2`` (``c = 1``
for eq. (18) as printed, ``c = R^2`` for the consistent model, where ``K`` is the kinetic
energy (4); :func:`invariant_weight`). From eq. (18) with ``m' = -k`` and ``W = M + 2m``,

.. math:: \tfrac12 \tfrac{d}{dt} w^2 = \frac{k v_r}{W}\, b \cdot (p_1, p_2, \sqrt c\, p_3)
          - g\, p_2, \qquad |b|^2 = (\sin q_3 - \cos q_3)^2 + (\sin q_3 + \cos q_3)^2
          + c / R^2 = 2 + c/R^2 .

While the points have mass (``m >= 0``, so ``W >= M``) Cauchy-Schwarz gives
``dw/dt <= A = g + k v_r sqrt(2 + c/R^2) / M``: gravity and thrust in their most favourable
direction, however the unbounded controls turn the velocity, so ``w(t) <= w0 + A t``. At the
start ``q2 = 0`` and eq. (12) gives ``w0^2 <= kappa 2 E0 / W0`` with ``kappa = max(1, c/R^2)``
and ``W0 = M + 2 m0``.

1. The points' mass must last the motion
   Each point's mass ``m(t) = m0 - k t`` (eq. 1) must stay positive until the arrival:
   ``t_f <= m0/k``. The arrival needs ``int_0^tf w dt >= L = sqrt(D^2 + c dq3^2)`` (the chord
   ``D`` of the centre's displacement and the turn ``dq3`` of eq. 13; the integral of a
   vector's norm bounds the norm of its integral), and ``int_0^tf w dt <= w0 t_f + A t_f^2/2``.
   So ``t_f >= T = 2L / (w0 + sqrt(w0^2 + 2 A L))`` (:func:`fastest_arrival`), a lower bound
   of every admissible arrival time (at the paper's parameters the extremal's is 1.0-1.9 times
   longer, from 1e-3 J to 1e6 J). If ``T > m0/k`` the mass runs out before any motion can
   arrive: ``E0`` is below :func:`lowest_energy`.
2. The energy must lift the disk to the final height
   Integrating the identity above, ``w_f^2/2 = w0^2/2 + int (k v_r/W) b.P dt - g q2_final``
   (``int p2 dt = q2_final``), and ``w_f^2 >= 0``; the thrust term is at most
   ``(k v_r sqrt(2 + c/R^2) / M) (w0 tau + A tau^2/2)`` over ``t_f <= tau = m0/k``. So a final
   position above the start, ``q2_final > 0``, needs
   ``w0^2/2 + (k v_r sqrt(2 + c/R^2) / M)(w0 tau + A tau^2/2) >= g q2_final``: ``E0`` at
   least :func:`climbing_energy` (``W0 g q2_final`` for the consistent model without thrust).

A described system (:class:`~.system.System`)
---------------------------------------------
The bounds above are proved for the paper's disk, so a system that is that disk (or is solved
as eq. 18 as printed: :attr:`~.system.System.paper`) is checked by them, line for line. Any
other system is checked by what holds for every body (:func:`system_problems`): the energy
(12) at the start is ``T + Pi(q0)`` with ``T >= 0``, so ``E0 > Pi(q0)`` (``T = 0`` is no motion:
the controls (15) need ``q3' != 0``); and no point's mass may be spent at the start. Where a
point's mass runs out during the motion, the shooting refuses a ``t_f`` past it and the
continuation says so where it stops (:mod:`brachistochrone.solving.diagnosis`).

When these hold the motion may still be impossible (the extremal's own ``t_f`` may exceed
``m0/k``, or the family of extremals may end); the solver then says so where its continuation
stops (:mod:`brachistochrone.solving.diagnosis`).

What is not checked here: the length scale ``a`` has no necessary bound of its own (for any
``a`` a motion exists that turns the disk with its centre held at rest by ``u2 = W g``, which
does no work); an ``a`` too small for the final position to be resolved against the round-off
of the positions along the motion is recognised after the shooting
(:mod:`brachistochrone.solving.diagnosis`), since the excursion is known only then.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from .description import PRINTED
from .params import Params, not_allowed
from .system import System


def invariant_weight(model: str, R: float) -> float:
    """Weight ``c`` of ``p3^2`` in the form the controls conserve: 1 for eq. (18) as printed,
    ``R^2`` for the paper's derived equations (``symbolic.export.invariant_weight``, which
    numpy-only code cannot call; ``tests/test_feasibility.py`` checks that they agree)."""
    return 1.0 if model == PRINTED else R**2


def _bounds(params: Params) -> tuple[float, float, float, float]:
    """``(L, A, kappa, thrust)``: the path to cover [m], the bound of dw/dt [m/s^2], the
    factor of ``w0^2 <= kappa 2 E0 / W0``, and the thrust's bound per unit of ``w`` [1/s]
    (see the module docstring)."""
    c = invariant_weight(params.model, params.R)
    q1, q2, q3 = params.q_final
    thrust = params.k * params.v_r * math.sqrt(2 + c / params.R**2) / params.M
    L = math.sqrt(q1**2 + q2**2 + c * q3**2)
    return L, params.g + thrust, max(1.0, c / params.R**2), thrust


def _energy(params: Params, w0: float, kappa: float) -> float:
    """The largest ``E0`` whose ``w0`` bound is ``w0``: ``E0 = W0 w0^2 / (2 kappa)``."""
    return params.initial_mass * w0**2 / (2 * kappa)


def fastest_arrival(params: Params, E0: float) -> float:
    """Lower bound [s] of the arrival time of every admissible motion from ``E0`` [J] (the
    bound ``T`` of condition 1; it assumes ``m >= 0``, i.e. ``t <= m0/k``)."""
    L, A, kappa, _ = _bounds(params)
    w0 = math.sqrt(kappa * 2 * E0 / params.initial_mass)
    return 2 * L / (w0 + math.sqrt(w0**2 + 2 * A * L))


def lowest_energy(params: Params | System) -> float:
    """The smallest ``E0`` [J] with :func:`fastest_arrival` ``<= m0/k`` (0 if every energy
    passes): below it the points' mass runs out before any motion can arrive (0 for a
    described system that is not the paper's disk: no bound is known)."""
    if isinstance(params, System):
        return 0.0 if params.paper is None else lowest_energy(params.paper)
    tau = params.mass_depletion_time
    L, A, kappa, _ = _bounds(params)
    if math.isinf(tau) or L <= A * tau**2 / 2:
        return 0.0
    return _energy(params, (L - A * tau**2 / 2) / tau, kappa)


def climbing_energy(params: Params | System) -> float:
    """The smallest ``E0`` [J] that condition 2 allows (0 if the final position is not above
    the start): below it no motion reaches ``q2_final``. For a described system that is not
    the paper's disk, ``Pi(q0)`` where it is positive (below it no motion starts), else 0."""
    if isinstance(params, System):
        if params.paper is not None:
            return climbing_energy(params.paper)
        return max(params.initial_potential, 0.0)
    lift = params.g * params.q2_final
    if lift <= 0:
        return 0.0
    _, A, kappa, thrust = _bounds(params)
    tau = params.mass_depletion_time
    if thrust == 0:
        return _energy(params, math.sqrt(2 * lift), kappa)
    # w0^2/2 + B w0 + C >= lift with B = thrust tau, C = thrust A tau^2 / 2 (tau finite: k > 0)
    B, C = thrust * tau, thrust * A * tau**2 / 2
    if C >= lift:
        return 0.0
    return _energy(params, -B + math.sqrt(B**2 + 2 * (lift - C)), kappa)


def mass_problem(params: Params, E0, key: str = "E0") -> str | None:
    """The line refusing ``E0`` (named ``key``, shown as given) because the points' mass runs
    out first."""
    tau = params.mass_depletion_time
    fastest = fastest_arrival(params, float(E0))
    if not fastest > tau:
        return None
    why = (
        f"no motion: the points' mass m0 - k t runs out at t = m0/k = {tau:.3g} s, before "
        f"the fastest possible arrival (>= {fastest:.3g} s at E0 = {E0:g} J)"
    )
    allowed = (
        f"a number >= {lowest_energy(params):.3g} with params.m0 = {params.m0:g} and "
        f"params.k = {params.k:g}"
    )
    return not_allowed(key, E0, allowed, why)


def height_problem(params: Params, E0, key: str = "E0") -> str | None:
    """The line refusing ``E0`` (named ``key``, shown as given) as too low to lift the disk to
    ``q2_final``."""
    needed = climbing_energy(params)
    if not E0 < needed:
        return None
    why = (
        f"no motion: the final position, boundary.q2_final = {params.q2_final:g} m above the "
        f"start, is higher than E0 = {E0:g} J can lift the disk against gravity "
        f"(params.g = {params.g:g}), counting the thrust's work and the spin the controls can "
        f"turn into speed"
    )
    return not_allowed(key, E0, f"a number >= {needed:.3g}", why)


def feasibility_problems(
    params: Params | System, energies: Iterable[tuple[str, object]]
) -> list[str]:
    """Every necessary condition that ``params`` and the energies break, one line each.

    Parameters
    ----------
    params : Params or System
        The parameter set (its values already allowed one by one), or a described system
        (:func:`system_problems` unless it is the paper's disk).
    energies : iterable of (key, E0)
        Each initial energy [J] to be solved, with the key that names it in messages
        (``"E0"``, ``"energies[2]"``, ``"sweep.low"``); a value that is not a positive number
        (the word ``critical``, known only after solving) is skipped.

    Returns
    -------
    list of str
        Empty if every condition holds.

    Examples
    --------
    >>> import textwrap
    >>> from brachistochrone.core.params import Params
    >>> [line] = feasibility_problems(Params(m0=0.1, k=5.0), [("E0", 10.0)])
    >>> print(textwrap.fill(line, 88))
    E0 = 10.0 is not allowed; allowed: a number >= 1.86e+04 with params.m0 = 0.1 and
    params.k = 5 (no motion: the points' mass m0 - k t runs out at t = m0/k = 0.02 s, before
    the fastest possible arrival (>= 0.356 s at E0 = 10 J))
    """
    if isinstance(params, System):
        if params.paper is None:
            return system_problems(params, energies)
        params = params.paper
    problems = []
    for key, E0 in energies:
        if isinstance(E0, (int, float)) and not isinstance(E0, bool) and E0 > 0:
            for check in (mass_problem, height_problem):
                problem = check(params, E0, key)
                if problem:
                    problems.append(problem)
    return problems


def potential_problem(system: System, E0, key: str = "E0") -> str | None:
    """The line refusing ``E0`` (named ``key``) at or below the potential energy of the
    start, ``Pi(q0)`` (eq. 12 with ``T >= 0``)."""
    floor = system.initial_potential
    if E0 > floor:
        return None
    why = (
        f"no motion: E0 ≤ Π(q0) = {floor:.6g} J, the potential energy (5) of system "
        f"{system.name} at the start, leaves no kinetic energy (eq. 12)"
    )
    return not_allowed(key, E0, f"a number > {floor:.6g}", why)


def depletion_problem(system: System, E0, key: str = "E0") -> str | None:
    """The line refusing every ``E0`` of a system whose first point is spent at the start."""
    if system.mass_depletion_time > 0:
        return None
    why = f"no motion: point {system.depleted_point}'s mass runs out at t = 0 s (eq. 1)"
    return not_allowed(key, E0, "none for these parameters", why)


def system_problems(system: System, energies: Iterable[tuple[str, object]]) -> list[str]:
    """:func:`feasibility_problems` of a described system that is not the paper's disk: the
    conditions that hold for every body (module docstring), one line each."""
    problems = []
    for key, E0 in energies:
        if isinstance(E0, (int, float)) and not isinstance(E0, bool) and E0 > 0:
            for check in (potential_problem, depletion_problem):
                problem = check(system, E0, key)
                if problem:
                    problems.append(problem)
    return problems
