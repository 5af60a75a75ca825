"""Figure 5: evidence of Kelley's condition (rule fig5_kelley)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.figures import fig5_kelley

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    fig5_kelley(snakemake.input.summaries, snakemake.input.tables, out.pdf, out.png)
