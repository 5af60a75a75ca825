r"""The critical point as one root: the extremal, its energy and the time where F_N vanishes.

The critical energy is where ``h(E0) = min_t N(t; E0)`` reaches zero, ``N = F_N |v_b|``
(:mod:`.energy`). Instead of nesting a minimisation over ``t`` inside a root search over
``E0``, the conditions are one square system, as continuation tools continue fold curves
(the minimally augmented systems of BifurcationKit, AUTO's fold continuation): the unknowns
``X = (p1(t_f), p2(t_f), p3(t_f), t_f, E0, t*)`` solve

.. math:: r(z, E_0) = 0, \qquad N(y(t^*; z)) = 0, \qquad c(t^*) = 0,

with ``r`` the four shooting residuals (:mod:`.shooting`), ``y(t*; z)`` the state of the
backward shot at ``t*`` and ``c`` the condition of the *case* of the minimum:

``interior``
    ``N_t(y(t*)) = dN/dt = grad N . f = 0``: the minimum of N lies inside ``(0, t_f)``;
``start``
    ``t* = 0``: the minimum is at the start (``N`` rises from there);
``end``
    ``t* = t_f``: the minimum is at the arrival.

The Jacobian is exact in its shooting rows (the variational equations, :mod:`.shooting`) and
in ``d y(t*) / dz`` (:meth:`~.shooting.ShootingMap.state_sensitivity`); ``d y(t*)/dt* =
f(y(t*))``; ``grad N`` is a complex step of the generated code (exact to round-off), ``N_t`` is
``grad N . f`` and ``grad N_t`` central differences of complex steps, ~1e-10 relative
(:mod:`.numerator`). Newton's iteration from a predictor (a
neighbour's root, :mod:`brachistochrone.solving.maps`, :mod:`.curve`) stops when its
correction is below :data:`POINT_XTOL`, relative to each unknown's scale; it converges
quadratically, so the root is then known to round-off.

A root of the system is a local statement; the critical energy needs the *global* minimum of
``N``: after convergence ``N`` is sampled on the grid of
:func:`~brachistochrone.postprocess.extrema.min_normal_numerator`, and a sample below
``-GLOBAL_TOL N_ref`` means another minimum is lower (the minimum has jumped, or moved to an
end, or the root is a maximum): the system is solved again in that minimum's case from its
sample (:func:`critical_point`, at most :data:`MAX_SWITCHES` times). ``slope = dh/dE0`` at the
root (the envelope theorem, with the shooting tangent) tells the upper root (``< 0``: the disk
rolls below it, detaches above) from a lower one (``> 0``).

One concept, the augmented system with its Jacobian, its cases and their switches, hence its
~340 lines.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...core import tolerances as tol
from ...postprocess.extrema import NUMERATOR_GRID
from ..newton import CONVERGED, EVALUATION_FAILED, ITERATION_LIMIT, NO_DESCENT
from ..result import ShootingResult
from ..shooting import IntegrationFailure, ShootingMap
from .energy import find_critical_energy
from .numerator import numerator_columns, numerator_derivatives, references, state_columns

#: Cases of the minimum of N (module docstring), in the order of the check's preference.
INTERIOR, START, END = "interior", "start", "end"
CASES = (INTERIOR, START, END)

#: Newton stops when every correction is at most this, relative to the unknown's scale (|p|,
#: t_f, E0; t* relative to t_f), and takes that correction whole: ~1e2 times the noise of the
#: shots (rtol 1e-12), so that the noise cannot keep it going, and with quadratic convergence
#: the point it reaches is exact to round-off. Measured on the 420 points of the default map
#: (the printed model): 3 corrections at 389 of them, e.g. 3e-4, 5e-8, 4e-15 relative; the
#: last is at most 1e-10 (median 1e-15), the one before at least 1e-10.
POINT_XTOL = 1e-10

#: Newton iterations at most: 2-5 from a neighbour's root on the default map; more means the
#: predictor is outside the basin, and a cold start is cheaper than a long damped iteration.
POINT_MAX_ITER = 12

#: Status of a :class:`CriticalPoint`: Newton's (:mod:`.newton`: 0 converged, 1 iteration
#: limit, 2 no descent, 3 the predictor cannot be evaluated), then the minimum kept moving to
#: another time (MINIMUM_MOVES) or the root is a lower critical energy (LOWER_ROOT).
MINIMUM_MOVES = 5
LOWER_ROOT = 6

#: Backtracking of a Newton step: halved while the scaled residual does not decrease by the
#: fraction 1e-4 of the step (Armijo's rule, as :mod:`.newton`), down to a step of 1/64.
ARMIJO = 1e-4
MIN_STEP = 1.0 / 64

#: A sample of N below -GLOBAL_TOL N_ref at the root is a lower minimum elsewhere: N's samples
#: carry the shots' noise, ~1e-12 N_ref; a second minimum within 1e-9 N_ref of zero is the
#: same critical energy to ~1e-9 N_ref / |dh/dE0| (~1e-7 J on the default map).
GLOBAL_TOL = 1e-9

#: Solves of the system in another case at most, after the check found a lower minimum (each
#: switch lowers E0 to the root of the new minimum, where the old one is positive).
MAX_SWITCHES = 4


@dataclass
class CriticalPoint:
    """A root of the augmented system (module docstring).

    ``success``, ``status`` (see :data:`MINIMUM_MOVES`) and ``message`` say whether it
    converged and its minimum is global; ``X`` is ``(p1, p2, p3, t_f, E0c, t*)``,
    ``residuals`` the six scaled equations there, ``case`` one of :data:`CASES`, ``slope``
    ``dh/dE0`` [N m/s per J], ``nit`` the Newton iterations of all solves, ``result`` the
    extremal at ``E0c`` (with its shooting Jacobian) and ``jacobian`` the system's.
    """

    success: bool
    status: int
    message: str
    X: np.ndarray
    case: str
    residuals: tuple = (math.nan,) * 6
    slope: float = math.nan
    nit: int = 0
    result: ShootingResult | None = field(default=None, repr=False)
    jacobian: np.ndarray | None = field(default=None, repr=False)

    @property
    def E0c(self) -> float:
        return float(self.X[4])

    @property
    def t_star(self) -> float:
        return float(self.X[5])


class AugmentedSystem:
    """The augmented system of one parameter set (module docstring), on a shooting map.

    With ``extend`` (the native backend only) ``t*`` of the interior case may leave
    ``[0, t_f]``: the flow is integrated on beyond the motion's ends, so that a minimum of N
    that leaves through an end is followed smoothly across it (:mod:`.curve` locates
    where it crosses); otherwise such a ``t*`` fails.
    """

    def __init__(self, shooter: ShootingMap, extend: bool = False):
        self.shooter = shooter
        self.params, self.compiled = shooter.params, shooter.compiled
        self.N_ref, self.N_t_ref = references(self.params)
        self.extend = extend and shooter.backend == "native"

    def state(self, z, t: float) -> tuple[np.ndarray, np.ndarray]:
        """``(y(t), dy(t)/dz)`` of the shot ``z`` at ``t`` (beyond ``[0, t_f]`` if
        ``extend``)."""
        return self.shooter.state_sensitivity(z, t, beyond=self.extend)

    def evaluate(self, X, case: str) -> tuple[np.ndarray, np.ndarray]:
        """``(F, J)``: the six scaled equations at ``X`` and their Jacobian ``dF/dX``.

        Raises :class:`~.shooting.IntegrationFailure` where a shot fails or ``t*`` is not in
        ``[0, t_f]``.
        """
        shooter, X = self.shooter, np.asarray(X, dtype=float)
        z, E0, t_star = X[:4], float(X[4]), float(X[5])
        F, J = np.zeros(6), np.zeros((6, 6))
        r, Jr = shooter.residual_jacobian(z, E0)
        F[:4], J[:4, :4] = r, Jr if Jr is not None else shooter.jacobian(z, r, E0)
        J[3, 4] = -(1.0 + r[3]) / E0
        if case == END:
            y = np.array(shooter.final_state(z))
            S = shooter.final_sensitivity(z, y.tolist())
            S[:, 3] += state_columns(self.compiled, "rhs", y[:, None], self.params.physical)[:, 0]
            F[5], J[5, 3], J[5, 5] = t_star - z[3], -1.0, 1.0
        else:
            if case == INTERIOR and not (0.0 <= t_star <= z[3] or self.extend):
                raise IntegrationFailure(f"t* = {t_star:.6g} s is outside [0, t_f]")
            y, S = self.state(z, 0.0 if case == START else t_star)
        N, grad, N_t, grad_t, N_tt = numerator_derivatives(self.compiled, self.params, y)
        F[4], J[4, :4] = N / self.N_ref, grad @ S / self.N_ref
        if case == INTERIOR:
            J[4, 5] = N_t / self.N_ref
            F[5], J[5, :4], J[5, 5] = (
                N_t / self.N_t_ref,
                grad_t @ S / self.N_t_ref,
                N_tt / self.N_t_ref,
            )
        elif case == START:
            F[5], J[5, 5] = t_star, 1.0
        return F, J

    def scale(self, X) -> np.ndarray:
        """The scale of each unknown in the convergence test (module docstring)."""
        p = max(float(np.max(np.abs(X[:3]))), 1e-300)
        return np.array([p, p, p, X[3], X[4], X[3]])

    def solve(self, X0, case: str, maxiter: int = POINT_MAX_ITER) -> CriticalPoint:
        """Newton's iteration from ``X0`` in ``case`` (damped by backtracking), without the
        global check (:func:`critical_point` adds it). Once a correction is below
        :data:`POINT_XTOL` it is taken whole and the root is the point it reaches."""
        X = _placed(np.asarray(X0, dtype=float), case)
        try:
            F, J = self.evaluate(X, case)
        except (IntegrationFailure, ValueError) as exc:
            message = f"critical point: the predictor fails: {exc}"
            return CriticalPoint(False, EVALUATION_FAILED, message, X, case)
        for it in range(maxiter):
            dX = _step(J, F)
            small = bool(np.all(np.abs(dX) <= POINT_XTOL * self.scale(X)))
            norm, step = float(np.linalg.norm(F)), 1.0
            while True:
                trial = _placed(X + step * dX, case)
                try:
                    F_trial, J_trial = self.evaluate(trial, case)
                    if small or np.linalg.norm(F_trial) < (1 - ARMIJO * step) * norm:
                        break
                except (IntegrationFailure, ValueError):
                    pass
                step /= 2
                if small or step < MIN_STEP:
                    return CriticalPoint(
                        False,
                        NO_DESCENT,
                        f"critical point ({case}): no step along the Newton direction reduces "
                        f"the residual at iteration {it} (|F| = {norm:.3g})",
                        X, case, tuple(F.tolist()), nit=it,
                    )  # fmt: skip
            X, F, J = trial, F_trial, J_trial
            if small and np.max(np.abs(F[:4])) <= tol.RESIDUAL_TOL:
                return self.root(X, case, F, J, it + 1)
        return CriticalPoint(
            False,
            ITERATION_LIMIT,
            f"critical point ({case}): not converged in {maxiter} Newton iterations "
            f"(max |F| = {np.max(np.abs(F)):.3g})",
            X, case, tuple(F.tolist()), nit=maxiter,
        )  # fmt: skip

    def root(self, X, case: str, F, J, nit: int) -> CriticalPoint:
        """The converged point at ``X`` whose equations ``F`` and Jacobian ``J`` are
        evaluated there: its extremal (with the shooting Jacobian) and ``dh/dE0``."""
        shooter, z, E0 = self.shooter, X[:4], float(X[4])
        result = shooter.newton(z, E0, maxiter=0)
        if not result.success:  # the residuals F[:4] were below tolerance: cannot happen
            message = f"critical point: {result.message}"
            return CriticalPoint(False, EVALUATION_FAILED, message, X, case, nit=nit)
        result.jacobian = J[:4, :4].copy()
        slope = float(self.N_ref * J[4, :4] @ shooter.energy_tangent(result))
        residuals = tuple(F.tolist())
        return CriticalPoint(
            True, CONVERGED, "converged", X, case, residuals, slope, nit, result, J
        )

    def lower_minimum(self, point: CriticalPoint) -> tuple[str, float] | None:
        """``(case, t)`` of a minimum of N lower than the root's (a sample below
        ``-GLOBAL_TOL N_ref``), or None if the root's minimum is the global one."""
        result = self.shooter.trajectory(point.result, 2)
        case, t, value = self._least(result.sol, result.tf)
        return (case, t) if value < -GLOBAL_TOL * self.N_ref else None

    def sampled_minimum(self, X) -> tuple[str, float] | None:
        """``(case, t)`` where N is least along the shot of ``X[:4]`` (converged or not), or
        None if it cannot be integrated."""
        try:
            sol = self.shooter.integrate(X[:4], dense=True).sol
        except IntegrationFailure:
            return None
        return self._least(sol, float(X[3]))[:2]

    def _least(self, sol, tf: float) -> tuple[str, float, float]:
        """``(case, t, N)`` of the least sample of N on the grid of ``[0, tf]``."""
        t = np.linspace(0.0, tf, NUMERATOR_GRID)
        values = numerator_columns(self.compiled, self.params, sol(t))
        i = int(np.argmin(values))
        case = START if i == 0 else END if i == t.size - 1 else INTERIOR
        return case, float(t[i]), float(values[i])


