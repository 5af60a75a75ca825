"""The fit of the parameters to a printed table: it recovers parameters it did not start from,
from a table this test computes and rounds itself, and it says what the table cannot separate."""

from __future__ import annotations

import math

import pytest
from sandbox import ROOT

from brachistochrone import Params, solve
from brachistochrone.audit import parameter_fit as fitting
from brachistochrone.core.catalog import PAPER_TABLE1
from brachistochrone.core.defaults import DEFAULTS

#: The printed table's layout (its energies and how many digits each cell prints).
PRINTED = PAPER_TABLE1.read(ROOT / "config" / "paper" / "table1.csv")
#: Parameters other than the configured ones: g of 9.81 m/s^2 (the question the fit answers for
#: the paper), a slightly heavier disk, another thrust; what the test's table is computed with.
TRUE = {"g": 9.81, "M": 20.5, "k": 0.41, "R": 0.5}
#: A recovered parameter must be within this many of its standard errors of the true one: the
#: rounding of the table moves an estimate by about one standard error.
WITHIN_STD = 4.0


def rounded_table(params: Params, compiled) -> tuple[fitting.PrintedTable, float]:
    """The table of ``params`` at the printed energies, each cell rounded to the printed digits,
    and the sum of squares of its rounding in units of half a last digit."""
    rows, rounding = [], 0.0
    for printed in PRINTED:
        result = solve(float(printed["E0"]), params, compiled=compiled, n_points=2)
        assert result.success, result.message
        row = {"E0": printed["E0"]}
        for column, value in zip(fitting.OUTPUTS, (result.tf, *result.p_final), strict=True):
            decimals = max(0, -int(round(math.log10(fitting.last_digit_unit(printed[column])))))
            row[column] = f"{value:.{decimals}f}"
            half = fitting.last_digit_unit(printed[column]) / 2
            rounding += ((value - float(row[column])) / half) ** 2
        rows.append(row)
    return fitting.PrintedTable.from_rows(rows), rounding


@pytest.fixture(scope="module")
def recovered(compiled):
    true = Params(**TRUE)
    table, rounding = rounded_table(true, compiled)
    start = Params()
    guesses = [solve(E, start, compiled=compiled, n_points=2) for E in table.energies]
    return true, fitting.fit(table, start, compiled, guesses), rounding


def test_the_fit_recovers_the_parameters_of_a_rounded_table(recovered):
    true, found, rounding = recovered
    assert found.success, found.message
    for name in ("k", "v_r", "R", "g", "a"):
        std = found.std[name]
        assert 0 < std < math.inf
        assert abs(getattr(found.estimate, name) - getattr(true, name)) <= WITHIN_STD * std, name
    value, std = found.combined["M + 2 m0"]
    assert abs(value - (true.M + 2 * true.m0)) <= WITHIN_STD * std
    # at the true parameters the rounding is the residuals' only source; the least-squares
    # estimate fits the rounded digits as well or better (to the fit's floor, STEP_TOL^2)
    assert found.chi2 <= rounding + fitting.STEP_TOL**2


def test_g_of_9_81_is_told_from_9_80665(recovered):
    """The question of the issue: the digits of a table computed with 9.81 m/s^2 rule 9.80665
    out by many standard errors."""
    _true, found, _rounding = recovered
    assert abs(found.estimate.g - DEFAULTS["params"]["g"]) > 100 * found.std["g"]


def test_M_and_m0_are_not_separable_but_their_total_is(recovered):
    _true, found, _rounding = recovered
    assert not found.identifiable["M"] and not found.identifiable["m0"]
    assert found.std["M"] == math.inf and found.std["m0"] == math.inf
    flat = found.directions[~found.separable()]
    assert flat.shape[0] == 1  # one combination only: M against m0 (relative changes)
    M, m0 = (flat[0, fitting.FITTED.index(p)] for p in ("M", "m0"))
    # M + 2 m0 unchanged along it: M dM/M + 2 m0 dm0/m0 = 0 at the estimate
    estimate = found.estimate
    assert abs(estimate.M * M + 2 * estimate.m0 * m0) <= 1e-6 * estimate.M * abs(M)
    assert all(found.identifiable[p] for p in ("k", "v_r", "R", "g", "a"))


def test_a_combination_is_written_in_words():
    assert fitting.combination([0.707, -0.707, 0, 0, 0, 0, 1e-9]) == "+0.707 dM/M -0.707 dm0/m0"
