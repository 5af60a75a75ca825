"""Rules of ``workflow/rules/study.smk``: the parameter study, energies x mass rates k."""

from __future__ import annotations

from ..core import catalog
from .solve import solve


def study_solve(
    *, case, k, code, model, physical, boundary, solver, trajectory_points, solution, trajectory
) -> None:
    """One study job: energy case ``case`` with the mass rate ``k`` in place of params.k."""
    solve(
        case=case,
        code=code,
        model=model,
        physical=dict(physical, k=float(k)),
        boundary=boundary,
        solver=solver,
        trajectory_points=trajectory_points,
        solution=solution,
        trajectory=trajectory,
    )


def study_summary(*, solutions, summary) -> None:
    """Collect the sidecars of a study into one table sorted by ``(k, E0)``."""
    rows = []
    for path in solutions:
        record = catalog.STUDY_SOLUTION.read(path)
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
    catalog.STUDY_SUMMARY.write_rows(summary, sorted(rows))
    print(f"{len(rows)} solved cases of the study collected")
