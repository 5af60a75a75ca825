"""The paper's disk written by hand: the one test fixture of the rolling's hand-written body.

The realization rolls the described body, its rolling terms generated from
``config/systems/paper.yaml`` (:mod:`brachistochrone.symbolic.rolling_code`); this is the same
body typed in (eq. 4: ``W = M + 2 m``, ``m = m0 - k t``, inertia ``W R^2``; eq. 18's thrust
read consistently), rolled by the hand-written :class:`~brachistochrone.realization.rolling.Body`,
against which the generated path is checked.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from brachistochrone.core.description import load
from brachistochrone.realization.rolling import Body

#: The description of the paper's system.
PAPER_SYSTEM = Path(__file__).resolve().parents[1] / "config" / "systems" / "paper.yaml"


@dataclass(frozen=True)
class Eq18Thrust:
    """Thrust of the particles expelled from A and B (eqs. 2, 10, 18 read consistently).

    Each point loses mass at ``k`` with relative velocity ``-v_r lambda`` (A, at ``C - R
    lambda``) and ``-v_r mu`` (B, at ``C + R lambda``), so the reactive forces are
    ``k v_r lambda`` and ``k v_r mu``: the force ``k v_r (cos phi - sin phi, cos phi + sin phi)``
    and, about C, only B's, ``R lambda x k v_r mu = k v_r R``.
    """

    k: float
    v_r: float
    R: float

    def __call__(self, t, phi):
        """``(F_x, F_y, M_C)`` [N, N, N m] at times ``t`` and angles ``phi``."""
        c, s = np.cos(phi), np.sin(phi)
        kv = self.k * self.v_r
        return kv * (c - s), kv * (c + s), kv * self.R + 0.0 * c


def disk_body(params) -> Body:
    """The paper's disk of eq. (4) by hand: ``W = M + 2 m(t)``, inertia ``W R^2``, eq. (18)."""
    return Body(
        mass0=params.M + 2 * params.m0,
        mass_rate=-2 * params.k,
        gyration_radius=params.R,
        g=params.g,
        thrust=Eq18Thrust(params.k, params.v_r, params.R),
    )


def paper_body():
    """The generated rolling of the body of ``config/systems/paper.yaml``."""
    from brachistochrone.symbolic.rolling_code import compile_body

    return compile_body(load(PAPER_SYSTEM))
