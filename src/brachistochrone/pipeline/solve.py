"""Rules of ``workflow/rules/solve.smk``: the critical energy and one solved case per energy."""

from __future__ import annotations

import sys

from ..core import tolerances as tol
from ..core.artifacts import read_json, write_json, write_solution
from ..core.cases import CRITICAL
from ..core.params import from_sections


def critical_energy(*, code, model, physical, boundary, search, backend, critical) -> None:
    """Locate the critical energy (min_t F_N = 0) and write its record ``critical``."""
    from ..numeric.compiled import load_model
    from ..solving.critical import critical_energy as locate

    params = from_sections(model, physical, boundary)
    c = locate(
        params,
        load_model(code),
        E_start=search["search_start"],
        growth=search["growth"],
        backend=backend,
    )
    write_json(
        {
            "E0c": c.E0c,
            "t_star": c.t_star,
            "F_N_min": c.F_N_min,
            "bracket": list(c.bracket),
            "evaluations": c.evaluations,
            "tf": c.solution.tf,
            "p_final": list(c.solution.p_final),
            "xtol": tol.CRITICAL_ENERGY_XTOL,
            "params": params.as_dict(),
        },
        critical,
    )


def solve(
    *, case, code, model, physical, boundary, solver, solution, trajectory, critical=None
) -> None:
    """Solve one energy case from a cold start; write trajectory and sidecar, or raise."""
    from ..numeric.compiled import load_model
    from ..postprocess.extrema import unilateral_constraint
    from ..solving.result import SolveError
    from ..solving.shooting import DEFAULT_BACKEND
    from ..solving.solve import solve as shoot
    from ..solving.solve import tolerance_halving

    params = from_sections(model, physical, boundary)
    compiled = load_model(code)
    E0 = read_json(critical)["E0c"] if case == CRITICAL else float(case)
    rtol, atol = solver["rtol"], solver["atol"]
    backend = solver.get("backend", DEFAULT_BACKEND)
    result = shoot(
        E0,
        params,
        compiled,
        n_points=solver["trajectory_points"],
        rtol=rtol,
        atol=atol,
        backend=backend,
    )
    if not result.success:
        raise SolveError(
            f"case E0={case}: shooting failed: {result.message} "
            f"(residuals {result.residuals}, {result.nit} iterations)"
        )
    halving = tolerance_halving(result, params, compiled, rtol=rtol, atol=atol, backend=backend)
    if not halving["success"] or halving["tf_delta"] > tol.TF_HALVING_TOL:
        raise SolveError(f"case E0={case}: t_f not stable under halved tolerances: {halving}")
    check = unilateral_constraint(result, compiled, params, at_critical=case == CRITICAL)
    for warning in check["warnings"]:
        print(f"warning: case E0={case}: {warning}", file=sys.stderr)
    write_solution(
        result,
        params,
        case,
        solution,
        trajectory,
        tolerance_halving=halving,
        rtol=rtol,
        atol=atol,
        **check,
    )
