"""Solve one energy case by shooting from a cold start (rule solve)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.solve import solve_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    p = snakemake.params
    solve_task(
        snakemake.wildcards.case,
        snakemake.input.code,
        p.model,
        p.physical,
        p.boundary,
        p.solver,
        snakemake.input.get("critical"),
        snakemake.output.solution,
        snakemake.output.trajectory,
    )
