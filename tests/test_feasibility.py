"""A physical failure says so: the necessary conditions checked before the shooting
(core.feasibility), and the ends of the extremal family recognised where a continuation stalls
(solving.diagnosis), each naming the parameter and the bound; a numerical failure keeps the
solver's diagnostic (issue 17)."""

from __future__ import annotations

import re

import pytest

from brachistochrone import Params, solve
from brachistochrone.core.feasibility import (
    climbing_energy,
    fastest_arrival,
    feasibility_problems,
    invariant_weight,
    lowest_energy,
)
from brachistochrone.core.params import MODELS
from brachistochrone.solving.result import PHYSICALLY_INFEASIBLE
from brachistochrone.symbolic.compile import compile_model
from brachistochrone.symbolic.export import invariant_weight_value

#: lowest_energy and climbing_energy are closed forms of the bounds: at them the bound holds
#: with equality to round-off.
CLOSED_FORM_TOL = 1e-12

#: The issue's example: the points' mass runs out at m0/k = 0.02 s.
ISSUE_EXAMPLE = (
    "E0 = 10.0 is not allowed; allowed: a number >= 1.86e+04 with params.m0 = 0.1 and "
    "params.k = 5 (no motion: the points' mass m0 - k t runs out at t = m0/k = 0.02 s, before "
    "the fastest possible arrival (>= 0.356 s at E0 = 10 J))"
)


@pytest.fixture(scope="module")
def models():
    return {model: compile_model(model) for model in MODELS}


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("R", [0.05, 0.5, 2.0])
def test_invariant_weight_is_the_models(model, R):
    params = Params(model=model, R=R)
    assert invariant_weight(model, R) == pytest.approx(
        invariant_weight_value(model, params.physical), rel=1e-15
    )


@pytest.mark.parametrize("model", MODELS)
def test_fastest_arrival_bounds_the_extremals(models, model):
    """The bound holds for the paper's extremals and is not vacuous (within a factor 3)."""
    params = Params(model=model)
    for E0 in (1e-3, 1.0, 10.0, 90.0, 1e3, 1e6):
        result = solve(E0, params, compiled=models[model])
        bound = fastest_arrival(params, E0)
        assert bound <= result.tf <= 3 * bound, (E0, bound, result.tf)


def test_the_issues_example_is_refused_with_its_reason():
    params = Params(m0=0.1, k=5.0)
    assert feasibility_problems(params, [("E0", 10.0)]) == [ISSUE_EXAMPLE]
    result = solve(10.0, params)
    assert result.status == PHYSICALLY_INFEASIBLE and not result.success
    assert result.message == ISSUE_EXAMPLE
    assert result.nfev == 0 and result.t.size == 0


def test_the_refusal_needs_no_model(monkeypatch):
    """Refused before the model is derived: the configuration alone shows it."""
    import brachistochrone.symbolic.compile as compile_module

    def no_derivation(*_args, **_kwargs):
        raise AssertionError("the model was derived for a refused parameter set")

    monkeypatch.setattr(compile_module, "compile_model", no_derivation)
    assert solve(10.0, Params(m0=0.1, k=5.0)).message == ISSUE_EXAMPLE


@pytest.mark.parametrize("model", MODELS)
def test_lowest_energy_is_where_the_mass_bound_binds(model):
    params = Params(model=model, m0=0.1, k=5.0)
    E_min = lowest_energy(params)
    tau = params.mass_depletion_time
    assert fastest_arrival(params, E_min) == pytest.approx(tau, rel=CLOSED_FORM_TOL)
    assert feasibility_problems(params, [("E0", E_min * 0.999)])
    assert not feasibility_problems(params, [("E0", E_min * 1.001)])
    assert lowest_energy(Params(model=model, k=0.0)) == 0.0  # constant mass: no bound


