"""Figure of the energy sweep (rule sweep_figure)."""

from brachistochrone.logs import logged
from brachistochrone.tasks.sweep import sweep_figure_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    out = snakemake.output
    sweep_figure_task(snakemake.input.table, snakemake.input.solutions, out.pdf, out.png)
