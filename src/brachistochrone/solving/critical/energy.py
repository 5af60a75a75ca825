r"""Critical energy: the E0 at which min over t of the normal reaction F_N first reaches zero.

Above it the unilateral constraint of the fixed centrode would have to pull, so the disk
detaches (the paper's row 7, printed as 203.322 J).

The definition is ``g(E0) = min_t F_N(t; E0) = 0``. Where the base speed ``|v_b| > 0``, ``F_N``
and ``N = F_N |v_b|`` have the same sign at every instant, so the root of ``g`` is the root of
``h(E0) = min_t N(t; E0)``, reached at the same ``t`` (:mod:`brachistochrone.postprocess.extrema`).
``h`` is the function to solve: ``g`` is steep and curved near the root (the needle of F_N at
the near-cusp of the fixed centrode) and jumps to ~-770 N a few 0.01 J above it, where the
centrode's tangent reverses; ``h`` is smooth and nearly linear (8.3 N m/s per J at the root of
the printed model, 10 N m/s per J at 100 J).

The root is found by Newton's method in E0 with exact derivatives:

* the shooting tangent ``dz/dE0`` (:meth:`~.shooting.ShootingMap.energy_tangent`, from the
  solve's own Jacobian, exact with the native backend);
* the state sensitivity ``dy(t)/dz`` at fixed ``t`` (the variational equations integrated to
  ``t``, :meth:`~.shooting.ShootingMap.state_sensitivity`);
* the envelope theorem: at the minimiser ``t_N`` of ``N``, ``dN/dt = 0`` (or ``t_N = 0`` is
  fixed), so

  .. math:: \frac{dh}{dE_0} = \nabla_y N(y(t_N)) \cdot \frac{\partial y(t_N)}{\partial z}
            \frac{dz}{dE_0},

  with ``grad N`` by central differences of an explicit function of the state.

Each Newton iterate is one solve: continuation from the previous extremal (tangent
predictor), then one more Newton step of the shooting to round-off, so that ``h`` carries no
convergence noise. The iteration stops when the Newton correction is at most
:data:`CRITICAL_ENERGY_XTOL`; from the paper's ``search_start`` it takes 5 solves. Safeguards:
a Newton step is at most a factor :data:`CRITICAL_MAX_STEP` in E0; once ``h`` has been seen on
both sides of zero, steps leaving that bracket are replaced by its midpoint; while ``h`` still
rises with E0 (left of its maximum, where Newton would go the wrong way) the search steps up by
the factor ``growth`` of the configuration. At the root, ``t_star`` and ``F_N_min`` are located
on the fine grid of :func:`~brachistochrone.postprocess.extrema.min_normal_reaction`, as for
every case.

From any parameter set (:func:`find_critical_energy`, the command line's ``critical`` and the
cold starts of the maps) the start may lie where ``h <= 0`` already: the disk detaches there,
and the energies where it rolls (``h > 0``), if any, lie below or above. Above the maximum of
``h`` (``dh/dE0 < 0``) the search takes Newton steps down towards the root, below it
(``dh/dE0 >= 0``) up; once points on both sides of the maximum have ``h <= 0``, the zero of
``dh/dE0`` between them is sought by the secant: a point with ``h > 0`` starts the Newton
iteration above, with the bracket of the points met; a maximum of ``h`` that stays negative
means the disk detaches at every energy, and energies below the necessary conditions of
:mod:`brachistochrone.core.feasibility` mean there is no motion: each a one-line reason.
(One concept, the root of ``h`` and the search for its sign change, hence ~300 lines.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...core.feasibility import climbing_energy, lowest_energy
from ...core.params import Params
from ...core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ...core.system import System
from ...numeric.compiled import CompiledModel
from ...postprocess.extrema import (
    min_normal_numerator,
    min_normal_reaction,
    normal_numerator_gradient,
)
from ..continuation import ContinuationStall, cold_start, continue_to
from ..diagnosis import diagnose
from ..result import PHYSICALLY_INFEASIBLE, ShootingResult, SolveError
from ..shooting import ShootingMap

#: Critical energy: Newton stops when its correction is at most this [J], well below the
#: paper's printed 1e-3 J (absolute); the root is then known to ~1e-12 J (quadratic
#: convergence on a nearly linear h).
CRITICAL_ENERGY_XTOL = 1e-9

#: The search gives up above this energy [J]: at 1e4 J the disk crosses 0.7 m in ~20 ms, far
#: beyond any energy where the constraint still pushes.
CRITICAL_E_MAX = 1e4

#: A Newton step changes E0 by at most this factor (from the paper's start, 100 J, the first
#: step goes to 203.5 J, a factor 2.03).
CRITICAL_MAX_STEP = 4.0

#: Newton iterations (solves) at most: 5 suffice from the paper's start for either model.
CRITICAL_MAX_SOLVES = 12

#: :func:`find_critical_energy` looks for energies where the disk rolls no lower than this
#: [J]: the cold start resolves E0 down to ~1e-4 J (:mod:`.continuation`), and a window of
#: rolling below 1e-2 J would be below every energy of interest (the paper's lowest is 10 J).
CRITICAL_E_MIN = 1e-2

#: The maximum of h over E0 counts as located, and as negative if h < 0 there, when the
#: energies on its two sides with h <= 0 are within this factor - 1 of each other: h is
#: smooth, so its maximum exceeds their larger h by ~(this * E0)^2 |h''| / 8, ~1e-4 N m/s at
#: the measured curvatures (~10 N m/s per J^2 at ~7 J, k = 0.1 kg/s, R = 0.1 m, consistent).
WINDOW_RTOL = 1e-3

#: Solves of the search for an energy with h > 0 at most: halving the distance to the maximum
#: of h takes ~10 from a bracket of a factor 4 to WINDOW_RTOL, the descent from 1e4 J to
#: 1e-2 J by factors of CRITICAL_MAX_STEP another 10.
WINDOW_MAX_SOLVES = 24


@dataclass
class CriticalEnergy:
    """Result of :func:`locate_critical_energy` and :func:`find_critical_energy`."""

    E0c: float  # [J]
    t_star: float  # time of the zero of F_N [s]
    F_N_min: float  # min_t F_N at E0c [N], ~0
    bracket: tuple  # energies [J] with min F_N > 0 and < 0 (see locate_critical_energy)
    evaluations: int  # solves: extremals at distinct energies
    solution: ShootingResult


@dataclass
class _Point:
    """One Newton iterate: the extremal at E0, h = min_t N and dh/dE0."""

    result: ShootingResult
    h: float
    slope: float

    @property
    def E0(self) -> float:
        return self.result.E0


def locate_critical_energy(
    params: Params,
    compiled: CompiledModel,
    E_start: float,
    growth: float,
    E_max: float = CRITICAL_E_MAX,
    solver: SolverSetting = DEFAULT_SOLVER,
) -> CriticalEnergy:
    """Locate the critical energy by Newton's method on ``h(E0) = min_t F_N |v_b|`` from
    ``E_start`` (see the module docstring).

    ``E_start`` and ``growth`` are the ``critical`` section of the configuration: the start of
    the search, and the factor of the upward steps taken while ``h`` still rises with E0 (none
    from the paper's start). ``solver`` is the setting of every shot (:mod:`.shooting`).

    Returns
    -------
    CriticalEnergy
        ``bracket`` is ``(E0c - d, E0c + d)`` with ``d`` the larger of the last Newton
        correction and ``CRITICAL_ENERGY_XTOL``: ``h`` has opposite signs at its ends by the
        tangent at E0c (``|h(E0c)| < |dh/dE0| d``, checked), evaluated ones where the
        iteration has met both signs.

    Raises
    ------
    SolveError
        If ``min_t F_N <= 0`` already at ``E_start``, a solve fails, or no root is found
        below ``E_max`` within :data:`CRITICAL_MAX_SOLVES` solves.
    """
    shooter = ShootingMap.of(params, compiled, solver)
    point = _evaluate(shooter, cold_start(shooter, E_start), compiled, params)
    if point.h <= 0:
        raise SolveError(
            f"critical energy: min F_N <= 0 already at the search start E0 = {E_start:g} J "
            f"(min F_N |v_b| = {point.h:.6g} N m/s); lower critical.search_start"
        )
    return _newton_from(shooter, point, 1, growth, E_max, point, None)


def find_critical_energy(
    params: Params,
    compiled: CompiledModel,
    E_start: float,
    growth: float,
    E_max: float = CRITICAL_E_MAX,
    solver: SolverSetting = DEFAULT_SOLVER,
) -> CriticalEnergy:
    """:func:`locate_critical_energy` from any parameter set: where ``min_t F_N <= 0`` at
    ``E_start``, first the search for energies where it is positive (module docstring).

    Where ``h(E_start) > 0`` (the paper's parameters from its ``search_start``) the result is
    :func:`locate_critical_energy`'s, operation for operation. Where the necessary conditions
    (:mod:`brachistochrone.core.feasibility`) allow no energy below some ``E_low`` >
    :data:`CRITICAL_E_MIN`, an ``E_start`` below ``2 E_low`` is raised to ``2 E_low``.

    Raises
    ------
    SolveError
        With a one-line reason: no motion (a necessary condition, or where the family of
        extremals ends: :mod:`.diagnosis`), the disk detaches at every energy (the largest
        ``min_t F_N |v_b|`` over E0 is negative), ``min F_N`` stays positive up to ``E_max``,
        or a numerical failure.
    """
    floor = max(CRITICAL_E_MIN, lowest_energy(params), climbing_energy(params))
    floor_reason = _below(params, floor)
    E_start = max(E_start, 2 * floor) if floor > CRITICAL_E_MIN else E_start
    shooter = ShootingMap.of(params, compiled, solver)
    try:
        try:
            start = cold_start(shooter, E_start)
        except ContinuationStall as stall:
            # The extremals end above the start (the cold start comes down from an anchor
            # above it): the search starts where they end and goes no lower.
            status, message = diagnose(shooter, stall)
            if status != PHYSICALLY_INFEASIBLE or not stall.last.E0 > E_start:
                raise SolveError(f"critical energy: {message}") from None
            start, floor = stall.last, stall.last.E0
            floor_reason = f"the lowest energy with an extremal: {message}"
        point = _evaluate(shooter, start, compiled, params)
        if point.h > 0:
            return _newton_from(shooter, point, 1, growth, E_max, point, None)
        point, evaluations, hi = _window(shooter, point, floor, floor_reason, E_max)
        return _newton_from(shooter, point, evaluations, growth, E_max, point, hi)
    except ContinuationStall as stall:
        raise SolveError(f"critical energy: {diagnose(shooter, stall).message}") from None


def _window(shooter, point, floor: float, floor_reason: str, E_max: float):
    """From ``point`` with ``h <= 0``: ``(a point with h > 0, solves made, the lowest point
    above it with h <= 0 or None)``, else :class:`SolveError` saying why there is none
    (``floor_reason``: why the search goes no lower than ``floor`` [J])."""
    params, compiled, start = shooter.params, shooter.compiled, point.E0
    above = below = None  # points with h <= 0 above and below the maximum of h
    evaluations = 1
    while point.h <= 0:
        if point.slope < 0:
            above = point if above is None or point.E0 < above.E0 else above
        else:
            below = point if below is None or point.E0 > below.E0 else below
        if above is not None and below is not None:
            best = max(above, below, key=lambda p: p.h)
            if above.E0 <= below.E0 * (1 + WINDOW_RTOL):
                raise SolveError(
                    f"critical energy: the disk detaches at every energy: min_t F_N < 0 "
                    f"throughout, its largest value over E0 (min F_N |v_b| = {best.h:.3g} N m/s "
                    f"near E0 = {best.E0:.6g} J) is negative"
                )
            share = min(max(below.slope / (below.slope - above.slope), 0.1), 0.9)
            target = below.E0 + share * (above.E0 - below.E0)  # secant zero of dh/dE0
        else:  # Newton towards the root, at most a factor CRITICAL_MAX_STEP
            newton = point.E0 - point.h / point.slope if point.slope != 0 else math.inf
            low, high = point.E0 / CRITICAL_MAX_STEP, point.E0 * CRITICAL_MAX_STEP
            target = min(max(newton, low), high)
        if target < floor:
            if not point.E0 > floor:
                where = f"from {start:g} J down to" if start > point.E0 else "at"
                raise SolveError(
                    f"critical energy: the disk detaches {where} {point.E0:.6g} J (min F_N "
                    f"|v_b| = {point.h:.3g} N m/s there, falling as E0 rises), {floor_reason}"
                )
            target = floor
        if target > E_max:
            raise SolveError(
                f"critical energy: min_t F_N < 0 from {start:g} J up to {E_max:g} J (the disk "
                "detaches at every energy searched)"
            )
        if evaluations >= WINDOW_MAX_SOLVES:
            raise SolveError(
                f"critical energy: no energy with min_t F_N > 0 found within "
                f"{WINDOW_MAX_SOLVES} solves (last E0 = {point.E0:.6g} J, min F_N |v_b| = "
                f"{point.h:.3g} N m/s)"
            )
        try:
            result = continue_to(shooter, point.result, target)
        except ContinuationStall as stall:
            raise SolveError(
                f"critical energy: the disk detaches at every energy from {start:g} J to "
                f"{stall.last.E0:.6g} J, where the search stops: {diagnose(shooter, stall)[1]}"
            ) from None
        point = _evaluate(shooter, result, compiled, params)
        evaluations += 1
    return point, evaluations, above


def _below(params: Params | System, floor: float) -> str:
    """Why the search goes no lower than ``floor`` [J], in words."""
    if isinstance(params, System) and params.paper is None:
        if floor == climbing_energy(params):
            return f"below which E0 ≤ Π(q0) = {floor:.6g} J leaves no motion"
        return f"the lowest energy searched (CRITICAL_E_MIN = {CRITICAL_E_MIN:g} J)"
    if floor == lowest_energy(params):
        return "below which the points' mass m0 - k t runs out before any motion can arrive"
    if floor == climbing_energy(params):
        return f"below which no motion reaches boundary.q2_final = {params.q2_final:g} m"
    return f"the lowest energy searched (CRITICAL_E_MIN = {CRITICAL_E_MIN:g} J)"


def _newton_from(shooter, point, evaluations, growth, E_max, lo, hi) -> CriticalEnergy:
    """Newton's iteration on ``h`` from the evaluated ``point`` (``evaluations`` solves so
    far; ``lo`` and ``hi`` the points with ``h > 0`` and ``h <= 0`` met so far, or None) to
    the root (see :func:`locate_critical_energy`)."""
    params, compiled = shooter.params, shooter.compiled
    while True:
        step = _newton_step(point, lo, hi, growth)
        if abs(step) <= CRITICAL_ENERGY_XTOL:
            break
        if evaluations >= CRITICAL_MAX_SOLVES:
            raise SolveError(
                f"critical energy: no root of min_t F_N within {CRITICAL_MAX_SOLVES} solves "
                f"(last E0 = {point.E0!r} J, min F_N |v_b| = {point.h:.3g} N m/s)"
            )
        E_next = point.E0 + step
        if E_next > E_max:
            raise SolveError(f"critical energy: min F_N stays positive up to {E_max:g} J")
        result = continue_to(shooter, point.result, E_next)
        point = _evaluate(shooter, result, compiled, params)
        evaluations += 1
        if point.h > 0:
            lo = point if lo is None or point.E0 > lo.E0 else lo
        else:
            hi = point if hi is None or point.E0 < hi.E0 else hi
    half = max(abs(step), CRITICAL_ENERGY_XTOL)
    if not abs(point.h) < abs(point.slope) * half:
        raise SolveError(
            f"critical energy: min F_N |v_b| = {point.h:.3g} N m/s at E0 = {point.E0!r} J is "
            f"not bracketed within +-{half:.2g} J by its slope {point.slope:.3g}"
        )
    low = max(point.E0 - half, lo.E0 if lo is not None and lo is not point else -math.inf)
    high = min(point.E0 + half, hi.E0 if hi is not None and hi is not point else math.inf)
    shooter.trajectory(point.result, 2)
    t_star, f_min = min_normal_reaction(point.result, compiled, params)
    return CriticalEnergy(point.E0, t_star, f_min, (low, high), evaluations, point.result)


def _evaluate(shooter: ShootingMap, result: ShootingResult, compiled, params) -> _Point:
    """``h`` and ``dh/dE0`` at a converged ``result``, first polished to round-off."""
    polished = shooter.newton(result.z, result.E0, min_iter=1)
    if not polished.success:
        raise SolveError(
            f"critical energy: no extremal at E0 = {result.E0!r} J: {polished.message}"
        )
    shooter.trajectory(polished, 2)
    t_N, h = min_normal_numerator(polished, compiled, params)
    y, S = shooter.state_sensitivity(polished.z, t_N)
    dy_dE = S @ shooter.energy_tangent(polished)
    slope = float(normal_numerator_gradient(y, compiled, params) @ dy_dE)
    return _Point(polished, h, slope)


def _newton_step(point: _Point, lo: _Point | None, hi: _Point | None, growth: float) -> float:
    """The next change of E0 [J] (see the safeguards in the module docstring)."""
    E0 = point.E0
    if point.slope >= 0:  # h rises or is flat: Newton would go the wrong way
        target = E0 * growth if hi is None else (E0 + hi.E0) / 2
        return target - E0
    target = E0 - point.h / point.slope
    target = min(max(target, E0 / CRITICAL_MAX_STEP), E0 * CRITICAL_MAX_STEP)
    # A converged step is taken as it is: at a root to round-off the target can round to E0
    # itself, an end of the bracket, and bisecting from there would walk away from the root.
    converged = abs(target - E0) <= CRITICAL_ENERGY_XTOL
    if lo is not None and hi is not None and not lo.E0 < target < hi.E0 and not converged:
        target = (lo.E0 + hi.E0) / 2
    return target - E0
