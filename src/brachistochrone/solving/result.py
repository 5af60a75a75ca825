"""The result of a shooting solve, and the error a failed one raises in the pipeline."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

#: Status of a solve refused before or after the shooting because a necessary physical
#: condition fails (:mod:`brachistochrone.core.feasibility`); 0-3 are Newton's
#: (:mod:`.newton`).
PHYSICALLY_INFEASIBLE = 4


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
        0 converged, 1 iteration limit, 2 no descent (line search failed), 3 integration failed,
        4 (:data:`PHYSICALLY_INFEASIBLE`) no motion: a necessary physical condition fails.
    message : str
        What happened, in words.
    residuals : tuple of float
        ``(q1(0)/a, q2(0)/a, q3(0), (E(0) - E0)/E0)`` at the returned unknowns.
    residual_norm : float
        Max-norm of ``residuals``.
    nit, nfev : int
        Newton iterations and trajectory integrations used.
    jacobian : ndarray or None
        ``d residuals / d z`` at the returned unknowns, shape ``(4, 4)``, where the solve had it
        (the native backend's variational equations); ``None`` otherwise.
    t, y : ndarray
        Dense trajectory: times ascending from 0 to ``tf`` and the nine reduced unknowns
        ``(q1, q2, q3, q4, p1, p2, p3, lambda3, v3)``, shape ``(9, len(t))`` (empty if failed).
        A solve may defer it (:meth:`defer_trajectory`): it is then integrated when first read.
    sol : callable or None
        Dense-output interpolant ``sol(t) -> y`` of the converged trajectory (deferred with
        ``t`` and ``y``).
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
    jacobian: np.ndarray | None = field(repr=False, default=None, compare=False)
    _t: np.ndarray = field(repr=False, default_factory=lambda: np.empty(0))
    _y: np.ndarray = field(repr=False, default_factory=lambda: np.empty((9, 0)))
    _sol: object = field(repr=False, default=None)
    _pending: Callable | None = field(repr=False, default=None, compare=False)

    @property
    def z(self) -> np.ndarray:
        """Shooting unknowns ``(p1(tf), p2(tf), p3(tf), tf)``."""
        return np.array([*self.p_final, self.tf])

    def defer_trajectory(self, make: Callable) -> None:
        """Attach the trajectory later: ``make()`` returns ``(t, y, sol)`` when first read."""
        self._pending = make

    def _dense(self) -> None:
        if self._pending is not None:
            make, self._pending = self._pending, None
            self._t, self._y, self._sol = make()

    @property
    def t(self) -> np.ndarray:
        self._dense()
        return self._t

    @t.setter
    def t(self, value) -> None:
        self._pending, self._t = None, value

    @property
    def y(self) -> np.ndarray:
        self._dense()
        return self._y

    @y.setter
    def y(self, value) -> None:
        self._pending, self._y = None, value

    @property
    def sol(self):
        self._dense()
        return self._sol

    @sol.setter
    def sol(self, value) -> None:
        self._pending, self._sol = None, value
