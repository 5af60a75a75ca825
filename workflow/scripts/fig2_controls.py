"""Figure 2: the optimal controls u1, u2 (rule fig2_controls)."""

from brachistochrone.tasks.figures import fig2_controls

snakemake = globals()["snakemake"]
out = snakemake.output
fig2_controls(snakemake.input.summaries, snakemake.input.tables, out.pdf, out.png)
