"""Direct against indirect, per case and model (rule direct_compare)."""

from brachistochrone.pipeline.direct import direct_compare
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], direct_compare)
