"""Figure 6: centrodes and the paths of A, B and C (rule fig6_centrodes)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.figures import fig6_centrodes

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    fig6_centrodes(
        snakemake.input.summaries, snakemake.input.tables, snakemake.params.R, out.pdf, out.png
    )
