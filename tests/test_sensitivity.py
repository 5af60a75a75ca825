"""Parameter sensitivities by the implicit-function theorem (solving.sensitivity), against
central differences of re-solved cases, for both models and several energies."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from brachistochrone.api import solve
from brachistochrone.core.params import MODELS, Params
from brachistochrone.core.solver_setting import SolverSetting
from brachistochrone.solving.sensitivity import OUTPUTS, PARAMETERS, solution_sensitivities
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import compile_model

#: Relative step of the central differences, h = FD_STEP |theta|: their truncation error is
#: ~h^2 relative (1e-8) and the round-off of the re-solved roots (~1e-13 in t_f and p, after
#: Newton steps to round-off) over 2 h stays ~1e-8 for the smallest parameters (R, k): both far
#: below the tolerance.
FD_STEP = 1e-4

#: Newton steps from the solution at the perturbed parameters: quadratic convergence takes the
#: residual from ~1e-6 to round-off in 2-3 steps, so the roots' error (not merely the solver's
#: tolerance 1e-10, which over 2 h would be ~1e-6) enters the differences.
NEWTON_STEPS = 3

#: The theorem against central differences (issue 19): measured <= 2e-7 relative.
FD_REL_TOL = 1e-5

#: An entry counts as well conditioned for a relative comparison when it is at least this
#: fraction of the largest entry of its output's row; the others (an output that hardly moves
#: with a parameter, whose difference quotient is mostly round-off) are compared absolutely,
#: at FD_REL_TOL of that largest entry.
WELL_CONDITIONED = 1e-4

#: W = M + 2 m(t) is the only way M and m0 enter the model, so d/dm0 = 2 d/dM: both columns
#: come from different arithmetic (the tangent's M and m0 paths), equal to round-off.
MASS_RATIO_TOL = 1e-9

#: The scipy backend (complex-step tangent, its own steps) against the compiled one
#: (measured 7e-10 relative).
BACKEND_REL_TOL = 1e-8


def central_differences(result, params, compiled) -> np.ndarray:
    """``d(t_f, p1f, p2f, p3f)/d theta`` by central differences of re-solved cases (4 x 8)."""
    out = np.empty((len(OUTPUTS), len(PARAMETERS)))
    for j, name in enumerate(PARAMETERS):
        value = result.E0 if name == "E0" else getattr(params, name)
        h = FD_STEP * abs(value)
        ends = []
        for step in (h, -h):
            if name == "E0":
                perturbed, E0 = params, result.E0 + step
            else:
                perturbed, E0 = replace(params, **{name: value + step}), result.E0
            again = ShootingMap(perturbed, compiled).newton(result.z, E0, min_iter=NEWTON_STEPS)
            assert again.success, (name, again.message)
            ends.append(np.array([again.tf, *again.p_final]))
        out[:, j] = (ends[0] - ends[1]) / (2 * h)
    return out


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("E0", [10.0, 90.0, 201.0])
def test_sensitivities_agree_with_central_differences(model, E0):
    params, compiled = Params(model=model), compile_model(model)
    result = solve(E0, params, compiled=compiled)
    s = solution_sensitivities(result, params, compiled)
    assert s.success and s.status == 0, s.message
    assert s.matrix.shape == (4, 8) and s.params == PARAMETERS and s.outputs == OUTPUTS
    assert max(abs(r) for r in s.residuals) <= 1e-10  # the shot is the solution's
    fd = central_differences(result, params, compiled)
    scale = np.max(np.abs(fd), axis=1, keepdims=True)
    well = np.abs(fd) >= WELL_CONDITIONED * scale
    error = np.abs(s.matrix - fd)
    assert np.all(error[well] <= FD_REL_TOL * np.abs(fd[well])), error / np.abs(fd)
    assert np.all(error[~well] <= FD_REL_TOL * np.broadcast_to(scale, fd.shape)[~well])
    names = ("d_tf", "d_p1f", "d_p2f", "d_p3f")
    assert s.of("E0") == dict(zip(names, s.matrix[:, -1].tolist(), strict=True))


@pytest.mark.parametrize("model", MODELS)
def test_M_and_m0_enter_only_as_M_plus_2_m0(model):
    params, compiled = Params(model=model), compile_model(model)
    s = solution_sensitivities(solve(150.0, params, compiled=compiled), params, compiled)
    dM, dm0 = s.matrix[:, PARAMETERS.index("M")], s.matrix[:, PARAMETERS.index("m0")]
    np.testing.assert_allclose(dm0, 2 * dM, rtol=MASS_RATIO_TOL)


def test_scipy_backend_agrees_with_the_compiled_one():
    params, compiled = Params(), compile_model("as_printed")
    result = solve(90.0, params, compiled=compiled)
    fast = solution_sensitivities(result, params, compiled, SolverSetting(backend="native"))
    reference = solution_sensitivities(result, params, compiled, SolverSetting(backend="scipy"))
    assert fast.success and reference.success, reference.message
    np.testing.assert_allclose(reference.matrix, fast.matrix, rtol=BACKEND_REL_TOL)


def test_an_unconverged_case_is_refused_with_its_reason():
    params, compiled = Params(), compile_model("as_printed")
    result = solve(90.0, params, compiled=compiled)
    failed = replace(result, success=False, message="iteration limit reached")
    s = solution_sensitivities(failed, params, compiled)
    assert not s.success and s.status == 1 and "iteration limit reached" in s.message
    assert np.all(np.isnan(s.matrix))
