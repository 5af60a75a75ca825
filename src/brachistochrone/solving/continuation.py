"""The cold start: a crude guess at an anchor energy, then continuation in E0.

No number of the paper enters: the straight-line guess (:func:`physical_guess`) uses only E0
and the boundary conditions. It converges where kinetic energy dominates gravity and thrust,
so :func:`anchor` climbs in energy until Newton converges and :func:`continue_to` follows the
extremal back to the wanted energy with a secant predictor in log E0.
"""

from __future__ import annotations

import math

import numpy as np

from ..core import tolerances as tol
from ..core.params import Params
from .result import ShootingResult, SolveError
from .shooting import ShootingMap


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
    shooting: ShootingMap, E0: float, max_doublings: int = tol.ANCHOR_DOUBLINGS
) -> ShootingResult:
    """Solve from :func:`physical_guess` at E0, or at E0 * 2**j for the first j that works."""
    energy = E0
    for _ in range(max_doublings + 1):
        guess = physical_guess(shooting.params, energy)
        result = shooting.newton(guess, energy, maxiter=tol.ANCHOR_NEWTON_ITER)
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
    max_ratio: float = tol.CONTINUATION_MAX_RATIO,
    min_ratio: float = tol.CONTINUATION_MIN_RATIO,
) -> ShootingResult:
    """Follow the extremal from ``start`` to ``E0`` with a secant predictor in log E0.

    The step in log E0 (at most ``log(max_ratio)``) is halved when Newton fails and
    lengthened by :data:`~brachistochrone.core.tolerances.CONTINUATION_GROWTH` after a step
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
        result = shooting.newton(guess, e_next, maxiter=tol.CONTINUATION_NEWTON_ITER)
        if result.success:
            path.append(result)
            current = result
            if result.nit <= tol.CONTINUATION_EASY_ITER:  # lengthen only easy steps
                step = min(step * tol.CONTINUATION_GROWTH, math.log(max_ratio))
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
