r"""Realization by centrodes: roll the real disk on its own computed centrodes.

The paper's claim (its title and Section 2, eqs. 42-44): build the fixed centrode as a track
and the moving centrode as the body's profile; the body then rolls without slipping, driven
only by gravity and the thrust of the expelled particles, the track's reaction playing the
part of the controls, and follows the brachistochrone. This module computes what the real body
of eq. (4) does on those curves, with the rolling core of :mod:`.rolling`.

The extremal's centrodes
------------------------
For a solved case the curves are those of eqs. (42)-(43) with ``sigma`` the extremal's time:
``b = (q1, q2) + n``, ``r = Rot(-q3) n``, ``n = (-p2, p1) / p3`` (``n = P - C`` in the fixed
frame). Their ``sigma``-derivatives are analytic in the extremal's state ``y`` and its
derivatives: ``y' = f(y)`` (the generated right-hand side) and ``y'' = (df/dy) y'`` by the
complex step ``Im f(y + i h y') / h`` (exact to round-off: the generated code is arithmetic,
integer powers and ``sin, cos``, no ``abs`` or comparisons). ``y`` itself comes from the case's
dense interpolant. The pose rebuilt from the curves is compared with the extremal's
``(q1, q2, q3)(sigma)``. The rolled body starts at ``sigma = 0`` with ``sigma_dot = 1``, the
extremal's initial velocity, hence the same ``E0``; forces are gravity and the thrust of
eq. (18) read consistently (:class:`Eq18Thrust`).

For the ``consistent`` model ``sigma(t) = t`` solves the 1-DOF equation exactly (its controls
have zero power and realize ``W A q'' = F + u``), so the body arrives at ``t_f`` and the rolled
reaction is the extremal's ``(u1, u2)``. For ``as_printed`` the printed controls do work
``(1 - R^2)(u1 p1 + u2 p2)`` in the real mechanics, so the rolled motion differs; its outcome
is the finding.
"""

from __future__ import annotations

import cmath
import math
import time
import types
from dataclasses import dataclass, field

import numpy as np

from ..core.catalog import REALIZATION, ROLLED_MOTION
from .kinematics import friction_coefficient, reactions, rim_points
from .rolling import (
    REALIZATION_CONTACT_TOL,
    REALIZATION_SHARP_XTOL,
    REALIZATION_TABLE_POINTS,
    Body,
    CurvePair,
    Eq18Thrust,
    RolledMotion,
    _pose,
    _refined_minima,
    roll,
)

#: Samples of the curves, uniform in sigma, on which the rebuilt pose and the no-slip conditions
#: are validated (the local minima of F_N and of the base speed refined and inserted).
REALIZATION_VALIDATION_POINTS = 4001

#: Complex step of the second derivative ``y'' = Im f(y + i h y') / h``: its truncation error
#: is ~(h |y'|)^2 relative, nil at 1e-20, and there is no subtraction, so no round-off is lost.
REALIZATION_COMPLEX_STEP = 1e-20

#: Columns of the per-case table of the rolled motion, and of ``results/realization.csv`` (one
#: row per model and case), from the catalog.
TABLE_COLUMNS = ROLLED_MOTION.columns
ROW_COLUMNS = REALIZATION.columns


# -- the extremal's centrodes -----------------------------------------------------------------


