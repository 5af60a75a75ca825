"""Figure 2: the optimal controls u1, u2 (rule fig2_controls)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.figures import fig2_controls

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    fig2_controls(snakemake.input.summaries, snakemake.input.tables, out.pdf, out.png)
