"""Section ``realization``: each case of both models reconstructed and rolled on its centrodes.

The per-case work of a ``realization`` job (``solving.extremal.reconstruct`` of the stored
solution, then ``realization.realize.realize`` of the body of ``config/systems/paper.yaml``),
without the job's start-up; the cases of the
default run, ``critical`` at each model's own critical energy.
"""

from __future__ import annotations

from bench_solve import critical_search
from common import ROOT, row, timed

from brachistochrone.api import solve
from brachistochrone.core.cases import CRITICAL, case_key
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.description import load
from brachistochrone.core.params import MODELS, Params
from brachistochrone.core.solver_setting import DEFAULT_SOLVER
from brachistochrone.pipeline.solve import solution_record
from brachistochrone.realization.realize import realize
from brachistochrone.solving.extremal import reconstruct
from brachistochrone.solving.shooting import solver_record
from brachistochrone.symbolic.compile import compile_model
from brachistochrone.symbolic.rolling_code import compile_body

SECTION = "realization"


def run(context) -> list[dict]:
    rows = []
    body = compile_body(load(ROOT / "config" / "systems" / "paper.yaml"))  # the body rolled
    for model in MODELS:
        params = Params(model=model)
        compiled = compile_model(model)
        E0c = critical_search(params, compiled).E0c
        for case in map(case_key, DEFAULTS["energies"]):
            E0 = E0c if case == CRITICAL else float(case)
            result = solve(E0, params, compiled=compiled)
            record = solution_record(
                result, params, case, **solver_record(DEFAULT_SOLVER, compiled)
            )

            def rolled(r=record, c=compiled, p=params, k=case):
                return realize(reconstruct(r, c), c, p, k, body)

            stats = timed(rolled, context.slow_runs)
            s = stats[3].record()
            rows.append(
                row(
                    SECTION,
                    f"reconstruct + roll on the centrodes ({model})",
                    # the model's own critical energy (the pipeline's variant case "critical"
                    # is at the printed model's, see REPLICATION.md)
                    f"{case} ({E0:.7g} J)" if case == CRITICAL else case,
                    context.slow_runs,
                    stats,
                    tf=s["tf"],
                    detail=f"t_rolled - t_f = {s['rolled_minus_tf']:.3g} s, {s['outcome']}",
                )
            )
    return rows
