"""A curve drawn (rule map_curve_figure)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.maps import map_curve_figure

run(globals()["snakemake"], map_curve_figure)
