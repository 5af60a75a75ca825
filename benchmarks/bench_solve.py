"""Section ``solve``: the shooting solve of every default case, in one process.

* the critical-energy search (``solving.critical.energy.locate_critical_energy`` with the defaults'
  search settings: Newton on min_t F_N |v_b| with its exact derivative);
* :func:`brachistochrone.solve` from a cold start (Newton and the 2001-point dense trajectory,
  as the ``solve`` rule does it) with the native backend, and with the scipy reference backend
  (its t_f difference and its time ratio to the native one);
* a warm start: ``solving.continuation.continue_to`` from the neighbouring case's solution,
  plus the trajectory.

The items of the three solves are those the table of benchmarks/README.md reads
(``SOLVE_ITEMS`` of ``brachistochrone.reporting.readme``). Leaves the cold-start solves in
``context.shared["cold"]`` (case key -> (median seconds, result)) for a later section that
compares against them.
"""

from __future__ import annotations

from common import row, timed

from brachistochrone.api import solve
from brachistochrone.core.cases import CRITICAL, case_key
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.reporting.readme import SOLVE_ITEMS
from brachistochrone.solving.continuation import continue_to
from brachistochrone.solving.critical.energy import locate_critical_energy
from brachistochrone.solving.shooting import ShootingMap

SECTION = "solve"
#: Points of the dense trajectory a ``solve`` job writes (as :func:`brachistochrone.solve`).
TRAJECTORY_POINTS = 2001


def critical_search(params, compiled):
    """The critical energy by the defaults' search settings."""
    search = DEFAULTS["critical"]
    return locate_critical_energy(params, compiled, search["search_start"], search["growth"])


def run(context) -> list[dict]:
    params, compiled = context.model()
    few = max(1, context.runs // 3)  # the search and the scipy backend take ~30x longer
    stats = timed(lambda: critical_search(params, compiled), few)
    E0c = stats[3].E0c
    rows = [
        row(
            SECTION,
            "critical energy search (Newton with the exact derivative, from a cold start)",
            CRITICAL,
            few,
            stats,
            detail=f"E0c={E0c!r} J, {stats[3].evaluations} solves",
        )
    ]
    energies = [(case_key(e), E0c if e == CRITICAL else float(e)) for e in DEFAULTS["energies"]]
    cold = {}
    for key, E0 in energies:
        stats = timed(lambda E0=E0: solve(E0, params, compiled=compiled), context.runs)
        res = stats[3]
        if not res.success:
            raise RuntimeError(f"shooting failed at E0={key}: {res.message}")
        cold[key] = (stats[0], res)
        rows.append(
            row(SECTION, SOLVE_ITEMS["native"], key, context.runs, stats, tf=res.tf,
                detail=f"{res.nfev} shots")
        )  # fmt: skip
    context.shared["cold"] = cold
    for key, E0 in energies:
        stats = timed(lambda E0=E0: solve(E0, params, compiled=compiled, backend="scipy"), few)
        res = stats[3]
        rows.append(
            row(
                SECTION,
                SOLVE_ITEMS["scipy"],
                key,
                few,
                stats,
                tf=res.tf,
                tf_minus_shooting=res.tf - cold[key][1].tf,
                ratio_to_shooting=stats[0] / cold[key][0],
                detail=f"{res.nfev} shots",
            )
        )
    shooter = ShootingMap(params, compiled)
    for i, (key, E0) in enumerate(energies):
        neighbour = energies[i - 1 if i > 0 else 1][0]
        start = cold[neighbour][1]

        def warm(start=start, E0=E0):
            return shooter.trajectory(continue_to(shooter, start, E0), TRAJECTORY_POINTS)

        stats = timed(warm, context.runs)
        rows.append(
            row(
                SECTION,
                SOLVE_ITEMS["warm"],
                key,
                context.runs,
                stats,
                tf=stats[3].tf,
                tf_minus_shooting=stats[3].tf - cold[key][1].tf,
                detail=f"from E0={neighbour}",
            )
        )
    return rows