def _centrode_jets(y, y1, y2, sin, cos):
    """Centrodes (42)-(43) and their first two derivatives from ``y``, ``y'``, ``y''``.

    ``y`` rows are ``(q1, q2, q3, q4, p1, p2, p3, ...)``; floats (with :mod:`math`) or arrays
    (with numpy). ``n = (-p2, p1)/p3`` is ``P - C`` in the fixed frame: ``b = q + n`` and
    ``r = Rot(-q3) n``, ``r' = Rot(-q3)(n' - q3' J n)``,
    ``r'' = Rot(-q3)(n'' - 2 q3' J n' - q3'' J n - q3'^2 n)``.
    """
    q3, p1, p2, p3 = y[2], y[4], y[5], y[6]
    d3, dp1, dp2, dp3 = y1[2], y1[4], y1[5], y1[6]
    dd3, ddp1, ddp2, ddp3 = y2[2], y2[4], y2[5], y2[6]
    n = (-p2 / p3, p1 / p3)
    n1 = ((-dp2 - n[0] * dp3) / p3, (dp1 - n[1] * dp3) / p3)
    n2 = (
        (-ddp2 - 2 * n1[0] * dp3 - n[0] * ddp3) / p3,
        (ddp1 - 2 * n1[1] * dp3 - n[1] * ddp3) / p3,
    )
    b = (y[0] + n[0], y[1] + n[1])
    b1 = (y1[0] + n1[0], y1[1] + n1[1])
    b2 = (y2[0] + n2[0], y2[1] + n2[1])
    c, s = cos(q3), sin(q3)

    def body_frame(v):  # Rot(-q3) v
        return (c * v[0] + s * v[1], -s * v[0] + c * v[1])

    r = body_frame(n)
    r1 = body_frame((n1[0] + d3 * n[1], n1[1] - d3 * n[0]))
    r2 = body_frame(
        (
            n2[0] + 2 * d3 * n1[1] + dd3 * n[1] - d3**2 * n[0],
            n2[1] - 2 * d3 * n1[0] - dd3 * n[0] - d3**2 * n[1],
        )
    )
    return b, b1, b2, r, r1, r2


def _complex_scalar(source: str) -> types.ModuleType:
    """The generated code on Python complex numbers (``cmath``), for the scalar complex step.

    The generated module uses only the bare names ``sin, cos, sqrt, pi`` (see
    :func:`brachistochrone.numeric.compiled.load`), so it runs on any number type given those
    functions.
    """
    module = types.ModuleType("generated_cmath")
    module.__dict__.update(sin=cmath.sin, cos=cmath.cos, sqrt=cmath.sqrt, pi=math.pi)
    exec(compile(source, "<generated_cmath>", "exec"), module.__dict__)
    return module


def _broadcast(values, like) -> np.ndarray:
    """Outputs of a generated vector function as one array (constants such as ``q4' = 1``)."""
    return np.array(np.broadcast_arrays(*values, like))[:-1]


def extremal_curves(result, compiled, params) -> CurvePair:
    """The fixed and moving centrodes of a solved case, parametrized by its time ``sigma``.

    ``result.sol`` is the case's dense interpolant; ``y' = f(y)`` and ``y''`` (complex step)
    come from the generated right-hand side of ``compiled`` (see the module docstring).
    """
    par = params.physical
    vector_rhs, scalar_rhs = compiled.vector.rhs, compiled.scalar.rhs
    complex_rhs = _complex_scalar(compiled.source).rhs
    h = REALIZATION_COMPLEX_STEP

    def jets(sigma):
        y = result.sol(np.asarray(sigma, dtype=float))
        y1 = _broadcast(vector_rhs(0.0, y, par), y[0])
        y2 = _broadcast(vector_rhs(0.0, y + 1j * h * y1, par), y[0]).imag / h
        return _centrode_jets(y, y1, y2, np.sin, np.cos)

    def jet(sigma):
        y = result.sol(sigma).tolist()
        y1 = scalar_rhs(0.0, y, par)
        shifted = [a + 1j * h * b for a, b in zip(y, y1, strict=True)]
        y2 = [float(v.imag) / h for v in complex_rhs(0.0, shifted, par)]
        return _centrode_jets(y, y1, y2, math.sin, math.cos)

    return CurvePair((0.0, float(result.tf)), jets, jet)


def extremal_body(params) -> Body:
    """The real body of eq. (4): ``W = M + 2 m(t)``, inertia ``W R^2``, thrust of eq. (18)."""
    return Body(
        mass0=params.M + 2 * params.m0,
        mass_rate=-2 * params.k,
        gyration_radius=params.R,
        g=params.g,
        thrust=Eq18Thrust(params.k, params.v_r, params.R),
    )


# -- one case ---------------------------------------------------------------------------------


@dataclass
class Realization:
    """Rolled motion of one case on its own centrodes (see :func:`realize`).

    Attributes
    ----------
    success : bool
        The rolling was computed (whatever its physical outcome).
    message : str
        The outcome in words, or why it failed.
    table : dict
        Column (:data:`TABLE_COLUMNS`) -> array, per rolled sample, ascending in t.
    summary : dict
        Scalars (see :func:`realize`); :func:`row` picks :data:`ROW_COLUMNS` from it.
    motion : RolledMotion
        The rolled motion itself (dense output, :meth:`RolledMotion.evaluate`).
    """

    success: bool
    message: str
    table: dict
    summary: dict
    motion: RolledMotion = field(repr=False)


