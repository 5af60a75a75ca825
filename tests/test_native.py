"""The compiled shooting backend against the scipy reference, its Jacobian, its failures."""

from __future__ import annotations

import numpy as np
import pytest
from rolling_fixture import paper_body
from scipy.integrate import solve_ivp
from shared_tolerances import BACKEND_AGREEMENT_TOL

from brachistochrone import Params, solve
from brachistochrone.numeric import native
from brachistochrone.numeric.dense import DenseSolution
from brachistochrone.solving.continuation import physical_guess
from brachistochrone.solving.shooting import IntegrationFailure, ShootingMap

#: Variational Jacobian against central differences with h = 1e-5 |z|: truncation ~h^2 |r'''|
#: and integration noise ~1e-14 / h leave ~1e-8 relative; 1e-6 of the largest entry.
JACOBIAN_FD_TOL = 1e-6

#: Native (C) and scipy DOP853 take the same steps with the same tableau; their end states and
#: dense outputs differ only by summation order: measured 2e-14, allowed 1e-12.
NATIVE_SCIPY_TOL = 1e-12

#: Unknowns near the extremal at E0 = 10 J (not exact: the map is probed, not solved).
Z_NEAR = np.array([0.1422514, 1.0206967, 0.3081470, 0.8720995])


@pytest.fixture(scope="module")
def shooters(compiled, params):
    return ShootingMap(params, compiled), ShootingMap(params, compiled, backend="scipy")


def test_end_state_matches_solve_ivp(shooters):
    """Same DOP853 (tableau, step control): the end states agree to round-off."""
    fast, ref = shooters
    a = fast.integrate(Z_NEAR).y[:, -1]
    b = ref.integrate(Z_NEAR).y[:, -1]
    assert np.max(np.abs(a - b)) <= NATIVE_SCIPY_TOL


def test_dense_output_matches_solve_ivp(shooters):
    fast, ref = shooters
    t = np.linspace(0.0, Z_NEAR[3], 777)
    a = fast.integrate(Z_NEAR, dense=True).sol(t)
    b = ref.integrate(Z_NEAR, dense=True).sol(t)
    assert a.shape == b.shape == (9, t.size)
    assert np.max(np.abs(a - b)) <= NATIVE_SCIPY_TOL
    assert fast.integrate(Z_NEAR, dense=True).sol(0.5).shape == (9,)


def test_compiled_dense_output_is_the_numpy_one(shooters):
    """The interpolant evaluated by the library is numpy's evaluation of the same records, bit
    for bit, at times in any order, outside the span too, and for one time."""
    fast, _ = shooters
    sol = fast.integrate(Z_NEAR, dense=True).sol
    reference = DenseSolution(sol.records)  # no compiled evaluation: numpy
    t = np.random.default_rng(7).uniform(-0.01, Z_NEAR[3] + 0.01, 999)
    assert np.array_equal(sol(t), reference(t))
    assert np.array_equal(sol(0.3), reference(0.3)) and sol(0.3).shape == (9,)


def test_end_state_matches_an_independent_integrator(compiled, params, shooters):
    """LSODA (Adams/BDF, not Runge-Kutta) from the same final state reaches the same y(0)."""
    fast, _ = shooters
    par = params.physical
    sol = solve_ivp(
        lambda t, y: compiled.scalar.rhs(t, y.tolist(), par),
        (Z_NEAR[3], 0.0),
        fast.final_state(Z_NEAR),
        method="LSODA",
        rtol=1e-12,
        atol=1e-12,
    )
    assert np.max(np.abs(fast.integrate(Z_NEAR).y[:, -1] - sol.y[:, -1])) <= 1e-9


def test_variational_jacobian_matches_central_differences(shooters):
    """dr/dz from the variational equations equals central differences of the residual map."""
    fast, _ = shooters
    E0 = 10.0
    r, J = fast.residual_jacobian(Z_NEAR, E0)
    assert np.array_equal(r, fast.residual(Z_NEAR, E0))  # sensitivities do not steer the steps
    fd = np.empty((4, 4))
    for j in range(4):
        h = 1e-5 * max(abs(Z_NEAR[j]), 0.1)
        e = np.zeros(4)
        e[j] = h
        fd[:, j] = (fast.residual(Z_NEAR + e, E0) - fast.residual(Z_NEAR - e, E0)) / (2 * h)
    assert np.max(np.abs(J - fd)) <= JACOBIAN_FD_TOL * np.max(np.abs(fd))


def test_backends_agree_on_the_solution(compiled, params):
    E0 = 90.0
    a = solve(E0, params, compiled=compiled)
    b = solve(E0, params, compiled=compiled, backend="scipy")
    assert a.success and b.success
    assert abs(a.tf - b.tf) <= BACKEND_AGREEMENT_TOL
    assert np.max(np.abs(np.subtract(a.p_final, b.p_final))) <= BACKEND_AGREEMENT_TOL
    assert a.nfev < b.nfev  # one shot per Newton trial instead of five


