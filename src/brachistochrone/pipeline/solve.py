"""Rules of ``workflow/rules/solve.smk``: the critical energy and one solved case per energy."""

from __future__ import annotations

import time

import numpy as np

from ..core import catalog
from ..core.cases import COMPUTED
from ..core.solver_setting import SolverSetting
from ..core.system import job_problem, problem_record


def critical_energy(
    *, code, model, search, solver, critical, physical=None, boundary=None, system=None,
    values=None, named=None,
) -> None:  # fmt: skip
    """Locate the critical energy (min_t F_N = 0) with the run's ``solver`` setting and write
    its record ``critical`` (with the setting). The problem is the paper's (``physical``,
    ``boundary``) or the ``system`` description's with ``values``
    (:func:`~brachistochrone.core.system.job_problem`); ``named`` is the record of the
    paper's system (``paper.yaml`` at the run's values) in the paper's run."""
    from ..numeric.compiled import load_model
    from ..solving.critical.energy import CRITICAL_ENERGY_XTOL, find_critical_energy
    from ..solving.shooting import solver_record

    params = job_problem(model, physical, boundary, system, values)
    setting = SolverSetting.from_config(solver)
    compiled = load_model(code)
    start = time.perf_counter()
    # From any parameters: where min_t F_N <= 0 already at the search start (a system's
    # energies), the search first finds where it is positive; from the paper's start it is
    # the Newton search itself, operation for operation.
    c = find_critical_energy(
        params,
        compiled,
        E_start=search["search_start"],
        growth=search["growth"],
        solver=setting,
    )
    print(
        f"model {model}: min_t F_N(E0) = 0 by Newton on min_t F_N |v_b| from "
        f"{search['search_start']:g} J: E0c = {c.E0c!r} J, bracketed in "
        f"[{c.bracket[0]:.12g}, {c.bracket[1]:.12g}] J ({c.evaluations} solves, "
        f"{time.perf_counter() - start:.2f} s); F_N reaches {c.F_N_min:.3g} N at "
        f"t* = {c.t_star!r} s"
    )
    catalog.CRITICAL_ENERGY.write(
        critical,
        {
            "E0c": c.E0c,
            "t_star": c.t_star,
            "F_N_min": c.F_N_min,
            "bracket": list(c.bracket),
            "evaluations": c.evaluations,
            "tf": c.solution.tf,
            "p_final": list(c.solution.p_final),
            "xtol": CRITICAL_ENERGY_XTOL,
            **problem_record(params, named),
            **solver_record(setting, compiled),
        },
    )


def solve(
    *,
    case,
    code,
    model,
    solver,
    trajectory_points,
    solution,
    trajectory,
    critical=None,
    physical=None,
    boundary=None,
    system=None,
    values=None,
    named=None,
) -> None:
    """Solve one energy case from a cold start with the run's ``solver`` setting (tolerances
    and backend); write trajectory and sidecar (with the setting), or raise."""
    from ..numeric.compiled import load_model
    from ..postprocess.extrema import unilateral_constraint
    from ..solving.extremal import TF_HALVING_TOL, solve_tpbvp, tolerance_halving
    from ..solving.result import SolveError
    from ..solving.shooting import solver_record

    params = job_problem(model, physical, boundary, system, values)
    compiled = load_model(code)
    # The case "critical" of a model is solved at the critical energy of the configured model
    # (the audit compares both models at the same energies): it is that model's own critical
    # case only if the record is of the same model; "own_critical" is always its own.
    record = catalog.CRITICAL_ENERGY.read(critical) if case in COMPUTED else None
    E0 = record["E0c"] if record else float(case)
    own_critical = record is not None and record["params"]["model"] == model
    setting = SolverSetting.from_config(solver)
    start = time.perf_counter()
    result = solve_tpbvp(E0, params, compiled, n_points=trajectory_points, solver=setting)
    print(
        f"model {model}, E0 = {E0!r} J: {result.message} after {result.nit} Newton iterations "
        f"({result.nfev} integrations in all, cold start and continuation included, "
        f"{time.perf_counter() - start:.3f} s); max |residual| = {result.residual_norm:.3g}"
    )
    if not result.success:
        raise SolveError(
            f"case E0={case}: shooting failed: {result.message} "
            f"(residuals {result.residuals}, {result.nit} iterations)"
        )
    halving = tolerance_halving(result, params, compiled, setting)
    if not halving["success"] or halving["tf_delta"] > TF_HALVING_TOL:
        raise SolveError(f"case E0={case}: t_f not stable under halved tolerances: {halving}")
    check = unilateral_constraint(result, compiled, params, at_critical=own_critical)
    p1, p2, p3 = result.p_final
    print(
        f"t_f = {result.tf!r} s, p(t_f) = ({p1!r}, {p2!r}, {p3!r}); halved tolerances move t_f "
        f"by {halving['tf_delta']:.2g} s; min F_N = {check['F_N_min']:.6g} N at "
        f"t = {check['t_F_N_min']:.6g} s"
    )
    for warning in check["warnings"]:  # the run's summary repeats it with the model's E0c
        print(f"note (model {model}): {warning}")
    catalog.TRAJECTORY.write_rows(trajectory, np.vstack([result.t, result.y]).T)
    catalog.SOLUTION.write(
        solution,
        solution_record(
            result,
            params,
            case,
            named=named,
            tolerance_halving=halving,
            **solver_record(setting, compiled),
            **check,
        ),
    )


def solution_record(result, params, case: str, named=None, **extra) -> dict:
    """The ``solution.json`` of a solved case: its scalars and convergence data, and the
    system it is of (``named``: the paper's, where the job has it)."""
    return {
        "case": case,
        "E0": result.E0,
        "tf": result.tf,
        "p_final": list(result.p_final),
        "success": result.success,
        "status": result.status,
        "message": result.message,
        "residuals": list(result.residuals),
        "residual_norm": result.residual_norm,
        "nit": result.nit,
        "nfev": result.nfev,
        **problem_record(params, named),
        **extra,
    }