def _validation(curves: CurvePair, branch, result, compiled, params):
    """Pose rebuilt from the curves against the extremal's, the no-slip conditions, eq. (44).

    On a grid uniform in sigma with the local minima of the base speed and of eq. (44)'s
    ``F_N`` refined and inserted.
    """
    s = np.linspace(*curves.span, REALIZATION_VALIDATION_POINTS)

    def base_speed(x):
        return float(np.hypot(*curves.jets(np.atleast_1d(x))[1])[0])

    def normal(x):
        return float(_extremal_reactions(result, compiled, params, np.atleast_1d(x))[1][0])

    F_N = _extremal_reactions(result, compiled, params, s)[1]
    minima = _refined_minima(base_speed, s, np.hypot(*curves.jets(s)[1]), REALIZATION_SHARP_XTOL)
    minima += _refined_minima(normal, s, F_N, REALIZATION_SHARP_XTOL)
    s = np.unique(np.concatenate([s, [x for x, _v in minima]]))
    jets = curves.jets(s)
    C, phi, _d, _dphi = _pose(jets, s, branch)
    y = result.sol(s)
    F_N = _extremal_reactions(result, compiled, params, s)[1]
    speed_b, speed_r = np.hypot(*jets[1]), np.hypot(*jets[4])
    length_b = float(np.trapezoid(speed_b, s))
    length_r = float(np.trapezoid(speed_r, s))
    i, j = int(np.argmin(speed_b)), int(np.argmin(F_N))
    return {
        "max_position_error_m": float(np.max(np.hypot(C[0] - y[0], C[1] - y[1]))),
        "max_angle_error_rad": float(np.max(np.abs(phi - y[2]))),
        "max_speed_mismatch": float(np.max(np.abs(speed_b - speed_r))),
        "arc_length_fixed_m": length_b,
        "arc_length_moving_m": length_r,
        "arc_length_slip_m": abs(length_b - length_r),
        "base_speed_min": float(speed_b[i]),
        "sigma_base_speed_min": float(s[i]),
        "min_F_N_extremal": float(F_N[j]),
        "sigma_min_F_N_extremal": float(s[j]),
    }


def _extremal_reactions(result, compiled, params, sigma):
    """Eq. (44) reactions and the control force ``(u1, u2)`` of the extremal at times sigma."""
    par = params.physical
    y = result.sol(sigma)
    u = compiled.along("control", y, par)
    F_T, F_N = reactions(y, _broadcast(compiled.vector.rhs(0.0, y, par), y[0]), u)
    return F_T, F_N, u


