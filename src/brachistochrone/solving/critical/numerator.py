r"""The numerator of the normal reaction, ``N = F_N |v_b| = u1 y_b' - u2 x_b'`` (eq. 44), and
its derivatives along the state, for the augmented system of the critical point.

``N`` is an explicit function of the state ``y`` (the controls and the right-hand side of the
generated code, :mod:`brachistochrone.postprocess.kinematics`); the augmented system
(:mod:`.point`) needs, at one state, ``N``, its gradient, its rate along the flow
``N_t = grad N . f`` (the reduced system is autonomous, ``q4 = t``), the gradient of that rate
and ``N_tt = grad N_t . f``:

* ``grad N`` by complex steps ``Im N(y + i h e_j) / h`` (:data:`COMPLEX_STEP`): exact to
  round-off, since the generated code is arithmetic, integer powers, ``sin``, ``cos`` and
  ``sqrt`` without ``abs`` or comparisons (what :attr:`CompiledModel.complex` relies on too);
* ``N_t`` at shifted states by one complex step along the flow, ``Im N(y + i h f(y)) / h``,
  and ``grad N_t`` by central differences of those with the steps of
  :func:`~brachistochrone.postprocess.extrema.normal_numerator_gradient` (~1e-10 relative).

Two vectorised calls of the generated code per state: the flow at ``y`` and its 18 shifts
(real), then ``N`` on 27 complex columns.
"""

from __future__ import annotations

import math

import numpy as np

from ...postprocess.extrema import NUMERATOR_FD_STEP
from ...postprocess.kinematics import fixed_centrode_velocity

#: Complex step of grad N: Im N(y + i h e_j) / h is exact to round-off for any h far below
#: the scale of y (truncation ~h^2), and 1e-20 has no subtraction (no round-off lost).
COMPLEX_STEP = 1e-20


def references(params) -> tuple[float, float]:
    """``(N_ref, N_t_ref)``: the weight ``(M + 2 m0) g`` (a system's total mass at ``t0``
    times its ``g``) times the speed ``sqrt(g a)`` [N m/s] and that over the time
    ``sqrt(a/g)``: the scales of N and N_t."""
    g = params.gravity
    weight = params.initial_mass * g
    N_ref = weight * math.sqrt(g * params.a)
    return N_ref, N_ref / math.sqrt(params.a / g)


def state_columns(compiled, function: str, y, par) -> np.ndarray:
    """``compiled.along`` for real or complex columns ``y``: the vector ``function`` of the
    generated code, its constant outputs broadcast (``along`` casts to float)."""
    fn = getattr(compiled.vector, function)
    out = fn(0.0, y, par) if function == "rhs" else fn(y, par)
    return np.array(np.broadcast_arrays(*out, y[0]))[:-1]


def numerator_columns(compiled, params, y) -> np.ndarray:
    """``N = u1 y_b' - u2 x_b'`` on the columns of ``y`` (shape ``(9, n)``, real or complex)."""
    par = params.physical
    xb_dot, yb_dot = fixed_centrode_velocity(y, state_columns(compiled, "rhs", y, par))
    u1, u2 = state_columns(compiled, "control", y, par)
    return u1 * yb_dot - u2 * xb_dot


def numerator_derivatives(compiled, params, y) -> tuple:
    """``(N, grad N, N_t, grad N_t, N_tt)`` at one state ``y`` (module docstring)."""
    y = np.asarray(y, dtype=float)
    steps = NUMERATOR_FD_STEP * np.maximum(np.abs(y), 1.0)
    shifted = np.repeat(y[:, None], 19, axis=1)
    shifted[np.arange(9), 1 + np.arange(9)] += steps
    shifted[np.arange(9), 10 + np.arange(9)] -= steps
    flows = state_columns(compiled, "rhs", shifted, params.physical)
    probes = np.concatenate([y[:, None] + 1j * COMPLEX_STEP * np.eye(9), shifted[:, 1:]], axis=1)
    probes[:, 9:] = probes[:, 9:] + 1j * COMPLEX_STEP * flows[:, 1:]
    values = numerator_columns(compiled, params, probes)
    slopes = values.imag / COMPLEX_STEP
    N, grad, f = float(values[0].real), slopes[:9], flows[:, 0]
    grad_t = (slopes[9:18] - slopes[18:]) / (2 * steps)
    return N, grad, float(grad @ f), grad_t, float(grad_t @ f)
