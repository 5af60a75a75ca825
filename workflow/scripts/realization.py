"""Roll the real body of paper.yaml on the centrodes of one case (rule realization)."""

from brachistochrone.pipeline.jobs import run
from brachistochrone.pipeline.realization import realization

run(globals()["snakemake"], realization)
