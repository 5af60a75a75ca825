"""The critical energy by Newton's method on min_t F_N |v_b| (issue 18): the definition
min_t F_N = 0 holds at the root to its tolerance, within a handful of solves, and an
independent bracketing of min_t F_N itself (scipy's brentq, as the search used to be) finds
the same energy."""

from __future__ import annotations

import pytest
from scipy.optimize import brentq

from brachistochrone import Params
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import MODELS
from brachistochrone.postprocess.extrema import min_normal_numerator, min_normal_reaction
from brachistochrone.solving.continuation import cold_start, continue_to
from brachistochrone.solving.critical.energy import CRITICAL_ENERGY_XTOL, locate_critical_energy
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import compile_model

#: The issue's bound on the solves of one search.
MAX_SOLVES = 8

#: A step in E0 [J] far above the noise of min F_N at a solve converged to round-off
#: (~1e-10 N, i.e. ~1e-12 J at the root's slope of ~100 N/J) and small enough to stay on the
#: smooth branch of min F_N (it jumps ~0.05 J above the root).
PROBE_STEP = 1e-6

#: Central differences of min_t N over +-PROBE_STEP against the envelope derivative: h is
#: nearly linear (curvature ~0.01 N m/s per J^2), so the difference is round-off,
#: ~1e-10 / 1e-6 relative to a slope of ~10.
SLOPE_REL_TOL = 1e-4


@pytest.fixture(scope="module")
def located():
    out = {}
    for model in MODELS:
        params, compiled = Params(model=model), compile_model(model)
        search = DEFAULTS["critical"]
        found = locate_critical_energy(params, compiled, search["search_start"], search["growth"])
        out[model] = (params, compiled, found)
    return out


def solved_at(shooter, start, E0):
    result = shooter.newton(continue_to(shooter, start, E0).z, E0, min_iter=1)
    assert result.success, result.message
    return shooter.trajectory(result, 2)


@pytest.mark.parametrize("model", MODELS)
def test_few_solves_and_min_F_N_vanishes(located, model):
    params, compiled, found = located[model]
    assert found.evaluations <= MAX_SOLVES
    assert found.solution.success and found.solution.E0 == found.E0c
    # At the root min F_N is zero to what an energy error of XTOL allows (slope ~120 N/J).
    assert abs(found.F_N_min) <= 200 * CRITICAL_ENERGY_XTOL
    low, high = found.bracket
    assert low < found.E0c < high and high - low <= 2 * CRITICAL_ENERGY_XTOL + 1e-12


@pytest.mark.parametrize("model", MODELS)
def test_min_F_N_changes_sign_at_the_root(located, model):
    """Solved just below and above: min F_N > 0 below, < 0 above (the definition)."""
    params, compiled, found = located[model]
    shooter = ShootingMap(params, compiled)
    for sign in (-1, 1):
        result = solved_at(shooter, found.solution, found.E0c + sign * PROBE_STEP)
        _t, f_min = min_normal_reaction(result, compiled, params)
        assert f_min * sign < 0, (sign, f_min)


@pytest.mark.parametrize("model", MODELS)
def test_envelope_derivative_is_the_difference_quotient(located, model):
    """dh/dE0 from the shooting tangent and the envelope theorem, against solves at
    E0 +- PROBE_STEP (h = min_t F_N |v_b|)."""
    from brachistochrone.solving.critical import energy as critical

    params, compiled, found = located[model]
    shooter = ShootingMap(params, compiled)
    E0 = 150.0 if model == "as_printed" else 100.0
    start = cold_start(shooter, E0)
    point = critical._evaluate(shooter, start, compiled, params)
    h = [
        min_normal_numerator(solved_at(shooter, start, E0 + d), compiled, params)[1]
        for d in (-PROBE_STEP, PROBE_STEP)
    ]
    quotient = (h[1] - h[0]) / (2 * PROBE_STEP)
    assert point.slope == pytest.approx(quotient, rel=SLOPE_REL_TOL)


def test_a_start_above_the_root_is_refused(located):
    params, compiled, _found = located["consistent"]
    with pytest.raises(Exception, match="min F_N <= 0 already at the search start E0 = 150 J"):
        locate_critical_energy(params, compiled, 150.0, 1.05)


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_brent_on_min_F_N_finds_the_same_energy(located, model):
    """The definition solved independently: min_t F_N (the fine-grid search of every case)
    bracketed between 190 J (130 J) and the root + 0.01 J, then scipy's brentq to 1e-9 J on
    solves converged to round-off; the roots agree to the tolerance."""
    params, compiled, found = located[model]
    shooter = ShootingMap(params, compiled)
    start = cold_start(shooter, found.E0c)

    def g(E0):
        return min_normal_reaction(solved_at(shooter, start, E0), compiled, params)[1]

    low = 190.0 if model == "as_printed" else 130.0
    root = brentq(g, low, found.E0c + 0.01, xtol=CRITICAL_ENERGY_XTOL / 2, rtol=1e-15)
    assert root == pytest.approx(found.E0c, abs=CRITICAL_ENERGY_XTOL)
