"""The sensitivities of every case of both models to the parameters (rule sensitivities)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.parameters import sensitivities

run(globals()["snakemake"], sensitivities)
