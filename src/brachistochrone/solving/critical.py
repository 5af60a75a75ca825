"""Critical energy: the E0 at which min over t of the normal reaction F_N first reaches zero.

Above it the unilateral constraint of the fixed centrode would have to pull, so the disk
detaches (the paper's row 7, printed as 203.322 J). ``g(E0) = min_t F_N(t; E0)`` is found on a
fine grid of the dense-output interpolant and refined by bounded Brent minimisation (the
minimum is a sharp feature, ~1e-4 s wide near the critical energy); the root of ``g`` is
bracketed by stepping up in E0 with warm-started solves, then located by Brent's method.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

from ..core.params import Params
from ..numeric.compiled import CompiledModel
from ..postprocess.extrema import min_normal_reaction
from .continuation import anchor, continue_to
from .result import ShootingResult, SolveError
from .shooting import DEFAULT_BACKEND, ShootingMap

#: Critical energy: root of min_t F_N(E0) = 0 located to this [J], well below the paper's
#: printed 1e-3 J (absolute), and to 4 machine epsilons relative (Brent's finest).
CRITICAL_ENERGY_XTOL = 1e-9
CRITICAL_ENERGY_RTOL = 4 * sys.float_info.epsilon

#: The upward bracketing of the critical energy gives up above this energy [J]: at 1e4 J the
#: disk crosses 0.7 m in ~20 ms, far beyond any energy where the constraint still pushes.
CRITICAL_E_MAX = 1e4


@dataclass
class CriticalEnergy:
    """Result of :func:`locate_critical_energy`."""

    E0c: float  # [J]
    t_star: float  # time of the zero of F_N [s]
    F_N_min: float  # min_t F_N at E0c [N], ~0
    bracket: tuple  # energies [J] with min F_N > 0 and < 0
    evaluations: int
    solution: ShootingResult


def locate_critical_energy(
    params: Params,
    compiled: CompiledModel,
    E_start: float,
    growth: float,
    E_max: float = CRITICAL_E_MAX,
    backend: str = DEFAULT_BACKEND,
) -> CriticalEnergy:
    """Locate the critical energy by bracketing upward from ``E_start`` and Brent's method.

    ``E_start`` and ``growth`` are the ``critical`` section of the configuration; ``backend``
    is the shooting's (:mod:`.shooting`).
    """
    from scipy.optimize import brentq

    shooter = ShootingMap(params, compiled, backend=backend)
    current = continue_to(shooter, anchor(shooter, E_start), E_start)
    evaluations = 0
    cache = {}

    def g(E0: float) -> float:
        nonlocal current, evaluations
        result = continue_to(shooter, current, E0)
        if not result.success:
            raise SolveError(result.message)
        shooter.trajectory(result, 2)
        current = result
        evaluations += 1
        cache[E0] = (result, *min_normal_reaction(result, compiled, params))
        return cache[E0][2]

    lo, g_lo = E_start, g(E_start)
    if g_lo <= 0:
        raise SolveError(
            f"critical energy: min F_N = {g_lo:.6g} N <= 0 already at the "
            f"search start E0 = {E_start:g} J; lower critical.search_start"
        )
    hi = lo * growth
    while g(hi) > 0:
        lo, hi = hi, hi * growth
        if hi > E_max:
            raise SolveError(f"critical energy: min F_N stays positive up to {E_max:g} J")
    root = brentq(g, lo, hi, xtol=CRITICAL_ENERGY_XTOL, rtol=CRITICAL_ENERGY_RTOL)
    if root not in cache:
        g(root)
    result, t_star, f_min = cache[root]
    return CriticalEnergy(root, t_star, f_min, (lo, hi), evaluations, result)