@pytest.mark.parametrize("E0", np.round(np.geomspace(1.0, 203.3, 16), 6).tolist())
def test_cold_start_converges_across_the_energy_range(compiled, params, E0):
    """No paper number is used: the cold start must work anywhere below the critical energy."""
    res = solve(E0, params, compiled=compiled, n_points=3)
    assert res.success, res.message
    assert 0.3 < res.tf < 1.0


def test_guard_stops_a_wild_shot(shooters):
    """The straight-line guess at 1 J drives p3 through zero on the way back: a clear failure."""
    fast, _ = shooters
    with pytest.raises(IntegrationFailure, match=r"integration stopped at t = .*\|p3\|"):
        fast.integrate(physical_guess(fast.params, 1.0))


def test_unknown_backend_is_rejected(compiled, params):
    with pytest.raises(ValueError, match="backend: 'fortran' is not one of native, scipy"):
        ShootingMap(params, compiled, backend="fortran")


def test_missing_compiler_is_a_clear_error(compiled, monkeypatch, tmp_path):
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path / "cache"))
    with pytest.raises(native.NativeBuildError, match="C compiler .*no-such-cc.* not found"):
        native.NativeIntegrator(compiled.scalar.C_MODEL)


def test_compile_errors_are_reported(monkeypatch, tmp_path):
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path / "cache"))
    with pytest.raises(native.NativeBuildError, match="error"):
        native.NativeIntegrator("this is not C;")


def test_library_is_cached_by_content(compiled, monkeypatch, tmp_path):
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path))
    native.NativeIntegrator(compiled.scalar.C_MODEL)
    built = sorted(p.name for p in tmp_path.iterdir())
    native.NativeIntegrator(compiled.scalar.C_MODEL)
    assert sorted(p.name for p in tmp_path.iterdir()) == built
    # the library and its SHA-256 record (checked at every load: tests/test_caches.py)
    assert len(built) == 2 and built[0].endswith(".so") and built[1] == built[0] + ".sha256"


def test_other_parameters_use_the_same_library(compiled):
    """Parameters are arguments of the compiled code, not constants folded into it."""
    heavy = Params(M=40.0, k=0.2)
    res = solve(150.0, heavy, compiled=compiled, n_points=3)
    ref = solve(150.0, heavy, compiled=compiled, n_points=3, backend="scipy")
    assert res.success and ref.success
    assert abs(res.tf - ref.tf) <= BACKEND_AGREEMENT_TOL


@pytest.mark.parametrize(("k", "E0", "most"), [(0.4, 1.0, 150), (0.0, 1.0, 330), (0.4, 10.0, 80)])
def test_cold_start_cost_is_bounded(compiled, k, E0, most):
    """Shots per cold start (deterministic, unlike seconds): measured 92, 215 and 51, plus half.

    The constant-mass case k = 0 once took 895 shots: continuation steps oscillated across the
    edge of the predictor's basin, each failure spending 15 Newton iterations.
    """
    res = solve(E0, Params(k=k), compiled=compiled, n_points=3)
    assert res.success, res.message
    assert res.nfev <= most


def test_shipped_tableau_is_scipys():
    """The digits of the DOP853 tableau in dop853.c are exactly scipy's coefficients."""
    import re

    from scipy.integrate import DOP853

    text = native.INTEGRATOR.read_text()
    for name in ("A", "B", "C", "E3", "E5", "A_EXTRA", "C_EXTRA", "D"):
        match = re.search(rf"static const double {name}\[[^=]*= (\{{.*?\}});\n", text, re.S)
        assert match, name
        values = [float(v) for v in re.findall(r"-?[\d.]+(?:e[-+]?\d+)?", match.group(1))]
        assert values == np.asarray(getattr(DOP853, name), float).ravel().tolist(), name


def test_each_unit_is_compiled_at_its_optimization_level(compiled, monkeypatch, tmp_path):
    """The shooting at -O2, the others as OPTIMIZATION says (a build without the level once went
    unnoticed: the results only move at round-off)."""
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path))
    seen, run = [], native._run
    monkeypatch.setattr(native, "_run", lambda commands: (seen.extend(commands), run(commands)))
    native.build(compiled.scalar.C_MODEL)
    native.build(compiled.scalar.C_MODEL + "\n" + paper_body().scalar.C_BODY)
    units = {c[-1].rsplit("/", 1)[-1]: c for c in seen if "-c" in c}
    # the model's library has every system but the rolling, which has its own (with the body)
    assert sorted(units) == sorted(f"{system}.c" for system in native.SYSTEMS)
    assert native.units(compiled.scalar.C_MODEL) == ("shooting", "sensitivity")
    assert native.OPTIMIZATION["shooting"] == "-O2"
    for system in native.SYSTEMS:
        assert units[f"{system}.c"][1] == native.OPTIMIZATION[system]
