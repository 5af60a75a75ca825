"""The fit of the parameters over a system's own names (issue 26): the parameters fitted are
those its sensitivities are taken with, and the combinations it estimates besides them are
read off its description with sympy (its total mass at t0, its points' thrusts). For the
paper's disk they are the ones the fit always had, ``M + 2 m0`` and ``k v_r``, with the same
values and gradients; for offset-centre the total mass takes B's mass in, and M, m0 and m_B,
which its geometry tells apart, are each estimated on their own from a table this test
computes and rounds itself.
"""

from __future__ import annotations

import math

import pytest
from sandbox import ROOT

from brachistochrone import Params, solve
from brachistochrone.audit import parameter_fit as fitting
from brachistochrone.core.description import load
from brachistochrone.core.system import system, with_parameters
from brachistochrone.symbolic.combinations import combinations

SYSTEMS = ROOT / "config" / "systems"
#: A recovered parameter must be within this many of its standard errors of the true one (as
#: tests/test_parameter_fit.py: the rounding moves an estimate by about one standard error).
WITHIN_STD = 4.0
#: The offset-centre table: five energies between its start's potential energy (24.5 J) and
#: its critical energy (51.0 J), t_f to 6 decimals and p(t_f) to 5, as Table 1 prints them.
ENERGIES = ("30", "35", "40", "45", "50")
DECIMALS = {"tf": 6, "p1f": 5, "p2f": 5, "p3f": 5}
#: What the offset-centre table is computed with: B a little heavier, g = 9.81 m/s^2.
TRUE = {"m_B": 5.2, "g": 9.81}


def test_the_papers_fitted_parameters_and_combinations_are_the_ones_it_had():
    assert fitting.FITTED == ("M", "m0", "k", "v_r", "R", "g", "a")
    p = Params(M=20.5, m0=9.5, k=0.41, v_r=10.2)
    found = fitting.combinations_of(p)
    assert [c.name for c in found] == ["M + 2 m0", "k v_r"]
    values = fitting.parameter_values(p)
    mass, thrust = found
    assert mass.value(values) == p.initial_mass  # bit for bit: the paper's numbers stay
    assert mass.gradient(values) == {"M": 1.0, "m0": 2.0}
    assert thrust.value(values) == p.k * p.v_r
    assert thrust.gradient(values) == {"k": p.v_r, "v_r": p.k}


@pytest.mark.parametrize(
    "name, expected",
    [
        ("paper", ["M + 2 m0", "k v_r"]),
        ("offset-centre", ["M + m0 + m_B", "k v_r"]),  # B's mass counts, B does not push
        ("uniform-exponential", ["M + 2 m0", "m0 v_r/tau"]),  # m' = -m0/tau at t0
    ],
)
def test_the_combinations_are_read_off_the_description(name, expected):
    desc = load(SYSTEMS / f"{name}.yaml")
    fitted = fitting.fitted_parameters(system(desc))
    assert [c.name for c in combinations(desc, fitted)] == expected


@pytest.fixture(scope="module")
def offset_fit():
    from brachistochrone.symbolic.compile import compile_system

    start = system(SYSTEMS / "offset-centre.yaml")
    compiled = compile_system(start)
    true = with_parameters(start, TRUE)
    rows = []
    for E0 in ENERGIES:
        result = solve(float(E0), true, compiled=compiled, n_points=2)
        assert result.success, result.message
        cells = dict(zip(DECIMALS, (result.tf, *result.p_final), strict=True))
        rows.append({"E0": E0, **{c: f"{v:.{DECIMALS[c]}f}" for c, v in cells.items()}})
    table = fitting.PrintedTable.from_rows(rows)
    guesses = [solve(E, start, compiled=compiled, n_points=2) for E in table.energies]
    return fitting.parameter_values(true), fitting.fit(table, start, compiled, guesses)


def test_a_system_is_fitted_over_its_own_names(offset_fit):
    true, found = offset_fit
    assert found.success, found.message
    assert found.names == ("M", "m0", "k", "m_B", "v_r", "R", "g", "a")
    assert found.directions.shape == (8, 8)
    estimate = fitting.parameter_values(found.estimate)
    for name in found.names:  # its geometry separates every mass: no flat direction
        assert found.identifiable[name] and 0 < found.std[name] < math.inf, name
        assert abs(estimate[name] - true[name]) <= WITHIN_STD * found.std[name], name
    assert abs(estimate["g"] - 9.80665) > 10 * found.std["g"]  # 9.81 is told from 9.80665


def test_a_systems_combinations_are_estimated(offset_fit):
    true, found = offset_fit
    assert list(found.combined) == ["M + m0 + m_B", "k v_r"]
    mass, std = found.combined["M + m0 + m_B"]
    assert abs(mass - (true["M"] + true["m0"] + true["m_B"])) <= WITHIN_STD * std
    thrust, std = found.combined["k v_r"]
    assert abs(thrust - true["k"] * true["v_r"]) <= WITHIN_STD * std
    # the product is pinned down better than its parts (k alone enters the mass law weakly)
    assert std / thrust < found.std["k"] / true["k"]
