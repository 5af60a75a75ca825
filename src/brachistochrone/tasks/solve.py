"""Task of rule ``solve``: one energy case from a cold start."""

from __future__ import annotations

from .. import tolerances as tol
from ..compiled import load_model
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
    )
