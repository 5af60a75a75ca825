"""Diff the regenerated Table 1 against the printed one (rule compare_table1)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.table1 import compare_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    compare_task(snakemake.input.solutions, snakemake.input.paper, snakemake.output[0])
