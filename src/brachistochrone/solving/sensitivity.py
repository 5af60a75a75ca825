r"""Sensitivities of a solved case to the parameters, by the implicit-function theorem.

A solved case is a root of the shooting residual, ``r(z; theta) = 0``, with the unknowns
``z = (p1, p2, p3, t_f)`` at ``t_f`` and the parameters ``theta`` (:mod:`.shooting`): the
paper's ``(M, m0, k, v_r, R, g, a, E0)``, or a described system's own by name and ``E0``.
Along the roots ``r(z(theta); theta) = 0``, so

.. math:: \frac{dz}{d\theta} = -\Bigl(\frac{\partial r}{\partial z}\Bigr)^{-1}
          \frac{\partial r}{\partial \theta}.

Both partial derivatives are exact (no finite differences): one backward integration from
``t_f`` carries, besides the state, the columns of ``S = dy/d(p1, p2, p3, t_f, ..., par)``
(``numeric/sensitivity.c``: the unknowns, three directions of the final state, then one column
per parameter of the generated code's ``par``, whatever their number). The final state
``y_f = (q_final, t_f, p, lambda3_final(p, t_f; par, q_final), 0)`` (eqs. 13, 36, 37) gives
the initial ``S(t_f)``: the unit vectors of ``p`` and ``q4 = t_f``, ``-f(y_f)`` in the ``t_f``
column (the flow starts at ``t_f``), the final position's directions and
``d lambda3_final / d par`` (the generated ``lambda3_final_grad``,
``lambda3_final_par_grad``). A parameter is a constant of the flow, so its column obeys
``S' = f_y S + f_par`` (the generated ``rhs_tangent_par``); the others obey ``S' = f_y S``.
The steps are those of the shot itself (the sensitivities take no part in the error control,
and each column is computed apart from the others), so ``S(0)`` is the derivative of the
discrete flow map whose end the residual measures. With the residual of
:meth:`.ShootingMap.residual`, ``r = (q1(0)/a, q2(0)/a, q3(0), (E(y(0); par) - E0)/E0)``,

* ``dr/dz``: ``(S_q1/a, S_q2/a, S_q3, grad_y E . S / E0)`` in the columns of ``z`` (the
  shooting's own Jacobian);
* ``dr/dpar_j``: the same in the column of ``par_j``, plus ``dE/dpar_j / E0`` in the energy
  (the generated ``energy_par_grad``);
* ``dr/dE0 = (0, 0, 0, -E(y(0))/E0^2)``.

The paper's disk (a :class:`~brachistochrone.core.params.Params`, or a described system that
is it) has one direction of the final state, ``a``: ``q1(t_f) = q1_final_over_a a``, so its
column starts at ``(q1_final_over_a, 0, ...)`` and ``dr/da`` is the same read-out less
``q1(0)/a^2`` and ``q2(0)/a^2`` (the scale of the residual). ``theta`` is
:data:`PARAMETERS`, the derivatives in SI units (s, m/s, rad/s per unit of each parameter,
``k`` in kg/s).

Any described system
--------------------
``theta`` is the system's
:attr:`~brachistochrone.core.system.System.problem_parameters` by name (those of its
equations, the generated ``par``, and those of its final position, as ``a``), then ``E0``.
Its final position ``q_final(theta)`` is the description's ``final``, and ``lambda3_final``
may depend on it (a metric that depends on ``q``): the three directions start at the unit
vectors of ``q1, q2, q3`` with ``d lambda3_final / d q`` (the generated
``lambda3_final_q_grad``) in the row of ``lambda3``, and give ``dr/dq_final``. Then

* ``dr/dtheta_j = dr/dq_final . dq_final/dtheta_j`` (the ``final`` formulas differentiated
  exactly, :meth:`~brachistochrone.core.system.System.final_gradient`), less
  ``(q1(0), q2(0)) / a^2`` times ``da/dtheta_j`` (the chord ``a`` moves with the final
  position, :meth:`~brachistochrone.core.system.System.scale_gradient`),
* plus ``dr/dpar_j`` where ``theta_j`` is an equation parameter.

The units are those of the description's parameters (its labels). One call costs one
backward integration with ``7 + len(par)`` directions and a 4x4 solve (~0.5-1.5 ms).

Where no C compiler works (backend ``"scipy"``, or ``"auto"`` without a library, as the
shooting's), the same equations are integrated by :func:`scipy.integrate.solve_ivp` on the
state and the columns the case needs (11 for the paper's disk, ``7 + len(par)`` for a
system), their tangent ``f_y S + f_par P`` by one complex step of the generated code on all
columns at once (exact to round-off); the steps are then the augmented system's own, so ``S``
is the derivative of the flow to the integration's accuracy rather than of the discrete map
(the two agree to ~1e-9 relative; ~0.5 s per case).

The module is ~330 lines: the theorem's two read-outs, the paper's disk's and any system's,
side by side over the one shot and its two backends, so that they cannot drift apart.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core.params import PARAM_NAMES, Params
from ..core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ..core.system import System, sensitivity_parameters
from ..numeric import native
from ..numeric.compiled import CompiledModel
from .result import ShootingResult
from .shooting import MAX_STEPS, P3_GUARD, ShootingMap

#: The parameters of the paper's disk, named as the configuration's keys (params.* and the
#: energy E0), in the columns of :attr:`Sensitivities.matrix`; the first six are the model's
#: (PARAM_NAMES). A described system's are its own names (:func:`solution_sensitivities`).
PARAMETERS = (*sensitivity_parameters(Params()), "E0")
#: The outputs, in its rows: the final time and the final momenta (Table 1's columns).
OUTPUTS = ("tf", "p1f", "p2f", "p3f")
#: Rows of the outputs among the shooting's unknowns z = (p1, p2, p3, t_f).
_OUTPUT_ROWS = (3, 0, 1, 2)

#: dr/dz must be solved against: beyond this condition number the ~1e-12 relative accuracy of
#: the shot would leave fewer than 2 significant digits in dz/dtheta (the solved cases of both
#: models have 6-50).
MAX_CONDITION = 1e10

#: Complex step of the scipy backend's tangent ``Im f(y + i h S, par + i h P) / h``: truncation
#: ~(h |S|)^2 relative, nil at 1e-20 for |S| up to ~1e3, and no subtraction (no round-off lost).
COMPLEX_STEP = 1e-20

#: Columns of S of the paper's disk: the unknowns z, then a, then the model's parameters.
_PAPER_COLUMNS = 5 + len(PARAM_NAMES)
#: The first parameter's column of the compiled sensitivity system (sensitivity.c): after the
#: unknowns z and three directions of the final state (the final position's).
FIRST_PARAMETER = 7


@dataclass(frozen=True)
class Sensitivities:
    """Derivatives of a solved case's outputs with respect to the parameters.

    Attributes
    ----------
    success : bool
        Whether ``matrix`` holds the derivatives (the shot reached ``t = 0`` and ``dr/dz`` is
        invertible within :data:`MAX_CONDITION`).
    status : int
        0 computed, 1 the case is not a converged solution, 2 the integration failed,
        3 ``dr/dz`` is singular.
    message : str
        What happened, in words.
    matrix : ndarray
        Shape ``(4, len(params))``: ``matrix[i, j] = d outputs[i] / d params[j]`` (nan if
        failed).
    residuals : tuple of float
        The boundary residuals of the shot at the solution (as the solve's).
    condition : float
        Condition number of ``dr/dz`` (nan if the shot failed).
    params, outputs : tuple of str
        Names of the columns (:data:`PARAMETERS` for the paper's disk, a system's own
        parameters and ``E0`` for a described one) and rows (:data:`OUTPUTS`).
    """

    success: bool
    status: int
    message: str
    matrix: np.ndarray = field(repr=False)
    residuals: tuple
    condition: float
    params: tuple = PARAMETERS
    outputs: tuple = OUTPUTS

    def of(self, param: str) -> dict:
        """``{"d_tf": ..., "d_p1f": ..., "d_p2f": ..., "d_p3f": ...}`` for one parameter."""
        column = self.matrix[:, self.params.index(param)]
        return {f"d_{name}": float(v) for name, v in zip(self.outputs, column, strict=True)}


def _failed(status: int, message: str, theta: tuple) -> Sensitivities:
    nan = np.full((len(OUTPUTS), len(theta)), np.nan)
    return Sensitivities(False, status, message, nan, (np.nan,) * 4, np.nan, theta)


def solution_sensitivities(
    result: ShootingResult,
    params: Params | System,
    compiled: CompiledModel,
    solver: SolverSetting = DEFAULT_SOLVER,
) -> Sensitivities:
    """``d(t_f, p1f, p2f, p3f) / d(theta, E0)`` of the solved ``result``.

    Parameters
    ----------
    result : ShootingResult
        A converged solve of ``params`` (its unknowns ``result.z`` and energy ``result.E0``).
    params : Params or System
        The parameters and the model it was solved with: ``theta`` is then
        :data:`PARAMETERS` (M, m0, k, v_r, R, g, a); or a described system: ``theta`` its
        :attr:`~brachistochrone.core.system.System.problem_parameters` by name (the paper's
        :data:`PARAMETERS` where it is the paper's disk,
        :attr:`~brachistochrone.core.system.System.paper`).
    compiled : CompiledModel
        Generated code of ``params.model``; its compiled library (a C compiler, or the library
        cached by the derive job) integrates the sensitivities.
    solver : SolverSetting
        The integration tolerances and the backend the case was solved with (see the module
        docstring); ``"auto"`` as the shooting's.

    Returns
    -------
    Sensitivities
        The ``4 x (len(theta) + 1)`` matrix with ``success``, ``status``, ``message``, the
        residuals and the condition of ``dr/dz`` (see the module docstring).

    Raises
    ------
    NativeBuildError
        If the compiled library can be neither loaded nor built.
    """
    if isinstance(params, System) and params.paper is None:
        return _system_sensitivities(result, params, compiled, solver)
    # the paper's disk: its par, a and final position are its Params' (core/system.py)
    paper = params.paper if isinstance(params, System) else params
    if not result.success:
        return _failed(1, f"not a converged solution: {result.message}", PARAMETERS)
    shooting = ShootingMap.of(params, compiled, solver)
    z, E0, a = result.z, float(result.E0), paper.a
    y_final = shooting.final_state(z)
    S0 = np.zeros((9, _PAPER_COLUMNS))
    S0[:, :4] = shooting.final_sensitivity(z, y_final)
    S0[0, 4] = paper.q1_final_over_a  # q1(t_f) = q1_final_over_a * a
    p1, p2, p3, tf = (float(v) for v in z)
    S0[7, 5:] = compiled.scalar.lambda3_final_par_grad(p1, p2, p3, tf, params.physical)
    try:
        y0, S = _shoot(shooting.backend, compiled, params.physical, tf, y_final, S0, 1, solver)
    except ArithmeticError as exc:
        return _failed(2, str(exc), PARAMETERS)
    energy = compiled.scalar.energy(y0.tolist(), params.physical)
    residuals = (y0[0] / a, y0[1] / a, y0[2], (energy - E0) / E0)
    grad = np.array(compiled.scalar.energy_grad(y0.tolist(), params.physical))
    dr = np.vstack([S[0] / a, S[1] / a, S[2], grad @ S / E0])  # (4, 11)
    dr_dz = dr[:, :4]
    dr_dtheta = np.zeros((4, len(PARAMETERS)))
    dr_dtheta[:, : len(PARAM_NAMES)] = dr[:, 5:]
    dr_dtheta[3, : len(PARAM_NAMES)] += (
        np.array(compiled.scalar.energy_par_grad(y0.tolist(), params.physical)) / E0
    )
    dr_dtheta[:, PARAMETERS.index("a")] = dr[:, 4] - [y0[0] / a**2, y0[1] / a**2, 0.0, 0.0]
    dr_dtheta[3, PARAMETERS.index("E0")] = -energy / E0**2
    return _solved(dr_dz, dr_dtheta, residuals, PARAMETERS)


def _system_sensitivities(result, system: System, compiled, solver) -> Sensitivities:
    """:func:`solution_sensitivities` of a described system that is not the paper's disk
    (the module docstring, *Any described system*)."""
    names = system.problem_parameters
    theta = (*names, "E0")
    if not result.success:
        return _failed(1, f"not a converged solution: {result.message}", theta)
    shooting = ShootingMap.of(system, compiled, solver)
    par, q_final = system.physical, system.q_final
    z, E0, a = result.z, float(result.E0), system.a
    y_final = shooting.final_state(z)
    p1, p2, p3, tf = (float(v) for v in z)
    S0 = np.zeros((9, FIRST_PARAMETER + len(par)))
    S0[:, :4] = shooting.final_sensitivity(z, y_final)
    S0[0, 4] = S0[1, 5] = S0[2, 6] = 1.0  # the directions of q1, q2, q3 at t_f ...
    S0[7, 4:FIRST_PARAMETER] = compiled.lambda3_final_q_grad(p1, p2, p3, tf, par, q_final)
    args = compiled.lambda3_final_args(p1, p2, p3, tf, par, q_final)  # ... and of par
    S0[7, FIRST_PARAMETER:] = compiled.scalar.lambda3_final_par_grad(*args)
    try:
        y0, S = _shoot(shooting.backend, compiled, par, tf, y_final, S0, 3, solver)
    except ArithmeticError as exc:
        return _failed(2, str(exc), theta)
    energy = compiled.scalar.energy(y0.tolist(), par)
    residuals = (y0[0] / a, y0[1] / a, y0[2], (energy - E0) / E0)
    grad = np.array(compiled.scalar.energy_grad(y0.tolist(), par))
    dr = np.vstack([S[0] / a, S[1] / a, S[2], grad @ S / E0])  # (4, 7 + npar)
    dr_dpar = dr[:, FIRST_PARAMETER:]
    dr_dpar[3] += np.array(compiled.scalar.energy_par_grad(y0.tolist(), par)) / E0
    # theta moves the final position (and with it the scale a of the residuals) ...
    dr_dtheta = np.zeros((4, len(theta)))
    dr_dtheta[:, :-1] = dr[:, 4:FIRST_PARAMETER] @ system.final_gradient(names)
    scaled = np.array([y0[0] / a**2, y0[1] / a**2, 0.0, 0.0])
    dr_dtheta[:, :-1] -= np.outer(scaled, system.scale_gradient(names))
    # ... and an equation parameter the flow
    equation = system.description.equation_parameters()
    for j, name in enumerate(names):
        if name in equation:
            dr_dtheta[:, j] += dr_dpar[:, equation.index(name)]
    dr_dtheta[3, -1] = -energy / E0**2
    return _solved(dr[:, :4], dr_dtheta, residuals, theta)


def _solved(dr_dz, dr_dtheta, residuals, theta) -> Sensitivities:
    """``dz/dtheta = -(dr/dz)^-1 dr/dtheta``, its rows reordered as :data:`OUTPUTS`, unless
    ``dr/dz`` is singular (beyond :data:`MAX_CONDITION`)."""
    condition = float(np.linalg.cond(dr_dz))
    if not condition <= MAX_CONDITION:
        return Sensitivities(
            False, 3, f"dr/dz is singular (condition {condition:.3g} > {MAX_CONDITION:.0e})",
            np.full((len(OUTPUTS), len(theta)), np.nan), residuals, condition, theta,
        )  # fmt: skip
    dz = -np.linalg.solve(dr_dz, dr_dtheta)
    return Sensitivities(
        True, 0, "success", dz[list(_OUTPUT_ROWS)], tuple(float(v) for v in residuals),
        condition, theta,
    )  # fmt: skip


def _shoot(backend, compiled, par, tf, y_final, S0, n_final, solver):
    """``(y(0), S(0))`` of the columns ``S0``: the unknowns z, ``n_final`` directions of the
    final state, then one column per parameter of ``par``."""
    shoot = _shoot_native if backend == "native" else _shoot_scipy
    return shoot(compiled, par, tf, y_final, S0, n_final, solver.rtol, solver.atol)


def _shoot_native(compiled, par, tf, y_final, S0, n_final, rtol, atol):
    """``(y(0), S(0))`` by the compiled sensitivity system (``sensitivity.c``), whose
    columns are the unknowns, three directions of the final state and the parameters: the
    columns of ``S0`` are placed among them (those it has not are zero, and stay so), and
    read back in its own order."""
    columns = [*range(4 + n_final), *range(FIRST_PARAMETER, FIRST_PARAMETER + len(par))]
    seeds = np.zeros((len(y_final), FIRST_PARAMETER + len(par)))
    seeds[:, columns] = S0
    shot = compiled.sensitivity.integrate(
        np.array(par, dtype=float), tf, 0.0, y_final, seeds, rtol=rtol, atol=atol,
        guard_index=6, guard=P3_GUARD, max_steps=MAX_STEPS,
    )  # fmt: skip
    if shot.status != native.OK:
        raise ArithmeticError(f"integration stopped at t = {shot.t:.6g} s: {shot.message}")
    return shot.y, np.ascontiguousarray(shot.S[:, columns])


def _shoot_scipy(compiled, par, tf, y_final, S0, n_final, rtol, atol):
    """``(y(0), S(0))`` by solve_ivp on the state and the columns of ``S0`` (complex-step
    tangent; the parameters' in the last ``len(par)`` columns)."""
    from scipy.integrate import solve_ivp  # the reference backend only

    h, n, m = COMPLEX_STEP, len(y_final), S0.shape[1]
    seeds = np.zeros((len(par), m))
    seeds[:, 4 + n_final :] = np.eye(len(par))
    par_c = tuple(value + 1j * h * row for value, row in zip(par, seeds, strict=True))

    def rhs(t, X):
        y, S = X[:n], X[n:].reshape(n, m)
        f = compiled.scalar.rhs(t, y.tolist(), par)
        Y = y[:, None] + 1j * h * S
        dS = np.array(np.broadcast_arrays(*compiled.vector.rhs(t, Y, par_c), Y[0]))[:-1]
        return np.concatenate([f, (dS.imag / h).ravel()])

    X0 = np.concatenate([y_final, S0.ravel()])
    with np.errstate(all="raise"):
        try:
            sol = solve_ivp(rhs, (tf, 0.0), X0, method="DOP853", rtol=rtol, atol=atol)
        except (FloatingPointError, ZeroDivisionError, OverflowError) as exc:
            raise ArithmeticError(f"arithmetic failure in the sensitivities ({exc})") from exc
    if sol.status != 0:
        raise ArithmeticError(f"integration stopped at t = {sol.t[-1]:.6g} s: {sol.message}")
    return sol.y[:n, -1], sol.y[n:, -1].reshape(n, m)
