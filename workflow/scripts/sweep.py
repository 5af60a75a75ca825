"""Energy sweep by continuation from low to the critical energy (rule sweep)."""

from brachistochrone.tasks.sweep import sweep_task

snakemake = globals()["snakemake"]
p = snakemake.params
sweep_task(
    snakemake.input.code,
    p.model,
    p.physical,
    p.boundary,
    p.grid,
    snakemake.input.critical,
    snakemake.output[0],
)
