"""Figure 2: the optimal controls u1, u2 (rule fig2_controls)."""

from brachistochrone.pipeline.figures import fig2_controls
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], fig2_controls)
