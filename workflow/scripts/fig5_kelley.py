"""Figure 5: evidence of Kelley's condition (rule fig5_kelley)."""

from brachistochrone.pipeline.figures import fig5_kelley
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], fig5_kelley)
