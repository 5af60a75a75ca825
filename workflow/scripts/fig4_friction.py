"""Figure 4: friction coefficient needed for rolling (rule fig4_friction)."""

from brachistochrone.pipeline.figures import fig4_friction
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], fig4_friction)
