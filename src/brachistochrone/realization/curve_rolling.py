r"""Rolling any pair of curves with scipy's ``solve_ivp`` (DOP853): the reference integration.

The equation is that of :mod:`.rolling`, integrated in ``(sigma, u, w)`` on curves given in
Python (:class:`~.rolling.CurvePair`), with the arrival and the stall as terminal events; the
outcome (detachment, sharp minima) is read off by :func:`.rolled_motion.conclude`. The
extremal's centrodes also roll in C (:mod:`.extremal_rolling`), checked against this.
"""

from __future__ import annotations

import numpy as np

from .rolled_motion import (
    REALIZATION_ATOL,
    REALIZATION_RTOL,
    REALIZATION_TABLE_POINTS,
    RolledMotion,
    conclude,
    curve_trace,
    failed,
    horizon,
)
from .rolling import Branch, CurvePair


def roll(
    curves: CurvePair,
    body,
    sigma_dot0: float,
    t_max: float | None = None,
    *,
    rtol: float = REALIZATION_RTOL,
    atol: float = REALIZATION_ATOL,
    samples: int = REALIZATION_TABLE_POINTS,
) -> RolledMotion:
    r"""Roll ``body`` without slipping on ``curves`` from ``sigma_0`` at rate ``sigma_dot0``.

    Integrates ``sigma_dot = u / sqrt(G)``, ``u_dot = Q'^T F / (W sqrt(G))`` and the work
    ``w_dot = P_thrust + Wdot (u^2/2 + g y_C)`` (see the module docstring) with scipy's DOP853
    until ``sigma`` reaches ``sigma_1`` (arrived) or ``u`` falls to 0 (stalled); then locates
    the first ``F_N <= 0`` on the dense output (detached), refining sharp minima
    (:func:`.rolled_motion.conclude`).

    Parameters
    ----------
    curves : CurvePair
        Fixed and moving centrode and their derivatives.
    body : DescribedBody or Body
        What rolls: its ``motion_at`` and ``kinetic_speed`` (:mod:`.body_rolling`, or the
        hand-written body of ``tests/rolling_fixture.py``).
    sigma_dot0 : float
        Initial rate of the rolling parameter, > 0 [1/s per unit of sigma].
    t_max : float, optional
        Horizon [s]; default :func:`horizon`.
    rtol, atol : float
        Integration tolerances.
    samples : int
        Samples of the dense output on which ``F_N`` is scanned for its minima.

    Returns
    -------
    RolledMotion
    """
    from scipy.integrate import solve_ivp

    branch = Branch(curves)
    s0, s1 = (float(v) for v in curves.span)
    t_max = horizon(curves, body) if t_max is None else t_max
    if not sigma_dot0 > 0:
        return failed(f"sigma_dot0 = {sigma_dot0!r} is not positive", curves, body, branch)
    u0 = body.kinetic_speed(curves.at(s0), s0, branch, sigma_dot0)

    def rhs(t, state):
        sigma, u, _w = state
        m = body.motion_at(t, sigma, u, curves.at(sigma), branch)
        return [m["sigma_dot"], m["u_dot"], m["energy_rate"]]

    def arrive(t, state):
        return state[0] - s1

    def stall(t, state):
        return state[1]

    arrive.terminal = stall.terminal = True
    arrive.direction, stall.direction = 1.0, -1.0
    try:
        with np.errstate(divide="raise", invalid="raise", over="raise"):
            sol = solve_ivp(
                rhs,
                (0.0, t_max),
                [s0, u0, 0.0],
                method="DOP853",
                rtol=rtol,
                atol=atol,
                events=(arrive, stall),
                dense_output=True,
            )
    except (FloatingPointError, ZeroDivisionError, ValueError) as exc:
        return failed(f"arithmetic failure in the rolling equation ({exc})", curves, body, branch)
    if sol.status == -1:
        return failed(f"integration failed: {sol.message}", curves, body, branch, sol.nfev)
    if sol.t_events[0].size:
        t_end, status = float(sol.t_events[0][0]), 0
    elif sol.t_events[1].size:
        t_end, status = float(sol.t_events[1][0]), 1
    else:
        return failed(
            f"neither arrived nor stalled by the horizon t = {t_max:.6g} s "
            f"(sigma = {sol.y[0, -1]:.6g} of {s1:.6g})",
            curves,
            body,
            branch,
            sol.nfev,
        )
    trace = curve_trace(curves, sol.sol)
    return conclude(curves, body, branch, trace, status, t_end, sol.nfev, samples)
