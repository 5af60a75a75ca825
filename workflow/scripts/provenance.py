"""Write the provenance record of the run (rule provenance)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.provenance import provenance_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    provenance_task(snakemake.params.record, snakemake.output[0])
