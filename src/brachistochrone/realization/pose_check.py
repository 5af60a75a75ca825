r"""The curves of a solved extremal checked on their own: the pose rebuilt from the two curves
alone against the extremal's ``(q1, q2, q3)(sigma)``, the no-slip condition (equal speeds and
arc lengths), eq. (44)'s normal reaction on the extremal (step 2 of :func:`.realize.realize`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..postprocess.brent import refined_minima
from ..postprocess.kinematics import reactions
from .extremal_centrodes import broadcast_rows
from .rolled_motion import REALIZATION_MINIMUM_PROMINENCE, REALIZATION_SHARP_XTOL, merged
from .rolling import Branch, CurvePair, pose

#: Samples of the curves, uniform in sigma, on which the rebuilt pose and the no-slip conditions
#: are validated (the local minima of F_N and of the base speed refined and inserted).
REALIZATION_VALIDATION_POINTS = 4001


@dataclass(frozen=True)
class PoseCheck:
    """The extremal's curves checked on a grid uniform in ``sigma`` (:func:`check_pose`).

    Attributes
    ----------
    max_position_error_m, max_angle_error_rad : float
        The pose rebuilt from the two curves alone against the extremal's ``(q1, q2)`` and
        ``q3`` [m, rad].
    max_speed_mismatch : float
        ``max ||b'| - |r'||``: rolling without slipping needs equal speeds [m/s].
    arc_length_fixed_m, arc_length_moving_m : float
        Arc lengths of the fixed and the moving centrode [m] (equal without slipping).
    base_speed_min, sigma_base_speed_min : float
        The least speed ``|b'|`` of the contact along the track and where (a near-cusp).
    min_F_N_extremal, sigma_min_F_N_extremal : float
        The least normal reaction of eq. (44) on the extremal [N] and where.
    """

    max_position_error_m: float
    max_angle_error_rad: float
    max_speed_mismatch: float
    arc_length_fixed_m: float
    arc_length_moving_m: float
    base_speed_min: float
    sigma_base_speed_min: float
    min_F_N_extremal: float
    sigma_min_F_N_extremal: float

    @property
    def arc_length_slip_m(self) -> float:
        """Difference of the two arc lengths [m]."""
        return abs(self.arc_length_fixed_m - self.arc_length_moving_m)


def extremal_reactions(y, compiled, params):
    """Eq. (44)'s ``(F_T, F_N)`` and the control force ``(u1, u2)`` of the extremal at its
    states ``y`` (shape ``(9, n)``)."""
    par = params.physical
    u = compiled.along("control", y, par)
    F_T, F_N = reactions(y, broadcast_rows(compiled.vector.rhs(0.0, y, par), y[0]), u)
    return F_T, F_N, u


def check_pose(curves: CurvePair, branch: Branch, result, compiled, params) -> PoseCheck:
    """The pose rebuilt from the curves against the extremal's, the no-slip conditions, eq. (44).

    On a grid uniform in sigma with the local minima of the base speed and of eq. (44)'s
    ``F_N`` refined (by Brent, on the scalar paths) and inserted.
    """
    par = params.physical
    s = np.linspace(*curves.span, REALIZATION_VALIDATION_POINTS)

    def base_speed(x):
        return math.hypot(*curves.at(float(x))[1])

    def normal(x):  # eq. (44)'s F_N on the extremal at one time
        y = result.sol(float(x)).tolist()
        dy = compiled.scalar.rhs(0.0, y, par)
        return float(reactions(y, dy, compiled.scalar.control(y, par))[1])

    speed = np.hypot(*curves.jets(s)[1])
    F_N = extremal_reactions(result.sol(s), compiled, params)[1]
    minima = refined_minima(
        base_speed, s, speed, REALIZATION_SHARP_XTOL, REALIZATION_MINIMUM_PROMINENCE
    )
    minima += refined_minima(normal, s, F_N, REALIZATION_SHARP_XTOL, REALIZATION_MINIMUM_PROMINENCE)
    s = merged(s, [x for x, _v in minima])
    jets = curves.jets(s)
    C, phi, _d, _dphi = pose(jets, s, branch)
    y = result.sol(s)
    F_N = extremal_reactions(y, compiled, params)[1]
    speed_b, speed_r = np.hypot(*jets[1]), np.hypot(*jets[4])
    i, j = int(np.argmin(speed_b)), int(np.argmin(F_N))
    return PoseCheck(
        max_position_error_m=float(np.max(np.hypot(C[0] - y[0], C[1] - y[1]))),
        max_angle_error_rad=float(np.max(np.abs(phi - y[2]))),
        max_speed_mismatch=float(np.max(np.abs(speed_b - speed_r))),
        arc_length_fixed_m=float(np.trapezoid(speed_b, s)),
        arc_length_moving_m=float(np.trapezoid(speed_r, s)),
        base_speed_min=float(speed_b[i]),
        sigma_base_speed_min=float(s[i]),
        min_F_N_extremal=float(F_N[j]),
        sigma_min_F_N_extremal=float(s[j]),
    )
