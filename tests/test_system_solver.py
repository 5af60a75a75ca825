"""What the solver asks a described system (core/system.py) and how it uses the answers: the
parameter vector, the metric and potential of the start against the derivation's, when a mass
runs out, the guesses, the necessary conditions, the cache key, and a system that is the
paper's disk in other words solved by the generic route."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from sandbox import ROOT

from brachistochrone import Params, solve
from brachistochrone.audit.transversality import check_initial
from brachistochrone.core.description import loads
from brachistochrone.core.expressions import parse
from brachistochrone.core.feasibility import climbing_energy, feasibility_problems, lowest_energy
from brachistochrone.core.params import PARAM_NAMES
from brachistochrone.core.system import (
    depletion_time,
    is_paper_disk,
    model_name,
    safe_name,
    system,
)
from brachistochrone.postprocess.kelley import check as kelley_check
from brachistochrone.postprocess.kelley import kelley_matrix
from brachistochrone.solving.continuation import physical_guess
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import (
    cache_entry,
    compile_model,
    compile_system,
    system_cache_entry,
)
from brachistochrone.symbolic.system import mechanics

SYSTEMS = ROOT / "config/systems"
PAPER = SYSTEMS / "paper.yaml"

#: The paper's disk with its inertia written R**2*M: the same equations, not recognised as
#: the paper's formulas, so every quantity is evaluated from the description (the generic
#: route), and its par is (M, m0, k, v_r, R, g), which today's generated code unpacks.
REWRITTEN = PAPER.read_text().replace("inertia: M*R**2}", "inertia: R**2*M}")

#: The generic route scales the position residuals by the chord 0.7 m instead of a = 1 m and
#: finds m0/k by bisection: the root moves by round-off only (t_f to ~1e-15 relative).
GENERIC_AGREEMENT_RTOL = 1e-11

#: Both backends meet the boundary conditions (12)-(13) to 1e-10 each; re-checked with the
#: other backend's integration the residuals of a solution stay far below 1e-8.
OTHER_BACKEND_TOL = 1e-8


def law(text: str) -> tuple:
    """The checked tree of a mass law in ``m0, tau, k`` and ``t``."""
    return parse(text, key="mass", parameters=("m0", "tau", "k"), variables=("t",)).tree


def described(text: str):
    return loads(text, source="paper.yaml")


def at_start(desc, expr):
    """A symbolic quantity of :func:`mechanics` at q = 0, t = 0 and the file's values."""
    mech = mechanics(desc)
    subs = dict.fromkeys((*mech.q, mech.t), 0)
    subs.update({mech.par[n]: v for n, v in desc.values().items()})
    return float(sp.sympify(expr).subs(subs))


def test_the_parameter_vector_is_the_equation_parameters_in_declaration_order():
    assert system(PAPER).physical == (20.0, 10.0, 0.4, 10.0, 0.5, 9.80665)
    offset = system(SYSTEMS / "offset-centre.yaml")
    assert offset.physical == (20.0, 10.0, 0.4, 5.0, 10.0, 0.5, 9.80665)  # M m0 k m_B v_r R g
    assert system(SYSTEMS / "uniform-exponential.yaml").physical[2] == 25.0  # tau, not a


def test_paper_yaml_is_the_paper_problem_number_for_number():
    assert system(PAPER).paper == Params(model="consistent")
    assert system(PAPER, variant="as_printed").paper == Params()
    assert system(PAPER, {"k": 0.2}).paper == Params(model="consistent", k=0.2)
    assert not is_paper_disk(system(SYSTEMS / "offset-centre.yaml").description)


