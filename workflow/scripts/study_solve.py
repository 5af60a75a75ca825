"""Solve one job of the parameter study: an energy at a mass rate k (rule study_solve)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.study import study_solve_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    p = snakemake.params
    study_solve_task(
        snakemake.wildcards.case,
        p.k,
        snakemake.input.code,
        p.model,
        p.physical,
        p.boundary,
        p.solver,
        snakemake.output.solution,
        snakemake.output.trajectory,
    )
