"""Figure 3: reactions F_T, F_N of the fixed centrode (rule fig3_reactions)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.figures import fig3_reactions

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    fig3_reactions(snakemake.input.summaries, snakemake.input.tables, out.pdf, out.png)
