"""Check the paper's statements against the computed cases (rule claims)."""

from brachistochrone.tasks.claims import claims_task

snakemake = globals()["snakemake"]
claims_task(snakemake.input.summaries, snakemake.input.reactions, snakemake.output[0])
