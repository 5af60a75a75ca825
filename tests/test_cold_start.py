"""The cold start over every allowed input: each energy from 1e-3 J to 1e6 J solves for both
models, its boundary conditions re-checked by the other backend; random parameter sets are
each solved or refused with a physical reason, never a bare numerical failure (issue 17)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from brachistochrone import Params, solve
from brachistochrone.core import tolerances as tol
from brachistochrone.core.feasibility import fastest_arrival, feasibility_problems
from brachistochrone.core.params import MODELS
from brachistochrone.solving.result import PHYSICALLY_INFEASIBLE
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import compile_model

#: The range of initial energies the issue asks for [J] (the schema allows (0, 1e6]).
LOWEST, HIGHEST = 1e-3, 1e6

#: An independent re-integration (LSODA, another method) of a converged extremal must hit the
#: initial conditions to this, relative to the sizes met along the motion: both integrators
#: are run at 1e-12, their difference is ~1e-10.
REINTEGRATION_TOL = 1e-8

#: The residuals of a native solution recomputed by the scipy backend (solve_ivp's DOP853 on
#: the Python right-hand side): the two take the same steps and agree to ~1e-13 in the end
#: state, so the recomputed residuals stay within a decade of RESIDUAL_TOL.
OTHER_BACKEND_TOL = 10 * tol.RESIDUAL_TOL

#: The beginnings of the messages of a physical refusal: before the shooting
#: (core.feasibility) or where the family of extremals ends (solving.diagnosis).
PHYSICAL_REASONS = ("E0 = ", "no motion at E0 = ")

#: Seed and size of the property test's random parameter sets (and of its fast sample).
SEED = 20261216
SETS, FAST_SETS = 24, 3


@pytest.fixture(scope="module")
def models():
    return {model: compile_model(model) for model in MODELS}


def recheck(result, params, compiled) -> None:
    """The boundary conditions of ``result`` by the scipy backend and by LSODA (another
    method), both independent of the native integrator that solved it."""
    scipy_map = ShootingMap(params, compiled, backend="scipy")
    residuals = scipy_map.residual(result.z, result.E0)
    assert np.max(np.abs(residuals)) <= OTHER_BACKEND_TOL, residuals
    par = params.physical
    final = scipy_map.final_state(result.z)
    sol = solve_ivp(
        lambda t, y: compiled.scalar.rhs(t, y.tolist(), par),
        (result.tf, 0.0),
        final,
        method="LSODA",
        rtol=1e-12,
        atol=1e-12,
    )
    y0 = sol.y[:, -1]
    assert np.max(np.abs(y0[:3])) <= REINTEGRATION_TOL * max(1.0, params.a)
    # LSODA's error is relative to the energies met along the way (at 1e-3 J the disk
    # arrives with ~15 J), not to a small E0.
    scale = max(result.E0, abs(compiled.scalar.energy(final, par)))
    energy = compiled.scalar.energy(y0.tolist(), par)
    assert abs(energy - result.E0) <= REINTEGRATION_TOL * scale


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("E0", [LOWEST, HIGHEST])
def test_the_ends_of_the_range_solve_from_a_cold_start(models, model, E0):
    params = Params(model=model)
    result = solve(E0, params, compiled=models[model])
    assert result.success, result.message
    assert result.residual_norm <= tol.RESIDUAL_TOL
    recheck(result, params, models[model])


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_every_decade_solves_from_a_cold_start(models, model):
    """Log-spaced energies over [1e-3, 1e6] J, each from a cold start; t_f falls with E0 and
    stays finite as E0 -> 0 (the extremal from rest)."""
    params = Params(model=model)
    tfs = []
    for E0 in np.logspace(math.log10(LOWEST), math.log10(HIGHEST), 19):
        result = solve(float(E0), params, compiled=models[model])
        assert result.success, (E0, result.message)
        recheck(result, params, models[model])
        assert result.tf >= fastest_arrival(params, float(E0))
        tfs.append(result.tf)
    assert np.all(np.diff(tfs) < 0)


def test_a_pure_turn_solves():
    """No displacement of the centre, only the turn of eq. (13): the guess takes E0 as spin."""
    params = Params(q1_final_over_a=0.0)
    result = solve(10.0, params)
    assert result.success, result.message
    assert result.tf >= fastest_arrival(params, 10.0)


def log_uniform(rng, lo: float, hi: float) -> float:
    return float(np.exp(rng.uniform(math.log(lo), math.log(hi))))


def random_cases(n: int, seed: int = SEED):
    """``n`` (params, E0) drawn from physically meaningful ranges: masses 0.1-100 kg, mass
    rates 0 (a fifth of them) or 0.01-5 kg/s, exhaust speeds 0.1-50 m/s, radii 5 cm-2 m,
    gravity 1-30 m/s^2 (the Moon to Jupiter), length scales 0.1-10 m, the final centre
    0.2-2 a ahead and up to 0.5 m below or above, turns of 0.1-1 pi either way, energies
    1e-3-1e6 J; the models alternate."""
    rng = np.random.default_rng(seed)
    for i in range(n):
        params = Params(
            model=MODELS[i % 2],
            M=log_uniform(rng, 1, 100),
            m0=log_uniform(rng, 0.1, 50),
            k=0.0 if rng.uniform() < 0.2 else log_uniform(rng, 0.01, 5),
            v_r=log_uniform(rng, 0.1, 50),
            R=log_uniform(rng, 0.05, 2),
            g=log_uniform(rng, 1, 30),
            a=log_uniform(rng, 0.1, 10),
            q1_final_over_a=rng.uniform(0.2, 2),
            q2_final=0.0 if rng.uniform() < 0.3 else rng.uniform(-0.5, 0.5),
            q3_final_over_pi=float(rng.choice([-1, 1]) * rng.uniform(0.1, 1)),
        )
        yield params, log_uniform(rng, LOWEST, HIGHEST)


def check_solved_or_refused(params, E0, compiled) -> str:
    result = solve(E0, params, compiled=compiled)
    if result.success:
        recheck(result, params, compiled)
        # A solved motion obeys every necessary condition (the bounds are lower bounds).
        assert not feasibility_problems(params, [("E0", E0)])
        assert fastest_arrival(params, E0) <= result.tf <= params.mass_depletion_time
        return "solved"
    assert result.status == PHYSICALLY_INFEASIBLE, (params, E0, result.message)
    assert result.message.startswith(PHYSICAL_REASONS), result.message
    return "refused"


def test_random_parameter_sets_fast_sample(models):
    for params, E0 in random_cases(FAST_SETS):
        check_solved_or_refused(params, E0, models[params.model])


@pytest.mark.slow
def test_random_parameter_sets_are_solved_or_refused_physically(models):
    outcomes = [
        check_solved_or_refused(params, E0, models[params.model])
        for params, E0 in random_cases(SETS)
    ]
    # Both outcomes occur, so the property is exercised both ways (with this seed).
    assert set(outcomes) == {"solved", "refused"}
