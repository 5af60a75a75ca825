"""The table of every rolled case of both models (rule realization_table)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.realization import realization_table

run(globals()["snakemake"], realization_table)
