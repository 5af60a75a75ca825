"""The critical energy along one parameter, continued on the augmented system (issue 20): the
curve agrees with the grid where both exist, and reports its events where the curve turns
(the upper and the lower critical energy meet), the minimum of F_N jumps to another time, or
it moves to the end of the motion; each event checked by what defines it."""

from __future__ import annotations

import numpy as np
import pytest

from brachistochrone import Params
from brachistochrone.solving import maps
from brachistochrone.solving.critical import point as cp
from brachistochrone.solving.critical.curve import critical_curve
from brachistochrone.solving.critical.energy import find_critical_energy
from brachistochrone.solving.result import SolveError
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import compile_model

#: The curve's E0c against the grid's at the same parameter, relative: roots of the same
#: equations from different predictors (measured: <= 1e-14 relative where well conditioned).
GRID_AGREEMENT = 1e-9

#: The turn of E0c(k) of the consistent model at R = 0.1 m: where the upper and the lower
#: critical energy meet, dh/dE0 vanishes; located to the test function's EVENT_TOL, the slope
#: is then this small against its size at the curve's start (measured: ~1e-11).
FOLD_SLOPE = 1e-6


def grid_along(name, model, compiled, rows):
    """The grid's rows at the parameter values of ``rows`` (one axis, increasing)."""
    values = sorted({r[name] for r in rows})
    points = [{name: v} for v in values]
    return {r[name]: r for r in maps.map_points(Params(model=model), compiled, points)}


def test_the_curve_is_the_grid_where_both_exist(compiled):
    curve = critical_curve(Params(), compiled, "k", 0.0, 0.8)
    assert curve.success and curve.message == "reached k = 0.8", curve.message
    assert not curve.events
    assert curve.rows[0]["k"] == 0.0 and curve.rows[-1]["k"] == 0.8
    assert all(r["case"] == "interior" and r["root"] == "upper" for r in curve.rows)
    grid = grid_along("k", "as_printed", compiled, curve.rows)
    for row in curve.rows:
        assert grid[row["k"]]["success"]
        assert abs(grid[row["k"]]["E0c"] - row["E0c"]) <= GRID_AGREEMENT * row["E0c"]
    again = critical_curve(Params(), compiled, "k", 0.0, 0.8)  # the same bytes
    assert [repr(list(r.values())) for r in again.rows] == [
        repr(list(r.values())) for r in curve.rows
    ]


@pytest.mark.slow
def test_the_curve_turns_where_the_disk_detaches_at_every_energy():
    """Consistent model, R = 0.1 m: E0c(k) falls until k ~ 0.0747 kg/s and turns back on the
    lower critical energy (the disk rolls only between the two); beyond the turn the disk
    detaches at every energy, before it the grid has the curve's upper energies."""
    model, compiled = "consistent", compile_model("consistent")
    base = Params(model=model, R=0.1)
    curve = critical_curve(base, compiled, "k", 0.0, 0.1)
    (turn,) = curve.events
    assert turn["event"] == "turn" and turn["detail"].startswith("the curve turns back in k at")
    k_turn = turn["k"]
    assert 0.074 < k_turn < 0.075
    at = curve.rows.index(turn)
    assert all(r["root"] == "upper" and r["k"] < k_turn for r in curve.rows[:at])
    assert all(r["root"] == "lower" and r["k"] < k_turn for r in curve.rows[at + 1 :])
    assert (
        not curve.success and "E0c falls below 0.01 J, the lowest energy searched," in curve.message
    )
    assert "CRITICAL_E_MIN" not in curve.message  # a message in the reader's words
    assert abs(turn["slope"]) <= FOLD_SLOPE * abs(curve.rows[0]["slope"])
    with pytest.raises(SolveError, match="the disk detaches at every energy"):
        find_critical_energy(Params(model=model, R=0.1, k=k_turn + 1e-3), compiled, 100.0, 1.05)
    upper = [r for r in curve.rows[:at]]
    grid = maps.map_points(base, compiled, [{"k": r["k"]} for r in upper])
    for row, cell in zip(upper, grid, strict=True):
        assert abs(cell["E0c"] - row["E0c"]) <= GRID_AGREEMENT * row["E0c"]


def test_the_minimum_jumps_to_another_time(compiled):
    """The printed model at q3_final_over_pi = 2 ... 2.5 (the disk turns a full circle):
    N has two interior minima; the global one jumps from t ~ 0.38 t_f to ~ 0.77 t_f near
    2.453. At the jump both vanish at the same energy, and on both sides the grid (whose
    global check picks the lower minimum) has the curve's energies."""
    curve = critical_curve(Params(), compiled, "q3_final_over_pi", 2.0, 2.5)
    assert curve.success, curve.message
    (jump,) = curve.events
    assert jump["event"] == "jump" and "jumps from t* = " in jump["detail"]
    at = curve.rows.index(jump)
    before, after = curve.rows[at - 1], jump
    assert before["t_star"] / before["tf"] < 0.4 < 0.75 < after["t_star"] / after["tf"]
    lam = jump["q3_final_over_pi"]
    assert 2.45 < lam < 2.46
    system = cp.AugmentedSystem(ShootingMap(Params(q3_final_over_pi=lam), compiled))
    roots = []
    for row in (before, after):  # each minimum's own root at the jump's parameter
        X = np.array([*_extremal(system, row["E0c"]), row["E0c"], row["t_star"]])
        X[5] = row["t_star"] / row["tf"] * X[3]
        roots.append(system.solve(X, cp.INTERIOR))
    assert all(r.success for r in roots)
    assert abs(roots[0].E0c - roots[1].E0c) <= GRID_AGREEMENT * jump["E0c"]
    assert abs(roots[0].t_star - roots[1].t_star) > 0.1
    grid = grid_along("q3_final_over_pi", "as_printed", compiled, curve.rows)
    for row in curve.rows:
        cell = grid[row["q3_final_over_pi"]]
        assert abs(cell["E0c"] - row["E0c"]) <= GRID_AGREEMENT * row["E0c"]
        if row is not jump:  # (at the jump both minima are the lowest)
            assert abs(cell["t_star"] - row["t_star"]) <= 1e-6


def _extremal(system, E0):
    from brachistochrone.solving.continuation import cold_start

    return cold_start(system.shooter, E0).z


def test_the_minimum_moves_to_the_arrival(compiled):
    """The printed model with the arrival below the start, q2_final = -0.5 ... -1 m: the
    interior minimum of N reaches t_f near q2_final = -0.7286 m and stays there; at -1 m the
    curve's E0c is the cold start's (whose F_N is least at t_f)."""
    curve = critical_curve(Params(), compiled, "q2_final", -0.5, -1.0)
    assert curve.success, curve.message
    (end,) = curve.events
    assert end["event"] == "end" and "reaches the end of the motion" in end["detail"]
    assert -0.73 < end["q2_final"] < -0.728
    at = curve.rows.index(end)
    assert all(r["case"] == "interior" and r["t_star"] < r["tf"] for r in curve.rows[:at])
    assert all(r["case"] == "end" and r["t_star"] == r["tf"] for r in curve.rows[at:])
    found = find_critical_energy(Params(q2_final=-1.0), compiled, 100.0, 1.05)
    assert found.t_star == found.solution.tf
    assert abs(curve.rows[-1]["E0c"] - found.E0c) <= 1e-8
