"""Solve one energy case by shooting from a cold start (rule solve)."""

from brachistochrone.tasks.solve import solve_task

snakemake = globals()["snakemake"]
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
