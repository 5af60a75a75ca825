"""Sensitivities of a described system's solved cases over its own parameters by name
(solving.sensitivity, issue 26): the implicit-function theorem against central differences of
re-solved cases, for an equation parameter, a parameter of the final position and E0; the
compiled and the scipy backends; the exact derivative of a formula; the names and units the
workflow's rows and caption take."""

from __future__ import annotations

import math

import numpy as np
import pytest
from sandbox import ROOT

from brachistochrone import solve
from brachistochrone.core.description import load, loads, with_values
from brachistochrone.core.expressions import gradient, parse
from brachistochrone.core.solver_setting import SolverSetting
from brachistochrone.core.system import System, sensitivity_parameters
from brachistochrone.settings.system import RunSystem
from brachistochrone.solving.sensitivity import OUTPUTS, PARAMETERS, solution_sensitivities
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import compile_system

OFFSET = ROOT / "config/systems/offset-centre.yaml"
PAPER = ROOT / "config/systems/paper.yaml"

#: The energy of the cases [J]: below the offset-centre's critical energy (51.0 J), where the
#: disk presses on its support along the whole motion.
E0 = 40.0

#: Relative step of the central differences, h = FD_STEP |theta|: their truncation error is
#: ~h^2 relative (1e-8), and the round-off of the re-solved roots (~1e-13 in t_f and p, after
#: Newton steps to round-off) over 2 h is ~5e-10: both far below FD_REL_TOL. A step 100 times
#: smaller would leave the round-off at 5e-8, one 100 times larger the truncation at 1e-4.
FD_STEP = 1e-4

#: Newton steps from the solution at the perturbed parameters: quadratic convergence takes the
#: residual from ~1e-5 to round-off in 2-3 steps, so the roots' error (not merely the solver's
#: tolerance 1e-10, which over 2 h would be ~5e-7) enters the differences.
NEWTON_STEPS = 3

#: The theorem against central differences, entry by entry: measured <= 4.2e-8 relative on
#: the offset-centre at 40 J (k; m_B 3.3e-9, a 7.1e-9, E0 7.4e-9) and <= 2.4e-7 on the system
#: with a moved final position (d p1(t_f)/da, 1/100 of its column's largest entry).
FD_REL_TOL = 1e-6

#: An entry is compared relatively when it is at least this fraction of the largest entry of
#: its column; a smaller one (an output that hardly moves with the parameter, whose difference
#: quotient is mostly round-off) absolutely, at FD_REL_TOL of that largest entry.
WELL_CONDITIONED = 1e-3

#: The scipy backend (complex-step tangent, its own steps) against the compiled one
#: (measured 3.4e-10 relative on the moved system, 3.3e-11 on the offset-centre).
BACKEND_REL_TOL = 1e-8

#: The offset-centre with a final position that moves with an equation parameter (R) and a
#: final angle of its own (th): lambda3(t_f) of its metric depends on the final angle, and R
#: enters both the flow and the final position; `unused` is in no formula.
MOVED = (
    OFFSET.read_text()
    .replace("final: [0.7*a, 0, pi/2]", "final: [1.4*R*a, 0.1*a, th]")
    .replace(
        "  a: {value: 1.0",
        "  th: {value: 1.5, unit: rad, description: final angle}\n"
        "  unused: {value: 3.0, unit: s, description: in no formula}\n"
        "  a: {value: 1.0",
    )
)


def solved(desc):
    problem = System(desc)
    compiled = compile_system(problem)
    result = solve(E0, problem, compiled=compiled, n_points=3)
    assert result.success, result.message
    return problem, compiled, result


@pytest.fixture(scope="module")
def offset():
    return solved(load(OFFSET))


@pytest.fixture(scope="module")
def moved():
    return solved(loads(MOVED, "moved.yaml"))


def central_differences(problem, compiled, result, names) -> np.ndarray:
    """``d(t_f, p1f, p2f, p3f)/d theta`` by central differences of re-solved cases."""
    values = problem.description.values()
    out = np.empty((len(OUTPUTS), len(names)))
    for j, name in enumerate(names):
        value = result.E0 if name == "E0" else values[name]
        h = FD_STEP * abs(value)
        ends = []
        for step in (h, -h):
            if name == "E0":
                perturbed, energy = problem, result.E0 + step
            else:
                perturbed = System(with_values(problem.description, {name: value + step}))
                energy = result.E0
            again = ShootingMap(perturbed, compiled).newton(result.z, energy, min_iter=NEWTON_STEPS)
            assert again.success, (name, again.message)
            ends.append(np.array([again.tf, *again.p_final]))
        out[:, j] = (ends[0] - ends[1]) / (2 * h)
    return out


def assert_agree(found, fd):
    scale = np.max(np.abs(fd), axis=0, keepdims=True)
    well = np.abs(fd) >= WELL_CONDITIONED * scale
    error = np.abs(found - fd)
    assert np.all(error[well] <= FD_REL_TOL * np.abs(fd[well])), error / np.abs(fd)
    assert np.all(error[~well] <= FD_REL_TOL * np.broadcast_to(scale, fd.shape)[~well])


