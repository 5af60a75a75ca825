"""Solving one case: cold start or warm start, the dense trajectory, the tolerance check, and
rebuilding a stored solution."""

from __future__ import annotations

import math

import numpy as np

from ..core.defaults import DEFAULTS
from ..core.feasibility import feasibility_problems
from ..core.params import ParameterError, Params, energy, not_allowed
from ..core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ..core.system import System
from ..numeric.compiled import CompiledModel
from .continuation import ContinuationStall, cold_start
from .diagnosis import diagnose
from .result import PHYSICALLY_INFEASIBLE, ShootingResult, SolveError
from .shooting import ShootingMap

#: t_f must agree to this [s] when rtol and atol are halved (the promise of the replication).
TF_HALVING_TOL = 1e-9


def solve_tpbvp(
    E0: float,
    params: Params,
    compiled: CompiledModel,
    *,
    guess=None,
    n_points: int = DEFAULTS["solver"]["trajectory_points"],
    solver: SolverSetting = DEFAULT_SOLVER,
) -> ShootingResult:
    r"""Solve the brachistochrone TPBVP of the variable-mass disk for initial energy ``E0``.

    Find the singular extremal that takes the disk from rest position ``q(0) = 0`` with
    mechanical energy ``T + Pi = E0`` (eq. 12) to ``q(t_f) = (0.7 a, 0, pi/2)`` (eq. 13) in
    minimum time, under the state equations (18) with controls of zero total power (eq. 11).
    Pontryagin's maximum principle with first-order singular controls (eqs. 20-38, derived
    automatically, see :mod:`brachistochrone.symbolic.derivation`) reduces it to nine ODEs in
    ``(q1, q2, q3, q4, p1, p2, p3, lambda3, v3)`` with ``v(t_f) = 0``, ``lambda4(t_f) = 0``,
    ``H(t_f) = 0``. They are shot backward from ``t_f`` on the unknowns
    ``(p1(t_f), p2(t_f), p3(t_f), t_f)`` until ``q(0) = 0`` and ``E(0) = E0``.

    Parameters
    ----------
    E0 : float
        Initial mechanical energy [J], > 0.
    params : Params or System
        Parameters and model variant, or a described system and the variant of its
        equations (:mod:`brachistochrone.core.system`).
    compiled : CompiledModel
        Generated code of ``params.model`` (from the ``derive`` rule, or
        :func:`brachistochrone.symbolic.compile.compile_model`; for a system
        :func:`~brachistochrone.symbolic.compile.compile_system`).
    guess : array_like of 4 floats, optional
        Starting unknowns. Without one, a cold start is made: a crude straight-line guess
        (:func:`~.continuation.physical_guess`) at an anchor energy, then continuation in E0
        (:func:`~.continuation.cold_start`).
    n_points : int
        Points of the returned dense trajectory, uniform in t (integrated when the trajectory
        is first read: a caller that needs only ``tf`` and ``p_final`` never pays for it).
    solver : SolverSetting
        Integration tolerances and backend of every shot
        (:class:`~brachistochrone.core.solver_setting.SolverSetting`; the configuration's
        defaults). The backends (see :mod:`.shooting`) give the same ``t_f`` to ~1e-12 s;
        ``"auto"``: native where a C compiler works (or its library is cached), else scipy.

    Returns
    -------
    ShootingResult
        ``tf``, ``p_final``, ``success``, ``message``, residuals, iteration counts and the
        trajectory ``t``, ``y``. A failed solve has ``success = False`` and no trajectory. A
        parameter set and energy that break a necessary physical condition
        (:func:`brachistochrone.core.feasibility.feasibility_problems`), or whose extremal
        family ends before ``E0`` (:func:`.diagnosis.diagnose`), give status
        ``PHYSICALLY_INFEASIBLE`` (4) with the reason as the message: which parameter breaks
        which bound. A numerical failure keeps the solver's diagnostic (status 1-3).

    Raises
    ------
    ParameterError
        If ``E0`` is not a positive finite number or ``params`` not a :class:`Params` (whose
        values :class:`Params` itself has checked); the message names the key.
    """
    E0 = energy(E0)
    require_params(params)
    refused = refusal(E0, params)
    if refused is not None:
        return refused
    shooting = ShootingMap.of(params, compiled, solver)
    if guess is not None:
        result = shooting.newton(np.asarray(guess, dtype=float), E0)
    else:
        try:
            result = cold_start(shooting, E0)
        except ContinuationStall as stall:
            status, message = diagnose(shooting, stall)
            return failed(E0, status, message, shooting.nfev)
        except SolveError as exc:
            return failed(E0, 3, str(exc), shooting.nfev)
        result.nfev = shooting.nfev
    if result.success:
        shooting.defer_trajectory(result, n_points)
    return result