def _placed(X: np.ndarray, case: str) -> np.ndarray:
    """``X`` with ``t*`` where the case puts it (0, or t_f)."""
    X = X.copy()
    if case == START:
        X[5] = 0.0
    elif case == END:
        X[5] = X[3]
    return X


def _step(J: np.ndarray, F: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.solve(J, -F)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(J, -F, rcond=None)[0]


def critical_point(system: AugmentedSystem, X0, case: str) -> CriticalPoint:
    """The root of the augmented system from ``X0`` in ``case`` whose minimum of N is the
    global one: solved, checked, and solved again in the case of a lower minimum where the
    check finds one (module docstring). ``success`` is False with the reason otherwise."""
    X, nit = np.asarray(X0, dtype=float), 0
    for attempt in range(MAX_SWITCHES + 1):
        point = system.solve(X, case)
        nit += point.nit
        point.nit = nit
        if not point.success:
            lowest = system.sampled_minimum(point.X) if attempt == 0 else None
            if lowest is None or lowest[0] == case and case != INTERIOR:
                return point
            case, t = lowest  # where N is least along the last iterate's shot
        else:
            lower = system.lower_minimum(point)
            if lower is None:
                return point
            case, t = lower
        X = point.X.copy()
        X[5] = t
    return CriticalPoint(
        False,
        MINIMUM_MOVES,
        f"critical point: the minimum of F_N kept moving to another time after {MAX_SWITCHES} "
        "switches",
        point.X, point.case, point.residuals, nit=nit,
    )  # fmt: skip


def cold_critical_point(system: AugmentedSystem, E_start: float, growth: float) -> CriticalPoint:
    """The critical point of ``system``'s parameters without a predictor: the root of
    :func:`~.critical.find_critical_energy` from ``E_start`` (``growth`` its factor; its shots
    with the setting of ``system``'s shooting map), then
    :func:`critical_point` from it in the case where its ``t*`` lies. A root that is not the
    upper critical energy (``slope >= 0``) is a failure.

    Raises
    ------
    SolveError
        Where :func:`~.critical.find_critical_energy` finds no critical energy (its reason).
    """
    params, compiled = system.params, system.compiled
    found = find_critical_energy(params, compiled, E_start, growth, solver=system.shooter.solver)
    X = np.array([*found.solution.z, found.E0c, found.t_star])
    tf = found.solution.tf
    case = START if found.t_star == 0.0 else END if found.t_star == tf else INTERIOR
    point = critical_point(system, X, case)
    if point.success and not point.slope < 0:
        point.success, point.status = False, LOWER_ROOT
        point.message = (
            f"critical point: the root at E0 = {point.E0c:.9g} J has dh/dE0 = "
            f"{point.slope:.3g} >= 0 (a lower critical energy, not the upper one)"
        )
    return point
