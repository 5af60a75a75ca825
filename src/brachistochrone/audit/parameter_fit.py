r"""What the digits of Table 1 pin down: the parameters fitted to the printed table.

Table 1 prints t_f and p(t_f) at seven energies to 4-7 digits. Each printed number ``d_i``
stands for the interval of half a unit of its last digit around it, so its uncertainty is
taken as ``sigma_i = u_i / 2`` (``u_i`` the unit of the last printed digit). The model's
value ``y_i(theta)`` of the same cell (the case solved at the printed energy with the
parameters ``theta``) is fitted to them by Gauss-Newton on the weighted residuals

.. math:: \rho_i(\theta) = (y_i(\theta) - d_i) / \sigma_i,

over the parameters ``theta`` of the problem (:func:`fitted_parameters`: those its
sensitivities are taken with, by their names; the paper's ``(M, m0, k, v_r, R, g, a)``) in
relative units (``theta = theta_0 (1 + x)``, so that a column of the Jacobian is
``theta_j dy_i/d theta_j / sigma_i``), with the exact sensitivities of
:mod:`brachistochrone.solving.sensitivity`. The Jacobian ``J`` is decomposed,
``J = U S V^T``: the directions ``v_k`` of ``V`` with a singular value below
:data:`SEPARABLE` of the largest are combinations of the parameters the table cannot
separate (their step is zero: the minimum-norm Gauss-Newton step); the others are estimated,
with the covariance ``V_+ S_+^{-2} V_+^T`` of the linearized least squares. A parameter with a
component along an inseparable direction has no finite standard error on its own (reported as
infinite), though the separable combinations it enters have one. M and m0, for instance, enter
the paper's equations only through the total mass ``M + 2 m0 - 2 k t``. The combinations
estimated besides the parameters are read off the problem's description
(:mod:`brachistochrone.symbolic.combinations`): its total mass at ``t0`` and its points'
thrusts, ``M + 2 m0`` and ``k v_r`` for the paper's disk.

The problem is the paper's disk (:class:`~brachistochrone.core.params.Params`), whose fit the
workflow makes against the printed Table 1, or any described system
(:class:`~brachistochrone.core.system.System`) against a table of its own.

The row of the critical energy is fitted at its printed energy like the others: its E0 is the
printed input of the fit, not a parameter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from decimal import Decimal

import numpy as np

from ..core.catalog import TABLE1_COLUMNS
from ..core.params import Params
from ..core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ..core.system import (
    System,
    paper_description,
    parameter_values,
    sensitivity_parameters,
    with_parameters,
)
from ..numeric.compiled import CompiledModel
from ..solving.continuation import continue_to
from ..solving.sensitivity import solution_sensitivities
from ..solving.shooting import ShootingMap


def fitted_parameters(problem: Params | System) -> tuple:
    """The parameters fitted, by name: those the sensitivities of ``problem`` are taken with
    (:func:`~brachistochrone.core.system.sensitivity_parameters`: the paper's M, m0, k, v_r,
    R, g and a; a system's parameters that its equations or its final position use), but one
    whose value is 0, whose relative change is not defined (``E0`` is each row's printed
    input)."""
    values = parameter_values(problem)
    return tuple(n for n in sensitivity_parameters(problem) if values[n] != 0)


#: The parameters fitted for the paper's disk, as the configuration's keys.
FITTED = fitted_parameters(Params())
#: The outputs of a row, the columns of Table 1 after E0.
OUTPUTS = TABLE1_COLUMNS[1:]
#: A direction of the parameters whose singular value is below this fraction of the largest
#: cannot be separated by the table: the M, m0 direction is exactly flat (its singular value
#: is round-off, ~1e-9 of the largest), while every direction the printed digits do constrain
#: lies within ~6 decades of the largest.
SEPARABLE = 1e-7
#: Gauss-Newton stops when its full step would move the weighted residuals by at most this (in
#: units of the printed numbers' sigma, half a last digit: far below what a digit can tell), or
#: after MAX_STEPS steps. The floor is ~1e-2: the cases' values carry ~1e-10 relative of
#: integration error (measured: the same parameters solved from other guesses move chi^2 by
#: ~1e-4), which is ~1e-4 sigma per cell, summed over the 28 cells and the steps' directions.
STEP_TOL = 0.05
MAX_STEPS = 20
#: A step that raises the sum of squares is halved, at most this many times.
HALVINGS = 10


class FitError(RuntimeError):
    """The fit could not be made (a case did not solve at the trial parameters)."""


def last_digit_unit(printed: str) -> float:
    """Unit of the last printed digit: ``"0.8721"`` -> 1e-4."""
    return float(Decimal(1).scaleb(Decimal(printed).as_tuple().exponent))


@dataclass(frozen=True)
class PrintedTable:
    """The cells of the printed Table 1: each row's energy and its four printed outputs."""

    energies: tuple  # E0 of each row [J], the printed numbers
    values: np.ndarray  # (rows, 4): t_f, p1f, p2f, p3f as printed
    sigma: np.ndarray  # (rows, 4): half a unit of each cell's last printed digit

    @classmethod
    def from_rows(cls, rows) -> PrintedTable:
        """From the printed rows (dicts of the printed strings, ``config/paper/table1.csv``)."""
        energies = tuple(float(r["E0"]) for r in rows)
        values = np.array([[float(r[c]) for c in OUTPUTS] for r in rows])
        sigma = np.array([[last_digit_unit(r[c]) / 2 for c in OUTPUTS] for r in rows])
        return cls(energies, values, sigma)


@dataclass
class Fit:
    """The parameters fitted to a printed table.

    Attributes
    ----------
    success : bool
        Gauss-Newton converged (:data:`STEP_TOL`) within :data:`MAX_STEPS` steps.
    message : str
        What happened.
    start, estimate : Params or System
        The problem the fit started from (the configuration's) and the fitted one.
    std : dict
        Standard error of each fitted parameter (``inf`` where it enters an inseparable
        combination).
    identifiable : dict
        Whether each parameter is separable on its own.
    singular_values : ndarray
        Of the weighted relative Jacobian, descending.
    directions : ndarray
        Rows: the right singular vectors (relative changes of ``names``), same order.
    chi2 : float
        Sum of the squared weighted residuals at the estimate.
    residuals : ndarray
        ``(y - d) / sigma`` at the estimate, shape (rows, 4).
    steps : int
        Gauss-Newton steps taken.
    combined : dict
        ``(estimate, standard error)`` of each of ``combinations``, by its name.
    names : tuple
        The parameters fitted (:func:`fitted_parameters`), the columns of ``directions``.
    combinations : tuple
        The :class:`~brachistochrone.symbolic.combinations.Combination` s of the problem's
        description over ``names`` (its total mass at t0, its thrusts).
    """

    success: bool
    message: str
    start: Params | System
    estimate: Params | System
    std: dict
    identifiable: dict
    singular_values: np.ndarray = field(repr=False)
    directions: np.ndarray = field(repr=False)
    chi2: float
    residuals: np.ndarray = field(repr=False)
    steps: int
    combined: dict = field(default_factory=dict)
    names: tuple = FITTED
    combinations: tuple = ()

    def separable(self) -> np.ndarray:
        """Which singular directions the table separates (:data:`SEPARABLE`)."""
        return self.singular_values > SEPARABLE * self.singular_values[0]


def _with(params, names: tuple, values: np.ndarray):
    return with_parameters(params, dict(zip(names, map(float, values), strict=True)))


def _model(params, names: tuple, compiled, table: PrintedTable, guesses, solver: SolverSetting):
    """The model's cells at ``params`` and their sensitivities, each row solved from its guess
    (the row's solution at the previous parameters)."""
    shooting = ShootingMap.of(params, compiled, solver)
    values, jacobian, solved = [], [], []
    for E0, guess in zip(table.energies, guesses, strict=True):
        # one Newton step at least: a guess within the residual tolerance would be kept as it is
        result = shooting.newton(guess.z, E0, min_iter=1)
        if not result.success:  # the trial step is large: follow the row in E0 instead
            result = continue_to(shooting, guess, E0)
        if not result.success:
            raise FitError(f"E0 = {E0:g} J did not solve at {params}: {result.message}")
        found = solution_sensitivities(result, params, compiled, solver=solver)
        if not found.success:
            raise FitError(f"E0 = {E0:g} J: no sensitivities ({found.message})")
        values.append([result.tf, *result.p_final])
        jacobian.append(found.matrix[:, [found.params.index(p) for p in names]])
        solved.append(result)
    return np.array(values), np.array(jacobian), solved


def _svd(table: PrintedTable, jac: np.ndarray, params, names: tuple):
    """The weighted Jacobian in relative units of ``params`` and its decomposition."""
    values = parameter_values(params)
    theta = np.array([values[p] for p in names])
    J = jac.reshape(-1, len(names)) / table.sigma.reshape(-1, 1) * theta[None, :]
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return theta, U, s, Vt, s > SEPARABLE * s[0]


def _trial(start, names: tuple, theta: np.ndarray):
    """``start`` with ``theta``, or ``None`` where a value leaves its allowed range."""
    try:
        return _with(start, names, theta)
    except ValueError:  # ParameterError: a value out of its range
        return None


def fit(
    table: PrintedTable,
    start: Params | System,
    compiled: CompiledModel,
    guesses,
    solver: SolverSetting = DEFAULT_SOLVER,
) -> Fit:
    """Fit the parameters of ``start`` (:func:`fitted_parameters`) to ``table`` by damped
    Gauss-Newton (see the module docstring); a step that does not lower the sum of squares, or
    leaves a parameter's allowed range, is halved (at most :data:`HALVINGS` times).

    ``guesses`` are converged solutions of the table's rows at ``start`` (one per row, in
    order), the starting points of each row's solve; ``solver`` is the setting of every shot.
    """
    params, names = start, fitted_parameters(start)
    values, jac, guesses = _model(params, names, compiled, table, guesses, solver)
    rho = ((values - table.values) / table.sigma).ravel()
    success, message, steps = False, f"no convergence in {MAX_STEPS} Gauss-Newton steps", 0
    for steps in range(MAX_STEPS + 1):
        theta, U, s, Vt, keep = _svd(table, jac, params, names)
        projected = U[:, keep].T @ rho  # what the full step would move the residuals by
        if np.linalg.norm(projected) <= STEP_TOL:
            success, message = True, f"converged in {steps} Gauss-Newton steps"
            break
        if steps == MAX_STEPS:
            break
        step = -(Vt[keep].T @ (projected / s[keep]))
        for halving in range(HALVINGS + 1):
            trial = _trial(start, names, theta * (1 + step / 2**halving))
            if trial is None:
                continue
            t_values, t_jac, t_guesses = _model(trial, names, compiled, table, guesses, solver)
            t_rho = ((t_values - table.values) / table.sigma).ravel()
            if t_rho @ t_rho < rho @ rho:
                params, values, jac, guesses, rho = trial, t_values, t_jac, t_guesses, t_rho
                break
        else:
            message = f"Gauss-Newton step {steps + 1}: no step along it lowers the residuals"
            break
    covariance = (Vt[keep].T / s[keep] ** 2) @ Vt[keep]  # of the relative changes
    flat = Vt[~keep]
    identifiable = {p: bool(np.all(np.abs(flat[:, j]) < 1e-6)) for j, p in enumerate(names)}
    std = {
        p: float(theta[j] * math.sqrt(covariance[j, j])) if identifiable[p] else math.inf
        for j, p in enumerate(names)
    }
    residuals = rho.reshape(table.values.shape)
    found = combinations_of(start, names)
    at = parameter_values(params)
    combined = {c.name: _combined(c, at, names, theta, covariance) for c in found}
    return Fit(
        success, message, start, params, std, identifiable, s, Vt, float(rho @ rho),
        residuals, steps, combined, names, found,
    )  # fmt: skip


def _combined(combo, at: dict, names: tuple, theta, covariance) -> tuple[float, float]:
    """``(value, standard error)`` of a combination of the parameters, from its value and its
    gradient ``d value / d theta`` at the estimate ``at``."""
    grad = combo.gradient(at)
    g = np.array([grad.get(p, 0.0) for p in names]) * theta  # per relative change
    return combo.value(at), float(math.sqrt(g @ covariance @ g))


def combinations_of(problem: Params | System, names: tuple | None = None) -> tuple:
    """The combinations of the parameters ``names`` (default: :func:`fitted_parameters`) that
    a table may pin down better than their parts, read off the problem's description
    (:func:`brachistochrone.symbolic.combinations.combinations`; the paper's for
    :class:`Params`): ``M + 2 m0`` (M and m0 enter the paper's equations only through it,
    and the mass laws) and ``k v_r`` (k alone enters also through the mass rate, weakly)."""
    from ..symbolic.combinations import combinations

    desc = paper_description() if isinstance(problem, Params) else problem.description
    return combinations(desc, fitted_parameters(problem) if names is None else names)


def combination(direction, names=FITTED, digits: int = 3) -> str:
    """A direction of relative changes in words: ``+0.447 dM/M - 0.894 dm0/m0``."""
    terms = [(c, n) for c, n in zip(direction, names, strict=True) if abs(c) >= 10**-digits]
    return " ".join(f"{c:+.{digits}f} d{n}/{n}" for c, n in terms)
