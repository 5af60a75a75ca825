"""Task of rule ``solve``: one energy case from a cold start."""

from __future__ import annotations

import sys

from .. import tolerances as tol
from ..compiled import load_model
from ..critical import min_normal_reaction
from ..results_io import read_json, write_solution
from ..settings import CRITICAL, make_params
from ..shooting import SolveError, solve, tolerance_halving


def solve_task(
    case, code, model, physical, boundary, solver, critical_json, json_out, csv_out
) -> None:
    """Solve one energy case from a cold start; write trajectory and sidecar, or raise."""
    params = make_params(model, physical, boundary)
    compiled = load_model(code)
    E0 = read_json(critical_json)["E0c"] if case == CRITICAL else float(case)
    result = solve(
        E0,
        params,
        compiled=compiled,
        n_points=solver["trajectory_points"],
        rtol=solver["rtol"],
        atol=solver["atol"],
    )
    if not result.success:
        raise SolveError(
            f"case E0={case}: shooting failed: {result.message} "
            f"(residuals {result.residuals}, {result.nit} iterations)"
        )
    halving = tolerance_halving(result, params, compiled)
    if not halving["success"] or halving["tf_delta"] > tol.TF_HALVING_TOL:
        raise SolveError(f"case E0={case}: t_f not stable under halved tolerances: {halving}")
    write_solution(
        result,
        params,
        case,
        json_out,
        csv_out,
        tolerance_halving=halving,
        rtol=solver["rtol"],
        atol=solver["atol"],
        **constraint_check(case, result, compiled, params),
    )


def constraint_check(case, result, compiled, params) -> dict:
    """Whether the fixed centrode can realize the motion: ``min_t F_N`` (eq. 44) and a flag.

    The constraint is unilateral: where ``F_N < 0`` it would have to pull and the disk
    detaches, i.e. ``E0`` is above the critical energy. Such a case is kept (the extremal
    exists) but flagged ``above_critical`` with a warning. At the critical case itself
    ``min F_N = 0`` to the search tolerance, so its sign carries no information.
    """
    t_star, f_min = min_normal_reaction(result, compiled, params)
    above = case != CRITICAL and f_min < 0
    warnings = []
    if above:
        warnings.append(
            f"E0 = {result.E0:.9g} J is above the critical energy: the normal reaction of the "
            f"fixed centrode reaches min F_N = {f_min:.6g} N < 0 at t = {t_star:.6g} s, so the "
            "unilateral constraint would have to pull and the disk detaches; realizing this "
            "motion needs toothed centrodes (gears), as the paper notes, not rolling ones"
        )
        print(f"warning: case E0={case}: {warnings[0]}", file=sys.stderr)
    return {
        "F_N_min": f_min,
        "t_F_N_min": t_star,
        "above_critical": above,
        "warnings": warnings,
    }
