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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..core.params import Params
from ..numeric.compiled import CompiledModel
from ..postprocess.extrema import (
    min_normal_numerator,
    min_normal_reaction,
    normal_numerator_gradient,
)
from .continuation import cold_start, continue_to
from .result import ShootingResult, SolveError
from .shooting import DEFAULT_BACKEND, ShootingMap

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


@dataclass
class CriticalEnergy:
    """Result of :func:`locate_critical_energy`."""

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
    backend: str = DEFAULT_BACKEND,
) -> CriticalEnergy:
    """Locate the critical energy by Newton's method on ``h(E0) = min_t F_N |v_b|`` from
    ``E_start`` (see the module docstring).

    ``E_start`` and ``growth`` are the ``critical`` section of the configuration: the start of
    the search, and the factor of the upward steps taken while ``h`` still rises with E0 (none
    from the paper's start). ``backend`` is the shooting's (:mod:`.shooting`).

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
    shooter = ShootingMap(params, compiled, backend=backend)
    point = _evaluate(shooter, cold_start(shooter, E_start), compiled, params)
    if point.h <= 0:
        raise SolveError(
            f"critical energy: min F_N <= 0 already at the search start E0 = {E_start:g} J "
            f"(min F_N |v_b| = {point.h:.6g} N m/s); lower critical.search_start"
        )
    evaluations, lo, hi = 1, point, None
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
    if lo is not None and hi is not None and not lo.E0 < target < hi.E0:
        target = (lo.E0 + hi.E0) / 2
    return target - E0
