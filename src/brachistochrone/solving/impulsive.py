"""The limit of impulsive initial controls: how short t_f gets if p(0) may jump at t = 0+.

Used by the audit of the direct method on the printed model, whose controls can exchange spin
for translation (they conserve ``|p|^2``, not the energy of eq. 12).
"""

from __future__ import annotations

import numpy as np

from ..core.params import Params
from ..core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ..numeric.compiled import CompiledModel
from .result import SolveError
from .shooting import ShootingMap

#: Limit of impulsive initial controls: continuation in the target level K in this many steps
#: (each a Powell hybrid root solve to IMPULSIVE_XTOL relative, accepted when every residual is
#: at or below IMPULSIVE_RESIDUAL_TOL, a decade above the shooting's RESIDUAL_TOL since the
#: hybrid method's own forward-difference Jacobian is used, whichever backend integrates: the
#: native and the scipy backend give the same limit to 2e-16 s at 10, 60 and 150 J).
IMPULSIVE_STEPS = 8
IMPULSIVE_XTOL = 1e-13
IMPULSIVE_RESIDUAL_TOL = 1e-9


def impulsive_infimum(
    E0: float,
    params: Params,
    compiled: CompiledModel,
    z_start,
    weight: float,
    steps: int = IMPULSIVE_STEPS,
    solver: SolverSetting = DEFAULT_SOLVER,
) -> float:
    """``t_f`` when an impulsive control at ``t = 0+`` may first turn ``p`` on its level set of K.

    With unbounded controls the initial velocity can be turned instantly along the level set of
    ``K`` (weight ``c``, from ``symbolic.export.invariant_weight``) through ``p(0)``, so the
    infimum over ``E(p(0)) = E0`` starts from the largest ``K`` on that energy ellipsoid, ``K* =
    E0 max(1, c / R^2)``. On a level set of ``K`` the singular surface gives ``v || dK/dp``,
    which is transversality there, so the limit is the extremal shot to ``q(0) = 0``, ``K(p(0))
    = K*``: reached here by continuation in the target ``K`` from the extremal ``z_start =
    (p(t_f), t_f)`` of E0, every shot with the setting ``solver`` (the run's).
    Where ``c = R^2`` (controls conserve E) it is the extremal itself.
    """
    from scipy.optimize import root

    c = weight
    ratio = max(1.0, c / params.R**2)
    if ratio == 1.0:
        return float(z_start[3])
    shooter = ShootingMap.of(params, compiled, solver)
    W0 = params.initial_mass

    def start_state(z):
        return shooter.integrate(z).y[:, -1]

    def K(y):
        return W0 * (y[4] ** 2 + y[5] ** 2 + c * y[6] ** 2) / 2 + W0 * params.gravity * y[1]

    z = np.asarray(z_start, dtype=float)
    K_first = K(start_state(z))
    for target in np.linspace(K_first, ratio * E0, steps + 1)[1:]:

        def residual(zz, target=target):
            y = start_state(zz)
            return [y[0] / params.a, y[1] / params.a, y[2], (K(y) - target) / target]

        out = root(residual, z, method="hybr", options={"xtol": IMPULSIVE_XTOL})
        if not out.success or max(abs(v) for v in out.fun) > IMPULSIVE_RESIDUAL_TOL:
            raise SolveError(f"impulsive infimum at E0 = {E0!r} J: {out.message}")
        z = out.x
    return float(z[3])
