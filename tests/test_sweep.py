"""The energy sweep (issue 18): warm starts from the shooting tangent, and the extrema of each
energy located from the previous energy's with the fine grid's own result to the last bit."""

from __future__ import annotations

import numpy as np
import pytest

from brachistochrone import Params
from brachistochrone.core.catalog import SWEEP
from brachistochrone.core.params import MODELS
from brachistochrone.postprocess.extrema import (
    max_friction,
    min_normal_reaction,
    search_grid,
    tracked_extrema,
)
from brachistochrone.solving.continuation import cold_start, continue_to
from brachistochrone.solving.critical.energy import locate_critical_energy
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.solving.sweep import energy_grid, sweep_energies
from brachistochrone.symbolic.compile import compile_model

#: Energies of the sweep's test, fractions of the critical energy: the top, where the features
#: are sharpest, the range below it where they move fastest, and the far end.
FRACTIONS = (1.0, 0.999, 0.99, 0.95, 0.8, 0.5, 0.1, 0.01)


@pytest.fixture(scope="module")
def critical():
    out = {}
    for model in MODELS:
        params, compiled = Params(model=model), compile_model(model)
        out[model] = (params, compiled, locate_critical_energy(params, compiled, 100.0, 1.05))
    return out


def fine(result, compiled, params):
    grid = search_grid(result, compiled, params)
    return (
        min_normal_reaction(result, compiled, params, grid),
        max_friction(result, compiled, params, grid),
    )


@pytest.mark.parametrize("model", MODELS)
def test_tracked_extrema_are_the_fine_grids_to_the_last_bit(critical, model):
    """From the previous energy's extrema, as a sweep walks down from E0c."""
    params, compiled, found = critical[model]
    shooter = ShootingMap(params, compiled)
    current = cold_start(shooter, found.E0c)
    near = None
    for fraction in FRACTIONS:
        current = shooter.trajectory(continue_to(shooter, current, fraction * found.E0c), 2)
        reference = fine(current, compiled, params)
        if near is not None:
            assert tracked_extrema(current, compiled, params, near) == reference, fraction
        near = (reference[0][0], reference[1][0])


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_sweep_rows_are_the_solutions_with_their_extrema(critical, model):
    params, compiled, found = critical[model]
    energies = energy_grid(0.9 * found.E0c, found.E0c, 6)
    rows = sweep_energies(energies, params, compiled)
    assert [r["E0"] for r in rows] == list(energies) and set(rows[0]) == set(SWEEP.columns)
    shooter = ShootingMap(params, compiled)
    for row in rows:
        result = shooter.trajectory(
            shooter.newton(
                np.array([row["p1f"], row["p2f"], row["p3f"], row["tf"]]), row["E0"], maxiter=0
            ),
            2,
        )
        assert result.success  # the row's unknowns meet the boundary conditions
        (t_n, f_n), (t_mu, mu) = fine(result, compiled, params)
        assert (row["t_min_F_N"], row["min_F_N"]) == (t_n, f_n)
        assert (row["t_max_friction"], row["max_friction"]) == (t_mu, mu)
    assert rows[-1]["max_friction"] == np.inf or rows[-1]["max_friction"] > 1e4
    assert np.all(np.diff([r["tf"] for r in rows]) < 0)
