"""Derive the reduced TPBVP of the configured model (rule derive)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.derive import derive_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    derive_task(snakemake.params.model, snakemake.output.code, snakemake.output.doc)
