"""The critical point as one root of the augmented system (issue 20): its Jacobian against
central differences, its root against the independent h-Newton of the critical energy, the
case of the minimum (interior, at an end) found from any case, and the global check that
switches to a lower minimum."""

from __future__ import annotations

import numpy as np
import pytest

from brachistochrone import Params
from brachistochrone.solving.critical import point as cp
from brachistochrone.solving.critical.energy import find_critical_energy
from brachistochrone.solving.shooting import ShootingMap

#: Central differences of F with steps 1e-6 relative: ~1e-8 relative to the largest entry of
#: J (h^2 truncation and the shots' 1e-12 noise over h); the analytic J agrees to 1e-9.
JACOBIAN_REL_TOL = 1e-7

#: The augmented root against find_critical_energy's (N at t* from the dense output, off by up
#: to ~1.5e-8 N m/s, ~2.5e-9 J at these slopes; see tests/test_maps.py).
INDEPENDENT_AGREEMENT = 1e-8

#: Roots of the same equations from different predictors: Newton to round-off (measured
#: <= 3e-13 J).
SAME_ROOT = 1e-10


def start_of(params, compiled):
    found = find_critical_energy(params, compiled, 100.0, 2.0)
    system = cp.AugmentedSystem(ShootingMap(params, compiled))
    return found, system, np.array([*found.solution.z, found.E0c, found.t_star])


@pytest.mark.parametrize("case", cp.CASES)
def test_jacobian_is_the_difference_quotient(compiled, params, case):
    """Away from the root (t* = 0.1 s, E0 off by 1 J), in every case."""
    _found, system, X = start_of(params, compiled)
    X = X + np.array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    X[5] = {cp.INTERIOR: 0.1, cp.START: 0.0, cp.END: X[3]}[case]
    F, J = system.evaluate(X, case)
    quotient = np.empty((6, 6))
    for j in range(6):
        h = 1e-6 * max(abs(X[j]), 1e-2)
        up, down = X.copy(), X.copy()
        up[j] += h
        down[j] -= h
        if case == cp.END and j == 3:  # t* moves with t_f
            up[5], down[5] = up[3], down[3]
        quotient[:, j] = (system.evaluate(up, case)[0] - system.evaluate(down, case)[0]) / (2 * h)
    if case == cp.END:  # t* is tied to t_f: the column of t_f carries it
        J = J.copy()
        J[:, 3] += J[:, 5]
        J[:, 5] = quotient[:, 5] = 0.0
    assert np.max(np.abs(J - quotient)) <= JACOBIAN_REL_TOL * np.max(np.abs(J))


@pytest.mark.parametrize("model", ["as_printed", "consistent"])
def test_root_agrees_with_the_h_newton(model):
    from brachistochrone.symbolic.compile import compile_model

    params, compiled = Params(model=model), compile_model(model)
    found, system, X = start_of(params, compiled)
    point = cp.critical_point(system, X * (1 + 0.02 * np.array([1, -1, 1, -1, 1, -1])), cp.INTERIOR)
    assert point.success and point.case == cp.INTERIOR, point.message
    assert abs(point.E0c - found.E0c) <= INDEPENDENT_AGREEMENT
    assert max(abs(r) for r in point.residuals[:4]) <= 1e-10
    assert point.slope < 0  # the upper critical energy: the disk detaches above it
    again = cp.critical_point(system, X, cp.INTERIOR)
    assert abs(again.E0c - point.E0c) <= SAME_ROOT


@pytest.mark.parametrize("case", cp.CASES)
def test_a_minimum_at_the_arrival_is_found_from_any_case(compiled, case):
    """q2_final = -1 m (the printed model): F_N is least at the arrival, t* = t_f."""
    params = Params(q2_final=-1.0)
    found, system, X = start_of(params, compiled)
    assert found.t_star == found.solution.tf
    point = cp.critical_point(system, X, case)
    assert point.success and point.case == cp.END, point.message
    assert point.t_star == point.X[3]
    assert abs(point.E0c - found.E0c) <= INDEPENDENT_AGREEMENT


@pytest.mark.parametrize("case", [cp.START, cp.END])
def test_the_check_switches_to_the_lower_minimum(compiled, case):
    """q3_final_over_pi = 2 (the printed model): N has two interior minima at E0c (t ~ 0.41
    t_f, zero, and ~0.83 t_f, ~28 N m/s); solved from an end, the global check finds the lower
    one and the root moves there."""
    params = Params(q3_final_over_pi=2.0)
    found, system, X = start_of(params, compiled)
    point = cp.critical_point(system, X, case)
    assert point.success and point.case == cp.INTERIOR, point.message
    assert abs(point.t_star / point.X[3] - 0.407) < 1e-3
    assert abs(point.E0c - found.E0c) <= INDEPENDENT_AGREEMENT
    assert system.lower_minimum(point) is None
