"""Write the SHA-256 manifest of every artifact (rule manifest)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.provenance import manifest_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    manifest_task(snakemake.input.artifacts, snakemake.output[0])
