"""The result of a shooting solve, and the error a failed one raises in the pipeline."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


class SolveError(RuntimeError):
    """A shooting solve did not converge; the message says why and where."""


@dataclass
class ShootingResult:
    """Outcome of one shooting solve (modelled on scipy's ``OptimizeResult``).

    Attributes
    ----------
    E0 : float
        Initial energy [J].
    tf : float
        Minimum time [s].
    p_final : tuple of float
        ``(p1, p2, p3)`` at ``t_f`` [m/s, m/s, rad/s].
    success : bool
        Whether every boundary residual is at or below ``core.tolerances.RESIDUAL_TOL``.
    status : int
        0 converged, 1 iteration limit, 2 no descent (line search failed), 3 integration failed.
    message : str
        What happened, in words.
    residuals : tuple of float
        ``(q1(0)/a, q2(0)/a, q3(0), (E(0) - E0)/E0)`` at the returned unknowns.
    residual_norm : float
        Max-norm of ``residuals``.
    nit, nfev : int
        Newton iterations and trajectory integrations used.
    t, y : ndarray
        Dense trajectory: times ascending from 0 to ``tf`` and the nine reduced unknowns
        ``(q1, q2, q3, q4, p1, p2, p3, lambda3, v3)``, shape ``(9, len(t))`` (empty if failed).
    sol : callable or None
        Dense-output interpolant ``sol(t) -> y`` of the converged trajectory.
    """

    E0: float
    tf: float
    p_final: tuple
    success: bool
    status: int
    message: str
    residuals: tuple
    residual_norm: float
    nit: int
    nfev: int
    t: np.ndarray = field(repr=False, default_factory=lambda: np.empty(0))
    y: np.ndarray = field(repr=False, default_factory=lambda: np.empty((9, 0)))
    sol: object = field(repr=False, default=None)

    @property
    def z(self) -> np.ndarray:
        """Shooting unknowns ``(p1(tf), p2(tf), p3(tf), tf)``."""
        return np.array([*self.p_final, self.tf])
