"""A map's table from its chunks (rule map_table)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.maps import map_table

run(globals()["snakemake"], map_table)
