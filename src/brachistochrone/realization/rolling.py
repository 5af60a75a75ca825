r"""Rolling without slipping of a rigid body of varying mass on a pair of centrodes.

The geometric core of the realization by centrodes (:mod:`.realize`): any fixed curve, any
moving curve of the body (the pose from the two curves, below). The realization rolls the
system's real body, whose dynamics are generated from its description
(:mod:`.body_rolling`); a body written by hand (linearly varying mass, its centre of mass at
C), the reference the generated path is tested against, is the tests' fixture
(``tests/rolling_fixture.py``).

Geometry: placing the body from two curves
------------------------------------------
Let ``sigma`` (the *rolling parameter*) label the contact. The fixed centrode is a plane curve
``b(sigma)``, the moving centrode a curve ``r(sigma)`` of the body frame ``C xi eta``. In the
pose ``(C, phi)`` the body point ``r`` is at ``C + Rot(phi) r``. Contact means
``b = C + Rot(phi) r``; rolling without slipping means that the body point at the contact
has zero velocity, which (differentiate the contact condition) is

.. math:: b'(\sigma) = \mathrm{Rot}(\varphi(\sigma))\, r'(\sigma)          \qquad (1)

(same speed, tangents agree). Hence, from the curves alone,

.. math::
    \varphi = \operatorname{atan2}(r' \times b',\ r' \cdot b') \ (\text{continued from }
    \varphi(\sigma_0)), \qquad C = b - \mathrm{Rot}(\varphi)\, r,

and, differentiating (1) (Euler-Savary: the difference of the curvatures times the speed),

.. math::
    \varphi' = \frac{b' \times b''}{|b'|^2} - \frac{r' \times r''}{|r'|^2}, \qquad
    C' = \varphi' J d, \quad d = C - b, \quad J = \mathrm{Rot}(\pi/2)

(``v_C = omega x (C - P)`` with the contact ``P = b`` the instantaneous centre). Only
``b, b', b''`` and ``r, r', r''`` are needed; a 2 pi branch of ``phi`` is chosen continuously
from ``sigma_0`` on a grid (:data:`REALIZATION_BRANCH_POINTS`).

Regular parameter. Near the critical energy the base speed ``|b'|`` of an extremal nearly
vanishes (a near-cusp, ~4e-4 m/s, where the base tangent turns by ~177 degrees within ~0.1 ms),
so the arc length is not a regular parameter: ``d sigma / ds = 1 / |b'|`` blows up there. The
contact is therefore labelled by the extremal's own time ``sigma in [0, t_f]``, in which ``b``,
``r`` and the pose ``Q(sigma) = (C, phi)`` are smooth, ``|Q'|`` stays of order one
(``phi' = p3 >= 0.3`` rad/s) and nothing is divided by a small number except inside the
formula for ``phi'`` above, whose two large terms (~|b''|/|b'| ~ 3e4 1/s at the near-cusp)
cancel to ``p3`` with a relative round-off of ~1e-12 there. The equation of motion
(:mod:`.body_rolling`) needs no derivative of the pose beyond ``Q'``; its integration, its
outcome (arrival, stall, detachment) and the rolled motion's dense output are in
:mod:`.rolled_motion`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: Grid (points on the curves' span) on which the 2 pi branch of phi is continued from its
#: start: it needs phi to change by less than pi between neighbours (the extremals turn by
#: pi/2 in all), and costs one vectorised evaluation of the curves.
REALIZATION_BRANCH_POINTS = 2001

# -- generic curves --------------------------------------------------------------------------


@dataclass(frozen=True)
class CurvePair:
    """A fixed and a moving centrode as functions of one rolling parameter ``sigma``.

    Attributes
    ----------
    span : tuple of float
        ``(sigma_0, sigma_1)``: the rolling starts at ``sigma_0`` and arrives at ``sigma_1``.
    jets : callable
        ``jets(sigma) -> (b, b1, b2, r, r1, r2)``, vectorised over a 1-D array ``sigma``: the
        fixed centrode ``b`` and its first two ``sigma``-derivatives (fixed frame) and the
        moving centrode ``r`` and its derivatives (body frame), each a pair ``(x, y)`` of
        arrays.
    jet : callable, optional
        The same for one float ``sigma`` (pairs of floats); the integration calls it at every
        stage, so a scalar fast path pays. Defaults to ``jets`` on a one-element array.
    source : callable, optional
        ``source(sigma) -> array (k, n)``: the state the curves are made of at ``sigma`` (an
        extremal's reduced state for its centrodes), for 1-D ``sigma``; None for curves given
        directly.
    """

    span: tuple
    jets: Callable
    jet: Callable | None = None
    source: Callable | None = None

    def at(self, sigma: float):
        if self.jet is not None:
            return self.jet(sigma)
        out = self.jets(np.array([float(sigma)]))
        return tuple((float(v[0][0]), float(v[1][0])) for v in out)


# -- the pose on the curves (vectorised; floats work too) ---------------------------------------


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


class Branch:
    """Continuous 2 pi branch of the rolling angle, fixed on a grid from its start."""

    def __init__(self, curves: CurvePair, points: int = REALIZATION_BRANCH_POINTS):
        s = np.linspace(*curves.span, points)
        _b, b1, _b2, _r, r1, _r2 = curves.jets(s)
        raw = np.arctan2(_cross(r1, b1), _dot(r1, b1))
        self.grid, self.reference = s, np.unwrap(raw)

    def __call__(self, sigma, raw):
        ref = np.interp(sigma, self.grid, self.reference)
        return raw + 2 * np.pi * np.round((ref - raw) / (2 * np.pi))


def contact_state(reaction, b1, **state) -> dict:
    """What a body rolling on the fixed centrode reports at one instant: ``state`` (its pose,
    speeds, residuals and energy) with the track's ``reaction`` and its parts along the
    tangent ``b1`` of the fixed centrode, ``F_T``, and along its normal, ``F_N``, and the base
    point's speed ``|b1|``."""
    Rx, Ry = reaction
    speed_b = np.sqrt(_dot(b1, b1))
    return {
        **state,
        "reaction": (Rx, Ry),
        "F_T": (Rx * b1[0] + Ry * b1[1]) / speed_b,
        "F_N": (Rx * b1[1] - Ry * b1[0]) / speed_b,
        "base_speed": speed_b,
    }


def pose(jet, sigma, branch: Branch):
    """Pose ``(C, phi)``, ``d = C - b`` and ``phi'`` from the curves' jets at ``sigma``
    (floats or arrays; see the module docstring)."""
    b, b1, b2, r, r1, r2 = jet
    phi = branch(sigma, np.arctan2(_cross(r1, b1), _dot(r1, b1)))
    c, s = np.cos(phi), np.sin(phi)
    d = (-(c * r[0] - s * r[1]), -(s * r[0] + c * r[1]))  # -Rot(phi) r
    C = (b[0] + d[0], b[1] + d[1])
    dphi = _cross(b1, b2) / _dot(b1, b1) - _cross(r1, r2) / _dot(r1, r1)
    return C, phi, d, dphi
