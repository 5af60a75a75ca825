"""Rules of ``workflow/rules/direct.smk``: the independent direct method for every case and
both models, its comparison with the indirect extremals, and the replication report."""

from __future__ import annotations

import importlib.util
import sys
import time

from ..core import catalog
from ..core.cases import CRITICAL
from ..core.params import from_sections

#: What a direct job says, and exits with, where casadi (the optional extra) is missing.
MISSING_CASADI = (
    "the direct method needs casadi, the optional extra 'direct': run `make direct`, "
    "or `pip install -r requirements/direct.txt` and then `snakemake -j2 direct`"
)


def need_casadi() -> None:
    """Exit with :data:`MISSING_CASADI` (one line, no traceback) if casadi is not installed."""
    if importlib.util.find_spec("casadi") is None:
        sys.exit(MISSING_CASADI)


def direct_solve(*, case, variant, physical, boundary, record, mesh, critical=None) -> None:
    """Solve one case by the direct method with mesh refinement; write its record and table.

    Each refinement level is printed as it is solved, and the wall time at the end: the rule's
    log holds the run times, the artifacts do not (same configuration, same bytes)."""
    need_casadi()
    from ..audit import direct_method

    params = from_sections(variant, physical, boundary)
    E0 = catalog.CRITICAL_ENERGY.read(critical)["E0c"] if case == CRITICAL else float(case)
    problem = direct_method.disk_problem(E0, params)
    start = time.perf_counter()

    def progress(row):
        print(
            f"level {row['level']}: {row['intervals']} intervals, t_f = {row['tf']:.10g} s "
            f"(change {row['tf_change']:.3g} s), max local error {row['max_error']:.3g}, "
            f"IPOPT {row['status']} in {row['iterations']} iterations ({row['seconds']:.1f} s)",
            flush=True,
        )

    print(f"model {variant}, E0 = {E0!r} J: Radau collocation + IPOPT with mesh refinement")
    run = direct_method.refine(problem, progress=progress)
    seconds = time.perf_counter() - start
    print(f"{params.model} E0={case}: {run.message}; wall time {seconds:.1f} s")
    catalog.DIRECT_MESH.write_rows(mesh, run.levels)
    catalog.DIRECT_RECORD.write(record, direct_method.record(case, E0, params, problem, run))


def direct_compare(*, records, variants, transversality, codes, solver, comparison) -> None:
    """Direct against indirect per case and model (rows in the order of ``records``); the
    limit of impulsive controls is shot with the run's ``solver`` setting."""
    need_casadi()
    from ..audit import direct_method
    from ..core.solver_setting import SolverSetting
    from ..numeric.compiled import load_model

    compiled = {}
    for path in codes:
        model = load_model(path)
        compiled[model.name] = model
    indirect = {row["case"]: row for row in catalog.VARIANTS.read(variants)}
    initial = {(r["model"], r["case"]): r for r in catalog.TRANSVERSALITY.read(transversality)}
    setting = SolverSetting.from_config(solver)
    rows = []
    for path in records:
        d = catalog.DIRECT_RECORD.read(path)
        key = (d["model"], d["case"])
        rows.append(
            direct_method.compare(
                d, indirect[d["case"]], initial[key], compiled[d["model"]], setting
            )
        )
    catalog.DIRECT_COMPARISON.write_rows(comparison, rows)
