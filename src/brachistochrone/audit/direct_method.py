"""The direct method: the minimum-time problem of eqs. (11)-(19) of the paper's disk (either
model) or of a described system, solved by Radau collocation with mesh refinement
(:mod:`.collocation`), its record, and its comparison with the indirect (shooting) extremals.

No costate, no switching function, no singular-control formula and no shooting is used: the
optimal control problem itself is transcribed. The control moment ``u3`` of eq. (15) is kept
as a third control bound to ``u1, u2`` by the zero-power constraint (11), so ``p3 = 0`` is not
a singularity of the NLP.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

from ..core.params import Params
from ..core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ..core.system import System, problem_record
from ..core.verdicts import verdict
from ..symbolic.export import state_equations_on, system_equations_on
from .collocation import MeshRefinement, MinTimeProblem, control_work, refine

#: Bounds of t_f in the NLP [s]: from 1 ms to (just below) the depletion time m0/k, where the
#: mass of the points would vanish.
DIRECT_TF_MIN = 1e-3
DIRECT_TF_DEPLETION_FRACTION = 0.999
#: Direct and indirect t_f agree when they differ by at most this [s]: the mesh-convergence
#: tolerance DIRECT_TF_TOL with a margin for the discretisation error.
DIRECT_AGREE_TOL = 1e-6


#: The functions the state equations may call, on CasADi's symbols: the paper's use sin, cos,
#: sqrt; a described system's formulas any of its expression language's.
CASADI_FUNCTIONS = {
    "sin": ca.sin,
    "cos": ca.cos,
    "tan": ca.tan,
    "asin": ca.asin,
    "acos": ca.acos,
    "atan": ca.atan,
    "sinh": ca.sinh,
    "cosh": ca.cosh,
    "tanh": ca.tanh,
    "exp": ca.exp,
    "log": ca.log,
    "sqrt": ca.sqrt,
}


def disk_problem(E0: float, params: Params | None = None) -> MinTimeProblem:
    """The paper's minimum-time problem (eqs. 11-19) for ``E0`` under ``params.model``."""
    params = params or Params()
    _check_energy(E0)
    return _problem(
        f"disk[{params.model}, E0={E0:g} J]",
        E0,
        lambda xs, us: state_equations_on(params.model, params.physical, xs, us, CASADI_FUNCTIONS),
        params.q_final,
        params.mass_depletion_time,
        params.initial_mass * params.g,
    )


def system_problem(E0: float, system: System) -> MinTimeProblem:
    """The minimum-time problem (eqs. 11-19) of a described system at ``E0``: its derived
    equations with the control moment ``u3`` acting through the inverse metric, for any
    metric (:func:`~brachistochrone.symbolic.export.system_equations_on`), the zero-power
    constraint (11), t_f below the first depletion of a point's mass
    (``System.mass_depletion_time``) and the control scale of the system's initial weight.
    A system that is the paper's disk (or is solved as eq. 18 as printed) is the paper's
    problem, :func:`disk_problem` of ``System.paper``, number for number."""
    if system.paper is not None:
        return disk_problem(E0, system.paper)
    _check_energy(E0)
    return _problem(
        f"{system.name}[{system.variant}, E0={E0:g} J]",
        E0,
        lambda xs, us: system_equations_on(
            system.description, system.physical, xs, us, CASADI_FUNCTIONS
        ),
        system.q_final,
        system.mass_depletion_time,
        system.initial_mass * system.gravity,
    )


def problem_for(E0: float, problem: Params | System) -> MinTimeProblem:
    """The minimum-time problem of a workflow job's ``problem`` at ``E0``: the paper's
    (:func:`disk_problem`) for its :class:`Params`, a described system's
    (:func:`system_problem`) for a :class:`System`."""
    if isinstance(problem, System):
        return system_problem(E0, problem)
    return disk_problem(E0, problem)


def _check_energy(E0) -> None:
    if not (E0 > 0 and math.isfinite(E0)):
        raise ValueError(f"E0: {E0!r} is not a positive finite energy [J]")