def test_climbing_energy_without_thrust_is_the_potential_energy():
    """Without thrust the consistent model conserves E (controls do no work): reaching a
    height h needs E0 >= W0 g h exactly; the printed model may turn spin into speed at the
    rate 1/R^2, so it needs R^2 as much."""
    for model, factor in (("consistent", 1.0), ("as_printed", 0.5**2)):
        params = Params(model=model, k=0.0, q2_final=0.3)
        W0 = params.M + 2 * params.m0
        assert climbing_energy(params) == pytest.approx(
            factor * W0 * params.g * 0.3, rel=CLOSED_FORM_TOL
        )
    assert climbing_energy(Params(q2_final=-0.3)) == 0.0


def test_lines_name_the_configuration_key_and_skip_the_critical_case():
    params = Params(model="consistent", k=0.0, q2_final=0.3)
    problems = feasibility_problems(params, [("energies[0]", 10), ("energies[1]", "critical")])
    assert len(problems) == 1
    assert problems[0].startswith("energies[0] = 10 is not allowed; allowed: a number >= 118")
    assert "boundary.q2_final = 0.3 m above the start" in problems[0]


def test_a_solvable_height_is_solved(models):
    params = Params(model="consistent", k=0.0, q2_final=0.3)
    result = solve(2 * climbing_energy(params), params, compiled=models["consistent"])
    assert result.success, result.message


# -- the ends of the extremal family, recognised after the shooting ----------------------------


def test_mass_running_out_on_the_way_is_named(models):
    """m0/k = 0.75 s: the bound allows 0.5 J, but the extremal's t_f reaches m0/k first."""
    params = Params(m0=0.3)
    assert not feasibility_problems(params, [("E0", 0.5)])
    result = solve(0.5, params, compiled=models["as_printed"])
    assert result.status == PHYSICALLY_INFEASIBLE
    assert result.message.startswith("no motion at E0 = 0.5 J: following the extremal from ")
    assert "its t_f grows to m0/k = 0.75 s, when the points' mass m0 - k t runs out" in (
        result.message
    )


@pytest.mark.slow
def test_the_disk_stopping_to_turn_is_named(models):
    """A long way (7 m) for a quarter turn: below ~32 J the extremal would stop turning."""
    result = solve(10.0, Params(a=10.0), compiled=models["as_printed"])
    assert result.status == PHYSICALLY_INFEASIBLE
    # Where the continuation gives up depends on its path (the end is approached ever more
    # slowly): within 0.1 J of the end.
    stop = re.search(r"the disk stops turning at E0 = ([0-9.]+) J", result.message)
    assert stop and 32.1 < float(stop.group(1)) < 32.3, result.message
    assert "the extremals need dq3/dt != 0" in result.message


def test_a_fold_of_the_family_is_named(models):
    """A parameter set of the property test whose extremals fold back at ~10.11 J."""
    params = Params(
        M=11.86969202619339,
        m0=0.40754746690291627,
        k=0.1318797621426829,
        v_r=1.7049431815113694,
        R=0.10728869910938436,
        g=14.513883368761778,
        a=0.1428598498589667,
        q1_final_over_a=1.899926278098943,
        q2_final=0.44425134786606857,
        q3_final_over_pi=-0.4164391700266291,
    )
    result = solve(2.131575802884788, params, compiled=models["as_printed"])
    assert result.status == PHYSICALLY_INFEASIBLE
    fold = re.search(r"the family of extremals folds at E0 = ([0-9.]+) J", result.message)
    assert fold and float(fold.group(1)) == pytest.approx(10.1084, abs=1e-3), result.message


def test_a_degenerate_length_scale_is_named_with_the_solvers_diagnostic(models):
    result = solve(10.0, Params(a=1e-6), compiled=models["as_printed"])
    assert result.status == 3 and not result.success
    assert result.message.startswith("degenerate length scale: params.a = 1e-06 m, so the ")
    assert "(continuation stalled at E0 = " in result.message


@pytest.mark.slow
def test_a_numerical_failure_keeps_the_solvers_diagnostic(models):
    """Below ~1e-4 J the energy residual is at round-off: said, with the solver's words."""
    result = solve(1e-6, Params(), compiled=models["as_printed"])
    assert result.status == 3 and not result.success
    assert result.message.startswith("E0 = 1e-06 J is below the resolution of the energy")
    assert "(continuation stalled at E0 = " in result.message
