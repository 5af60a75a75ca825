"""Post-processing of one solved case: the data behind Figures 2-6, on one refined time grid.

From a stored solution (rebuilt with its dense interpolant by
:func:`brachistochrone.solving.extremal.reconstruct`) this evaluates, on a uniform grid refined
where the reactions change fast (:func:`~.sampling.refine`):

* the controls ``u1, u2`` (eq. 38) and ``u3`` (eq. 15);
* the reactions ``F_T, F_N`` of the fixed centrode (eq. 44) and the friction coefficient
  ``|F_T| / F_N`` that rolling without slipping needs;
* the Kelley matrix ``K`` (eq. 39), its eigenvalues and the verdict (:mod:`.kelley`);
* the fixed and moving centrodes (eqs. 42-43), the moving one also placed at the initial and
  final positions of the disk, and the paths of C, A and B (:mod:`.kinematics`).

The minimum of ``F_N`` is located exactly (:func:`~.extrema.min_normal_reaction`) and is a
grid point. ``F_N > 0`` means the base pushes on the disk: the normal of eq. (44) is the
tangent turned by -90 degrees, and it points into the body exactly where ``p3 > 0`` (see
:mod:`.kinematics`); every solved case has ``p3 > 0`` throughout, which is checked here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.catalog import CENTRODES, KELLEY, REACTIONS
from ..core.defaults import DEFAULTS
from ..core.params import Params
from . import kelley
from .extrema import T_STAR_XTOL, locate_maximum, min_normal_reaction
from .kinematics import (
    body_to_fixed,
    fixed_centrode,
    fixed_centrode_velocity,
    friction_coefficient,
    moving_centrode,
    point_paths,
    reactions,
)
from .sampling import refine

_GRID = DEFAULTS["analysis"]

#: ``F_N`` within this fraction of ``max |u|`` of zero is zero to rounding (its noise is about
#: 1e-12 of ``max |u|`` at the critical energy; 1e-10 leaves a factor 100). There the friction
#: coefficient is unbounded (``inf``, as where ``F_N < 0``), not a quotient of noise whose
#: sign decides whether the case reads "unbounded": at the critical energy, where the minimum
#: of ``F_N`` is zero, another order of the same floating-point sums gave +1.4e-10 N instead
#: of -1.0e-10 N. Nor is it monitored by the refinement: its logarithm would follow the noise
#: and the bisection never end (an analysis job was killed at 24 GiB).
F_N_ZERO = 1e-10


@dataclass(frozen=True)
class GridSettings:
    """How finely a case is sampled (the ``analysis`` section of the configuration; defaults
    from :data:`brachistochrone.core.defaults.DEFAULTS`).

    Attributes
    ----------
    grid_points : int
        Points of the uniform base grid on ``[0, t_f]``.
    max_turn_deg : float
        Largest turn of the tangent of the fixed centrode between neighbouring samples [deg].
    max_reaction_step : float
        Largest change of ``F_T`` or ``F_N`` between samples, as a fraction of ``max |u|``.
    max_log_mu_step : float
        Largest change of ``log10 max(|F_T| / F_N, mu_floor)`` between samples [decades].
    mu_floor : float
        Friction coefficients below this are not resolved on the log scale: where ``F_T``
        crosses zero ``log10 |F_T| / F_N`` dives to minus infinity, which no grid resolves.
    max_rounds : int
        Bisection rounds at most.
    """

    grid_points: int = _GRID["grid_points"]
    max_turn_deg: float = _GRID["max_turn_deg"]
    max_reaction_step: float = _GRID["max_reaction_step"]
    max_log_mu_step: float = _GRID["max_log_mu_step"]
    mu_floor: float = _GRID["mu_floor"]
    max_rounds: int = _GRID["max_rounds"]


@dataclass
class CaseAnalysis:
    """Tables (column name -> array, one grid) and scalar summary of one case."""

    reactions: dict
    kelley: dict
    centrodes: dict
    summary: dict


def _state(result, t):
    return np.atleast_2d(result.sol(np.atleast_1d(t)).T).T


def _reactions(compiled, par, y):
    ydot = compiled.along("rhs", y, par)
    u = compiled.along("control", y, par)
    F_T, F_N = reactions(y, ydot, u)
    xb_dot, yb_dot = fixed_centrode_velocity(y, ydot)
    return u, F_T, F_N, xb_dot, yb_dot


def friction(F_T, F_N, u_scale: float) -> np.ndarray:
    """``|F_T| / F_N``, the friction coefficient rolling without slipping needs; ``inf`` where
    ``F_N <= 0`` or where ``F_N`` is zero to rounding (:data:`F_N_ZERO` of ``u_scale``, the
    largest ``|u|`` of the case)."""
    F_N = np.asarray(F_N, dtype=float)
    return np.where(F_N > F_N_ZERO * u_scale, friction_coefficient(F_T, F_N), np.inf)


def monitored_log_mu(F_T, F_N, u_scale: float, mu_floor: float) -> np.ndarray:
    """``log10 max(|F_T| / F_N, mu_floor)``, the friction coefficient as the refinement sees
    it: not finite (so asking for no bisection) where :func:`friction` is unbounded."""
    with np.errstate(invalid="ignore"):
        return np.log10(np.maximum(friction(F_T, F_N, u_scale), mu_floor))


def control_scale(result, compiled, params: Params, settings: GridSettings) -> float:
    """``max |(u1, u2)|`` of the case on the uniform base grid: the scale of the reactions."""
    t0 = np.linspace(0.0, result.tf, settings.grid_points)
    y0 = _state(result, t0)
    return float(np.max(np.hypot(*compiled.along("control", y0, params.physical))))


def refined_grid(result, compiled, params: Params, settings: GridSettings, t_star: float):
    """Uniform grid on ``[0, t_f]`` refined until reactions and tangent vary slowly."""
    par = params.physical
    t0 = np.linspace(0.0, result.tf, settings.grid_points)
    u_scale = control_scale(result, compiled, params, settings)

    def monitored(t):
        _u, F_T, F_N, xb_dot, yb_dot = _reactions(compiled, par, _state(result, t))
        speed = np.hypot(xb_dot, yb_dot)
        log_mu = monitored_log_mu(F_T, F_N, u_scale, settings.mu_floor)
        return np.array([xb_dot / speed, yb_dot / speed, F_T / u_scale, F_N / u_scale, log_mu])

    chord = 2 * np.sin(np.radians(settings.max_turn_deg) / 2)
    steps = (chord, chord, settings.max_reaction_step, settings.max_reaction_step)
    steps += (settings.max_log_mu_step,)
    return refine(t0, monitored, steps, settings.max_rounds, extra=(t_star,))


def analyse(
    result, compiled, params: Params, settings: GridSettings, case: str, points: tuple
) -> CaseAnalysis:
    """Tables and summary of converged ``result`` (with dense output ``result.sol``);
    ``points`` are the body's points ``(name, xi, eta)`` whose paths the centrodes' table
    holds (:func:`brachistochrone.core.system.body_points`).

    Raises
    ------
    ValueError
        If ``p3`` is not positive throughout (then the normal of eq. 44 would point out of the
        body and ``F_N > 0`` would not mean pushing).
    kelley.KelleyError
        If ``K`` is not positive definite at every sample.
    """
    par = params.physical
    t_star, F_N_star = min_normal_reaction(result, compiled, params)
    t = refined_grid(result, compiled, params, settings, t_star)
    y = _state(result, t)
    u, F_T, F_N, xb_dot, yb_dot = _reactions(compiled, par, y)
    p1, p2, p3 = y[4], y[5], y[6]
    if not np.all(p3 > 0):
        i = int(np.argmin(p3))
        raise ValueError(
            f"case E0={case}: p3 = {p3[i]:.6g} rad/s <= 0 at t = {t[i]:.9g} s; the normal of "
            "eq. (44) points into the disk only where p3 > 0"
        )
    u3 = -(u[0] * p1 + u[1] * p2) / p3
    u_scale = control_scale(result, compiled, params, settings)
    mu = friction(F_T, F_N, u_scale)
    speed = np.hypot(xb_dot, yb_dot)

    K = kelley.kelley_matrix(compiled, y, par)
    eig_min, eig_max = kelley.eigenvalues(K)
    verdict = kelley.check(t, K)
    kelley.require(verdict, case)

    xb, yb = fixed_centrode(y)
    xi, eta = moving_centrode(y)
    bodies = point_paths(y, points)
    x_r0, y_r0 = body_to_fixed(y[:, 0], xi, eta)
    x_rf, y_rf = body_to_fixed(y[:, -1], xi, eta)

    def mu_at(s):
        _u, F_T_s, F_N_s, _x, _y = _reactions(compiled, par, _state(result, s))
        return float(friction(F_T_s, F_N_s, u_scale)[0])

    F_T_star = float(_reactions(compiled, par, _state(result, t_star))[1][0])
    t_mu_max, mu_max = locate_maximum(mu_at, t, mu, T_STAR_XTOL)
    i_max, i_speed = int(np.argmax(F_N)), int(np.argmin(speed))
    summary = {
        "case": case,
        "E0": result.E0,
        "tf": result.tf,
        "p_final": list(result.p_final),
        "samples": int(t.size),
        "grid": settings.__dict__.copy(),
        "F_N_min": F_N_star,
        "t_F_N_min": t_star,
        "F_T_at_F_N_min": F_T_star,
        "mu_at_F_N_min": float(friction(F_T_star, F_N_star, u_scale)),
        "F_N_max": float(F_N[i_max]),
        "t_F_N_max": float(t[i_max]),
        "F_N_mean": float(np.trapezoid(F_N, t) / result.tf),
        "mu_max": float(mu_max),  # inf where F_N <= 0 to rounding: null in summary.json
        "mu_unbounded": bool(not np.isfinite(mu_max)),
        "t_mu_max": t_mu_max,
        "base_speed_min": float(speed[i_speed]),
        "t_base_speed_min": float(t[i_speed]),
        "p3_min": float(np.min(p3)),
        "kelley": verdict.as_dict(),
    }
    return CaseAnalysis(
        reactions=dict(
            zip(
                REACTIONS.columns,
                (t, u[0], u[1], u3, F_T, F_N, mu, speed),
                strict=True,
            )
        ),
        kelley=dict(
            zip(
                KELLEY.columns,
                (t, K[0, 0], K[0, 1], K[1, 0], K[1, 1], eig_min, eig_max, K.sum(axis=(0, 1))),
                strict=True,
            )
        ),
        centrodes={
            "t": t,
            "x_C": bodies["C"][0],
            "y_C": bodies["C"][1],
            **{
                f"{axis}_{name}": v
                for name, *_at in points
                for axis, v in zip("xy", bodies[name], strict=True)
            },
            **dict(
                zip(CENTRODES.columns[3:], (xb, yb, xi, eta, x_r0, y_r0, x_rf, y_rf), strict=True)
            ),
        },
        summary=summary,
    )
