"""Parameters of the example: eq. (40), boundary conditions (12)-(13), model variant."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

#: Model variants (see :mod:`brachistochrone.symbolic.model`).
MODELS = ("as_printed", "consistent")

#: Physical parameters, in the order the generated code receives them (eq. 40).
PARAM_NAMES = ("M", "m0", "k", "v_r", "R", "g")


@dataclass(frozen=True)
class Params:
    """Physical parameters (eq. 40) and boundary conditions (eqs. 12-13).

    Attributes
    ----------
    M : float
        Disk mass [kg].
    m0 : float
        Initial mass of each of the points A and B [kg] (eq. 1).
    k : float
        Mass rate of each point [kg/s] (eq. 1; eq. 40 prints "1/s").
    v_r : float
        Relative speed of the expelled particles [m/s] (eq. 2).
    R : float
        Disk radius [m].
    g : float
        Gravitational acceleration [m/s^2].
    a : float
        Length scale of the final position [m] (eq. 13).
    q1_final_over_a, q2_final, q3_final_over_pi : float
        Final position ``q1 = 0.7 a``, ``q2 = 0``, ``q3 = pi/2`` (eq. 13).
    model : str
        Model variant, one of :data:`MODELS`.
    """

    M: float = 20.0
    m0: float = 10.0
    k: float = 0.4
    v_r: float = 10.0
    R: float = 0.5
    g: float = 9.80665
    a: float = 1.0
    q1_final_over_a: float = 0.7
    q2_final: float = 0.0
    q3_final_over_pi: float = 0.5
    model: str = "as_printed"

    def __post_init__(self):
        if self.model not in MODELS:
            raise ValueError(f"model: {self.model!r} is not one of {', '.join(MODELS)}")

    @property
    def physical(self) -> tuple:
        """Parameters in the order of :data:`PARAM_NAMES`."""
        return (self.M, self.m0, self.k, self.v_r, self.R, self.g)

    @property
    def q_final(self) -> tuple:
        """Final position ``(q1, q2, q3)`` of eq. (13)."""
        return (self.q1_final_over_a * self.a, self.q2_final, self.q3_final_over_pi * math.pi)

    @property
    def mass_depletion_time(self) -> float:
        """Time at which the points' mass m0 - k t reaches zero [s] (inf if k = 0)."""
        return math.inf if self.k == 0 else self.m0 / self.k

    def as_dict(self) -> dict:
        return asdict(self)


def from_sections(model: str, physical: dict, boundary: dict) -> Params:
    """:class:`Params` from the ``model``, ``params`` and ``boundary`` sections of a config."""
    return Params(model=model, **physical, **boundary)
