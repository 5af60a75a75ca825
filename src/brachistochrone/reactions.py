"""Constraint reactions of the fixed centrode (eq. 44) and the friction they need.

Realizing the motion by rolling of the moving centrode on the fixed one makes the controls
``u = (u1, u2)`` the force of the constraint on the disk at the instantaneous centre. Resolved
along the tangent of the base (unit vector ``v_b / |v_b|``) and its normal (tangent turned by
-90 degrees, as in eq. 44) it gives ``F_T`` and ``F_N``; rolling without slipping needs a
friction coefficient of at least ``|F_T| / F_N`` while ``F_N > 0`` (unilateral constraint).
"""

from __future__ import annotations

import numpy as np

from .centrodes import fixed_centrode_velocity


def reactions(y, ydot, u):
    """Tangential and normal reactions ``(F_T, F_N)`` of eq. (44) [N]."""
    xb_dot, yb_dot = fixed_centrode_velocity(y, ydot)
    speed = np.hypot(xb_dot, yb_dot)
    u1, u2 = u
    return (u1 * xb_dot + u2 * yb_dot) / speed, (u1 * yb_dot - u2 * xb_dot) / speed


def friction_coefficient(F_T, F_N):
    """Coefficient ``|F_T| / F_N`` needed for rolling without slipping (inf where F_N <= 0)."""
    F_T, F_N = np.asarray(F_T, dtype=float), np.asarray(F_N, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(F_N > 0, np.abs(F_T) / F_N, np.inf)
