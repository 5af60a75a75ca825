"""Locate the critical energy (rule critical_energy)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.critical import critical_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    p = snakemake.params
    critical_task(
        snakemake.input.code, p.model, p.physical, p.boundary, p.search, snakemake.output[0]
    )
