"""Energy sweep by continuation from low to the critical energy (rule sweep)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.sweep import sweep_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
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
