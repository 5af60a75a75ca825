"""Why a continuation stalled: the end of the extremal family, an input below the resolution
of its boundary condition, or a numerical failure.

When :func:`~.continuation.continue_to` cannot take another step, the last converged extremal
and the path that led to it show whether the family of singular extremals *ends* there, a
property of the problem, not of the solver. Each case is recognised by a measured quantity of
the last extremal, in this order; anything else is a numerical failure and keeps the solver's
diagnostic alone.

The points' mass runs out (no motion)
    ``t_f`` has grown to ``m0/k`` (within :data:`MASS_END_FRACTION`): the extremal at a lower
    energy would need the points after their mass is spent (eq. 1).
The energy is below the resolution of eq. (12) (numerical, explained)
    ``E(0)`` is a sum of terms as large as the kinetic energy met along the motion; where their
    round-off (``eps`` times the largest, times :data:`RESOLUTION_MARGIN`) reaches
    ``RESIDUAL_TOL E0``, the energy residual cannot be met (at the paper's parameters below
    ~1e-4 J, where the kinetic energy along the motion still reaches ~85 J).
The length scale is below the resolution of eq. (13) (numerical, explained)
    Likewise the final position is matched to ``RESIDUAL_TOL a`` (residuals in units of
    ``a``) against the round-off of positions as large as the centre's largest excursion.
The disk stops turning (no motion of the model)
    ``min |p3| / max |p3|`` along the extremal is below :data:`TURN_END_RATIO`: the singular
    extremals need ``dq3/dt != 0`` throughout (the zero-power control (15) divides by it, as
    do eqs. 30-38), so the family ends where the rotation would stop.
The family folds (no extremal of the family)
    Near a fold (a turning point of the family in E0, where the shooting Jacobian is
    singular) the tangent grows as ``|dz/d ln E0| ~ 1/sqrt(|E0 - E_fold|)``, so
    ``|z|^2 / |dz/d ln E0|^2`` is linear in E0 and vanishes at ``E_fold``. A fold is
    recognised when the last :data:`FOLD_POINTS` extremals of the path show that law: the
    tangent at least :data:`FOLD_TANGENT` times ``|z|``, the slopes of that quantity between
    consecutive points equal to within :data:`FOLD_SLOPE_TOL`, and the extrapolated
    ``E_fold`` within the last step. No extremal of the family continues past ``E_fold``.
"""

from __future__ import annotations

import sys
from typing import NamedTuple

import numpy as np

from ..core import tolerances as tol
from .continuation import ContinuationStall
from .result import PHYSICALLY_INFEASIBLE
from .shooting import ShootingMap

#: A stall with the last extremal's t_f within this fraction of m0/k is the mass running out:
#: the continuation stalls when the predicted t_f crosses m0/k, i.e. within ~1e-4 of it (the
#: step after CONTINUATION_MAX_FAILURES halvings); the random parameter sets of
#: tests/test_cold_start.py stall at 1.0000.
MASS_END_FRACTION = 1e-3

#: An input is below the resolution of its condition when eps S times this margin exceeds the
#: tolerance it must be met to (S the size of the terms whose round-off accumulates over the
#: ~30-300 steps of the integration). Measured at the paper's parameters: the energy residual
#: stalls at E0 = 9e-5 J, where eps S = 2.2 RESIDUAL_TOL E0 (S = 85 J of kinetic energy), and
#: 1e-3 J (0.19) solves; the position residual stalls at a = 1e-6 m (eps S = 0.39 RESIDUAL_TOL
#: a, S = 0.18 m) and a = 1e-4 m (0.004) solves.
RESOLUTION_MARGIN = 4.0

#: A stall with min |p3| below this fraction of max |p3| along the extremal is the rotation
#: stopping: those of the property test stall at 1e-8 ... 6e-3 (the integration needs ever
#: more steps as |p3| falls, until its step limit), the other stalls above 0.05.
TURN_END_RATIO = 1e-2

#: A fold: the last FOLD_POINTS extremals follow |z|^2/|dz/d ln E0|^2 = c (E0 - E_fold) with
#: slopes between consecutive points equal to within FOLD_SLOPE_TOL (relative; measured 2-15 %
#: on the folds of the property test), the tangent at least FOLD_TANGENT |z| (regular
#: extremals have |dz/d ln E0| <= ~|z|; the folds of the property test stall at 20-500 |z|).
FOLD_POINTS = 3
FOLD_SLOPE_TOL = 0.3
FOLD_TANGENT = 10.0

#: Samples of the last extremal on which |p3|, the excursion and the energies are measured.
DIAGNOSIS_POINTS = 2001

