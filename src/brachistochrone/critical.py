"""Critical energy: the E0 at which min over t of the normal reaction F_N first reaches zero.

Above it the unilateral constraint of the fixed centrode would have to pull, so the disk
detaches (the paper's row 7, printed as 203.322 J). ``g(E0) = min_t F_N(t; E0)`` is found on a
fine grid of the dense-output interpolant and refined by bounded Brent minimisation (the
minimum is a sharp feature, ~1e-4 s wide near the critical energy); the root of ``g`` is
bracketed by stepping up in E0 with warm-started solves, then located by Brent's method.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from . import tolerances as tol
from .compiled import CompiledModel, compile_model
from .params import Params
from .reactions import reactions
from .shooting import Shooter, ShootingResult, SolveError

#: Grid on which the minimum of F_N is first located before Brent refines it.
SEARCH_GRID = 20001


def normal_reaction_along(result: ShootingResult, compiled: CompiledModel, params: Params, t):
    """``(F_T, F_N)`` at times ``t`` of a converged solution (from its dense output)."""
    y = np.atleast_2d(result.sol(np.atleast_1d(t)).T).T
    par = params.physical
    return reactions(y, compiled.along("rhs", y, par), compiled.along("control", y, par))


def min_normal_reaction(result: ShootingResult, compiled: CompiledModel, params: Params):
    """``(t_star, F_N(t_star))``: where and how low the normal reaction gets."""
    t = np.linspace(0.0, result.tf, SEARCH_GRID)
    F_N = normal_reaction_along(result, compiled, params, t)[1]
    i = int(np.argmin(F_N))
    lo, hi = t[max(i - 1, 0)], t[min(i + 1, t.size - 1)]
    if i in (0, t.size - 1):
        return float(t[i]), float(F_N[i])
    opt = minimize_scalar(
        lambda s: normal_reaction_along(result, compiled, params, s)[1][0],
        bounds=(lo, hi),
        method="bounded",
        options={"xatol": tol.T_STAR_XTOL},
    )
    return float(opt.x), float(opt.fun)


@dataclass
class CriticalEnergy:
    """Result of :func:`critical_energy`."""

    E0c: float  # [J]
    t_star: float  # time of the zero of F_N [s]
    F_N_min: float  # min_t F_N at E0c [N], ~0
    bracket: tuple  # energies [J] with min F_N > 0 and < 0
    evaluations: int
    solution: ShootingResult


def critical_energy(
    params: Params | None = None,
    compiled: CompiledModel | None = None,
    E_start: float = 100.0,
    growth: float = 1.05,
    E_max: float = 1e4,
) -> CriticalEnergy:
    """Locate the critical energy by bracketing upward from ``E_start`` and Brent's method."""
    params = params or Params()
    compiled = compiled or compile_model(params.model)
    shooter = Shooter(params, compiled)
    current = shooter.continue_to(shooter.anchor(E_start), E_start)
    evaluations = 0
    cache = {}

    def g(E0: float) -> float:
        nonlocal current, evaluations
        result = shooter.continue_to(current, E0)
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
    root = brentq(g, lo, hi, xtol=tol.CRITICAL_ENERGY_XTOL, rtol=4 * np.finfo(float).eps)
    if root not in cache:
        g(root)
    result, t_star, f_min = cache[root]
    return CriticalEnergy(root, t_star, f_min, (lo, hi), evaluations, result)
