"""Both model variants side by side per energy (rule variants)."""

from brachistochrone.tasks.variants import variants_task

snakemake = globals()["snakemake"]
variants_task(snakemake.input.solutions, snakemake.input.variant_solutions, snakemake.output[0])
