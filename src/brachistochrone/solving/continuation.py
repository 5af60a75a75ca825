"""The cold start: a crude guess at an anchor energy, then continuation in E0.

No number of the paper enters: the straight-line guess (:func:`physical_guess`) uses only E0
and the boundary conditions. It converges where kinetic energy dominates gravity and thrust,
so :func:`anchor` climbs in energy until Newton converges and :func:`continue_to` follows the
extremal back to the wanted energy with a secant predictor in log E0.
"""

from __future__ import annotations

import math

import numpy as np

from ..core.params import Params
from .result import ShootingResult, SolveError
from .shooting import ShootingMap

#: The straight-line guess is tried at E0 * 2**j for j = 0..ANCHOR_DOUBLINGS (256 E0 at most:
#: from 1 J the ladder reaches the energies where kinetic energy dominates), each with at most
#: ANCHOR_NEWTON_ITER Newton iterations (a guess that needs more is in the wrong basin).
ANCHOR_DOUBLINGS = 8
ANCHOR_NEWTON_ITER = 25

#: Continuation steps in log E0: at most log(CONTINUATION_MAX_RATIO) (a factor 1.5 keeps the
#: secant predictor within Newton's basin on every default case), lengthened by the factor
#: CONTINUATION_GROWTH after an easy step, halved after a failed one, and given up below
#: log(CONTINUATION_MIN_RATIO) (a step of 1e-6 relative in E0 that still fails means the
#: extremal ends there).
CONTINUATION_MAX_RATIO = 1.5
CONTINUATION_MIN_RATIO = 1.0 + 1e-6
CONTINUATION_GROWTH = 1.5

#: Continuation in E0: a Newton solve from the secant predictor that has not converged after
#: this many iterations is abandoned and the step halved (converging ones take 3-8 on the
#: default and k = 0 ... 1 kg/s cases; a failing one used to spend 15 iterations with ~100
#: line-search shots before the step was halved). The step grows only after solves that took
#: at most CONTINUATION_EASY_ITER iterations, so it does not oscillate across the boundary
#: of the predictor's basin.
CONTINUATION_NEWTON_ITER = 10
CONTINUATION_EASY_ITER = 4


def physical_guess(params: Params, E0: float) -> np.ndarray:
    """Crude unknowns ``(p(t_f), t_f)`` from E0 alone: straight-line uniform motion.

    All of ``E0`` is taken as translational kinetic energy, ``t_f`` is the chord of the
    displacement over that speed, and the final velocities are the average ones.
    """
    W0 = params.M + 2 * params.m0
    speed = math.sqrt(2 * E0 / W0)
    dq = np.array(params.q_final)
    tf = math.hypot(dq[0], dq[1]) / speed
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


def continue_to(
    shooting: ShootingMap,
    start: ShootingResult,
    E0: float,
    max_ratio: float = CONTINUATION_MAX_RATIO,
    min_ratio: float = CONTINUATION_MIN_RATIO,
) -> ShootingResult:
    """Follow the extremal from ``start`` to ``E0`` with a secant predictor in log E0.

    The step in log E0 (at most ``log(max_ratio)``) is halved when Newton fails and
    lengthened by :data:`CONTINUATION_GROWTH` after a step
    that converged in a few iterations.

    Raises
    ------
    SolveError
        If the step falls below ``log(min_ratio)``: the message names the last energy reached
        and why its successor failed.
    """
    path = [start]
    current = start
    target = math.log(E0)
    step = min(math.log(max_ratio), abs(target - math.log(current.E0)))
    while current.E0 != E0:
        log_e = math.log(current.E0)
        direction = math.copysign(1.0, target - log_e)
        step = min(step, abs(target - log_e))
        e_next = E0 if step == abs(target - log_e) else math.exp(log_e + direction * step)
        guess = current.z
        if len(path) >= 2:
            prev = path[-2]
            slope = (current.z - prev.z) / (log_e - math.log(prev.E0))
            guess = current.z + slope * (math.log(e_next) - log_e)
        result = shooting.newton(guess, e_next, maxiter=CONTINUATION_NEWTON_ITER)
        if result.success:
            path.append(result)
            current = result
            if result.nit <= CONTINUATION_EASY_ITER:  # lengthen only easy steps
                step = min(step * CONTINUATION_GROWTH, math.log(max_ratio))
        else:
            step /= 2
            if step < math.log(min_ratio):
                raise SolveError(
                    f"continuation stalled at E0 = {current.E0:.9g} J towards {E0:g} J: "
                    f"{result.message} (residuals {_show(result.residuals)})"
                )
    return current


def _show(residuals) -> str:
    return "(" + ", ".join(f"{r:.3g}" for r in residuals) + ")"
