"""Tables behind Figures 2-6 and the Kelley verdict of one case (rule analysis)."""

from brachistochrone.pipeline.analysis import analysis
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], analysis)
