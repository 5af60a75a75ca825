"""Write the SHA-256 manifest of every artifact (rule manifest)."""

from brachistochrone.tasks.provenance import manifest_task

snakemake = globals()["snakemake"]
manifest_task(snakemake.input.artifacts, snakemake.output[0])