def test_the_rows_name_the_systems_own_parameters(offset):
    problem, compiled, result = offset
    s = solution_sensitivities(result, problem, compiled)
    assert s.success and s.status == 0, s.message
    assert s.params == ("M", "m0", "k", "m_B", "v_r", "R", "g", "a", "E0")
    assert s.matrix.shape == (4, 9) and np.all(np.isfinite(s.matrix))
    assert max(abs(r) for r in s.residuals) <= 1e-10  # the shot is the solution's
    names = ("d_tf", "d_p1f", "d_p2f", "d_p3f")
    assert s.of("m_B") == dict(zip(names, s.matrix[:, 3].tolist(), strict=True))


@pytest.mark.parametrize("name", ["m_B", "k", "a", "E0"])
def test_a_derivative_agrees_with_central_differences(offset, name):
    """An equation parameter (m_B, k: the flow's par), one of the final position only (a:
    q1(t_f) = 0.7 a, and the residual's scale, the chord, with it) and the energy."""
    problem, compiled, result = offset
    s = solution_sensitivities(result, problem, compiled)
    found = s.matrix[:, [s.params.index(name)]]
    assert_agree(found, central_differences(problem, compiled, result, [name]))


def test_a_final_position_moved_by_an_equation_parameter_and_an_angle(moved):
    """R moves the flow and the final position (both contributions add), th the final angle
    (through lambda3's dependence on it too); a parameter in no formula has no row."""
    problem, compiled, result = moved
    assert compiled.lambda3_takes_final_position
    s = solution_sensitivities(result, problem, compiled)
    assert s.success, s.message
    assert s.params == ("M", "m0", "k", "m_B", "v_r", "R", "g", "th", "a", "E0")
    assert_agree(s.matrix, central_differences(problem, compiled, result, s.params))


def test_the_scipy_backend_agrees_with_the_compiled_one(moved):
    problem, compiled, result = moved
    fast = solution_sensitivities(result, problem, compiled, SolverSetting(backend="native"))
    reference = solution_sensitivities(result, problem, compiled, SolverSetting(backend="scipy"))
    assert fast.success and reference.success, reference.message
    assert reference.params == fast.params
    np.testing.assert_allclose(reference.matrix, fast.matrix, rtol=BACKEND_REL_TOL)


def test_an_unconverged_case_of_a_system_is_refused_with_its_names(offset):
    from dataclasses import replace

    problem, compiled, result = offset
    failed = replace(result, success=False, message="iteration limit reached")
    s = solution_sensitivities(failed, problem, compiled)
    assert not s.success and s.status == 1 and "iteration limit reached" in s.message
    assert s.params[-1] == "E0" and s.matrix.shape == (4, 9) and np.all(np.isnan(s.matrix))


def test_the_gradient_of_a_formula_is_exact():
    tree = parse("a**2*sin(b)/sqrt(a) + exp(-b/a) - 3*b", key="k", parameters=("a", "b")).tree
    a, b = 1.3, 0.4
    expected = (
        1.5 * math.sqrt(a) * math.sin(b) + b / a**2 * math.exp(-b / a),
        a**1.5 * math.cos(b) - math.exp(-b / a) / a - 3,
    )
    found = gradient(tree, {"a": a, "b": b}, ("a", "b", "c"))
    assert found[:2] == pytest.approx(expected, rel=1e-14, abs=1e-15) and found[2] == 0.0


def test_the_final_position_and_its_scale_move_with_their_parameters():
    problem = System(loads(MOVED, "moved.yaml"))
    dq = problem.final_gradient(("R", "a", "th", "M"))
    np.testing.assert_array_equal(dq, [[1.4, 0.7, 0, 0], [0, 0.1, 0, 0], [0, 0, 1, 0]])
    q1, q2 = 0.7, 0.1  # at R = 0.5, a = 1
    chord = math.hypot(q1, q2)
    assert problem.a == pytest.approx(chord, rel=1e-15)
    da = problem.scale_gradient(("R", "a"))
    np.testing.assert_allclose(da, [q1 * 1.4 / chord, (q1 * 0.7 + q2 * 0.1) / chord], rtol=1e-15)


def test_the_paper_and_a_system_name_their_parameters_with_units():
    assert sensitivity_parameters(System(load(PAPER), "as_printed")) == PARAMETERS[:-1]
    paper = RunSystem("config/systems/paper.yaml", load(PAPER))
    assert paper.sensitivity_units() == [
        ["M", "kg"], ["m0", "kg"], ["k", "kg/s"], ["v_r", "m/s"], ["R", "m"], ["g", "m/s^2"],
        ["a", "m"], ["E0", "J"],
    ]  # fmt: skip
    offset = RunSystem(str(OFFSET), load(OFFSET), paper=False, models=("derived",))
    units = dict(offset.sensitivity_units())
    assert list(units) == ["M", "m0", "k", "m_B", "v_r", "R", "g", "a", "E0"]
    assert units["m_B"] == "kg" and units["k"] == "kg/s"
