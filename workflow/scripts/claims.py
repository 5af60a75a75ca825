"""Check the paper's statements against the computed cases (rule claims)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.claims import claims_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    claims_task(snakemake.input.summaries, snakemake.input.reactions, snakemake.output[0])
