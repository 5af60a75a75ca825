"""Energy sweep: t_f, final velocities, min_t F_N and max_t |F_T|/F_N on a dense E0 grid.

The extremal is followed by continuation in E0 inside one process
(:meth:`~.shooting.Shooter.continue_to` from each grid point to the next), anchored once at the
top of the grid where the straight-line cold start converges at once, then walked down. At
each energy the dense-output trajectory gives

* ``min_t F_N`` and where it is reached (:func:`~.critical.min_normal_reaction`, eq. 44);
* ``max_t mu`` with ``mu = |F_T| / F_N`` (the friction coefficient rolling needs), located on
  the same fine grid and refined by bounded Brent maximisation (the maximum is as sharp as the
  minimum of ``F_N`` near the critical energy); infinite where ``F_N`` reaches zero.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import minimize_scalar

from . import tolerances as tol
from .compiled import CompiledModel
from .critical import SEARCH_GRID, min_normal_reaction, normal_reaction_along
from .params import Params
from .reactions import friction_coefficient
from .shooting import Shooter, ShootingResult, SolveError

COLUMNS = (
    "E0",
    "tf",
    "p1f",
    "p2f",
    "p3f",
    "min_F_N",
    "t_min_F_N",
    "max_friction",
    "t_max_friction",
    "nit",
)


def energy_grid(E_low: float, E_high: float, n: int) -> np.ndarray:
    """``n`` energies uniform from ``E_low`` to ``E_high`` [J], both included."""
    if not (0 < E_low < E_high and n >= 2):
        raise ValueError(
            f"sweep grid: need 0 < low < high and n >= 2, got low={E_low!r}, "
            f"high={E_high!r}, n={n!r}"
        )
    return np.linspace(E_low, E_high, n)


def max_friction(result: ShootingResult, compiled: CompiledModel, params: Params):
    """``(t, mu_max)``: where and how large ``|F_T| / F_N`` gets along a solution."""
    t = np.linspace(0.0, result.tf, SEARCH_GRID)
    mu = friction_coefficient(*normal_reaction_along(result, compiled, params, t))
    i = int(np.argmax(mu))
    if not math.isfinite(mu[i]) or i in (0, t.size - 1):
        return float(t[i]), float(mu[i])

    def negative(s):
        F_T, F_N = normal_reaction_along(result, compiled, params, s)
        return -float(friction_coefficient(F_T, F_N)[0])

    opt = minimize_scalar(
        negative, bounds=(t[i - 1], t[i + 1]), method="bounded", options={"xatol": tol.T_STAR_XTOL}
    )
    return float(opt.x), float(-opt.fun)


def sweep(energies, params: Params, compiled: CompiledModel) -> list[dict]:
    """Solve at every energy of ``energies`` by continuation; one row (:data:`COLUMNS`) each.

    Raises
    ------
    SolveError
        If the continuation stalls or a solve does not converge (the message names E0).
    """
    energies = sorted(float(e) for e in energies)
    shooter = Shooter(params, compiled)
    current = shooter.anchor(energies[-1])
    rows = []
    for E0 in reversed(energies):
        current = shooter.continue_to(current, E0)
        if not current.success:
            raise SolveError(f"sweep: no converged extremal at E0 = {E0!r} J: {current.message}")
        shooter.trajectory(current, 2)
        t_n, f_n = min_normal_reaction(current, compiled, params)
        t_mu, mu = max_friction(current, compiled, params)
        p1, p2, p3 = current.p_final
        rows.append(
            {
                "E0": E0,
                "tf": current.tf,
                "p1f": p1,
                "p2f": p2,
                "p3f": p3,
                "min_F_N": f_n,
                "t_min_F_N": t_n,
                "max_friction": mu,
                "t_max_friction": t_mu,
                "nit": current.nit,
            }
        )
    return rows[::-1]


def monotone_ranges(E0, values) -> list[tuple]:
    """Maximal E0 ranges ``(E_start, E_end, sign)`` on which ``values`` rises (+1) or falls (-1)."""
    E0, values = np.asarray(E0, float), np.asarray(values, float)
    signs = np.sign(np.diff(values))
    ranges, start = [], 0
    for i in range(1, signs.size + 1):
        if i == signs.size or signs[i] != signs[start]:
            ranges.append((float(E0[start]), float(E0[i]), int(signs[start])))
            start = i
    return ranges
