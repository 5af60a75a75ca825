"""Derive the reduced TPBVP of the configured model (rule derive)."""

from brachistochrone.tasks.derive import derive_task

snakemake = globals()["snakemake"]
derive_task(snakemake.params.model, snakemake.output.code, snakemake.output.doc)
