"""Write the provenance record of the run (rule provenance)."""

from brachistochrone.tasks.provenance import provenance_task

snakemake = globals()["snakemake"]
provenance_task(snakemake.params.record, snakemake.output[0])
