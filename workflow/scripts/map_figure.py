"""A map drawn (rule map_figure)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.maps import map_figure

run(globals()["snakemake"], map_figure)
