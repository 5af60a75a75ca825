"""Rules of ``workflow/rules/study.smk``: the parameter study, energies x mass rates k."""

from __future__ import annotations

from ..core.artifacts import read_json, write_table
from .solve import solve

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


def study_solve(*, case, k, code, model, physical, boundary, solver, solution, trajectory) -> None:
    """One study job: energy case ``case`` with the mass rate ``k`` in place of params.k."""
    solve(
        case=case,
        code=code,
        model=model,
        physical=dict(physical, k=float(k)),
        boundary=boundary,
        solver=solver,
        solution=solution,
        trajectory=trajectory,
    )


def study_summary(*, solutions, summary) -> None:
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
    write_table(summary, STUDY_COLUMNS, sorted(rows))
    print(f"{len(rows)} solved cases of the study collected")