def realize(result, compiled, params, case: str) -> Realization:
    """Roll the real body of eq. (4) on the centrodes of one solved case.

    Parameters
    ----------
    result : ShootingResult
        A converged extremal with its dense interpolant ``result.sol``
        (:func:`brachistochrone.solving.extremal.solve_tpbvp` or
        :func:`brachistochrone.solving.extremal.reconstruct`).
    compiled : CompiledModel
        Generated code of the case's model (``compiled.name == params.model``).
    params : Params
        Parameters of the case (eq. 40) and its model variant.
    case : str
        Case key (``"10"``, ..., ``"critical"``).

    Returns
    -------
    Realization
        ``table`` per rolled sample (:data:`TABLE_COLUMNS`); ``summary`` with ``model``,
        ``case``, ``E0``, ``tf``, ``t_rolled`` (arrival on a two-sided track; nan if the body
        stalls), ``rolled_minus_tf``,
        ``max_position_error_m`` and ``max_angle_error_rad`` (pose rebuilt from the curves
        against the extremal), ``min_F_N_rolled`` and where, ``detaches`` with ``t_detach``,
        ``sigma_detach`` (one-sided track), ``outcome`` (``"arrived"``, ``"stalled"`` or
        ``"detached"``: what a one-sided track gives), ``arrived_two_sided``,
        ``t_end``/``sigma_end`` (where the rolling ended), ``max_time_law_deviation``
        (``max |sigma(t) - t|``), ``max_reaction_deviation`` (rolled reaction against the
        extremal's ``(u1, u2)`` at the same sigma) and ``max_F_N_deviation`` (against eq. 44),
        ``mu_max_attached`` (the friction coefficient the rolling needs while it is on a
        one-sided track), ``touches_zero`` (``|min F_N| <= REALIZATION_CONTACT_TOL``), the
        residuals ``energy_balance_residual`` (relative to ``max(max |E|, E0)``),
        ``moment_residual`` [N m], ``arc_length_slip_m``, ``max_speed_mismatch``, and
        ``timings`` [s]; ``success`` and ``message`` as a solver result.
    """
    start = time.perf_counter()
    if compiled.name != params.model:
        raise ValueError(f"model: params ask for {params.model!r}, code is {compiled.name!r}")
    curves = extremal_curves(result, compiled, params)
    body = extremal_body(params)
    t0 = time.perf_counter()
    motion = roll(curves, body, sigma_dot0=1.0)
    t1 = time.perf_counter()
    summary = {
        "model": params.model,
        "case": case,
        "E0": float(result.E0),
        "tf": float(result.tf),
        "outcome": motion.outcome,
        "message": motion.message,
    }
    if not motion.success:
        summary.update(t_rolled=math.nan, rolled_minus_tf=math.nan, detaches=False)
        return Realization(False, motion.message, {}, summary, motion)
    validation = _validation(curves, motion.branch, result, compiled, params)
    t = np.unique(
        np.concatenate([np.linspace(0.0, motion.t_end, REALIZATION_TABLE_POINTS), motion.sharp])
    )
    m = motion.evaluate(t)
    sigma = m["sigma"]
    F_T_ext, F_N_ext, u_ext = _extremal_reactions(result, compiled, params, sigma)
    rim = rim_points(np.array([m["C"][0], m["C"][1], m["phi"]]), params.R)
    F_T, F_N = np.asarray(m["F_T"]), np.asarray(m["F_N"])
    mu = friction_coefficient(F_T, F_N)
    table = dict(
        zip(
            TABLE_COLUMNS,
            (t, sigma, *m["C"], m["phi"], np.hypot(*m["v_C"]), F_T, F_N, mu)
            + (*rim["A"], *rim["B"], F_T_ext, F_N_ext),
            strict=True,
        )
    )
    energy = np.asarray(m["energy"])
    scale = float(np.max(np.abs(energy)))
    t_rolled = motion.t_end if motion.arrived else math.nan
    u_scale = float(np.max(np.hypot(*u_ext)))
    attached = t < motion.t_detach if motion.outcome == "detached" else np.ones(t.size, bool)
    summary.update(
        t_rolled=t_rolled,
        rolled_minus_tf=t_rolled - float(result.tf),
        **validation,
        min_F_N_rolled=motion.min_F_N,
        t_min_F_N_rolled=motion.t_min_F_N,
        sigma_min_F_N_rolled=float(motion.sol(motion.t_min_F_N)[0]),
        detaches=not math.isnan(motion.t_detach),
        t_detach=motion.t_detach,
        sigma_detach=motion.sigma_detach,
        arrived_two_sided=motion.arrived,
        t_end=motion.t_end,
        sigma_end=motion.sigma_end,
        max_time_law_deviation=float(np.max(np.abs(sigma - t))),
        max_reaction_deviation=float(
            np.max(np.hypot(m["reaction"][0] - u_ext[0], m["reaction"][1] - u_ext[1]))
        ),
        reaction_scale=u_scale,
        max_F_N_deviation=float(np.max(np.abs(F_N - F_N_ext))),
        mu_max_attached=float(np.max(mu[attached])) if attached.any() else math.nan,
        touches_zero=bool(abs(motion.min_F_N) <= REALIZATION_CONTACT_TOL),
        energy_balance_residual=float(
            np.max(np.abs(energy - energy[0] - m["work"])) / max(scale, abs(result.E0))
        ),
        moment_residual=float(np.max(np.abs(m["moment_residual"]))),
        nfev=motion.nfev,
        samples=int(t.size),
    )
    end = time.perf_counter()
    summary["timings"] = {
        "setup_s": t0 - start,
        "roll_s": t1 - t0,
        "postprocess_s": end - t1,
        "total_s": end - start,
    }
    return Realization(True, motion.message, table, summary, motion)


def row(summary: dict) -> dict:
    """The :data:`ROW_COLUMNS` of ``results/realization.csv`` from a :func:`realize` summary."""
    return {name: summary.get(name, math.nan) for name in ROW_COLUMNS}
