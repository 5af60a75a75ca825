"""The cold start: a crude guess at an anchor energy, then continuation in E0 to the wanted one.

No number of the paper enters: the straight-line guess (:func:`physical_guess`) uses only E0
and the boundary conditions. It converges where kinetic energy dominates gravity and thrust
(from ~40 J at the paper's parameters), so :func:`anchor` climbs in energy from E0 until Newton
converges, and :func:`continue_to` follows the extremal from there to the wanted energy, down
or up, with the shooting tangent as predictor in log E0 (:func:`cold_start` does both).

Why this is robust down to the smallest energies: as E0 falls the extremal tends to the one
that starts from rest (t_f stays finite, ~0.97 s at the paper's parameters), so in log E0 the
family flattens and the tangent predictor keeps Newton in its basin with steps of a factor
1.5 (15 steps, ~200 shots, from the anchor at 65 J to 1e-3 J). Below ~1e-4 J (paper's
parameters) the energy residual ``(E(0) - E0)/E0`` reaches the round-off of E(0) and the
continuation stalls: a numerical limit, which :mod:`.diagnosis` names. Where the family of
extremals itself ends before the wanted energy (the mass runs out, the rotation stops, a
fold) the continuation stalls too, and :mod:`.diagnosis` says which.
"""

from __future__ import annotations

import math

import numpy as np

from ..core.params import Params
from ..core.system import System
from .result import ShootingResult, SolveError
from .shooting import ShootingMap

#: The straight-line guess is tried at E0 * 2**j for j = 0..ANCHOR_DOUBLINGS (2**40 ~ 1e12:
#: from the smallest energy tested, 1e-3 J, the ladder reaches 1e9 J, far above where kinetic
#: energy dominates gravity and thrust for every parameter set of the property test; a rung
#: below that fails in one integration), each with at most ANCHOR_NEWTON_ITER Newton
#: iterations (a guess that needs more is in the wrong basin).
ANCHOR_DOUBLINGS = 40
ANCHOR_NEWTON_ITER = 25

#: Continuation steps in log E0: at most log(CONTINUATION_MAX_RATIO) (a factor 1.5 keeps the
#: predictor within Newton's basin on every default case), lengthened by the factor
#: CONTINUATION_GROWTH after an easy step, halved after a failed one, and given up below
#: log(CONTINUATION_MIN_RATIO) (a step of 1e-6 relative in E0 that still fails means the
#: extremal ends there, or the residual cannot be resolved).
CONTINUATION_MAX_RATIO = 1.5
CONTINUATION_MIN_RATIO = 1.0 + 1e-6
CONTINUATION_GROWTH = 1.5

#: Continuation in E0: a Newton solve from the predictor that has not converged after this
#: many iterations is abandoned and the step halved (converging ones take 2-8 on the default
#: and k = 0 ... 1 kg/s cases; a failing one used to spend 15 iterations with ~100 line-search
#: shots before the step was halved). The step grows only after solves that took at most
#: CONTINUATION_EASY_ITER iterations, so it does not oscillate across the boundary of the
#: predictor's basin.
CONTINUATION_NEWTON_ITER = 10
CONTINUATION_EASY_ITER = 4

#: A continuation gives up after this many failed solves: those that reach their energy fail
#: at most twice (100 random parameter sets as in tests/test_cold_start.py), those that stop
#: at the end of the extremal family fail 19-37 times when left to halve their step to
#: CONTINUATION_MIN_RATIO, approaching the end ever more slowly and expensively (near a stop
#: of the rotation each shot takes up to MAX_STEPS steps).
CONTINUATION_MAX_FAILURES = 16


class ContinuationStall(SolveError):
    """The continuation could not take another step: ``path`` holds the converged extremals
    from the start (``last`` is the last of them), ``target`` the energy it was heading for
    [J], ``failed`` the last failed solve."""

    def __init__(self, message: str, path: list, target: float, failed):
        super().__init__(message)
        self.path, self.target, self.failed = path, target, failed

    @property
    def last(self) -> ShootingResult:
        return self.path[-1]


