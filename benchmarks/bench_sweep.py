"""Section ``sweep``: 200 energies in [1, 203.3] J solved in one process.

One cold start, then continuation from each solution to the next, each with its dense
trajectory (t_f must fall with E0); and the same grid through
``brachistochrone.solving.sweep.sweep_energies``, which adds min F_N and the largest friction
coefficient per energy (the work of the ``sweep`` rule, here on twice its grid).
"""

from __future__ import annotations

import numpy as np
from common import row, timed

from brachistochrone.solving import sweep as sweep_module
from brachistochrone.solving.continuation import anchor, continue_to
from brachistochrone.solving.shooting import ShootingMap

SECTION = "sweep"
#: The grid: from 1 J to just below the printed model's critical energy (203.32 J).
LOW, HIGH, POINTS = 1.0, 203.3, 200
#: Points of each dense trajectory (as a ``solve`` job writes).
TRAJECTORY_POINTS = 2001


def run(context) -> list[dict]:
    params, compiled = context.model()
    energies = sweep_module.energy_grid(LOW, HIGH, POINTS)

    def continuation():
        shooter = ShootingMap(params, compiled)
        first = continue_to(shooter, anchor(shooter, energies[0]), float(energies[0]))
        current = shooter.trajectory(first, TRAJECTORY_POINTS)
        tfs = [current.tf]
        for E0 in energies[1:]:
            current = continue_to(shooter, current, float(E0))
            current = shooter.trajectory(current, TRAJECTORY_POINTS)
            tfs.append(current.tf)
        return np.array(tfs), shooter.nfev

    stats = timed(continuation, context.slow_runs)
    tfs, shots = stats[3]
    if not np.all(np.diff(tfs) < 0):
        raise RuntimeError("sweep: t_f does not fall with E0")
    rows = [
        row(
            SECTION,
            f"{POINTS} energies in [{LOW:g}, {HIGH:g}] J, continuation + "
            f"{TRAJECTORY_POINTS}-point trajectories, one process",
            "",
            context.slow_runs,
            stats,
            detail=f"{shots} shots; t_f from {tfs[0]:.6f} to {tfs[-1]:.6f} s",
        )
    ]
    stats = timed(
        lambda: sweep_module.sweep_energies(energies, params, compiled), context.slow_runs
    )
    rows.append(
        row(
            SECTION,
            f"{POINTS} energies, solving.sweep (t_f, p(t_f), min F_N, max friction), one process",
            "",
            context.slow_runs,
            stats,
            detail=f"{len(stats[3])} rows, {1000 * stats[0] / POINTS:.1f} ms per energy",
        )
    )
    return rows