@pytest.mark.parametrize("name", ["offset-centre", "uniform-exponential"])
def test_the_start_is_the_derivations(name):
    """a_ij(q0, t0) and Pi(q0, t0), evaluated without sympy, are the derived ones."""
    s = system(SYSTEMS / f"{name}.yaml")
    mech = mechanics(s.description)
    metric = [[at_start(s.description, mech.metric[i][j]) for j in range(3)] for i in range(3)]
    np.testing.assert_allclose(s.initial_metric, metric, rtol=1e-15, atol=1e-15)
    assert s.initial_potential == pytest.approx(at_start(s.description, mech.potential), 1e-15)
    assert s.initial_mass == pytest.approx(at_start(s.description, mech.total_mass), 1e-15)


def test_offset_centre_starts_with_potential_energy_and_a_full_metric():
    s = system(SYSTEMS / "offset-centre.yaml")
    assert s.initial_potential == pytest.approx(9.80665 * 5.0 * 0.5, rel=1e-15)  # g m_B R
    assert s.initial_metric[0][2] != 0 and s.initial_metric[1][2] != 0


def test_when_a_mass_runs_out():
    offset = system(SYSTEMS / "offset-centre.yaml")
    assert offset.mass_depletion_time == pytest.approx(25.0, rel=1e-15)  # m0/k of A
    assert offset.depleted_point == "A"
    assert math.isinf(system(SYSTEMS / "uniform-exponential.yaml").mass_depletion_time)
    half = law("m0*exp(-t/tau) - m0/2")
    assert depletion_time(half, {"m0": 10.0, "tau": 25.0}) == pytest.approx(25 * math.log(2))
    assert depletion_time(law("m0 - k*t"), {"m0": 0.0, "k": 1.0}) == 0.0  # spent at once
    assert depletion_time(law("m0*exp(-t/tau)"), {"m0": 10.0, "tau": 1.0}) == math.inf


def test_the_guess_takes_the_kinetic_energy_of_the_start():
    """offset-centre: T0 = E0 - Pi(q0) along the chord, with the total mass a_11."""
    s = system(SYSTEMS / "offset-centre.yaml")
    E0 = 90.0
    guess = physical_guess(s, E0)
    m = s.initial_metric[0][0]
    assert guess[3] == pytest.approx(0.7 / math.sqrt(2 * (E0 - s.initial_potential) / m))
    np.testing.assert_allclose(guess[:3], np.array(s.q_final) / guess[3])


def test_the_guess_of_the_paper_is_todays():
    for variant, model in ((None, "consistent"), ("as_printed", "as_printed")):
        s = system(PAPER, {"q2_final": 0.3}, variant)
        assert np.array_equal(
            physical_guess(s, 10.0), physical_guess(Params(model=model, q2_final=0.3), 10.0)
        )


def test_necessary_conditions():
    paper = system(PAPER, {"m0": 0.1, "k": 5.0})
    expected = feasibility_problems(Params(model="consistent", m0=0.1, k=5.0), [("E0", 10.0)])
    assert feasibility_problems(paper, [("E0", 10.0)]) == expected and expected
    assert lowest_energy(paper) == lowest_energy(Params(model="consistent", m0=0.1, k=5.0))
    offset = system(SYSTEMS / "offset-centre.yaml")
    [line] = feasibility_problems(offset, [("E0", 24.0)])
    assert "E0 ≤ Π(q0) = 24.5166 J" in line
    assert feasibility_problems(offset, [("E0", 25.0)]) == []
    assert climbing_energy(offset) == offset.initial_potential and lowest_energy(offset) == 0.0


def test_values_never_enter_the_cache_key():
    desc = system(PAPER).description
    assert system_cache_entry(system(PAPER, {"k": 0.2}).description) == system_cache_entry(desc)
    other = described(PAPER.read_text() + "# other bytes\n")
    assert system_cache_entry(other) != system_cache_entry(desc)
    assert system_cache_entry(desc, "as_printed") == cache_entry("as_printed")


@pytest.fixture(scope="module")
def rewritten():
    s = system(described(REWRITTEN))
    assert s.paper is None
    return s, compile_system(s)