def _problem(name, E0, equations, q_final, depletion, control_scale) -> MinTimeProblem:
    """The minimum-time problem of the state equations ``equations(x, u) -> (f, E)`` (on
    CasADi's symbols, ``u = (u1, u2, u3)``) from ``q = 0`` with energy ``E0`` to ``q_final``."""
    X = ca.SX.sym("x", 7)
    U = ca.SX.sym("u", 3)
    rates, energy = equations([X[i] for i in range(7)], [U[i] for i in range(3)])
    energy_fn = ca.Function("E", [X], [energy])
    q_final = np.array(q_final)

    def guess(tau):
        """Straight-line uniform motion from q = 0 to q_f whose energy (12) is E0 (its kinetic
        part scaled; the potential at the start, zero for the paper's disk, subtracted)."""
        displacement = np.array([*q_final, 0.0])
        at_rest = float(energy_fn(np.zeros(7)))
        e_unit = float(energy_fn(np.concatenate([[0.0] * 4, q_final]))) - at_rest
        tf = math.sqrt(e_unit / E0)
        x = np.zeros((7, tau.size))
        x[:3] = q_final[:, None] * tau[None, :]
        x[3] = tf * tau
        x[4:] = (displacement[:3] / tf)[:, None]
        return x, tf

    return MinTimeProblem(
        name=name,
        dynamics=ca.Function("f", [X, U], [ca.vertcat(*rates)]),
        path=ca.Function("power", [X, U], [U[0] * X[4] + U[1] * X[5] + U[2] * X[6]]),
        initial=ca.Function("b0", [X], [ca.vertcat(X[:4], (energy - E0) / E0)]),
        final=ca.Function("bf", [X], [X[:3] - ca.DM(q_final)]),
        n_free=2,
        guess=guess,
        tf_bounds=(DIRECT_TF_MIN, DIRECT_TF_DEPLETION_FRACTION * depletion),
        control_scale=control_scale,
        energy=energy_fn,
    )


def solve_direct(E0: float, params: Params | None = None, **options) -> MeshRefinement:
    """Direct solution of the disk problem at ``E0`` with mesh refinement (see :func:`refine`).

    Examples
    --------
    >>> from brachistochrone.audit.direct_method import solve_direct
    >>> run = solve_direct(10.0, Params(model="consistent"))
    >>> run.converged, round(run.solution.tf, 5)
    (True, 0.67002)
    """
    return refine(disk_problem(E0, params), **options)


def solve_system(E0: float, system: System, **options) -> MeshRefinement:
    """Direct solution of a described system's problem at ``E0`` (:func:`system_problem`)
    with mesh refinement; what a rule calls with a :class:`~brachistochrone.core.system.System`
    (:func:`record` makes its record).

    Examples
    --------
    >>> from brachistochrone.core.system import system
    >>> run = solve_system(60.0, system("config/systems/offset-centre.yaml"))
    >>> run.converged
    True
    """
    return refine(system_problem(E0, system), **options)


