"""Direct transcription of one case under one model, with mesh refinement (rule direct_solve)."""

from brachistochrone.pipeline.direct import direct_solve
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], direct_solve)
