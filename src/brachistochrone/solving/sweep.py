"""Energy sweep: t_f, final velocities, min_t F_N and max_t |F_T|/F_N on a dense E0 grid.

The extremal is followed by continuation in E0 inside one process
(:func:`~.continuation.continue_to` from each grid point to the next, the shooting tangent as
predictor), anchored once at the top of the grid where the straight-line cold start converges
at once, then walked down. At each energy the dense-output trajectory gives

* ``min_t F_N`` and where it is reached (eq. 44, ``postprocess.extrema.min_normal_reaction``);
* ``max_t mu`` with ``mu = |F_T| / F_N`` (the friction coefficient rolling needs), located on
  the same grid and refined by bounded Brent maximisation (the maximum is as sharp as the
  minimum of ``F_N`` near the critical energy); infinite where ``F_N`` reaches zero.

The grid is the fine one of every case at the top energy (the critical one, where the
features are sharpest) and, below it, a coarser one with the previous energy's extrema
inserted (``postprocess.extrema.tracked_grid``): the features widen as E0 falls, and each
extremum is refined by the same Brent search in the bracket of its neighbouring samples, so
the values are those of the fine grid to Brent's tolerance (1e-12 s).
"""

from __future__ import annotations

import numpy as np

from ..core.params import Params
from ..core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ..numeric.compiled import CompiledModel
from ..postprocess.extrema import (
    max_friction,
    min_normal_reaction,
    search_grid,
    tracked_extrema,
)
from .continuation import anchor, continue_to
from .result import SolveError
from .shooting import ShootingMap


def energy_grid(E_low: float, E_high: float, n: int) -> np.ndarray:
    """``n`` energies uniform from ``E_low`` to ``E_high`` [J], both included."""
    if not (0 < E_low < E_high and n >= 2):
        raise ValueError(
            f"sweep grid: need 0 < low < high and n >= 2, got low={E_low!r}, "
            f"high={E_high!r}, n={n!r}"
        )
    return np.linspace(E_low, E_high, n)


def sweep_energies(
    energies,
    params: Params,
    compiled: CompiledModel,
    solver: SolverSetting = DEFAULT_SOLVER,
    progress=None,
) -> list[dict]:
    """Solve at every energy of ``energies`` by continuation; one row each (the columns of
    ``sweep_energy.csv``, :data:`brachistochrone.core.catalog.SWEEP`)
    (``solver``: the setting of every shot, :mod:`.shooting`).

    ``progress(done, total, row)``, if given, is called after each energy (for the job's log).

    Raises
    ------
    SolveError
        If the continuation stalls or a solve does not converge (the message names E0).
    """
    energies = sorted(float(e) for e in energies)
    shooter = ShootingMap.of(params, compiled, solver)
    current = anchor(shooter, energies[-1])
    rows, near = [], None
    for E0 in reversed(energies):
        current = continue_to(shooter, current, E0)
        if not current.success:
            raise SolveError(f"sweep: no converged extremal at E0 = {E0!r} J: {current.message}")
        shooter.trajectory(current, 2)
        if near is None:  # the fine grid, one evaluation of the reactions for both extrema
            grid = search_grid(current, compiled, params)
            (t_n, f_n), (t_mu, mu) = (
                min_normal_reaction(current, compiled, params, grid),
                max_friction(current, compiled, params, grid),
            )
        else:
            (t_n, f_n), (t_mu, mu) = tracked_extrema(current, compiled, params, near)
        near = (t_n, t_mu)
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
        if progress is not None:
            progress(len(rows), len(energies), rows[-1])
    return rows[::-1]