def record(
    case: str, E0: float, problem: Params | System, nlp: MinTimeProblem, run: MeshRefinement
) -> dict:
    """JSON-ready record of one direct solve of ``problem`` (the paper's :class:`Params` or a
    described :class:`System`): its t_f, start and end, and what the controls do. The spin
    share is the rotational part of ``p . a(q0, t0) p`` at the start (the initial metric of
    eq. 3; for the disk R^2 p3^2 of p1^2 + p2^2 + R^2 p3^2); a system's record names it as a
    solve's does (:func:`~brachistochrone.core.system.problem_record`), ``model`` is then the
    generated code's (the system and its variant).

    No wall time (it would make the same configuration give other bytes): see the job log."""
    sol = run.solution
    p0 = sol.x[4:, 0]
    if isinstance(problem, System):
        metric = np.array(problem.initial_metric)
        spin_share = metric[2, 2] * p0[2] ** 2 / (p0 @ metric @ p0)
        named = problem_record(problem)
    else:
        R2p3 = problem.R**2 * p0[2] ** 2
        spin_share = R2p3 / (p0[0] ** 2 + p0[1] ** 2 + R2p3)
        named = {"params": problem.as_dict()}
    controls = sol.controls()
    return {
        "case": case,
        "model": problem.model,
        "E0": E0,
        "tf": sol.tf,
        "converged": run.converged,
        "message": run.message,
        "levels": len(run.levels),
        "intervals": sol.n_intervals,
        # the finest mesh (interval boundaries in tau), on which the multistart solves each start
        "mesh": [float(v) for v in sol.mesh],
        "p_initial": [float(v) for v in p0],
        "spin_share_initial": float(spin_share),
        "p_final": [float(v) for v in sol.x[4:, -1]],
        "max_abs_control": float(np.max(np.abs(controls[:2]))),
        "t_max_abs_control": float(sol.t[1:][np.argmax(np.max(np.abs(controls[:2]), 0))]),
        "first_interval": float(sol.mesh[1] * sol.tf),
        **control_work(nlp, sol),
        **named,
    }


def impulsive_limit(
    E0: float, problem: Params | System, compiled, extremal: dict, solver: SolverSetting
) -> float:
    """The limit of impulsive initial controls at ``E0``
    (:func:`brachistochrone.solving.impulsive.impulsive_infimum`), shot from the indirect
    ``extremal`` (a solve's record: its ``p_final`` and ``tf``) with the generated code
    ``compiled`` and the ``solver`` setting. The limit is the paper's disk's (its invariant
    weight of eq. 18): for a described system none is computed (NaN), and a lower t_f is then
    named as it is, a lower optimum."""
    if isinstance(problem, System):
        return math.nan
    from ..solving.impulsive import impulsive_infimum
    from ..symbolic.export import invariant_weight_value

    weight = invariant_weight_value(problem.model, problem.physical)
    z_start = (*extremal["p_final"], extremal["tf"])
    return impulsive_infimum(E0, problem, compiled, z_start, weight, solver=solver)


def compare(
    direct: dict,
    extremal: dict,
    initial: dict,
    compiled,
    problem: Params | System,
    solver: SolverSetting = DEFAULT_SOLVER,
) -> list:
    """The row of ``direct_vs_indirect.csv`` of one direct record against the indirect extremal
    (columns: :data:`brachistochrone.core.catalog.DIRECT_COMPARISON`).

    ``extremal`` is the record of the case's indirect solve in the model's tree, ``initial``
    the model's and case's row of ``transversality.csv``, ``compiled`` the generated code of
    the model and ``problem`` what was solved (:func:`problem_for`). For a direct t_f
    shorter than the extremal's, the limit of impulsive initial controls
    (:func:`impulsive_limit`) is computed too, with the run's solver setting ``solver``
    (:class:`~brachistochrone.core.solver_setting.SolverSetting`).
    """
    d, model = direct, direct["model"]
    tf_ind = float(extremal["tf"])
    pf_ind = [float(v) for v in extremal["p_final"]]
    diff = d["tf"] - tf_ind
    if abs(diff) <= DIRECT_AGREE_TOL:
        outcome, limit = "agrees", math.nan
    elif diff < 0:
        outcome = "direct shorter"
        limit = impulsive_limit(d["E0"], problem, compiled, extremal, solver)
    else:
        outcome, limit = "direct longer", math.nan
    return [
        model,
        d["case"],
        d["E0"],
        d["tf"],
        tf_ind,
        diff,
        diff / tf_ind,
        *(a - b for a, b in zip(d["p_final"], pf_ind, strict=True)),
        *d["p_initial"],
        *(float(initial[f"p{i}_0"]) for i in (1, 2, 3)),
        d["spin_share_initial"],
        d["work"],
        d["energy_after_first_interval"],
        d["max_abs_control"],
        d["first_interval"],
        limit,
        verdict(d["converged"]),
        d["levels"],
        d["intervals"],
        verdict(outcome == "agrees"),
        outcome,
    ]
