"""A curve of the critical energy along one parameter (rule map_curve)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.maps import map_curve

run(globals()["snakemake"], map_curve)
