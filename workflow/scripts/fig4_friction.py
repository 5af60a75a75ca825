"""Figure 4: friction coefficient needed for rolling (rule fig4_friction)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.figures import fig4_friction

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    fig4_friction(snakemake.input.summaries, snakemake.input.tables, out.pdf, out.png)