def refusal(E0: float, params: Params) -> ShootingResult | None:
    """The failed result (status ``PHYSICALLY_INFEASIBLE``) of an energy and parameter set that
    break a necessary physical condition (:mod:`brachistochrone.core.feasibility`; the lines
    joined by "; "), or ``None``: needs no model, so it can refuse before one is derived."""
    problems = feasibility_problems(params, [("E0", E0)])
    if not problems:
        return None
    return failed(E0, PHYSICALLY_INFEASIBLE, "; ".join(problems), 0)


def failed(E0: float, status: int, message: str, nfev: int) -> ShootingResult:
    """A failed solve at ``E0``: no unknowns, no residuals, no trajectory."""
    nan = math.nan
    return ShootingResult(E0, nan, (nan,) * 3, False, status, message, (nan,) * 4, nan, 0, nfev)


def require_params(params) -> None:
    """Raise :class:`ParameterError` unless ``params`` is a :class:`Params` or a described
    :class:`~brachistochrone.core.system.System` (checked values)."""
    if not isinstance(params, (Params, System)):
        problem = not_allowed(
            "params", params, "a brachistochrone.Params or a brachistochrone.core.system.System"
        )
        raise ParameterError([problem])


def tolerance_halving(
    result: ShootingResult,
    params: Params,
    compiled: CompiledModel,
    solver: SolverSetting = DEFAULT_SOLVER,
) -> dict:
    """Re-solve from ``result`` with the integration tolerances halved; report the change.

    ``solver`` is the setting ``result`` was solved with; its tolerances are halved, its
    backend kept (:meth:`~brachistochrone.core.solver_setting.SolverSetting.halved`).
    At least one Newton step is taken at the halved tolerances, so ``tf_delta`` measures the
    distance between the roots of the two shooting maps, not merely that ``result`` still
    passes the residual test.

    Returns ``{"tf_delta": |dt_f| [s], "p_final_delta": max |dp(t_f)|, "success": bool}``;
    ``tf_delta`` must stay below :data:`TF_HALVING_TOL` for a trustworthy ``t_f``.
    """
    half = ShootingMap.of(params, compiled, solver.halved())
    again = half.newton(result.z, result.E0, min_iter=1)
    return {
        "success": bool(again.success),
        "tf_delta": abs(again.tf - result.tf),
        "p_final_delta": float(np.max(np.abs(np.subtract(again.p_final, result.p_final)))),
    }


def reconstruct(record: dict, compiled: CompiledModel, params=None) -> ShootingResult:
    """Rebuild a converged result with its dense-output interpolant from a JSON record, for
    ``params`` (a described system's :class:`~brachistochrone.core.system.System`; default:
    the paper's :class:`Params` of the record's ``params``).

    One backward integration from the stored unknowns, with the tolerances and backend the
    record was solved with (its keys ``rtol``, ``atol``, ``backend``:
    :meth:`~brachistochrone.core.solver_setting.SolverSetting.from_record`), so that a run at
    other tolerances is rebuilt as itself: lets post-processing sample the solution anywhere
    (extrema of sharp features) without storing huge grids.

    Raises
    ------
    SolveError
        If the stored unknowns no longer meet the boundary conditions.
    SolverSettingError
        If the record holds no solver setting (written before it was recorded).
    """
    params = Params(**record["params"]) if params is None else params
    solver = SolverSetting.from_record(record, f"stored solution of case {record['case']}")
    shooting = ShootingMap.of(params, compiled, solver)
    z = np.array([*record["p_final"], record["tf"]])
    result = shooting.newton(z, record["E0"], maxiter=0)
    if not result.success:
        raise SolveError(
            f"stored solution of case {record['case']} does not reproduce: {result.message}"
        )
    return shooting.trajectory(result, 2)
