r"""Kinematics of the body: the paths of its points, the centrodes (eqs. 42-43), the reactions
(eq. 44).

All functions are vectorised over trajectories: ``y`` has shape ``(9, n)`` (or ``(9,)``) and
``ydot`` is the matching right-hand side.

The body's points
-----------------
With ``lambda = (cos q3, sin q3)`` and ``mu = (-sin q3, cos q3)`` the unit vectors of the moving
frame ``C xi eta``, a point at ``(xi, eta)`` of the body frame is at
``r_C + xi lambda + eta mu`` (:func:`point_paths`). Where the points are is the description's
(``config/systems/*.yaml``); the paper's A and B, and why they must be where ``paper.yaml``
puts them, are in that file.

Centrodes
---------
The instantaneous centre of zero velocity of the disk is where ``v_C + omega x r = 0``; with
``omega = p3`` it lies at ``C + (-p2, p1) / p3``. Traced in the fixed frame it is the fixed
centrode (base, eq. 42); in the body frame ``C xi eta`` the moving centrode (roulette, eq. 43).

Reactions
---------
Realizing the motion by rolling of the moving centrode on the fixed one makes the controls
``u = (u1, u2)`` the force of the constraint on the disk at the instantaneous centre. Resolved
along the tangent of the base (unit vector ``v_b / |v_b|``) and its normal (tangent turned by
-90 degrees, as in eq. 44) it gives ``F_T`` and ``F_N``; rolling without slipping needs a
friction coefficient of at least ``|F_T| / F_N`` while ``F_N > 0`` (unilateral constraint).
"""

from __future__ import annotations

import numpy as np


def point_paths(y, points) -> dict:
    """Fixed-frame positions of C and of each body point on states ``y`` (shape ``(9, n)`` or
    ``(9,)``): ``points`` are ``(name, xi, eta)`` in the body frame ``C xi eta`` [m] (a
    description's points, :func:`brachistochrone.core.system.body_points`).

    Returns a dict ``{"C": (x, y), name: (x, y), ...}`` of arrays [m]. A coordinate that is 0
    adds no term, so a point on an axis (the paper's A and B) is ``C -/+ R (cos, sin)`` to
    the last bit.
    """
    q1, q2, q3 = y[0], y[1], y[2]
    c, s = np.cos(q3), np.sin(q3)
    found = {"C": (q1, q2)}
    for name, xi, eta in points:
        x, z = q1, q2
        if xi != 0:
            x, z = x + xi * c, z + xi * s
        if eta != 0:
            x, z = x - eta * s, z + eta * c
        found[name] = (x, z)
    return found


def fixed_centrode(y):
    """Base ``(x_b, y_b)`` of eq. (42)."""
    q1, q2, p1, p2, p3 = y[0], y[1], y[4], y[5], y[6]
    return q1 - p2 / p3, q2 + p1 / p3


def moving_centrode(y):
    """Roulette ``(xi_r, eta_r)`` of eq. (43), in the body frame."""
    q3, p1, p2, p3 = y[2], y[4], y[5], y[6]
    s, c = np.sin(q3), np.cos(q3)
    return (p1 * s - p2 * c) / p3, (p1 * c + p2 * s) / p3


def fixed_centrode_velocity(y, ydot):
    """Time derivative ``(x_b', y_b')`` of eq. (42) along the motion."""
    p1, p2, p3 = y[4], y[5], y[6]
    p1dot, p2dot, p3dot = ydot[4], ydot[5], ydot[6]
    xb_dot = p1 - (p2dot * p3 - p2 * p3dot) / p3**2
    yb_dot = p2 + (p1dot * p3 - p1 * p3dot) / p3**2
    return xb_dot, yb_dot


def body_to_fixed(y, xi, eta):
    """Fixed-frame position of the body point ``(xi, eta)`` of frame ``C xi eta``."""
    q1, q2, q3 = y[0], y[1], y[2]
    s, c = np.sin(q3), np.cos(q3)
    return q1 + xi * c - eta * s, q2 + xi * s + eta * c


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
