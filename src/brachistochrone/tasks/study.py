"""Tasks of the parameter study (energies x mass rates k): one job per pair, one table."""

from __future__ import annotations

from ..results_io import read_json, write_table
from .solve import solve_task

#: Columns of the study table, one row per solved case.
STUDY_COLUMNS = (
    "k",
    "E0",
    "tf",
    "p1_final",
    "p2_final",
    "p3_final",
    "residual_norm",
    "tf_halving_delta",
    "nfev",
)


def study_solve_task(case, k, code, model, physical, boundary, solver, json_out, csv_out):
    """Solve one study job: energy case ``case`` with the mass rate ``k`` in place of params.k."""
    solve_task(
        case, code, model, dict(physical, k=float(k)), boundary, solver, None, json_out, csv_out
    )


def study_summary_task(solutions, csv_out) -> None:
    """Collect the sidecars of a study into one table sorted by ``(k, E0)``."""
    rows = []
    for path in solutions:
        record = read_json(path)
        rows.append(
            (
                float(record["params"]["k"]),
                float(record["E0"]),
                record["tf"],
                *record["p_final"],
                record["residual_norm"],
                record["tolerance_halving"]["tf_delta"],
                record["nfev"],
            )
        )
    write_table(csv_out, STUDY_COLUMNS, sorted(rows))
