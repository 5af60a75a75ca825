r"""The centrodes of a solved extremal as a pair of curves.

For a solved case the curves are those of eqs. (42)-(43) with ``sigma`` the extremal's time:
``b = (q1, q2) + n``, ``r = Rot(-q3) n``, ``n = (-p2, p1) / p3`` (``n = P - C`` in the fixed
frame). Their ``sigma``-derivatives are arithmetic on the extremal's state ``y`` and its
derivatives ``y' = f(y)`` (the generated right-hand side) and ``y'' = (df/dy) f``
(:func:`centrode_jets`): from the compiled tangent of the model (``numeric/rolling.c``), or in
Python by the complex step ``Im f(y + i h y') / h`` (exact to round-off: the generated code is
arithmetic, integer powers and ``sin, cos``, no ``abs`` or comparisons). ``y`` comes from the
case's dense interpolant. The body rolled on them is the system's real one, described
(:mod:`.body_rolling`); how: :mod:`.extremal_rolling`.
"""

from __future__ import annotations

import math

import numpy as np

from ..numeric.compiled import CompiledModel
from ..numeric.native_rolling import NativeRolling
from .rolling import CurvePair

#: Complex step of the second derivative ``y'' = Im f(y + i h y') / h`` (the Python path): its
#: truncation error is ~(h |y'|)^2 relative, nil at 1e-20, and there is no subtraction, so no
#: round-off is lost.
REALIZATION_COMPLEX_STEP = 1e-20


def centrode_jets(y, y1, y2, sin, cos):
    """Centrodes (42)-(43) and their first two derivatives from ``y``, ``y'``, ``y''``.

    ``y`` rows are ``(q1, q2, q3, q4, p1, p2, p3, ...)``; floats (with :mod:`math`) or arrays
    (with numpy). ``n = (-p2, p1)/p3`` is ``P - C`` in the fixed frame: ``b = q + n`` and
    ``r = Rot(-q3) n``, ``r' = Rot(-q3)(n' - q3' J n)``,
    ``r'' = Rot(-q3)(n'' - 2 q3' J n' - q3'' J n - q3'^2 n)``.
    """
    q3, p1, p2, p3 = y[2], y[4], y[5], y[6]
    d3, dp1, dp2, dp3 = y1[2], y1[4], y1[5], y1[6]
    dd3, ddp1, ddp2, ddp3 = y2[2], y2[4], y2[5], y2[6]
    n = (-p2 / p3, p1 / p3)
    n1 = ((-dp2 - n[0] * dp3) / p3, (dp1 - n[1] * dp3) / p3)
    n2 = (
        (-ddp2 - 2 * n1[0] * dp3 - n[0] * ddp3) / p3,
        (ddp1 - 2 * n1[1] * dp3 - n[1] * ddp3) / p3,
    )
    b = (y[0] + n[0], y[1] + n[1])
    b1 = (y1[0] + n1[0], y1[1] + n1[1])
    b2 = (y2[0] + n2[0], y2[1] + n2[1])
    c, s = cos(q3), sin(q3)

    def body_frame(v):  # Rot(-q3) v
        return (c * v[0] + s * v[1], -s * v[0] + c * v[1])

    r = body_frame(n)
    r1 = body_frame((n1[0] + d3 * n[1], n1[1] - d3 * n[0]))
    r2 = body_frame(
        (
            n2[0] + 2 * d3 * n1[1] + dd3 * n[1] - d3**2 * n[0],
            n2[1] - 2 * d3 * n1[0] - dd3 * n[0] - d3**2 * n[1],
        )
    )
    return b, b1, b2, r, r1, r2


def broadcast_rows(values, like) -> np.ndarray:
    """Outputs of a generated vector function as one array (constants such as ``q4' = 1``)."""
    return np.array(np.broadcast_arrays(*values, like))[:-1]


def jet_pairs(J):
    """The six ``(x, y)`` pairs ``(b, b1, b2, r, r1, r2)`` of a flat jet ``(12, ...)``."""
    return tuple((J[2 * k], J[2 * k + 1]) for k in range(6))


def extremal_curves(result, compiled: CompiledModel, params, rolling: NativeRolling | None = None):
    """The fixed and moving centrodes of a solved case, parametrized by its time ``sigma``.

    ``y`` comes from the case's dense interpolant ``result.sol`` (the curves' ``source``); the
    jets from the compiled ``rolling`` where given (``y''`` by the generated tangent), else from
    the generated Python code (``y''`` by the complex step, see the module docstring).
    """
    par = params.physical
    span = (0.0, float(result.tf))
    if rolling is not None:

        def jets_native(sigma):
            return jet_pairs(rolling.jets(result.sol(np.atleast_1d(sigma)), par))

        def jet_native(sigma):
            return jet_pairs(rolling.jets(result.sol(sigma)[:, None], par)[:, 0].tolist())

        return CurvePair(span, jets_native, jet_native, result.sol)
    vector_rhs, scalar_rhs = compiled.vector.rhs, compiled.scalar.rhs
    complex_rhs = compiled.complex.rhs
    h = REALIZATION_COMPLEX_STEP

    def jets(sigma):
        y = result.sol(np.asarray(sigma, dtype=float))
        y1 = broadcast_rows(vector_rhs(0.0, y, par), y[0])
        y2 = broadcast_rows(vector_rhs(0.0, y + 1j * h * y1, par), y[0]).imag / h
        return centrode_jets(y, y1, y2, np.sin, np.cos)

    def jet(sigma):
        y = result.sol(sigma).tolist()
        y1 = scalar_rhs(0.0, y, par)
        shifted = [a + 1j * h * b for a, b in zip(y, y1, strict=True)]
        y2 = [float(v.imag) / h for v in complex_rhs(0.0, shifted, par)]
        return centrode_jets(y, y1, y2, math.sin, math.cos)

    return CurvePair(span, jets, jet, result.sol)
