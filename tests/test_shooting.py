"""The shooting solver: cold start, residuals checked independently, tolerance halving, failures."""

from __future__ import annotations

import dataclasses
import doctest
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from brachistochrone import Params, SolveError, api, solve
from brachistochrone.core import tolerances as tol
from brachistochrone.core.solver_setting import SolverSetting
from brachistochrone.solving.continuation import anchor, continue_to
from brachistochrone.solving.extremal import TF_HALVING_TOL, tolerance_halving
from brachistochrone.solving.shooting import IntegrationFailure, ShootingMap

#: An independent re-integration (LSODA, another method) of a converged extremal must hit the
#: initial conditions to this: both integrators are run at 1e-12, their difference is ~1e-10.
REINTEGRATION_TOL = 1e-8


@pytest.fixture(scope="module")
def solved():
    """Cold-start solutions at energies that span the paper's range (none is a Table 1 row)."""
    return {E0: solve(E0) for E0 in (1.0, 45.0, 203.3)}


@pytest.mark.parametrize("E0", [1.0, 45.0, 203.3])
def test_cold_start_converges(solved, E0):
    res = solved[E0]
    assert res.success, res.message
    assert res.status == 0 and res.message == "converged"
    assert res.residual_norm <= tol.RESIDUAL_TOL
    assert res.t[0] == 0.0 and res.t[-1] == pytest.approx(res.tf)
    assert res.y.shape == (9, res.t.size)


@pytest.mark.parametrize("E0", [1.0, 45.0, 203.3])
def test_boundary_conditions_by_independent_integration(solved, compiled, params, E0):
    """Re-integrate the extremal with LSODA from the final state and check eq. (12) at t = 0."""
    res = solved[E0]
    par = params.physical
    shooter = ShootingMap(params, compiled)
    sol = solve_ivp(
        lambda t, y: compiled.scalar.rhs(t, y.tolist(), par),
        (res.tf, 0.0),
        shooter.final_state(res.z),
        method="LSODA",
        rtol=1e-12,
        atol=1e-12,
    )
    y0 = sol.y[:, -1]
    assert np.max(np.abs(y0[:3])) <= REINTEGRATION_TOL
    assert y0[3] == pytest.approx(0.0, abs=REINTEGRATION_TOL)
    assert compiled.scalar.energy(y0.tolist(), par) == pytest.approx(E0, rel=REINTEGRATION_TOL)


def test_terminal_conditions(solved, compiled, params):
    res = solved[45.0]
    yf = res.sol(res.tf)
    assert tuple(yf[:3]) == pytest.approx(params.q_final, abs=1e-12)
    p1, p2, p3 = res.p_final
    assert yf[7] == pytest.approx(p3 / (p1**2 + p2**2 + p3**2), rel=1e-12)  # eq. (37)
    assert yf[8] == 0.0  # v3(tf) = 0, eq. (36)


@pytest.mark.parametrize("E0", [1.0, 203.3])
def test_tf_stable_under_tolerance_halving(solved, compiled, params, E0):
    check = tolerance_halving(solved[E0], params, compiled)
    assert check["success"]
    assert check["tf_delta"] <= TF_HALVING_TOL
    assert check["p_final_delta"] <= 10 * TF_HALVING_TOL


def test_tf_falls_with_energy(solved):
    assert solved[1.0].tf > solved[45.0].tf > solved[203.3].tf


def test_bad_guess_fails_with_message():
    res = solve(60.0, guess=[0.5, 0.5, 0.5, 1.0])
    assert not res.success
    assert res.status in (1, 2, 3)
    assert res.message and res.message != "converged"
    assert res.t.size == 0  # a failed solve carries no trajectory
    assert math.isfinite(res.nfev)


def test_p3_guard_stops_integration(compiled):
    shooter = ShootingMap(Params(), compiled)
    with pytest.raises(IntegrationFailure, match="p3"):
        shooter.integrate(np.array([1.0, 1.0, 0.0, 0.5]))


def test_tf_outside_mass_depletion_is_rejected(compiled):
    shooter = ShootingMap(Params(), compiled)
    with pytest.raises(IntegrationFailure, match="outside"):
        shooter.integrate(np.array([1.0, 1.0, 1.0, 30.0]))  # m0/k = 25 s


@pytest.mark.parametrize("E0", [0.0, -1.0, math.inf, math.nan])
def test_invalid_energy_is_rejected(E0):
    with pytest.raises(ValueError, match="E0"):
        solve(E0)


def test_continuation_stall_raises(monkeypatch, compiled):
    """When every Newton solve fails, step halving ends in a SolveError, not an endless loop."""
    shooter = ShootingMap(Params(), compiled)
    start = anchor(shooter, 150.0)
    failed = dataclasses.replace(start, success=False, status=1, message="forced failure")
    monkeypatch.setattr(shooter, "newton", lambda z, E0, maxiter=0: failed)
    with pytest.raises(SolveError, match="continuation stalled at E0 = 150 J.*forced failure"):
        continue_to(shooter, start, 300.0)


def test_tolerance_halving_halves_the_tolerances_the_solve_used(compiled, params):
    """Solved at rtol = atol = 1e-13, the check must run at 5e-14, never at the defaults."""
    res = solve(90.0, params, compiled=compiled, rtol=1e-13, atol=1e-13)
    seen = []
    original = ShootingMap.__init__

    def spy(self, *args, **kwargs):
        original(self, *args, **kwargs)
        seen.append((self.rtol, self.atol))

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(ShootingMap, "__init__", spy)
        check = tolerance_halving(res, params, compiled, SolverSetting(rtol=1e-13, atol=1e-13))
    assert seen == [(5e-14, 5e-14)]
    assert check["success"] and check["tf_delta"] <= TF_HALVING_TOL


def test_docstring_example_runs():
    failures, _ = doctest.testmod(api, verbose=False)
    assert failures == 0
