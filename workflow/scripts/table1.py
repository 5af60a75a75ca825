"""Regenerate Table 1 (rule table1)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.table import table1

run(globals()["snakemake"], table1)
