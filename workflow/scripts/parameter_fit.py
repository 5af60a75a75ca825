"""The parameters fitted to the printed Table 1, with their standard errors (rule parameter_fit)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.parameters import parameter_fit

run(globals()["snakemake"], parameter_fit)
