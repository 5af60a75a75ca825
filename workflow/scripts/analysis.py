"""Tables behind Figures 2-6 and the Kelley verdict of one case (rule analysis)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.analysis import analysis_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    analysis_task(
        snakemake.input.solution,
        snakemake.input.code,
        snakemake.params.grid,
        out.reactions,
        out.kelley,
        out.centrodes,
        out.summary,
    )
