"""Damped Newton iteration for square (or least-squares) nonlinear systems ``r(x) = 0``.

Independent of the shooting problem, so that it can be tested on systems with known roots.
Each iteration solves ``J dx = -r`` (by LU for a square nonsingular ``J``, by least squares
otherwise, with the same ``dx`` up to round-off) and backtracks along ``dx`` by halving the
step until the residual norm decreases sufficiently (Armijo's rule with the constants
:data:`NEWTON_SUFFICIENT_DECREASE` and :data:`NEWTON_MIN_STEP` below). A trial point where the
residual cannot be evaluated (the evaluation raises ``failure``) counts as a failed step and is
halved too.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: Backtracking line search: a step is accepted when it lowers |r| by at least this fraction
#: of the step length (Armijo's sufficient decrease, the usual 1e-4), and the step is halved at
#: most down to NEWTON_MIN_STEP (ten halvings; a Newton direction that needs more is useless).
NEWTON_SUFFICIENT_DECREASE = 1e-4
NEWTON_MIN_STEP = 1.0 / 1024

#: Status codes of :class:`NewtonResult` (those of :class:`~.result.ShootingResult`).
CONVERGED, ITERATION_LIMIT, NO_DESCENT, EVALUATION_FAILED = range(4)


@dataclass
class NewtonResult:
    """Outcome of :func:`newton`: the last iterate, its residual, status and message, and the
    Jacobian at the last iterate where the evaluations returned it (``None`` otherwise)."""

    x: np.ndarray
    r: np.ndarray | None  # None when the residual could not be evaluated at x0
    status: int
    message: str
    nit: int
    J: np.ndarray | None = None

    @property
    def success(self) -> bool:
        return self.status == CONVERGED


def newton(
    evaluate: Callable,
    x0,
    *,
    tol_residual: float,
    maxiter: int,
    jacobian: Callable | None = None,
    min_iter: int = 0,
    failure: type[BaseException] = ArithmeticError,
) -> NewtonResult:
    """Solve ``r(x) = 0`` from ``x0`` by damped Newton.

    Parameters
    ----------
    evaluate : callable
        ``evaluate(x, want_jacobian) -> (r, J)``; ``J`` may be ``None`` (then ``jacobian`` is
        called when a Newton step needs it). Raises ``failure`` where ``r`` does not exist.
    x0 : array_like
        Starting point.
    tol_residual : float
        Converged when ``max |r| <= tol_residual``.
    maxiter : int
        Newton iterations at most (0: only evaluate ``x0``).
    jacobian : callable, optional
        ``jacobian(x, r) -> J``, for evaluations that return no ``J``.
    min_iter : int
        Newton steps taken even if ``x0`` already converged (to re-converge a root under other
        settings of ``r``); such a forced step is accepted if it stays converged.
    failure : exception type
        What ``evaluate`` and ``jacobian`` raise where they cannot evaluate.

    Returns
    -------
    NewtonResult
        ``status`` 0 converged, 1 iteration limit, 2 no descent along the Newton direction,
        3 the residual or Jacobian could not be evaluated; ``message`` says which.
    """
    x = np.asarray(x0, dtype=float).copy()
    try:
        r, J = evaluate(x, maxiter > 0)
    except failure as exc:
        return NewtonResult(x, None, EVALUATION_FAILED, f"initial guess: {exc}", 0)
    for it in range(maxiter):
        if it >= min_iter and np.max(np.abs(r)) <= tol_residual:
            return NewtonResult(x, r, CONVERGED, "converged", it, J)
        try:
            J = J if J is not None else jacobian(x, r)
        except failure as exc:
            return NewtonResult(x, r, EVALUATION_FAILED, f"iteration {it}: {exc}", it)
        dx = _step(J, r)
        norm = math.sqrt(r @ r)
        step = 1.0
        while step >= NEWTON_MIN_STEP:
            trial = x + step * dx
            try:
                # An evaluation may return the Jacobian at the trial point from the same work.
                r_trial, J = evaluate(trial, True)
            except failure:
                step /= 2
                continue
            if math.sqrt(r_trial @ r_trial) < (1 - NEWTON_SUFFICIENT_DECREASE * step) * norm:
                break
            # A forced step from a converged point may not lower round-off-level residuals.
            if it < min_iter and np.max(np.abs(r_trial)) <= tol_residual:
                break
            step /= 2
        else:
            return NewtonResult(
                x,
                r,
                NO_DESCENT,
                f"iteration {it}: no step along the Newton direction reduces "
                f"the residual (|r| = {norm:.3g})",
                it,
            )
        x, r = trial, r_trial
    if np.max(np.abs(r)) <= tol_residual:
        return NewtonResult(x, r, CONVERGED, "converged", maxiter, J)
    return NewtonResult(
        x,
        r,
        ITERATION_LIMIT,
        f"iteration limit {maxiter} reached (max |r| = {np.max(np.abs(r)):.3g})",
        maxiter,
    )


def _step(J: np.ndarray, r: np.ndarray) -> np.ndarray:
    """The Newton step ``dx`` with ``J dx = -r``: LU for a square ``J`` (a twentieth of the
    cost of the least-squares solve in a 4 x 4 shooting step), least squares where ``J`` is
    not square or is singular."""
    if J.shape[0] == J.shape[1]:
        try:
            return np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            pass
    return np.linalg.lstsq(J, -r, rcond=None)[0]
