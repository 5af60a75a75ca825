"""The automated derivation: identities of the singular arc, checked independently of codegen."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp
from shared_tolerances import FD_REL_TOL

from brachistochrone.api import solve
from brachistochrone.core.params import MODELS, Params
from brachistochrone.symbolic.compile import compile_model
from brachistochrone.symbolic.derivation import derive, poisson
from brachistochrone.symbolic.model import build

#: Invariants of the singular arc (H^a, {H^a, H0}, H) along an integrated extremal: the
#: integration runs at rtol = 1e-12, so they may drift to ~1e-9 relative over a trajectory.
INVARIANT_TOL = 1e-8

#: A generic reduced state (not on any solution) for pointwise identities.
Y_GENERIC = [0.1, -0.05, 0.4, 0.2, 0.6, 0.9, 1.3, 0.35, 0.02]


@pytest.fixture(scope="module")
def derivation():
    return derive("as_printed")


@pytest.fixture(scope="module")
def hamiltonian(derivation):
    """Numeric H(x, costate, u, par) lambdified straight from the model (not from codegen)."""
    m = derivation.model
    return sp.lambdify([m.x, m.costate, m.u, m.par], m.hamiltonian)


def full_state(compiled, y, par):
    """Canonical (x, costate) of a reduced state: lambda1,2 and v1,2 from the singular surface."""
    lam1, lam2, v1, v2 = compiled.scalar.costates(list(y), par)
    x = list(y[:7])
    return x, [lam1, lam2, y[7], 0.0, v1, v2, y[8]]


@pytest.mark.parametrize("name", MODELS)
def test_switching_functions_commute_and_are_linear(name):
    d = derive(name)
    assert d.bracket_12 == 0
    m = d.model
    for h in d.switching:
        assert not any(h.has(u) for u in m.u)
    # lambda4 never enters the control or the reduced costate equations.
    lam4 = m.costate[3]
    assert not any(e.has(lam4) for e in (*d.drift, *[k for row in d.kelley for k in row]))


def test_terminal_lambda3_is_eq_37(derivation):
    p1, p2, p3 = derivation.model.x[4:]
    assert sp.simplify(derivation.lambda3_final - p3 / (p1**2 + p2**2 + p3**2)) == 0


def test_poisson_bracket_is_time_derivative():
    """{A, H} is dA/dt along the canonical flow, on a two-dimensional oscillator."""
    q, p = sp.symbols("q p")
    H = (q**2 + p**2) / 2
    assert sp.simplify(poisson(q, H, [q], [p]) - p) == 0
    assert sp.simplify(poisson(p, H, [q], [p]) + q) == 0


def test_reduced_rhs_is_canonical(compiled, params, hamiltonian):
    """x' = dH/dcostate, lambda3' = -dH/dq3 and v3' = -dH/dp3, by central differences of H."""
    par = params.physical
    y = Y_GENERIC
    x, psi = full_state(compiled, y, par)
    u = list(compiled.scalar.control(y, par))
    rhs = compiled.scalar.rhs(0.0, y, par)

    def dH(vec, i, which):
        h = 1e-6 * max(1.0, abs(vec[i]))
        plus, minus = list(vec), list(vec)
        plus[i] += h
        minus[i] -= h
        args = {"x": (plus, minus, psi, psi), "psi": (x, x, plus, minus)}[which]
        return (hamiltonian(args[0], args[2], u, par) - hamiltonian(args[1], args[3], u, par)) / (
            2 * h
        )

    for i in range(7):  # state equations from dH/dpsi_i
        assert dH(psi, i, "psi") == pytest.approx(rhs[i], rel=FD_REL_TOL, abs=FD_REL_TOL)
    assert -dH(x, 2, "x") == pytest.approx(rhs[7], rel=FD_REL_TOL, abs=FD_REL_TOL)
    assert -dH(x, 6, "x") == pytest.approx(rhs[8], rel=FD_REL_TOL, abs=FD_REL_TOL)


def test_singular_control_annuls_second_derivative(compiled, params):
    """d/dt {H^a, H0} = grad({H^a, H0}) . z' = 0 with the generated singular control."""
    par = params.physical
    x, psi = full_state(compiled, Y_GENERIC, par)
    z = np.array(x + psi)
    zdot = np.array(compiled.scalar.full_rhs(0.0, list(z), par))
    grad = np.empty((2, 14))
    for i in range(14):
        h = 1e-6 * max(1.0, abs(z[i]))
        zp, zm = z.copy(), z.copy()
        zp[i] += h
        zm[i] -= h
        fp = np.array(compiled.scalar.invariants(list(zp), par)[2:4])
        fm = np.array(compiled.scalar.invariants(list(zm), par)[2:4])
        grad[:, i] = (fp - fm) / (2 * h)
    second = grad @ zdot
    scale = np.abs(grad) @ np.abs(zdot)
    assert np.all(np.abs(second) <= FD_REL_TOL * scale)


@pytest.mark.parametrize("model", MODELS)
def test_invariants_along_full_canonical_system(model):
    """Integrate the full 14-dim system from t_f: H^a, {H^a, H0}, H stay at round-off."""
    params = Params(model=model)
    compiled = compile_model(model)
    par = params.physical
    res = solve(150.0, params, compiled=compiled)
    assert res.success
    yf = res.sol(res.tf)
    x, psi = full_state(compiled, yf, par)
    z_f = x + psi
    sol = solve_ivp(
        lambda t, z: compiled.scalar.full_rhs(t, z.tolist(), par),
        (res.tf, 0.0),
        z_f,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
        dense_output=True,
    )
    assert sol.success
    t = np.linspace(0.0, res.tf, 201)
    Z = sol.sol(t)
    inv = np.array([compiled.scalar.invariants(list(Z[:, j]), par) for j in range(t.size)])
    assert np.max(np.abs(inv)) <= INVARIANT_TOL
    # The full system and the reduced one describe the same extremal.
    Y = res.sol(t)
    assert np.max(np.abs(Z[:7] - Y[:7])) <= INVARIANT_TOL
    assert np.max(np.abs(Z[[9, 13]] - Y[[7, 8]])) <= INVARIANT_TOL  # lambda3, v3
    # lambda1, lambda2 are constants of the motion (H does not depend on q1, q2).
    assert np.ptp(Z[7]) <= INVARIANT_TOL and np.ptp(Z[8]) <= INVARIANT_TOL


def test_model_rejects_unknown_variant():
    with pytest.raises(ValueError, match="model: 'other' is not one of as_printed, consistent"):
        build("other")


@pytest.mark.slow
def test_cached_generated_code_is_the_derived_code(tmp_path, monkeypatch):
    """compile_model keeps the generated source on disk; what it loads is what derive makes."""
    from brachistochrone.symbolic import compile as compiling
    from brachistochrone.symbolic.codegen import generate_source

    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path))
    first = compiling.generated_source("consistent")
    cached = list((tmp_path / "models").glob("consistent-*.py"))
    assert len(cached) == 1 and cached[0].read_text() == first
    assert compiling.generated_source("consistent") == first
    assert first == generate_source(derive("consistent"))
