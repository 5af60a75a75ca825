"""Fixed and moving centrodes of the disk (eqs. 42-43) and the velocity of the contact point.

The instantaneous centre of zero velocity of the disk is where ``v_C + omega x r = 0``; with
``omega = p3`` it lies at ``C + (-p2, p1) / p3``. Traced in the fixed frame it is the fixed
centrode (base, eq. 42); in the body frame ``C xi eta`` the moving centrode (roulette, eq. 43).
All functions are vectorised over trajectories: ``y`` has shape ``(9, n)`` (or ``(9,)``) and
``ydot`` is the matching right-hand side.
"""

from __future__ import annotations

import numpy as np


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
