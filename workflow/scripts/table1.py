"""Regenerate Table 1 (rule table1)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.table1 import table1_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    table1_task(snakemake.input.solutions, out.csv, out.md, out.tex)
