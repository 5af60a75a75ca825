"""Damped Newton on systems with known roots, independent of the shooting problem."""

from __future__ import annotations

import math

import numpy as np
import pytest

from brachistochrone.solving.newton import (
    CONVERGED,
    EVALUATION_FAILED,
    ITERATION_LIMIT,
    NO_DESCENT,
    newton,
)

#: Roots of these smooth systems are met to round-off: Newton converges quadratically, so
#: once |r| <= 1e-12 the last step left an error far below it.
ROOT_TOL = 1e-12


def with_jacobian(r, J):
    """An ``evaluate`` for :func:`newton` from a residual and its Jacobian."""
    return lambda x, want: (np.asarray(r(x), float), np.asarray(J(x), float) if want else None)


def test_linear_system_in_one_step():
    A = np.array([[3.0, 1.0], [1.0, 2.0]])
    b = np.array([9.0, 8.0])
    out = newton(
        with_jacobian(lambda x: A @ x - b, lambda x: A), [0.0, 0.0], tol_residual=1e-12, maxiter=10
    )
    assert out.status == CONVERGED and out.success
    assert out.nit == 1
    np.testing.assert_allclose(out.x, [2.0, 3.0], atol=ROOT_TOL)


def test_cube_root_converges_quadratically():
    evaluate = with_jacobian(lambda x: [x[0] ** 3 - 2.0], lambda x: [[3 * x[0] ** 2]])
    out = newton(evaluate, [1.0], tol_residual=1e-14, maxiter=20)
    assert out.success
    assert out.x[0] == pytest.approx(2 ** (1 / 3), abs=ROOT_TOL)
    assert out.nit <= 6  # quadratic: 1 -> 1.33 -> 1.2639 -> 1.259933 -> ... in five steps


def test_rosenbrock_system_from_afar():
    """r = (10 (x2 - x1^2), 1 - x1): the classic test of a damped method, root (1, 1)."""
    evaluate = with_jacobian(
        lambda x: [10 * (x[1] - x[0] ** 2), 1 - x[0]], lambda x: [[-20 * x[0], 10], [-1, 0]]
    )
    out = newton(evaluate, [-1.2, 1.0], tol_residual=1e-13, maxiter=50)
    assert out.success, out.message
    np.testing.assert_allclose(out.x, [1.0, 1.0], atol=ROOT_TOL)


def test_finite_difference_jacobian_callback():
    """An evaluation without a Jacobian asks the callback for one."""
    calls = []

    def jacobian(x, r):
        calls.append(x.copy())
        return np.array([[2 * x[0]]])

    out = newton(
        lambda x, want: (np.array([x[0] ** 2 - 4.0]), None),
        [3.0],
        tol_residual=1e-12,
        maxiter=20,
        jacobian=jacobian,
    )
    assert out.success and out.x[0] == pytest.approx(2.0, abs=ROOT_TOL)
    assert len(calls) == out.nit


def test_no_root_ends_without_descent():
    """x^2 + 1 has no real root; Newton stalls at the minimum of |r| and says so."""
    evaluate = with_jacobian(lambda x: [x[0] ** 2 + 1.0], lambda x: [[2 * x[0]]])
    out = newton(evaluate, [0.5], tol_residual=1e-12, maxiter=100)
    assert not out.success
    assert out.status in (NO_DESCENT, ITERATION_LIMIT)
    assert "no step along the Newton direction" in out.message or "iteration limit" in out.message


def test_iteration_limit():
    evaluate = with_jacobian(lambda x: [math.atan(x[0])], lambda x: [[1 / (1 + x[0] ** 2)]])
    out = newton(evaluate, [1.0], tol_residual=1e-15, maxiter=1)
    assert out.status == ITERATION_LIMIT and out.nit == 1
    assert "iteration limit 1 reached" in out.message


def test_failure_at_the_start_is_reported():
    def evaluate(x, want):
        raise ArithmeticError("no residual here")

    out = newton(evaluate, [1.0], tol_residual=1e-12, maxiter=5)
    assert out.status == EVALUATION_FAILED and out.r is None
    assert out.message == "initial guess: no residual here"


def test_failed_trials_are_halved_away():
    """Where r cannot be evaluated (x > 1.5) the full step is refused and a shorter one taken."""

    def evaluate(x, want):
        if x[0] > 1.5:
            raise ArithmeticError("outside the domain")
        return np.array([x[0] - 1.0]), np.array([[1.0]]) * 0.25  # a Jacobian 4x too small

    out = newton(evaluate, [0.0], tol_residual=1e-12, maxiter=60)
    assert out.success, out.message
    assert out.x[0] == pytest.approx(1.0, abs=ROOT_TOL)


def test_min_iter_takes_a_step_from_a_root():
    evaluate = with_jacobian(lambda x: [x[0] - 2.0], lambda x: [[1.0]])
    out = newton(evaluate, [2.0], tol_residual=1e-12, maxiter=5, min_iter=1)
    assert out.success and out.nit == 1
    plain = newton(evaluate, [2.0], tol_residual=1e-12, maxiter=5)
    assert plain.success and plain.nit == 0


def test_maxiter_zero_only_evaluates():
    evaluate = with_jacobian(lambda x: [x[0] - 2.0], lambda x: [[1.0]])
    assert newton(evaluate, [2.0], tol_residual=1e-12, maxiter=0).success
    out = newton(evaluate, [3.0], tol_residual=1e-12, maxiter=0)
    assert out.status == ITERATION_LIMIT and out.nit == 0
