"""The realization figure: rolled time laws and normal reactions (rule realization_figure)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.realization import realization_figure

run(globals()["snakemake"], realization_figure)
