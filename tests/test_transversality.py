"""Transversality at t0 (eqs. 28-34): what the singular surface implies in each model."""

from __future__ import annotations

import numpy as np
import pytest

from brachistochrone import Params, solve
from brachistochrone.audit.transversality import PARALLEL_TOL, check_initial
from brachistochrone.solving.impulsive import impulsive_infimum
from brachistochrone.symbolic.compile import compile_model
from brachistochrone.symbolic.export import invariant_weight, invariant_weight_value

#: Ratios of costate components at t0 that the singular surface fixes exactly (R^2 or 1):
#: the costates come from an integration at rtol = 1e-12, so ~1e-10 relative; 1e-8 allowed.
TRANSVERSALITY_TOL = 1e-8


@pytest.mark.parametrize("E0", [20.0, 120.0])
def test_claim_34_holds_in_consistent_model(E0):
    params = Params(model="consistent")
    compiled = compile_model("consistent")
    res = solve(E0, params, compiled=compiled)
    assert res.success, res.message
    check = check_initial(res.y[:, 0], compiled, params)
    assert check["verdict"] == "holds"
    assert check["residual"] <= PARALLEL_TOL
    for i in (1, 2, 3):
        assert check[f"claim34_ratio_{i}"] == pytest.approx(1.0, abs=TRANSVERSALITY_TOL)


@pytest.mark.parametrize("E0", [20.0, 120.0])
def test_claim_34_fails_by_R_squared_as_printed(compiled, params, E0):
    res = solve(E0, params, compiled=compiled)
    check = check_initial(res.y[:, 0], compiled, params)
    assert check["verdict"] == "fails"
    assert check["angle_deg"] > 1.0
    # On the printed model's singular surface v1 = v3 p1 / p3: R^2 times what (34) claims.
    assert check["claim34_ratio_1"] == pytest.approx(params.R**2, rel=TRANSVERSALITY_TOL)
    assert check["claim34_ratio_2"] == pytest.approx(params.R**2, rel=TRANSVERSALITY_TOL)
    assert check["claim34_ratio_3"] == pytest.approx(1.0, rel=TRANSVERSALITY_TOL)
    # The energy gradient is a_ij p^i with the metric of eq. (4).
    W0 = params.M + 2 * params.m0
    p = res.y[4:7, 0]
    grad = [check["grad1"], check["grad2"], check["grad3"]]
    assert grad == pytest.approx(W0 * p * np.array([1, 1, params.R**2]), rel=1e-12)


def test_residual_is_sine_of_angle(compiled, params):
    res = solve(60.0, params, compiled=compiled)
    check = check_initial(res.y[:, 0], compiled, params)
    assert check["residual"] == pytest.approx(np.sin(np.radians(check["angle_deg"])), rel=1e-9)


def test_invariant_weights():
    R = invariant_weight("consistent").free_symbols.pop()
    assert str(R) == "R"
    assert invariant_weight("as_printed") == 1


def test_impulsive_infimum(compiled, params):
    """As printed: the infimum starts from pure spin (|p| largest on the energy ellipsoid)."""
    res = solve(60.0, params, compiled=compiled)
    weight = invariant_weight_value(params.model, params.physical)
    limit = impulsive_infimum(60.0, params, compiled, res.z, weight)
    assert limit < res.tf
    consistent = Params(model="consistent")
    res_c = solve(60.0, consistent)
    weight_c = invariant_weight_value("consistent", consistent.physical)
    assert (
        impulsive_infimum(60.0, consistent, compile_model("consistent"), res_c.z, weight_c)
        == res_c.tf
    )
