"""Figure 3: reactions F_T, F_N of the fixed centrode (rule fig3_reactions)."""

from brachistochrone.pipeline.figures import fig3_reactions
from brachistochrone.pipeline.jobs import run

run(globals()["snakemake"], fig3_reactions)