def test_the_generic_route_solves_the_paper_disk_as_the_consistent_model(rewritten):
    s, compiled = rewritten
    assert s.a == pytest.approx(0.7) and s.mass_depletion_time == pytest.approx(25.0, rel=1e-15)
    consistent = compile_model("consistent")
    ours = solve(90.0, s, compiled=compiled, n_points=201)
    theirs = solve(90.0, Params(model="consistent"), compiled=consistent, n_points=201)
    assert ours.success and theirs.success
    assert abs(ours.tf - theirs.tf) <= GENERIC_AGREEMENT_RTOL * theirs.tf
    # transversality with the system's own metric (eqs. 33-34) is the paper's eq. (4) one
    mine = check_initial(ours.y[:, 0], compiled, s)
    paper = check_initial(ours.y[:, 0], consistent, Params(model="consistent"))
    for key in ("grad1", "grad2", "grad3", "claim34_ratio_1", "claim34_ratio_3"):
        assert mine[key] == pytest.approx(paper[key], rel=1e-9), key
    assert mine["verdict"] == paper["verdict"]
    # Kelley's condition (39) from the derivation, on the generic system's extremal
    K = kelley_matrix(compiled, ours.y, s.physical)
    K_ref = kelley_matrix(consistent, ours.y, s.physical)
    np.testing.assert_allclose(K, K_ref, rtol=1e-8, atol=1e-8 * np.max(np.abs(K_ref)))
    assert (
        kelley_check(ours.t, K).positive_definite == kelley_check(ours.t, K_ref).positive_definite
    )


def test_a_paper_yaml_solution_meets_its_boundary_conditions_with_the_other_backend():
    s = system(PAPER)
    compiled = compile_system(s)
    native = solve(90.0, s, compiled=compiled, n_points=3, backend="native")
    assert native.success
    residual = ShootingMap(s, compiled, backend="scipy").residual(native.z, 90.0)
    assert np.max(np.abs(residual)) <= OTHER_BACKEND_TOL
    assert PARAM_NAMES == tuple(s.description.equation_parameters())


def test_a_systems_name_is_safe_in_generated_code_and_paths():
    text = PAPER.read_text().replace("name: paper", 'name: ../a "b"')
    desc = described(text.replace("derived: consistent\n", ""))  # its derived ones unnamed
    assert safe_name(desc) == "_._a__b_" and model_name(desc, "derived") == "_._a__b_-derived"
    assert model_name(desc, "as_printed") == "as_printed"
    assert model_name(described(text), "consistent") == "consistent"  # as the file names them


def test_sensitivities_of_paper_yaml_are_the_consistent_models():
    from brachistochrone.solving.sensitivity import solution_sensitivities

    s = system(PAPER)
    compiled, consistent = compile_system(s), compile_model("consistent")
    solved = solve(90.0, s, compiled=compiled, n_points=3)
    ours = solution_sensitivities(solved, s, compiled)
    params = Params(model="consistent")
    theirs = solution_sensitivities(
        solve(90.0, params, compiled=consistent, n_points=3), params, consistent
    )
    assert ours.success and theirs.success
    np.testing.assert_allclose(ours.matrix, theirs.matrix, rtol=1e-7, atol=1e-9)
    assert ours.params == theirs.params  # the paper's names (M, m0, k, v_r, R, g, a, E0)


def test_a_mass_that_runs_out_during_the_motion_is_named(rewritten):
    """The generic route's refusal where the extremal needs a point after its mass is spent
    (m0/k = 0.5 s before the extremal of 10 J arrives, as test_cli's paper case)."""
    s, compiled = rewritten
    spent = system(s.description, {"m0": 0.2})
    assert spent.paper is None and spent.mass_depletion_time == pytest.approx(0.5, rel=1e-15)
    result = solve(10.0, spent, compiled=compiled, n_points=3)
    assert not result.success and result.status == 4
    assert result.message.startswith("no motion at E0 = 10 J: ")
    assert "point A's mass runs out at t = 0.5 s" in result.message
