"""Why a continuation stalled: the end of the extremal family, or a numerical failure.

When :func:`~.continuation.continue_to` cannot take another step, the last converged extremal
and the path that led to it show whether the family of singular extremals *ends* there, which
is a property of the problem, not of the solver. Four ends are recognised, each by a measured
quantity of the last extremal; anything else is a numerical failure and keeps the solver's
diagnostic.

The points' mass runs out
    ``t_f`` has grown to ``m0/k`` (within :data:`MASS_END_FRACTION`): the extremal at a lower
    energy would need the points after their mass is spent (eq. 1).
The disk stops turning
    ``min |p3| / max |p3|`` along the extremal is below :data:`TURN_END_RATIO`: the singular
    extremals need ``dq3/dt != 0`` throughout (the zero-power control (15) divides by it, as
    do eqs. 30-38), so the family ends where the rotation would stop.
The family folds
    Near a fold (a turning point of the family in E0, where the shooting Jacobian is
    singular) the tangent grows as ``|dz/d ln E0| ~ 1/sqrt(|E0 - E_fold|)``, so
    ``|z|^2 / |dz/d ln E0|^2`` is linear in E0 and vanishes at ``E_fold``. A fold is
    recognised when the last :data:`FOLD_POINTS` extremals of the path show that law: the
    tangent at least :data:`FOLD_TANGENT` times ``|z|``, the slopes of that quantity between
    consecutive points equal to within :data:`FOLD_SLOPE_TOL`, and the extrapolated
    ``E_fold`` within the last step. No extremal of the family continues past ``E_fold``.
The length scale is degenerate
    The centre's largest excursion times the double-precision epsilon is within a factor
    :data:`RESOLUTION_MARGIN` of ``RESIDUAL_TOL a``, the precision to which the final position
    must be met (residuals in units of ``a``): round-off alone decides the residual.
"""

from __future__ import annotations

import sys

import numpy as np

from ..core import tolerances as tol
from .continuation import ContinuationStall
from .shooting import ShootingMap

#: A stall with the last extremal's t_f within this fraction of m0/k is the mass running out:
#: the continuation stalls when the predicted t_f crosses m0/k, i.e. within ~1e-6 of it (the
#: smallest step); the random parameter sets of tests/test_cold_start.py stall at 1.0000.
MASS_END_FRACTION = 1e-3

#: A stall with min |p3| below this fraction of max |p3| along the extremal is the rotation
#: stopping: those of the property test stall at 1e-9 ... 5e-3 (the integration needs ever
#: more steps as |p3| falls, until its step limit), all others above 0.03.
TURN_END_RATIO = 1e-2

#: A fold: the last FOLD_POINTS extremals follow |z|^2/|dz/d ln E0|^2 = c (E0 - E_fold) with
#: slopes between consecutive points equal to within FOLD_SLOPE_TOL (relative; measured 2-15 %
#: on the folds of the property test), the tangent at least FOLD_TANGENT |z| (regular
#: extremals have |dz/d ln E0| <= ~|z|; the folds of the property test stall at 20-500 |z|).
FOLD_POINTS = 3
FOLD_SLOPE_TOL = 0.3
FOLD_TANGENT = 10.0

#: A stall where eps times the centre's largest excursion [m] is within this factor of
#: RESIDUAL_TOL a is a degenerate length scale (round-off of the positions accumulates over
#: the ~30-300 steps of the integration).
RESOLUTION_MARGIN = 10.0

#: Samples of the last extremal on which |p3| and the excursion are measured.
DIAGNOSIS_POINTS = 2001


def physical_end(shooting: ShootingMap, stall: ContinuationStall) -> str | None:
    """The sentence saying why the family of extremals ends where ``stall`` stopped, or
    ``None`` when it is a numerical failure (see the module docstring)."""
    params = shooting.params
    last, start = stall.last, stall.path[0]
    where = (
        f"no motion at E0 = {stall.target:g} J: following the extremal from {start.E0:.6g} J "
        f"towards it"
    )
    tau = params.mass_depletion_time
    if last.tf >= (1 - MASS_END_FRACTION) * tau:
        return (
            f"{where}, its t_f grows to m0/k = {tau:.6g} s, when the points' mass m0 - k t "
            f"runs out, at E0 = {last.E0:.6g} J; a lower energy needs a longer motion"
        )
    shooting.trajectory(last, DIAGNOSIS_POINTS)
    p3 = np.abs(last.y[6])
    i = int(np.argmin(p3))
    if p3[i] < TURN_END_RATIO * p3.max():
        return (
            f"{where}, the disk stops turning at E0 = {last.E0:.6g} J: |dq3/dt| falls to "
            f"{p3[i]:.3g} rad/s at t = {last.t[i]:.6g} s ({p3[i] / p3.max():.1e} of its "
            f"largest), and the extremals need dq3/dt != 0 (the control (15) divides by it)"
        )
    fold = fold_energy(shooting, stall.path)
    if fold is not None:
        side = "lower" if stall.target < last.E0 else "higher"
        return (
            f"{where}, the family of extremals folds at E0 = {fold:.6g} J (|dz/dE0| grows "
            f"as 1/sqrt(|E0 - {fold:.6g} J|): the shooting Jacobian becomes singular there), "
            f"so no extremal of this family reaches {side} energies"
        )
    excursion = float(np.max(np.abs(last.y[:2])))
    roundoff = sys.float_info.epsilon * excursion
    if RESOLUTION_MARGIN * roundoff > tol.RESIDUAL_TOL * params.a:
        return (
            f"degenerate length scale: params.a = {params.a:g} m, so the final position must "
            f"be met to RESIDUAL_TOL a = {tol.RESIDUAL_TOL * params.a:.3g} m, while the "
            f"round-off of the positions along the motion (excursion {excursion:.3g} m) is "
            f"~{roundoff:.2g} m ({stall})"
        )
    return None


def fold_energy(shooting: ShootingMap, path: list) -> float | None:
    """``E_fold`` [J] if the end of ``path`` follows the square-root law of a fold (see the
    module docstring), else ``None``."""
    if len(path) < FOLD_POINTS:
        return None
    ends = path[-FOLD_POINTS:]
    E = np.array([r.E0 for r in ends])
    stretch = np.array(
        [np.linalg.norm(r.E0 * shooting.energy_tangent(r)) / np.linalg.norm(r.z) for r in ends]
    )
    if stretch[-1] < FOLD_TANGENT or np.any(np.diff(stretch) <= 0):
        return None
    law = stretch**-2.0
    slopes = np.diff(law) / np.diff(E)
    if np.ptp(slopes) > FOLD_SLOPE_TOL * np.min(np.abs(slopes)):
        return None
    fold = float(E[-1] - law[-1] / slopes[-1])
    if abs(fold - E[-1]) > abs(E[-1] - E[-2]):
        return None
    return fold