def physical_guess(params: Params | System, E0: float) -> np.ndarray:
    """Crude unknowns ``(p(t_f), t_f)`` from E0 alone: straight-line uniform motion.

    The kinetic energy of the start, ``T0 = E0 - Pi(q0)`` (eq. 12), is taken as translation
    along the chord of the displacement, ``T0 = 1/2 a_ee v^2`` with ``a_ee = e.a(q0, t0) e``
    the metric along the chord's direction ``e`` (the total mass: ``W0 = M + 2 m0`` for the
    disk); ``t_f`` is the chord over that speed, and the final velocities are the average
    ones. Without a displacement (the centre returns to its start) ``T0`` is taken as rotation
    instead: ``t_f`` is the turn over the angular speed ``sqrt(2 T0 / a_33)`` (``a_33 = W0
    R^2`` for the disk). The energy and metric are the system's
    (:attr:`~brachistochrone.core.system.System.initial_metric`).
    """
    metric = params.initial_metric
    kinetic = E0 - params.initial_potential
    dq = np.array(params.q_final)
    chord = math.hypot(dq[0], dq[1])
    if chord > 0:
        if metric[0][1] == 0 and metric[0][0] == metric[1][1]:
            along = metric[0][0]  # the total mass, whatever the direction (|e| = 1)
        else:
            e0, e1 = dq[0] / chord, dq[1] / chord
            along = e0 * e0 * metric[0][0] + 2 * e0 * e1 * metric[0][1] + e1 * e1 * metric[1][1]
        tf = chord / math.sqrt(2 * kinetic / along)
    else:
        tf = abs(dq[2]) / math.sqrt(2 * kinetic / metric[2][2])
    return np.array([*(dq / tf), tf])


def anchor(
    shooting: ShootingMap, E0: float, max_doublings: int = ANCHOR_DOUBLINGS
) -> ShootingResult:
    """Solve from :func:`physical_guess` at E0, or at E0 * 2**j for the first j that works."""
    energy = E0
    for _ in range(max_doublings + 1):
        guess = physical_guess(shooting.params, energy)
        result = shooting.newton(guess, energy, maxiter=ANCHOR_NEWTON_ITER)
        if result.success:
            return result
        energy *= 2
    raise SolveError(
        f"cold start: the physical guess converged at none of "
        f"E0 * 2**j, j = 0..{max_doublings} (E0 = {E0:g} J); last: {result.message}"
    )


def cold_start(shooting: ShootingMap, E0: float) -> ShootingResult:
    """Solve at ``E0`` without a guess: :func:`anchor`, then :func:`continue_to` ``E0``.

    Raises
    ------
    SolveError
        If no anchor converges; :class:`ContinuationStall` if the continuation stalls.
    """
    return continue_to(shooting, anchor(shooting, E0), E0)


def predict(shooting: ShootingMap, path: list, log_e: float) -> np.ndarray:
    """Unknowns predicted at ``exp(log_e)`` from the solved ``path`` (last entry nearest).

    The tangent ``dz/d log E0 = E0 dz/dE0`` (:meth:`ShootingMap.energy_tangent`) where the
    last solve has its Jacobian (native backend, no extra integration); else the secant of
    the last two solves; else the last unknowns.
    """
    current = path[-1]
    step = log_e - math.log(current.E0)
    if current.jacobian is not None:
        return current.z + current.E0 * shooting.energy_tangent(current) * step
    if len(path) >= 2:
        prev = path[-2]
        slope = (current.z - prev.z) / (math.log(current.E0) - math.log(prev.E0))
        return current.z + slope * step
    return current.z


def continue_to(
    shooting: ShootingMap,
    start: ShootingResult,
    E0: float,
    max_ratio: float = CONTINUATION_MAX_RATIO,
    min_ratio: float = CONTINUATION_MIN_RATIO,
) -> ShootingResult:
    """Follow the extremal from ``start`` to ``E0`` in log E0 (predictor: :func:`predict`).

    The step in log E0 (at most ``log(max_ratio)``) is halved when Newton fails and
    lengthened by :data:`CONTINUATION_GROWTH` after a step that converged in a few iterations.

    Raises
    ------
    ContinuationStall
        If the step falls below ``log(min_ratio)`` or more than
        :data:`CONTINUATION_MAX_FAILURES` solves failed: the message names the last energy
        reached and why its successor failed (:mod:`.diagnosis` tells whether the family of
        extremals ends there).
    """
    path = [start]
    current = start
    failures = 0
    target = math.log(E0)
    step = min(math.log(max_ratio), abs(target - math.log(current.E0)))
    while current.E0 != E0:
        log_e = math.log(current.E0)
        direction = math.copysign(1.0, target - log_e)
        step = min(step, abs(target - log_e))
        e_next = E0 if step == abs(target - log_e) else math.exp(log_e + direction * step)
        guess = predict(shooting, path, math.log(e_next))
        result = shooting.newton(guess, e_next, maxiter=CONTINUATION_NEWTON_ITER)
        if result.success:
            path.append(result)
            current = result
            if result.nit <= CONTINUATION_EASY_ITER:  # lengthen only easy steps
                step = min(step * CONTINUATION_GROWTH, math.log(max_ratio))
        else:
            step /= 2
            failures += 1
            if step < math.log(min_ratio) or failures > CONTINUATION_MAX_FAILURES:
                raise ContinuationStall(
                    f"continuation stalled at E0 = {current.E0:.9g} J towards {E0:g} J: "
                    f"{result.message} (residuals {_show(result.residuals)})",
                    path,
                    E0,
                    result,
                )
    return current


def _show(residuals) -> str:
    return "(" + ", ".join(f"{r:.3g}" for r in residuals) + ")"
