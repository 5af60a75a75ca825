"""Diff the regenerated Table 1 against the printed one (rule compare_table1)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.table import compare_table1

run(globals()["snakemake"], compare_table1)
