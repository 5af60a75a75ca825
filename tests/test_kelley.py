"""Kelley's condition (eq. 39): the generated matrix K against an independent derivative."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from shared_tolerances import FD_REL_TOL

from brachistochrone.api import solve
from brachistochrone.postprocess import kelley
from brachistochrone.symbolic.model import build

#: d^2 H^a/dt^2 at the singular control vanishes up to the cancellation of its terms, each of
#: size ~|K| |u|: relative 1e-9 of that scale leaves room over the ~1e-12 seen.
KELLEY_SINGULAR_TOL = 1e-9

#: K of eq. (39) is symmetric by the Jacobi identity; the generated entries K12 and K21 are two
#: different cse'd expressions, equal to round-off amplified by cancellation: measured <= 4e-10
#: relative along the solved cases.
KELLEY_SYMMETRY_TOL = 1e-8


@pytest.fixture(scope="module")
def extremal(compiled, params):
    result = solve(90.0, params, compiled=compiled, n_points=201)
    assert result.success, result.message
    return result


@pytest.fixture(scope="module")
def second_derivative():
    """d^2 H^a / dt^2 as a function of (z, u, par), by the chain rule along the canonical flow.

    Independent of the derivation's Poisson brackets and of the generated code: the time
    derivative of an expression e(z) is sum_i de/dz_i * dz_i/dt with dz/dt = (f(x, u), -dH/dx),
    taken straight from the model's state equations with u held fixed. Also returns the first
    derivative, whose u-dependence must vanish ({H^1, H^2} = 0, so no du/dt term arises).
    """
    m = build("as_printed")
    z = list(m.x) + list(m.costate)
    flow = list(m.f) + [-sp.diff(m.hamiltonian, xi) for xi in m.x]

    def ddt(e):
        return sum(sp.diff(e, zi) * fi for zi, fi in zip(z, flow, strict=True))

    Ha = [sp.diff(m.hamiltonian, ui) for ui in m.u]
    first = [ddt(h) for h in Ha]
    second = [ddt(h) for h in first]
    args = [z, m.u, m.par]
    return sp.lambdify(args, first), sp.lambdify(args, second)


def canonical_state(compiled, y, par):
    lam1, lam2, v1, v2 = compiled.scalar.costates(list(y), par)
    return list(y[:7]) + [lam1, lam2, y[7], 0.0, v1, v2, y[8]]


POINTS = (0.0, 0.3, 0.7, 1.0)  # fractions of t_f


@pytest.mark.parametrize("fraction", POINTS)
def test_kelley_matrix_is_the_u_derivative_of_the_second_derivative(
    compiled, params, extremal, second_derivative, fraction
):
    """K from the automated derivation = central FD of d^2 H^a/dt^2 in u (exact: affine in u)."""
    first, second = second_derivative
    par = params.physical
    y = extremal.sol(fraction * extremal.tf)
    z = canonical_state(compiled, y, par)
    u0 = np.array(compiled.scalar.control(list(y), par))
    K = kelley.kelley_matrix(compiled, y[:, None], par)[:, :, 0]
    h = 1e-3 * np.max(np.abs(u0))
    fd = np.empty((2, 2))
    for b in range(2):
        step = np.zeros(2)
        step[b] = h
        plus, minus = np.array(second(z, u0 + step, par)), np.array(second(z, u0 - step, par))
        fd[:, b] = (plus - minus) / (2 * h)
        d_first = (np.array(first(z, u0 + step, par)) - np.array(first(z, u0 - step, par))) / (
            2 * h
        )
        # dH^a/dt does not depend on u: no du/dt term in d^2 H^a/dt^2.
        assert np.max(np.abs(d_first)) <= FD_REL_TOL * np.max(np.abs(fd[:, b]))
    np.testing.assert_allclose(K, fd, rtol=FD_REL_TOL, atol=FD_REL_TOL * np.max(np.abs(K)))
    # The singular control is the one that makes d^2 H^a/dt^2 vanish (eq. 27).
    residual = np.array(second(z, u0, par))
    assert np.max(np.abs(residual)) <= KELLEY_SINGULAR_TOL * np.max(np.abs(K)) * np.max(np.abs(u0))


def test_kelley_matrix_is_symmetric_and_positive_definite(compiled, params, extremal):
    """Jacobi identity with {H^1, H^2} = 0 makes K symmetric; Kelley holds at E0 = 90 J."""
    K = kelley.kelley_matrix(compiled, extremal.y, params.physical)
    assert np.max(np.abs(K[0, 1] - K[1, 0]) / np.abs(K[0, 1])) <= KELLEY_SYMMETRY_TOL
    verdict = kelley.check(extremal.t, K)
    assert verdict.positive_definite
    assert verdict.eig_min > 0 and verdict.eq39_sum_min > 0
    assert verdict.samples == extremal.t.size
    kelley.require(verdict, "90")


def test_eigenvalues_closed_form_against_numpy():
    rng = np.random.default_rng(0)
    A = rng.normal(size=(2, 2, 50))
    lo, hi = kelley.eigenvalues(A)
    sym = (A + A.transpose(1, 0, 2)) / 2
    ref = np.array([np.linalg.eigvalsh(sym[:, :, i]) for i in range(A.shape[2])])
    np.testing.assert_allclose(lo, ref[:, 0], atol=1e-12)
    np.testing.assert_allclose(hi, ref[:, 1], atol=1e-12)


def test_indefinite_matrix_fails_the_case():
    t = np.linspace(0.0, 1.0, 5)
    K = np.zeros((2, 2, 5))
    K[0, 0], K[1, 1] = 1.0, 1.0
    K[1, 1, 3] = -0.5  # indefinite at t = 0.75
    verdict = kelley.check(t, K)
    assert not verdict.positive_definite
    assert verdict.t_eig_min == 0.75 and verdict.eig_min == -0.5
    with pytest.raises(kelley.KelleyError, match=r"E0=x.*t = 0\.75"):
        kelley.require(verdict, "x")


def test_semidefinite_matrix_is_not_positive_definite():
    """A zero eigenvalue (to round-off) does not count as positive."""
    t = np.linspace(0.0, 1.0, 3)
    K = np.zeros((2, 2, 3))
    K[0, 0] = 1.0
    K[1, 1] = 1e-14
    assert not kelley.check(t, K).positive_definite
