"""Direct against indirect, per case and model (rule direct_compare)."""

from brachistochrone.tasks.direct import compare_task

snakemake = globals()["snakemake"]
i = snakemake.input
compare_task(i.records, i.variants, i.transversality, i.codes, snakemake.output[0])