#: Status of a stall that is a numerical failure (that of :class:`~.result.ShootingResult`).
INTEGRATION_FAILED = 3


class Diagnosis(NamedTuple):
    """``status`` of the failed result and its ``message``."""

    status: int
    message: str


def diagnose(shooting: ShootingMap, stall: ContinuationStall) -> Diagnosis:
    """Why ``stall`` stopped (see the module docstring): status 4 with the physical reason
    where the family of extremals ends, else status 3 with the solver's diagnostic (preceded
    by the input that is below the resolution of its condition, where one is)."""
    params = shooting.params
    last, start = stall.last, stall.path[0]
    where = (
        f"no motion at E0 = {stall.target:g} J: following the extremal from {start.E0:.6g} J "
        f"towards it"
    )
    tau = params.mass_depletion_time
    if last.tf >= (1 - MASS_END_FRACTION) * tau:
        point = getattr(params, "depleted_point", None)
        if point is None:  # the paper's disk: both points run out at m0/k
            message = (
                f"{where}, its t_f grows to m0/k = {tau:.6g} s, when the points' mass m0 - k t "
                f"runs out, at E0 = {last.E0:.6g} J: beyond, the extremal would need the "
                f"points after their mass is spent"
            )
        else:
            message = (
                f"{where}, its t_f grows to {tau:.6g} s at E0 = {last.E0:.6g} J: point "
                f"{point}'s mass runs out at t = {tau:.6g} s, and beyond, the extremal would "
                f"need the point after its mass is spent"
            )
        return Diagnosis(PHYSICALLY_INFEASIBLE, message)
    shooting.trajectory(last, DIAGNOSIS_POINTS)
    y = last.y
    unresolved = resolution(shooting, last, stall.target)
    if unresolved:
        return Diagnosis(INTEGRATION_FAILED, f"{unresolved} ({stall})")
    p3 = np.abs(y[6])
    i = int(np.argmin(p3))
    if p3[i] < TURN_END_RATIO * p3.max():
        return Diagnosis(
            PHYSICALLY_INFEASIBLE,
            f"{where}, the disk stops turning at E0 = {last.E0:.6g} J: |dq3/dt| falls to "
            f"{p3[i]:.3g} rad/s at t = {last.t[i]:.6g} s ({p3[i] / p3.max():.1e} of its "
            f"largest), and the extremals need dq3/dt != 0 (the control (15) divides by it)",
        )
    fold = fold_energy(shooting, stall.path)
    if fold is not None:
        side = "lower" if stall.target < last.E0 else "higher"
        return Diagnosis(
            PHYSICALLY_INFEASIBLE,
            f"{where}, the family of extremals folds at E0 = {fold:.6g} J (|dz/dE0| grows "
            f"as 1/sqrt(|E0 - {fold:.6g} J|): the shooting Jacobian becomes singular there), "
            f"so no extremal of this family reaches {side} energies",
        )
    return Diagnosis(INTEGRATION_FAILED, str(stall))


def resolution(shooting: ShootingMap, last, target: float) -> str | None:
    """Which input of the stalled continuation is below the resolution of its boundary
    condition (E0 of eq. 12, or a of eq. 13), in words; ``None`` if neither is."""
    params, compiled, y = shooting.params, shooting.compiled, last.y
    eps = sys.float_info.epsilon
    still = y.copy()
    still[1] = 0.0  # no height: the kinetic energy (4) alone
    kinetic = float(np.max(compiled.vector.energy(still, params.physical)))
    if RESOLUTION_MARGIN * eps * kinetic > tol.RESIDUAL_TOL * last.E0:
        return (
            f"E0 = {target:g} J is below the resolution of the energy condition (12): at "
            f"E0 = {last.E0:.3g} J it must be met to RESIDUAL_TOL E0 = "
            f"{tol.RESIDUAL_TOL * last.E0:.2g} J, but E(0) is a sum of terms up to the "
            f"{kinetic:.3g} J of kinetic energy along the motion, whose round-off is "
            f"~{eps * kinetic:.2g} J"
        )
    excursion = float(np.max(np.abs(y[:2])))
    if RESOLUTION_MARGIN * eps * excursion > tol.RESIDUAL_TOL * params.a:
        return (
            f"degenerate length scale: params.a = {params.a:g} m, so the final position "
            f"(13) must be met to RESIDUAL_TOL a = {tol.RESIDUAL_TOL * params.a:.3g} m, but "
            f"the centre moves up to {excursion:.3g} m away, whose round-off is "
            f"~{eps * excursion:.2g} m"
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
