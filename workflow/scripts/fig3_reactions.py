"""Figure 3: reactions F_T, F_N of the fixed centrode (rule fig3_reactions)."""

from brachistochrone.tasks.figures import fig3_reactions

snakemake = globals()["snakemake"]
out = snakemake.output
fig3_reactions(snakemake.input.summaries, snakemake.input.tables, out.pdf, out.png)
