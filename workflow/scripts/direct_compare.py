"""Direct against indirect, per case and model (rule direct_compare)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.direct import compare_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    i = snakemake.input
    compare_task(i.records, i.variants, i.transversality, i.codes, snakemake.output[0])
