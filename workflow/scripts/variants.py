"""Both model variants side by side per energy (rule variants)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.variants import variants_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    variants_task(snakemake.input.solutions, snakemake.input.variant_solutions, snakemake.output[0])
