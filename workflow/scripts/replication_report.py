"""Write paper_figures/REPLICATION.md from the results (rule replication_report)."""

from brachistochrone.logs import logged
from brachistochrone.replication_report import INPUTS
from brachistochrone.tasks.report import report_task

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    i = snakemake.input
    report_task({k: i[k] for k in INPUTS}, i.figures, i.captions, snakemake.output[0])
