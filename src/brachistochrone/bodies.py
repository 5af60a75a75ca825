r"""Positions of the disk centre C and of the variable-mass rim points A and B (Fig. 1).

With ``lambda = (cos q3, sin q3)`` and ``mu = (-sin q3, cos q3)`` the unit vectors of the moving
frame ``C xi eta`` (``C xi`` along the direction AB),

.. math:: \vec r_C = (q^1, q^2), \qquad \vec r_B = \vec r_C + R\,\vec\lambda, \qquad
          \vec r_A = \vec r_C - R\,\vec\lambda .

Why these positions. A and B lie on the rim and the axis ``C xi`` through the centre has the
direction AB, so they are diametrically opposite, A behind C and B ahead of it along ``xi``
(which also puts the mass centre at C, as the kinetic energy (4) without cross terms requires).
Their expelled particles have relative velocities ``-v_r lambda`` (A) and ``-v_r mu`` (B), eq. (2).
The reactive part of the generalized forces (10), ``mdot v_rel . dr/dq``, then is

* for ``q1, q2``: ``mdot v_r (sin q3 - cos q3)`` and ``-mdot v_r (sin q3 + cos q3)``, whatever
  the rim positions, as in eq. (18);
* for ``q3``: ``dr_B/dq3 = R mu`` gives ``-mdot v_r R`` from B, and ``dr_A/dq3 = -R mu`` is
  orthogonal to ``-v_r lambda`` so A's thrust (radial, through C) has no moment. This is the
  thrust moment ``-mdot v_r R`` of eq. (18) (printed divided by ``R^2``). With B at
  ``C - R lambda`` instead the moment would change sign, so only ``B = C + R lambda`` fits.

The terms ``mdot v . dr/dq`` of eq. (10) cancel against ``-a^{i delta} adot_ij qdot^j`` of eq. (7)
for these positions (verified symbolically in the tests).
"""

from __future__ import annotations

import numpy as np


def rim_points(y, R: float) -> dict:
    """Fixed-frame positions of C, A and B on states ``y`` (shape ``(9, n)`` or ``(9,)``).

    Returns a dict ``{"C": (x, y), "A": (x, y), "B": (x, y)}`` of arrays [m].
    """
    q1, q2, q3 = y[0], y[1], y[2]
    c, s = np.cos(q3), np.sin(q3)
    return {
        "C": (q1, q2),
        "A": (q1 - R * c, q2 - R * s),
        "B": (q1 + R * c, q2 + R * s),
    }
